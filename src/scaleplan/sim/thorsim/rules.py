"""What an object can do: its instance flags, else its type's knowledge.

AI2-THOR's capability flags vary per instance (a plastic Mug is not breakable), so a
scene object's own ``flags`` win when it has any; objects without flags (hand-built
scenes) take the flags of their type from :mod:`scaleplan.world.knowledge`.
Placement rules (PlacementRestrictions, object-specific receptacles, must-be-open)
always come from the knowledge module.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

from scaleplan.errors import UnknownObjectError
from scaleplan.world import knowledge
from scaleplan.world.scene import SceneObject

#: The flag names of ``SceneObject.flags`` (AI2-THOR's words), in metadata order.
FLAG_NAMES: tuple[str, ...] = (
    "pickupable", "receptacle", "openable", "toggleable", "sliceable", "cookable", "breakable",
    "dirtyable", "canFillWithLiquid", "canBeUsedUp", "moveable", "isHeatSource", "isColdSource",
)  # fmt: skip

#: How many pieces SliceObject makes (not confirmed against AI2-THOR 5.0's prefabs).
SLICE_PIECES: dict[str, int] = {"Apple": 8, "Bread": 10, "Lettuce": 7, "Potato": 8, "Tomato": 7, "Egg": 1}
DEFAULT_PIECES = 4

#: Where heat sources cook, and what (the Microwave cannot toast bread; the Toaster only toasts it).
COOKABLE_TYPES = frozenset({"Potato", "PotatoSliced", "BreadSliced", "EggCracked"})
MICROWAVE_CANNOT_COOK = frozenset({"BreadSliced"})
TOASTER_COOKS = frozenset({"BreadSliced"})
#: Broken devices turn off for good.
BREAK_TURNS_OFF = frozenset({"CellPhone", "Laptop", "Television"})
#: Containers the CoffeeMachine fills.
COFFEE_CUPS = frozenset({"Mug"})
#: Basins a Faucet can run into, and their shells (Sink = SinkBasin for contents).
BASIN_TYPES = frozenset({"SinkBasin", "BathtubBasin"})
LIQUIDS = frozenset({"coffee", "water", "wine"})
#: Receptacles that take one object at a time (one table, shared with the PDDL problem builder).
SINGLE_SLOT = knowledge.SINGLE_SLOT


@lru_cache(maxsize=512)
def type_flags(object_type: str) -> frozenset[str]:
    """The capability flags of a type from the knowledge module (empty for unknown types)."""
    try:
        t = knowledge.object_type(object_type)
    except UnknownObjectError:
        return frozenset()
    values = {
        "pickupable": t.pickupable, "receptacle": t.receptacle, "openable": t.openable,
        "toggleable": t.toggleable, "sliceable": t.sliceable, "cookable": t.cookable,
        "breakable": t.breakable, "dirtyable": t.dirtyable, "canFillWithLiquid": t.can_fill_with_liquid,
        "canBeUsedUp": t.can_be_used_up, "moveable": t.moveable, "isHeatSource": t.heat_source,
        "isColdSource": t.cold_source,
    }  # fmt: skip
    return frozenset(name for name, on in values.items() if on)


def object_flags(obj: SceneObject) -> frozenset[str]:
    """Instance flags when given, else the type's; ``openable=True`` on the object always counts."""
    flags = obj.flags if obj.flags else type_flags(obj.object_type)
    if obj.openable and "openable" not in flags:
        flags = flags | {"openable"}
    return flags


@lru_cache(maxsize=512)
def derived_type(object_type: str, how: str) -> str:
    """The type of the pieces SliceObject (``how="sliced"``) or BreakObject (``"broken"``) makes."""
    try:
        t = knowledge.object_type(object_type)
    except UnknownObjectError:
        return f"{object_type}Sliced" if how == "sliced" else ""
    if how == "sliced":
        return t.sliced_type or f"{object_type}Sliced"
    return t.broken_type or ""


@lru_cache(maxsize=4096)
def can_place(held: str, receptacle: str, force: bool) -> bool:
    """PlacementRestrictions (without force) and object-specific receptacles (always)."""
    return knowledge.can_place(held, receptacle, force=force)


def must_be_open(receptacle_type: str) -> bool:
    return receptacle_type in knowledge.MUST_BE_OPEN


@dataclass(frozen=True)
class Capabilities:
    """The capability booleans of one instance, looked up once at reset."""

    pickupable: bool
    receptacle: bool
    openable: bool
    toggleable: bool
    sliceable: bool
    cookable: bool
    breakable: bool
    dirtyable: bool
    can_fill: bool
    can_be_used_up: bool
    moveable: bool
    heat_source: bool
    cold_source: bool

    @classmethod
    def of(cls, obj: SceneObject) -> Capabilities:
        f = object_flags(obj)
        return cls(
            "pickupable" in f, "receptacle" in f, "openable" in f, "toggleable" in f, "sliceable" in f,
            "cookable" in f or obj.object_type in COOKABLE_TYPES, "breakable" in f, "dirtyable" in f,
            "canFillWithLiquid" in f, "canBeUsedUp" in f, "moveable" in f, "isHeatSource" in f, "isColdSource" in f,
        )  # fmt: skip

    @classmethod
    def derived(cls, piece_type: str) -> Capabilities:
        """Capabilities of a slice/crack piece: its type's flags, else pickupable (and cookable if it cooks)."""
        f = type_flags(piece_type)
        if not f:
            f = frozenset({"pickupable"})
        return cls(
            "pickupable" in f, "receptacle" in f, False, False, False,
            "cookable" in f or piece_type in COOKABLE_TYPES, "breakable" in f, "dirtyable" in f,
            "canFillWithLiquid" in f, False, "moveable" in f, False, False,
        )  # fmt: skip
