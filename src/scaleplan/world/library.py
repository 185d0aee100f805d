"""Scenes by name: the built-in ones, the 120 iTHOR floor plans, or a JSON file.

>>> scene = load_scene("kitchen")
>>> scene.category, len(scene.of_type("Fridge"))
('kitchen', 1)
>>> BUILTIN_SCENES
('kitchen', 'living_room', 'bedroom', 'bathroom')
"""

from __future__ import annotations

import json
import re
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

from scaleplan import settings
from scaleplan.errors import DataDirError, SceneError
from scaleplan.files import MB, exists, read_text
from scaleplan.world.scene import Scene
from scaleplan.world.scene_format import is_scene_document, scene_from_dict
from scaleplan.world.thor_metadata import scene_from_metadata

BUILTIN_SCENES: tuple[str, ...] = ("kitchen", "living_room", "bedroom", "bathroom")

SCENES_FILE = "ai2thor/scenes.json"
MAX_SCENE_BYTES = 64 * MB  # a scene file (a 10 000-object scene is a few MB)
MAX_SCENES_FILE_BYTES = 256 * MB  # the reference data's iTHOR scenes (about 2 MB)

_FLOOR_PLAN = re.compile(r"floorplan(\d{1,6})(?:_physics)?", re.IGNORECASE)

# iTHOR numbering: 1-30 kitchens, 201-230 living rooms, 301-330 bedrooms, 401-430 bathrooms.
_CATEGORY_BY_HUNDREDS = {0: "kitchen", 2: "living_room", 3: "bedroom", 4: "bathroom"}


def floor_plan_category(name: str) -> str:
    """The room kind of an iTHOR floor plan name ("FloorPlan205" -> "living_room"), else "unknown"."""
    match = _FLOOR_PLAN.fullmatch(name.strip())
    if match is None:
        return "unknown"
    return _CATEGORY_BY_HUNDREDS.get(int(match.group(1)) // 100, "unknown")


def _available() -> str:
    return (f"built-in scenes {', '.join(BUILTIN_SCENES)}; FloorPlan1-30, 201-230, 301-330, 401-430 "
            f"(with the reference data directory); or a path to a .json scene file")


@cache
def _builtin(name: str) -> Scene:
    text = resources.files("scaleplan.world").joinpath("scenes", f"{name}.json").read_text(encoding="utf-8")
    return scene_from_dict(json.loads(text), source=f"built-in scene {name}")


@cache
def _floor_plans(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(read_text(path, limit=MAX_SCENES_FILE_BYTES))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as error:
        raise SceneError(f"{path}: cannot read the iTHOR scenes file ({error}); check the data directory") from None
    if not isinstance(data, dict):
        raise SceneError(f"{path}: expected a mapping of floor plan names to scenes")
    return data


def _floor_plan(name: str) -> Scene:
    match = _FLOOR_PLAN.fullmatch(name.strip())
    assert match is not None
    key = f"FloorPlan{int(match.group(1))}"
    try:
        path = settings.data_file(SCENES_FILE)
    except DataDirError as error:
        raise SceneError(f"scene {key} comes from the reference data: {error}") from None
    return _floor_plan_scene(key, path.resolve())


@cache
def _floor_plan_scene(key: str, path: Path) -> Scene:
    entry = _floor_plans(path).get(key)
    if not isinstance(entry, dict):
        raise SceneError(f"no iTHOR scene {key!r} in {path}; available: {_available()}")
    return _scene_from_entry(key, entry, str(path))


def _scene_from_entry(name: str, entry: dict[str, Any], source: str) -> Scene:
    """A ``{"objects": [...], "category"?, "agent_start_pose_5_0_0"?}`` mapping (an iTHOR scene or a metadata dump)."""
    category = entry.get("category")
    if not isinstance(category, str):
        category = floor_plan_category(str(entry.get("sceneName", name)))
    start = None
    pose = entry.get("agent_start_pose_5_0_0") or entry.get("agent")
    if isinstance(pose, dict) and isinstance(pose.get("position"), dict):
        position = pose["position"]
        try:
            start = (float(position["x"]), float(position["y"]), float(position["z"]))
        except (KeyError, TypeError, ValueError):
            raise SceneError(f"{source}: scene {name}: agent position {position!r} is not {{x, y, z}}") from None
    objects = entry.get("objects")
    if not isinstance(objects, list):
        raise SceneError(f"{source}: scene {name}: 'objects' must be a list of AI2-THOR objects")
    try:
        return scene_from_metadata(name, objects, category, agent_start=start)
    except SceneError as error:
        raise SceneError(f"{source}: {error}") from None


def load_scene_file(path: Path) -> Scene:
    """A scene from a JSON file: the scaleplan scene format, an AI2-THOR ``metadata["objects"]`` list,
    or an ``event.metadata``-like mapping with ``objects``."""
    try:
        data = json.loads(read_text(path, limit=MAX_SCENE_BYTES))
    except OSError as error:
        raise SceneError(f"{path}: cannot read the scene file ({error.strerror or error})") from None
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise SceneError(f"{path}: not valid JSON ({error}); expected a scene file") from None
    except RecursionError:
        raise SceneError(f"{path}: JSON nested too deeply to be a scene file") from None
    name = path.stem
    if is_scene_document(data):
        return scene_from_dict(data, source=str(path))
    if isinstance(data, list):
        try:
            return scene_from_metadata(name, data, floor_plan_category(name))
        except SceneError as error:
            raise SceneError(f"{path}: {error}") from None
    if isinstance(data, dict) and "objects" in data:
        return _scene_from_entry(str(data.get("sceneName") or name), data, str(path))
    raise SceneError(
        f"{path}: not a scene: expected a scaleplan scene document (\"format\": \"scaleplan-scene\"), "
        f"an AI2-THOR objects list, or a mapping with 'objects'"
    )


def load_scene(name_or_path: str) -> Scene:
    """A scene by built-in name, iTHOR floor plan name ("FloorPlan15"), or JSON file path.

    Scenes are immutable, so the same built-in or floor plan is parsed once per process.
    """
    key = name_or_path.strip()
    if key.lower() in BUILTIN_SCENES:
        return _builtin(key.lower())
    if _FLOOR_PLAN.fullmatch(key):
        return _floor_plan(key)
    path = Path(key).expanduser()
    if exists(path):
        return load_scene_file(path)
    if path.suffix.lower() == ".json" or "/" in key:
        raise SceneError(f"scene file {key!r} not found; available: {_available()}")
    raise SceneError(f"unknown scene {key!r}; available: {_available()}")
