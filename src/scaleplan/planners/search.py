"""The built-in planner: ground, then forward state-space search over bitset states.

Two searches:

- ``gbfs``: lazy greedy best-first search with the FF heuristic and preferred
  operators in a second, boosted open list (the recipe of Fast Downward's
  ``lama-first`` without landmarks). Fast, not optimal.
- ``astar``: A* with LM-cut (:mod:`scaleplan.planners.lmcut`); plans are shortest (fewest actions).
  Much slower: meant for filtered problems.

Both are complete on finite tasks and prune only proven dead ends, so
"UNSOLVABLE" means no plan exists.

>>> from scaleplan.pddl.model import ActionSchema, Atom, Domain, Literal, Predicate, Problem, TypedName
>>> flip = ActionSchema("flip", (TypedName("?x"),), (Literal(Atom("on", ("?x",)), positive=False),),
...                     add_effects=(Atom("on", ("?x",)),))
>>> d = Domain("d", predicates=(Predicate("on", (TypedName("?x"),)),), actions=(flip,))
>>> p = Problem("p", "d", (TypedName("l1"),), goal=(Literal(Atom("on", ("l1",))),))
>>> [str(a) for a in BuiltinPlanner().solve(d, p).plan]
['(flip l1)']
"""

from __future__ import annotations

import heapq
import time
from collections.abc import Callable
from typing import Literal as TypingLiteral

from scaleplan.errors import PlanningTimeoutError
from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Domain, Literal, Problem
from scaleplan.planners.grounding import GroundTask, ground
from scaleplan.planners.heuristics import INFINITY, BitTask, RelaxedExploration, SuccessorGenerator
from scaleplan.planners.lmcut import LandmarkCut
from scaleplan.planners.result import PlanResult, PlanStatus

SearchName = TypingLiteral["gbfs", "astar"]
Searched = tuple[tuple[GroundAction, ...] | None, int, int, tuple[Literal, ...]]
_PREFERRED_BOOST = 1000


class SearchTimeout(Exception):
    """Internal: the deadline passed during search."""


def search(task: GroundTask, *, algorithm: SearchName = "gbfs",
           deadline: float | None = None) -> tuple[tuple[GroundAction, ...] | None, int]:
    """(a plan or None if none exists, states expanded); raises PlanningTimeoutError at ``deadline``."""
    if task.unreachable_goal:
        return None, 0
    return search_bits(BitTask.encode(task), algorithm=algorithm, deadline=deadline)


def search_bits(bits: BitTask, *, algorithm: SearchName = "gbfs", successors: SuccessorGenerator | None = None,
                relaxed: RelaxedExploration | None = None,
                deadline: float | None = None) -> tuple[tuple[GroundAction, ...] | None, int]:
    """:func:`search` on an encoded task (callers that search one operator set from many states and goals
    encode it once and pass its successor generator and relaxed exploration, see
    :meth:`RelaxedExploration.for_goal`)."""
    successors = successors or SuccessorGenerator(bits)
    relaxed = relaxed.for_goal(bits) if relaxed is not None else RelaxedExploration(bits)
    try:
        if algorithm == "astar":
            return _astar(bits, successors, relaxed, deadline)
        return _lazy_gbfs(bits, successors, relaxed, deadline)
    except SearchTimeout:
        raise PlanningTimeoutError("search did not finish before the deadline") from None


def _trace(bits: BitTask, parents: dict[int, tuple[int, int] | None], state: int) -> tuple[GroundAction, ...]:
    ops = []
    link = parents[state]
    while link is not None:
        state, op = link
        ops.append(op)
        link = parents[state]
    return tuple(bits.actions[op] for op in reversed(ops))


def _lazy_gbfs(bits: BitTask, successors: SuccessorGenerator, relaxed: RelaxedExploration,
               deadline: float | None) -> tuple[tuple[GroundAction, ...] | None, int]:
    parents: dict[int, tuple[int, int] | None] = {bits.init: None}
    if bits.is_goal(bits.init):
        return (), 0
    h, preferred = relaxed.ff(bits.init)
    if h >= INFINITY:
        return None, 0
    best = h
    # Two open lists of (h of parent, tie-break, parent state, operator): all successors, preferred ones.
    lists: tuple[list[tuple[int, int, int, int]], list[tuple[int, int, int, int]]] = ([], [])
    priority = [0, 0]
    tie = 0

    def push(state: int, h_value: int, pref: list[int]) -> None:
        nonlocal tie
        pref_set = set(pref)
        for op in successors.applicable(state):
            tie += 1
            heapq.heappush(lists[0], (h_value, tie, state, op))
            if op in pref_set:
                heapq.heappush(lists[1], (h_value, tie, state, op))

    push(bits.init, h, preferred)
    expanded = 1
    while lists[0] or lists[1]:
        if deadline is not None and time.monotonic() > deadline:
            raise SearchTimeout
        which = 1 if lists[1] and (not lists[0] or priority[1] <= priority[0]) else 0
        priority[which] += 1
        _, _, parent, op = heapq.heappop(lists[which])
        state = bits.successor(parent, op)
        if state in parents:
            continue
        parents[state] = (parent, op)
        if bits.is_goal(state):
            return _trace(bits, parents, state), expanded
        h, preferred = relaxed.ff(state)
        if h >= INFINITY:
            continue
        if h < best:
            best = h
            priority[1] -= _PREFERRED_BOOST
        expanded += 1
        push(state, h, preferred)
    return None, expanded


def _astar(bits: BitTask, successors: SuccessorGenerator, relaxed: RelaxedExploration,
           deadline: float | None) -> tuple[tuple[GroundAction, ...] | None, int]:
    heuristic = LandmarkCut(relaxed)
    h0 = heuristic(bits.init)
    if h0 >= INFINITY:
        return None, 0
    g: dict[int, int] = {bits.init: 0}
    parents: dict[int, tuple[int, int] | None] = {bits.init: None}
    heap = [(h0, h0, 0, bits.init)]
    tie = 0
    closed: set[int] = set()
    while heap:
        if deadline is not None and time.monotonic() > deadline:
            raise SearchTimeout
        _, _, _, state = heapq.heappop(heap)
        if state in closed:
            continue
        closed.add(state)
        if bits.is_goal(state):
            return _trace(bits, parents, state), len(closed)
        cost = g[state] + 1
        for op in successors.applicable(state):
            child = bits.successor(state, op)
            if child in closed or g.get(child, INFINITY) <= cost:
                continue
            if deadline is not None and time.monotonic() > deadline:
                raise SearchTimeout  # one LM-cut evaluation on a big task can take a while
            h = heuristic(child)
            if h >= INFINITY:
                continue
            g[child] = cost
            parents[child] = (state, op)
            tie += 1
            heapq.heappush(heap, (cost + h, h, tie, child))
    return None, len(closed)


class BuiltinPlanner:
    """Ground with reachability pruning, then search (``gbfs``: fast; ``astar``: fewest actions)."""

    def __init__(self, algorithm: SearchName = "gbfs") -> None:
        self.algorithm: SearchName = algorithm

    def __repr__(self) -> str:
        return f"BuiltinPlanner({self.algorithm!r})"

    def solve(self, domain: Domain, problem: Problem, *, timeout: float = 60.0) -> PlanResult:
        def run(deadline: float) -> Searched:
            task = ground(domain, problem, deadline=deadline)
            plan, expanded = search(task, algorithm=self.algorithm, deadline=deadline)
            return plan, expanded, len(task.operators), task.unreachable_goal

        return self.solve_with(run, timeout=timeout)

    def solve_with(self, run: Callable[[float], Searched], *, timeout: float = 60.0) -> PlanResult:
        """The result of ``run(deadline)``: (plan or None, states expanded, operators, unreachable goal literals).

        For callers that ground once and search many masked tasks (:class:`scaleplan.pipeline.subplans.SubtaskSolver`).
        """
        start = time.monotonic()
        try:
            plan, expanded, operators, unreachable = run(start + timeout)
        except PlanningTimeoutError as exc:
            return PlanResult(PlanStatus.TIMEOUT, (), f"{exc} ({timeout:g} s)", time.monotonic() - start)
        seconds = time.monotonic() - start
        size = f"{operators} ground actions, {expanded} states expanded"
        if plan is not None:
            return PlanResult(PlanStatus.SOLVED, plan, f"plan of {len(plan)} actions ({size})", seconds)
        if unreachable:
            goals = ", ".join(str(lit) for lit in unreachable)
            return PlanResult(PlanStatus.UNSOLVABLE, (), f"no action can make {goals} true", seconds)
        return PlanResult(PlanStatus.UNSOLVABLE, (), f"no plan exists: search space exhausted ({size})", seconds)
