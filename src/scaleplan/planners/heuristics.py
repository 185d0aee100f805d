"""Delete-relaxation heuristics over a bitset encoding of a :class:`GroundTask`.

States are ints: bit ``i`` is fluent ``i`` of :attr:`BitTask.fluents`. Negative
preconditions and negative goals are compiled into extra "not-atom" facts for the
relaxation (true when the atom is false, added by operators that delete the atom),
so the heuristics see them instead of ignoring them.

``h_max`` (unit costs) is admissible and consistent; the FF relaxed-plan count is
not admissible but much better informed, and it names *preferred operators*: the
relaxed plan's actions applicable in the state. Both return ``INFINITY`` only when
the goal is unreachable even in the relaxation, which proves a dead end.

>>> from scaleplan.pddl.model import Atom
>>> from scaleplan.pddl.ground import GroundAction
>>> from scaleplan.planners.grounding import GroundTask, Operator
>>> a, b = Atom("a"), Atom("b")
>>> op = Operator(GroundAction("make-b"), frozenset({a}), frozenset(), frozenset({b}), frozenset())
>>> bt = BitTask.encode(GroundTask(frozenset({a}), frozenset({b}), frozenset(), (op,)))
>>> RelaxedExploration(bt).ff(bt.init)
(1, [0])
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Atom
from scaleplan.planners.grounding import GroundTask

INFINITY = 1 << 60


def set_bits(value: int) -> list[int]:
    """Indices of the 1 bits of ``value``, ascending.

    >>> set_bits(0b10110)
    [1, 2, 4]
    """
    out = []
    while value:
        low = value & -value
        out.append(low.bit_length() - 1)
        value ^= low
    return out


@dataclass(frozen=True)
class BitTask:
    """A ground task with states, preconditions and effects as bit masks over :attr:`fluents`.

    ``facts`` holds, per operator, the fluent indices of (pre, neg, add, delete), which the heuristics use.
    """

    fluents: tuple[Atom, ...]
    actions: tuple[GroundAction, ...]
    pre: tuple[int, ...]
    neg: tuple[int, ...]
    add: tuple[int, ...]
    delete: tuple[int, ...]
    init: int
    goal_pos: int
    goal_neg: int
    facts: tuple[tuple[tuple[int, ...], tuple[int, ...], tuple[int, ...], tuple[int, ...]], ...]

    @classmethod
    def encode(cls, task: GroundTask) -> BitTask:
        fluents = task.fluents
        index = {atom: i for i, atom in enumerate(fluents)}

        def mask(indices: tuple[int, ...]) -> int:
            m = 0
            for i in indices:
                m |= 1 << i
            return m

        def indices(atoms: frozenset[Atom]) -> tuple[int, ...]:
            return tuple(sorted(index[a] for a in atoms))

        facts = tuple((indices(op.pre_pos), indices(op.pre_neg), indices(op.add), indices(op.delete))
                      for op in task.operators)
        init = mask(tuple(index[a] for a in task.init if a in index))
        return cls(
            fluents,
            tuple(op.action for op in task.operators),
            tuple(mask(f[0]) for f in facts),
            tuple(mask(f[1]) for f in facts),
            tuple(mask(f[2]) for f in facts),
            tuple(mask(f[3]) for f in facts),
            init,
            mask(indices(task.goal_pos)),
            mask(indices(task.goal_neg)),
            facts,
        )

    def is_goal(self, state: int) -> bool:
        return state & self.goal_pos == self.goal_pos and not state & self.goal_neg

    def successor(self, state: int, op: int) -> int:
        return (state & ~self.delete[op]) | self.add[op]

    def decode(self, state: int) -> frozenset[Atom]:
        """The fluents true in ``state`` (static atoms are not part of the encoding)."""
        return frozenset(self.fluents[i] for i in set_bits(state))


class SuccessorGenerator:
    """Applicable operators of a state, indexed by one positive precondition each (the rarest one)."""

    def __init__(self, task: BitTask) -> None:
        self.task = task
        uses = [0] * len(task.fluents)
        for pre, _, _, _ in task.facts:
            for f in pre:
                uses[f] += 1
        self.unconditional: list[int] = []
        self.by_fact: dict[int, list[int]] = {}
        for op, (facts, _, _, _) in enumerate(task.facts):
            if not facts:
                self.unconditional.append(op)
            else:
                key = min(facts, key=lambda f: (uses[f], f))
                self.by_fact.setdefault(key, []).append(op)

    def applicable(self, state: int) -> list[int]:
        pre, neg = self.task.pre, self.task.neg
        out = [op for op in self.unconditional if not state & neg[op]]
        for f in set_bits(state):
            for op in self.by_fact.get(f, ()):
                if state & pre[op] == pre[op] and not state & neg[op]:
                    out.append(op)
        out.sort()
        return out


class RelaxedExploration:
    """Layered relaxed reachability from a state (unit costs), giving h_max and the FF heuristic."""

    def __init__(self, task: BitTask) -> None:
        n = len(task.fluents)
        negated = set(set_bits(task.goal_neg))
        for _, neg, _, _ in task.facts:
            negated.update(neg)
        self.negated = sorted(negated)  # fluents with a "not" fact, which is fact n + position
        self._not_fact = not_fact = {f: n + j for j, f in enumerate(self.negated)}
        self.n_fluents = n
        self.n_facts = n + len(self.negated)
        self.pre_of_op: list[list[int]] = []
        self.add_of_op: list[list[int]] = []
        self.ops_of_fact: list[list[int]] = [[] for _ in range(self.n_facts)]
        self.zero_pre: list[int] = []
        for op, (pos, neg, added, deleted) in enumerate(task.facts):
            pre = [*pos, *(not_fact[f] for f in neg)]
            add = [*added, *(not_fact[f] for f in deleted if f in not_fact)]
            self.pre_of_op.append(pre)
            self.add_of_op.append(add)
            for f in pre:
                self.ops_of_fact[f].append(op)
            if not pre:
                self.zero_pre.append(op)
        self.pre_count = [len(p) for p in self.pre_of_op]
        self.goal_facts = set_bits(task.goal_pos) + [not_fact[f] for f in set_bits(task.goal_neg)]

    def for_goal(self, task: BitTask) -> RelaxedExploration:
        """The exploration of ``task``, which has this one's operators and another goal: the operator tables
        are shared (a solver searching one operator set for many goals builds them once)."""
        negative = set_bits(task.goal_neg)
        if not all(f in self._not_fact for f in negative):
            return RelaxedExploration(task)  # a negative goal no operator precondition has: another fact set
        other = copy.copy(self)
        other.goal_facts = set_bits(task.goal_pos) + [self._not_fact[f] for f in negative]
        return other

    def _explore(self, state: int) -> tuple[list[int], list[int], dict[int, int]] | None:
        """(fact layers, fact supporters, op -> layer), or None when the goal is relaxed-unreachable."""
        layer = [-1] * self.n_facts
        supporter = [-1] * self.n_facts
        frontier = set_bits(state)
        n = self.n_fluents
        for j, f in enumerate(self.negated):
            if not (state >> f) & 1:
                frontier.append(n + j)
        for f in frontier:
            layer[f] = 0
        is_goal = set(self.goal_facts)
        goals_left = sum(1 for g in self.goal_facts if layer[g] < 0)
        counter = self.pre_count.copy()
        op_layer: dict[int, int] = {}
        depth = 0
        fired = list(self.zero_pre)
        while goals_left:
            for f in frontier:
                for op in self.ops_of_fact[f]:
                    counter[op] -= 1
                    if counter[op] == 0:
                        fired.append(op)
            following = []
            for op in fired:
                op_layer[op] = depth
                for e in self.add_of_op[op]:
                    if layer[e] < 0:
                        layer[e] = depth + 1
                        supporter[e] = op
                        following.append(e)
                        if e in is_goal:
                            goals_left -= 1
            if not following:
                return None
            frontier = following
            fired = []
            depth += 1
        return layer, supporter, op_layer

    def h_max(self, state: int) -> int:
        explored = self._explore(state)
        if explored is None:
            return INFINITY
        layer = explored[0]
        return max((layer[g] for g in self.goal_facts), default=0)

    def ff(self, state: int) -> tuple[int, list[int]]:
        """(size of a relaxed plan, its operators applicable in ``state``) or (INFINITY, [])."""
        explored = self._explore(state)
        if explored is None:
            return INFINITY, []
        layer, supporter, op_layer = explored
        chosen: set[int] = set()
        achieved: set[int] = set()
        agenda = sorted((g for g in self.goal_facts if layer[g] > 0), key=lambda g: (layer[g], g))
        while agenda:
            fact = agenda.pop()
            if fact in achieved:
                continue
            op = supporter[fact]
            chosen.add(op)
            achieved.update(self.add_of_op[op])
            agenda.extend(p for p in self.pre_of_op[op] if layer[p] > 0 and p not in achieved)
        preferred = sorted(op for op in chosen if op_layer[op] == 0)
        return len(chosen), preferred
