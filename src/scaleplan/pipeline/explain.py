"""Why a goal cannot be reached, in the user's words (issue 11, part 5).

Two questions, asked only after planning found no plan for a subtask:

- :func:`beyond_the_simulator`: could *any* robot reach the goal literal - one with every skill and no weight
  limit, on the whole scene? If not, AI2-THOR itself does not allow it, and the reason comes from the object
  types' capabilities (the domain's static facts): "making 'HousePlant is filled' true is not something robots
  can do in AI2-THOR: HousePlant cannot be picked up".
- :func:`beyond_the_team`: could this team reach it on the whole scene? If not, and such a robot could, the team
  is the reason: a skill no robot has ("no robot on this team can SliceObject (robot1: GoToObject, ...)"), or an
  object too heavy ("Pot weighs 0.57 kg; robot 'arm' lifts 0.5 kg; no two robots together can lift it: ...").

Both decide by relaxed reachability (:func:`scaleplan.planners.reachability.reachable_bindings`, what the planner
prunes with), so a goal called impossible is one no plan can reach. The words come from a backward look over the
domain's actions (:func:`_blocked`): for each action that could make the literal true, its variables are narrowed
by the static facts (capabilities, placement rules) and the reachable atoms; the first precondition nothing
satisfies is the reason, explained again one level down when it is itself a state to reach.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, replace

from scaleplan.domains import household
from scaleplan.domains.household import HouseholdProblem
from scaleplan.pddl.model import Atom, Domain, Literal
from scaleplan.planners.reachability import reachable_bindings, static_predicates
from scaleplan.robots import SKILLS, Robot, Team
from scaleplan.world.scene import Scene

DEPTH = 4
"""How many levels of preconditions the words follow (filled <- in a basin <- held <- picked up)."""

ANYONE = Robot("anyone", frozenset(SKILLS))
"""The robot that asks whether AI2-THOR allows a goal at all: every skill, no weight limit."""


@dataclass(frozen=True)
class _World:
    """A problem's facts for explaining: the initial state and relaxed-reachable atoms by predicate."""

    hp: HouseholdProblem
    domain: Domain
    static: frozenset[str]
    init: Mapping[str, frozenset[tuple[str, ...]]]
    reached: Mapping[str, frozenset[tuple[str, ...]]]
    achieved: frozenset[str]
    """Predicates some action adds."""
    robot_facts: frozenset[str]
    """Static predicates about robots (skills, lifting): their first argument is a robot."""
    subject: frozenset[str] = frozenset()
    """The object the goal is about (its first argument): another object's capabilities say which action is
    not the way, not why the goal cannot be reached."""

    @classmethod
    def of(cls, domain: Domain, hp: HouseholdProblem, goal: tuple[Literal, ...]) -> _World:
        _, reached = reachable_bindings(domain, replace(hp.problem, goal=goal))
        static = static_predicates(domain)
        about_robots = frozenset(p.name for p in domain.predicates
                                 if p.name in static and p.parameters and p.parameters[0].type == "robot")
        return cls(hp, domain, static, _by_predicate(hp.problem.init),
                   _by_predicate(set(hp.problem.init) | reached),
                   frozenset(a.predicate for s in domain.actions for a in s.add_effects), about_robots)

    def reachable(self, literal: Literal) -> bool:
        """Whether a plan may make ``literal`` true (negative literals are taken as reachable, as relaxed)."""
        if not literal.positive:
            return True
        return literal.atom.args in self.reached.get(literal.atom.predicate, frozenset())


def _by_predicate(atoms: Iterable[Atom]) -> Mapping[str, frozenset[tuple[str, ...]]]:
    grouped: dict[str, set[tuple[str, ...]]] = {}
    for atom in atoms:
        grouped.setdefault(atom.predicate, set()).add(atom.args)
    return {p: frozenset(args) for p, args in grouped.items()}


def beyond_the_simulator(domain: Domain, scene: Scene, goal: Iterable[Literal], *,
                         force_action: bool = True) -> tuple[str, ...]:
    """One sentence per goal literal that no robot could make true in AI2-THOR (empty when every one may be).

    >>> from scaleplan.domains import load_domain
    >>> from scaleplan.world.library import load_scene
    >>> scene = load_scene("kitchen")
    >>> hp = household.problem_from_scene(scene, (ANYONE,))
    >>> beyond_the_simulator(load_domain("household"), scene, [Literal(Atom("sliced", (hp.pddl_names[
    ...     next(o.object_id for o in scene.objects if o.object_type == "Plate")],)))])
    ("making 'Plate is sliced' true is not something robots can do in AI2-THOR: Plate cannot be sliced",)
    """
    goal = tuple(goal)
    hp = household.problem_from_scene(scene, (ANYONE,), force_action=force_action)
    world = _World.of(domain, hp, goal)
    said = []
    for literal in goal:
        if world.reachable(literal):
            continue
        about = replace(world, subject=frozenset(literal.atom.args[:1]))
        reasons = _blocked(about, _pattern(literal), DEPTH) or ("no action in AI2-THOR leads there",)
        said.append(f"making '{household.describe(hp, literal)}' true is not something robots can do in "
                     f"AI2-THOR: {'; '.join(dict.fromkeys(reasons))}")
    return tuple(said)


def beyond_the_team(domain: Domain, scene: Scene, team: Team, goal: Iterable[Literal], *,
                    force_action: bool = True) -> tuple[str, ...]:
    """What this team lacks for the goal literals it cannot reach on the whole scene (empty: it may reach them).

    A skill no robot has is named when a robot with every skill but that one could not reach the literal either;
    an object too heavy is named with its mass, each robot's capacity and the strongest pair's.
    """
    goal = tuple(goal)
    hp = household.problem_from_scene(scene, team, force_action=force_action)
    world = _World.of(domain, hp, goal)
    unreached = tuple(lit for lit in goal if not world.reachable(lit))
    if not unreached:
        return ()
    have = frozenset().union(*(r.skills for r in team))
    needed = []
    for skill in (s for s in SKILLS if s not in have):
        without = Robot(ANYONE.name, ANYONE.skills - {skill})
        lacking = _World.of(domain, household.problem_from_scene(scene, (without,), force_action=force_action),
                            unreached)
        if not all(lacking.reachable(lit) for lit in unreached):
            needed.append(skill)
    said = [f"no robot on this team can {_either(needed)} ({_skills(team)})"] if needed else []
    return (*said, *_too_heavy(hp, scene, team, unreached))


def _either(skills: list[str]) -> str:
    return skills[0] if len(skills) == 1 else f"{', '.join(skills[:-1])} or {skills[-1]}"


def _skills(team: Team) -> str:
    return "; ".join(f"{r.name}: {', '.join(s for s in SKILLS if s in r.skills) or 'no skills'}" for r in team)


def _too_heavy(hp: HouseholdProblem, scene: Scene, team: Team, goal: tuple[Literal, ...]) -> list[str]:
    """Sentences about the goal's objects that no robot and no pair of robots of the team can lift."""
    init = hp.problem.init
    lifters = [r for r in team if "PickupObject" in r.skills]
    said = []
    for name in dict.fromkeys(a for lit in goal for a in lit.atom.args if a in hp.types):
        classes = {a.args[1] for a in init if a.predicate == "mass-class" and a.args[0] == name}
        liftable = any(a.predicate in ("lifts", "lifts-together") and a.args[-1] in classes for a in init)
        if Atom("pickupable", (name,)) not in init or liftable:
            continue
        mass = scene.get(hp.scene_id(name)).mass
        capacities = ", ".join(f"robot '{r.name}' lifts {r.mass_capacity:g} kg" for r in lifters
                               if r.mass_capacity is not None) or "no robot on this team can PickupObject"
        sentence = f"{hp.name_of(name)} weighs {mass:g} kg; {capacities}"
        pairs = [(a, b) for a, b in itertools.combinations(lifters, 2)
                 if a.mass_capacity is not None and b.mass_capacity is not None]
        if len(lifters) < 2:
            sentence += "; no two robots can lift it together: fewer than two have PickupObject"
        elif pairs:
            a, b = max(pairs, key=lambda p: (p[0].mass_capacity or 0.0) + (p[1].mass_capacity or 0.0))
            total = (a.mass_capacity or 0.0) + (b.mass_capacity or 0.0)
            sentence += (f"; no two robots together can lift it: the strongest pair, '{a.name}' and '{b.name}', "
                         f"lifts {total:g} kg")
        said.append(sentence)
    return said


# -- the words: a backward look over the domain ----------------------------------------------------------

Pattern = tuple[str, tuple[frozenset[str] | None, ...], bool]
"""A literal whose arguments are sets of possible objects (None: any object)."""


def _pattern(literal: Literal) -> Pattern:
    return literal.atom.predicate, tuple(frozenset({a}) for a in literal.atom.args), literal.positive


def _matches(world: _World, predicate: str, args: tuple[frozenset[str] | None, ...]) -> list[tuple[str, ...]]:
    facts = (world.init if predicate in world.static else world.reached).get(predicate, frozenset())
    return [f for f in facts if len(f) == len(args) and all(c is None or v in c for v, c in zip(f, args,
                                                                                             strict=True))]


def _words(world: _World, predicate: str, args: tuple[frozenset[str] | None, ...], positive: bool) -> str:
    """The unmet precondition in words, when each argument is one object ("HousePlant cannot be picked up")."""
    if not all(c is not None and len(c) == 1 for c in args):
        return ""
    atom = Atom(predicate, tuple(next(iter(c)) for c in args if c is not None))
    return household.describe_unmet(world.hp, Literal(atom, positive))


def _blocked(world: _World, pattern: Pattern, depth: int) -> tuple[str, ...] | None:
    """Why no action makes ``pattern`` true, one reason per action that could; None when one of them may.

    An action's variables start from the pattern's objects and are narrowed by its positive preconditions:
    static ones by the initial state first (capabilities, placement rules; the most bound first), then
    reachable ones, until nothing changes. The first precondition no candidate satisfies is that action's reason.
    """
    predicate, args, positive = pattern
    if depth <= 0:
        return ()
    reasons: list[str] = []
    for schema in world.domain.actions:
        for effect in schema.add_effects if positive else schema.del_effects:
            if effect.predicate != predicate or len(effect.args) != len(args):
                continue
            reason = _why_not_by(world, schema.preconditions, dict(zip(effect.args, args, strict=True)), depth)
            if reason is None:
                return None
            reasons.append(reason)
    return tuple(r for r in reasons if r)


def _why_not_by(world: _World, preconditions: tuple[Literal, ...],
                binding: dict[str, frozenset[str] | None], depth: int) -> str | None:
    """The reason an action with these preconditions cannot apply for ``binding`` ("" when it is not worth
    saying), or None when it may apply."""
    def unbound(pre: Literal) -> int:
        return sum(1 for t in pre.atom.args if t.startswith("?") and binding.get(t) is None)

    wanted = [p for p in preconditions if p.positive and p.atom.predicate != "="]
    static = sorted((p for p in wanted if p.atom.predicate in world.static), key=lambda p: (unbound(p),
                                                                                             len(p.atom.args)))
    ordered = static + [p for p in wanted if p.atom.predicate not in world.static]
    changed = True
    while changed:
        changed = False
        for pre in ordered:
            terms = pre.atom.args
            args = tuple(binding.get(t) if t.startswith("?") else frozenset({t}) for t in terms)
            found = _matches(world, pre.atom.predicate, args)
            if not found:
                return _unmet(world, pre.atom.predicate, args, depth)
            for i, term in enumerate(terms):
                values = frozenset(f[i] for f in found)
                old = binding.get(term)
                if term.startswith("?") and old != values:
                    binding[term] = values if old is None else old & values
                    changed = changed or binding[term] != old
    return None


def _unmet(world: _World, predicate: str, args: tuple[frozenset[str] | None, ...], depth: int) -> str:
    """A precondition nothing satisfies, in words: a capability or rule as it is, a state by why it cannot be
    reached. Facts about robots say nothing about the simulator (the teams are asked separately): ""."""
    if predicate in world.robot_facts:
        return ""
    if predicate in world.static:
        if len(args) == 1 and args[0] is not None and not args[0] & world.subject:
            return ""
        if len(args) == 1 and args[0] is None:  # no object of the scene has the capability at all
            return household.describe(world.hp, Literal(Atom(predicate, ("nothing in this scene",))))
        return _words(world, predicate, args, True)
    if predicate not in world.achieved:
        return _words(world, predicate, args, True)  # a state no action brings about ("CounterTop is not dirty")
    return "; ".join(dict.fromkeys(_blocked(world, (predicate, args, True), depth - 1) or ()))
