"""Allocate subtasks to robots (paper §III-C): skills, carrying capacity, minimum makespan.

Each subtask comes with its *options*: the robots or coalitions that can do it and
how many time steps it takes them (found by the decompose stage, e.g. by planning
the subtask for that robot on the filtered problem). A coalition appears when no
single robot can lift an object or has every skill; the team then works on the
subtask together, all its members busy for its duration.

Subtasks run in dependency order (ties: the order given). For an assignment, each
subtask starts when all its robots are free and ends its duration later, but not
before the step after its dependencies end (integration lets a subtask fetch what it
needs while the one before it finishes; only reaching its goal waits: see
:func:`finish`); the makespan is the last end time. The best assignment (for that order) is found by
depth-first branch and bound: a greedy earliest-finish schedule is the first
incumbent, and a partial assignment is cut when a lower bound on its makespan (the
critical path of the rest with shortest options and current robot free times, the
remaining robot-time spread over the team, and the earliest time by which the robots
can finish that many indivisible subtasks) cannot beat it. Interchangeable robots
(swapping them maps every option set onto itself) that are free at the same time
are one choice, not several. Ties prefer fewer robots in total, then robots earlier
in the team (exactly as trying every assignment would), so results are deterministic.
Past ``time_limit`` seconds the best schedule found is returned with ``exact``
False and ``lower_bound`` the bound at the root, so ``gap`` says how far from
optimal it can be.

>>> subtasks = (AllocationTask("s1"), AllocationTask("s2"))
>>> options = {"s1": (Option(("robot1",), 4), Option(("robot2",), 5)),
...            "s2": (Option(("robot1",), 3), Option(("robot2",), 3))}
>>> a = allocate(subtasks, options, ("robot1", "robot2"))
>>> a.makespan, a.assignment["s1"].robots, a.assignment["s2"].robots, a.exact, a.gap
(4, ('robot1',), ('robot2',), True, 0.0)
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

from scaleplan.errors import PlanningError

TIME_LIMIT = 1.0
"""Seconds of branch and bound before the best schedule found so far is returned (with its gap)."""


@dataclass(frozen=True)
class AllocationTask:
    """What allocation needs of a subtask: its id and the subtasks it waits for."""

    id: str
    depends_on: tuple[str, ...] = ()


@dataclass(frozen=True, order=True)
class Option:
    """A robot or coalition that can do a subtask, and its duration in time steps."""

    robots: tuple[str, ...]
    duration: int

    def __post_init__(self) -> None:
        if not self.robots:
            raise ValueError("an option needs at least one robot")
        if self.duration < 0:
            raise ValueError(f"duration must be >= 0, got {self.duration}")


@dataclass(frozen=True)
class Allocation:
    """Who does each subtask and when it starts; ``exact`` says whether the makespan is proved minimal,
    ``lower_bound`` what no assignment can beat."""

    assignment: Mapping[str, Option]
    start: Mapping[str, int]
    makespan: int
    exact: bool
    lower_bound: int = 0

    @property
    def gap(self) -> float:
        """How far above optimal the makespan can be, as a share of it (0.0 when exact)."""
        if self.exact or self.makespan == 0:
            return 0.0
        return (self.makespan - self.lower_bound) / self.makespan

    @property
    def robots_used(self) -> tuple[str, ...]:
        return tuple(sorted({r for option in self.assignment.values() for r in option.robots}))


def dependency_order(subtasks: Sequence[AllocationTask]) -> tuple[AllocationTask, ...]:
    """Subtasks in an order that puts every dependency first (stable: ties keep the given order)."""
    by_id = {s.id: s for s in subtasks}
    for s in subtasks:
        missing = [d for d in s.depends_on if d not in by_id]
        if missing:
            raise PlanningError(f"subtask {s.id} depends on unknown subtask(s) {', '.join(missing)}")
    done: set[str] = set()
    ordered: list[AllocationTask] = []
    remaining = list(subtasks)
    while remaining:
        ready = next((s for s in remaining if all(d in done for d in s.depends_on)), None)
        if ready is None:
            cycle = ", ".join(s.id for s in remaining)
            raise PlanningError(f"subtask dependencies form a cycle among {cycle}")
        ordered.append(ready)
        done.add(ready.id)
        remaining.remove(ready)
    return tuple(ordered)


def finish(ready: int, robots_free: int, duration: int) -> int:
    """When a subtask ends: its robots start when all are free; a subtask waiting for others (``ready``: when
    the last of them ends) reaches its goal no sooner than the step after.

    >>> finish(0, 2, 4), finish(4, 0, 4), finish(4, 3, 4)
    (6, 5, 7)
    """
    return max(robots_free + duration, ready + min(duration, 1) if ready else 0)


def _schedule(
    ordered: Sequence[AllocationTask], choice: Sequence[Option]
) -> tuple[dict[str, int], int]:
    free: dict[str, int] = {}
    end: dict[str, int] = {}
    start: dict[str, int] = {}
    for task, option in zip(ordered, choice, strict=True):
        begin = max([free.get(r, 0) for r in option.robots] + [0])
        start[task.id] = begin
        end[task.id] = finish(max([end[d] for d in task.depends_on] + [0]), begin, option.duration)
        for r in option.robots:
            free[r] = end[task.id]
    return start, max(end.values(), default=0)


def allocate(
    subtasks: Sequence[AllocationTask],
    options: Mapping[str, Sequence[Option]],
    team_order: Sequence[str],
    *,
    time_limit: float | None = None,
) -> Allocation:
    """Choose an option per subtask minimising makespan (see the module docstring).

    Raises PlanningError naming the subtask when it has no option (no robot or
    coalition in the team can do it). ``time_limit`` defaults to :data:`TIME_LIMIT`.
    """
    ordered = dependency_order(subtasks)
    rank = {name: i for i, name in enumerate(team_order)}

    def preference(option: Option) -> tuple[int, tuple[int, ...], int]:
        return (len(option.robots), tuple(rank.get(r, len(rank)) for r in option.robots), option.duration)

    choices: list[list[Option]] = []
    for task in ordered:
        task_options = sorted(options.get(task.id, ()), key=preference)
        if not task_options:
            raise PlanningError(f"no robot or coalition in the team can do subtask {task.id}")
        choices.append(task_options)
    search = _BranchAndBound(ordered, choices, _interchangeable(choices))
    greedy = _greedy(ordered, choices, preference)
    deadline = time.monotonic() + (TIME_LIMIT if time_limit is None else time_limit)
    picked, complete = search.run(greedy, deadline)
    start, makespan = _schedule(ordered, picked)
    bound = makespan if complete else min(search.root_bound, makespan)
    return Allocation({t.id: o for t, o in zip(ordered, picked, strict=True)}, start, makespan,
                      exact=complete, lower_bound=bound)


def _greedy(ordered: Sequence[AllocationTask], choices: Sequence[Sequence[Option]],
            preference: Callable[[Option], tuple[int, tuple[int, ...], int]]) -> list[Option]:
    """Subtask by subtask, the option that ends soonest (ties: the preference order)."""
    picked: list[Option] = []
    free: dict[str, int] = {}
    end: dict[str, int] = {}
    for task, task_options in zip(ordered, choices, strict=True):
        ready = max([end[d] for d in task.depends_on] + [0])

        def ends(option: Option, ready: int = ready) -> tuple[int, tuple[int, tuple[int, ...], int]]:
            robots_free = max([free.get(r, 0) for r in option.robots] + [0])
            return finish(ready, robots_free, option.duration), preference(option)

        best = min(task_options, key=ends)
        end[task.id] = ends(best)[0]
        free.update({r: end[task.id] for r in best.robots})
        picked.append(best)
    return picked


def _interchangeable(choices: Sequence[Sequence[Option]]) -> dict[str, int]:
    """Robot -> class id; two robots share a class when swapping them maps every subtask's options onto
    themselves (a team of identical robots planned by class, or simply robots with the same abilities)."""
    robots = sorted({r for task_options in choices for o in task_options for r in o.robots})
    sets = [frozenset((frozenset(o.robots), o.duration) for o in task_options) for task_options in choices]

    def swapped(a: str, b: str) -> bool:
        swap = {a: b, b: a}
        return all(frozenset((frozenset(swap.get(r, r) for r in members), d) for members, d in options) == options
                   for options in sets)

    signature: dict[str, tuple[object, ...]] = {
        r: tuple(sorted((i, o.duration, len(o.robots)) for i, t in enumerate(choices) for o in t if r in o.robots))
        for r in robots}
    classes: dict[str, int] = {}
    representatives: list[str] = []
    for r in robots:
        same = next((i for i, rep in enumerate(representatives)
                     if signature[rep] == signature[r] and swapped(rep, r)), None)
        if same is None:
            representatives.append(r)
            same = len(representatives) - 1
        classes[r] = same
    return classes


class _BranchAndBound:
    """Depth-first over subtasks in dependency order, options in preference order (see the module docs)."""

    def __init__(self, ordered: Sequence[AllocationTask], choices: Sequence[Sequence[Option]],
                 classes: Mapping[str, int]) -> None:
        self.ordered = ordered
        self.choices = choices
        self.classes = classes
        self.index = {t.id: i for i, t in enumerate(ordered)}
        self.shortest = [min(o.duration for o in c) for c in choices]
        self.least_work = [min(o.duration * len(o.robots) for o in c) for c in choices]
        self.robots = sorted(classes)
        # per depth, per robot: the shortest duration of any option it is in among the subtasks from there on
        self.least_from: list[dict[str, int]] = [{} for _ in range(len(choices) + 1)]
        for i in range(len(choices) - 1, -1, -1):
            least = dict(self.least_from[i + 1])
            for o in choices[i]:
                for r in o.robots:
                    least[r] = min(least.get(r, o.duration), o.duration)
            self.least_from[i] = least
        self.root_bound = 0

    def bound(self, depth: int, end: list[int], free: Mapping[str, int], makespan: int) -> int:
        """No completion of the first ``depth`` choices ends before this."""
        earliest = list(end[:depth])
        best = makespan
        for i in range(depth, len(self.ordered)):
            ready = max([earliest[self.index[d]] for d in self.ordered[i].depends_on] + [0])
            robots_free = min(max([free.get(r, 0) for r in o.robots]) for o in self.choices[i])
            earliest.append(finish(ready, robots_free, self.shortest[i]))
            best = max(best, earliest[-1])
        if self.robots:
            busy = sum(free.get(r, 0) for r in self.robots) + sum(self.least_work[depth:])
            best = max(best, -(-busy // len(self.robots)))
        return max(best, self._slots(depth, free))

    def _slots(self, depth: int, free: Mapping[str, int]) -> int:
        """Subtasks are not divisible: each remaining one keeps one of its robots busy for at least that robot's
        shortest duration among them, one after another, so they end no sooner than the earliest times at
        which the robots could have finished that many (16 subtasks of 4 steps on 3 robots: 24, not 22)."""
        remaining = len(self.ordered) - depth
        least = self.least_from[depth]
        if not remaining or not least or 0 in least.values():
            return 0
        ends = [(free.get(r, 0) + d, d) for r, d in least.items()]
        heapq.heapify(ends)
        for _ in range(remaining - 1):
            end, d = ends[0]
            heapq.heapreplace(ends, (end + d, d))
        return ends[0][0]

    def run(self, incumbent: list[Option], deadline: float) -> tuple[list[Option], bool]:
        """(the best assignment found, whether the search finished)."""
        n = len(self.ordered)
        _, greedy_span = _schedule(self.ordered, incumbent)
        self.best = list(incumbent)
        self.best_key = (greedy_span, len({r for o in incumbent for r in o.robots}))
        self.from_greedy = True  # an equal key found by the search replaces the greedy one (first in order)
        self.deadline = deadline
        self.timed_out = False
        self.nodes = 0
        self.root_bound = self.bound(0, [], {}, 0)
        self._descend(0, [], [0] * n, {}, 0, frozenset(), 0)
        return self.best, not self.timed_out

    def _descend(self, depth: int, picked: list[Option], end: list[int], free: dict[str, int], makespan: int,
                 used: frozenset[str], work: int) -> None:
        if depth == len(self.ordered):
            key = (makespan, len(used))
            if key < self.best_key or (self.from_greedy and key == self.best_key):
                self.best, self.best_key, self.from_greedy = list(picked), key, False
            return
        self.nodes += 1
        if self.nodes % 256 == 1 and time.monotonic() > self.deadline:
            self.timed_out = True
        if self.timed_out:
            return
        task = self.ordered[depth]
        ready = max([end[self.index[d]] for d in task.depends_on] + [0])
        tried: set[tuple[object, ...]] = set()
        for option in self.choices[depth]:
            symmetric = (option.duration,
                         tuple(sorted((self.classes[r], free.get(r, 0), r in used) for r in option.robots)))
            if symmetric in tried:
                continue  # the same choice up to swapping robots that are interchangeable right now
            tried.add(symmetric)
            done = finish(ready, max([free.get(r, 0) for r in option.robots] + [0]), option.duration)
            saved = {r: free.get(r) for r in option.robots}
            end[depth] = done
            free.update({r: done for r in option.robots})
            span = max(makespan, done)
            now_used = used | set(option.robots)
            done_work = work + option.duration * len(option.robots)
            # A schedule as short as the best uses at least (all its robot-time) / (that makespan) robots.
            least_robots = -(-(done_work + sum(self.least_work[depth + 1:])) // max(self.best_key[0], 1))
            key = (self.bound(depth + 1, end, free, span), max(len(now_used), least_robots))
            if key < self.best_key or (self.from_greedy and key == self.best_key):
                picked.append(option)
                self._descend(depth + 1, picked, end, free, span, now_used, done_work)
                picked.pop()
            for r, value in saved.items():
                if value is None:
                    del free[r]
                else:
                    free[r] = value
            if self.timed_out:
                return
