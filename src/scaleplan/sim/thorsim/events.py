"""Events with AI2-THOR's metadata, built lazily.

Taking an event costs a list copy: each object's record (a dict with AI2-THOR's
field names) is cached and rebuilt only after the object changed. The
agent-dependent fields (``distance``, ``visible``, ``isInteractable``) and the
final ``metadata`` dict are computed the first time ``event.metadata`` is read,
from the snapshot taken at the step, so old events keep showing their own step.
"""

from __future__ import annotations

from typing import Any

from scaleplan.sim.thorsim.containment import carrier, enclosed
from scaleplan.sim.thorsim.navigation import REACH, distance_xz
from scaleplan.sim.thorsim.state import AgentState, Thing, Vec, World

# (record, hidden, enclosed, carrier agent, position)
Entry = tuple[dict[str, Any], bool, bool, int | None, Vec]


def _xyz(v: Vec) -> dict[str, float]:
    return {"x": v[0], "y": v[1], "z": v[2]}


def object_record(world: World, t: Thing) -> Entry:
    """The agent-independent part of one object's metadata, and what visibility needs."""
    c = t.caps
    burner = t.object_type == "StoveBurner"
    knob_target = world.knob_to_burner.get(t.object_id)
    record: dict[str, Any] = {
        "objectId": t.object_id,
        "objectType": t.object_type,
        "name": t.name,
        "position": _xyz(t.position),
        "rotation": {"x": 0.0, "y": t.rotation_y, "z": 0.0},
        "receptacle": c.receptacle,
        "receptacleObjectIds": list(t.children) if c.receptacle else None,
        "parentReceptacles": [t.parent] if t.parent is not None else None,
        "pickupable": c.pickupable,
        "isPickedUp": t.held_by is not None,
        "moveable": c.moveable,
        "openable": c.openable,
        "isOpen": t.is_open,
        "openness": t.openness,
        "toggleable": c.toggleable and not burner,
        "isToggled": t.is_toggled and not burner,
        "controlledObjects": [knob_target] if knob_target else None,
        "sliceable": c.sliceable,
        "isSliced": t.is_sliced,
        "cookable": c.cookable,
        "isCooked": t.is_cooked,
        "breakable": c.breakable,
        "isBroken": t.is_broken,
        "dirtyable": c.dirtyable,
        "isDirty": t.is_dirty,
        "canFillWithLiquid": c.can_fill,
        "isFilledWithLiquid": t.is_filled,
        "fillLiquid": t.fill_liquid,
        "canBeUsedUp": c.can_be_used_up,
        "isUsedUp": t.is_used_up,
        "temperature": t.temperature,
        "isHeatSource": c.heat_source,
        "isColdSource": c.cold_source,
        "mass": t.mass,
        "isMoving": False,
    }
    return record, t.hidden, enclosed(world, t), carrier(world, t), t.position


def agent_record(agent: AgentState) -> dict[str, Any]:
    return {
        "position": _xyz(agent.position),
        "rotation": {"x": 0.0, "y": agent.rotation_y, "z": 0.0},
        "cameraHorizon": agent.horizon,
        "isStanding": agent.standing,
        "inHighFrictionArea": False,
    }


class ViewCache:
    """One agent's built object records, reused while neither the record nor the agent's position changed.

    Records handed out are shared between events of that agent: treat ``metadata`` as read-only.
    """

    __slots__ = ("_built", "_last")

    def __init__(self) -> None:
        self._built: dict[str, tuple[Entry, Vec, dict[str, Any]]] = {}
        self._last: tuple[list[Entry], Vec, list[dict[str, Any]]] | None = None

    def objects(self, entries: list[Entry], agent_id: int, here: Vec) -> list[dict[str, Any]]:
        last = self._last
        if last is not None and last[0] is entries and last[1] == here:
            return list(last[2])
        built = self._built
        objects: list[dict[str, Any]] = []
        append = objects.append
        for entry in entries:  # the hot loop of a cluttered scene: one pass per agent move, kept lean
            record, hidden, is_enclosed, holder, pos = entry
            oid = record["objectId"]
            hit = built.get(oid)
            if hit is not None and hit[0] is entry and hit[1] == here:
                append(hit[2])
                continue
            held_here = holder == agent_id
            dist = 0.0 if held_here else round(distance_xz(here, pos), 4)
            visible = not hidden and (held_here or (not is_enclosed and dist <= REACH))
            o = {**record, "distance": dist, "visible": visible, "isInteractable": visible}
            built[oid] = (entry, here, o)
            append(o)
        self._last = (entries, here, objects)
        return list(objects)


class ThorEvent:
    """One agent's view of the world after a step (``ai2thor.server.Event``'s shape).

    ``events`` lists one event per agent (``[self]`` for a single agent).
    """

    __slots__ = (
        "_agent", "_agent_id", "_cache", "_entries", "_events", "_held_type", "_metadata", "_others", "_scene",
    )  # fmt: skip

    def __init__(
        self,
        scene: str,
        agent_id: int,
        agent: AgentState,
        held_type: str | None,
        entries: list[Entry],
        cache: ViewCache | None = None,
    ) -> None:
        self._scene = scene
        self._agent_id = agent_id
        self._agent = agent
        self._held_type = held_type
        self._entries = entries
        self._cache = cache if cache is not None else ViewCache()
        self._metadata: dict[str, Any] | None = None
        self._events: list[ThorEvent] | None = None
        # the other agents' (view, held type, cache), to build their events on first use of ``events``
        self._others: list[tuple[AgentState, str | None, ViewCache]] | None = None

    @property
    def events(self) -> list[ThorEvent]:
        if self._events is None:
            others = self._others
            if others is None:
                self._events = [self]
            else:
                self._events = [
                    self if i == self._agent_id else ThorEvent(self._scene, i, view, held, self._entries, cache)
                    for i, (view, held, cache) in enumerate(others)
                ]
                for e in self._events:
                    e._events = self._events
        return self._events

    @property
    def metadata(self) -> dict[str, Any]:
        if self._metadata is None:
            self._metadata = self._build()
        return self._metadata

    def _build(self) -> dict[str, Any]:
        a = self._agent
        objects = self._cache.objects(self._entries, self._agent_id, a.position)
        inventory = [] if a.held is None else [{"objectId": a.held, "objectType": self._held_type}]
        return {
            "sceneName": self._scene,
            "agentId": self._agent_id,
            "lastAction": a.last_action,
            "lastActionSuccess": a.last_success,
            "errorMessage": a.last_error,
            "actionReturn": a.last_return,
            "inventoryObjects": inventory,
            "agent": agent_record(a),
            "objects": objects,
        }

    def get_object(self, object_id: str) -> dict[str, Any] | None:
        """The metadata record of one object, or None (as ``ai2thor.server.Event.get_object``)."""
        for o in self.metadata["objects"]:
            if o["objectId"] == object_id:
                return o
        return None

    def objects_by_type(self, object_type: str) -> list[dict[str, Any]]:
        return [o for o in self.metadata["objects"] if o["objectType"] == object_type]

    def __repr__(self) -> str:
        a = self._agent
        return f"<ThorEvent agent={self._agent_id} action={a.last_action} success={a.last_success}>"
