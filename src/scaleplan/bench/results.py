"""Turn what a method produced (a :class:`PlanOutcome` and its artefacts) into a :class:`JobResult`.

Planning time is every stage but ``execute`` and ``score``; model time is the
outcome's ``model_seconds``; compute time is the rest of planning time. A job with
no execution has ER 0 (nothing of its plan ran). The failure cause follows the
first thing that went wrong (see :func:`failure_cause`).
"""

from __future__ import annotations

import json
from collections.abc import Mapping

from scaleplan.bench.datasets import BenchmarkTask
from scaleplan.bench.jobs import Cause, JobKey, JobResult, JobStatus
from scaleplan.pipeline.outcome import FailureReason, PlanOutcome, Stage
from scaleplan.pipeline.report import trace_jsonl
from scaleplan.scoring.metrics import TaskScore, score_task
from scaleplan.scoring.understanding import understanding
from scaleplan.sim.executor import ExecutionResult, SkillRecord

NOT_PLANNING = frozenset({Stage.EXECUTE.value, Stage.SCORE.value})

#: Fragments of simulator/skill errors that mean a state precondition did not hold (not a wrong object or skill).
PRECONDITION_WORDS: tuple[str, ...] = (
    "hand has something",
    "isn't holding",
    "is closed",
    "must be off",
    "must be closed",
    "already",
    "nothing in hand",
    "held by another",
    "while it is being held",
    "holds nothing",
    "holds ",
    "throw nothing",
    "precondition",
    "not open",
)


#: Fragments of stage failure messages that mean a planner or the grounding ran out of time.
TIMEOUT_WORDS: tuple[str, ...] = ("did not finish before the deadline", "timed out", "ran out of time")


def is_precondition_error(message: str) -> bool:
    """Whether a simulator or validator message says a state precondition was unmet.

    >>> is_precondition_error("Target openable Receptacle is CLOSED, can't place if target is not open!")
    True
    >>> is_precondition_error("Object ID appears to be invalid.")
    False
    """
    text = message.lower()
    return any(word in text for word in PRECONDITION_WORDS)


def failure_cause(outcome: PlanOutcome, score: TaskScore | None, execution: ExecutionResult | None) -> Cause:
    """Why a job did not complete.

    Impossible in the simulator (no robot could reach a goal in AI2-THOR, :mod:`scaleplan.pipeline.explain`),
    timeout (a planner ran out of time), grounding (propose/filter, ungrounded words, or a clean
    run that met the wrong goals), missing precondition (no plan for a subtask, the validator or
    the simulator said a precondition was unmet), allocation (allocate/integrate, or no robot can
    do a subtask that has a plan), execution (the simulator refused a step for another reason).
    """
    if score is not None and score.complete and outcome.failure is None:
        return Cause.NONE
    failure = outcome.failure
    if failure is not None:
        if failure.reason is FailureReason.IMPOSSIBLE_IN_SIMULATOR:
            return Cause.IMPOSSIBLE
        if failure.reason is FailureReason.BEYOND_THE_TEAM:
            return Cause.ALLOCATION
        if any(w in failure.message for w in TIMEOUT_WORDS):
            return Cause.TIMEOUT  # a planner (or grounding) ran out of time: says nothing about the task
        if failure.stage in (Stage.PROPOSE, Stage.FILTER):
            return Cause.GROUNDING
        if failure.stage in (Stage.ALLOCATE, Stage.INTEGRATE):
            return Cause.ALLOCATION
        if failure.stage in (Stage.DECOMPOSE, Stage.VALIDATE, Stage.PLAN):
            text = failure.message.lower()
            if "no robot" in text and not any(w in text for w in ("no action can make", "no plan exists")):
                return Cause.ALLOCATION  # the team lacks the skills or strength, the plan itself exists
            return Cause.MISSING_PRECONDITION
        if failure.stage is Stage.EXECUTE and is_precondition_error(failure.message):
            return Cause.MISSING_PRECONDITION
        return Cause.EXECUTION
    if outcome.proposal is not None and outcome.proposal.ungrounded:
        return Cause.GROUNDING
    first = execution.first_failure if execution is not None else None
    if first is not None:
        return Cause.MISSING_PRECONDITION if is_precondition_error(first.error) else Cause.EXECUTION
    return Cause.GROUNDING


def describe_record(record: SkillRecord) -> str:
    return f"{record.step}: {record.error}" if record.error else str(record.step)


def call_totals(calls_jsonl: str) -> tuple[int, int, int]:
    """(calls, prompt tokens, completion tokens) of a ``calls.jsonl`` text."""
    calls = prompt = completion = 0
    for line in calls_jsonl.splitlines():
        if not line.strip():
            continue
        record = json.loads(line)
        calls += 1
        prompt += int(record.get("prompt_tokens", 0))
        completion += int(record.get("completion_tokens", 0))
    return calls, prompt, completion


def result_from_outcome(
    key: JobKey, task: BenchmarkTask, outcome: PlanOutcome, artefacts: Mapping[str, str]
) -> JobResult:
    """The job's row: scores, timings, model use, filtering ratios, makespan, repairs, and its log files."""
    execution = outcome.execution
    score = outcome.score
    if score is None and execution is not None:
        score = score_task(task.goals, execution.final_objects, execution.cleaned)
    status = JobStatus.STAGE_FAILED if outcome.failure is not None else JobStatus.RAN
    seconds = {(k.value if isinstance(k, Stage) else str(k)): float(v) for k, v in outcome.seconds.items()}
    planning = sum(v for k, v in seconds.items() if k not in NOT_PLANNING)
    model = float(outcome.model_seconds)
    calls, prompt, completion = call_totals(artefacts.get("calls.jsonl", ""))
    logs = dict(artefacts)
    first = execution.first_failure if execution is not None else None
    if execution is not None:
        logs["trace.jsonl"] = trace_jsonl(execution)
    failure_text = ""
    if outcome.failure is not None:
        failure_text = f"{outcome.failure.stage.value}: {outcome.failure.message}"
    elif first is not None:
        failure_text = describe_record(first)
    if failure_text:
        logs["first_failure.txt"] = failure_text + "\n"
    filtered = outcome.filtered
    schedule = outcome.schedule
    proposal = outcome.proposal
    read = understanding(proposal.goals, task.goals) if proposal is not None else None
    return JobResult(
        key=key,
        status=status,
        category=task.category,
        floor_plan=task.floor_plan,
        complete=bool(score is not None and score.complete and status is JobStatus.RAN),
        gcr=score.gcr if score is not None else 0.0,
        er=execution.executability if execution is not None else 0.0,
        goals=len(task.goals),
        unmet=tuple(str(e) for e in (score.unmet if score is not None else task.goals)),
        cause=failure_cause(outcome, score, execution),
        failure_stage=outcome.failure.stage.value if outcome.failure is not None else "",
        failure_message=outcome.failure.message if outcome.failure is not None else "",
        first_failure=describe_record(first) if first is not None else "",
        kind=task.kind,
        goals_predicted=read.predicted if read is not None else None,
        goals_matched=read.matched if read is not None else None,
        partial=bool(proposal is not None and proposal.ungrounded),
        planning_seconds=planning,
        model_seconds=model,
        compute_seconds=max(planning - model, 0.0),
        execution_seconds=seconds.get(Stage.EXECUTE.value, 0.0),
        stage_seconds=seconds,
        model_calls=calls,
        prompt_tokens=prompt,
        completion_tokens=completion,
        objects_total=filtered.full_object_count if filtered is not None else 0,
        objects_kept=len(filtered.relevant_objects) if filtered is not None else 0,
        object_ratio=filtered.object_ratio if filtered is not None else None,
        action_ratio=filtered.action_ratio if filtered is not None else None,
        makespan=schedule.makespan if schedule is not None else None,
        robots_used=len(schedule.robots) if schedule is not None else None,
        repairs=len(outcome.repairs),
        steps=len(schedule.steps) if schedule is not None else 0,
        artefacts=logs,
    )
