"""Relaxed reachability: which bindings of each action schema can ever fire, from the initial state.

Delete effects and non-static negative preconditions are ignored (so the result
over-approximates what is reachable, as grounding needs); static predicates,
equality and parameter types are decided exactly. Each round re-joins the schemas
whose positive preconditions gained atoms in the previous round. (A semi-naive join,
seeded by the new atoms only, was slower on the household domain: most atoms arrive
in the first two rounds and the seeds found the same bindings several times over.)

>>> from scaleplan.pddl.model import ActionSchema, Domain, Literal, Predicate, Problem, TypedName
>>> step = ActionSchema("step", (TypedName("?a"), TypedName("?b")),
...     (Literal(Atom("at", ("?a",))), Literal(Atom("link", ("?a", "?b")))), add_effects=(Atom("at", ("?b",)),))
>>> d = Domain("d", predicates=(Predicate("at", (TypedName("?x"),)),
...     Predicate("link", (TypedName("?x"), TypedName("?y")))), actions=(step,))
>>> p = Problem("p", "d", tuple(TypedName(n) for n in "xyz"),
...     frozenset({Atom("at", ("x",)), Atom("link", ("x", "y")), Atom("link", ("y", "z"))}))
>>> sorted(reachable_bindings(d, p)[0]["step"])
[('x', 'y'), ('y', 'z')]
"""

from __future__ import annotations

import math
import time
from collections import defaultdict
from collections.abc import Collection, Iterator

from scaleplan.errors import PlanningTimeoutError
from scaleplan.pddl.model import EQUALITY, ROOT_TYPE, ActionSchema, Atom, Domain, Problem

Term = int | str  # a parameter position, or a constant
Key = tuple[str, tuple[str, ...]]  # (predicate, args): a ground atom without the dataclass overhead


def objects_of(domain: Domain, problem: Problem) -> dict[str, str]:
    """Object name -> type, constants of the domain included."""
    typed = {c.name: c.type for c in domain.constants}
    typed.update({o.name: o.type for o in problem.objects})
    return typed


def static_predicates(domain: Domain) -> frozenset[str]:
    """Predicates no action adds or deletes."""
    changed = {a.predicate for s in domain.actions for a in (*s.add_effects, *s.del_effects)}
    return frozenset(p.name for p in domain.predicates if p.name not in changed)


def supported_schemas(domain: Domain, problem: Problem) -> Domain:
    """``domain`` without the schemas that can never apply in ``problem``: a positive precondition on a
    predicate with no initial atom that no remaining schema adds (repeated, as a removed schema may have been
    the only one adding it).

    Fast Downward synthesises invariants from the lifted schemas, reachable or not: a joint-lift schema
    that no object needs still costs it every mutex group. Plans are unchanged: the removed schemas have
    no ground instance.
    """
    actions = supported_actions(domain.actions, {a.predicate for a in problem.init})
    if len(actions) == len(domain.actions):
        return domain
    return Domain(domain.name, domain.requirements, domain.types, domain.constants, domain.predicates, actions)


def supported_actions(actions: tuple[ActionSchema, ...], present: Collection[str]) -> tuple[ActionSchema, ...]:
    """The schemas of :func:`supported_schemas`, given the predicates ``present`` in the initial state."""
    while True:
        added = {a.predicate for s in actions for a in s.add_effects}
        kept = tuple(s for s in actions if all(
            lit.atom.predicate in present or lit.atom.predicate in added or lit.atom.predicate == EQUALITY
            for lit in s.preconditions if lit.positive))
        if len(kept) == len(actions):
            return actions
        actions = kept


def terms_of(atom: Atom, position: dict[str, int]) -> tuple[Term, ...]:
    return tuple(position[a] if a.startswith("?") else a for a in atom.args)


class _AtomIndex:
    """Atoms by predicate and by (predicate, position, value), plus a set for membership."""

    def __init__(self) -> None:
        self.keys: set[Key] = set()
        self.by_predicate: dict[str, list[tuple[str, ...]]] = defaultdict(list)
        self.by_position: dict[tuple[str, int, str], list[tuple[str, ...]]] = defaultdict(list)

    def add(self, predicate: str, args: tuple[str, ...]) -> None:
        self.keys.add((predicate, args))
        self.by_predicate[predicate].append(args)
        for i, value in enumerate(args):
            self.by_position[(predicate, i, value)].append(args)

    def candidates(self, predicate: str, pattern: list[str | None]) -> list[tuple[str, ...]]:
        if all(v is not None for v in pattern):
            args = tuple(v for v in pattern if v is not None)
            return [args] if (predicate, args) in self.keys else []
        best = self.by_predicate.get(predicate, [])
        for i, value in enumerate(pattern):
            if value is not None and len(best) > 1:
                found = self.by_position.get((predicate, i, value), [])
                if len(found) < len(best):
                    best = found
        return best


class _Sizes:
    """Estimated number of atoms matching a literal, from the initial state (or the types, for atoms not in it)."""

    def __init__(self, domain: Domain, init: set[Key], members: dict[str, frozenset[str]]) -> None:
        self.count: dict[str, float] = defaultdict(float)
        values: dict[tuple[str, int], set[str]] = defaultdict(set)
        for predicate, args in init:
            self.count[predicate] += 1
            for i, value in enumerate(args):
                values[(predicate, i)].add(value)
        self.distinct = {key: float(len(v)) for key, v in values.items()}
        for p in domain.predicates:
            if p.name not in self.count:
                sizes = [float(max(len(members.get(t.type, ())), 1)) for t in p.parameters]
                self.count[p.name] = math.prod(sizes)
                self.distinct.update({(p.name, i): size for i, size in enumerate(sizes)})

    def __call__(self, atom: Atom, bound: set[str]) -> float:
        fixed = [i for i, a in enumerate(atom.args) if a in bound or not a.startswith("?")]
        if len(fixed) == len(atom.args):
            return 0.0  # a pure filter: take it as soon as possible
        n = self.count.get(atom.predicate, 0.0)
        return n / max((self.distinct.get((atom.predicate, i), 1.0) for i in fixed), default=1.0)


class _Plan:
    """The join order of a schema: match positive preconditions (smallest estimate first), then free parameters."""

    def __init__(self, schema: ActionSchema, positives: list[Atom], static: frozenset[str], sizes: _Sizes) -> None:
        position = {p.name: i for i, p in enumerate(schema.parameters)}
        remaining = list(range(len(positives)))
        order: list[int] = []
        bound: set[str] = set()
        while remaining:
            best = min(remaining, key=lambda i: (sizes(positives[i], bound), positives[i].predicate not in static, i))
            remaining.remove(best)
            order.append(best)
            bound.update(a for a in positives[best].args if a.startswith("?"))
        self.matches = tuple((positives[i].predicate, terms_of(positives[i], position)) for i in order)
        self.free = tuple(i for i, p in enumerate(schema.parameters) if p.name not in bound)
        # Equality and static-negative checks run as soon as all their parameters are bound.
        levels: list[set[int]] = []
        seen: set[int] = set()
        for _, terms in self.matches:
            seen = seen | {t for t in terms if isinstance(t, int)}
            levels.append(seen)
        for i in self.free:
            seen = seen | {i}
            levels.append(seen)
        checks: list[list[tuple[bool, str, tuple[Term, ...], bool]]] = [[] for _ in range(len(levels) + 1)]
        for lit in schema.preconditions:
            is_equality = lit.atom.predicate == EQUALITY
            if not (is_equality or (not lit.positive and lit.atom.predicate in static)):
                continue
            terms = terms_of(lit.atom, position)
            needed = {t for t in terms if isinstance(t, int)}
            level = next((i + 1 for i, s in enumerate(levels) if needed <= s), 0)
            checks[level].append((is_equality, lit.atom.predicate, terms, lit.positive))
        self.checks = tuple(tuple(c) for c in checks)


class _Join:
    """The enumeration of one schema's bindings."""

    def __init__(self, schema: ActionSchema, static: frozenset[str], members: dict[str, frozenset[str]],
                 ordered: dict[str, tuple[str, ...]], sizes: _Sizes) -> None:
        self.schema = schema
        self.types = tuple(p.type for p in schema.parameters)
        self.members = members
        self.ordered = ordered
        positives = [lit.atom for lit in schema.preconditions if lit.positive and lit.atom.predicate != EQUALITY]
        self.plan = _Plan(schema, positives, static, sizes)
        self.dynamic = frozenset(a.predicate for a in positives if a.predicate not in static)
        self.adds = tuple((a.predicate, terms_of(a, {p.name: i for i, p in enumerate(schema.parameters)}))
                          for a in schema.add_effects)

    def bindings(self, index: _AtomIndex, init: set[Key]) -> Iterator[tuple[str, ...]]:
        binding: list[str | None] = [None] * len(self.types)
        if self._passes(self.plan, 0, binding, init):
            yield from self._match(self.plan, 0, binding, index, init)

    def _passes(self, plan: _Plan, level: int, binding: list[str | None], init: set[Key]) -> bool:
        for is_equality, predicate, terms, positive in plan.checks[level]:
            values = tuple(binding[t] if isinstance(t, int) else t for t in terms)
            if is_equality:
                if (values[0] == values[1]) != positive:
                    return False
            elif (predicate, values) in init:
                return False
        return True

    def _match(self, plan: _Plan, step: int, binding: list[str | None], index: _AtomIndex,
               init: set[Key]) -> Iterator[tuple[str, ...]]:
        if step == len(plan.matches):
            yield from self._enumerate(plan, 0, binding, init)
            return
        predicate, terms = plan.matches[step]
        pattern = [binding[t] if isinstance(t, int) else t for t in terms]
        for args in index.candidates(predicate, pattern):
            added: list[int] = []
            ok = True
            for term, value in zip(terms, args, strict=True):
                if isinstance(term, str):
                    ok = term == value
                elif binding[term] is None:
                    ok = value in self.members[self.types[term]]
                    if ok:
                        binding[term] = value
                        added.append(term)
                else:
                    ok = binding[term] == value
                if not ok:
                    break
            if ok and self._passes(plan, step + 1, binding, init):
                yield from self._match(plan, step + 1, binding, index, init)
            for term in added:
                binding[term] = None

    def _enumerate(self, plan: _Plan, i: int, binding: list[str | None],
                   init: set[Key]) -> Iterator[tuple[str, ...]]:
        if i == len(plan.free):
            yield tuple(v for v in binding if v is not None)
            return
        param = plan.free[i]
        level = len(plan.matches) + i + 1
        for value in self.ordered[self.types[param]]:
            binding[param] = value
            if self._passes(plan, level, binding, init):
                yield from self._enumerate(plan, i + 1, binding, init)
        binding[param] = None


def reachable_bindings(domain: Domain, problem: Problem, *,
                       deadline: float | None = None) -> tuple[dict[str, set[tuple[str, ...]]], set[Atom]]:
    """(schema name -> reachable argument tuples, relaxed-reachable atoms); PlanningTimeoutError at ``deadline``."""
    typed = objects_of(domain, problem)
    declared = {t for pair in domain.types for t in pair} | set(typed.values()) | {ROOT_TYPE}
    members = {t: frozenset(o for o, ot in typed.items() if domain.is_subtype(ot, t)) for t in declared}
    ordered = {t: tuple(sorted(m)) for t, m in members.items()}
    static = static_predicates(domain)
    init = {(a.predicate, a.args) for a in problem.init}
    sizes = _Sizes(domain, init, members)
    joins = [_Join(s, static, members, ordered, sizes) for s in domain.actions]
    index = _AtomIndex()
    for predicate, args in sorted(init):
        index.add(predicate, args)
    found: dict[str, set[tuple[str, ...]]] = {s.name: set() for s in domain.actions}
    work = list(joins)
    while work:
        new: set[Key] = set()
        for join in work:
            if deadline is not None and time.monotonic() > deadline:
                raise PlanningTimeoutError(f"grounding {problem.name} did not finish before the deadline")
            seen = found[join.schema.name]
            for count, args in enumerate(join.bindings(index, init)):
                if count & 4095 == 4095 and deadline is not None and time.monotonic() > deadline:
                    raise PlanningTimeoutError(f"grounding {problem.name} did not finish before the deadline")
                if args in seen:
                    continue
                seen.add(args)
                for predicate, terms in join.adds:
                    key = (predicate, tuple(args[t] if isinstance(t, int) else t for t in terms))
                    if key not in index.keys:
                        new.add(key)
        for predicate, args in sorted(new):
            index.add(predicate, args)
        changed = {predicate for predicate, _ in new}
        work = [j for j in joins if j.dynamic & changed]
    reached = {Atom(predicate, args) for predicate, args in index.keys}
    return found, reached

