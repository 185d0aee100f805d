"""Whole-area requests: "clear the desk", "clear everything off the counter", "I want the table bare".

The goal is the surface EMPTY; the terminal actions move each pickupable object on it (in the
scene) somewhere sensible: the place the instruction names, else the first receptacle of the
object's usual homes (``reasoner/data/homes.yaml``) that the scene has and that may hold it, else
a general fallback list. Without a scene (a plain type list) the objects on it are unknown and the
actions are left to the planner.

>>> from scaleplan.world.library import load_scene
>>> kitchen = load_scene("kitchen")
>>> moves, homeless = relocations("CounterTop", kitchen, None)
>>> all(a.skill == "PutObject" and a.args[1] != "CounterTop" for a in moves), len(moves) > 0
(True, True)
"""

from __future__ import annotations

from functools import cache
from importlib import resources

import yaml

from scaleplan.task import TerminalAction
from scaleplan.world import knowledge
from scaleplan.world.scene import Scene


@cache
def usual_homes() -> tuple[dict[str, tuple[str, ...]], tuple[str, ...]]:
    """Where each kind of thing belongs (`data/homes.yaml`), and the fallback receptacles, loaded once."""
    raw = yaml.safe_load(resources.files("scaleplan.reasoner").joinpath("data/homes.yaml").read_text("utf-8"))
    homes = {str(k): tuple(str(v) for v in vs) for k, vs in raw["homes"].items()}
    for name in [*homes, *(r for rs in homes.values() for r in rs), *raw["fallback"]]:
        if knowledge.canonical_type(name) is None:
            raise ValueError(f"homes.yaml names {name!r}, which is no AI2-THOR object type")
    return homes, tuple(str(v) for v in raw["fallback"])


def objects_on(surface: str, scene: Scene) -> list[str]:
    """Types of the pickupable objects directly on/in any instance of ``surface``, in scene order."""
    ids = {o.object_id for o in scene.objects if o.object_type == surface}
    out = []
    for obj in scene.objects:
        if obj.parent in ids and knowledge.canonical_type(obj.object_type) is not None \
                and knowledge.object_type(obj.object_type).pickupable:
            out.append(obj.object_type)
    return out


def home_for(item: str, surface: str, present: frozenset[str]) -> str | None:
    """Where ``item`` usually goes, other than ``surface``, among the scene's receptacle types: its usual
    homes first, then the fallback list, allowed without forceAction first, then with it."""
    homes, fallback = usual_homes()
    for force in (False, True):
        for place in (*homes.get(item, ()), *fallback):
            if place != surface and place in present and knowledge.can_place(item, place, force=force):
                return place
    return None


def relocations(surface: str, scene: Scene, destination: str | None) -> tuple[tuple[TerminalAction, ...], list[str]]:
    """PutObject actions that leave ``surface`` empty (to ``destination`` when the instruction names one),
    and the things that have nowhere to go."""
    present = frozenset(o.object_type for o in scene.objects)
    actions, homeless = [], []
    for item in objects_on(surface, scene):
        place = destination if destination is not None and knowledge.can_place(item, destination, force=True) \
            else home_for(item, surface, present)
        if place is None:
            homeless.append(item)
        else:
            actions.append(TerminalAction("PutObject", (item, place)))
    return tuple(actions), homeless
