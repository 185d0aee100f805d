"""Planners: every registry entry on small tasks, each returned plan replayed by the validator; grounding."""

from __future__ import annotations

import pytest

from planning_cases import BLOCKS, KITCHEN, case, cases
from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Atom, Literal
from scaleplan.pddl.parse import parse_domain, parse_problem
from scaleplan.planners.grounding import ground
from scaleplan.planners.registry import PLANNERS, PlanStatus
from scaleplan.validator import validate_plan

CASES = cases()


@pytest.mark.parametrize("planner_name", sorted(PLANNERS))
@pytest.mark.parametrize("task", CASES, ids=[c.name for c in CASES])
def test_every_planner_plan_replays(planner_name: str, task) -> None:  # type: ignore[no-untyped-def]
    result = PLANNERS[planner_name].solve(task.domain, task.problem, timeout=30)
    if not task.solvable:
        assert result.status is PlanStatus.UNSOLVABLE, result.message
        assert result.plan == ()
        return
    assert result.status is PlanStatus.SOLVED, result.message
    check = validate_plan(task.domain, task.problem, result.plan)
    assert check.valid, check.message
    if task.name == "done":
        assert result.plan == ()


@pytest.mark.parametrize("name", ["sussman", "tower5", "kitchen-store"])
def test_astar_plans_are_shortest(name: str) -> None:
    # Shortest lengths by hand: Sussman anomaly 6; a 5-tower from the table 8 (4 x pick-up + stack);
    # kitchen 9: robot2 carries bread then apple (pickup, goto, place, pickup, goto, put-in = 6) while
    # robot1 goes to the fridge, opens and closes it (3). fd-lmcut (optimal) also finds 9.
    expected = {"sussman": 6, "tower5": 8, "kitchen-store": 9}[name]
    task = case(name)
    result = PLANNERS["builtin-astar"].solve(task.domain, task.problem)
    assert len(result.plan) == expected


def test_builtin_is_deterministic() -> None:
    task = case("kitchen-store")
    first = PLANNERS["builtin"].solve(task.domain, task.problem).plan
    assert all(PLANNERS["builtin"].solve(task.domain, task.problem).plan == first for _ in range(3))


def test_builtin_timeout() -> None:
    task = case("tower5")
    result = PLANNERS["builtin"].solve(task.domain, task.problem, timeout=0.0)
    assert result.status is PlanStatus.TIMEOUT
    assert "deadline" in result.message


def test_unreachable_goal_is_named() -> None:
    task = case("kitchen-stuck")
    result = PLANNERS["builtin"].solve(task.domain, task.problem)
    assert result.status is PlanStatus.UNSOLVABLE
    assert "(in apple fridge)" in result.message


# ------------------------------------------------------------------------------------------------ grounding
def test_ground_action_text_round_trip() -> None:
    action = GroundAction("pickupobject", ("robot1", "apple_1"))
    assert str(action) == "(pickupobject robot1 apple_1)"
    assert GroundAction.parse(str(action)) == action
    assert GroundAction.parse("(NoArgs)") == GroundAction("noargs")
    for junk in ("pickup robot1", "()", "(a (b))", ""):
        with pytest.raises(ValueError):
            GroundAction.parse(junk)
    assert sorted([GroundAction("b"), GroundAction("a", ("z",))]) == [GroundAction("a", ("z",)), GroundAction("b")]


def test_grounding_prunes_types_equality_statics_and_unreachable() -> None:
    task = case("kitchen-store")
    ground_task = ground(task.domain, task.problem)
    actions = {op.action for op in ground_task.operators}
    # goto never goes from a place to itself (not (= ?from ?to)).
    assert not any(a.name == "goto" and a.args[1] == a.args[2] for a in actions)
    # type-correct: only robots move; the fridge is a place (via container), so robots may go there.
    assert all(a.args[0] in {"robot1", "robot2"} for a in actions)
    assert GroundAction("goto", ("robot1", "table", "fridge")) in actions
    # open only applies to containers.
    assert {a.args[1] for a in actions if a.name == "open"} == {"fridge"}
    # an item is a place too, but (not (= ?i ?p)) keeps it from being placed on itself.
    assert all(a.args[1] != a.args[2] for a in actions if a.name == "place")
    assert GroundAction("place", ("robot1", "apple", "bread")) in actions
    # static predicates (pickupable, needs-open) are gone from the operators.
    for op in ground_task.operators:
        assert all(atom.predicate not in {"pickupable", "needs-open"} for atom in op.pre_pos | op.pre_neg)


def test_grounding_drops_actions_unreachable_from_init() -> None:
    domain = parse_domain(KITCHEN)
    problem = parse_problem(
        """(define (problem p) (:domain kitchen)
             (:objects robot1 - robot table - place apple - item fridge - fridge)
             (:init (at robot1 table) (on apple table))
             (:goal (and (at robot1 fridge))))""",
        domain,
    )
    names = {op.action.name for op in ground(domain, problem).operators}
    # apple is not pickupable: no pickup, hence no place/put-in either.
    assert names == {"goto", "open", "close"}


def test_grounding_is_deterministic_and_sorted() -> None:
    task = case("tower5")
    first = ground(task.domain, task.problem)
    again = ground(task.domain, task.problem)
    assert first.operators == again.operators
    assert [op.action for op in first.operators] == sorted(op.action for op in first.operators)


def test_ground_task_apply_and_goal() -> None:
    domain = parse_domain(BLOCKS)
    problem = parse_problem(
        """(define (problem p) (:domain blocks) (:objects a b - block)
             (:init (clear a) (clear b) (ontable a) (ontable b) (handempty)) (:goal (and (on a b))))""",
        domain,
    )
    task = ground(domain, problem)
    state = task.init
    pick, stack = GroundAction("pick-up", ("a",)), GroundAction("stack", ("a", "b"))
    assert task.applicable(state, pick) and not task.applicable(state, stack)
    state = task.apply(state, pick)
    assert Atom("holding", ("a",)) in state and Atom("handempty") not in state
    state = task.apply(state, stack)
    assert task.is_goal(state)
    with pytest.raises(KeyError):
        task.apply(state, GroundAction("fly", ("a",)))
    assert task.operator(GroundAction("stack", ("a", "a"))) is not None  # legal in this domain (no equality)
    assert task.goal_pos == frozenset({Atom("on", ("a", "b"))})
    assert Literal(Atom("on", ("a", "b"))) in problem.goal
