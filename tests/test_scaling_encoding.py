"""What makes the household problem scale: task-scoped destinations, coalition schemas only where needed,
one grounding per job with robots masked, one plan per class of interchangeable robots."""

from __future__ import annotations

import re
from dataclasses import replace

import pytest

from domain_scenes import WEAK_PAIR, kitchen
from scaleplan.domains import load_domain
from scaleplan.domains.household import (
    goal_for,
    ground_terminal_action,
    problem_from_scene,
    scoped_to_task,
    with_goal,
)
from scaleplan.graph.filtering import filter_problem
from scaleplan.pddl.ground import apply_all
from scaleplan.pddl.model import Atom, Literal
from scaleplan.pipeline.decompose import plan_options
from scaleplan.pipeline.outcome import Subtask
from scaleplan.pipeline.subplans import SubtaskSolver, solve_subtask
from scaleplan.planners.grounding import ground
from scaleplan.planners.reachability import supported_schemas
from scaleplan.robots import DEFAULT_TEAM, Robot
from scaleplan.task import TerminalAction
from scaleplan.validator import validate_plan
from scaleplan.world.clutter import add_clutter

DOMAIN = load_domain("household")
COALITION = {"pickupobject-together", "putobject-together"}


def _task(team: tuple[Robot, ...], text: str, clutter: int = 0):  # type: ignore[no-untyped-def]
    scene = add_clutter(kitchen(), clutter, seed=0) if clutter else kitchen()
    hp = problem_from_scene(scene, team)
    terminal = [ground_terminal_action(hp, scene, a) for a in TerminalAction.parse_many(text)]
    hp = with_goal(hp, goal_for(hp, terminal))
    named = {a for t in terminal for a in t.args} | {a for lit in hp.problem.goal for a in lit.atom.args}
    return scoped_to_task(hp, named), terminal


def test_ground_operators_grow_linearly_in_clutter_once_scoped() -> None:
    counts = []
    for n in (0, 40, 80):
        hp, _ = _task(DEFAULT_TEAM, "PutObject(Apple, Fridge)", n)
        counts.append(len(ground(supported_schemas(DOMAIN, hp.problem), hp.problem).operators))
    assert counts[2] - counts[1] == pytest.approx(counts[1] - counts[0], rel=0.25)
    assert (counts[2] - counts[0]) / 80 < 150  # per clutter object; every portable pair would be hundreds


def test_scoping_keeps_fixed_receptacles_and_named_portable_ones() -> None:
    hp, _ = _task(DEFAULT_TEAM, "PutObject(Apple, Plate)")
    destinations = {a.args[0] for a in hp.problem.init if a.predicate == "destination"}
    assert {"plate_1", "fridge_1", "countertop_1", "sinkbasin_1"} <= destinations
    assert "mug_1" not in destinations and "pan_1" not in destinations
    fresh = problem_from_scene(kitchen(), DEFAULT_TEAM)
    cooking = scoped_to_task(with_goal(fresh, (Literal(Atom("cooked", ("potato_1",))),)), ())
    assert "pan_1" in {a.args[0] for a in cooking.problem.init if a.predicate == "destination"}


def test_coalition_schemas_only_when_some_object_needs_a_pair() -> None:
    hp, _ = _task(DEFAULT_TEAM, "PutObject(Apple, Fridge)")
    assert not {a.name for a in supported_schemas(DOMAIN, hp.problem).actions} & COALITION
    heavy, _ = _task(WEAK_PAIR, "PutObject(Pot, StoveBurner)")
    assert {a.name for a in supported_schemas(DOMAIN, heavy.problem).actions} >= COALITION


def test_masked_solver_gives_the_plans_of_the_regrounded_problem() -> None:
    hp, terminal = _task(DEFAULT_TEAM, "PutObject(Apple, Fridge); SliceObject(Tomato); SwitchOn(LightSwitch)")
    filtered = filter_problem(DOMAIN, hp.problem, terminal, hp.problem.goal)
    robots = ["robot1", "robot2", "robot3"]
    solver = SubtaskSolver(filtered.domain, filtered.problem, robots)
    state = filtered.problem.init
    for lit in hp.problem.goal:
        for group in (["robot1"], ["robot2"], ["robot3"], ["robot2", "robot3"]):
            masked = solver.solve(state, group, (lit,))
            regrounded = solve_subtask(filtered.domain, filtered.problem, state, group, robots, (lit,))
            assert (masked.status, masked.plan) == (regrounded.status, regrounded.plan)
        best = solver.solve(state, robots, (lit,))
        state = apply_all(filtered.domain, state, best.plan)  # later calls start from a later state
    assert not solver.solve(filtered.problem.init, ["robot1"], (Literal(Atom("sliced", ("apple_1",))),)).solved


def test_each_call_is_searched_on_what_its_goal_needs() -> None:
    hp, terminal = _task(DEFAULT_TEAM, "PutObject(Apple, Fridge); SliceObject(Tomato); SwitchOn(LightSwitch)")
    filtered = filter_problem(DOMAIN, hp.problem, terminal, hp.problem.goal)
    whole = len(ground(filtered.domain, filtered.problem).operators)
    solver = SubtaskSolver(filtered.domain, filtered.problem, ["robot1", "robot2", "robot3"])
    for lit in hp.problem.goal:
        found = solver.solve(filtered.problem.init, ["robot1", "robot2", "robot3"], (lit,))
        searched = int(re.search(r"(\d+) ground actions", found.message).group(1))  # type: ignore[union-attr]
        assert found.solved and searched < whole  # one goal's objects, not the three goals'
        sub = replace(hp.problem, goal=(lit,))
        assert validate_plan(DOMAIN, sub, found.plan).valid  # and a plan of the whole problem


def test_interchangeable_robots_are_planned_once_and_every_member_gets_a_valid_plan() -> None:
    team = tuple(Robot(f"robot{i + 1}", DEFAULT_TEAM[i % 3].skills, DEFAULT_TEAM[i % 3].mass_capacity)
                 for i in range(6))
    hp, terminal = _task(team, "PutObject(Apple, Fridge)")
    filtered = filter_problem(DOMAIN, hp.problem, terminal, hp.problem.goal)
    calls: list[tuple[str, ...]] = []
    solver = SubtaskSolver(filtered.domain, filtered.problem, [r.name for r in team])
    solve = solver.solve

    def counting(state, robots, goal):  # type: ignore[no-untyped-def]
        calls.append(tuple(robots))
        return solve(state, robots, goal)

    solver.solve = counting  # type: ignore[method-assign]
    subtask = Subtask("s1", "apple in fridge", tuple(terminal), hp.problem.goal)
    found = plan_options(filtered, hp, team, subtask, filtered.problem.init, planner="builtin", timeout=30,
                         solver=solver)
    assert len(calls) == 3  # three kinds of robot, six robots
    assert sorted(robots for robots, _ in found.plans) == [(f"robot{i}",) for i in range(1, 7)]
    for robots, plan in found.plans:
        assert {x for a in plan for x in a.args if x.startswith("robot")} == {robots[0]}  # renamed throughout
        assert validate_plan(DOMAIN, hp.problem, plan).valid


def test_a_pair_plan_renamed_onto_another_pair_keeps_joint_lifts_valid() -> None:
    # names whose order differs from the team's (robot10 sorts before robot2): joint-lift facts name pairs in
    # name order, and a plan found for one pair of weak robots is renamed onto the others of the same class
    weak = WEAK_PAIR[0]
    team = tuple(Robot(name, weak.skills, weak.mass_capacity) for name in ("robot2", "robot10", "robot3"))
    hp, terminal = _task(team, "PutObject(Pot, StoveBurner)")
    filtered = filter_problem(DOMAIN, hp.problem, terminal, hp.problem.goal)
    subtask = Subtask("s1", "pot on the burner", tuple(terminal), hp.problem.goal)
    found = plan_options(filtered, hp, team, subtask, filtered.problem.init, planner="builtin", timeout=30)
    assert len(found.plans) == 3  # every pair
    for robots, plan in found.plans:
        assert any(a.name == "pickupobject-together" for a in plan), robots
        assert validate_plan(DOMAIN, hp.problem, plan).valid, (robots, plan)
