"""High-level skills -> AI2-THOR primitive actions, as the SMART-LLM / LaMMA-P executor issues them.

============== =====================================================================
skill          primitives (all with ``agentId``; interactions with ``forceAction``)
============== =====================================================================
GoToObject     ``navigate_to(objectId)`` (the simulator's move to an interaction pose)
PickupObject   ``PickupObject`` -- refused first when the object is over the robot's mass capacity
PutObject      ``PutObject(objectId=receptacle)``; the first argument must be what the robot holds
OpenObject     ``OpenObject``            CloseObject  ``CloseObject``
SwitchOn/Off   ``ToggleObjectOn/Off``; a StoveBurner through the StoveKnob that controls it
SliceObject    ``SliceObject`` (no held knife needed, as in AI2-THOR and SMART-LLM)
CleanObject    held object: ``PutObject(SinkBasin)``, ``ToggleObjectOn(Faucet)``, ``ToggleObjectOff(Faucet)``;
               an object already in a basin: the faucet on and off; otherwise ``CleanObject``
BreakObject    ``BreakObject``
ThrowObject    ``ThrowObject(moveMagnitude=7)`` on the held object (SMART-LLM's); with a second
               argument ``ThrowObject(X, GarbageCan)``: ``PutObject(GarbageCan)`` (drop it into the target)
DropHandObject ``DropHandObject``
PushObject     ``PushObject(moveMagnitude=100)``    PullObject ``PullObject(moveMagnitude=100)``
============== =====================================================================

Washing leaves the object in the basin (the plan picks it up again), and turns the
faucet off only if it was the skill that turned it on. The faucet of a basin is the
Faucet nearest to it. A StoveKnob's burner is read from its ``controlledObjects``
when the metadata has it, else the knob nearest to the burner is used.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

from scaleplan.errors import ScaleplanError, ThorUnavailableError
from scaleplan.robots import Robot
from scaleplan.sim.protocol import Event, Simulator
from scaleplan.sim.resolve import (
    ObjectMeta,
    ObjectResolver,
    ResolutionError,
    base_key,
    distance,
    in_pieces,
    position,
    type_key,
)

THROW_MAGNITUDE = 7.0  # SMART-LLM's ThrowObject moveMagnitude
PUSH_MAGNITUDE = 100.0  # newtons, AI2-THOR's PushObject/PullObject moveMagnitude
BASIN_TYPES: tuple[str, ...] = ("SinkBasin", "BathtubBasin")


class SkillFailure(Exception):
    """A skill stopped: the simulator refused a primitive, or the executor refused the skill."""


@dataclass(frozen=True)
class Primitive:
    """One primitive a skill sent, with the arguments a replay needs (``agentId``/``forceAction`` aside).

    ``action`` is an AI2-THOR action name, or ``navigate_to`` for the simulator's move next to an object.
    """

    action: str
    object_id: str = ""
    move_magnitude: float | None = None


@dataclass
class SkillAttempt:
    """What one skill did so far (filled in while it runs)."""

    primitives: list[str] = field(default_factory=list)
    object_ids: list[str] = field(default_factory=list)
    calls: list[Primitive] = field(default_factory=list)


def agent_event(event: Event, agent_id: int) -> Event:
    """The event of one agent in a (possibly multi-agent) event."""
    events = event.events
    return events[agent_id] if 0 <= agent_id < len(events) else event


@dataclass
class SkillRunner:
    """Runs skills for robots in one episode; one resolver is shared so 'already touched' spans robots."""

    sim: Simulator
    force_action: bool = True
    resolver: ObjectResolver = field(default_factory=ObjectResolver)

    # -- state reads -------------------------------------------------------------------
    def objects(self) -> list[ObjectMeta]:
        objects = self.sim.last_event.metadata.get("objects", [])
        # dict first: the ABC check is slow, and this runs over every object of the scene at each read
        return [o for o in objects if (type(o) is dict or isinstance(o, Mapping)) and "objectId" in o]

    def object_ids(self) -> frozenset[str]:
        return frozenset(str(o["objectId"]) for o in self.objects())

    def agent_meta(self, agent_id: int) -> Mapping[str, Any]:
        return agent_event(self.sim.last_event, agent_id).metadata

    def robot_position(self, agent_id: int) -> tuple[float, float, float] | None:
        agent = self.agent_meta(agent_id).get("agent")
        return position(agent.get("position")) if isinstance(agent, Mapping) else None

    def held(self, agent_id: int) -> ObjectMeta | None:
        inventory = self.agent_meta(agent_id).get("inventoryObjects") or []
        ids = [str(item.get("objectId")) for item in inventory if isinstance(item, Mapping)]
        by_id = {str(o["objectId"]): o for o in self.objects()}
        for object_id in ids:
            if object_id in by_id:
                return by_id[object_id]
        return None

    def held_by_others(self, agent_id: int) -> frozenset[str]:
        held: set[str] = set()
        for index, event in enumerate(self.sim.last_event.events):
            if index != agent_id:
                for item in event.metadata.get("inventoryObjects") or []:
                    if isinstance(item, Mapping):
                        held.add(str(item.get("objectId")))
        return frozenset(held)

    # -- primitives --------------------------------------------------------------------
    def primitive(self, attempt: SkillAttempt, agent_id: int, action: str, **kwargs: Any) -> Event:
        attempt.primitives.append(action)
        attempt.calls.append(Primitive(action, str(kwargs.get("objectId", "")), kwargs.get("moveMagnitude")))
        try:
            event = self.sim.step(action, agentId=agent_id, forceAction=self.force_action, **kwargs)
        except ThorUnavailableError:
            raise
        except ScaleplanError as exc:
            raise SkillFailure(f"{action}: {exc}") from None
        self._check(event, agent_id, action)
        return event

    def navigate(self, attempt: SkillAttempt, agent_id: int, object_id: str) -> Event:
        attempt.primitives.append("navigate_to")
        attempt.calls.append(Primitive("navigate_to", object_id))
        try:
            event = self.sim.navigate_to(object_id, agent_id)
        except ThorUnavailableError:
            raise
        except ScaleplanError as exc:
            raise SkillFailure(f"navigate_to: {exc}") from None
        self._check(event, agent_id, "navigate_to")
        return event

    @staticmethod
    def _check(event: Event, agent_id: int, action: str) -> None:
        meta = agent_event(event, agent_id).metadata
        if not meta.get("lastActionSuccess", False):
            message = meta.get("errorMessage") or "the simulator refused the action"
            raise SkillFailure(f"{action}: {message}")

    # -- argument resolution -----------------------------------------------------------
    def resolve(self, attempt: SkillAttempt, agent_id: int, name: str, **how: bool) -> ObjectMeta:
        try:
            meta = self.resolver.resolve(
                name, self.objects(), self.robot_position(agent_id), held_elsewhere=self.held_by_others(agent_id), **how
            )
        except ResolutionError as exc:
            raise SkillFailure(str(exc)) from None
        self.resolver.remember(meta)
        attempt.object_ids.append(str(meta["objectId"]))
        return meta

    def require_held(self, attempt: SkillAttempt, robot: Robot, agent_id: int, name: str) -> ObjectMeta:
        """The robot's held object when it is ``name`` (an id, its type, or a piece of that type)."""
        held = self.held(agent_id)
        if held is None:
            raise SkillFailure(f"{robot.name} holds nothing, so it cannot act on the {name.strip()} it should hold")
        held_id, held_type = str(held["objectId"]), str(held.get("objectType", ""))
        wanted = name.strip()
        piece_of_wanted = held_id.startswith(wanted + "|")  # "Tomato|...|TomatoSliced_0" is a piece of "Tomato|..."
        if wanted != held_id and not piece_of_wanted and type_key(wanted) not in (type_key(held_type),
                                                                                   base_key(held_type)):
            raise SkillFailure(f"{robot.name} holds {held_id}, not {wanted}")
        self.resolver.remember(held)
        attempt.object_ids.append(held_id)
        return held

    def nearest(self, kinds: Sequence[str], origin: tuple[float, float, float] | None) -> ObjectMeta | None:
        wanted = {k.lower() for k in kinds}
        found = [o for o in self.objects() if str(o.get("objectType", "")).lower() in wanted]
        if not found:
            return None
        return min(found, key=lambda o: (distance(origin, position(o.get("position"))), str(o["objectId"])))

    def knob_for(self, burner: ObjectMeta) -> ObjectMeta | None:
        knobs = [o for o in self.objects() if o.get("objectType") == "StoveKnob"]
        for knob in sorted(knobs, key=lambda o: str(o["objectId"])):
            controlled = knob.get("controlledObjects")
            if isinstance(controlled, list | tuple) and burner["objectId"] in controlled:
                return knob
        return self.nearest(("StoveKnob",), position(burner.get("position")))


SkillFn = Callable[[SkillRunner, SkillAttempt, Robot, int, tuple[str, ...]], None]


def _arity(args: tuple[str, ...], low: int, high: int, skill: str) -> None:
    if not low <= len(args) <= high:
        want = str(low) if low == high else f"{low} or {high}"
        raise SkillFailure(f"{skill} takes {want} object argument(s), got {len(args)}")


def go_to_object(run: SkillRunner, attempt: SkillAttempt, robot: Robot, agent: int, args: tuple[str, ...]) -> None:
    _arity(args, 1, 1, "GoToObject")
    target = run.resolve(attempt, agent, args[0])
    object_id = str(target["objectId"])
    if in_pieces(target):
        # A sliced original (or a broken Egg) is hidden in AI2-THOR; going to it means going to its pieces.
        ids = (str(o.get("objectId", "")) for o in run.objects())
        pieces = sorted(i for i in ids if i.startswith(object_id + "|"))
        object_id = pieces[0] if pieces else object_id
    run.navigate(attempt, agent, object_id)


def pickup_object(run: SkillRunner, attempt: SkillAttempt, robot: Robot, agent: int, args: tuple[str, ...]) -> None:
    _arity(args, 1, 1, "PickupObject")
    target = run.resolve(attempt, agent, args[0], pickup=True)
    mass = target.get("mass")
    if isinstance(mass, int | float) and not robot.can_lift(float(mass)):
        raise SkillFailure(
            f"{robot.name} can lift {robot.mass_capacity} kg, but {target['objectId']} weighs {float(mass):g} kg"
        )
    object_id = str(target["objectId"])
    run.primitive(attempt, agent, "PickupObject", objectId=object_id)
    if base_key(str(target.get("objectType", ""))) != type_key(str(target.get("objectType", ""))):
        run.resolver.used_pieces.add(object_id)


def put_object(run: SkillRunner, attempt: SkillAttempt, robot: Robot, agent: int, args: tuple[str, ...]) -> None:
    _arity(args, 2, 2, "PutObject")
    run.require_held(attempt, robot, agent, args[0])
    receptacle = run.resolve(attempt, agent, args[1], receptacle=True)
    run.primitive(attempt, agent, "PutObject", objectId=str(receptacle["objectId"]))


def _simple(action: str, skill: str, **extra: Any) -> SkillFn:
    def run_skill(run: SkillRunner, attempt: SkillAttempt, robot: Robot, agent: int, args: tuple[str, ...]) -> None:
        _arity(args, 1, 1, skill)
        target = run.resolve(attempt, agent, args[0])
        run.primitive(attempt, agent, action, objectId=str(target["objectId"]), **extra)

    return run_skill


def _switch(action: str, skill: str) -> SkillFn:
    def run_skill(run: SkillRunner, attempt: SkillAttempt, robot: Robot, agent: int, args: tuple[str, ...]) -> None:
        _arity(args, 1, 1, skill)
        target = run.resolve(attempt, agent, args[0])
        if target.get("objectType") == "StoveBurner":
            knob = run.knob_for(target)
            if knob is None:
                raise SkillFailure(f"no StoveKnob controls {target['objectId']}")
            run.resolver.remember(knob)
            attempt.object_ids.append(str(knob["objectId"]))
            target = knob
        run.primitive(attempt, agent, action, objectId=str(target["objectId"]))

    return run_skill


def _wash_in(run: SkillRunner, attempt: SkillAttempt, agent: int, basin: ObjectMeta) -> None:
    faucet = run.nearest(("Faucet",), position(basin.get("position")))
    if faucet is None:
        raise SkillFailure(f"no Faucet to wash in {basin['objectId']}")
    faucet_id = str(faucet["objectId"])
    attempt.object_ids.append(faucet_id)
    if faucet.get("isToggled") is True:
        return  # already running: the object is washed where it lies
    run.primitive(attempt, agent, "ToggleObjectOn", objectId=faucet_id)
    run.primitive(attempt, agent, "ToggleObjectOff", objectId=faucet_id)


def clean_object(run: SkillRunner, attempt: SkillAttempt, robot: Robot, agent: int, args: tuple[str, ...]) -> None:
    _arity(args, 1, 1, "CleanObject")
    held = run.held(agent)
    if held is not None:
        run.require_held(attempt, robot, agent, args[0])
        basin = run.nearest(BASIN_TYPES, run.robot_position(agent))
        if basin is None:
            raise SkillFailure("no SinkBasin or BathtubBasin to wash in")
        attempt.object_ids.append(str(basin["objectId"]))
        run.primitive(attempt, agent, "PutObject", objectId=str(basin["objectId"]))
        _wash_in(run, attempt, agent, basin)
        return
    target = run.resolve(attempt, agent, args[0])
    parents = target.get("parentReceptacles")
    parents = [p for p in parents if isinstance(p, str)] if isinstance(parents, list | tuple) else []
    by_id = {str(o["objectId"]): o for o in run.objects()}
    basins = [by_id[p] for p in parents if p in by_id and by_id[p].get("objectType") in BASIN_TYPES]
    if basins:
        _wash_in(run, attempt, agent, basins[0])
    else:
        run.primitive(attempt, agent, "CleanObject", objectId=str(target["objectId"]))


def throw_object(run: SkillRunner, attempt: SkillAttempt, robot: Robot, agent: int, args: tuple[str, ...]) -> None:
    _arity(args, 1, 2, "ThrowObject")
    run.require_held(attempt, robot, agent, args[0])
    if len(args) == 2:
        target = run.resolve(attempt, agent, args[1], receptacle=True)
        run.primitive(attempt, agent, "PutObject", objectId=str(target["objectId"]))
    else:
        run.primitive(attempt, agent, "ThrowObject", moveMagnitude=THROW_MAGNITUDE)


def drop_hand_object(run: SkillRunner, attempt: SkillAttempt, robot: Robot, agent: int, args: tuple[str, ...]) -> None:
    _arity(args, 0, 1, "DropHandObject")
    if args:
        run.require_held(attempt, robot, agent, args[0])
    run.primitive(attempt, agent, "DropHandObject")


SKILL_RUNNERS: dict[str, SkillFn] = {
    "GoToObject": go_to_object,
    "PickupObject": pickup_object,
    "PutObject": put_object,
    "OpenObject": _simple("OpenObject", "OpenObject"),
    "CloseObject": _simple("CloseObject", "CloseObject"),
    "SwitchOn": _switch("ToggleObjectOn", "SwitchOn"),
    "SwitchOff": _switch("ToggleObjectOff", "SwitchOff"),
    "SliceObject": _simple("SliceObject", "SliceObject"),
    "CleanObject": clean_object,
    "BreakObject": _simple("BreakObject", "BreakObject"),
    "ThrowObject": throw_object,
    "DropHandObject": drop_hand_object,
    "PushObject": _simple("PushObject", "PushObject", moveMagnitude=PUSH_MAGNITUDE),
    "PullObject": _simple("PullObject", "PullObject", moveMagnitude=PUSH_MAGNITUDE),
}
