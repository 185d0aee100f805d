"""The action graph of a domain (Scale-Plan §III-A): which action schemas can set up which.

One node per action schema. ``PRE`` and ``EFF`` are sets of literal *signatures* (the paper's sets of
predicates, extended to signed literals). For an action ``a``:

* ``PRE(a)`` is the set of signatures of its precondition literals that some action can make true: a
  positive literal whose predicate some action adds, a negative one whose predicate some action deletes.
  A signature is the predicate symbol, the sign and the declared types of its arguments, e.g.
  ``holding(robot, knife)`` for ``(holding ?r ?k)`` with ``?r - robot ?k - knife``, ``¬shut(item)`` for
  ``(not (shut ?p))`` (a constant contributes its declared type).
* ``EFF(a)`` is the set of signatures of its add effects (positive) and delete effects (negative).

A negative precondition is satisfied by an effect that deletes the atom: ``¬shut(item)`` in
``PRE(putobject)`` matches ``¬shut(item)`` in ``EFF(openobject)``.

Two signatures *match* when they have the same predicate symbol and sign and, position by position, one
argument type is a subtype of the other (the two types can denote a common object: an effect
``holding(robot, item)`` can produce a needed ``holding(robot, knife)`` and vice versa). Set operations
below use this matching: ``PRE(a2) ⊆ EFF(a1)`` means every signature of ``PRE(a2)`` matches some signature
of ``EFF(a1)``; ``PRE(a2) ∩ EFF(a1) ≠ ∅`` means at least one does.

Edges (self-loops are left out: an action never needs itself to start):

* **strict** ``a1 -> a2`` iff ``PRE(a2)`` is non-empty and ``PRE(a2) ⊆ EFF(a1)``;
* **relaxed** ``a1 -> a2`` iff it is not strict, ``PRE(a2) ∩ EFF(a1) ≠ ∅``, and ``a2``
  has no incoming strict edge or ``a1`` has no outgoing strict edge.

Why leave out literals no action can make true (static predicates - object kinds, capabilities,
placement rules - and, e.g., ``(not (sliced ?t))`` when nothing un-slices): they can only hold because the
initial state says so; no action can supply them, so they would only ever block strict edges. An action
whose ``PRE`` is then empty can start from the initial state alone, so it gets no strict edge (an empty set
is a subset of everything, which would make every action its strict parent).

>>> from scaleplan.pddl.model import ActionSchema, Atom, Domain, Literal, Predicate, TypedName
>>> d = Domain("d", types=(("x", "object"),), predicates=(Predicate("p", (TypedName("?v", "x"),)),
...     Predicate("q", (TypedName("?v", "x"),))),
...     actions=(ActionSchema("make", (TypedName("?v", "x"),), add_effects=(Atom("p", ("?v",)),)),
...              ActionSchema("use", (TypedName("?v", "x"),), (Literal(Atom("p", ("?v",))),),
...                           add_effects=(Atom("q", ("?v",)),))))
>>> action_graph(d).strict_edges
(('make', 'use'),)
"""

from __future__ import annotations

import functools
import json
from dataclasses import dataclass

from scaleplan.pddl.model import EQUALITY, ActionSchema, Atom, Domain


@dataclass(frozen=True, order=True)
class Signature:
    """A literal's predicate symbol with argument types: ``holding(robot, knife)``, ``¬shut(item)``."""

    predicate: str
    types: tuple[str, ...] = ()
    positive: bool = True

    def __str__(self) -> str:
        return f"{'' if self.positive else '¬'}{self.predicate}({', '.join(self.types)})"


def fluent_predicates(domain: Domain) -> frozenset[str]:
    """Predicates some action adds or deletes; the others are static (fixed by the initial state)."""
    return frozenset(a.predicate for act in domain.actions for a in (*act.add_effects, *act.del_effects))


def signature(domain: Domain, action: ActionSchema, atom: Atom, positive: bool = True) -> Signature:
    """The signature of ``atom`` (negated unless ``positive``) as it appears in ``action``.

    Variables are typed by the action's parameters, constants by their declaration.
    """
    param_types = {p.name: p.type for p in action.parameters}
    const_types = {c.name: c.type for c in domain.constants}
    types = tuple(param_types.get(a) or const_types.get(a, "object") for a in atom.args)
    return Signature(atom.predicate, types, positive)


def effect_signatures(domain: Domain, action: ActionSchema) -> tuple[Signature, ...]:
    """``EFF(a)``: add effects as positive, delete effects as negative signatures (sorted)."""
    found = {signature(domain, action, atom) for atom in action.add_effects}
    found |= {signature(domain, action, atom, positive=False) for atom in action.del_effects}
    return tuple(sorted(found))


def precondition_signatures(domain: Domain, action: ActionSchema) -> tuple[Signature, ...]:
    """``PRE(a)``: the precondition literals some action can make true, as signatures (sorted).

    A positive literal counts when some action adds its predicate, a negative one when some action
    deletes it; the rest (static facts, equality, ``(not (sliced ?t))`` when nothing un-slices) can only
    hold from the initial state.
    """
    added = {atom.predicate for act in domain.actions for atom in act.add_effects}
    deleted = {atom.predicate for act in domain.actions for atom in act.del_effects}
    return tuple(
        sorted(
            {
                signature(domain, action, lit.atom, lit.positive)
                for lit in action.preconditions
                if lit.atom.predicate != EQUALITY and lit.atom.predicate in (added if lit.positive else deleted)
            }
        )
    )


def compatible(domain: Domain, a: str, b: str) -> bool:
    """Can some object have both types (one is a subtype of the other)?"""
    return domain.is_subtype(a, b) or domain.is_subtype(b, a)


def matches(domain: Domain, needed: Signature, produced: Signature) -> bool:
    return (
        needed.predicate == produced.predicate
        and needed.positive == produced.positive
        and len(needed.types) == len(produced.types)
        and all(compatible(domain, n, p) for n, p in zip(needed.types, produced.types, strict=True))
    )


@dataclass(frozen=True)
class ActionGraph:
    """Nodes (action names, sorted), their PRE/EFF signatures, strict and relaxed edges (sorted pairs)."""

    domain_name: str
    nodes: tuple[str, ...]
    pre: tuple[tuple[Signature, ...], ...]
    eff: tuple[tuple[Signature, ...], ...]
    static_predicates: tuple[str, ...]
    strict_edges: tuple[tuple[str, str], ...]
    relaxed_edges: tuple[tuple[str, str], ...]

    def __post_init__(self) -> None:
        if len(self.pre) != len(self.nodes) or len(self.eff) != len(self.nodes):
            raise ValueError("one PRE and one EFF per node")
        known = set(self.nodes)
        for a, b in (*self.strict_edges, *self.relaxed_edges):
            if a not in known or b not in known:
                raise ValueError(f"edge {a} -> {b} names an unknown action")

    @property
    def edges(self) -> tuple[tuple[str, str], ...]:
        return tuple(sorted({*self.strict_edges, *self.relaxed_edges}))

    def predecessors(self, action: str, *, strict_only: bool = False) -> tuple[str, ...]:
        """Actions with an edge into ``action`` (sorted)."""
        edges = self.strict_edges if strict_only else self.edges
        return tuple(sorted({a for a, b in edges if b == action}))

    def successors(self, action: str, *, strict_only: bool = False) -> tuple[str, ...]:
        edges = self.strict_edges if strict_only else self.edges
        return tuple(sorted({b for a, b in edges if a == action}))

    def backward_closure(self, actions: tuple[str, ...]) -> tuple[str, ...]:
        """The paper's backward DFS from ``actions``: every action with a path of edges into them (sorted).

        Strict predecessors are explored before relaxed ones (:meth:`backward_order` gives the visit order).
        """
        return tuple(sorted(self.backward_order(actions)))

    def backward_order(self, actions: tuple[str, ...]) -> tuple[str, ...]:
        """The order the backward DFS first reaches each action: the start actions, then strict, then relaxed."""
        strict = {n: self.predecessors(n, strict_only=True) for n in self.nodes}
        relaxed = {n: tuple(sorted({a for a, b in self.relaxed_edges if b == n})) for n in self.nodes}
        seen: dict[str, None] = {}
        stack = list(reversed(actions))
        while stack:
            node = stack.pop()
            if node in seen:
                continue
            seen[node] = None
            # pushed last, popped first: strict predecessors before relaxed ones
            stack.extend(reversed(relaxed.get(node, ())))
            stack.extend(reversed(strict.get(node, ())))
        return tuple(seen)

    def to_text(self) -> str:
        lines = [
            f"action graph of {self.domain_name}: {len(self.nodes)} actions, "
            f"{len(self.strict_edges)} strict and {len(self.relaxed_edges)} relaxed edges"
        ]
        if self.static_predicates:
            lines.append(f"static predicates (not in PRE): {', '.join(self.static_predicates)}")
        for name, pre, eff in zip(self.nodes, self.pre, self.eff, strict=True):
            lines.append(f"{name}")
            lines.append(f"  PRE: {', '.join(map(str, pre)) or '-'}")
            lines.append(f"  EFF: {', '.join(map(str, eff)) or '-'}")
        lines.append("strict edges:")
        lines.extend(f"  {a} -> {b}" for a, b in self.strict_edges)
        lines.append("relaxed edges:")
        lines.extend(f"  {a} -> {b}" for a, b in self.relaxed_edges)
        return "\n".join(lines) + "\n"

    def to_json(self) -> str:
        data = {
            "domain": self.domain_name,
            "static_predicates": list(self.static_predicates),
            "nodes": [
                {"name": n, "pre": [str(s) for s in pre], "eff": [str(s) for s in eff]}
                for n, pre, eff in zip(self.nodes, self.pre, self.eff, strict=True)
            ],
            "strict_edges": [list(e) for e in self.strict_edges],
            "relaxed_edges": [list(e) for e in self.relaxed_edges],
        }
        return json.dumps(data, indent=2) + "\n"

    def to_dot(self) -> str:
        lines = [f'digraph "{self.domain_name}" {{', "  rankdir=LR;", "  node [shape=box];"]
        lines.extend(f'  "{n}";' for n in self.nodes)
        lines.extend(f'  "{a}" -> "{b}";' for a, b in self.strict_edges)
        lines.extend(f'  "{a}" -> "{b}" [style=dashed];' for a, b in self.relaxed_edges)
        lines.append("}")
        return "\n".join(lines) + "\n"


def _subset(domain: Domain, needed: tuple[Signature, ...], produced: tuple[Signature, ...]) -> bool:
    return all(any(matches(domain, n, p) for p in produced) for n in needed)


def _intersects(domain: Domain, needed: tuple[Signature, ...], produced: tuple[Signature, ...]) -> bool:
    return any(matches(domain, n, p) for n in needed for p in produced)


@functools.cache
def action_graph(domain: Domain) -> ActionGraph:
    """The action graph of ``domain``, built once per (equal) domain."""
    fluents = fluent_predicates(domain)
    actions = sorted(domain.actions, key=lambda a: a.name)
    pre = tuple(precondition_signatures(domain, a) for a in actions)
    eff = tuple(effect_signatures(domain, a) for a in actions)
    names = tuple(a.name for a in actions)
    strict = []
    for i, a1 in enumerate(names):
        for j, a2 in enumerate(names):
            if i != j and pre[j] and _subset(domain, pre[j], eff[i]):
                strict.append((a1, a2))
    has_in = {b for _, b in strict}
    has_out = {a for a, _ in strict}
    strict_set = set(strict)
    relaxed = []
    for i, a1 in enumerate(names):
        for j, a2 in enumerate(names):
            if i == j or (a1, a2) in strict_set:
                continue
            if _intersects(domain, pre[j], eff[i]) and (a2 not in has_in or a1 not in has_out):
                relaxed.append((a1, a2))
    statics = tuple(sorted({p.name for p in domain.predicates} - fluents))
    return ActionGraph(domain.name, names, pre, eff, statics, tuple(sorted(strict)), tuple(sorted(relaxed)))
