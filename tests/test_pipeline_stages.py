"""The orchestrator: the stage table (which implementation each backend and mode runs) and StageFailed recording.

Each stage returns its value or raises StageFailed; whatever stage fails, the outcome names that stage and
why, keeps what the earlier stages (and the failing one) produced, and the benchmark row and the CLI exit
code follow from it.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest

from scaleplan.bench.datasets import BenchmarkTask
from scaleplan.bench.jobs import Cause, JobKey, JobStatus
from scaleplan.bench.results import result_from_outcome
from scaleplan.cli.plan import exit_code
from scaleplan.errors import InputError, PlanningError
from scaleplan.llm.scripted import ScriptedModel
from scaleplan.pipeline import run as run_module
from scaleplan.pipeline import translate
from scaleplan.pipeline.integrate import Integration
from scaleplan.pipeline.outcome import Mode, PlanOutcome, Proposal, Stage, StageFailed
from scaleplan.pipeline.request import Filtering, PlanRequest
from scaleplan.pipeline.run import STAGES, plan_instruction, stages_for
from scaleplan.robots import Robot
from scaleplan.task import GoalEntry, GoalState, TerminalAction

FIXTURES = Path(__file__).parent / "fixtures"
LIGHT_SCRIPT = FIXTURES / "bench" / "light-script.json"
PLUNGER = FIXTURES / "scripted" / "plunger_cabinet_light.json"
TASK = "Put the apple in the fridge and switch off the light"


def _stages_called(artefacts: dict[str, str]) -> list[str]:
    return [json.loads(line)["stage"] for line in artefacts["calls.jsonl"].splitlines()]


# -- the stage table ----------------------------------------------------------------------------------------

def test_the_table_has_one_row_per_backend_and_mode() -> None:
    assert set(STAGES) == {(backend, mode) for backend in ("offline", "model") for mode in Mode}


@pytest.mark.parametrize("mode", list(Mode))
def test_the_offline_and_model_rows_differ_where_the_module_docstring_says(mode: Mode) -> None:
    offline, model = STAGES["offline", mode], STAGES["model", mode]
    assert offline.propose is not model.propose and offline.decompose is not model.decompose
    assert offline.scoped and not model.scoped  # the planner's sub-plans need only the task's destinations
    assert offline.validate is model.validate and offline.execute is model.execute  # both depend on the mode only
    # offline the merge must place every subtask; a model's sub-plans it cannot place are left to the repair
    # (verified) or to the model's own integration (scale-plan, the paper's combiner)
    assert offline.integrate is STAGES["offline", Mode.VERIFIED].integrate and offline.integrate is not model.integrate
    assert STAGES["model", Mode.VERIFIED].integrate is not STAGES["model", Mode.SCALE_PLAN].integrate
    assert STAGES["offline", mode].validate is not STAGES["offline", next(m for m in Mode if m is not mode)].validate


def test_a_run_is_given_the_row_of_its_backend_and_mode() -> None:
    for (backend, mode), row in STAGES.items():
        assert stages_for(PlanRequest(TASK, mode=mode), offline=backend == "offline") is row
    oracle = stages_for(PlanRequest(TASK, oracle_goals=True), offline=True)
    assert oracle.propose is not STAGES["offline", Mode.VERIFIED].propose
    assert oracle.decompose is STAGES["offline", Mode.VERIFIED].decompose


#: Per row of the table, the model calls a run makes (offline: none).
CALLS = {
    ("offline", Mode.VERIFIED): [],
    ("offline", Mode.SCALE_PLAN): [],
    ("model", Mode.VERIFIED): ["propose", "decompose", "allocate"],
    ("model", Mode.SCALE_PLAN): ["propose", "decompose", "allocate", "integrate"],
}


@pytest.mark.parametrize("row", list(STAGES), ids=lambda r: f"{r[0]}-{r[1].value}")
def test_every_row_of_the_table_plans_and_runs(row: tuple[str, Mode]) -> None:
    backend, mode = row
    model = ScriptedModel.from_file(LIGHT_SCRIPT) if backend == "model" else None
    outcome, artefacts = plan_instruction(PlanRequest("Switch off the light", mode=mode, execute=True), model=model)
    assert outcome.failure is None, outcome.failure
    assert outcome.score is not None and outcome.score.complete
    assert _stages_called(artefacts) == CALLS[row]
    assert set(outcome.seconds) >= {"propose", "filter", "decompose", "allocate", "integrate", "validate",
                                    "translate", "execute", "score"}
    # a planner's sub-plans are recorded as artefacts; so are the model's when they are merged deterministically
    merged = row != ("model", Mode.SCALE_PLAN)
    assert ("subtask-s1.plan" in artefacts) == merged, sorted(artefacts)


def test_oracle_goals_replace_proposing_even_with_a_model() -> None:
    goals = (GoalEntry("LightSwitch", (), GoalState.OFF),)
    request = PlanRequest("anything at all", goals=goals, oracle_goals=True, execute=True)
    outcome, artefacts = plan_instruction(request, model=ScriptedModel.from_file(LIGHT_SCRIPT))
    assert outcome.failure is None and outcome.score is not None and outcome.score.complete
    assert _stages_called(artefacts) == ["decompose", "allocate"]  # no propose call: the goals were given
    assert outcome.notes[0].startswith("goals given (oracle-goals)")


# -- StageFailed recording ----------------------------------------------------------------------------------

def _raising(error: Exception) -> Callable[..., None]:
    def fails(*args: object, **kwargs: object) -> None:
        raise error

    return fails


def _bench_row(outcome: PlanOutcome, artefacts: dict[str, str]) -> Any:
    task = BenchmarkTask("t1", "kitchen", "simple", outcome.instruction, (), (), "tests", 1)
    return result_from_outcome(JobKey("t1", "verified", 0, 0, "offline"), task, outcome, artefacts)


def _assert_recorded(outcome: PlanOutcome, artefacts: dict[str, str], stage: Stage, words: str, cause: Cause) -> None:
    assert outcome.failure is not None and outcome.failure.stage is stage, outcome.failure
    assert words in outcome.failure.message, outcome.failure.message
    assert exit_code(outcome) == 3
    assert "calls.jsonl" in artefacts and dict(outcome.artefacts) == artefacts
    row = _bench_row(outcome, artefacts)
    assert row.status is JobStatus.STAGE_FAILED and row.failure_stage == stage.value
    assert row.failure_message == outcome.failure.message and row.cause is cause


def test_a_propose_failure_is_recorded() -> None:
    outcome, artefacts = plan_instruction(PlanRequest("Blorp the zingle"))
    _assert_recorded(outcome, artefacts, Stage.PROPOSE, "no goal could be read", Cause.GROUNDING)
    assert outcome.proposal is not None and outcome.filtered is None


def test_a_model_propose_failure_is_recorded() -> None:
    model = ScriptedModel({"propose": ["I cannot help with that."] * 2})
    outcome, artefacts = plan_instruction(PlanRequest(TASK), model=model)
    _assert_recorded(outcome, artefacts, Stage.PROPOSE, "still wrong after repair", Cause.GROUNDING)
    assert outcome.proposal is None and _stages_called(artefacts) == ["propose", "propose"]


def test_a_grounding_failure_is_a_filter_failure() -> None:
    unicorn = Proposal((), (TerminalAction.parse("PutObject(Unicorn, Fridge)"),))
    outcome, artefacts = plan_instruction(PlanRequest("x"), proposal=unicorn)
    _assert_recorded(outcome, artefacts, Stage.FILTER, "nothing in the instruction could be grounded",
                     Cause.GROUNDING)
    assert outcome.proposal is unicorn and "problem.pddl" not in artefacts


def test_a_filtering_error_is_a_filter_failure(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(run_module, "filter_task", _raising(InputError("the closure found no action for PutObject")))
    outcome, artefacts = plan_instruction(PlanRequest(TASK))
    _assert_recorded(outcome, artefacts, Stage.FILTER, "the closure found no action", Cause.GROUNDING)
    assert outcome.proposal is not None and outcome.filtered is None and outcome.subtasks == ()


def test_shallow_filtering_without_a_model_is_a_filter_failure() -> None:
    outcome, artefacts = plan_instruction(PlanRequest(TASK, filtering=Filtering.MODEL_SHALLOW))
    _assert_recorded(outcome, artefacts, Stage.FILTER, "needs a model", Cause.GROUNDING)


def test_a_decompose_failure_keeps_the_subtasks() -> None:
    solo = (Robot("solo", frozenset({"GoToObject", "SwitchOn", "SwitchOff"})),)
    outcome, artefacts = plan_instruction(PlanRequest(TASK, robots=solo))
    _assert_recorded(outcome, artefacts, Stage.DECOMPOSE, "no robot or pair of robots can do s1",
                     Cause.ALLOCATION)  # the team lacks the skills (pipeline/explain.py), the plan itself exists
    assert outcome.failure is not None and "no robot on this team can PickupObject or PutObject " \
        "(solo: GoToObject, SwitchOn, SwitchOff)" in outcome.failure.message
    assert len(outcome.subtasks) == 2 and not outcome.subtask_options  # what the stage had, recorded
    assert outcome.filtered is not None and "problem.pddl" in artefacts


def test_a_decompose_error_is_a_decompose_failure(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(run_module, "decompose_offline", _raising(InputError("s1 names an object the problem lacks")))
    outcome, artefacts = plan_instruction(PlanRequest(TASK))
    _assert_recorded(outcome, artefacts, Stage.DECOMPOSE, "names an object", Cause.MISSING_PRECONDITION)
    assert outcome.subtasks == ()


def test_an_allocation_failure_keeps_the_options(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(run_module, "allocate", _raising(PlanningError("no schedule fits the dependencies")))
    outcome, artefacts = plan_instruction(PlanRequest(TASK))
    _assert_recorded(outcome, artefacts, Stage.ALLOCATE, "no schedule fits", Cause.ALLOCATION)
    assert set(outcome.subtask_options) == {s.id for s in outcome.subtasks} and outcome.allocation is None


def test_an_integration_failure_is_recorded(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(run_module, "integrate", lambda *args: Integration((), ("s1 (the apple) has no robot",)))
    outcome, artefacts = plan_instruction(PlanRequest(TASK, mode=Mode.SCALE_PLAN))
    _assert_recorded(outcome, artefacts, Stage.INTEGRATE, "s1 (the apple) has no robot", Cause.ALLOCATION)
    assert outcome.allocation is not None and outcome.timed_plan == ()


def test_a_model_integration_that_falls_back_and_fails_keeps_its_note(monkeypatch: pytest.MonkeyPatch) -> None:
    script = json.loads(LIGHT_SCRIPT.read_text())
    script["integrate"] = ["not a schedule"] * 2
    monkeypatch.setattr(run_module, "integrate", lambda *args: Integration((), ("s1 has no robot",)))
    outcome, artefacts = plan_instruction(PlanRequest("Switch off the light", mode=Mode.SCALE_PLAN),
                                          model=ScriptedModel(script))
    _assert_recorded(outcome, artefacts, Stage.INTEGRATE, "s1 has no robot", Cause.ALLOCATION)
    assert any("the model's integration was not usable" in note for note in outcome.notes), outcome.notes


def test_a_plan_still_invalid_after_repair_is_a_validate_failure() -> None:
    task = json.loads(PLUNGER.read_text())["_task"][0]
    request = PlanRequest(task["instruction"], scene=task["scene"], max_repairs=0)  # the model's flaw stays
    outcome, artefacts = plan_instruction(request, model=ScriptedModel.from_file(PLUNGER))
    _assert_recorded(outcome, artefacts, Stage.VALIDATE, "still invalid after repair", Cause.MISSING_PRECONDITION)
    assert outcome.validation is not None and not outcome.validation.valid
    assert outcome.timed_plan and outcome.repairs == () and outcome.schedule is None


def test_a_translation_failure_keeps_the_schedule(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(translate, "translate", _raising(InputError("robot1 has no skill PutObject")))
    outcome, artefacts = plan_instruction(PlanRequest(TASK, execute=True))
    _assert_recorded(outcome, artefacts, Stage.TRANSLATE, "no skill PutObject", Cause.EXECUTION)
    assert outcome.schedule is not None and outcome.step_subtasks and "plan.json" not in artefacts
    assert outcome.execution is None  # nothing runs after a failed stage


@pytest.mark.parametrize("row", list(STAGES), ids=lambda r: f"{r[0]}-{r[1].value}")
def test_whatever_a_stage_raises_is_recorded_with_what_it_had(monkeypatch: pytest.MonkeyPatch,
                                                              row: tuple[str, Mode]) -> None:
    def fails(*args: object) -> None:
        raise StageFailed(Stage.DECOMPOSE, "the stage could not go on", notes=("a note on the way",), subtasks=())

    monkeypatch.setattr(run_module, "STAGES", {**STAGES, row: replace(STAGES[row], decompose=fails)})
    backend, mode = row
    model = ScriptedModel.from_file(LIGHT_SCRIPT) if backend == "model" else None
    outcome, artefacts = plan_instruction(PlanRequest("Switch off the light", mode=mode), model=model)
    _assert_recorded(outcome, artefacts, Stage.DECOMPOSE, "the stage could not go on", Cause.MISSING_PRECONDITION)
    assert outcome.notes[-1] == "a note on the way" and outcome.filtered is not None
    assert set(outcome.seconds) == {"propose", "filter", "decompose"}  # the failed stage's time is counted
