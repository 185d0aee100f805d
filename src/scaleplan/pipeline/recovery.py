"""Execution repair (``verified`` mode): when an executed step fails, observe, explain, replan the rest, go on.

1. **Observe** the state the simulator reports now: the objects (a Scene built from its metadata) and which
   robots still respond (each is asked to ``Pass``; a robot whose ``Pass`` is refused is left out of the
   replan by taking its skills away, so agent numbers stay as they are).
2. **Explain** the first failed step in words: its time, robot, skill and the simulator's reason.
3. **Set aside** what responding robots hold (on a CounterTop, else dropped): the PDDL problem starts with
   empty hands.
4. **Replan** the same instruction from the observed scene with the same pipeline (planning only) and
   **go on**: execute the new schedule from the current state, without a reset.

At most ``max_rounds`` rounds; each is an :class:`~scaleplan.pipeline.outcome.ExecutionRepair`. The
episode's records keep every attempt, so executability still counts the failed steps.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import replace

from scaleplan.errors import ScaleplanError
from scaleplan.pipeline.outcome import ExecutionRepair, PlanOutcome
from scaleplan.robots import Team
from scaleplan.schedule import Schedule, Step
from scaleplan.sim.executor import ExecutionResult, SkillRecord, execute, final_objects
from scaleplan.sim.protocol import Simulator
from scaleplan.sim.skills import agent_event
from scaleplan.world.scene import Scene
from scaleplan.world.thor_metadata import scene_from_metadata

Replanner = Callable[[Scene, Team], PlanOutcome]
SURFACES = ("CounterTop", "DiningTable", "Shelf", "SideTable", "Desk")


def explain(record: SkillRecord) -> str:
    step = record.step
    return f"t={step.time} {step.robot} could not {step.skill}({', '.join(step.args)}): {record.error}"


def _responding(sim: Simulator, team: Team) -> tuple[str, ...]:
    """The robots whose Pass is refused."""
    stopped = []
    for agent_id, robot in enumerate(team):
        event = sim.step("Pass", agentId=agent_id)
        if not agent_event(event, agent_id).metadata.get("lastActionSuccess", False):
            stopped.append(robot.name)
    return tuple(stopped)


def _objects(sim: Simulator) -> list[dict[str, object]]:
    return [dict(o) for o in sim.last_event.metadata.get("objects", []) if isinstance(o, Mapping)]


def _set_aside(sim: Simulator, team: Team, stopped: tuple[str, ...]) -> Schedule:
    """Steps that put down what each responding robot holds."""
    objects = _objects(sim)
    surface = next((str(o["objectId"]) for kind in SURFACES for o in objects if o.get("objectType") == kind), None)
    steps: list[Step] = []
    for agent_id, robot in enumerate(team):
        held = agent_event(sim.last_event, agent_id).metadata.get("inventoryObjects") or []
        if robot.name in stopped or not held or not isinstance(held[0], Mapping):
            continue
        item = str(held[0].get("objectId"))
        time = len(steps)
        if surface is not None and robot.can("PutObject"):
            steps += [Step(time, robot.name, "GoToObject", (surface,)), Step(time + 1, robot.name, "PutObject",
                                                                             (item, surface))]
        elif robot.can("DropHandObject"):
            steps.append(Step(time, robot.name, "DropHandObject", (item,)))
    return Schedule(tuple(steps))


def recover(execution: ExecutionResult, sim: Simulator, scene: Scene, team: Team, replan: Replanner, *,
            force_action: bool = True, max_rounds: int = 2) -> tuple[ExecutionResult, tuple[ExecutionRepair, ...]]:
    """The episode after up to ``max_rounds`` execution repairs (see the module docstring)."""
    records = list(execution.records)
    latest, repairs = execution, []
    for _ in range(max_rounds):
        failure = latest.first_failure
        if failure is None:
            break
        stopped = _responding(sim, team)
        live = tuple(replace(r, skills=frozenset()) if r.name in stopped else r for r in team)
        aside = _set_aside(sim, team, stopped)
        if aside.steps:
            records += execute(aside, sim, scene, team, force_action=force_action, reset=False).records
        try:
            observed = scene_from_metadata(scene.name, _objects(sim), scene.category, scene.agent_start)
        except ScaleplanError as exc:
            repairs.append(ExecutionRepair(explain(failure), stopped, _held_names(aside), f"could not observe: {exc}"))
            break
        outcome = replan(observed, live)
        if outcome.failure is not None or outcome.schedule is None:
            why = outcome.failure.message if outcome.failure is not None else "no schedule"
            repairs.append(ExecutionRepair(explain(failure), stopped, _held_names(aside), f"could not replan: {why}"))
            break
        latest = execute(outcome.schedule, sim, observed, live, force_action=force_action, reset=False)
        records += latest.records
        result = "replanned; the rest ran" if latest.first_failure is None else "replanned; a step failed again"
        repairs.append(ExecutionRepair(explain(failure), stopped, _held_names(aside), result,
                                       len(outcome.schedule.steps)))
    return ExecutionResult(tuple(records), final_objects(sim), frozenset(sim.cleaned_objects())), tuple(repairs)


def _held_names(aside: Schedule) -> tuple[str, ...]:
    return tuple(f"{s.robot} put down {s.args[0]}" for s in aside.steps if s.skill in ("PutObject", "DropHandObject"))

