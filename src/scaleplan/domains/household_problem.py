"""Build a PDDL problem of the household domain from a scene and a robot team.

PDDL object names come from scene ids deterministically: instances of a type are
numbered by sorted object id (``apple_1``, ``apple_2``); robots keep their names
(lower-cased); each AI2-THOR type present is a ``kind`` object (``kind-apple``);
mass classes are ``mass-1`` ... ``mass-N`` plus ``mass-any``. The number of initial
atoms is linear in the number of objects: per-object unary facts, one ``kind`` and
one ``in`` atom each, type-level placement facts over the kinds present, and
robot x mass-class facts.

>>> from scaleplan.robots import Robot
>>> from scaleplan.world.scene import Scene, SceneObject
>>> scene = Scene("demo", "kitchen", (SceneObject("Fridge|1", "Fridge", openable=True),
...                                   SceneObject("Apple|1", "Apple", parent="Fridge|1", mass=0.2)))
>>> hp = problem_from_scene(scene, (Robot("robot1", frozenset({"GoToObject", "PickupObject"})),))
>>> hp.pddl_names["Apple|1"], hp.object_ids["fridge_1"]
('apple_1', 'Fridge|1')
>>> sorted(a.predicate for a in hp.problem.init if a.args[:1] == ("fridge_1",))
['cold-source', 'destination', 'kind', 'must-open', 'openable', 'receptacle', 'shut']
>>> Atom("in", ("apple_1", "fridge_1")) in hp.problem.init
True
"""

from __future__ import annotations

import math
import re
from collections import Counter, defaultdict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cache
from types import MappingProxyType

from scaleplan.errors import RobotError
from scaleplan.pddl.model import Atom, Literal, Problem, TypedName
from scaleplan.robots import Team
from scaleplan.world import knowledge
from scaleplan.world.scene import Scene, SceneObject

DOMAIN_NAME = "household"
VIRTUAL_FLOOR = "floor"          # PDDL name of the drop target when the scene has no Floor object
VIRTUAL_FLOOR_ID = "Floor"       # its entry in object_ids (not a scene id)
HEAVIEST_CLASS = "mass-any"      # objects heavier than every finite team capacity (or sum of two)

SLICERS = frozenset({"Knife", "ButterKnife"})
BASINS = frozenset({"SinkBasin", "BathtubBasin"})
WATER_SOURCES = ("Faucet", "ShowerHead")
INTERLOCKED = frozenset({"Microwave"})          # closed to switch on, off to open
APPLIANCE_HEAT = frozenset({"Microwave", "Toaster", "CoffeeMachine"})  # heat what is in them while on
BREWERS = frozenset({"CoffeeMachine"})
BURNER = "StoveBurner"
KNOB = "StoveKnob"


@dataclass(frozen=True)
class HouseholdProblem:
    """A household PDDL problem with the map between PDDL names and scene ids.

    ``kinds`` maps each kind object to its AI2-THOR type; ``types`` each item to its
    AI2-THOR type at scene start; ``mass_limits`` maps each
    finite mass class to its upper bound in kg; ``display`` gives scene-friendly names
    ("Apple", or "Cabinet_2" when a type has several instances).
    """

    problem: Problem
    object_ids: Mapping[str, str]
    pddl_names: Mapping[str, str]
    kinds: Mapping[str, str] = field(default_factory=dict)
    types: Mapping[str, str] = field(default_factory=dict)
    display: Mapping[str, str] = field(default_factory=dict)
    mass_limits: Mapping[str, float] = field(default_factory=dict)
    force_action: bool = True

    def __post_init__(self) -> None:
        for name, object_id in self.object_ids.items():
            if self.pddl_names.get(object_id) != name:
                raise ValueError(f"object_ids and pddl_names disagree on {name!r} / {object_id!r}")

    def scene_id(self, name: str) -> str:
        """The scene id (or robot name) of a PDDL object name."""
        return self.object_ids[name]

    def type_of(self, name: str) -> str:
        """The AI2-THOR type of a PDDL item name at scene start ("apple_1" -> "Apple")."""
        return self.types.get(name, name)

    def name_of(self, name: str) -> str:
        """Scene-friendly words for a PDDL object name."""
        return self.display.get(name, name)


_UNSAFE = re.compile(r"[^a-z0-9_-]+")


@cache
def pddl_word(text: str) -> str:
    """A PDDL-safe lower-case name for a type or robot ("StoveBurner" -> "stoveburner")."""
    word = _UNSAFE.sub("-", text.strip().lower()).strip("-")
    if not word or not word[0].isalpha():
        word = "x-" + word
    return word


def kind_name(object_type: str) -> str:
    return "kind-" + pddl_word(object_type)


def _capabilities(obj: SceneObject, info: knowledge.ObjectType | None) -> frozenset[str]:
    """The instance's flags when the scene gives them, else the type's."""
    flags = set(obj.flags) if obj.flags else set(info.flags if info else ())
    if obj.openable:
        flags.add("openable")
    return frozenset(flags)


@cache
def _type_info(object_type: str) -> knowledge.ObjectType | None:
    canonical = knowledge.canonical_type(object_type)
    return knowledge.object_type(canonical) if canonical else None


def _name_objects(scene: Scene) -> tuple[dict[str, str], dict[str, str]]:
    """PDDL name -> scene id, and display names, numbered by sorted id within type."""
    by_type: dict[str, list[str]] = defaultdict(list)
    for obj in scene.objects:
        by_type[pddl_word(obj.object_type)].append(obj.object_id)
    names: dict[str, str] = {}
    display: dict[str, str] = {}
    for word, ids in sorted(by_type.items()):
        type_name = scene.get(ids[0]).object_type
        for i, object_id in enumerate(sorted(ids), start=1):
            names[f"{word}_{i}"] = object_id
            display[f"{word}_{i}"] = type_name if len(ids) == 1 else f"{type_name}_{i}"
    return names, display


def mass_thresholds(team: Team) -> tuple[float, ...]:
    """Sorted distinct finite capacities of single robots and of pairs (the mass class bounds).

    Pair sums come from the distinct capacities, not from every pair of robots: a team of a hundred robots of
    three kinds has three capacities and at most six sums.
    """
    counts = Counter(r.mass_capacity for r in team if r.mass_capacity is not None)
    values = sorted(counts)
    sums = {a + b for i, a in enumerate(values) for b in values[i + 1:]}
    sums |= {2 * c for c in values if counts[c] > 1}  # two robots of the same capacity
    return tuple(sorted(set(values) | sums))


def mass_class_of(mass: float, thresholds: tuple[float, ...]) -> str:
    """``mass-k`` for the smallest k-th bound >= mass, else ``mass-any``.

    >>> mass_class_of(0.5, (1.0, 2.0)), mass_class_of(1.5, (1.0, 2.0)), mass_class_of(9.0, (1.0, 2.0))
    ('mass-1', 'mass-2', 'mass-any')
    """
    for i, limit in enumerate(thresholds, start=1):
        if mass <= limit + 1e-9:
            return f"mass-{i}"
    return HEAVIEST_CLASS


def _robot_facts(team: Team, thresholds: tuple[float, ...], used: frozenset[str]) -> Iterable[Atom]:
    """Skills and lifting facts over the mass classes some object is in (``used``).

    Joint-lift facts exist only for a class no robot of the team lifts alone: a coalition is then the only way
    to lift such an object, and a team that needs none has no coalition groundings at all (which keeps Fast
    Downward's invariant synthesis, and the team size, out of trouble).
    """
    classes = [(f"mass-{i}", limit) for i, limit in enumerate(thresholds, start=1)] + [(HEAVIEST_CLASS, math.inf)]
    classes = [(cls, limit) for cls, limit in classes if cls in used]
    capacity = {pddl_word(r.name): math.inf if r.mass_capacity is None else r.mass_capacity for r in team}
    strongest = max(capacity.values(), default=0.0)
    for robot in team:
        name = pddl_word(robot.name)
        yield Atom("handempty", (name,))
        for skill in sorted(robot.skills):
            yield Atom("can-" + skill.lower(), (name,))
        for cls, limit in classes:
            if capacity[name] >= limit:
                yield Atom("lifts", (name, cls))
    heavy = [(cls, limit) for cls, limit in classes if strongest < limit]
    if not heavy:
        return
    ordered = sorted(capacity.items())
    for i, (first, cap_first) in enumerate(ordered):
        for second, cap_second in ordered[i + 1:]:
            for cls, limit in heavy:
                if cap_first + cap_second >= limit:
                    yield Atom("lifts-together", (first, second, cls))


def _nearest(position: tuple[float, float, float], candidates: list[SceneObject]) -> SceneObject | None:
    if not candidates:
        return None
    return min(candidates, key=lambda o: (math.dist(o.position, position), o.object_id))


def _knob_pairs(scene: Scene) -> list[tuple[str, str]]:
    """(knob id, burner id): AI2-THOR's controlledObjects when given, else a nearest-first matching."""
    knobs = [o for o in scene.objects if o.object_type == KNOB]
    burners = [o for o in scene.objects if o.object_type == BURNER]
    burner_ids = {b.object_id for b in burners}
    given = [(k.object_id, c) for k in knobs for c in k.controlled_objects if c in burner_ids]
    if given:
        return sorted(given)
    pairs = sorted((math.dist(k.position, b.position), k.object_id, b.object_id) for k in knobs for b in burners)
    used_k: set[str] = set()
    used_b: set[str] = set()
    chosen = []
    for _, k, b in pairs:
        if k not in used_k and b not in used_b:
            used_k.add(k)
            used_b.add(b)
            chosen.append((k, b))
    return sorted(chosen)


@cache
def _static_predicates(kind_type: str, caps: frozenset[str], info: knowledge.ObjectType | None) -> tuple[str, ...]:
    """The unary static facts of an object, by type and capabilities (cached: clutter repeats them)."""
    unary = {
        "pickupable": "pickupable" in caps,
        "receptacle": "receptacle" in caps,
        "openable": "openable" in caps,
        "must-open": "openable" in caps and kind_type in knowledge.MUST_BE_OPEN,
        "interlocked": "openable" in caps and kind_type in INTERLOCKED,
        "toggleable": "toggleable" in caps,
        "sliceable": "sliceable" in caps,
        "breakable": "breakable" in caps,
        "movable": "pickupable" in caps or "moveable" in caps,
        "fillable": "canFillWithLiquid" in caps,
        "slicer": kind_type in SLICERS,
        "basin": kind_type in BASINS,
        "heat-source": kind_type in APPLIANCE_HEAT,
        "cold-source": "isColdSource" in caps or (info is not None and info.cold_source),
        "brewer": kind_type in BREWERS,
        "single-slot": "receptacle" in caps and kind_type in knowledge.SINGLE_SLOT,
    }
    return tuple(p for p, holds in unary.items() if holds)


def _object_facts(obj: SceneObject, name: str, caps: frozenset[str], kind: str,
                  info: knowledge.ObjectType | None) -> Iterable[Atom]:
    yield Atom("kind", (name, kind))
    static = _static_predicates(obj.object_type, caps, info)
    for predicate in static:
        yield Atom(predicate, (name,))
    dynamic = {
        "opened": obj.is_open,
        "toggled": obj.is_toggled,
        "sliced": obj.is_sliced,
        "broken": obj.is_broken,
        "dirty": obj.is_dirty,
        "filled": obj.is_filled_with_liquid,
        "cooked": obj.is_cooked,
        "hot": obj.temperature == "Hot",
        "cold": obj.temperature == "Cold",
        "shut": "must-open" in static and not obj.is_open,
        "door-open": "interlocked" in static and obj.is_open,
    }
    for predicate, holds in dynamic.items():
        if holds:
            yield Atom(predicate, (name,))


def _current_type(obj: SceneObject, info: knowledge.ObjectType | None) -> str:
    """An already-sliced original counts as its pieces (a sliced Bread is BreadSliced)."""
    if obj.is_sliced and info is not None and info.sliced_type:
        return info.sliced_type
    return obj.object_type


def _type_facts(held_types: set[str], receptacle_types: set[str], sliceable: set[str],
                force_action: bool) -> Iterable[Atom]:
    for held in sorted(held_types):
        for target in sorted(receptacle_types):
            if knowledge.can_place(held, target, force=force_action):
                yield Atom("fits", (kind_name(held), kind_name(target)))
    for base in sorted(sliceable):
        info = _type_info(base)
        if info is not None and info.sliced_type:
            yield Atom("slices-into", (kind_name(base), kind_name(info.sliced_type)))
    cookable = sorted(t for t in held_types if (i := _type_info(t)) is not None and i.cookable)
    for appliance in sorted(receptacle_types & {"Microwave", "Toaster", BURNER}):
        for food in cookable:
            # AI2-THOR's Microwave cannot toast bread; the Toaster only takes BreadSliced.
            if appliance == "Microwave" and knowledge.base_type(food) == "Bread":
                continue
            if appliance == "Toaster" and food != "BreadSliced":
                continue
            yield Atom("cooks", (kind_name(appliance), kind_name(food)))


def _check_robot_names(team: Team, names: Mapping[str, str]) -> dict[str, str]:
    robots: dict[str, str] = {}
    for robot in team:
        word = pddl_word(robot.name)
        if word in names or word in robots or word == VIRTUAL_FLOOR or word.startswith(("kind-", "mass-")):
            raise RobotError(f"robot name {robot.name!r} clashes with another PDDL name ({word}); rename the robot")
        robots[word] = robot.name
    return robots


def problem_from_scene(scene: Scene, team: Team, goal: tuple[Literal, ...] = (), *,
                       force_action: bool = True) -> HouseholdProblem:
    """The household problem for ``scene`` and ``team`` (see the module docstring).

    ``force_action`` selects the placement rule behind ``(fits ...)``: True (AI2-THOR's
    forceAction, what the MAT-THOR executor used) restricts only the object-specific
    receptacles; False applies PlacementRestrictions too.
    """
    names, display = _name_objects(scene)
    robots = _check_robot_names(team, names)
    pddl_of = {object_id: name for name, object_id in names.items()}
    thresholds = mass_thresholds(team)
    init: set[Atom] = set()
    used_classes: set[str] = set()
    held_types: set[str] = set()
    receptacle_types: set[str] = set()
    sliceable: set[str] = set()
    kinds: dict[str, str] = {}
    types = {name: scene.get(oid).object_type for name, oid in names.items()}
    floors = sorted(name for name, oid in names.items() if scene.get(oid).object_type == "Floor")
    if not floors:
        floors = [VIRTUAL_FLOOR]
    for name, object_id in names.items():
        obj = scene.get(object_id)
        info = _type_info(obj.object_type)
        caps = _capabilities(obj, info)
        current = _current_type(obj, info)
        kinds[kind_name(current)] = current
        init.update(_object_facts(obj, name, caps, kind_name(current), info))
        if "pickupable" in caps:
            held_types.add(current)
            mass_class = mass_class_of(obj.mass, thresholds)
            used_classes.add(mass_class)
            init.add(Atom("mass-class", (name, mass_class)))
            if obj.parent is None:
                init.add(Atom("in", (name, floors[0])))
        if "receptacle" in caps:
            receptacle_types.add(current)
            init.add(Atom("destination", (name,)))
        if "sliceable" in caps and info is not None and info.sliced_type:
            sliceable.add(obj.object_type)
            held_types.add(info.sliced_type)
            kinds[kind_name(info.sliced_type)] = info.sliced_type
        if obj.parent is not None:
            init.add(Atom("in", (name, pddl_of[obj.parent])))
            if scene.get(obj.parent).object_type in knowledge.SINGLE_SLOT:
                init.add(Atom("occupied", (pddl_of[obj.parent],)))  # taken at the start: choose another
        if obj.object_type == "Floor":
            init.add(Atom("floor", (name,)))
    init.update(_robot_facts(team, thresholds, frozenset(used_classes)))
    init.update(_type_facts(held_types, receptacle_types, sliceable, force_action))
    init.update(_water_facts(scene, pddl_of))
    init.update(Atom("knob-for", (pddl_of[k], pddl_of[b])) for k, b in _knob_pairs(scene))
    objects = [TypedName(n, "item") for n in sorted(names)]
    object_ids = dict(names)
    if floors == [VIRTUAL_FLOOR]:
        objects.append(TypedName(VIRTUAL_FLOOR, "item"))
        object_ids[VIRTUAL_FLOOR] = VIRTUAL_FLOOR_ID
        init.add(Atom("floor", (VIRTUAL_FLOOR,)))
        display[VIRTUAL_FLOOR] = "the floor"
        kinds[kind_name("Floor")] = "Floor"
        types[VIRTUAL_FLOOR] = "Floor"
        init.add(Atom("kind", (VIRTUAL_FLOOR, kind_name("Floor"))))
    objects += [TypedName(r, "robot") for r in sorted(robots)]
    object_ids.update(robots)
    display.update({r: robots[r] for r in robots})
    objects += [TypedName(k, "kind") for k in sorted(kinds)]
    mass_names = [f"mass-{i}" for i in range(1, len(thresholds) + 1)] + [HEAVIEST_CLASS]
    objects += [TypedName(m, "massclass") for m in mass_names if m in used_classes or m == HEAVIEST_CLASS]
    problem = Problem(f"{pddl_word(scene.name)}-problem", DOMAIN_NAME, tuple(objects), frozenset(init), goal)
    return HouseholdProblem(
        problem=problem,
        object_ids=MappingProxyType(object_ids),
        pddl_names=MappingProxyType({v: k for k, v in object_ids.items()}),
        kinds=MappingProxyType(kinds),
        types=MappingProxyType(types),
        display=MappingProxyType(display),
        mass_limits=MappingProxyType({f"mass-{i}": t for i, t in enumerate(thresholds, start=1)
                                      if f"mass-{i}" in used_classes}),
        force_action=force_action,
    )


def _water_facts(scene: Scene, pddl_of: Mapping[str, str]) -> Iterable[Atom]:
    """Each basin is served by its nearest Faucet (or ShowerHead when there is no Faucet)."""
    sources: list[SceneObject] = []
    for source_type in WATER_SOURCES:
        sources = sources or [o for o in scene.objects if o.object_type == source_type]
    for basin in scene.objects:
        if basin.object_type in BASINS:
            source = _nearest(basin.position, sources)
            if source is not None:
                yield Atom("faucet-serves", (pddl_of[source.object_id], pddl_of[basin.object_id]))


def facts(state: frozenset[Atom], predicate: str, first: str | None = None) -> list[Atom]:
    """The atoms of ``predicate`` in ``state`` (whose first argument is ``first``, if given), sorted.

    Grounding many terminal actions reads one state many times: the first read of a predicate scans the state
    once and indexes that predicate's atoms by their first argument; later reads of it are lookups.
    """
    index = next((index for seen, index in _INDEXED if seen is state), None)
    if index is None:
        index = {}
        _INDEXED.insert(0, (state, index))
        del _INDEXED[4:]
    by_first = index.get(predicate)
    if by_first is None:
        by_first = index[predicate] = {}
        for a in state:
            if a.predicate == predicate:
                by_first.setdefault(None, []).append(a)
                if a.args:
                    by_first.setdefault(a.args[0], []).append(a)
        for atoms in by_first.values():
            atoms.sort()
    return list(by_first.get(first, ()))


_INDEXED: list[tuple[frozenset[Atom], dict[str, dict[str | None, list[Atom]]]]] = []
"""The last few states :func:`facts` indexed, by identity (states are frozen)."""


def shared_objects(hp: HouseholdProblem) -> frozenset[str]:
    """PDDL objects that parallel actions may share (kinds, mass classes, floors): the validator's
    ``share_objects`` for household schedules (two robots picking up two apples at once both name
    ``kind-apple`` and a mass class, which is no conflict)."""
    floors = {a.args[0] for a in facts(hp.problem.init, "floor")}
    return frozenset(hp.kinds) | frozenset(hp.mass_limits) | {HEAVIEST_CLASS} | floors


def with_goal(hp: HouseholdProblem, goal: tuple[Literal, ...]) -> HouseholdProblem:
    """The same problem with another goal."""
    p = hp.problem
    problem = Problem(p.name, p.domain_name, p.objects, p.init, tuple(goal))
    return HouseholdProblem(problem, hp.object_ids, hp.pddl_names, hp.kinds, hp.types, hp.display,
                            hp.mass_limits, hp.force_action)


HEATING_GOALS = frozenset({"hot", "cooked"})


def scoped_to_task(hp: HouseholdProblem, named: Iterable[str]) -> HouseholdProblem:
    """The problem with PutObject limited to the destinations a task can need.

    Fixed receptacles (not pickupable: counters, the fridge, cabinets, the sink) stay destinations;
    a portable one (a bowl, a plate, a box) stays one only when the task names it (``named``: the goal's and
    the terminal actions' arguments), or when it is a stove vessel (what a StoveBurner takes) and the goal
    heats or cooks something. Staging an object in an unnamed bowl is never needed (a counter does), and
    without the rule every pickupable object pairs with every portable receptacle: ground operators grow as
    N² in clutter. A knife (a slicer) goes on no portable receptacle and in nothing that opens unless the task
    names a knife: it is put down on a counter, not on the plate the slices go on, nor in the fridge.

    >>> from scaleplan.robots import Robot
    >>> from scaleplan.world.scene import Scene, SceneObject
    >>> scene = Scene("demo", "kitchen", (SceneObject("CounterTop|1", "CounterTop"),
    ...     SceneObject("Bowl|1", "Bowl", parent="CounterTop|1"),
    ...     SceneObject("Plate|1", "Plate", parent="CounterTop|1")))
    >>> hp = scoped_to_task(problem_from_scene(scene, (Robot("robot1", frozenset({"PutObject"})),)), ["bowl_1"])
    >>> sorted(a.args[0] for a in hp.problem.init if a.predicate == "destination")
    ['bowl_1', 'countertop_1']
    """
    p = hp.problem
    keep = set(named)
    if any(lit.positive and lit.atom.predicate in HEATING_GOALS for lit in p.goal):
        vessels = knowledge.SPECIFIC_RECEPTACLES.get(BURNER, frozenset())
        keep |= {name for name, t in hp.types.items() if t in vessels}
    portable = {a.args[0] for a in p.init if a.predicate == "pickupable"}
    dropped = {a for a in p.init if a.predicate == "destination" and a.args[0] in portable and a.args[0] not in keep}
    # a knife is put down on a counter, not on the plate the food goes on nor in the fridge, unless the task
    # names a knife
    if not {hp.types.get(n) for n in keep} & SLICERS:
        closed_in = portable | {a.args[0] for a in p.init if a.predicate == "openable"}
        away = {kind_name(hp.types[n]) for n in closed_in if n in hp.types}
        dropped |= {a for a in p.init if a.predicate == "fits" and hp.kinds.get(a.args[0]) in SLICERS
                    and a.args[1] in away}
    problem = Problem(p.name, p.domain_name, p.objects, p.init - dropped, p.goal)
    return HouseholdProblem(problem, hp.object_ids, hp.pddl_names, hp.kinds, hp.types, hp.display,
                            hp.mass_limits, hp.force_action)


__all__ = ["HouseholdProblem", "mass_class_of", "mass_thresholds", "problem_from_scene", "scoped_to_task",
           "shared_objects", "with_goal"]
