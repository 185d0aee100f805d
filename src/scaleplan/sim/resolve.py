"""Which concrete object a plan means: type names -> AI2-THOR objectIds.

A plan step names objects by id (``"Apple|-00.47|+01.15|+00.48"``) or by type
(``"Apple"``, case-insensitive). The rule, in order:

1. an id present in the current metadata is used as it is;
2. for the first argument of PutObject, ThrowObject, CleanObject and DropHandObject,
   the object the robot holds is used when it has that type, is a piece of it
   (``TomatoSliced`` for ``Tomato``) or is that id;
3. a type resolves to the instance the plan already touched (the last one any robot's
   step resolved to, for that type), if it is still a candidate;
4. otherwise to the nearest candidate to the robot (straight-line distance from the
   robot's position to the object's; ties by objectId). Candidates are the objects of
   that type not held by another robot ("reachable"); for PickupObject also not held
   by anyone.

Receptacle arguments of PutObject (and the basin of CleanObject) read ``Sink`` as
``SinkBasin`` and ``Bathtub`` as ``BathtubBasin``, where AI2-THOR puts things.

Sliced pieces: PickupObject of ``"TomatoSliced"``, or of a Tomato that is already
sliced (its id or its type; likewise a broken Egg's ``EggCracked``), picks a ``<tomatoId>|TomatoSliced_k`` piece that no
PickupObject of this episode used yet (lowest ``k`` first; the nearest piece when
several originals were sliced).
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cache

from scaleplan.world.knowledge import base_type, canonical_type, object_type

ObjectMeta = Mapping[str, object]

RECEPTACLE_ALIASES: Mapping[str, str] = {"sink": "SinkBasin", "bathtub": "BathtubBasin"}


class ResolutionError(Exception):
    """No object fits a step argument; the message is recorded as the skill's error."""


@cache
def type_key(name: str) -> str:
    """Lower-case canonical type: ``" tomato "`` -> ``"tomato"``."""
    stripped = name.strip()
    return (canonical_type(stripped) or stripped).lower()


@cache
def base_key(name: str) -> str:
    """Lower-case base type: ``"TomatoSliced"`` -> ``"tomato"``."""
    stripped = name.strip()
    return base_type(canonical_type(stripped) or stripped).lower()


def position(meta: object) -> tuple[float, float, float] | None:
    """``{"x":..,"y":..,"z":..}`` -> a tuple, or None when absent or malformed."""
    if not isinstance(meta, Mapping):
        return None
    try:
        return (float(meta["x"]), float(meta["y"]), float(meta["z"]))
    except (KeyError, TypeError, ValueError):
        return None


def distance(a: tuple[float, float, float] | None, b: tuple[float, float, float] | None) -> float:
    """Straight-line distance; unknown positions sort last."""
    if a is None or b is None:
        return math.inf
    return math.dist(a, b)


def in_pieces(meta: ObjectMeta) -> bool:
    """Whether an object was cut or cracked into pieces: sliced, or broken where breaking makes pieces (an Egg
    gives EggCracked; a broken Mug stays a Mug).

    >>> in_pieces({"objectType": "Egg", "isBroken": True}), in_pieces({"objectType": "Mug", "isBroken": True})
    (True, False)
    """
    if meta.get("isSliced") is True:
        return True
    kind = canonical_type(str(meta.get("objectType", "")))
    return meta.get("isBroken") is True and kind is not None and object_type(kind).broken_type is not None


_PIECE_INDEX = re.compile(r"_(\d+)$")


def _piece_order(object_id: str) -> tuple[int, str]:
    match = _PIECE_INDEX.search(object_id)
    return (int(match.group(1)) if match else 1 << 30, object_id)


@dataclass
class ObjectResolver:
    """Resolves step arguments to objectIds over one episode (remembers touched objects and used pieces)."""

    touched: dict[str, str] = field(default_factory=dict)
    used_pieces: set[str] = field(default_factory=set)

    def remember(self, meta: ObjectMeta) -> None:
        """Record that the plan touched this object (its type now resolves to it)."""
        self.touched[type_key(str(meta.get("objectType", "")))] = str(meta["objectId"])

    def resolve(
        self,
        name: str,
        objects: Sequence[ObjectMeta],
        robot_position: tuple[float, float, float] | None,
        *,
        pickup: bool = False,
        receptacle: bool = False,
        held_elsewhere: frozenset[str] = frozenset(),
    ) -> ObjectMeta:
        """The object ``name`` means for a robot at ``robot_position`` (see the module rule)."""
        by_id = {str(o.get("objectId")): o for o in objects}
        wanted = name.strip()
        if not wanted:
            raise ResolutionError("empty object name")
        if wanted in by_id:
            meta = by_id[wanted]
            if pickup and in_pieces(meta):
                return self._piece_of([meta], objects, robot_position, held_elsewhere)
            return meta
        key = type_key(wanted)
        if receptacle and key in RECEPTACLE_ALIASES:
            key = RECEPTACLE_ALIASES[key].lower()
        candidates = [
            o
            for o in objects
            if type_key(str(o.get("objectType", ""))) == key
            and str(o.get("objectId")) not in held_elsewhere
            and not (pickup and o.get("isPickedUp") is True)
        ]
        if pickup:
            pieces = [o for o in candidates if str(o.get("objectId")) not in self.used_pieces]
            if candidates and base_key(wanted) != type_key(wanted):  # a piece type such as TomatoSliced
                candidates = pieces
            elif candidates and all(in_pieces(o) for o in candidates):
                return self._piece_of(candidates, objects, robot_position, held_elsewhere)
        if not candidates:
            if "|" in wanted:
                raise ResolutionError(f"no object {wanted!r} in the scene")
            raise ResolutionError(f"no {'free ' if pickup else ''}object of type {wanted!r} in the scene")
        remembered = self.touched.get(key)
        chosen = next((o for o in candidates if o.get("objectId") == remembered), None)
        if chosen is None:
            chosen = min(
                candidates, key=lambda o: (distance(robot_position, position(o.get("position"))), o["objectId"])
            )
        if pickup and in_pieces(chosen):
            return self._piece_of([chosen], objects, robot_position, held_elsewhere)
        return chosen

    def _piece_of(
        self,
        originals: Sequence[ObjectMeta],
        objects: Sequence[ObjectMeta],
        robot_position: tuple[float, float, float] | None,
        held_elsewhere: frozenset[str],
    ) -> ObjectMeta:
        ranked = sorted(originals, key=lambda o: (distance(robot_position, position(o.get("position"))), o["objectId"]))
        for original in ranked:
            prefix = f"{original['objectId']}|"
            pieces = sorted(
                (
                    o
                    for o in objects
                    if str(o.get("objectId")).startswith(prefix)
                    and str(o.get("objectId")) not in self.used_pieces
                    and str(o.get("objectId")) not in held_elsewhere
                    and o.get("isPickedUp") is not True
                ),
                key=lambda o: _piece_order(str(o["objectId"])),
            )
            if pieces:
                return pieces[0]
        names = ", ".join(str(o["objectId"]) for o in ranked)
        raise ResolutionError(f"{names} is sliced and every piece of it is already used")
