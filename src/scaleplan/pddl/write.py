"""Write the model back as PDDL text any planner can read; deterministic (sorted where order does not matter).

>>> from scaleplan.pddl.model import Atom, Literal, Problem, TypedName
>>> print(problem_to_pddl(Problem("p", "d", (TypedName("b", "block"), TypedName("a", "block")),
...       frozenset({Atom("clear", ("a",))}), (Literal(Atom("clear", ("b",))),))))
(define (problem p)
  (:domain d)
  (:objects
    a b - block)
  (:init
    (clear a))
  (:goal (and
    (clear b))))
<BLANKLINE>
"""

from __future__ import annotations

from collections.abc import Iterable
from itertools import groupby

from scaleplan.pddl.model import ROOT_TYPE, ActionSchema, Domain, Literal, Problem, TypedName


def _grouped_objects(names: Iterable[TypedName], indent: str) -> str:
    """Objects one line per type, sorted by type then name."""
    items = sorted(names, key=lambda n: (n.type, n.name))
    lines = []
    for type_name, group in groupby(items, key=lambda n: n.type):
        lines.append(indent + " ".join(n.name for n in group) + f" - {type_name}")
    return "\n".join(lines)


def _conjunction(literals: Iterable[str], indent: str) -> str:
    items = list(literals)
    if not items:
        return "(and)"
    return "(and\n" + "\n".join(indent + s for s in items) + ")"


def _parameters(parameters: Iterable[TypedName]) -> str:
    # A parameter of type object is written bare when no typed parameter follows it (untyped domains need
    # that); before a typed one it needs "- object", or "?o ?l - location" would make ?o a location.
    params = list(parameters)
    words = []
    for i, p in enumerate(params):
        typed_later = any(q.type != ROOT_TYPE for q in params[i + 1:])
        words.append(str(p) if p.type != ROOT_TYPE or typed_later else p.name)
    return " ".join(words)


def _action_to_pddl(action: ActionSchema) -> str:
    params = _parameters(action.parameters)
    pre = _conjunction((str(lit) for lit in sorted(set(action.preconditions))), "      ")
    effects = [str(a) for a in sorted(set(action.add_effects))]
    effects += [str(Literal(a, positive=False)) for a in sorted(set(action.del_effects))]
    return (
        f"  (:action {action.name}\n"
        f"    :parameters ({params})\n"
        f"    :precondition {pre}\n"
        f"    :effect {_conjunction(effects, '      ')})"
    )


def domain_to_pddl(domain: Domain) -> str:
    """The domain as PDDL text (predicates, types, constants and actions sorted by name)."""
    out = [f"(define (domain {domain.name})"]
    if domain.requirements:
        out.append(f"  (:requirements {' '.join(sorted(set(domain.requirements)))})")
    if domain.types:
        out.append("  (:types\n" + _grouped_objects((TypedName(t, p) for t, p in domain.types), "    ") + ")")
    if domain.constants:
        out.append("  (:constants\n" + _grouped_objects(domain.constants, "    ") + ")")
    preds = []
    for p in sorted(domain.predicates, key=lambda p: p.name):
        params = _parameters(p.parameters)
        preds.append(f"    ({p.name}{' ' + params if params else ''})")
    out.append("  (:predicates\n" + "\n".join(preds) + ")" if preds else "  (:predicates)")
    for a in sorted(domain.actions, key=lambda a: a.name):
        out.append(_action_to_pddl(a))
    return "\n".join(out) + ")\n"


def problem_to_pddl(problem: Problem) -> str:
    """The problem as PDDL text (objects grouped by type, init and goal sorted)."""
    out = [f"(define (problem {problem.name})", f"  (:domain {problem.domain_name})"]
    if problem.objects:
        out.append("  (:objects\n" + _grouped_objects(problem.objects, "    ") + ")")
    init = "\n".join(f"    {a}" for a in sorted(problem.init))
    out.append("  (:init\n" + init + ")" if init else "  (:init)")
    goal = _conjunction((str(lit) for lit in sorted(set(problem.goal))), "    ")
    out.append(f"  (:goal {goal})")
    return "\n".join(out) + ")\n"
