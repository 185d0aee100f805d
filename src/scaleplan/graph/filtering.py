"""Task-relevant filtering (Scale-Plan §III-A.1): keep only the actions and objects some terminal actions need.

Input: a domain, a full problem (the whole scene) and *terminal actions*, ground
actions over problem objects. An argument that starts with ``?`` (e.g. ``"?r"`` or
``"?"``) is left **open**: any object of the parameter's type may fill it (this is
how a terminal action leaves its robot unassigned).

The search is the paper's backward DFS from the terminal actions, done at the level
of (ground) atoms and objects rather than schemas only, so that it also finds the
objects a task needs (:func:`filter_problem` explains the rules). Output: a
:class:`FilteredProblem` whose domain keeps the action schemas ``A_fil`` and whose
problem keeps the objects ``O_fil``, the initial atoms over them and the goal; both
print as ordinary PDDL.

Sufficiency. Every plan of the filtered problem is a plan of the full one: it uses
the same action schemas over a subset of the objects, and the filtered initial
state is the full one restricted to atoms over those objects, which is exactly what
the actions can see. The other direction (full solvable => filtered solvable)
rests on the relevance argument in ``docs/action-graph-and-filtering.md``: every
achiever of a needed atom is followed, and only the choice of *new* objects for an
achiever's free parameters is narrowed, to objects that can actually satisfy the
achiever's preconditions (from the initial state or from other kept actions).
Property tests check it with a complete search on generated scenes.

>>> from scaleplan.pddl.parse import parse_domain, parse_problem
>>> d = parse_domain('''(define (domain d) (:requirements :strips :typing) (:types r o)
...   (:predicates (at ?r - r ?o - o) (got ?r - r ?o - o))
...   (:action go :parameters (?r - r ?o - o) :precondition (and) :effect (at ?r ?o))
...   (:action get :parameters (?r - r ?o - o) :precondition (at ?r ?o) :effect (got ?r ?o)))''')
>>> p = parse_problem('''(define (problem p) (:domain d) (:objects bot - r a b c - o) (:init)
...   (:goal (got bot a)))''', d)
>>> from scaleplan.pddl.ground import GroundAction
>>> f = filter_problem(d, p, [GroundAction("get", ("?", "a"))])
>>> f.relevant_objects, f.kept_actions, f"{f.object_ratio:.2f}"
(('a', 'bot'), ('get', 'go'), '0.50')
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Protocol

from scaleplan.errors import InputError, UnknownObjectError
from scaleplan.graph.action_graph import Signature, action_graph, effect_signatures, matches
from scaleplan.graph.relevance import InitIndex, Relevance, bind
from scaleplan.pddl.model import ROOT_TYPE, ActionSchema, Atom, Domain, Literal, Problem

OPEN = "?"


class TerminalLike(Protocol):
    """A ground action (``scaleplan.pddl.ground.GroundAction`` fits): a schema name and arguments."""

    @property
    def name(self) -> str: ...

    @property
    def args(self) -> tuple[str, ...]: ...


def is_open(arg: str) -> bool:
    """An argument left open for the filter (and the planner) to choose."""
    return arg.startswith(OPEN)


@dataclass(frozen=True)
class FilteredProblem:
    """The filtered domain and problem, and what was kept out of how much."""

    domain: Domain
    problem: Problem
    kept_actions: tuple[str, ...]
    relevant_objects: tuple[str, ...]
    graph_actions: tuple[str, ...] = ()
    """The paper's schema-level backward DFS over the action graph (:func:`graph_search`)."""
    full_action_count: int = 0
    full_object_count: int = 0
    mode: str = "relevance"
    """How it was filtered: ``graph``, ``relevance`` (see :func:`filter_problem`), or ``none``."""

    @property
    def object_ratio(self) -> float:
        """|O_fil| / |O| (1.0 for a problem without objects)."""
        return len(self.relevant_objects) / self.full_object_count if self.full_object_count else 1.0

    @property
    def action_ratio(self) -> float:
        """|A_fil| / |A|."""
        return len(self.kept_actions) / self.full_action_count if self.full_action_count else 1.0


def _check_terminal(domain: Domain, types: dict[str, str], terminal: TerminalLike) -> ActionSchema:
    try:
        schema = domain.action(terminal.name)
    except KeyError:
        names = ", ".join(a.name for a in domain.actions)
        raise InputError(
            f"terminal action {terminal.name!r} is not an action of domain {domain.name}: {names}"
        ) from None
    if len(terminal.args) != len(schema.parameters):
        raise InputError(
            f"terminal action {terminal.name} takes {len(schema.parameters)} arguments "
            f"({' '.join(str(p) for p in schema.parameters)}), got {len(terminal.args)}"
        )
    for arg, param in zip(terminal.args, schema.parameters, strict=True):
        if is_open(arg):
            continue
        if arg not in types:
            raise UnknownObjectError(f"terminal action {terminal.name}: {arg} is not an object of the problem")
        if not domain.is_subtype(types[arg], param.type):
            raise InputError(f"terminal action {terminal.name}: {arg} is a {types[arg]}, not a {param.type}")
    return schema


def goal_from_terminal(domain: Domain, terminal: Iterable[TerminalLike]) -> tuple[Literal, ...]:
    """Goal literals the terminal actions achieve: their add effects over bound arguments (sorted).

    Effects that mention an open argument (typically the robot: ``(handempty ?r)``) are robot-specific
    and left out, and so are atoms some later terminal action deletes.
    """
    goal: dict[Atom, bool] = {}
    for t in terminal:
        try:
            schema = domain.action(t.name)
        except KeyError:
            raise InputError(f"terminal action {t.name!r} is not an action of domain {domain.name}") from None
        binding = {p.name: a for p, a in zip(schema.parameters, t.args, strict=True) if not is_open(a)}
        for atom in schema.del_effects:
            goal.pop(bind(atom, binding), None)
        for atom in schema.add_effects:
            bound = bind(atom, binding)
            if bound.is_ground:
                goal[bound] = True
    return tuple(sorted(Literal(a) for a in goal))


FILTER_MODES = ("graph", "relevance")
"""``graph``: the paper's search over the action graph; ``relevance``: the ground-atom closure (ours)."""


def graph_search(domain: Domain, types: dict[str, str], terminal_schemas: Iterable[str],
                 goal: Sequence[Literal]) -> tuple[str, ...]:
    """``A_fil`` of mode ``graph``: the backward DFS over the action graph (sorted).

    It starts from the terminal actions' schemas and, for each goal literal, the schemas whose effect
    signature can make it true (the goal as one more terminal node: a literal the simulator makes true
    by itself, like ``(hot bread_1)`` in a running toaster, has no terminal action proposing it).
    """
    graph = action_graph(domain)
    start = dict.fromkeys(sorted(terminal_schemas))
    schemas = sorted(domain.actions, key=lambda a: a.name)
    for lit in goal:
        needed = Signature(lit.atom.predicate, tuple(types.get(a, ROOT_TYPE) for a in lit.atom.args), lit.positive)
        for schema in schemas:
            if any(matches(domain, needed, produced) for produced in effect_signatures(domain, schema)):
                start[schema.name] = None
    return graph.backward_closure(tuple(start))


def filter_problem(
    domain: Domain,
    problem: Problem,
    terminal: Sequence[TerminalLike],
    goal: Sequence[Literal] | None = None,
    *,
    mode: str = "relevance",
) -> FilteredProblem:
    """Keep the actions and objects the terminal actions (and the goal) need.

    Goal: ``goal`` if given, else the problem's goal, else :func:`goal_from_terminal`.

    Mode ``graph`` (the paper's): ``A_fil`` is :func:`graph_search`; objects come from the groundings of
    those schemas that the rules below find, binding parameters through the terminal actions' arguments
    and the initial state's relations (achievers are taken from ``A_fil`` only, so a schema the graph
    misses is never used). Mode ``relevance`` (ours): the rules below with every schema of the domain as a
    possible achiever; ``A_fil`` is the set of schemas of the kept ground actions.

    The search keeps *needed atoms* (positive and negative) and *relevant ground actions*:

    1. The goal literals are needed; each terminal action is expanded (open arguments chosen as below).
    2. A relevant ground action needs its fluent preconditions (static ones and equality are checked
       against the initial state: an action they rule out is never kept).
    3. Every action schema that adds a needed atom (or deletes an atom whose negation is needed) is an
       achiever: its parameters in that effect are bound by the atom, the others are free.
    4. A free parameter takes the objects that can satisfy its fluent preconditions - from the initial
       state or from the effects of actions already kept (``(in apple_1 ?from)`` picks the receptacle the
       apple starts in; ``(holding ?r ?o)`` when restoring ``(handempty ?r)`` picks what the robot picked
       up) - and that pass its static preconditions. A parameter with no fluent precondition takes the
       relevant objects that pass. If that leaves nothing, it takes every object its static facts and type
       allow (the slicers, for slicing), one per group of interchangeable objects - unless the needed
       atom already holds initially (then the achiever only restores it, and restoring never needs a new
       object to satisfy a fluent), or the parameter names where something lies or who holds it and the
       action takes it from there (``(in ?o ?from)`` of a pickup: a new such place would be a detour, never
       the way to a need). An open first argument of a terminal action (the actor, i.e. the robot) keeps
       every allowed object.
    5. Repeat until nothing changes; then keep the actions reachable (relaxed) from the initial state.

    ``A_fil`` is the set of schemas of the kept ground actions; ``O_fil`` their arguments, the goal's
    objects and the terminal actions' bound arguments.
    """
    if mode not in FILTER_MODES:
        raise InputError(f"unknown filtering mode {mode!r}: choose {' or '.join(FILTER_MODES)}")
    types = {c.name: c.type for c in domain.constants}
    types.update({o.name: o.type for o in problem.objects})
    schemas = [_check_terminal(domain, types, t) for t in terminal]
    goal_literals = tuple(goal) if goal is not None else problem.goal or goal_from_terminal(domain, terminal)
    for lit in goal_literals:
        for arg in lit.atom.args:
            if arg not in types:
                raise UnknownObjectError(f"goal {lit}: {arg} is not an object of the problem")
    graph_actions = graph_search(domain, types, (s.name for s in schemas), goal_literals)
    relevance = Relevance(domain, problem, frozenset(graph_actions) if mode == "graph" else None)
    seeds = [
        (schema, {p.name: a for p, a in zip(schema.parameters, t.args, strict=True) if not is_open(a)})
        for schema, t in zip(schemas, terminal, strict=True)
    ]
    hidden = _interchangeable_actors(relevance, seeds, goal_literals)
    relevance.close(seeds, goal_literals)
    kept = relevance.reachable()
    objects = {a for _, args in kept for a in args if a not in relevance.constants} | hidden
    objects.update(a for lit in goal_literals for a in lit.atom.args if a not in relevance.constants)
    for _, binding in seeds:
        objects.update(v for v in binding.values() if v not in relevance.constants)
    kept_names = graph_actions if mode == "graph" else tuple(sorted({name for name, _ in kept}))
    return _restrict(domain, problem, relevance.index, kept_names, objects, goal_literals, graph_actions, mode)


def _interchangeable_actors(relevance: Relevance, seeds: Sequence[tuple[ActionSchema, dict[str, str]]],
                            goal: Sequence[Literal]) -> set[str]:
    """Open actors (robots) that are interchangeable with another one, hidden from the search (speed only).

    Robots whose initial atoms are the same up to their name (and that no atom, goal or terminal action
    singles out) are swapped by a symmetry of the problem, so they need the same objects and actions: the
    closure runs with one of each group and the others are added to the result. A team of a hundred robots of
    three kinds costs three robots' closure. Without terminal actions, the actors are the open first
    arguments of the goal's achievers (the robot that puts an object somewhere), so a goal alone keeps every
    robot too.
    """
    actor_types = {s.parameters[0].type for s, binding in seeds if s.parameters and s.parameters[0].name not in binding}
    if not seeds:  # a goal alone: each of its achievers stands for a terminal action, open where the goal is not
        for lit in goal:
            achievers = (relevance.adders if lit.positive else relevance.deleters).get(lit.atom.predicate, ())
            actor_types.update(schema.parameters[0].type for schema, effect in achievers
                               if schema.parameters and schema.parameters[0].name not in effect.args)
    named = {v for _, binding in seeds for v in binding.values()} | {a for lit in goal for a in lit.atom.args}
    actors = [o for t in sorted(actor_types) for o in relevance.of_type(t) if o not in named]
    hidden = set(actors) - set(relevance.representatives(actors))
    relevance.hide(hidden)
    return hidden


def _restrict(
    domain: Domain,
    problem: Problem,
    index: InitIndex,
    kept: tuple[str, ...],
    objects: set[str],
    goal: tuple[Literal, ...],
    graph_actions: tuple[str, ...],
    mode: str,
) -> FilteredProblem:
    actions = tuple(a for a in domain.actions if a.name in kept)
    used_predicates = {lit.atom.predicate for a in actions for lit in a.preconditions}
    used_predicates |= {atom.predicate for a in actions for atom in (*a.add_effects, *a.del_effects)}
    used_predicates |= {lit.atom.predicate for lit in goal}
    predicates = tuple(p for p in domain.predicates if p.name in used_predicates)
    kept_objects = tuple(o for o in problem.objects if o.name in objects)
    allowed = objects | {c.name for c in domain.constants}
    init = frozenset(atom for atom in index.over(allowed) if atom.predicate in used_predicates)
    used_types = {p.type for a in actions for p in a.parameters}
    used_types |= {p.type for pred in predicates for p in pred.parameters}
    used_types |= {o.type for o in (*kept_objects, *domain.constants)}
    keep_types: set[str] = set()
    for t in used_types:
        keep_types.update(domain.supertypes(t))
    types = tuple((t, parent) for t, parent in domain.types if t in keep_types)
    filtered_domain = Domain(domain.name, domain.requirements, types, domain.constants, predicates, actions)
    filtered_problem = Problem(problem.name, problem.domain_name, kept_objects, init, goal)
    return FilteredProblem(
        filtered_domain,
        filtered_problem,
        kept,
        tuple(sorted(objects)),
        graph_actions,
        len(domain.actions),
        len(problem.objects),
        mode,
    )
