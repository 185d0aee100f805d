"""The PDDL model every stage shares: frozen values, checked where they are built.

Supported fragment (anything else is rejected by the parser with a PDDLError naming
the construct): typed STRIPS with negative preconditions and equality, i.e.
``:strips :typing :negative-preconditions :equality``. Preconditions and goals are
conjunctions of literals; effects are conjunctions of add and delete atoms.

Names are kept as written, lower-cased (PDDL is case-insensitive). Variables
start with ``?``. Equality is the atom with predicate ``"="``.

>>> at = Atom("at", ("?r", "?o"))
>>> str(Literal(at, positive=False))
'(not (at ?r ?o))'
"""

from __future__ import annotations

from dataclasses import dataclass, field
from itertools import chain
from operator import attrgetter

EQUALITY = "="
ROOT_TYPE = "object"


@dataclass(frozen=True, order=True)
class Atom:
    """A predicate applied to terms (variables like ``?x`` or object names)."""

    predicate: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"({' '.join((self.predicate, *self.args))})"

    @property
    def is_ground(self) -> bool:
        return not any(a.startswith("?") for a in self.args)


@dataclass(frozen=True, order=True)
class Literal:
    """An atom or its negation."""

    atom: Atom
    positive: bool = True

    def __str__(self) -> str:
        return str(self.atom) if self.positive else f"(not {self.atom})"


@dataclass(frozen=True, order=True)
class TypedName:
    """A typed parameter (``?r - robot``), constant or object (``apple_1 - apple``)."""

    name: str
    type: str = ROOT_TYPE

    def __str__(self) -> str:
        return f"{self.name} - {self.type}"


@dataclass(frozen=True)
class Predicate:
    """A predicate declaration: name and typed parameters."""

    name: str
    parameters: tuple[TypedName, ...] = ()

    @property
    def arity(self) -> int:
        return len(self.parameters)


@dataclass(frozen=True)
class ActionSchema:
    """A lifted action: typed parameters, precondition literals, add and delete effects."""

    name: str
    parameters: tuple[TypedName, ...] = ()
    preconditions: tuple[Literal, ...] = ()
    add_effects: tuple[Atom, ...] = ()
    del_effects: tuple[Atom, ...] = ()

    def __post_init__(self) -> None:
        names = [p.name for p in self.parameters]
        if len(set(names)) != len(names):
            raise ValueError(f"action {self.name}: repeated parameter name in {names}")
        declared = set(names)
        for atom in (
            *(lit.atom for lit in self.preconditions),
            *self.add_effects,
            *self.del_effects,
        ):
            for arg in atom.args:
                if arg.startswith("?") and arg not in declared:
                    raise ValueError(f"action {self.name}: variable {arg} in {atom} is not a parameter")


@dataclass(frozen=True)
class Domain:
    """A PDDL domain. ``types`` maps each declared type to its parent, as sorted pairs."""

    name: str
    requirements: tuple[str, ...] = ()
    types: tuple[tuple[str, str], ...] = ()
    constants: tuple[TypedName, ...] = ()
    predicates: tuple[Predicate, ...] = ()
    actions: tuple[ActionSchema, ...] = ()
    _parents: dict[str, str] = field(init=False, repr=False, compare=False, hash=False)

    def __post_init__(self) -> None:
        parents = dict(self.types)
        object.__setattr__(self, "_parents", parents)
        known_types = {ROOT_TYPE, *parents, *parents.values()}
        signatures = {p.name: p for p in self.predicates}
        for p in self.predicates:
            for param in p.parameters:
                if param.type not in known_types:
                    raise ValueError(f"predicate {p.name}: unknown type {param.type}")
        for c in self.constants:
            if c.type not in known_types:
                raise ValueError(f"constant {c.name}: unknown type {c.type}")
        seen_actions: set[str] = set()
        for a in self.actions:
            if a.name in seen_actions:
                raise ValueError(f"action {a.name} is defined twice")
            seen_actions.add(a.name)
            for param in a.parameters:
                if param.type not in known_types:
                    raise ValueError(f"action {a.name}: parameter {param.name} has unknown type {param.type}")
            for atom in (*(lit.atom for lit in a.preconditions), *a.add_effects, *a.del_effects):
                if atom.predicate == EQUALITY:
                    if len(atom.args) != 2:
                        raise ValueError(f"action {a.name}: equality takes two terms, got {atom}")
                    continue
                sig = signatures.get(atom.predicate)
                if sig is None:
                    raise ValueError(f"action {a.name}: unknown predicate {atom.predicate} in {atom}")
                if sig.arity != len(atom.args):
                    raise ValueError(
                        f"action {a.name}: {atom.predicate} takes {sig.arity} arguments, got {len(atom.args)} in {atom}"
                    )

    def action(self, name: str) -> ActionSchema:
        """The action schema called ``name`` (case-insensitive); KeyError if none."""
        wanted = name.lower()
        for a in self.actions:
            if a.name.lower() == wanted:
                return a
        raise KeyError(name)

    def predicate(self, name: str) -> Predicate:
        for p in self.predicates:
            if p.name == name:
                return p
        raise KeyError(name)

    def supertypes(self, type_name: str) -> tuple[str, ...]:
        """``type_name`` and its ancestors up to ``object``, nearest first."""
        chain = [type_name]
        while chain[-1] != ROOT_TYPE:
            parent = self._parents.get(chain[-1], ROOT_TYPE)
            if parent in chain:
                raise ValueError(f"type hierarchy has a cycle through {parent}")
            chain.append(parent)
        return tuple(chain)

    def is_subtype(self, type_name: str, ancestor: str) -> bool:
        return ancestor in self.supertypes(type_name)


@dataclass(frozen=True)
class Problem:
    """A PDDL problem: objects, initial ground atoms, a conjunctive goal."""

    name: str
    domain_name: str
    objects: tuple[TypedName, ...] = ()
    init: frozenset[Atom] = frozenset()
    goal: tuple[Literal, ...] = ()

    def __post_init__(self) -> None:
        names = [o.name for o in self.objects]
        if len(set(names)) != len(names):
            dupes = sorted({n for n in names if names.count(n) > 1})
            raise ValueError(f"problem {self.name}: objects declared twice: {', '.join(dupes)}")
        if any(self.init is seen for seen in _GROUND_INITS):
            return  # a problem rebuilt with another goal or name shares its checked init
        names_used = set(chain.from_iterable(map(attrgetter("args"), self.init)))
        if any(n.startswith("?") for n in names_used):
            atom = min(a for a in self.init if not a.is_ground)
            raise ValueError(f"problem {self.name}: initial atom {atom} is not ground")
        _GROUND_INITS.insert(0, self.init)
        del _GROUND_INITS[8:]

    def object_type(self, name: str) -> str:
        for o in self.objects:
            if o.name == name:
                return o.type
        raise KeyError(name)


_GROUND_INITS: list[frozenset[Atom]] = []
"""The last few initial states found ground, by identity: a job builds many problems over one init."""
