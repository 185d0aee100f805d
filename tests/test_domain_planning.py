"""The household domain under the planner and the validator: failure cases, heterogeneity, solved tasks."""

from __future__ import annotations

from collections.abc import Sequence

import pytest

from domain_scenes import NO_SLICER, ONE_ROBOT, WEAK_AND_STRONG, WEAK_PAIR, kitchen
from scaleplan.domains import load_domain
from scaleplan.domains.household import (
    SKILL_OF,
    GroundAction,
    HouseholdProblem,
    describe,
    goal_for,
    ground_terminal_action,
    problem_from_scene,
    to_ground_action,
    to_step,
    with_goal,
)
from scaleplan.pddl.model import Atom, Literal
from scaleplan.planners.registry import PLANNERS, PlanStatus
from scaleplan.robots import DEFAULT_TEAM, Team
from scaleplan.task import TerminalAction
from scaleplan.validator import validate_plan

DOMAIN = load_domain("household")


def _check(hp: HouseholdProblem, plan: Sequence[GroundAction]) -> str:
    result = validate_plan(DOMAIN, hp.problem, plan, describe=lambda lit: describe(hp, lit))
    return "valid" if result.valid else result.message


def _solve(team: Team, terminal: str, scene_extra: int = 0) -> tuple[HouseholdProblem, tuple[GroundAction, ...]]:
    scene = kitchen(scene_extra)
    hp = problem_from_scene(scene, team)
    actions = [ground_terminal_action(hp, scene, t) for t in TerminalAction.parse_many(terminal)]
    hp = with_goal(hp, goal_for(hp, actions))
    result = PLANNERS["builtin"].solve(DOMAIN, hp.problem, timeout=30)
    assert result.status is PlanStatus.SOLVED, result.message
    assert _check(hp, result.plan) == "valid"
    return hp, result.plan


def _names(plan: Sequence[GroundAction]) -> list[str]:
    """Action names, an action on something in a portable receptacle (``-nested``) named as the plain one."""
    return [a.name.removesuffix("-nested") for a in plan]


GO_PLUNGER = GroundAction("gotoobject", ("robot1", "plunger_1"))
GO_CABINET = GroundAction("gotoobject", ("robot1", "cabinet_1"))
PICK_PLUNGER = GroundAction("pickupobject", ("robot1", "plunger_1", "floor_1", "mass-any"))
PUT_PLUNGER = GroundAction("putobject", ("robot1", "plunger_1", "cabinet_1", "kind-plunger", "kind-cabinet"))


def test_put_into_a_closed_cabinet_is_not_applicable() -> None:
    hp = problem_from_scene(kitchen(), ONE_ROBOT)
    message = _check(hp, [GO_PLUNGER, PICK_PLUNGER, GO_CABINET, PUT_PLUNGER])
    assert "Cabinet_1 is closed" in message, message
    opened = [GO_PLUNGER, PICK_PLUNGER, GO_CABINET, GroundAction("openobject", ("robot1", "cabinet_1")), PUT_PLUNGER]
    assert _check(hp, opened) == "valid"


def test_pickup_with_a_full_hand_is_not_applicable() -> None:
    hp = problem_from_scene(kitchen(), ONE_ROBOT)
    plan = [GroundAction("gotoobject", ("robot1", "knife_1")), GroundAction("gotoobject", ("robot1", "tomato_1")),
            GroundAction("pickupobject", ("robot1", "knife_1", "countertop_1", "mass-any")),
            GroundAction("sliceobject", ("robot1", "tomato_1", "knife_1", "kind-tomato", "kind-tomatosliced",
                                            "countertop_1")),
            GroundAction("pickupobject", ("robot1", "tomato_1", "countertop_1", "mass-any"))]
    message = _check(hp, plan)
    assert "robot1 is already holding something" in message, message
    assert _check(hp, plan[:4]) == "valid"


def test_microwave_must_be_closed_to_switch_on() -> None:
    hp = problem_from_scene(kitchen(), ONE_ROBOT)
    plan = [GroundAction("gotoobject", ("robot1", "microwave_1")),
            GroundAction("openobject-off", ("robot1", "microwave_1")),
            GroundAction("switchon", ("robot1", "microwave_1"))]
    assert "Microwave is open" in _check(hp, plan)


def test_a_robot_without_the_skill_cannot_slice() -> None:
    hp = problem_from_scene(kitchen(), NO_SLICER)
    plan = [GroundAction("gotoobject", ("robot1", "knife_1")), GroundAction("gotoobject", ("robot1", "tomato_1")),
            GroundAction("pickupobject", ("robot1", "knife_1", "countertop_1", "mass-any")),
            GroundAction("sliceobject", ("robot1", "tomato_1", "knife_1", "kind-tomato", "kind-tomatosliced",
                                         "countertop_1"))]
    assert "robot1 lacks the skill SliceObject" in _check(hp, plan)
    goal = with_goal(hp, (Literal(Atom("sliced", ("tomato_1",))),))
    assert PLANNERS["builtin"].solve(DOMAIN, goal.problem, timeout=30).status is PlanStatus.UNSOLVABLE


def test_a_weak_robot_cannot_lift_a_heavy_object_alone_but_two_can() -> None:
    hp = problem_from_scene(kitchen(), WEAK_PAIR)
    pot_class = next(a.args[1] for a in hp.problem.init if a.predicate == "mass-class" and a.args[0] == "pot_1")
    alone = [GroundAction("gotoobject", ("robot1", "pot_1")),
             GroundAction("pickupobject", ("robot1", "pot_1", "countertop_1", pot_class))]
    assert "robot1 cannot lift objects weighing" in _check(hp, alone)
    together = [GroundAction("gotoobject", ("robot1", "pot_1")), GroundAction("gotoobject", ("robot2", "pot_1")),
                GroundAction("pickupobject-together", ("robot1", "robot2", "pot_1", "countertop_1", pot_class))]
    assert _check(hp, together) == "valid"
    hp, plan = _solve(WEAK_PAIR, "PutObject(Pot, StoveBurner)")
    assert "pickupobject-together" in _names(plan) and "putobject-together-slot" in _names(plan)
    assert "pickupobject" not in _names(plan)


def test_an_unlimited_robot_lifts_the_heavy_pot_alone() -> None:
    _, plan = _solve(WEAK_AND_STRONG, "PutObject(Pot, StoveBurner)")
    picks = [a for a in plan if a.name.startswith("pickupobject")]
    assert [a.name for a in picks] == ["pickupobject"] and picks[0].args[0] == "strong"


def test_put_apple_in_closed_fridge_opens_it_first() -> None:
    _, plan = _solve(ONE_ROBOT, "PutObject(Apple, Fridge)")
    names = _names(plan)
    assert "openobject" in names and names.index("openobject") < names.index("putobject")


def test_sliced_bread_into_the_toaster_with_one_robot_puts_the_knife_down() -> None:
    _, plan = _solve(ONE_ROBOT, "PutObject(BreadSliced, Toaster)")
    names = _names(plan)
    slice_at = names.index("sliceobject")
    pick_bread = max(i for i, a in enumerate(plan) if a.name.startswith("pickupobject") and a.args[1] == "bread_1")
    assert slice_at < pick_bread  # the Toaster takes only slices
    releases = {"putobject", "drophandobject", "throwobject", "cleanobject-held"}
    assert any(n in releases for n in names[slice_at:pick_bread])


def test_sliced_lettuce_may_be_sliced_where_it_lies() -> None:
    _, plan = _solve(ONE_ROBOT, "PutObject(LettuceSliced, Plate)")
    assert "sliceobject" in _names(plan)


def test_cooking_a_potato_in_the_microwave_uses_bookkeeping_that_makes_no_step() -> None:
    scene = kitchen()
    hp = problem_from_scene(scene, ONE_ROBOT)
    hp = with_goal(hp, (Literal(Atom("cooked", ("potato_1",))),))
    result = PLANNERS["builtin"].solve(DOMAIN, hp.problem, timeout=30)
    assert result.status is PlanStatus.SOLVED, result.message
    assert _check(hp, result.plan) == "valid"
    cooking = [a for a in result.plan if a.name in ("cook", "cook-in-pan")]
    assert cooking and all(to_step(hp, a, 0) is None for a in cooking)
    if cooking[0].name == "cook":
        names = _names(result.plan)
        assert names.index("closeobject-container") < names.index("switchon") < names.index("cook")


@pytest.mark.parametrize("terminal", [
    "PutObject(Apple, Fridge); SwitchOff(LightSwitch)",
    "PutObject(BreadSliced, Toaster); SwitchOn(Toaster)",
    "PutObject(Mug, CoffeeMachine); SwitchOn(CoffeeMachine)",
    "CleanObject(Mug)",
    "BreakObject(Mug)",
])
def test_steps_round_trip_through_to_ground_action(terminal: str) -> None:
    hp, plan = _solve(DEFAULT_TEAM, terminal)
    task_state = hp.problem.init
    from scaleplan.planners.grounding import ground

    task = ground(DOMAIN, hp.problem)
    for action in plan:
        step = to_step(hp, action, 0)
        if step is not None and SKILL_OF[action.name] is not None and "together" not in action.name:
            assert to_ground_action(hp, step, task_state) == action
        task_state = task.apply(task_state, action)


def test_toast_goes_through_slices_in_the_toaster() -> None:
    scene = kitchen()
    hp = problem_from_scene(scene, ONE_ROBOT)
    hp = with_goal(hp, (Literal(Atom("cooked", ("bread_1",))),))
    result = PLANNERS["builtin"].solve(DOMAIN, hp.problem, timeout=30)
    assert result.status is PlanStatus.SOLVED, result.message
    names = _names(result.plan)
    assert "sliceobject" in names and ("cook" in names or "cook-in-pan" in names)
    assert not any(a.name == "cook" and a.args[1] == "microwave_1" for a in result.plan)


def test_skill_steps_replay_with_automatic_effects() -> None:
    """A skill-level schedule (as a model writes it) has no bookkeeping; automatic_actions supplies it."""
    from scaleplan.domains.household import automatic_actions
    from scaleplan.planners.grounding import ground
    from scaleplan.schedule import Step

    hp = problem_from_scene(kitchen(), ONE_ROBOT)
    hp = with_goal(hp, (Literal(Atom("cooked", ("potato_1",))), Literal(Atom("hot", ("potato_1",)))))
    task = ground(DOMAIN, hp.problem)
    skills = [("GoToObject", ("Potato",)), ("PickupObject", ("Potato",)), ("GoToObject", ("Microwave",)),
              ("OpenObject", ("Microwave",)), ("PutObject", ("Potato", "Microwave")),
              ("CloseObject", ("Microwave",)), ("SwitchOn", ("Microwave",))]
    state = hp.problem.init
    plan: list[GroundAction] = []
    for time, (skill, args) in enumerate(skills):
        action = to_ground_action(hp, Step(time, "robot1", skill, args), state)
        assert task.applicable(state, action), action
        state = task.apply(state, action)
        plan.append(action)
        for automatic in automatic_actions(hp, state):
            state = task.apply(state, automatic)
            plan.append(automatic)
    assert {a.name for a in automatic_actions(hp, state)} == set()
    assert [a.name for a in plan[-2:]] == ["cook", "heat"]
    assert _check(hp, plan) == "valid"
