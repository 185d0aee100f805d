"""The LM-cut heuristic (Helmert & Domshlak 2009), admissible, for the built-in A* search.

Repeatedly: compute h_max under the current action costs, build the justification
graph (each action's most expensive precondition -> its effects), cut it between
the facts reachable from the state and the zone from which the goal is reachable at
zero cost; the cut is a disjunctive action landmark, its minimum cost is added to
the estimate and subtracted from its actions' costs. Stops when the goal costs 0.
Unit action costs; negative preconditions are seen through the "not-atom" facts of
:class:`~scaleplan.planners.heuristics.RelaxedExploration`.

>>> from scaleplan.pddl.model import Atom
>>> from scaleplan.pddl.ground import GroundAction
>>> from scaleplan.planners.grounding import GroundTask, Operator
>>> from scaleplan.planners.heuristics import BitTask, RelaxedExploration
>>> a, b, c = Atom("a"), Atom("b"), Atom("c")
>>> ops = (Operator(GroundAction("ab"), frozenset({a}), frozenset(), frozenset({b}), frozenset()),
...        Operator(GroundAction("bc"), frozenset({b}), frozenset(), frozenset({c}), frozenset()))
>>> bits = BitTask.encode(GroundTask(frozenset({a}), frozenset({c}), frozenset(), ops))
>>> LandmarkCut(RelaxedExploration(bits))(bits.init)
2
"""

from __future__ import annotations

import heapq

from scaleplan.planners.heuristics import INFINITY, RelaxedExploration, set_bits


class LandmarkCut:
    """``LandmarkCut(relaxed)(state) -> int``: the LM-cut estimate, or INFINITY for a proven dead end."""

    def __init__(self, relaxed: RelaxedExploration) -> None:
        self.relaxed = relaxed
        facts = relaxed.n_facts
        self.start_fact, self.goal_fact = facts, facts + 1  # artificial: true in every state; the goal
        n_ops = len(relaxed.pre_of_op)
        self.pre = [pre or [self.start_fact] for pre in relaxed.pre_of_op] + [relaxed.goal_facts or [self.start_fact]]
        self.add = [*relaxed.add_of_op, [self.goal_fact]]
        self.base_cost = [1] * n_ops + [0]
        self.ops_of_fact: list[list[int]] = [[] for _ in range(facts + 2)]
        self.adders: list[list[int]] = [[] for _ in range(facts + 2)]
        for op, pre in enumerate(self.pre):
            for f in pre:
                self.ops_of_fact[f].append(op)
            for e in self.add[op]:
                self.adders[e].append(op)

    def _start(self, state: int) -> list[int]:
        relaxed = self.relaxed
        start = set_bits(state)
        start.extend(relaxed.n_fluents + j for j, f in enumerate(relaxed.negated) if not (state >> f) & 1)
        start.append(self.start_fact)
        return start

    def _hmax(self, start: list[int], cost: list[int]) -> tuple[list[int], list[int]]:
        """h_max of every fact under ``cost``, and each reached action's costliest precondition (-1: unreached)."""
        hmax = [INFINITY] * (self.goal_fact + 1)
        pcf = [-1] * len(self.pre)
        remaining = [len(p) for p in self.pre]
        heap = []
        for f in start:
            hmax[f] = 0
            heap.append((0, f))
        heapq.heapify(heap)
        while heap:
            value, fact = heapq.heappop(heap)
            if value > hmax[fact]:
                continue
            for op in self.ops_of_fact[fact]:
                remaining[op] -= 1
                if remaining[op] == 0:
                    pcf[op] = fact  # popped last, so its h_max is the largest of the preconditions
                    reach = value + cost[op]
                    for e in self.add[op]:
                        if reach < hmax[e]:
                            hmax[e] = reach
                            heapq.heappush(heap, (reach, e))
        return hmax, pcf

    def __call__(self, state: int) -> int:
        start = self._start(state)
        cost = self.base_cost.copy()
        total = 0
        while True:
            hmax, pcf = self._hmax(start, cost)
            if hmax[self.goal_fact] >= INFINITY:
                return INFINITY
            if hmax[self.goal_fact] == 0:
                return total
            # Goal zone: facts from which the goal is reached through zero-cost justification edges.
            goal_zone = {self.goal_fact}
            agenda = [self.goal_fact]
            while agenda:
                fact = agenda.pop()
                for op in self.adders[fact]:
                    source = pcf[op]
                    if source >= 0 and cost[op] == 0 and source not in goal_zone:
                        goal_zone.add(source)
                        agenda.append(source)
            # Forward from the state, not entering the goal zone; actions crossing into it form the cut.
            before = set(start)
            agenda = list(start)
            cut: set[int] = set()
            while agenda:
                fact = agenda.pop()
                for op in self.ops_of_fact[fact]:
                    if pcf[op] != fact:
                        continue
                    for e in self.add[op]:
                        if e in goal_zone:
                            cut.add(op)
                        elif e not in before:
                            before.add(e)
                            agenda.append(e)
            least = min(cost[op] for op in cut)
            total += least
            for op in cut:
                cost[op] -= least
