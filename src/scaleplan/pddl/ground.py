"""Ground-level PDDL semantics: ground actions, substitution, and what an action does to a state.

A state is a frozenset of ground atoms (the closed-world assumption: what is not in it
is false). Applying an action instantiates its schema with the action's arguments and
returns a new state; an atom both added and deleted ends up true, as PDDL says.
Preconditions are not checked here - :mod:`scaleplan.validator` checks and explains them.

>>> from scaleplan.pddl.model import ActionSchema, Domain, Literal, Predicate, TypedName
>>> at = Predicate("at", (TypedName("?x"),))
>>> move = ActionSchema("move", (TypedName("?a"), TypedName("?b")), (Literal(Atom("at", ("?a",))),),
...     add_effects=(Atom("at", ("?b",)),), del_effects=(Atom("at", ("?a",)),))
>>> d = Domain("d", predicates=(at,), actions=(move,))
>>> after = apply(d, frozenset({Atom("at", ("x",))}), GroundAction("move", ("x", "y")))
>>> sorted(str(a) for a in after)
['(at y)']
>>> holds(after, [Literal(Atom("at", ("x",)), positive=False)])
True
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from scaleplan.errors import InputError
from scaleplan.pddl.model import ActionSchema, Atom, Domain, Literal

State = frozenset[Atom]


@dataclass(frozen=True, order=True)
class GroundAction:
    """An action schema name applied to object names.

    >>> str(GroundAction("pickupobject", ("robot1", "apple_1")))
    '(pickupobject robot1 apple_1)'
    >>> GroundAction.parse("(PickupObject robot1 apple_1)")
    GroundAction(name='pickupobject', args=('robot1', 'apple_1'))
    """

    name: str
    args: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.name or any(not a for a in self.args):
            raise ValueError(f"a ground action needs a name and non-empty arguments, got {self.name!r} {self.args!r}")

    def __str__(self) -> str:
        return f"({' '.join((self.name, *self.args))})"

    @classmethod
    def parse(cls, text: str) -> GroundAction:
        """``"(name a b)"`` (a line of a Fast Downward ``sas_plan``), lower-cased; ValueError if malformed."""
        body = text.strip()
        if not (body.startswith("(") and body.endswith(")")):
            raise ValueError(f"not a ground action: {text!r} (expected '(name arg ...)')")
        words = body[1:-1].lower().split()
        if not words or any(c in w for w in words for c in "()"):
            raise ValueError(f"not a ground action: {text!r} (expected '(name arg ...)')")
        return cls(words[0], tuple(words[1:]))


def substitute(atom: Atom, binding: Mapping[str, str]) -> Atom:
    """``atom`` with its variables replaced by their values in ``binding`` (unbound ones kept)."""
    return Atom(atom.predicate, tuple(binding.get(a, a) for a in atom.args))


@dataclass(frozen=True)
class GroundEffects:
    """A schema instantiated with arguments: its preconditions, and its effects (``add`` and ``delete`` disjoint)."""

    preconditions: tuple[Literal, ...]
    add: frozenset[Atom]
    delete: frozenset[Atom]


def instantiate(schema: ActionSchema, args: Sequence[str]) -> GroundEffects:
    """``schema`` with its parameters bound to ``args`` (as many as it has parameters)."""
    binding = dict(zip((p.name for p in schema.parameters), args, strict=True))
    pre = tuple(Literal(substitute(lit.atom, binding), lit.positive) for lit in schema.preconditions)
    add = frozenset(substitute(a, binding) for a in schema.add_effects)
    return GroundEffects(pre, add, frozenset(substitute(a, binding) for a in schema.del_effects) - add)


def apply(domain: Domain, state: State, action: GroundAction) -> State:
    """The state after ``action`` (its effects applied, preconditions not checked)."""
    try:
        schema = domain.action(action.name)
    except KeyError:
        raise InputError(f"{action} is not an action of domain {domain.name}") from None
    if len(schema.parameters) != len(action.args):
        raise InputError(f"{action} has {len(action.args)} arguments; {schema.name} takes {len(schema.parameters)}")
    effects = instantiate(schema, action.args)
    return frozenset((state - effects.delete) | effects.add)


def apply_all(domain: Domain, state: State, actions: Iterable[GroundAction]) -> State:
    """The state after ``actions``, one after the other."""
    for action in actions:
        state = apply(domain, state, action)
    return state


def holds(state: State, goal: Sequence[Literal]) -> bool:
    """Every literal of ``goal`` is true in ``state``."""
    return all((lit.atom in state) == lit.positive for lit in goal)
