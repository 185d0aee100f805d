"""Tidy-up (issue 11): devices switched off, receptacles closed, instruments put back - never against a goal."""

from __future__ import annotations

import json
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest

from scaleplan.cli.main import main
from scaleplan.pipeline.outcome import Mode, PlanOutcome
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction


def run(instruction: str, **options: Any) -> PlanOutcome:
    outcome, _ = plan_instruction(PlanRequest(instruction, execute=True, **options))
    assert outcome.failure is None, outcome.failure
    return outcome


def final(outcome: PlanOutcome, object_type: str) -> Mapping[str, Any]:
    assert outcome.execution is not None
    return next(o for o in outcome.execution.final_objects if o["objectType"] == object_type)


@pytest.mark.parametrize(("instruction", "device", "key"), [
    ("Microwave the potato", "Microwave", "isToggled"),
    ("Fill the mug with water", "Faucet", "isToggled"),
    ("Put the apple in the fridge", "Fridge", "isOpen"),
    ("Toast a slice of bread", "Toaster", "isToggled"),
])
def test_what_the_plan_switched_on_or_opened_is_off_or_closed_at_the_end(instruction: str, device: str,
                                                                        key: str) -> None:
    untidy = run(instruction, tidy=False)
    assert final(untidy, device)[key], f"the untidied plan should leave the {device} {key}"
    tidy = run(instruction)
    assert not final(tidy, device)[key]
    assert tidy.tidy is not None and tidy.tidy.done and not tidy.tidy.left
    assert tidy.score is not None and tidy.score.complete  # the goals still hold (a heated potato stays hot)
    assert tidy.validation is not None and tidy.validation.valid


@pytest.mark.parametrize(("instruction", "device", "key"), [
    ("Turn on the faucet", "Faucet", "isToggled"),
    ("Leave the microwave on", "Microwave", "isToggled"),
    ("Don't close the fridge after putting the apple in it", "Fridge", "isOpen"),
])
def test_what_the_instruction_wants_on_or_open_stays_so(instruction: str, device: str, key: str) -> None:
    outcome = run(instruction)
    assert final(outcome, device)[key]
    assert outcome.score is not None and outcome.score.complete


def test_the_knife_goes_back_on_a_counter_not_the_floor_and_not_kept_in_hand() -> None:
    outcome = run("Slice the tomato, then put the slices on a plate")
    assert outcome.schedule is not None
    assert not [s for s in outcome.schedule.steps if s.skill in ("DropHandObject", "ThrowObject")]
    knife = final(outcome, "Knife")
    assert not knife["isPickedUp"] and [p.split("|")[0] for p in knife["parentReceptacles"]] == ["CounterTop"]
    assert outcome.score is not None and outcome.score.complete


def test_tidy_is_off_by_default_in_scale_plan_mode_and_can_be_asked_for() -> None:
    request = PlanRequest("Put the apple in the fridge", mode=Mode.SCALE_PLAN, execute=True)
    plain, _ = plan_instruction(request)
    assert plain.tidy is None and final(plain, "Fridge")["isOpen"]
    tidied, _ = plan_instruction(replace(request, tidy=True))
    assert tidied.tidy is not None and tidied.tidy.done == ("close the Fridge",)
    assert not final(tidied, "Fridge")["isOpen"]


def test_clean_up_runs_beside_the_task_when_a_robot_is_free() -> None:
    # robot1 puts the apple away; the fridge is closed in the step right after, not after the whole plan
    outcome = run("Put the apple in the fridge and switch off the light")
    untidy = run("Put the apple in the fridge and switch off the light", tidy=False)
    assert outcome.schedule is not None and untidy.schedule is not None
    assert outcome.schedule.makespan == untidy.schedule.makespan + 1
    assert [s.skill for s in outcome.schedule.steps][-1] == "CloseObject"


@pytest.mark.parametrize(("instruction", "scene"), [
    ("Put the apple in the fridge and switch off the light", "kitchen"),
    ("Give the mug in the sink a good scrub.", "FloorPlan10"),  # the filter kept no CloseObject, no switch-off
])
def test_the_saved_pddl_files_cover_the_tidied_plan(instruction: str, scene: str, tmp_path: Path,
                                                    capsys: pytest.CaptureFixture[str], request: Any) -> None:
    if scene.startswith("FloorPlan"):
        request.getfixturevalue("data_dir")
    assert main(["plan", instruction, "--scene", scene, "--out", str(tmp_path)]) == 0
    assert json.loads((tmp_path / "plan.json").read_text())["validation"]["valid"]
    capsys.readouterr()
    assert main(["validate", "--domain", str(tmp_path / "domain.pddl"), "--problem", str(tmp_path / "problem.pddl"),
                 "--plan", str(tmp_path / "plan.json")]) == 0
    assert "valid:" in capsys.readouterr().out
