"""What each AI2-THOR object type can do, and where it may be put.

The facts live in ``object_types.txt`` next to this module (the project's own table,
checked against the reference data by ``tests/test_world_knowledge.py``); it is read
once, on first use.

>>> apple = object_type("apple")
>>> apple.name, apple.pickupable, apple.sliced_type
('Apple', True, 'AppleSliced')
>>> base_type("AppleSliced"), canonical_type("FRIDGE"), canonical_type("Spaceship")
('Apple', 'Fridge', None)
>>> can_place("Apple", "Fridge", force=False), can_place("Apple", "Bed", force=False)
(True, False)
>>> can_place("Apple", "Bed", force=True), can_place("Apple", "Toaster", force=True)
(True, False)
"""

from __future__ import annotations

import difflib
from collections.abc import Mapping
from dataclasses import dataclass, replace
from functools import cache
from importlib import resources
from types import MappingProxyType

from scaleplan.errors import UnknownObjectError

ROOMS: tuple[str, ...] = ("kitchen", "living_room", "bedroom", "bathroom")

#: Receptacles that receive objects only while open (checked even with forceAction).
MUST_BE_OPEN: frozenset[str] = frozenset({"Drawer", "Cabinet", "Fridge", "Microwave", "Box", "LaundryHamper"})

#: Receptacles that take one object at a time (a second PutObject: "No valid positions to place object found").
SINGLE_SLOT: frozenset[str] = frozenset(
    {"CoffeeMachine", "Toaster", "StoveBurner", "ToiletPaperHanger", "TowelHolder", "HandTowelHolder"}
)

#: Receptacle type -> the only held types it accepts (checked even with forceAction).
SPECIFIC_RECEPTACLES: Mapping[str, frozenset[str]] = MappingProxyType(
    {
        "CoffeeMachine": frozenset({"Mug"}),
        "Toaster": frozenset({"BreadSliced"}),
        "StoveBurner": frozenset({"Pot", "Pan", "Kettle"}),
        "ToiletPaperHanger": frozenset({"ToiletPaper"}),
        "TowelHolder": frozenset({"Towel"}),
        "HandTowelHolder": frozenset({"HandTowel"}),
    }
)

#: Flag letter in object_types.txt -> (ObjectType field, AI2-THOR metadata name).
FLAG_LETTERS: Mapping[str, tuple[str, str]] = MappingProxyType(
    {
        "P": ("pickupable", "pickupable"),
        "R": ("receptacle", "receptacle"),
        "O": ("openable", "openable"),
        "T": ("toggleable", "toggleable"),
        "S": ("sliceable", "sliceable"),
        "C": ("cookable", "cookable"),
        "B": ("breakable", "breakable"),
        "D": ("dirtyable", "dirtyable"),
        "F": ("can_fill_with_liquid", "canFillWithLiquid"),
        "U": ("can_be_used_up", "canBeUsedUp"),
        "M": ("moveable", "moveable"),
        "H": ("heat_source", "isHeatSource"),
        "K": ("cold_source", "isColdSource"),
    }
)


@dataclass(frozen=True)
class ObjectType:
    """One object type's capabilities and placement rules.

    ``receptacles`` lists where PutObject without forceAction accepts it; when
    ``placement_restricted`` is False (no PlacementRestrictions entry) any receptacle does.
    """

    name: str
    pickupable: bool = False
    receptacle: bool = False
    openable: bool = False
    toggleable: bool = False
    sliceable: bool = False
    cookable: bool = False
    breakable: bool = False
    dirtyable: bool = False
    can_fill_with_liquid: bool = False
    can_be_used_up: bool = False
    moveable: bool = False
    heat_source: bool = False
    cold_source: bool = False
    sliced_type: str | None = None
    broken_type: str | None = None
    base_type: str | None = None
    mass_range: tuple[float, float] | None = None
    rooms: frozenset[str] = frozenset()
    receptacles: frozenset[str] = frozenset()
    placement_restricted: bool = False
    salient_materials: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not self.name:
            raise ValueError("an object type needs a name")
        unknown = self.rooms - set(ROOMS)
        if unknown:
            raise ValueError(f"{self.name}: unknown room kinds {sorted(unknown)}")
        if self.mass_range is not None and not 0 <= self.mass_range[0] <= self.mass_range[1]:
            raise ValueError(f"{self.name}: bad mass range {self.mass_range}")
        if self.receptacles and not self.placement_restricted:
            raise ValueError(f"{self.name}: receptacles given but placement not restricted")

    @property
    def flags(self) -> frozenset[str]:
        """The capability flags in AI2-THOR's metadata words ("pickupable", "canFillWithLiquid", ...)."""
        return frozenset(word for field_name, word in FLAG_LETTERS.values() if getattr(self, field_name))

    @property
    def is_food(self) -> bool:
        """A coarse category hint: its salient material is Food (Apple, Bread, EggCracked, ...)."""
        return "Food" in self.salient_materials

    @property
    def derived(self) -> bool:
        """A piece made by slicing or breaking another type (never present at scene start)."""
        return self.base_type is not None


def _parse_line(line: str, lineno: int) -> ObjectType:
    fields = line.split()
    if len(fields) < 2:
        raise ValueError(f"object_types.txt:{lineno}: expected 'Name FLAGS key=value...'")
    name, letters, *pairs = fields
    kwargs: dict[str, object] = {}
    for letter in letters.strip("-"):
        kwargs[FLAG_LETTERS[letter][0]] = True
    for pair in pairs:
        key, _, value = pair.partition("=")
        if key == "rooms":
            kwargs["rooms"] = frozenset(value.split(","))
        elif key == "mass":
            lo, _, hi = value.partition("-")
            kwargs["mass_range"] = (float(lo), float(hi or lo))
        elif key == "sliced":
            kwargs["sliced_type"] = value
        elif key == "broken":
            kwargs["broken_type"] = value
        elif key == "from":
            kwargs["base_type"] = value
        elif key == "made":
            kwargs["salient_materials"] = tuple(value.split(","))
        else:
            raise ValueError(f"object_types.txt:{lineno}: unknown key {key!r}")
    return ObjectType(name, **kwargs)  # type: ignore[arg-type]


@cache
def _table() -> Mapping[str, ObjectType]:
    text = resources.files("scaleplan.world").joinpath("object_types.txt").read_text(encoding="utf-8")
    parsed: dict[str, ObjectType] = {}
    placement: dict[str, frozenset[str]] = {}
    section = ""
    for lineno, raw in enumerate(text.splitlines(), 1):
        line = raw.split("#", 1)[0].strip()
        if not line:
            continue
        if line.startswith("["):
            section = line
        elif section == "[types]":
            obj = _parse_line(line, lineno)
            parsed[obj.name] = obj
        elif section == "[placement]":
            held, _, targets = line.partition(":")
            placement[held.strip()] = frozenset(targets.split())
    table: dict[str, ObjectType] = {}
    for name, obj in sorted(parsed.items()):
        if name in placement:
            obj = replace(obj, receptacles=placement[name], placement_restricted=True)
        table[name] = obj
    return MappingProxyType(table)


@cache
def _by_lower() -> Mapping[str, str]:
    return MappingProxyType({name.lower(): name for name in _table()})


def object_types() -> tuple[ObjectType, ...]:
    """Every known type, sorted by name."""
    return tuple(_table().values())


def canonical_type(name: str) -> str | None:
    """The type's proper spelling ("apple" -> "Apple"), or None when it is not a known type."""
    return _by_lower().get(name.strip().lower())


def object_type(name: str) -> ObjectType:
    """A type by name, case-insensitive; UnknownObjectError suggests close matches."""
    canonical = canonical_type(name)
    if canonical is None:
        close = difflib.get_close_matches(name.strip().lower(), list(_by_lower()), n=3, cutoff=0.6)
        hint = f"; did you mean {', '.join(_by_lower()[c] for c in close)}?" if close else ""
        raise UnknownObjectError(f"unknown object type {name!r}{hint}")
    return _table()[canonical]


def base_type(name: str) -> str:
    """The type a piece is made from ("BreadSliced" -> "Bread"); a non-derived or unknown type is its own base."""
    canonical = canonical_type(name)
    if canonical is None:
        return name
    return _table()[canonical].base_type or canonical


@cache
def _receptacle_names() -> frozenset[str]:
    named = {r for t in _table().values() for r in t.receptacles}
    return frozenset(named | {t.name for t in _table().values() if t.receptacle} | set(SPECIFIC_RECEPTACLES))


@cache
def _receptacles_by_lower() -> Mapping[str, str]:
    return MappingProxyType({name.lower(): name for name in _receptacle_names()})


def is_receptacle_type(name: str) -> bool:
    """Whether objects can be put on/in this type (a receptacle type, or named in a placement rule).

    A few names occur only in AI2-THOR's placement rules (``Cart``), not as iTHOR types.
    """
    return name.strip().lower() in _receptacles_by_lower()


def can_place(held: str, receptacle: str, *, force: bool) -> bool:
    """Whether PutObject may put a ``held`` type on/in a ``receptacle`` type.

    ``force=True`` (AI2-THOR's forceAction) applies only the object-specific receptacles
    (a Toaster takes only BreadSliced); ``force=False`` also applies PlacementRestrictions.
    Whether the receptacle must be open is a state condition (:data:`MUST_BE_OPEN`), not checked here.
    Unknown types are refused.
    """
    held_name = canonical_type(held)
    target = _receptacles_by_lower().get(receptacle.strip().lower())
    if held_name is None or target is None:
        return False
    held_type = _table()[held_name]
    if not held_type.pickupable or held_name == target:
        return False
    if target in SPECIFIC_RECEPTACLES:
        return held_name in SPECIFIC_RECEPTACLES[target]
    if force or not held_type.placement_restricted:
        return True
    return target in held_type.receptacles


def types_for_room(room: str) -> tuple[ObjectType, ...]:
    """Types that appear in a room kind, sorted by name."""
    return tuple(t for t in _table().values() if room in t.rooms)
