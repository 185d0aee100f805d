"""Execute a multi-robot schedule of high-level skills in a simulator, recording every attempt.

Steps run one at a time in time order; steps sharing a time index run in team order
(robot1 before robot2 when the team lists them so), which makes every episode
deterministic. Robot ``team[i]`` is AI2-THOR agent ``i``. Each skill becomes primitive
actions (:mod:`scaleplan.sim.skills`); its arguments become objectIds
(:mod:`scaleplan.sim.resolve`).

Coalitions: PickupObject or PutObject steps with the same arguments at the same time
index for several robots can be one joint action (the household domain's
``pickupobject-together``; SMART-LLM lets several robots lift together): a PickupObject
is joint when its argument is an objectId, or a type whose object (resolved for the
first robot) is over that robot's capacity; a PutObject is joint for partners whose
hands are empty. The first robot in team order sends the primitive, with the robots'
mass capacities summed (no limit if any has none); each partner gets a record with the
lead's outcome and no primitives of its own. A partner lacking the skill is refused.

A skill the robot lacks, an object over its mass capacity, an argument that fits no
object, or a primitive the simulator refuses is a **recorded failure**
(``SkillRecord.success`` False with the reason); execution goes on with the next
step, as the MAT-THOR executor does, and executability (ER) counts it.

``force_action`` defaults to True: the SMART-LLM / MAT-THOR executor sends every
interaction with ``forceAction=True`` (no visibility or distance checks, no
PlacementRestrictions; "must be open" and object-specific receptacles still apply).
"""

from __future__ import annotations

import copy
from collections.abc import Mapping
from dataclasses import dataclass, replace
from types import MappingProxyType

from scaleplan.errors import SimulatorError
from scaleplan.robots import Robot, Team
from scaleplan.schedule import Schedule, Step
from scaleplan.sim.protocol import Simulator
from scaleplan.sim.resolve import ResolutionError
from scaleplan.sim.skills import SKILL_RUNNERS, Primitive, SkillAttempt, SkillFailure, SkillRunner
from scaleplan.world.scene import Scene


@dataclass(frozen=True)
class SkillRecord:
    """One attempted skill: the step, whether it worked, why not, what it sent, which objects it used.

    ``calls`` are the primitives with their arguments (what ``plan.py`` replays); ``lead`` names the robot
    that sent a joint action for this partner step (which then sent nothing itself).
    """

    step: Step
    success: bool
    error: str = ""
    primitives: tuple[str, ...] = ()
    object_ids: tuple[str, ...] = ()
    robot_position: tuple[float, float, float] | None = None
    """Where the robot stands after the step (the simulator's agent position), if the simulator says."""
    state_after: tuple[tuple[str, tuple[tuple[str, object], ...]], ...] = ()
    """The state fields (:data:`STATE_FIELDS`) of the objects the step used, after its time index."""
    calls: tuple[Primitive, ...] = ()
    lead: str = ""

    def __post_init__(self) -> None:
        if self.success and self.error:
            raise ValueError("a successful skill record carries no error")
        if not self.success and not self.error:
            raise ValueError("a failed skill record needs an error message")


@dataclass(frozen=True)
class ExecutionResult:
    """Every attempted skill in order, the final objects (AI2-THOR metadata) and the washed objects."""

    records: tuple[SkillRecord, ...]
    final_objects: tuple[Mapping[str, object], ...]
    cleaned: frozenset[str]
    start_positions: tuple[tuple[float, float, float] | None, ...] = ()
    """Each robot's position when the episode started, in team order."""

    @property
    def attempted(self) -> int:
        return len(self.records)

    @property
    def succeeded(self) -> int:
        return sum(r.success for r in self.records)

    @property
    def executability(self) -> float:
        """Successful / attempted skills (1.0 when nothing was attempted)."""
        return self.succeeded / self.attempted if self.records else 1.0

    @property
    def interaction_executability(self) -> float:
        """Like :attr:`executability` without GoToObject steps, which SMART-LLM's ER does not count."""
        counted = [r for r in self.records if r.step.skill != "GoToObject"]
        return sum(r.success for r in counted) / len(counted) if counted else 1.0

    @property
    def first_failure(self) -> SkillRecord | None:
        return next((r for r in self.records if not r.success), None)

    @property
    def failures(self) -> tuple[SkillRecord, ...]:
        return tuple(r for r in self.records if not r.success)


def execution_order(schedule: Schedule, team: Team) -> tuple[Step, ...]:
    """Steps by time, then by the robot's place in the team (unknown robots last, by name)."""
    rank = {robot.name: index for index, robot in enumerate(team)}
    return tuple(sorted(schedule.steps, key=lambda s: (s.time, rank.get(s.robot, len(team)), s.robot)))


JOINT_SKILLS = frozenset({"PickupObject", "PutObject"})

STATE_FIELDS = ("isOpen", "isToggled", "isPickedUp", "parentReceptacles", "isSliced", "isCooked", "isDirty",
                "isBroken", "isFilledWithLiquid", "temperature")
"""The object metadata a trace keeps per step: what skills change."""


def _state_of(meta: Mapping[str, object]) -> tuple[tuple[str, object], ...]:
    return tuple((k, tuple(v) if isinstance(v, list) else v) for k in STATE_FIELDS if k in meta
                 for v in (meta[k],))


def _refusal(step: Step, robots: Mapping[str, tuple[int, Robot]]) -> str:
    """Why a step cannot start at all ("" when it can)."""
    if step.robot not in robots:
        return f"{step.robot} is not in the team ({', '.join(robots)})"
    if step.skill not in SKILL_RUNNERS:
        return f"unknown skill {step.skill}; known: {', '.join(SKILL_RUNNERS)}"
    robot = robots[step.robot][1]
    if not robot.can(step.skill):
        return f"{robot.name} lacks the skill {step.skill} (it has {', '.join(sorted(robot.skills))})"
    return ""


def _run_step(
    runner: SkillRunner, step: Step, robots: Mapping[str, tuple[int, Robot]], capacity: Robot | None = None
) -> SkillRecord:
    attempt = SkillAttempt()

    def record(success: bool, error: str = "") -> SkillRecord:
        return SkillRecord(step, success, error, tuple(attempt.primitives), tuple(attempt.object_ids),
                           calls=tuple(attempt.calls))

    refusal = _refusal(step, robots)
    if refusal:
        return record(False, refusal)
    agent_id, robot = robots[step.robot]
    try:
        SKILL_RUNNERS[step.skill](runner, attempt, capacity or robot, agent_id, step.args)
    except SkillFailure as failure:
        return record(False, str(failure))
    return record(True)


def _joint(runner: SkillRunner, step: Step, robots: Mapping[str, tuple[int, Robot]]) -> bool:
    """Whether identical steps of several robots mean one joint action (see the module docstring)."""
    if step.skill == "PutObject" or not step.args or step.args[0].strip() in runner.object_ids():
        return True
    agent_id, robot = robots[step.robot]
    try:
        target = runner.resolver.resolve(
            step.args[0],
            runner.objects(),
            runner.robot_position(agent_id),
            pickup=True,
            held_elsewhere=runner.held_by_others(agent_id),
        )
    except ResolutionError:
        return False
    mass = target.get("mass")
    return isinstance(mass, int | float) and not robot.can_lift(float(mass))


def _joint_capacity(members: list[Robot]) -> float | None:
    if any(m.mass_capacity is None for m in members):
        return None
    return sum(m.mass_capacity or 0.0 for m in members)


def _run_time_index(
    runner: SkillRunner, steps: tuple[Step, ...], robots: Mapping[str, tuple[int, Robot]]
) -> list[SkillRecord]:
    """One time index's steps in order; joint PickupObject/PutObject steps run once, by their lead."""
    done: dict[Step, SkillRecord] = {}
    for step in steps:
        if step in done:
            continue
        partners = [
            s
            for s in steps
            if s is not step
            and s not in done
            and step.skill in JOINT_SKILLS
            and (s.skill, s.args) == (step.skill, step.args)
            and not _refusal(s, robots)
        ]
        if partners and (_refusal(step, robots) or not _joint(runner, step, robots)):
            partners = []
        elif step.skill == "PutObject":
            partners = [s for s in partners if runner.held(robots[s.robot][0]) is None]
        if not partners:
            done[step] = _run_step(runner, step, robots)
            continue
        lead = robots[step.robot][1]
        members = [lead] + [robots[s.robot][1] for s in partners]
        joint = replace(lead, mass_capacity=_joint_capacity(members))
        done[step] = _run_step(runner, step, robots, joint)
        lead_record = done[step]
        for partner in partners:
            error = "" if lead_record.success else f"joint {step.skill} led by {lead.name}: {lead_record.error}"
            done[partner] = SkillRecord(partner, lead_record.success, error, (), lead_record.object_ids,
                                        lead=step.robot)
    used = {oid for record in done.values() for oid in record.object_ids}
    after = {str(o["objectId"]): _state_of(o) for o in runner.objects() if o["objectId"] in used} if used else {}

    def finished(step: Step) -> SkillRecord:
        record = done[step]
        position = runner.robot_position(robots[step.robot][0]) if step.robot in robots else None
        return replace(record, robot_position=position,
                       state_after=tuple((oid, after[oid]) for oid in record.object_ids if oid in after))

    return [finished(s) for s in steps]


def _snapshot(meta: Mapping[str, object]) -> Mapping[str, object]:
    """A read-only copy of one object's metadata, AI2-THOR-shaped (lists stay lists), safe from later steps."""
    copied: dict[str, object] = {}
    for key, value in meta.items():
        if isinstance(value, list):
            value = [copy.copy(v) for v in value]
        elif isinstance(value, dict):
            value = dict(value)
        copied[key] = value
    return MappingProxyType(copied)


def execute(
    schedule: Schedule, sim: Simulator, scene: Scene, team: Team, *, force_action: bool = True, reset: bool = True
) -> ExecutionResult:
    """Reset ``sim`` to ``scene`` and run ``schedule`` with ``team`` (robot i = agent i); with
    ``reset=False``, go on from the simulator's current state (an execution repair's continuation).

    Raises SimulatorError only when the simulator cannot host the team (fewer agents
    than robots); everything that goes wrong during the episode is recorded.
    """
    event = sim.reset(scene) if reset else sim.last_event
    if len(event.events) < len(team):
        raise SimulatorError(
            f"the simulator has {len(event.events)} agent(s) but the team has {len(team)} robots: "
            f"create it with agent_count={len(team)}"
        )
    robots = {robot.name: (index, robot) for index, robot in enumerate(team)}
    runner = SkillRunner(sim, force_action=force_action)
    starts = tuple(runner.robot_position(index) for index in range(len(team)))
    ordered = execution_order(schedule, team)
    records: list[SkillRecord] = []
    for time in sorted({s.time for s in ordered}):
        records += _run_time_index(runner, tuple(s for s in ordered if s.time == time), robots)
    return ExecutionResult(tuple(records), final_objects(sim), frozenset(sim.cleaned_objects()), starts)


def final_objects(sim: Simulator) -> tuple[Mapping[str, object], ...]:
    """Read-only copies of every object's metadata as the simulator reports it now."""
    objects = sim.last_event.metadata.get("objects", [])
    return tuple(_snapshot(o) for o in objects if isinstance(o, Mapping))
