"""Plan-to-code: the generated AI2-THOR script replays the executor's primitives as data, whatever the strings
hold; a held object is washed in the basin, pieces are found at run time, built-in scenes are refused."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from conftest import replay_mismatches
from scaleplan.errors import InputError, SimulatorError
from scaleplan.pipeline.translate import expand, plan_document, plan_script, translate
from scaleplan.robots import DEFAULT_TEAM
from scaleplan.schedule import Schedule, Step
from scaleplan.sim.executor import execute
from scaleplan.sim.thorsim import ThorSim
from scaleplan.sim.thorsim.controller import replay_plan_script
from scaleplan.world.library import load_scene

FAKE_AI2THOR = '''
import json, os
class _Event:
    def __init__(self, metadata):
        self.metadata = metadata
        self.events = [self]
class Controller:
    def __init__(self, **kwargs):
        self.calls = [("init", kwargs)]
        self.last_event = _Event({"objects": [{"objectId": "Apple|1", "position": {"x": 1.0, "y": 0.9, "z": 0.0}}]})
    def step(self, **kwargs):
        self.calls.append(("step", kwargs))
        ok = kwargs.get("objectId") != "Fridge|1" or kwargs["action"] != "PutObject"
        md = {"lastActionSuccess": ok, "errorMessage": "" if ok else "Target openable Receptacle is CLOSED",
              "actionReturn": [{"x": 0.0, "y": 0.9, "z": 0.0}], "objects": self.last_event.metadata["objects"],
              "agent": {"position": {"x": 0.0, "y": 0.9, "z": 0.0}}}
        return _Event(md)
    def stop(self):
        with open(os.environ["FAKE_THOR_LOG"], "w") as f:
            json.dump(self.calls, f)
'''

EVIL = 'x"); __import__("os").system("echo pwned"); ("'


def schedule() -> Schedule:
    return Schedule(
        (
            Step(0, "robot1", "GoToObject", ("Apple|1",)),
            Step(0, "robot2", "SwitchOff", ("LightSwitch|1",)),
            Step(1, "robot1", "PickupObject", ("Apple|1",)),
            Step(2, "robot1", "PutObject", ("Apple|1", "Fridge|1")),
            Step(3, "robot1", "OpenObject", (EVIL,)),
        )
    )


def test_plan_document_rejects_unknown_skill_and_robot() -> None:
    with pytest.raises(InputError, match="Teleport"):
        plan_document(Schedule((Step(0, "robot1", "Teleport", ()),)), DEFAULT_TEAM, "kitchen")
    with pytest.raises(InputError, match="robot9"):
        plan_document(Schedule((Step(0, "robot9", "OpenObject", ("Fridge|1",)),)), DEFAULT_TEAM, "kitchen")


def _document_with_primitives() -> dict[str, object]:
    document = plan_document(schedule(), DEFAULT_TEAM, 'FloorPlan1"""')
    actions = {"GoToObject": "navigate_to", "SwitchOff": "ToggleObjectOff"}
    for step in document["steps"]:  # type: ignore[attr-defined]
        step["primitives"] = [{"action": actions.get(step["skill"], step["skill"]), "objectId": step["args"][-1]}]
    return document


def test_script_runs_schedule_as_data(tmp_path: Path) -> None:
    (tmp_path / "ai2thor").mkdir()
    (tmp_path / "ai2thor" / "__init__.py").write_text("")
    (tmp_path / "ai2thor" / "controller.py").write_text(FAKE_AI2THOR)
    script = tmp_path / "plan.py"
    script.write_text(plan_script(_document_with_primitives()))
    log = tmp_path / "calls.json"
    done = subprocess.run(
        [sys.executable, str(script), "--any-scene"],
        env={"PYTHONPATH": str(tmp_path), "FAKE_THOR_LOG": str(log), "PATH": "/usr/bin:/bin"},
        capture_output=True,
        text=True,
        timeout=60,
        check=True,
    )
    assert "pwned" not in done.stdout.splitlines()  # printed as an argument, never run
    assert "FAILED: PutObject: Target openable Receptacle is CLOSED" in done.stdout
    assert "executability 4/5" in done.stdout
    calls = json.loads(log.read_text())
    assert calls[0][1]["agentCount"] == len(DEFAULT_TEAM)
    actions = [c[1]["action"] for c in calls[1:]]
    assert actions == ["GetReachablePositions", "GetInteractablePoses", "TeleportFull", "ToggleObjectOff",
                       "PickupObject", "PutObject", "OpenObject"]
    assert calls[-1][1]["objectId"] == EVIL
    assert calls[4][1]["agentId"] == 1


def _kitchen_run(steps: tuple[Step, ...]) -> tuple[dict[str, object], str, Schedule]:
    plan = Schedule(steps)
    document, script = translate(plan, DEFAULT_TEAM, load_scene("kitchen"))
    return document, script, plan


def test_a_held_object_is_washed_in_the_basin_as_the_executor_does() -> None:
    mug = "Mug|+00.95|+00.96|-01.55"
    steps = (Step(0, "robot1", "GoToObject", (mug,)), Step(1, "robot1", "PickupObject", (mug,)),
             Step(2, "robot1", "CleanObject", (mug,)), Step(3, "robot1", "PickupObject", (mug,)))
    document, script, _ = _kitchen_run(steps)
    clean = document["steps"][2]  # type: ignore[index]
    assert [p["action"] for p in clean["primitives"]] == ["PutObject", "ToggleObjectOn", "ToggleObjectOff"]
    assert clean["primitives"][0]["objectId"].startswith("Sink")
    replayed = replay_plan_script(script)
    assert [s["success"] for s in replayed] == [True, True, True, True]
    # what the old template sent: a plain CleanObject on the held mug, which leaves it in the hand (or is
    # refused when the mug is clean), so the next pickup fails
    sim = ThorSim(agent_count=3)
    sim.reset(load_scene("kitchen"))
    sim.step(action="PickupObject", objectId=mug, forceAction=True)
    sim.step(action="CleanObject", objectId=mug, forceAction=True)
    assert not sim.step(action="PickupObject", objectId=mug, forceAction=True).metadata["lastActionSuccess"]


def test_pieces_are_resolved_at_run_time() -> None:
    tomato, plate = "Tomato|-00.10|+00.98|+00.50", "Plate|-00.55|+00.20|-01.80"
    steps = (Step(0, "robot1", "GoToObject", (tomato,)), Step(1, "robot1", "SliceObject", (tomato,)),
             Step(2, "robot1", "PickupObject", (tomato,)), Step(3, "robot1", "GoToObject", (plate,)),
             Step(4, "robot1", "PutObject", (tomato, plate)), Step(5, "robot1", "GoToObject", (tomato,)),
             Step(6, "robot1", "PickupObject", (tomato,)))
    document, script, _ = _kitchen_run(steps)
    pickups = [s["primitives"][0] for s in document["steps"]  # type: ignore[attr-defined]
               if s["skill"] == "PickupObject"]
    assert [p["piece"]["recorded"].rsplit("|", 1)[1] for p in pickups] == ["TomatoSliced_0", "TomatoSliced_1"]
    assert all(p["piece"]["of"] == tomato for p in pickups)
    replayed = replay_plan_script(script)
    assert all(s["success"] for s in replayed), replayed
    # the recorded piece is gone (another robot took it, say): the script takes the next free one
    document["steps"][2]["primitives"][0]["piece"]["recorded"] = tomato + "|TomatoSliced_9"  # type: ignore[index]
    assert all(s["success"] for s in replay_plan_script(plan_script(document)))


def test_an_egg_cracks_into_one_piece() -> None:
    egg = "Egg|+00.60|+00.98|+00.10"
    scene = load_scene("kitchen")
    if egg not in {o.object_id for o in scene.objects}:
        egg = next(o.object_id for o in scene.objects if o.object_type == "Egg")
    steps = (Step(0, "robot1", "GoToObject", (egg,)), Step(1, "robot1", "SliceObject", (egg,)),
             Step(2, "robot1", "PickupObject", (egg,)))
    document, script, _ = _kitchen_run(steps)
    assert document["steps"][2]["primitives"][0]["piece"]["type"] == "EggCracked"  # type: ignore[index]
    assert [s["success"] for s in replay_plan_script(script)] == [True, True, True]


def test_refused_and_joint_steps_replay_with_the_executors_outcome() -> None:
    from scaleplan.robots import Robot

    weak = (Robot("robot1", frozenset({"GoToObject", "PickupObject"}), 0.1),
            Robot("robot2", frozenset({"GoToObject", "PickupObject"}), 0.1))
    pot = next(o for o in load_scene("kitchen").objects if o.object_type == "Pot")
    alone = Schedule((Step(0, "robot1", "GoToObject", (pot.object_id,)), Step(1, "robot1", "PickupObject", ("Pot",))))
    together = Schedule((Step(0, "robot1", "GoToObject", (pot.object_id,)),
                         Step(0, "robot2", "GoToObject", (pot.object_id,)),
                         Step(1, "robot1", "PickupObject", (pot.object_id,)),
                         Step(1, "robot2", "PickupObject", (pot.object_id,))))
    scene = load_scene("kitchen")
    for plan in (alone, together):
        result = execute(plan, ThorSim(agent_count=2), scene, weak)
        assert replay_mismatches(plan, scene, weak, True, result) == []
    refused = plan_document(alone, weak, "kitchen", expand(alone, scene, weak))["steps"][1]
    assert "weighs" in refused["refused"]
    joint = plan_document(together, weak, "kitchen", expand(together, scene, weak))["steps"][3]
    assert joint["joint_lead"] == "robot1"


def test_a_built_in_scene_says_it_cannot_run_on_real_ai2thor() -> None:
    document, script, _ = _kitchen_run((Step(0, "robot1", "SwitchOff", ("LightSwitch",)),))
    assert document["ithor"] is False
    assert "cannot run on real AI2-THOR" in script.split('"""')[1]
    with pytest.raises(SimulatorError, match="real AI2-THOR does not have"):
        replay_plan_script(script, args=())
