"""Seeded clutter: N extra pickupable objects that have nothing to do with the task.

Rules (so clutter never changes what a task means):

- types: pickupable, not pieces (no AppleSliced), found in the scene's room kind (any room
  when the category is unknown), and *absent from the scene* when any such type is left
  (so a task's "Apple" still resolves to the scene's own apple); otherwise any fitting type;
- hosts: receptacles of the scene that are not pickupable (no clutter in a Pan), not openable
  (nothing hidden in a closed Cabinet), not object-specific (Toaster, StoveBurner, ...) and not
  a basin or bin (Sink, SinkBasin, Bathtub, BathtubBasin, GarbageCan, whose contents tasks
  check); a type goes only where PlacementRestrictions allow it (the Floor, a CounterTop, ...);
- ids are AI2-THOR style ``Type|+x.xx|+y.yy|+z.zz`` near the host, with ``|k`` appended in
  the rare case of a collision; masses are drawn within the type's mass range.

Deterministic for a seed; O(n) after an O(types x hosts) set-up.

>>> from scaleplan.world.library import load_scene
>>> kitchen = load_scene("kitchen")
>>> a, b = add_clutter(kitchen, 20, seed=3), add_clutter(kitchen, 20, seed=3)
>>> a == b, len(a.objects) - len(kitchen.objects)
(True, 20)
"""

from __future__ import annotations

import random

from scaleplan.errors import SceneError
from scaleplan.world import knowledge
from scaleplan.world.scene import Scene, SceneObject

#: Receptacle types that never receive clutter: tasks check what is in them.
NO_CLUTTER_IN: frozenset[str] = frozenset({"Sink", "SinkBasin", "Bathtub", "BathtubBasin", "GarbageCan"})

_SPREAD = 0.3  # metres around the host's position


def _object_id(object_type: str, position: tuple[float, float, float]) -> str:
    x, y, z = position
    return f"{object_type}|{x:+06.2f}|{y:+06.2f}|{z:+06.2f}"


def _hosts(scene: Scene) -> list[SceneObject]:
    hosts = []
    for obj in scene.objects:
        canonical = knowledge.canonical_type(obj.object_type)
        if canonical is None or not knowledge.is_receptacle_type(canonical):
            continue
        if "pickupable" in obj.flags or obj.openable or "openable" in obj.flags or obj.is_broken:
            continue
        if canonical in knowledge.MUST_BE_OPEN or canonical in knowledge.SPECIFIC_RECEPTACLES:
            continue
        if canonical in NO_CLUTTER_IN:
            continue
        hosts.append(obj)
    return hosts


def _clutter_types(scene: Scene) -> list[knowledge.ObjectType]:
    rooms = {scene.category} if scene.category in knowledge.ROOMS else set(knowledge.ROOMS)
    fitting = [t for t in knowledge.object_types() if t.pickupable and not t.derived and t.rooms & rooms]
    present = {knowledge.canonical_type(t) for t in scene.types}
    absent = [t for t in fitting if t.name not in present]
    return absent or fitting


MAX_CLUTTER = 100_000
"""Most objects ``--clutter`` adds to one scene (10 000 already take seconds per job)."""


def add_clutter(scene: Scene, n: int, seed: int) -> Scene:
    """The scene with ``n`` random irrelevant objects added after its own (see the module rules)."""
    if n < 0:
        raise ValueError(f"clutter count must be >= 0, got {n}")
    if n == 0:
        return scene
    hosts = _hosts(scene)
    options: list[tuple[knowledge.ObjectType, list[SceneObject]]] = []
    for kind in _clutter_types(scene):
        fits = [h for h in hosts if knowledge.can_place(kind.name, h.object_type, force=False)]
        if fits:
            options.append((kind, fits))
    if not options:
        raise SceneError(
            f"cannot add clutter to scene {scene.name}: no open, non-specific receptacle (Floor, CounterTop, "
            f"table, ...) fits a pickupable {scene.category} type"
        )
    rng = random.Random(seed)
    taken = {o.object_id for o in scene.objects}
    added: list[SceneObject] = []
    for _ in range(n):
        kind, fits = options[rng.randrange(len(options))]
        host = fits[rng.randrange(len(fits))]
        hx, hy, hz = host.position
        position = (
            round(hx + rng.uniform(-_SPREAD, _SPREAD), 3),
            round(hy + 0.05, 3),
            round(hz + rng.uniform(-_SPREAD, _SPREAD), 3),
        )
        object_id = _object_id(kind.name, position)
        suffix = 1
        while object_id in taken:
            suffix += 1
            object_id = f"{_object_id(kind.name, position)}|{suffix}"
        taken.add(object_id)
        lo, hi = kind.mass_range or (0.0, 0.0)
        flags = kind.flags
        added.append(
            SceneObject(
                object_id=object_id,
                object_type=kind.name,
                position=position,
                parent=host.object_id,
                mass=round(rng.uniform(lo, hi), 3) if hi > lo else lo,
                flags=flags,
                openable="openable" in flags,
                salient_materials=kind.salient_materials,
            )
        )
    return Scene(scene.name, scene.category, scene.objects + tuple(added), scene.agent_start)
