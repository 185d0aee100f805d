"""AI2-THOR's own object metadata (``event.metadata["objects"]``) to and from a :class:`Scene`.

An entry needs ``objectId`` and ``objectType``; everything else is optional. Capability
flags come from a ``flags`` list (the reference data's layout), else from AI2-THOR's
booleans (``pickupable``, ``receptacle``, ``canFillWithLiquid``, ``isHeatSource``, ...),
else from the type's knowledge. States come from the top-level fields (``isOpen``,
``isToggled``, ``temperature``, ...) and a ``state`` mapping of non-default ones.

**The direct parent.** AI2-THOR's ``parentReceptacles`` may list several receptacles
(the Plate and the CounterTop under it, a Box and the Floor, two StoveBurners under one
Pan). The direct parent is chosen among the listed ids that exist in the scene by:

1. if some of them list the object in their ``receptacleObjectIds``, only those;
2. an object that cannot be picked up (a CounterTop, a Fridge) is never inside a
   pickupable receptacle or a must-be-open one (a Fridge is not inside a Cabinet); if it is
   itself a receptacle, it stands only on the Floor or on a heavier-or-massless fixed
   receptacle, and only when its own mass is known (a Microwave on a CounterTop, not a
   CounterTop in a SinkBasin nor a DiningTable on a Chair); the Floor is never inside anything;
3. drop every candidate that is itself listed as a parent of another candidate (it is an
   ancestor, so less specific);
4. of what remains, the nearest to the object (horizontal distance), then the smallest id;
5. a choice that would close a containment cycle is skipped (objects are settled in
   input order).

**Stove knobs.** A StoveKnob without ``controlledObjects`` is linked to a StoveBurner by
pairing knobs and burners nearest-first (each burner to at most one knob).

>>> objects = [
...     {"objectId": "CounterTop|1", "objectType": "CounterTop", "parentReceptacles": None},
...     {"objectId": "Plate|1", "objectType": "Plate", "parentReceptacles": ["CounterTop|1"]},
...     {"objectId": "Apple|1", "objectType": "Apple", "parentReceptacles": ["CounterTop|1", "Plate|1"]},
... ]
>>> scene = scene_from_metadata("demo", objects, "kitchen")
>>> scene.get("Apple|1").parent
'Plate|1'
>>> scene_to_metadata(scene)[2]["parentReceptacles"]
['Plate|1', 'CounterTop|1']
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

from scaleplan.errors import SceneError
from scaleplan.world import knowledge
from scaleplan.world.scene import ROOM_TEMPERATURE, STATE_FIELDS, TEMPERATURES, Scene, SceneObject

#: AI2-THOR's capability booleans, in a stable order.
CAPABILITY_FLAGS: tuple[str, ...] = tuple(word for _, word in knowledge.FLAG_LETTERS.values())




def _fail(name: str, index: int, what: str) -> SceneError:
    return SceneError(f"scene {name}: object #{index}: {what}; expected AI2-THOR metadata (objectId, objectType, ...)")


def _position(raw: Any, name: str, index: int) -> tuple[float, float, float]:
    if raw is None:
        return (0.0, 0.0, 0.0)
    values: tuple[Any, ...] = ()
    if isinstance(raw, Mapping):
        values = tuple(raw.get(axis) for axis in "xyz")
    elif isinstance(raw, Sequence) and not isinstance(raw, str) and len(raw) == 3:
        values = tuple(raw)
    if len(values) == 3 and all(
        isinstance(v, int | float) and not isinstance(v, bool) and math.isfinite(v) for v in values
    ):
        return (float(values[0]), float(values[1]), float(values[2]))
    raise _fail(name, index, f"position {raw!r} is not {{x, y, z}} in metres")


def _flags(entry: Mapping[str, Any], object_type: str, name: str, index: int) -> frozenset[str]:
    raw = entry.get("flags")
    if raw is not None:
        if not isinstance(raw, list) or not all(isinstance(f, str) for f in raw):
            raise _fail(name, index, "flags must be a list of names")
        return frozenset(raw)
    if any(word in entry for word in CAPABILITY_FLAGS):
        return frozenset(word for word in CAPABILITY_FLAGS if entry.get(word) is True)
    canonical = knowledge.canonical_type(object_type)
    return knowledge.object_type(canonical).flags if canonical else frozenset()


def _ids(raw: Any, field: str, name: str, index: int) -> tuple[str, ...]:
    if raw is None:
        return ()
    if not isinstance(raw, list) or not all(isinstance(i, str) for i in raw):
        raise _fail(name, index, f"{field} must be a list of object ids or null")
    return tuple(raw)


def _number(raw: Any, field: str, name: str, index: int) -> float:
    if raw is None:
        return 0.0
    if isinstance(raw, bool) or not isinstance(raw, int | float) or not math.isfinite(raw):
        raise _fail(name, index, f"{field} {raw!r} is not a number")
    return float(raw)


def _mass(raw: Any, name: str, index: int) -> float:
    mass = _number(raw, "mass", name, index)
    if mass < 0:
        raise _fail(name, index, f"mass {mass} is negative")
    return mass


def _object(entry: Any, name: str, index: int) -> tuple[SceneObject, tuple[str, ...], tuple[str, ...] | None]:
    """One entry -> (object without parent, listed parents, listed receptacleObjectIds or None)."""
    if not isinstance(entry, Mapping):
        raise _fail(name, index, f"got {type(entry).__name__}, not an object")
    object_id, object_type = entry.get("objectId"), entry.get("objectType")
    if not isinstance(object_id, str) or not object_id or not isinstance(object_type, str) or not object_type:
        raise _fail(name, index, "objectId and objectType must be non-empty strings")
    states: dict[str, Any] = {k: entry[k] for k, _ in STATE_FIELDS if k in entry}
    if "temperature" in entry:
        states["temperature"] = entry["temperature"]
    extra = entry.get("state")
    if extra is not None:
        if not isinstance(extra, Mapping):
            raise _fail(name, index, "state must be a mapping")
        states.update(extra)
    values: dict[str, Any] = {}
    for key, attr in STATE_FIELDS:
        value = states.get(key, False)
        if not isinstance(value, bool):
            raise _fail(name, index, f"{key} {value!r} is not true/false")
        values[attr] = value
    temperature = states.get("temperature", ROOM_TEMPERATURE)
    if temperature not in TEMPERATURES:
        raise _fail(name, index, f"temperature {temperature!r} is not one of {sorted(TEMPERATURES)}")
    flags = _flags(entry, object_type, name, index)
    rotation = entry.get("rotation")
    rotation_y = entry.get("rotation_y", rotation.get("y") if isinstance(rotation, Mapping) else None)
    materials = entry.get("salientMaterials") or ()
    if not isinstance(materials, list | tuple) or not all(isinstance(m, str) for m in materials):
        raise _fail(name, index, "salientMaterials must be a list of names")
    obj = SceneObject(
        object_id=object_id,
        object_type=object_type,
        position=_position(entry.get("position"), name, index),
        mass=_mass(entry.get("mass"), name, index),
        flags=flags,
        openable="openable" in flags,
        temperature=temperature,
        controlled_objects=_ids(entry.get("controlledObjects"), "controlledObjects", name, index),
        name=str(entry.get("name") or ""),
        asset_id=str(entry.get("assetId") or ""),
        rotation_y=_number(rotation_y, "rotation", name, index),
        salient_materials=tuple(materials),
        **values,
    )
    parents = _ids(entry.get("parentReceptacles"), "parentReceptacles", name, index)
    contents = entry.get("receptacleObjectIds")
    listed = _ids(contents, "receptacleObjectIds", name, index) if contents is not None else None
    return obj, parents, listed


def _horizontal(a: SceneObject, b: SceneObject) -> float:
    return math.hypot(a.position[0] - b.position[0], a.position[2] - b.position[2])


def _is_fixed(obj: SceneObject) -> bool:
    return "pickupable" not in obj.flags


def _fixed_may_stand_on(obj: SceneObject, parent: SceneObject) -> bool:
    """Rule 2 for an object that cannot be picked up (see the module docstring)."""
    parent_type = knowledge.canonical_type(parent.object_type)
    if not _is_fixed(parent) or parent_type in knowledge.MUST_BE_OPEN:
        return False
    if parent_type == "Floor" or "receptacle" not in obj.flags:
        return True
    # A fixed receptacle (a CounterTop, a DiningTable) inside another would leak its contents
    # into that one's; allow it only for a known lighter one (a Microwave on a CounterTop).
    return obj.mass > 0 and (parent.mass == 0 or obj.mass <= parent.mass)


def _ranked_parents(
    obj: SceneObject,
    listed: tuple[str, ...],
    by_id: Mapping[str, SceneObject],
    parents_of: Mapping[str, tuple[str, ...]],
    contents_of: Mapping[str, tuple[str, ...] | None],
) -> list[str]:
    if knowledge.canonical_type(obj.object_type) == "Floor":
        return []
    candidates = [p for p in dict.fromkeys(listed) if p in by_id and p != obj.object_id]
    confirmed = [p for p in candidates if obj.object_id in (contents_of.get(p) or ())]
    if confirmed:
        candidates = confirmed
    if _is_fixed(obj):
        candidates = [p for p in candidates if _fixed_may_stand_on(obj, by_id[p])]
    specific = [p for p in candidates if not any(p in parents_of.get(q, ()) for q in candidates if q != p)]
    return sorted(specific or candidates, key=lambda p: (_horizontal(obj, by_id[p]), p))


def _closes_cycle(child: str, parent: str, chosen: Mapping[str, str | None]) -> bool:
    current: str | None = parent
    seen: set[str] = set()
    while current is not None and current not in seen:
        if current == child:
            return True
        seen.add(current)
        current = chosen.get(current)
    return False


def _link_stove_knobs(objects: list[SceneObject]) -> None:
    knobs = [i for i, o in enumerate(objects) if o.object_type == "StoveKnob" and not o.controlled_objects]
    burners = [i for i, o in enumerate(objects) if o.object_type == "StoveBurner"]
    taken = {c for o in objects if o.object_type == "StoveKnob" for c in o.controlled_objects}
    free = [b for b in burners if objects[b].object_id not in taken]
    pairs = sorted(
        ((_horizontal(objects[k], objects[b]) + abs(objects[k].position[1] - objects[b].position[1]), k, b)
         for k in knobs for b in free),
        key=lambda t: (t[0], objects[t[1]].object_id, objects[t[2]].object_id),
    )
    used_knobs: set[int] = set()
    used_burners: set[int] = set()
    for _, k, b in pairs:
        if k in used_knobs or b in used_burners:
            continue
        used_knobs.add(k)
        used_burners.add(b)
        knob = objects[k]
        objects[k] = SceneObject(**{**_fields(knob), "controlled_objects": (objects[b].object_id,)})


def _fields(obj: SceneObject) -> dict[str, Any]:
    return {f: getattr(obj, f) for f in obj.__dataclass_fields__}


def scene_from_metadata(
    name: str,
    objects: list[dict[str, Any]],
    category: str = "unknown",
    agent_start: tuple[float, float, float] | None = None,
) -> Scene:
    """A Scene from AI2-THOR's ``event.metadata["objects"]`` list; SceneError on malformed input."""
    if not isinstance(objects, list):
        raise SceneError(f"scene {name}: expected a list of AI2-THOR objects, got {type(objects).__name__}")
    parsed = [_object(entry, name, i) for i, entry in enumerate(objects)]
    by_id: dict[str, SceneObject] = {}
    for i, (obj, _, _) in enumerate(parsed):
        if obj.object_id in by_id:
            raise _fail(name, i, f"objectId {obj.object_id} appears twice")
        by_id[obj.object_id] = obj
    parents_of = {obj.object_id: listed for obj, listed, _ in parsed}
    contents_of = {obj.object_id: contents for obj, _, contents in parsed}
    chosen: dict[str, str | None] = {}
    for obj, listed, _ in parsed:
        parent = None
        for candidate in _ranked_parents(obj, listed, by_id, parents_of, contents_of):
            if not _closes_cycle(obj.object_id, candidate, chosen):
                parent = candidate
                break
        chosen[obj.object_id] = parent
    placed = [SceneObject(**{**_fields(obj), "parent": chosen[obj.object_id]}) for obj, _, _ in parsed]
    _link_stove_knobs(placed)
    try:
        return Scene(name, category, tuple(placed), agent_start)
    except ValueError as error:
        raise SceneError(f"{error}; check the scene's objectIds") from None


def scene_to_metadata(scene: Scene) -> list[dict[str, Any]]:
    """The scene as AI2-THOR-style object metadata (what :func:`scene_from_metadata` reads back).

    ``parentReceptacles`` lists the direct parent first, then its ancestors.
    """
    contents: dict[str, list[str]] = {}
    for obj in scene.objects:
        if obj.parent is not None:
            contents.setdefault(obj.parent, []).append(obj.object_id)
    result: list[dict[str, Any]] = []
    for obj in scene.objects:
        chain: list[str] = []
        current = obj.parent
        while current is not None:
            chain.append(current)
            current = scene.get(current).parent
        x, y, z = obj.position
        entry: dict[str, Any] = {
            "objectId": obj.object_id,
            "objectType": obj.object_type,
            "name": obj.name,
            "assetId": obj.asset_id,
            "position": {"x": x, "y": y, "z": z},
            "rotation": {"x": 0.0, "y": obj.rotation_y, "z": 0.0},
            "mass": obj.mass,
            "salientMaterials": list(obj.salient_materials),
            **{word: word in obj.flags for word in CAPABILITY_FLAGS},
            **{key: getattr(obj, attr) for key, attr in STATE_FIELDS},
            "openness": 1.0 if obj.is_open else 0.0,
            "temperature": obj.temperature,
            "isPickedUp": False,
            "parentReceptacles": chain or None,
            "receptacleObjectIds": contents.get(obj.object_id, []) if "receptacle" in obj.flags else None,
            "controlledObjects": list(obj.controlled_objects) or None,
        }
        result.append(entry)
    return result
