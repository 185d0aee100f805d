"""The validator on the household domain: parallel robots, conflicts and failures in the domain's words."""

from __future__ import annotations

from scaleplan.domains import load_domain
from scaleplan.domains.household import describe, goal_for, ground_terminal_action, problem_from_scene, with_goal
from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Literal
from scaleplan.planners.registry import PLANNERS
from scaleplan.robots import DEFAULT_TEAM
from scaleplan.task import TerminalAction
from scaleplan.validator import ValidationStatus, robot_arguments, validate_plan, validate_schedule
from scaleplan.world.library import load_scene


def test_household_schedule_conflicts_and_words() -> None:
    domain = load_domain("household")
    scene = load_scene("kitchen")
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    put = ground_terminal_action(hp, scene, TerminalAction.parse("PutObject(Apple, Fridge)"))
    hp = with_goal(hp, goal_for(hp, [put]))
    plan = PLANNERS["builtin"].solve(domain, hp.problem).plan
    robot_of = robot_arguments(domain, hp.problem)
    pickup = next(a for a in plan if a.name == "pickupobject")
    apple = pickup.args[1]

    def words(literal: Literal) -> str:
        return describe(hp, literal)

    def as_robot(action: GroundAction, robot: str) -> GroundAction:
        return GroundAction(action.name, (robot, *action.args[1:]))

    both_go = [(0, GroundAction("gotoobject", ("robot1", apple))), (0, GroundAction("gotoobject", ("robot2", apple)))]
    conflict = validate_schedule(domain, hp.problem, both_go, robot_of, words)
    assert conflict.status is ValidationStatus.CONFLICT and f"use {apple} at the same time" in conflict.message
    both_pick = [*both_go, (1, as_robot(pickup, "robot1")), (1, as_robot(pickup, "robot2"))]
    result = validate_schedule(domain, hp.problem, both_pick, robot_of, words, share_actions={"gotoobject"})
    assert result.status is ValidationStatus.CONFLICT and result.failed_index == 1

    # The planner's plan, put down step by step as a schedule, is valid; without its openobject it is not.
    assert validate_schedule(domain, hp.problem, list(enumerate(plan)), robot_of, words).valid
    closed = validate_plan(domain, hp.problem, [a for a in plan if a.name != "openobject"], words)
    assert closed.status is ValidationStatus.PRECONDITION
    assert closed.message.endswith(": Fridge is closed")


def test_bookkeeping_objects_may_be_shared_by_parallel_actions() -> None:
    from scaleplan.domains.household import shared_objects
    from scaleplan.world.scene import Scene, SceneObject

    scene = Scene("two-apples", "kitchen", (
        SceneObject("CounterTop|1", "CounterTop"),
        SceneObject("Apple|1", "Apple", parent="CounterTop|1", mass=0.2),
        SceneObject("Apple|2", "Apple", parent="CounterTop|1", mass=0.2),
    ))
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    domain = load_domain("household")
    a1, a2 = hp.pddl_names["Apple|1"], hp.pddl_names["Apple|2"]
    top = hp.pddl_names["CounterTop|1"]
    timed = [(0, GroundAction("gotoobject", ("robot1", a1))), (0, GroundAction("gotoobject", ("robot2", a2))),
             (1, GroundAction("pickupobject", ("robot1", a1, top, "mass-1"))),
             (1, GroundAction("pickupobject", ("robot2", a2, top, "mass-1")))]
    strict = validate_schedule(domain, hp.problem, timed, robot_arguments(domain, hp.problem))
    assert strict.status is ValidationStatus.CONFLICT
    shared = validate_schedule(domain, hp.problem, timed, robot_arguments(domain, hp.problem),
                               share_objects=shared_objects(hp) | {top})
    assert shared.valid, shared.message  # the problem has no goal: every step going through is all it asks
