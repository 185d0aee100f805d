"""The backward relevance closure behind task-relevant filtering (:mod:`scaleplan.graph.filtering`).

:class:`Relevance` keeps needed atoms (positive and negative), relevant ground actions and relevant
objects, and closes them under "an achiever of a needed atom is relevant" with the candidate rules that
:func:`scaleplan.graph.filtering.filter_problem` documents. :class:`InitIndex` indexes the initial atoms
by object and predicate in one pass, so the closure never scans the whole scene again.

>>> idx = InitIndex(frozenset({Atom("in", ("apple", "fridge")), Atom("in", ("egg", "fridge"))}))
>>> sorted(str(a) for a in idx.matching(Atom("in", ("?o", "fridge"))))
['(in apple fridge)', '(in egg fridge)']
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable, Sequence

from scaleplan.graph.action_graph import fluent_predicates
from scaleplan.pddl.model import EQUALITY, ROOT_TYPE, ActionSchema, Atom, Domain, Literal, Problem, TypedName
from scaleplan.planners.reachability import supported_actions

_OBJECTS = "?objects"  # a read of the relevant-object set (no predicate is called that)
_Read = tuple[str, ...]  # what an expansion read: (_OBJECTS,), (predicate,) or (predicate, object)


def bind(atom: Atom, binding: dict[str, str]) -> Atom:
    """``atom`` with the variables in ``binding`` replaced."""
    get = binding.get
    return Atom(atom.predicate, tuple([get(a, a) for a in atom.args]))


class InitIndex:
    """Initial atoms by the objects they mention and by predicate (one pass over the init)."""

    def __init__(self, init: frozenset[Atom]) -> None:
        self.init = init
        by_object: dict[str, list[Atom]] = {}
        by_predicate: dict[str, list[Atom]] = {}
        nullary: list[Atom] = []
        for atom in init:  # the one pass over the whole init: keep it cheap
            found = by_predicate.get(atom.predicate)
            if found is None:
                by_predicate[atom.predicate] = [atom]
            else:
                found.append(atom)
            if not atom.args:
                nullary.append(atom)
            for a in atom.args:  # an atom naming an object twice is listed twice; harmless
                found = by_object.get(a)
                if found is None:
                    by_object[a] = [atom]
                else:
                    found.append(atom)
        self.by_object = by_object
        self.by_predicate = by_predicate
        self.nullary = nullary
        self._memo: dict[Atom, list[Atom]] = {}

    def matching(self, pattern: Atom) -> list[Atom]:
        """Atoms agreeing with ``pattern`` on every non-variable argument (memoised: the init never changes)."""
        found = self._memo.get(pattern)
        if found is None:
            found = self._matching(pattern)
            self._memo[pattern] = found
        return found

    def _matching(self, pattern: Atom) -> list[Atom]:
        bound = [(i, a) for i, a in enumerate(pattern.args) if not a.startswith("?")]
        predicate, arity = pattern.predicate, len(pattern.args)
        if not bound:
            return [a for a in self.by_predicate.get(predicate, []) if len(a.args) == arity]
        bucket = min((self.by_object.get(a, []) for _, a in bound), key=len)
        return [
            atom
            for atom in bucket
            if atom.predicate == predicate and len(atom.args) == arity and all(atom.args[i] == a for i, a in bound)
        ]

    def over(self, objects: set[str]) -> set[Atom]:
        """The initial atoms whose arguments are all in ``objects``."""
        found = set(self.nullary)
        for obj in objects:
            for atom in self.by_object.get(obj, ()):
                if all(a in objects for a in atom.args):
                    found.add(atom)
        return found


class Relevance:
    """The backward closure: relevant ground actions, needed atoms, relevant objects."""

    def __init__(self, domain: Domain, problem: Problem, schemas: frozenset[str] | None = None) -> None:
        """``schemas``: the action schemas achievers may come from (default: all of the domain's)."""
        self.domain = domain
        self.init = problem.init
        self.index = InitIndex(problem.init)
        self.types: dict[str, str] = {c.name: c.type for c in domain.constants}
        self.types.update({o.name: o.type for o in problem.objects})
        self.constants = frozenset(c.name for c in domain.constants)
        self.fluents = fluent_predicates(domain)
        self.adders: dict[str, list[tuple[ActionSchema, Atom]]] = defaultdict(list)
        self.deleters: dict[str, list[tuple[ActionSchema, Atom]]] = defaultdict(list)
        # Achievers come from the schemas that can apply at all: a joint lift needs (lifts-together ...) facts,
        # and without them the pair schemas (and what they alone would need) are never followed.
        supported = {s.name for s in supported_actions(domain.actions, self.index.by_predicate.keys())}
        for schema in sorted(domain.actions, key=lambda a: a.name):
            if schema.name not in supported or (schemas is not None and schema.name not in schemas):
                continue
            for atom in schema.add_effects:
                self.adders[atom.predicate].append((schema, atom))
            for atom in schema.del_effects:
                self.deleters[atom.predicate].append((schema, atom))
        self._of_type: dict[str, tuple[str, ...]] = {}
        self._is_sub: dict[tuple[str, str], bool] = {}
        self._static_ok: dict[tuple[object, ...], dict[str, bool]] = {}
        self._statics: dict[str, tuple[tuple[Literal, tuple[str, ...]], ...]] = {}
        self._rejected: set[tuple[str, tuple[str, ...]]] = set()
        self._bound: dict[tuple[str, tuple[str, ...]], tuple[list[Atom], list[Atom]]] = {}
        self._achievers: dict[tuple[str, Atom, Atom, bool], dict[str, str] | None] = {}
        self._candidate_memo: dict[tuple[object, ...], tuple[tuple[str, ...], tuple[tuple[_Read, int], ...]]] = {}
        self.actions: dict[tuple[str, tuple[str, ...]], ActionSchema] = {}
        self.objects: set[str] = set()
        self.needed_pos: set[Atom] = set()
        self.needed_neg: set[Atom] = set()
        self.added: dict[str, set[Atom]] = defaultdict(set)
        self.fresh: list[Literal] = []
        self.actors: frozenset[str] = frozenset()
        self._uses: dict[str, dict[str, tuple[tuple[Atom, ...], tuple[Atom, ...]]]] = {}
        self.added_by: dict[tuple[str, ...], list[Atom]] = defaultdict(list)
        # An expansion depends on the kept state only through the added atoms it read (per predicate, or per
        # predicate and object when the pattern bound one) and the relevant objects; it is redone only when
        # one of those grew since it was read. The sizes are taken when first read: atoms the expansion adds
        # to what it read itself make it run again.
        self.reads: dict[tuple[str, ...], int] = {}
        self.done: dict[tuple[object, ...], tuple[tuple[tuple[str, ...], int], ...]] = {}

    # --- objects and types ---
    def is_subtype(self, obj: str, type_name: str) -> bool:
        key = (self.types[obj], type_name)
        found = self._is_sub.get(key)
        if found is None:
            found = type_name == ROOT_TYPE or self.domain.is_subtype(key[0], type_name)
            self._is_sub[key] = found
        return found

    def of_type(self, type_name: str) -> tuple[str, ...]:
        found = self._of_type.get(type_name)
        if found is None:
            found = tuple(sorted(o for o in self.types if o not in self.constants and self.is_subtype(o, type_name)))
            self._of_type[type_name] = found
        return found

    def hide(self, names: set[str]) -> None:
        """Leave ``names`` out of every candidate set (candidates are drawn from known objects only)."""
        for name in names:
            del self.types[name]
        self._of_type.clear()

    # --- the closure ---
    def add_action(self, schema: ActionSchema, binding: dict[str, str]) -> None:
        args = tuple(binding[p.name] for p in schema.parameters)
        key = (schema.name, args)
        if key in self.actions or key in self._rejected:
            return
        if not self._statics_hold(schema, binding):  # statics and equality are decided by the initial state alone
            self._rejected.add(key)
            return
        self.actions[key] = schema
        self.objects.update(a for a in args if a not in self.constants)
        adds = [bind(atom, binding) for atom in schema.add_effects]
        for bound in adds:
            if bound not in self.added[bound.predicate]:
                self.added[bound.predicate].add(bound)
                for a in set(bound.args):
                    self.added_by[(bound.predicate, a)].append(bound)
        positives = []
        for lit in schema.preconditions:
            if lit.atom.predicate in self.fluents:
                atom = bind(lit.atom, binding)
                self.need(Literal(atom, lit.positive))
                if lit.positive:
                    positives.append(atom)
        self._bound[key] = (positives, adds)  # for :meth:`reachable` (positive statics hold initially)

    def need(self, lit: Literal) -> None:
        needed = self.needed_pos if lit.positive else self.needed_neg
        if lit.atom not in needed:
            needed.add(lit.atom)
            self.fresh.append(lit)

    def expand(self, schema: ActionSchema, binding: dict[str, str], *, restricted: bool) -> None:
        """Add every grounding of ``schema`` extending ``binding`` that the candidate rules allow."""
        unbound = [p for p in schema.parameters if p.name not in binding]
        if not unbound:
            self.add_action(schema, binding)
            return
        # Choose among parameters whose fluent preconditions mention no other free parameter (a pattern
        # like (kind ?o ?k) with both free would scan every kind atom); the smallest candidate set first.
        free = {p.name for p in unbound}
        ready = [p for p in unbound if not self._waits(schema, p.name, free)] or unbound[:1]
        best: tuple[str, list[str]] | None = None
        for param in ready:
            values = self.candidates(schema, binding, param, restricted=restricted)
            if not values:
                return
            if best is None or len(values) < len(best[1]):
                best = (param.name, values)
                if len(values) == 1:
                    break  # cannot do better than a forced choice
        assert best is not None
        name, values = best
        for value in values:
            self.expand(schema, {**binding, name: value}, restricted=restricted)

    def uses(self, schema: ActionSchema) -> dict[str, tuple[tuple[Atom, ...], tuple[Atom, ...]]]:
        """Per parameter: the positive static and fluent preconditions that mention it."""
        found = self._uses.get(schema.name)
        if found is None:
            found = {}
            for p in schema.parameters:
                atoms = [
                    lit.atom
                    for lit in schema.preconditions
                    if lit.positive and lit.atom.predicate != EQUALITY and p.name in lit.atom.args
                ]
                found[p.name] = (
                    tuple(a for a in atoms if a.predicate not in self.fluents),
                    tuple(a for a in atoms if a.predicate in self.fluents),
                )
            self._uses[schema.name] = found
        return found

    def _consumes(self, schema: ActionSchema, var: str) -> bool:
        """Does ``schema`` delete a positive fluent precondition naming ``var`` after its first argument, the
        place or holder of something ((in ?o ?from) for a pickup)? The actor (a robot) is never one."""
        deleted = set(schema.del_effects)
        return var not in self.actors and any(a in deleted and var in a.args[1:] for a in self.uses(schema)[var][1])

    def _waits(self, schema: ActionSchema, var: str, free: set[str]) -> bool:
        """Does every fluent precondition on ``var`` also mention another free parameter?"""
        patterns = self.uses(schema)[var][1]
        return bool(patterns) and all(any(a != var and a in free for a in atom.args) for atom in patterns)

    def candidates(
        self, schema: ActionSchema, binding: dict[str, str], param: TypedName, *, restricted: bool
    ) -> list[str]:
        """Objects for a free parameter (see :func:`filter_problem` for the rules)."""
        var = param.name
        static_templates, fluent_templates = self.uses(schema)[var]
        statics = [bind(a, binding) for a in static_templates]
        fluents: list[Atom] = []
        waiting = False
        for template in fluent_templates:
            atom = bind(template, binding)
            if not any(a.startswith("?") and a != var for a in atom.args):
                fluents.append(atom)
            else:
                waiting = True  # used once its other parameters are bound
        # The same free parameter under the same bound atoms comes up in every expansion that branches over
        # another parameter first; its candidates are reused while what they read has not grown.
        key = (schema.name, var, tuple(statics), tuple(fluents), waiting, restricted, var in self.actors)
        hit = self._candidate_memo.get(key)
        if hit is not None and all(self._size(k) == size for k, size in hit[1]):
            for k, size in hit[1]:
                self.reads.setdefault(k, size)
            return list(hit[0])
        outer = self.reads
        self.reads = {}
        values = self._candidates_now(schema, param, statics, fluents, waiting, restricted=restricted)
        self._candidate_memo[key] = (tuple(values), tuple(self.reads.items()))
        for k, size in self.reads.items():
            outer.setdefault(k, size)
        self.reads = outer
        return values

    def _candidates_now(self, schema: ActionSchema, param: TypedName, statics: list[Atom], fluents: list[Atom],
                    waiting: bool, *, restricted: bool) -> list[str]:
        var = param.name
        memo = self._static_ok.setdefault((param.type, var, tuple(statics)), {})

        def static_ok(obj: str) -> bool:  # memoised: the same statics are checked for the same objects often
            found = memo.get(obj)
            if found is None:
                found = memo[obj] = self.is_subtype(obj, param.type) and all(
                    self.index.matching(bind(s, {var: obj})) for s in statics)
            return found

        if fluents:
            # Union, not intersection: one precondition may hold initially while another (at ?r ?p) is
            # achieved by an action that becomes relevant only once this one is.
            preferred: set[str] = set()
            for f in fluents:
                positions = [i for i, a in enumerate(f.args) if a == var]
                preferred.update(a.args[i] for a in self.index.matching(f) for i in positions)
                preferred.update(a.args[i] for a in self._added_matching(f) for i in positions)
            values = sorted(o for o in preferred if o in self.types and static_ok(o))
        else:
            self._read((_OBJECTS,))
            values = sorted(o for o in self.objects if static_ok(o))
        if values or (restricted and (fluents or waiting)):
            return values
        if self._consumes(schema, var):
            # where a bound object is now, and the action takes it from there (pickup's source): choosing a
            # new such place would be a detour through it, never the way to a need
            return values
        # No object yet: any object the static facts allow (a knife must be fetched to slice).
        if statics:
            pool: Iterable[str] = sorted(
                {a.args[i] for a in self.index.matching(statics[0]) for i, x in enumerate(statics[0].args) if x == var}
            )
        else:
            pool = self.of_type(param.type)
        allowed = [o for o in pool if o in self.types and static_ok(o)]
        self._read((_OBJECTS,))  # which of them are already relevant matters to the representatives
        return allowed if param.name in self.actors else self.representatives(allowed)

    def representatives(self, objects: list[str]) -> list[str]:
        """Relevant objects, plus one object per group of interchangeable others (sorted).

        Two objects are interchangeable when the initial atoms about one, with it replaced by the other,
        are exactly the atoms about the other (same type, kind, place, static facts): swapping them maps the
        problem onto itself, so a plan fetching one could fetch the other. Fetching a new tool for an
        achiever needs one of them, not all (a cluttered kitchen has hundreds of interchangeable knives).
        """
        groups: dict[tuple[object, ...], list[str]] = {}
        keep: list[str] = []
        for obj in objects:
            if obj in self.objects:
                keep.append(obj)
                continue
            atoms = self.index.by_object.get(obj, ())
            signature = frozenset((a.predicate, tuple("*" if x == obj else x for x in a.args)) for a in atoms)
            groups.setdefault((self.types[obj], signature), []).append(obj)
        for members in groups.values():
            inside = set(members)
            tangled = any(
                x != obj and x in inside for obj in members for a in self.index.by_object.get(obj, ()) for x in a.args
            )
            keep.extend(members if tangled else members[:1])  # atoms relating two members: no swap, keep all
        return sorted(keep)

    def close(self, terminal: Sequence[tuple[ActionSchema, dict[str, str]]], goal: Sequence[Literal]) -> None:
        for lit in goal:
            if lit.atom.predicate in self.fluents:
                self.need(lit)
            self.objects.update(a for a in lit.atom.args if a not in self.constants)
        while True:  # rounds until nothing changes; within a round, new needs are handled at once
            before = (len(self.actions), len(self.objects))
            for i, (schema, binding) in enumerate(terminal):
                # An open first argument is the actor (the robot, by the usual PDDL convention): every allowed
                # object stays, so that allocation can still choose any robot.
                first = schema.parameters[0].name if schema.parameters else ""
                self.actors = frozenset({first} - set(binding))
                self._expand_once(("terminal", i), schema, binding, restricted=False)
                self.actors = frozenset()
            self.fresh = [Literal(a) for a in sorted(self.needed_pos)]
            self.fresh += [Literal(a, positive=False) for a in sorted(self.needed_neg)]
            while self.fresh:
                lit = self.fresh.pop()
                if lit.positive:
                    for schema, effect in self.adders.get(lit.atom.predicate, ()):
                        self._expand_achiever(schema, effect, lit.atom, restricted=lit.atom in self.init)
                else:
                    for schema, effect in self.deleters.get(lit.atom.predicate, ()):
                        self._expand_achiever(schema, effect, lit.atom, restricted=lit.atom not in self.init)
            if (len(self.actions), len(self.objects)) == before:
                return

    def _added_matching(self, pattern: Atom) -> list[Atom]:
        bound = [a for a in pattern.args if not a.startswith("?")]
        key = (pattern.predicate, bound[0]) if bound else (pattern.predicate,)
        self._read(key)
        pool: Iterable[Atom] = self.added_by.get(key, ()) if bound else self.added.get(pattern.predicate, ())
        return [a for a in pool if _agrees(pattern, a)]

    def _read(self, key: tuple[str, ...]) -> None:
        if key not in self.reads:
            self.reads[key] = self._size(key)

    def _size(self, key: tuple[str, ...]) -> int:
        if key[0] == _OBJECTS:
            return len(self.objects)
        if len(key) == 1:
            return len(self.added.get(key[0], ()))
        return len(self.added_by.get(key, ()))

    def _expand_once(
        self, key: tuple[object, ...], schema: ActionSchema, binding: dict[str, str], *, restricted: bool
    ) -> None:
        previous = self.done.get(key)
        if previous is not None and all(self._size(k) == size for k, size in previous):
            return
        outer = self.reads
        self.reads = {}
        self.expand(schema, binding, restricted=restricted)
        self.done[key] = tuple(self.reads.items())
        for k, size in self.reads.items():
            outer.setdefault(k, size)
        self.reads = outer

    def _expand_achiever(self, schema: ActionSchema, effect: Atom, atom: Atom, *, restricted: bool) -> None:
        key = (schema.name, effect, atom, restricted)
        if key in self._achievers:  # every round visits every needed atom's achievers again
            binding = self._achievers[key]
        else:
            binding = self._achievers[key] = self._achiever_binding(schema, effect, atom)
        if binding is not None:
            self._expand_once(key, schema, binding, restricted=restricted)

    def _achiever_binding(self, schema: ActionSchema, effect: Atom, atom: Atom) -> dict[str, str] | None:
        """The binding under which ``effect`` of ``schema`` is ``atom``, if types and bound statics allow it."""
        binding: dict[str, str] = {}
        for pattern, value in zip(effect.args, atom.args, strict=True):
            if pattern.startswith("?"):
                if binding.setdefault(pattern, value) != value:
                    return None
            elif pattern != value:
                return None
        param_types = {p.name: p.type for p in schema.parameters}
        if all(self.is_subtype(v, param_types[k]) for k, v in binding.items()) and self._statics_hold(schema, binding):
            return binding
        return None

    def _statics_hold(self, schema: ActionSchema, binding: dict[str, str]) -> bool:
        """Do the static and equality preconditions that ``binding`` grounds hold? (A putobject-slot into a
        counter fails on ``(single-slot ?p)`` before any robot or kind is tried for it.)"""
        statics = self._statics.get(schema.name)
        if statics is None:
            statics = self._statics[schema.name] = tuple(
                (lit, tuple(a for a in lit.atom.args if a.startswith("?")))
                for lit in schema.preconditions if lit.atom.predicate not in self.fluents)
        init, get = self.init, binding.get
        for lit, variables in statics:
            if not all(v in binding for v in variables):
                continue
            atom = lit.atom
            values = tuple([get(a, a) for a in atom.args])
            if atom.predicate == EQUALITY:
                if (values[0] == values[1]) != lit.positive:
                    return False
            elif (Atom(atom.predicate, values) in init) != lit.positive:
                return False
        return True

    def reachable(self) -> list[tuple[str, tuple[str, ...]]]:
        """Relevant ground actions that relaxed reachability from the initial state allows (sorted)."""
        reached = set(self.init)
        keys = sorted(self.actions)
        effects: list[list[Atom]] = []
        missing: list[int] = []
        waiting: dict[Atom, list[int]] = defaultdict(list)
        ready: list[int] = []
        for i, key in enumerate(keys):  # each action waits for its positive preconditions not reached yet
            positives, adds = self._bound[key]
            effects.append(adds)
            unmet = set(positives) - reached
            missing.append(len(unmet))
            for atom in unmet:
                waiting[atom].append(i)
            if not unmet:
                ready.append(i)
        kept: list[tuple[str, tuple[str, ...]]] = []
        while ready:
            i = ready.pop()
            kept.append(keys[i])
            for atom in effects[i]:
                if atom not in reached:
                    reached.add(atom)
                    for j in waiting.pop(atom, ()):
                        missing[j] -= 1
                        if not missing[j]:
                            ready.append(j)
        return sorted(kept)


def _agrees(pattern: Atom, atom: Atom) -> bool:
    return all(p.startswith("?") or p == a for p, a in zip(pattern.args, atom.args, strict=True))
