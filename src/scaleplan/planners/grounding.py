"""Grounding: from a lifted domain and a problem to ground operators over ground atoms.

Only actions that are *relaxed reachable* from the initial state are produced
(negative preconditions ignored, delete effects ignored), with type-correct
arguments, static predicates checked against the initial state and equality /
inequality decided at grounding time. Static positive preconditions are then
dropped from the operators (they hold in every reachable state), and so are
negative preconditions on atoms that can never become true.

The order of everything is deterministic: operators are sorted by
:class:`~scaleplan.pddl.ground.GroundAction`.

>>> from scaleplan.pddl.model import ActionSchema, Atom, Domain, Literal, Predicate, Problem, TypedName
>>> move = ActionSchema("move", (TypedName("?a"), TypedName("?b")),
...     preconditions=(Literal(Atom("at", ("?a",))), Literal(Atom("=", ("?a", "?b")), positive=False)),
...     add_effects=(Atom("at", ("?b",)),), del_effects=(Atom("at", ("?a",)),))
>>> d = Domain("d", predicates=(Predicate("at", (TypedName("?x"),)),), actions=(move,))
>>> p = Problem("p", "d", objects=(TypedName("x"), TypedName("y")), init=frozenset({Atom("at", ("x",))}),
...     goal=(Literal(Atom("at", ("y",))),))
>>> [str(op.action) for op in ground(d, p).operators]
['(move x y)', '(move y x)']
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from operator import itemgetter

from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import EQUALITY, ActionSchema, Atom, Domain, Literal, Problem
from scaleplan.planners.reachability import objects_of, reachable_bindings, static_predicates, terms_of

__all__ = ["GroundTask", "Operator", "ground", "objects_of", "split_goal", "static_predicates"]


@dataclass(frozen=True)
class Operator:
    """A ground action with its (simplified) preconditions and effects.

    ``add`` and ``delete`` are disjoint: an atom both added and deleted ends up true (PDDL semantics).
    """

    action: GroundAction
    pre_pos: frozenset[Atom]
    pre_neg: frozenset[Atom]
    add: frozenset[Atom]
    delete: frozenset[Atom]

    def applicable(self, state: frozenset[Atom]) -> bool:
        return self.pre_pos <= state and self.pre_neg.isdisjoint(state)

    def apply(self, state: frozenset[Atom]) -> frozenset[Atom]:
        return (state - self.delete) | self.add


@dataclass(frozen=True)
class GroundTask:
    """A grounded planning task; states are frozensets of ground atoms (static atoms included)."""

    init: frozenset[Atom]
    goal_pos: frozenset[Atom]
    goal_neg: frozenset[Atom]
    operators: tuple[Operator, ...]
    unreachable_goal: tuple[Literal, ...] = ()
    """Goal literals that no sequence of actions can make true (empty when the goal may be reachable)."""
    _by_action: dict[GroundAction, Operator] = field(init=False, repr=False, compare=False, hash=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_by_action", {op.action: op for op in self.operators})

    @property
    def fluents(self) -> tuple[Atom, ...]:
        """Every atom an operator or the goal mentions, sorted (the atoms that matter in a state)."""
        atoms: set[Atom] = set(self.goal_pos) | self.goal_neg
        for op in self.operators:
            atoms |= op.pre_pos | op.pre_neg | op.add | op.delete
        return tuple(sorted(atoms))

    def operator(self, action: GroundAction) -> Operator | None:
        """The operator of ``action``, or None when it was pruned as unreachable or ill-typed."""
        return self._by_action.get(action)

    def applicable(self, state: frozenset[Atom], action: GroundAction) -> bool:
        op = self._by_action.get(action)
        return op is not None and op.applicable(state)

    def apply(self, state: frozenset[Atom], action: GroundAction) -> frozenset[Atom]:
        op = self._by_action.get(action)
        if op is None:
            raise KeyError(f"{action} is not an operator of this task")
        return op.apply(state)

    def is_goal(self, state: frozenset[Atom]) -> bool:
        return not self.unreachable_goal and self.goal_pos <= state and self.goal_neg.isdisjoint(state)


def ground(domain: Domain, problem: Problem, *, deadline: float | None = None) -> GroundTask:
    """Ground ``problem`` over ``domain``; ``deadline`` (``time.monotonic()`` value) raises PlanningTimeoutError."""
    found, reached = reachable_bindings(domain, problem, deadline=deadline)
    static = static_predicates(domain)
    init = frozenset(problem.init)
    atoms = {(a.predicate, a.args): a for a in reached}
    operators: list[Operator] = []
    for schema in domain.actions:
        instantiate = _Instantiate(schema, static, reached, atoms)
        operators.extend(instantiate(args) for args in sorted(found[schema.name]))
    operators.sort(key=lambda op: op.action)

    goal_pos, goal_neg, impossible = split_goal(problem.goal, init, reached, static)
    return GroundTask(init, goal_pos, goal_neg, tuple(operators), impossible)


def split_goal(goal: tuple[Literal, ...], init: frozenset[Atom], reached: set[Atom] | frozenset[Atom],
               static: frozenset[str]) -> tuple[frozenset[Atom], frozenset[Atom], tuple[Literal, ...]]:
    """(positive fluent goal atoms, negative ones, literals no plan can make true) of ``goal``, given the
    relaxed-reachable atoms ``reached`` and the ``static`` predicates (static goals are decided by ``init``)."""
    goal_pos: set[Atom] = set()
    goal_neg: set[Atom] = set()
    impossible: list[Literal] = []
    for lit in goal:
        atom = lit.atom
        if atom.predicate == EQUALITY:
            if (atom.args[0] == atom.args[1]) != lit.positive:
                impossible.append(lit)
        elif lit.positive:
            if atom not in reached or (atom.predicate in static and atom not in init):
                impossible.append(lit)
            elif atom.predicate not in static:
                goal_pos.add(atom)
        elif atom.predicate in static:
            if atom in init:
                impossible.append(lit)
        elif atom in reached:
            goal_neg.add(atom)
    return frozenset(goal_pos), frozenset(goal_neg), tuple(impossible)


def _args_getter(terms: tuple[int | str, ...]) -> Callable[[tuple[str, ...]], tuple[str, ...]]:
    """A fast ``args -> atom arguments`` for one effect or precondition template."""
    positions = [t for t in terms if isinstance(t, int)]
    if len(positions) == len(terms) > 1:
        return itemgetter(*positions)
    if len(positions) == len(terms) == 1:
        only = positions[0]
        return lambda args: (args[only],)
    return lambda args: tuple(args[t] if isinstance(t, int) else t for t in terms)


class _Instantiate:
    """Ground operators of one schema; atoms are built once per grounding and shared (``atoms``)."""

    def __init__(self, schema: ActionSchema, static: frozenset[str], reached: set[Atom],
                 atoms: dict[tuple[str, tuple[str, ...]], Atom]) -> None:
        position = {p.name: i for i, p in enumerate(schema.parameters)}
        self.name = schema.name
        self.reached = reached
        self.atoms = atoms
        # Equality and static preconditions were decided while grounding.
        kept = [lit for lit in schema.preconditions
                if lit.atom.predicate != EQUALITY and lit.atom.predicate not in static]

        def templates(atoms: list[Atom]) -> list[tuple[str, Callable[[tuple[str, ...]], tuple[str, ...]]]]:
            return [(a.predicate, _args_getter(terms_of(a, position))) for a in atoms]

        self.pre_pos = templates([lit.atom for lit in kept if lit.positive])
        self.pre_neg = templates([lit.atom for lit in kept if not lit.positive])
        self.add = templates(list(schema.add_effects))
        self.delete = templates(list(schema.del_effects))

    def atoms_of(self, templates: list[tuple[str, Callable[[tuple[str, ...]], tuple[str, ...]]]],
                 args: tuple[str, ...]) -> frozenset[Atom]:
        out = []
        for predicate, getter in templates:
            key = (predicate, getter(args))
            atom = self.atoms.get(key)
            if atom is None:
                atom = self.atoms[key] = Atom(*key)
            out.append(atom)
        return frozenset(out)

    def __call__(self, args: tuple[str, ...]) -> Operator:
        add = self.atoms_of(self.add, args)
        delete = self.atoms_of(self.delete, args) - add
        return Operator(GroundAction(self.name, args), self.atoms_of(self.pre_pos, args),
                        frozenset(a for a in self.atoms_of(self.pre_neg, args) if a in self.reached), add,
                        frozenset(a for a in delete if a in self.reached))
