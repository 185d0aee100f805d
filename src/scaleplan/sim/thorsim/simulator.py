"""ThorSim: an in-memory emulator of AI2-THOR 5.0's object interactions.

Shaped like ``ai2thor.controller.Controller``::

    >>> from scaleplan.world.scene import Scene, SceneObject
    >>> scene = Scene("demo", "kitchen", (
    ...     SceneObject("CounterTop|1", "CounterTop", flags=frozenset({"receptacle"})),
    ...     SceneObject("Apple|1", "Apple", parent="CounterTop|1", flags=frozenset({"pickupable"}))))
    >>> sim = ThorSim(agent_count=2)
    >>> _ = sim.reset(scene)
    >>> e = sim.step(action="PickupObject", objectId="Apple|1", agentId=1, forceAction=True)
    >>> e.metadata["lastActionSuccess"], e.events[1].metadata["inventoryObjects"][0]["objectId"]
    (True, 'Apple|1')
    >>> sim.step(dict(action="PickupObject", objectId="Apple|1", forceAction=True)).metadata["errorMessage"]
    'Apple|1 is being held by another agent'

See docs/thorsim.md for what is emulated and how it differs from AI2-THOR.
"""

from __future__ import annotations

import random
from collections.abc import Mapping
from typing import Any

from scaleplan.errors import SimulatorError
from scaleplan.sim.thorsim import effects, manipulation, messages, movement, switching, transformation
from scaleplan.sim.thorsim.containment import attach, carrier, detach, subtree, within
from scaleplan.sim.thorsim.context import ActionFailed, Context, Handler
from scaleplan.sim.thorsim.devices import link_faucets, link_knobs
from scaleplan.sim.thorsim.events import Entry, ThorEvent, ViewCache, object_record
from scaleplan.sim.thorsim.navigation import interaction_pose, move_agent, start_poses, where
from scaleplan.sim.thorsim.state import AgentState, Thing, World
from scaleplan.world.scene import Scene

MAX_AGENTS = 6

#: Every primitive action ThorSim understands, by AI2-THOR name.
ACTIONS: dict[str, Handler] = {
    **manipulation.HANDLERS,
    **switching.HANDLERS,
    **transformation.HANDLERS,
    **movement.HANDLERS,
}


class ThorSim:
    """An AI2-THOR-compatible simulator in memory (no Unity, no I/O in the constructor).

    ``knob_links`` optionally fixes which StoveBurner each StoveKnob switches
    (``{knob_id: burner_id}``); otherwise knobs are paired with burners by distance.
    """

    def __init__(self, agent_count: int = 1, seed: int = 0, *, knob_links: Mapping[str, str] | None = None) -> None:
        if not 1 <= agent_count <= MAX_AGENTS:
            raise SimulatorError(f"agent_count must be 1..{MAX_AGENTS} (as AI2-THOR), not {agent_count}")
        self.agent_count = agent_count
        self.seed = seed
        self.knob_links = dict(knob_links or {})
        self._world: World | None = None
        self._entries: dict[str, Entry] = {}
        self._snapshot: list[Entry] = []
        self._views: list[tuple[AgentState, str | None]] = []
        self._caches: list[ViewCache] = []
        self._last: ThorEvent | None = None
        self._rng = random.Random(seed)

    # --- episode ---------------------------------------------------------------
    def reset(self, scene: Scene | str, *, knob_links: Mapping[str, str] | None = None) -> ThorEvent:
        """Start an episode on a scene (a Scene, or a name for ``world.library.load_scene``)."""
        if isinstance(scene, str):
            from scaleplan.world.library import load_scene

            scene = load_scene(scene)
        things = {o.object_id: Thing.from_scene(o) for o in scene.objects}
        for o in scene.objects:
            if o.parent is not None:
                things[o.parent].children[o.object_id] = None
                things[o.object_id].parent = o.parent
        world = World(
            scene_name=scene.name,
            things=things,
            agents=start_poses(scene.agent_start, things, self.agent_count),
        )
        floors = [t.object_id for t in things.values() if t.object_type == "Floor"]
        world.floor = floors[0] if floors else None
        links = {
            o.object_id: o.controlled_objects[0]
            for o in scene.objects
            if o.object_type == "StoveKnob" and o.controlled_objects
        }
        links.update(knob_links if knob_links is not None else self.knob_links)
        world.knob_to_burner = link_knobs(things, links)
        world.faucet_to_basins = link_faucets(things)
        effects.settle_at_reset(world)
        world.cleaned.clear()
        self._world = world
        self._rng = random.Random(self.seed)
        self._entries = {oid: object_record(world, t) for oid, t in things.items()}
        self._snapshot = []
        world.changed.clear()
        for a in world.agents:
            a.last_action = "Initialize"
        self._views = [(a.snapshot(), None) for a in world.agents]
        self._caches = [ViewCache() for _ in world.agents]
        self._last = self._event(0)
        return self._last

    def close(self) -> None:
        """Nothing to release (kept for the Controller's shape)."""
        self._world = None

    @property
    def world(self) -> World:
        if self._world is None:
            raise SimulatorError("ThorSim has no scene: call reset(scene) first")
        return self._world

    @property
    def last_event(self) -> ThorEvent:
        if self._last is None:
            raise SimulatorError("ThorSim has no scene: call reset(scene) first")
        return self._last

    # --- stepping ----------------------------------------------------------------
    def step(self, action: str | Mapping[str, Any] | None = None, **kwargs: Any) -> ThorEvent:
        """Run one primitive action, ai2thor-style: ``step(action="PickupObject", objectId=..., agentId=0)``
        or ``step(dict(action=..., ...))``. Failures are recorded in the event, never raised."""
        if isinstance(action, Mapping):
            kwargs = {**action, **kwargs}
            action = kwargs.pop("action", None)
        elif action is None:
            action = kwargs.pop("action", None)
        world = self.world
        agent_id = kwargs.pop("agentId", 0)
        if isinstance(agent_id, bool) or not isinstance(agent_id, int) or not 0 <= agent_id < self.agent_count:
            raise SimulatorError(f"agentId must be 0..{self.agent_count - 1} for this ThorSim, not {agent_id!r}")
        name = action if isinstance(action, str) else repr(action)
        handler = ACTIONS.get(name)
        force = bool(kwargs.get("forceAction", False))
        ctx = Context(world, agent_id, name, kwargs, force, self._rng)
        agent = world.agents[agent_id]
        agent.last_action = name
        try:
            if handler is None:
                raise ActionFailed(messages.INVALID_ACTION.format(action=name))
            result = handler(ctx)
        except ActionFailed as failure:
            agent.last_success, agent.last_error, agent.last_return = False, str(failure), None
        else:
            agent.last_success, agent.last_error, agent.last_return = True, "", result
        self._last = self._event(agent_id)
        return self._last

    def navigate_to(self, object_id: str, agent_id: int = 0) -> ThorEvent:
        """Move an agent to an interaction pose next to an object; ``actionReturn`` is the distance (m)."""
        world = self.world
        if not 0 <= agent_id < self.agent_count:
            raise SimulatorError(f"agent_id must be 0..{self.agent_count - 1} for this ThorSim, not {agent_id!r}")
        agent = world.agents[agent_id]
        agent.last_action = "NavigateTo"
        t = world.things.get(object_id)
        if t is None or t.hidden:
            agent.last_success, agent.last_error, agent.last_return = False, messages.INVALID_ID, None
        elif carrier(world, t) == agent_id:
            agent.last_success, agent.last_error, agent.last_return = True, "", 0.0
        else:
            pose, yaw = interaction_pose(agent, where(world, t))
            travelled = move_agent(world, agent, pose, yaw)
            agent.last_success, agent.last_error, agent.last_return = True, "", round(travelled, 4)
        self._last = self._event(agent_id)
        return self._last

    # --- fault injection (scaleplan.sim.faults) -----------------------------------------
    def refuse(self, action: str, agent_id: int, message: str) -> ThorEvent:
        """Record ``action`` of an agent as failed with ``message``, changing nothing else."""
        agent = self.world.agents[agent_id]
        agent.last_action, agent.last_success, agent.last_error, agent.last_return = action, False, message, None
        self._last = self._event(agent_id)
        return self._last

    def displace(self, object_id: str, receptacle_id: str) -> bool:
        """Move an object that nobody holds into another receptacle behind the plan's back; False when it
        cannot be (unknown, hidden or held object, unknown receptacle, or the receptacle is inside it)."""
        world = self.world
        t, r = world.things.get(object_id), world.things.get(receptacle_id)
        if t is None or r is None or t.hidden or carrier(world, t) is not None or t is r:
            return False
        if within(world, r, t):
            return False
        detach(world, t)
        attach(world, t, r)
        for moved in subtree(world, t):
            moved.position = r.position
            world.changed.add(moved.object_id)
        return True

    # --- queries -----------------------------------------------------------------
    def cleaned_objects(self) -> frozenset[str]:
        """Objects washed this episode (under a running faucet, or by CleanObject)."""
        return frozenset(self.world.cleaned)

    def distance_travelled(self, agent_id: int = 0) -> float:
        """The total distance an agent moved this episode (navigation, moves, teleports)."""
        return round(self.world.agents[agent_id].travelled, 4)

    def object_state(self, object_id: str) -> dict[str, Any]:
        """One object's current metadata record (agent-independent fields), without building an event."""
        world = self.world
        t = world.things.get(object_id)
        if t is None:
            raise SimulatorError(f"no object {object_id!r} in scene {world.scene_name}")
        return dict(object_record(world, t)[0])

    # --- events ------------------------------------------------------------------
    def _event(self, acting: int) -> ThorEvent:
        # Only the acting agent and the changed objects are copied; a step that changed
        # nothing shares the previous event's object list.
        world = self.world
        entries = self._entries
        if world.changed or not self._snapshot:
            things = world.things
            for oid in world.changed:
                entries[oid] = object_record(world, things[oid])
            world.changed.clear()
            self._snapshot = list(entries.values())
        a = world.agents[acting]
        view, held = a.snapshot(), world.things[a.held].object_type if a.held is not None else None
        self._views[acting] = (view, held)
        event = ThorEvent(world.scene_name, acting, view, held, self._snapshot, self._caches[acting])
        if len(self._views) > 1:
            event._others = [(v, h, c) for (v, h), c in zip(self._views, self._caches, strict=True)]
        return event
