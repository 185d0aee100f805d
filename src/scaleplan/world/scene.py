"""A household scene: typed objects, where each one is, and its states.

This is the project's own format, independent of any simulator. Loaders turn
AI2-THOR metadata (``event.metadata["objects"]``) and the built-in scenes into it;
the PDDL problem builder and ThorSim both start from it.

>>> s = Scene("demo", "kitchen", (SceneObject("Fridge|1", "Fridge", openable=True),
...                               SceneObject("Apple|1", "Apple", parent="Fridge|1")))
>>> [o.object_id for o in s.contents("Fridge|1")]
['Apple|1']
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from scaleplan.errors import UnknownObjectError

ROOM_TEMPERATURE = "RoomTemp"
TEMPERATURES: tuple[str, ...] = (ROOM_TEMPERATURE, "Hot", "Cold")

#: AI2-THOR's boolean state fields and the SceneObject fields that hold them, in a stable order.
STATE_FIELDS: tuple[tuple[str, str], ...] = (
    ("isOpen", "is_open"),
    ("isToggled", "is_toggled"),
    ("isDirty", "is_dirty"),
    ("isFilledWithLiquid", "is_filled_with_liquid"),
    ("isSliced", "is_sliced"),
    ("isCooked", "is_cooked"),
    ("isBroken", "is_broken"),
)


@dataclass(frozen=True)
class SceneObject:
    """One object instance at scene start.

    ``parent`` is the direct receptacle's id (None for objects standing on their own,
    like a Fridge or the Floor). ``flags`` are the instance's capability flags in
    AI2-THOR's words ("pickupable", "receptacle", "openable", "toggleable", ...).
    ``controlled_objects`` are the ids this object switches (a StoveKnob's StoveBurner,
    AI2-THOR's ``controlledObjects``). ``name``, ``asset_id``, ``rotation_y`` and
    ``salient_materials`` are carried over from AI2-THOR metadata when known.
    """

    object_id: str
    object_type: str
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    parent: str | None = None
    mass: float = 0.0
    flags: frozenset[str] = frozenset()
    openable: bool = False
    is_open: bool = False
    is_toggled: bool = False
    is_dirty: bool = False
    is_filled_with_liquid: bool = False
    is_sliced: bool = False
    is_cooked: bool = False
    is_broken: bool = False
    temperature: str = ROOM_TEMPERATURE
    controlled_objects: tuple[str, ...] = ()
    name: str = ""
    asset_id: str = ""
    rotation_y: float = 0.0
    salient_materials: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.object_id or not self.object_type:
            raise ValueError("a scene object needs an object_id and an object_type")
        if self.parent == self.object_id:
            raise ValueError(f"{self.object_id} cannot be its own receptacle")
        if not (math.isfinite(self.mass) and self.mass >= 0):
            raise ValueError(f"{self.object_id}: mass must be 0 or more kg, got {self.mass}")


@dataclass(frozen=True)
class Scene:
    """A named scene: its objects in a stable order (as given)."""

    name: str
    category: str
    objects: tuple[SceneObject, ...]
    agent_start: tuple[float, float, float] | None = None
    _by_id: dict[str, SceneObject] = field(init=False, repr=False, compare=False, hash=False)

    def __post_init__(self) -> None:
        by_id: dict[str, SceneObject] = {}
        for obj in self.objects:
            if obj.object_id in by_id:
                raise ValueError(f"scene {self.name}: object id {obj.object_id} appears twice")
            by_id[obj.object_id] = obj
        for obj in self.objects:
            if obj.parent is not None and obj.parent not in by_id:
                raise ValueError(f"scene {self.name}: {obj.object_id} is inside unknown {obj.parent}")
            for controlled in obj.controlled_objects:
                if controlled not in by_id:
                    raise ValueError(f"scene {self.name}: {obj.object_id} controls unknown {controlled}")
        _check_no_containment_cycle(self.name, by_id)
        object.__setattr__(self, "_by_id", by_id)

    def get(self, object_id: str) -> SceneObject:
        try:
            return self._by_id[object_id]
        except KeyError:
            raise UnknownObjectError(f"scene {self.name} has no object {object_id!r}") from None

    def has(self, object_id: str) -> bool:
        return object_id in self._by_id

    def of_type(self, object_type: str) -> tuple[SceneObject, ...]:
        """Instances of a type, case-insensitive, in scene order."""
        wanted = object_type.lower()
        return tuple(o for o in self.objects if o.object_type.lower() == wanted)

    @property
    def types(self) -> tuple[str, ...]:
        """The object types present, sorted."""
        return tuple(sorted({o.object_type for o in self.objects}))

    def contents(self, receptacle_id: str) -> tuple[SceneObject, ...]:
        """Objects whose direct receptacle is ``receptacle_id``."""
        return tuple(o for o in self.objects if o.parent == receptacle_id)


def _check_no_containment_cycle(scene_name: str, by_id: dict[str, SceneObject]) -> None:
    """Every parent chain ends at a root (O(n): each object is walked once)."""
    settled: set[str] = set()
    for start in by_id:
        path: list[str] = []
        on_path: set[str] = set()
        current: str | None = start
        while current is not None and current not in settled:
            if current in on_path:
                raise ValueError(f"scene {scene_name}: containment cycle through {current}")
            path.append(current)
            on_path.add(current)
            current = by_id[current].parent
        settled.update(path)
