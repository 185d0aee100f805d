"""Allocation: dependencies respected, coalitions occupy all members, exact search is optimal."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from scaleplan.errors import PlanningError
from scaleplan.pipeline import allocate as allocation
from scaleplan.pipeline.allocate import AllocationTask, Option, allocate, dependency_order

TEAM = ("robot1", "robot2", "robot3")


def test_independent_subtasks_run_in_parallel() -> None:
    tasks = (AllocationTask("a"), AllocationTask("b"), AllocationTask("c"))
    options = {t.id: tuple(Option((r,), 3) for r in TEAM) for t in tasks}
    result = allocate(tasks, options, TEAM)
    assert result.makespan == 3
    assert len(result.robots_used) == 3


def test_dependent_subtask_prepares_beside_and_reaches_its_goal_after() -> None:
    tasks = (AllocationTask("slice"), AllocationTask("serve", depends_on=("slice",)))
    options = {"slice": (Option(("robot1",), 4),), "serve": (Option(("robot2",), 2),)}
    result = allocate(tasks, options, TEAM)
    assert result.start["serve"] == 0  # robot2 fetches the plate while robot1 slices
    assert result.makespan == 5  # and serves the step after the slicing ends
    # a free robot is worth more than the one that just finished (4 + 4 = 8): "first A, then B" in 5
    options = {"slice": (Option(("robot1",), 4),), "serve": (Option(("robot1",), 4), Option(("robot2",), 4))}
    result = allocate(tasks, options, TEAM)
    assert result.assignment["serve"].robots == ("robot2",) and result.makespan == 5


def test_coalition_blocks_all_members() -> None:
    tasks = (AllocationTask("lift"), AllocationTask("switch"))
    options = {
        "lift": (Option(("robot1", "robot2"), 3),),
        "switch": (Option(("robot1",), 2), Option(("robot3",), 5)),
    }
    result = allocate(tasks, options, TEAM)
    # robot1 is busy lifting until 3, so switching with it ends at 5, same as robot3 from 0;
    # the tie goes to fewer robots in total.
    assert result.makespan == 5
    assert result.assignment["switch"].robots == ("robot1",)


def test_no_option_names_the_subtask() -> None:
    with pytest.raises(PlanningError, match="heavy"):
        allocate((AllocationTask("heavy"),), {"heavy": ()}, TEAM)


def test_cycle_and_unknown_dependency_are_errors() -> None:
    with pytest.raises(PlanningError, match="cycle"):
        dependency_order((AllocationTask("a", ("b",)), AllocationTask("b", ("a",))))
    with pytest.raises(PlanningError, match="unknown"):
        dependency_order((AllocationTask("a", ("zzz",)),))


def test_a_time_limit_returns_the_best_found_with_its_gap(monkeypatch: pytest.MonkeyPatch) -> None:
    tasks = tuple(AllocationTask(f"t{i}") for i in range(12))
    options = {t.id: tuple(Option((r,), 2 + (i + j) % 3) for j, r in enumerate(TEAM)) for i, t in enumerate(tasks)}
    stopped = allocate(tasks, options, TEAM, time_limit=0.0)
    assert not stopped.exact and stopped.lower_bound <= stopped.makespan
    assert stopped.gap == (stopped.makespan - stopped.lower_bound) / stopped.makespan
    finished = allocate(tasks, options, TEAM, time_limit=30.0)
    assert finished.exact and finished.gap == 0.0
    assert stopped.lower_bound <= finished.makespan <= stopped.makespan


def test_the_root_bound_counts_subtasks_as_indivisible() -> None:
    # 16 subtasks of 4 steps on 3 robots: some robot does 6 of them, so 24, not the workload bound 64 / 3 -> 22
    tasks = tuple(AllocationTask(f"t{i}") for i in range(16))
    options = {t.id: tuple(Option((r,), 4) for r in TEAM) for t in tasks}
    stopped = allocate(tasks, options, TEAM, time_limit=0.0)
    assert stopped.makespan == 24 and stopped.lower_bound == 24 and stopped.gap == 0.0


def test_interchangeable_robots_scale_past_the_old_enumeration_cliff() -> None:
    team = tuple(f"r{i}" for i in range(30))
    tasks = tuple(AllocationTask(f"t{i}", (f"t{i - 1}",) if i % 4 == 3 else ()) for i in range(24))
    options = {t.id: tuple(Option((r,), 3 + i % 2) for r in team) for i, t in enumerate(tasks)}
    result = allocate(tasks, options, team, time_limit=30.0)
    assert result.exact  # 30^24 assignments; the robots are one class, so a handful of choices per subtask
    assert result.makespan == 4  # t3 (4) prepares beside t2 (3) and ends the step after it


def test_symmetry_is_only_assumed_where_options_say_so() -> None:
    tasks = (AllocationTask("a"), AllocationTask("b"))
    options = {"a": (Option(("robot1",), 2), Option(("robot2",), 2)),
               "b": (Option(("robot1",), 2), Option(("robot2",), 9))}
    result = allocate(tasks, options, TEAM)
    assert result.makespan == 2 and result.assignment["a"].robots == ("robot2",)


@st.composite
def problems(draw: st.DrawFn) -> tuple[tuple[AllocationTask, ...], dict[str, tuple[Option, ...]]]:
    n = draw(st.integers(1, 5))
    tasks = []
    for i in range(n):
        deps = tuple(f"t{j}" for j in range(i) if draw(st.booleans()))
        tasks.append(AllocationTask(f"t{i}", deps))
    options = {}
    for t in tasks:
        robots = draw(st.lists(st.sampled_from(TEAM), min_size=1, max_size=3, unique=True))
        made = [Option((r,), draw(st.integers(0, 6))) for r in robots]
        if draw(st.booleans()):
            made.append(Option(tuple(sorted(draw(st.sets(st.sampled_from(TEAM), min_size=2, max_size=2)))),
                               draw(st.integers(0, 6))))
        options[t.id] = tuple(made)
    return tuple(tasks), options


@settings(max_examples=100, deadline=None)
@given(problems())
def test_exact_matches_brute_force(problem: tuple[tuple[AllocationTask, ...], dict[str, tuple[Option, ...]]]) -> None:
    tasks, options = problem
    result = allocate(tasks, options, TEAM)
    ordered = dependency_order(tasks)
    rank = {r: i for i, r in enumerate(TEAM)}

    def key(combo: tuple[Option, ...]) -> tuple[object, ...]:
        used = len({r for o in combo for r in o.robots})
        prefs = tuple((len(o.robots), tuple(rank[r] for r in o.robots), o.duration) for o in combo)
        return (allocation._schedule(ordered, combo)[1], used, prefs)

    sort = {t.id: sorted(options[t.id], key=lambda o: (len(o.robots), tuple(rank[r] for r in o.robots), o.duration))
            for t in ordered}
    best = min(itertools.product(*(sort[t.id] for t in ordered)), key=key)
    # the same choice as trying every assignment, tie-breaks included
    assert result.exact and result.makespan == key(best)[0]
    assert tuple(result.assignment[t.id] for t in ordered) == best
    for t in tasks:
        for d in t.depends_on:
            # a dependent subtask may prepare beside its dependency, and reaches its goal after it
            after = result.start[d] + result.assignment[d].duration + min(result.assignment[t.id].duration, 1)
            assert result.makespan >= after
