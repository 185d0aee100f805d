"""The run's report.html without a browser: a failed step is marked, the goal checklist says what is unmet,
subtasks get brackets and a subtask waiting for another robot's gets an arrow."""

from __future__ import annotations

import json
from pathlib import Path

from scaleplan.cli.main import main
from scaleplan.pages.plan_page import gantt_svg
from scaleplan.pddl.ground import GroundAction
from scaleplan.pipeline.allocate import Allocation, Option
from scaleplan.pipeline.outcome import Mode, PlanOutcome, Subtask, TimedAction
from scaleplan.schedule import Schedule, Step


def test_gantt_marks_failed_steps_subtasks_and_cross_lane_waits(tmp_path: Path) -> None:
    out = tmp_path / "out"
    assert main(["plan", "Put the apple in the fridge and switch off the light", "--execute", "--out", str(out)]) == 0
    plan = json.loads((out / "plan.json").read_text())
    plan["steps"] = [s for s in plan["steps"] if s["skill"] != "OpenObject"]
    broken = tmp_path / "broken.json"
    broken.write_text(json.dumps(plan))
    assert main(["execute", str(broken), "--out", str(tmp_path / "again")]) == 4
    page = (tmp_path / "again" / "report.html").read_text()
    assert page.count('class="step failed"') == 1 and "FAILED: PutObject" in page and "☒ Fridge contains Apple" in page
    assert "terminal actions" in page and "PutObject(Apple, Fridge), SwitchOff(LightSwitch)" in page
    assert page.count('class="subtask-span"') == 3  # the saved plan says which subtask each step serves (s1, s2, tidy)
    # robot2 waits for robot1's subtask: one arrow across the lanes, a bracket per subtask
    hand = (GroundAction("gotoobject", ("robot1", "apple_1")), GroundAction("pickupobject", ("robot1", "apple_1")))
    switch = GroundAction("switchoff", ("robot2", "lightswitch_1"))
    outcome = PlanOutcome(
        "x", "kitchen", Mode.VERIFIED,
        subtasks=(Subtask("s1", "pick", hand[1:], ()), Subtask("s2", "switch", (switch,), (), ("s1",))),
        allocation=Allocation({"s1": Option(("robot1",), 2), "s2": Option(("robot2",), 1)}, {"s1": 0, "s2": 2}, 3,
                              True),
        timed_plan=(TimedAction(0, hand[0], "s1"), TimedAction(1, hand[1], "s1"), TimedAction(2, switch, "s2")),
        step_subtasks=((0, "robot1", "s1"), (1, "robot1", "s1"), (2, "robot2", "s2")),
        schedule=Schedule((Step(0, "robot1", "GoToObject", ("Apple",)), Step(1, "robot1", "PickupObject", ("Apple",)),
                           Step(2, "robot2", "SwitchOff", ("LightSwitch",)))))
    picture = gantt_svg(outcome)
    assert picture.count('class="subtask-span"') == 2 and picture.count('class="dependency"') == 1
    assert "s2 waits for s1" in picture and picture.count('class="step"') == 3
