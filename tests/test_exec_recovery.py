"""Execution repair in verified mode, measured with ThorSim fault injection (an action refused, a robot that
stops, an object moved): observe, explain, replan the rest, go on, a bounded number of times."""

from __future__ import annotations

import json

import pytest

from scaleplan.errors import SimulatorError
from scaleplan.pipeline.outcome import Mode
from scaleplan.pipeline.report import outcome_json
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.robots import DEFAULT_TEAM
from scaleplan.sim.faults import Fault, FaultySim
from scaleplan.sim.thorsim import ThorSim
from scaleplan.world.library import load_scene

TASK = "Put the apple in the fridge and switch off the light"


def _run(faults: tuple[Fault, ...], mode: Mode = Mode.VERIFIED, rounds: int = 2) -> tuple[object, FaultySim]:
    sim = FaultySim(ThorSim(agent_count=len(DEFAULT_TEAM)), faults)
    request = PlanRequest(TASK, execute=True, mode=mode, max_execution_repairs=rounds)
    outcome, _ = plan_instruction(request, simulator=sim)
    return outcome, sim


def test_a_refused_action_is_explained_replanned_and_recovered() -> None:
    outcome, sim = _run((Fault("fail-action", at=3),))
    assert sim.fired  # the fault took effect
    assert outcome.execution.failures  # type: ignore[attr-defined]
    (repair,) = outcome.execution_repairs  # type: ignore[attr-defined]
    assert "injected fault" in repair.failure and "could not" in repair.failure
    assert repair.result == "replanned; the rest ran" and repair.replanned_steps > 0
    assert outcome.score.complete  # type: ignore[attr-defined]
    assert outcome.execution.executability < 1.0  # type: ignore[attr-defined]  # the failed attempt still counts
    data = outcome_json(outcome)  # type: ignore[arg-type]
    assert json.dumps(data["execution"]["repairs"])


def test_scale_plan_mode_runs_as_written_and_does_not_recover() -> None:
    outcome, _ = _run((Fault("fail-action", at=3),), mode=Mode.SCALE_PLAN)
    assert outcome.execution_repairs == ()  # type: ignore[attr-defined]
    assert not outcome.score.complete  # type: ignore[attr-defined]


def test_a_robot_that_stops_is_left_out_and_the_others_finish() -> None:
    outcome, _ = _run((Fault("stop-robot", at=2, agent=0),))
    (repair,) = outcome.execution_repairs  # type: ignore[attr-defined]
    assert repair.stopped == ("robot1",)
    assert outcome.score.complete  # type: ignore[attr-defined]
    later = outcome.execution.records[-repair.replanned_steps:]  # type: ignore[attr-defined]
    assert all(r.step.robot != "robot1" for r in later)


def test_what_a_robot_holds_is_set_aside_before_replanning() -> None:
    put_fails = (Fault("fail-action", at=7),)  # the apple is in robot1's hand when its PutObject is refused
    outcome, _ = _run(put_fails)
    (repair,) = outcome.execution_repairs  # type: ignore[attr-defined]
    assert repair.set_aside and repair.set_aside[0].startswith("robot1 put down Apple")
    assert outcome.score.complete  # type: ignore[attr-defined]


def test_repairs_are_bounded() -> None:
    every_robot_stops = tuple(Fault("stop-robot", at=0, agent=i) for i in range(len(DEFAULT_TEAM)))
    outcome, _ = _run(every_robot_stops, rounds=3)
    repairs = outcome.execution_repairs  # type: ignore[attr-defined]
    assert 1 <= len(repairs) <= 3
    assert repairs[-1].result.startswith("could not replan")
    assert not outcome.score.complete  # type: ignore[attr-defined]


def test_a_moved_object_is_observed() -> None:
    scene = load_scene("kitchen")
    apple = next(o.object_id for o in scene.objects if o.object_type == "Apple")
    cabinet = next(o.object_id for o in scene.objects if o.object_type == "Cabinet")
    sim = FaultySim(ThorSim(), (Fault("move-object", at=0, object_id=apple, to=cabinet),))
    sim.reset(scene)
    sim.step(action="Pass")
    assert sim.fired
    assert sim.last_event.get_object(apple)["parentReceptacles"] == [cabinet]


def test_bad_faults_are_refused() -> None:
    with pytest.raises(SimulatorError, match="unknown fault"):
        Fault("explode", at=0)
    with pytest.raises(SimulatorError, match="needs object_id"):
        Fault("move-object", at=0)
