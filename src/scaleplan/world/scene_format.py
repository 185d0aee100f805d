"""scaleplan's own JSON scene format: :func:`scene_to_dict` / :func:`scene_from_dict`.

A document::

    {"format": "scaleplan-scene", "version": 1, "name": "kitchen", "category": "kitchen",
     "agent_start": [x, y, z] or null,
     "objects": [{"id": "Apple|+01.20|+00.95|-00.30", "type": "Apple", "at": [1.2, 0.95, -0.3],
                  "in": "CounterTop|...", "mass": 0.2, "state": {"isOpen": true, ...}, ...}, ...]}

Per object only ``id``, ``type`` and ``at`` are required. ``in`` is the direct receptacle.
``flags`` (AI2-THOR capability words) default to the type's knowledge and are written only
when they differ. ``state`` holds the non-default states under AI2-THOR's names (isOpen,
isToggled, isDirty, isFilledWithLiquid, isSliced, isCooked, isBroken, temperature).
Optional: ``controls`` (ids switched, a StoveKnob's burner), ``name``, ``asset``,
``rotation_y``, ``materials``.

>>> from scaleplan.world.scene import Scene, SceneObject
>>> scene = Scene("s", "kitchen", (SceneObject("Fridge|1", "Fridge", flags=frozenset({"receptacle"})),))
>>> scene_from_dict(scene_to_dict(scene)) == scene
True
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from typing import Any

from scaleplan.errors import SceneError
from scaleplan.world import knowledge
from scaleplan.world.scene import ROOM_TEMPERATURE, STATE_FIELDS, TEMPERATURES, Scene, SceneObject

FORMAT = "scaleplan-scene"
VERSION = 1

_OBJECT_KEYS = frozenset({"id", "type", "at", "in", "mass", "flags", "state", "controls", "name", "asset",
                          "rotation_y", "materials"})


def default_flags(object_type: str) -> frozenset[str]:
    """The capability flags a type's instances have unless a scene says otherwise."""
    canonical = knowledge.canonical_type(object_type)
    return knowledge.object_type(canonical).flags if canonical else frozenset()


def is_scene_document(data: object) -> bool:
    """Whether ``data`` claims to be in this format (rather than an AI2-THOR objects list)."""
    return isinstance(data, Mapping) and data.get("format") == FORMAT


def _object_to_dict(obj: SceneObject) -> dict[str, Any]:
    entry: dict[str, Any] = {"id": obj.object_id, "type": obj.object_type, "at": list(obj.position)}
    if obj.parent is not None:
        entry["in"] = obj.parent
    if obj.mass:
        entry["mass"] = obj.mass
    if obj.flags != default_flags(obj.object_type):
        entry["flags"] = sorted(obj.flags)
    state: dict[str, Any] = {key: True for key, attr in STATE_FIELDS if getattr(obj, attr)}
    if obj.temperature != ROOM_TEMPERATURE:
        state["temperature"] = obj.temperature
    if state:
        entry["state"] = state
    if obj.controlled_objects:
        entry["controls"] = list(obj.controlled_objects)
    if obj.name:
        entry["name"] = obj.name
    if obj.asset_id:
        entry["asset"] = obj.asset_id
    if obj.rotation_y:
        entry["rotation_y"] = obj.rotation_y
    if obj.salient_materials:
        entry["materials"] = list(obj.salient_materials)
    return entry


def scene_to_dict(scene: Scene) -> dict[str, Any]:
    """The scene as a JSON-ready document (objects in scene order)."""
    return {
        "format": FORMAT,
        "version": VERSION,
        "name": scene.name,
        "category": scene.category,
        "agent_start": list(scene.agent_start) if scene.agent_start is not None else None,
        "objects": [_object_to_dict(o) for o in scene.objects],
    }


def dumps_scene(scene: Scene) -> str:
    """The scene as JSON text, one object a line (stable, diff-friendly)."""
    doc = scene_to_dict(scene)
    objects = doc.pop("objects")
    head = json.dumps(doc)[:-1]
    lines = ",\n".join("  " + json.dumps(o) for o in objects)
    return f'{head}, "objects": [\n{lines}\n]}}\n'


class _Reader:
    """Field checks with messages that name the source, the object and the field."""

    def __init__(self, source: str) -> None:
        self.source = source

    def fail(self, what: str) -> SceneError:
        return SceneError(f"{self.source}: {what} (scaleplan scene format, see scaleplan.world.scene_format)")

    def text(self, value: Any, where: str) -> str:
        if not isinstance(value, str) or not value:
            raise self.fail(f"{where} must be a non-empty string, got {value!r}")
        return value

    def number(self, value: Any, where: str) -> float:
        if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
            raise self.fail(f"{where} must be a number, got {value!r}")
        return float(value)

    def mass(self, value: Any, where: str) -> float:
        mass = self.number(value, where)
        if mass < 0:
            raise self.fail(f"{where} must be 0 or more kg, got {mass}")
        return mass

    def names(self, value: Any, where: str) -> tuple[str, ...]:
        if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
            raise self.fail(f"{where} must be a list of names, got {value!r}")
        return tuple(value)

    def triple(self, value: Any, where: str) -> tuple[float, float, float]:
        if not isinstance(value, list) or len(value) != 3:
            raise self.fail(f"{where} must be [x, y, z], got {value!r}")
        x, y, z = (self.number(v, where) for v in value)
        return (x, y, z)

    def state(self, value: Any, where: str) -> dict[str, Any]:
        if not isinstance(value, Mapping):
            raise self.fail(f"{where} must be a mapping, got {value!r}")
        result: dict[str, Any] = {}
        known = {key: attr for key, attr in STATE_FIELDS}
        for key, item in value.items():
            if key == "temperature":
                if item not in TEMPERATURES:
                    raise self.fail(f"{where}.temperature must be one of {list(TEMPERATURES)}, got {item!r}")
                result["temperature"] = item
            elif key in known:
                if not isinstance(item, bool):
                    raise self.fail(f"{where}.{key} must be true/false, got {item!r}")
                result[known[key]] = item
            else:
                raise self.fail(f"{where}: unknown state {key!r}; known: {[k for k, _ in STATE_FIELDS]}, temperature")
        return result

    def scene_object(self, entry: Any, index: int) -> SceneObject:
        where = f"objects[{index}]"
        if not isinstance(entry, Mapping):
            raise self.fail(f"{where} must be an object, got {type(entry).__name__}")
        unknown = set(entry) - _OBJECT_KEYS
        if unknown:
            raise self.fail(f"{where}: unknown keys {sorted(unknown)}; known: {sorted(_OBJECT_KEYS)}")
        if "at" not in entry:
            raise self.fail(f"{where}: missing 'at' (the position [x, y, z])")
        object_type = self.text(entry.get("type"), f"{where}.type")
        flags = (frozenset(self.names(entry["flags"], f"{where}.flags")) if "flags" in entry
                 else default_flags(object_type))
        return SceneObject(
            object_id=self.text(entry.get("id"), f"{where}.id"),
            object_type=object_type,
            position=self.triple(entry["at"], f"{where}.at"),
            parent=self.text(entry["in"], f"{where}.in") if entry.get("in") is not None else None,
            mass=self.mass(entry.get("mass", 0.0), f"{where}.mass"),
            flags=flags,
            openable="openable" in flags,
            controlled_objects=self.names(entry.get("controls", []), f"{where}.controls"),
            name=str(entry.get("name", "")),
            asset_id=str(entry.get("asset", "")),
            rotation_y=self.number(entry.get("rotation_y", 0.0), f"{where}.rotation_y"),
            salient_materials=self.names(entry.get("materials", []), f"{where}.materials"),
            **self.state(entry.get("state", {}), f"{where}.state"),
        )


def scene_from_dict(data: object, source: str = "<scene>") -> Scene:
    """A Scene from a document in this format; SceneError saying what is wrong otherwise."""
    reader = _Reader(source)
    if not is_scene_document(data):
        raise reader.fail(f"not a scene document: expected an object with \"format\": \"{FORMAT}\"")
    assert isinstance(data, Mapping)
    if data.get("version") != VERSION:
        raise reader.fail(f"unsupported version {data.get('version')!r}; this scaleplan reads version {VERSION}")
    objects = data.get("objects")
    if not isinstance(objects, list):
        raise reader.fail("'objects' must be a list")
    start = data.get("agent_start")
    try:
        return Scene(
            name=reader.text(data.get("name"), "name"),
            category=reader.text(data.get("category", "unknown"), "category"),
            objects=tuple(reader.scene_object(entry, i) for i, entry in enumerate(objects)),
            agent_start=reader.triple(start, "agent_start") if start is not None else None,
        )
    except ValueError as error:
        raise reader.fail(str(error)) from None
