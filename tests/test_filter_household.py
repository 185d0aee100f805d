"""Filtering on the household domain: small on built-in scenes, sufficient on generated ones.

Sufficiency is checked with the built-in planner (complete on these finite problems): whenever the
full problem is solvable, the filtered one is, and its plan replays on the full problem.
"""

from __future__ import annotations

import os

from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from scaleplan.domains import load_domain
from scaleplan.domains.household_problem import problem_from_scene
from scaleplan.domains.household_steps import goal_for, ground_terminal_action
from scaleplan.graph.filtering import filter_problem
from scaleplan.pddl.model import Atom, Literal, Problem
from scaleplan.planners.registry import PLANNERS, PlanStatus
from scaleplan.robots import DEFAULT_TEAM, SKILLS, Robot
from scaleplan.task import TerminalAction
from scaleplan.validator import validate_plan
from scaleplan.world.clutter import add_clutter
from scaleplan.world.library import load_scene
from scaleplan.world.scene import Scene, SceneObject

DOMAIN = load_domain("household")
PLANNER = PLANNERS["builtin"]


def _with_goal(problem: Problem, goal: tuple[Literal, ...]) -> Problem:
    return Problem(problem.name, problem.domain_name, problem.objects, problem.init, goal)


def test_kitchen_put_apple_in_fridge_and_switch_off_light() -> None:
    scene = add_clutter(load_scene("kitchen"), 200, seed=1)
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    terminal = [
        ground_terminal_action(hp, scene, TerminalAction.parse_many(s)[0])
        for s in ("PutObject(Apple, Fridge)", "SwitchOff(LightSwitch)")
    ]
    goal = goal_for(hp, terminal)
    f = filter_problem(DOMAIN, hp.problem, terminal, goal)
    apple, fridge = terminal[0].args[1], terminal[0].args[2]
    assert {apple, fridge, terminal[1].args[1], "robot1"} <= set(f.relevant_objects)
    start = next(a.args[1] for a in hp.problem.init if a.predicate == "in" and a.args[0] == apple)
    assert start in f.relevant_objects  # the receptacle the apple starts in
    assert f.object_ratio < 0.1
    assert {"gotoobject", "pickupobject", "putobject", "openobject", "switchoff"} <= set(f.kept_actions)
    assert not {"sliceobject", "cook", "wash", "breakobject"} & set(f.kept_actions)
    result = PLANNER.solve(f.domain, f.problem, timeout=30)
    assert result.status is PlanStatus.SOLVED
    assert validate_plan(DOMAIN, _with_goal(hp.problem, goal), result.plan).valid


def test_slicing_keeps_a_knife() -> None:
    scene = load_scene("kitchen")
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    tomato = next(o.name for o in hp.problem.objects if o.name.startswith("tomato"))
    f = filter_problem(DOMAIN, hp.problem, [], (Literal(Atom("sliced", (tomato,))),))
    slicers = {a.args[0] for a in hp.problem.init if a.predicate == "slicer"}
    assert slicers & set(f.relevant_objects)
    assert "sliceobject" in f.kept_actions
    result = PLANNER.solve(f.domain, f.problem, timeout=30)
    assert result.status is PlanStatus.SOLVED
    assert validate_plan(DOMAIN, _with_goal(hp.problem, f.problem.goal), result.plan).valid


RECEPTACLES = [
    "Fridge",
    "Drawer",
    "Cabinet",
    "Microwave",
    "SinkBasin",
    "Toaster",
    "CoffeeMachine",
    "Bowl",
    "StoveBurner",
    "GarbageCan",
]
OPENABLE = {"Fridge", "Drawer", "Cabinet", "Microwave"}
ITEMS = ["Apple", "Tomato", "Knife", "Bread", "Mug", "Egg", "Potato", "Pan", "Plate", "ButterKnife"]
NESTING = {"Pan", "Plate", "Mug"}
DEVICES = ["LightSwitch", "Faucet", "StoveKnob"]


@st.composite
def scenes(draw: st.DrawFn) -> Scene:
    objects = [SceneObject("CounterTop|1", "CounterTop", (0.0, 0.9, 0.0))]
    for i, kind in enumerate(draw(st.lists(st.sampled_from(RECEPTACLES), min_size=1, max_size=3, unique=True))):
        parent = "CounterTop|1" if kind in {"Toaster", "CoffeeMachine", "Microwave", "Bowl"} else None
        objects.append(
            SceneObject(
                f"{kind}|1",
                kind,
                (float(i + 1), 0.5, 0.0),
                parent=parent,
                openable=kind in OPENABLE,
                is_open=kind in OPENABLE and draw(st.booleans()),
                is_toggled=kind == "Microwave" and draw(st.booleans()),
            )
        )
    hosts = [o.object_id for o in objects]
    for i, kind in enumerate(draw(st.lists(st.sampled_from(ITEMS), min_size=1, max_size=4))):  # repeats: twins
        objects.append(
            SceneObject(
                f"{kind}|{i}",
                kind,
                (float(i), 1.0, 1.0),
                parent=draw(st.sampled_from(hosts)),
                mass=draw(st.sampled_from([0.2, 1.5, 5.0])),
            )
        )
        if kind in NESTING:
            hosts.append(f"{kind}|{i}")  # later items may start in or on it
    for kind in draw(st.lists(st.sampled_from(DEVICES), max_size=2, unique=True)):
        objects.append(SceneObject(f"{kind}|1", kind, (3.0, 1.2, 2.0), is_toggled=draw(st.booleans())))
    scene = Scene("generated", "kitchen", tuple(objects))
    return add_clutter(scene, draw(st.integers(0, 3)), seed=draw(st.integers(0, 100)))


def _goal_literals(draw: st.DrawFn, problem: Problem) -> tuple[Literal, ...]:
    names = sorted(o.name for o in problem.objects if o.type == "item")
    init = problem.init
    pickupable = sorted(n for n in names if Atom("pickupable", (n,)) in init)
    receptacles = sorted(n for n in names if Atom("receptacle", (n,)) in init)
    toggleable = sorted(n for n in names if Atom("toggleable", (n,)) in init)
    openable = sorted(n for n in names if Atom("openable", (n,)) in init)
    options: list[st.SearchStrategy[Literal]] = []
    if pickupable and receptacles:
        options.append(
            st.builds(
                lambda o, r: Literal(Atom("in", (o, r))), st.sampled_from(pickupable), st.sampled_from(receptacles)
            )
        )
    if pickupable:
        for predicate in ("sliced", "hot", "cold", "cleaned", "filled"):
            options.append(st.builds(lambda o, p=predicate: Literal(Atom(p, (o,))), st.sampled_from(pickupable)))
    if toggleable:
        options.append(
            st.builds(lambda o, b: Literal(Atom("toggled", (o,)), b), st.sampled_from(toggleable), st.booleans())
        )
    if openable:
        options.append(
            st.builds(lambda o, b: Literal(Atom("opened", (o,)), b), st.sampled_from(openable), st.booleans())
        )
    return tuple(sorted(set(draw(st.lists(st.one_of(options), min_size=1, max_size=2)))))


@settings(
    max_examples=int(os.environ.get("SCALEPLAN_EXAMPLES", "40")),
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)
@given(st.data())
def test_filtering_is_sufficient_on_generated_scenes(data: st.DataObject) -> None:
    scene = data.draw(scenes())
    team = data.draw(
        st.sampled_from(
            [
                (Robot("robot1", frozenset(SKILLS)),),
                (
                    Robot("robot1", frozenset(SKILLS), mass_capacity=1.0),
                    Robot("robot2", frozenset(SKILLS), mass_capacity=1.0),
                ),
            ]
        )
    )
    full = problem_from_scene(scene, team).problem
    goal = data.draw(st.composite(lambda draw: _goal_literals(draw, full))())
    full = _with_goal(full, goal)
    f = filter_problem(DOMAIN, full, [], goal)
    added = {atom.predicate for a in f.domain.actions for atom in a.add_effects}
    initial = {atom.predicate for atom in f.problem.init}
    for action in f.domain.actions:  # closure: every kept precondition can be supplied
        assert all(lit.atom.predicate in added | initial for lit in action.preconditions if lit.positive), action.name
    assert f.problem.init <= full.init
    full_result = PLANNER.solve(DOMAIN, full, timeout=10)
    filtered_result = PLANNER.solve(f.domain, f.problem, timeout=20)
    event(f"full {full_result.status.value}, filtered {filtered_result.status.value}")
    event(f"|O_fil|/|O| {'< 0.5' if f.object_ratio < 0.5 else '>= 0.5'}")
    if filtered_result.status is PlanStatus.SOLVED:
        check = validate_plan(DOMAIN, full, filtered_result.plan)
        assert check.valid, check.message
    if full_result.status is PlanStatus.SOLVED:
        assert filtered_result.status is PlanStatus.SOLVED, (
            f"goal {[str(g) for g in goal]}: full plan {[str(a) for a in full_result.plan]} "
            f"but filtered: {filtered_result.message}; kept {f.relevant_objects}"
        )


def test_interchangeable_tools_are_fetched_once() -> None:
    """A cluttered kitchen has many butter knives on the same counters: one per group is enough."""
    scene = add_clutter(load_scene("kitchen"), 2000, seed=0)
    hp = problem_from_scene(scene, DEFAULT_TEAM)
    actions = TerminalAction.parse_many("SliceObject(Tomato); PutObject(TomatoSliced, Plate)")
    terminal = [ground_terminal_action(hp, scene, a) for a in actions]
    goal = goal_for(hp, terminal)
    f = filter_problem(DOMAIN, hp.problem, terminal, goal)
    slicers = {a.args[0] for a in hp.problem.init if a.predicate == "slicer"}
    kept = slicers & set(f.relevant_objects)
    assert kept and len(kept) < len(slicers) / 4
    assert {r.name for r in DEFAULT_TEAM} <= set(f.relevant_objects)  # the actor stays open: every robot
    result = PLANNER.solve(f.domain, f.problem, timeout=60)
    assert result.status is PlanStatus.SOLVED
    assert validate_plan(DOMAIN, _with_goal(hp.problem, goal), result.plan).valid


def test_interchangeable_robots_need_the_same_objects_and_actions() -> None:
    """Repeating the team's robot kinds adds the new robots and nothing else (the filter searches one robot of
    each group of interchangeable robots; a symmetry of the problem says the others need the same)."""
    scene = load_scene("kitchen")
    terminal_text = "PutObject(Apple, Fridge); SliceObject(Tomato)"
    results = []
    for size in (3, 9):
        team = tuple(Robot(f"robot{i + 1}", DEFAULT_TEAM[i % 3].skills, DEFAULT_TEAM[i % 3].mass_capacity)
                     for i in range(size))
        hp = problem_from_scene(scene, team)
        terminal = [ground_terminal_action(hp, scene, a) for a in TerminalAction.parse_many(terminal_text)]
        results.append(filter_problem(DOMAIN, hp.problem, terminal, goal_for(hp, terminal)))
    small, large = results
    extra = {f"robot{i}" for i in range(4, 10)}
    assert set(large.relevant_objects) == set(small.relevant_objects) | extra
    assert large.kept_actions == small.kept_actions
