"""Filtering on small non-household domains: the paper's example, blocks world (sufficiency), closure."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from scaleplan.errors import InputError, UnknownObjectError
from scaleplan.graph.filtering import filter_problem, goal_from_terminal
from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Atom, Literal, Problem, TypedName
from scaleplan.pddl.parse import parse_domain, parse_problem, read_domain
from scaleplan.pddl.write import domain_to_pddl, problem_to_pddl
from scaleplan.planners.registry import PLANNERS, PlanStatus
from scaleplan.validator import validate_plan

FIXTURES = Path(__file__).parent / "fixtures" / "pddl"
KITCHEN = read_domain(FIXTURES / "kitchen.pddl")
BLOCKS = read_domain(FIXTURES / "blocks.pddl")
PLANNER = PLANNERS["builtin"]

KITCHEN_PROBLEM = parse_problem(
    """(define (problem salad) (:domain kitchen)
      (:objects bot1 bot2 - robot knife1 knife2 - knife tom1 tom2 - tomato plate1 plate2 - plate
                counter table - location)
      (:init (hand-empty bot1) (hand-empty bot2) (at bot1 counter) (on knife1 counter) (on knife2 table)
             (clean plate1))
      (:goal (and (on tom1 plate1))))""",
    KITCHEN,
)


def test_paper_example_keeps_knife_and_its_location() -> None:
    terminal = [GroundAction("place", ("?r", "tom1", "plate1"))]
    f = filter_problem(KITCHEN, KITCHEN_PROBLEM, terminal)
    assert set(f.kept_actions) == {"move", "pickup", "place", "slice"}
    assert {"tom1", "plate1", "knife1", "counter"} <= set(f.relevant_objects)
    assert not {"tom2", "plate2"} & set(f.relevant_objects)
    assert f.graph_actions == ("move", "pickup", "place", "slice")
    # the filtered problem is ordinary PDDL
    again = parse_problem(problem_to_pddl(f.problem), parse_domain(domain_to_pddl(f.domain)))
    assert again == f.problem
    result = PLANNER.solve(f.domain, f.problem, timeout=30)
    assert result.status is PlanStatus.SOLVED
    assert validate_plan(KITCHEN, KITCHEN_PROBLEM, result.plan).valid


def test_goal_from_terminal_skips_open_arguments() -> None:
    terminal = [GroundAction("pickup", ("?r", "knife1", "counter"))]
    assert goal_from_terminal(KITCHEN, terminal) == ()
    assert goal_from_terminal(KITCHEN, [GroundAction("slice", ("?r", "knife1", "tom1"))]) == (
        Literal(Atom("sliced", ("tom1",))),
    )


def test_bad_terminal_actions() -> None:
    with pytest.raises(InputError, match="not an action"):
        filter_problem(KITCHEN, KITCHEN_PROBLEM, [GroundAction("fly", ("bot1",))])
    with pytest.raises(InputError, match="takes 3 arguments"):
        filter_problem(KITCHEN, KITCHEN_PROBLEM, [GroundAction("place", ("bot1",))])
    with pytest.raises(UnknownObjectError, match="banana"):
        filter_problem(KITCHEN, KITCHEN_PROBLEM, [GroundAction("place", ("?r", "banana", "plate1"))])
    with pytest.raises(InputError, match="not a tomato"):
        filter_problem(KITCHEN, KITCHEN_PROBLEM, [GroundAction("place", ("?r", "plate1", "plate1"))])


@st.composite
def blocks_problems(draw: st.DrawFn) -> Problem:
    n = draw(st.integers(2, 5))
    names = [f"b{i}" for i in range(n)]
    order = draw(st.permutations(names))
    init = {Atom("handempty")}
    below: str | None = None
    for name in order:  # random towers
        if below is None or draw(st.booleans()):
            init.add(Atom("ontable", (name,)))
        else:
            init.add(Atom("on", (name, below)))
        below = name
    for name in names:
        if not any(a.predicate == "on" and a.args[1] == name for a in init):
            init.add(Atom("clear", (name,)))
    goal = set()
    for _ in range(draw(st.integers(1, 2))):
        x, y = draw(st.sampled_from([(a, b) for a in names for b in names if a != b]))
        goal.add(Literal(Atom("on", (x, y))))
    if draw(st.booleans()):
        goal.add(Literal(Atom("clear", (draw(st.sampled_from(names)),))))
    objects = tuple(TypedName(n, "block") for n in names)
    return Problem("gen", "blocks", objects, frozenset(init), tuple(sorted(goal)))


@settings(max_examples=80, deadline=None)
@given(blocks_problems())
def test_blocks_filtering_is_sufficient(problem: Problem) -> None:
    f = filter_problem(BLOCKS, problem, [])
    full = PLANNER.solve(BLOCKS, problem, timeout=20)
    filtered = PLANNER.solve(f.domain, f.problem, timeout=20)
    if filtered.status is PlanStatus.SOLVED:
        assert validate_plan(BLOCKS, problem, filtered.plan).valid
    if full.status is PlanStatus.SOLVED:
        assert filtered.status is PlanStatus.SOLVED, f"kept {f.relevant_objects}: {filtered.message}"


@settings(max_examples=80, deadline=None)
@given(blocks_problems())
def test_kept_actions_are_closed(problem: Problem) -> None:
    """Every fluent precondition of a kept schema is true initially or added by a kept schema."""
    f = filter_problem(BLOCKS, problem, [])
    added = {atom.predicate for a in f.domain.actions for atom in a.add_effects}
    initial = {atom.predicate for atom in f.problem.init}
    for action in f.domain.actions:
        for lit in action.preconditions:
            if lit.positive:
                assert lit.atom.predicate in added | initial, f"{action.name} needs {lit}"
    assert set(f.relevant_objects) <= {o.name for o in problem.objects}
    assert f.problem.init <= problem.init
