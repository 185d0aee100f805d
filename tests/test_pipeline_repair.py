"""The paper's two failure cases: a model leaves out a precondition step; verified mode repairs it, scale-plan doesn't.

The scripted answers (tests/fixtures/scripted/) are the model's: a decomposition that
puts the plunger into a closed cabinet, and one that picks up the lettuce slices with
the knife still in hand.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from scaleplan.llm.scripted import ScriptedModel
from scaleplan.pipeline.outcome import Mode
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction

FIXTURES = Path(__file__).parent / "fixtures" / "scripted"
CASES = [
    ("plunger_cabinet_light.json", "openobject", "cabinet"),
    ("sliced_lettuce_microwave.json", "putobject", "knife"),  # put down (a knife is never dropped to the floor)
]


def request(fixture: str, mode: Mode) -> tuple[PlanRequest, ScriptedModel]:
    task = json.loads((FIXTURES / fixture).read_text())["_task"][0]
    return (PlanRequest(task["instruction"], scene=task["scene"], mode=mode, execute=True),
            ScriptedModel.from_file(FIXTURES / fixture))


@pytest.mark.parametrize(("fixture", "inserted", "on"), CASES)
def test_verified_mode_inserts_the_missing_step_and_the_task_succeeds(fixture: str, inserted: str, on: str) -> None:
    plan_request, model = request(fixture, Mode.VERIFIED)
    outcome, artefacts = plan_instruction(plan_request, model=model)
    assert outcome.failure is None, outcome.failure
    assert outcome.repairs, "the model's plan should have needed a repair"
    added = [a for r in outcome.repairs for a in r.inserted]
    assert any(a.name.startswith(inserted) and any(x.startswith(on) for x in a.args) for a in added), added
    assert outcome.validation is not None and outcome.validation.valid
    assert outcome.execution is not None and outcome.execution.first_failure is None
    assert outcome.score is not None and outcome.score.complete
    assert len(artefacts["calls.jsonl"].splitlines()) >= 3  # propose, decompose, allocate were asked


def test_the_knife_put_down_on_the_plate_goes_back_on_the_counter_before_the_plate_is_moved() -> None:
    plan_request, model = request("sliced_lettuce_microwave.json", Mode.VERIFIED)
    outcome, _ = plan_instruction(plan_request, model=model)
    assert outcome.tidy is not None and "put the Knife back on the CounterTop_1" in outcome.tidy.done
    assert outcome.execution is not None and outcome.score is not None and outcome.score.complete
    knife = next(o for o in outcome.execution.final_objects if o["objectType"] == "Knife")
    assert [p.split("|")[0] for p in knife["parentReceptacles"] or ()] == ["CounterTop"]  # not in the microwave


@pytest.mark.parametrize(("fixture", "inserted", "on"), CASES)
def test_scale_plan_mode_runs_the_flawed_plan_as_written(fixture: str, inserted: str, on: str) -> None:
    plan_request, model = request(fixture, Mode.SCALE_PLAN)
    outcome, _ = plan_instruction(plan_request, model=model)
    assert not outcome.repairs
    assert outcome.validation is not None and not outcome.validation.valid
    assert outcome.failure is None  # the paper's method does not stop at an invalid plan: it runs it
    assert outcome.execution is not None and outcome.execution.first_failure is not None
    assert outcome.score is not None and not outcome.score.complete


def _stages(artefacts: dict[str, str]) -> list[str]:
    return [json.loads(line)["stage"] for line in artefacts["calls.jsonl"].splitlines()]


@pytest.mark.parametrize(("fixture", "inserted", "on"), CASES)
def test_scale_plan_asks_the_model_to_integrate_and_verified_merges_itself(fixture: str, inserted: str,
                                                                          on: str) -> None:
    plan_request, model = request(fixture, Mode.SCALE_PLAN)
    _, artefacts = plan_instruction(plan_request, model=model)
    assert _stages(artefacts) == ["propose", "decompose", "allocate", "integrate"]
    plan_request, model = request(fixture, Mode.VERIFIED)
    _, artefacts = plan_instruction(plan_request, model=model)
    assert "integrate" not in _stages(artefacts)


def test_a_model_integration_that_fails_its_checks_falls_back_to_the_deterministic_merge() -> None:
    fixture = "plunger_cabinet_light.json"
    script = json.loads((FIXTURES / fixture).read_text())
    bad = {"schedule": [{"time": 0, "robot": "robot1", "skill": "GoToObject", "args": ["Banana"]}]}
    script["integrate"] = [bad, bad]  # the answer and its repair round both name an object not in the scene
    plan_request, _ = request(fixture, Mode.SCALE_PLAN)
    outcome, artefacts = plan_instruction(plan_request, model=ScriptedModel(script))
    assert _stages(artefacts).count("integrate") == 2
    assert any("merged deterministically" in note for note in outcome.notes), outcome.notes
    assert outcome.timed_plan  # the merged plan still runs (and, as written, fails at the closed cabinet)
    assert outcome.execution is not None and outcome.execution.first_failure is not None
