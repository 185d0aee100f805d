"""The validator: failure messages in words, bad plans as results (never exceptions), parallel schedules."""

from __future__ import annotations

import pytest

from planning_cases import case
from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Atom, Literal
from scaleplan.validator import ValidationResult, ValidationStatus, validate_plan, validate_schedule

KITCHEN = case("kitchen-store")


def act(text: str) -> GroundAction:
    return GroundAction.parse(text)


def plan_of(*lines: str) -> list[GroundAction]:
    return [act(line) for line in lines]


def robot_of(action: GroundAction) -> str:
    return action.args[0]


GOOD_PLAN = plan_of(
    "(goto robot1 table fridge)", "(pickup robot2 bread counter)", "(goto robot2 counter table)",
    "(place robot2 bread table)", "(open robot1 fridge)", "(pickup robot2 apple table)",
    "(goto robot2 table fridge)", "(put-in robot2 apple fridge)", "(close robot1 fridge)",
)


def check(plan: list[GroundAction], **kwargs: object) -> ValidationResult:
    return validate_plan(KITCHEN.domain, KITCHEN.problem, plan, **kwargs)  # type: ignore[arg-type]


def test_good_plan_is_valid() -> None:
    result = check(GOOD_PLAN)
    assert result.valid and result.status is ValidationStatus.VALID
    assert result.failed_index is None and result.goal_unmet == ()
    assert Atom("in", ("apple", "fridge")) in result.state


def test_unmet_precondition_names_step_robot_and_fact() -> None:
    plan = plan_of("(pickup robot1 apple table)", "(goto robot1 table fridge)", "(put-in robot1 apple fridge)")
    result = check(plan)
    assert not result.valid and result.status is ValidationStatus.PRECONDITION
    assert result.failed_index == 2
    assert result.failed_action == act("(put-in robot1 apple fridge)")
    assert result.unmet == (Literal(Atom("opened", ("fridge",))),)
    assert result.message == "step 2: robot1 cannot put-in(apple, fridge): (opened fridge) is false"
    assert Literal(Atom("in", ("apple", "fridge"))) in result.goal_unmet


def test_describe_gives_the_words() -> None:
    def describe(literal: Literal) -> str:
        # The validator passes what is true: the negation of the unmet precondition.
        assert literal == Literal(Atom("opened", ("fridge",)), positive=False)
        return "Fridge is closed"

    plan = plan_of("(pickup robot1 apple table)", "(goto robot1 table fridge)", "(put-in robot1 apple fridge)")
    result = check(plan, describe=describe, render=lambda a: "PutObject(Apple, Fridge)")
    assert result.message == "step 2: robot1 cannot PutObject(Apple, Fridge): Fridge is closed"


def test_negative_precondition_and_equality_messages() -> None:
    busy = check(plan_of("(pickup robot1 apple table)", "(open robot1 fridge)"))
    assert busy.failed_index == 1
    assert "(busy robot1) is true" in busy.message and "(at robot1 fridge) is false" in busy.message
    same = check(plan_of("(goto robot1 table table)"))
    assert same.status is ValidationStatus.PRECONDITION
    assert same.message == "step 0: robot1 cannot goto(table, table): table and table are the same object"


@pytest.mark.parametrize(
    ("line", "status", "words"),
    [
        ("(fly robot1 table)", ValidationStatus.UNKNOWN_ACTION, "unknown action 'fly'"),
        ("(goto robot1 table)", ValidationStatus.BAD_ARGUMENTS, "has 2 arguments, goto takes 3"),
        ("(goto robot1 table garage)", ValidationStatus.BAD_ARGUMENTS, "unknown object 'garage'"),
        ("(goto apple table counter)", ValidationStatus.BAD_ARGUMENTS, "apple is a item, but ?r of goto must be"),
    ],
)
def test_bad_actions_are_failed_results(line: str, status: ValidationStatus, words: str) -> None:
    result = check([*GOOD_PLAN[:2], act(line)])
    assert result.status is status and not result.valid
    assert result.failed_index == 2 and result.failed_action == act(line)
    assert words in result.message, result.message


def test_case_of_names_does_not_matter() -> None:
    assert check([GroundAction("GOTO", ("Robot1", "TABLE", "fridge"))]).status is ValidationStatus.GOAL_UNMET


def test_goal_unmet_at_the_end() -> None:
    result = check(GOOD_PLAN[:-1])
    assert result.status is ValidationStatus.GOAL_UNMET and result.failed_index is None
    assert result.goal_unmet == (Literal(Atom("opened", ("fridge",)), positive=False),)
    assert result.message == "goal not reached after 8 steps: (opened fridge) is true"


# ------------------------------------------------------------------------------------------------ schedules
PARALLEL = [
    (0, act("(goto robot1 table fridge)")), (0, act("(pickup robot2 bread counter)")),
    (1, act("(open robot1 fridge)")), (1, act("(goto robot2 counter table)")),
    (2, act("(place robot2 bread table)")),
    (3, act("(pickup robot2 apple table)")),
    (4, act("(goto robot2 table fridge)")),
    (5, act("(put-in robot2 apple fridge)")),
    (6, act("(close robot1 fridge)")),
]


def test_parallel_schedule_is_valid() -> None:
    result = validate_schedule(KITCHEN.domain, KITCHEN.problem, PARALLEL, robot_of)
    assert result.valid, result.message
    assert result.message == "valid: 7 steps reach the goal"


def test_two_robots_may_not_take_the_same_object() -> None:
    timed = [(0, act("(goto robot2 counter table)")), (1, act("(pickup robot1 apple table)")),
             (1, act("(pickup robot2 apple table)"))]
    result = validate_schedule(KITCHEN.domain, KITCHEN.problem, timed, robot_of)
    assert result.status is ValidationStatus.CONFLICT and result.failed_index == 1
    assert result.failed_action == act("(pickup robot2 apple table)")
    assert "use apple, table at the same time" in result.message


def test_one_robot_one_action_per_step() -> None:
    timed = [(0, act("(goto robot1 table fridge)")), (0, act("(pickup robot1 apple table)"))]
    result = validate_schedule(KITCHEN.domain, KITCHEN.problem, timed, robot_of)
    assert result.status is ValidationStatus.CONFLICT
    assert "robot1 is given two actions at once" in result.message


def test_shared_objects_conflict_unless_the_action_may_share() -> None:
    timed = [(0, act("(goto robot1 table fridge)")), (0, act("(goto robot2 counter fridge)"))]
    result = validate_schedule(KITCHEN.domain, KITCHEN.problem, timed, robot_of)
    assert result.status is ValidationStatus.CONFLICT and "use fridge at the same time" in result.message
    result = validate_schedule(KITCHEN.domain, KITCHEN.problem, timed, robot_of, share_actions={"goto"})
    assert result.status is ValidationStatus.GOAL_UNMET


def test_parallel_effects_are_not_visible_within_the_step() -> None:
    share = {"goto", "open", "put-in"}
    timed = [(0, act("(pickup robot1 apple table)")), (0, act("(goto robot2 counter fridge)")),
             (1, act("(goto robot1 table fridge)")),
             (2, act("(open robot2 fridge)")), (2, act("(put-in robot1 apple fridge)"))]
    result = validate_schedule(KITCHEN.domain, KITCHEN.problem, timed, robot_of, share_actions=share)
    assert result.status is ValidationStatus.PRECONDITION and result.failed_index == 2
    assert result.failed_action == act("(put-in robot1 apple fridge)")
    assert result.unmet == (Literal(Atom("opened", ("fridge",))),)
    timed[-1] = (3, act("(put-in robot1 apple fridge)"))
    result = validate_schedule(KITCHEN.domain, KITCHEN.problem, timed, robot_of, share_actions=share)
    assert result.status is ValidationStatus.GOAL_UNMET
    assert Atom("in", ("apple", "fridge")) in result.state


def test_interference_between_parallel_actions() -> None:
    timed = [(0, act("(goto robot1 table fridge)")), (0, act("(pickup robot2 bread counter)")),
             (1, act("(open robot1 fridge)")), (1, act("(goto robot2 counter fridge)")),
             (2, act("(close robot1 fridge)")), (2, act("(put-in robot2 bread fridge)"))]
    result = validate_schedule(KITCHEN.domain, KITCHEN.problem, timed, robot_of,
                               share_actions={"goto", "close", "put-in"})
    assert result.status is ValidationStatus.CONFLICT and result.failed_index == 2
    assert result.message == (
        "step 2: (close robot1 fridge) and (put-in robot2 bread fridge) interfere: "
        "(close robot1 fridge) changes (opened fridge), which (put-in robot2 bread fridge) relies on"
    )


def test_negative_time_is_bad_input() -> None:
    result = validate_schedule(KITCHEN.domain, KITCHEN.problem, [(-1, GOOD_PLAN[0])], robot_of)
    assert result.status is ValidationStatus.BAD_ARGUMENTS and "negative time" in result.message


def test_result_checks_its_invariant() -> None:
    with pytest.raises(ValueError, match="contradicts"):
        ValidationResult(True, None, None, (), "", (), ValidationStatus.CONFLICT)
