"""The benchmark's methods, by name (a plain dict, like the planners' registry).

========================  =====  ===========================================================
method                    model  what
========================  =====  ===========================================================
``scale-plan``            opt.   the paper's method: action-graph filtering (mode ``graph``); with a model the
                                 model proposes, decomposes, allocates and integrates
``verified``              opt.   ours: ground-atom relevance filtering, deterministic merge, validation and repair
``no-ef``                 opt.   ablation: scale-plan without environment filtering
``no-ef+jtp``             yes    ablation: no filtering, decomposition and allocation in one model call (offline
                                 there are no model calls to join, so it would only repeat ``no-ef``)
``llm-sf``                yes    ablation: the model picks relevant objects (shallow filtering)
``offline-fd``            no     reference: the offline reasoner's goals (whatever ``--llm`` says) over the
                                 unfiltered problem, Fast Downward lama
``oracle-goals``          no     reference: the task's ground-truth goals straight to filtering and planning
                                 (the ceiling of every method: understanding taken out)
``llm-as-planner``        yes    baseline: the model writes multi-robot action sequences
``llm+p``                 yes    baseline: LLM+P, the model writes the whole PDDL problem from a text
                                 description of the scene, Fast Downward solves it
``llm+p-goal``            yes    ours, an extra: the model writes only the goal, the true scene fills the problem
``lamma-p-pddl``          yes    baseline: LaMMA-P, Fast Downward sub-plans combined in parallel by the model,
                                 executed as is
``lamma-p-corrected``     yes    baseline: LaMMA-P plus a model pass that corrects the plan
========================  =====  ===========================================================

A method that needs a model and is given ``--llm offline`` is not run: its row says
``needs-model``. The baselines live in :mod:`scaleplan.bench.baselines` (``BASELINES``);
they return a schedule, which the method executes in ThorSim and scores here.

>>> sorted(m for m in METHODS if not METHODS[m].needs_model)
['no-ef', 'offline-fd', 'oracle-goals', 'scale-plan', 'verified']
"""

from __future__ import annotations

import importlib
import json
import time
from collections.abc import Callable
from dataclasses import dataclass, replace
from functools import partial
from typing import Any

from scaleplan.bench.datasets import BenchmarkTask
from scaleplan.bench.jobs import JobKey, JobResult
from scaleplan.bench.results import result_from_outcome
from scaleplan.errors import InputError
from scaleplan.pipeline.outcome import Mode, PlanOutcome, Stage
from scaleplan.pipeline.request import Filtering, PlanRequest
from scaleplan.robots import Team
from scaleplan.schedule import Schedule
from scaleplan.world.scene import Scene


@dataclass(frozen=True)
class JobContext:
    """What a method runs against: the job key, the (cluttered) scene and the team, the model settings."""

    key: JobKey
    scene: Scene
    team: Team
    llm: str = "offline"
    base_url: str | None = None
    use_cache: bool = True
    planner_timeout: float = 30.0
    llm_timeout: float = 60.0


@dataclass(frozen=True)
class Method:
    """A benchmark method: ``run(task, context)`` plans, executes in ThorSim and scores one task."""

    name: str
    needs_model: bool
    kind: str  # "scale-plan", "ablation", "baseline" or "reference" (which report table it belongs to)
    description: str
    run: Callable[[BenchmarkTask, JobContext], JobResult]


def _pipeline(
    task: BenchmarkTask,
    context: JobContext,
    *,
    mode: Mode,
    filtering: Filtering | None = None,
    joint: bool = False,
    planner: str = "builtin",
    offline: bool = False,
    oracle: bool = False,
) -> JobResult:
    from scaleplan.pipeline.run import plan_instruction  # the pipeline is heavy; import it in the worker

    request = PlanRequest(
        instruction=task.instruction,
        scene=context.scene,
        robots=context.team,
        llm="offline" if offline else context.llm,
        base_url=context.base_url,
        mode=mode,
        planner=planner,
        execute=True,
        use_cache=context.use_cache,
        llm_timeout=context.llm_timeout,
        goals=task.goals,
        filtering=filtering,
        joint_decompose_allocate=joint,
        planner_timeout=context.planner_timeout,
        oracle_goals=oracle,
    )
    outcome, artefacts = plan_instruction(request)
    return result_from_outcome(context.key, task, outcome, artefacts)


BASELINES_MODULE = "scaleplan.bench.baselines"


def baseline_function(name: str) -> Callable[..., Any]:
    """The baseline ``name`` of :data:`scaleplan.bench.baselines.BASELINES`, or an error saying it is missing."""
    try:
        module = importlib.import_module(BASELINES_MODULE)
    except ModuleNotFoundError as exc:
        if exc.name != BASELINES_MODULE:
            raise
        raise InputError(f"baseline {name!r} is not available: {BASELINES_MODULE} is not installed") from None
    function = getattr(module, "BASELINES", {}).get(name)
    if function is None:
        raise InputError(f"baseline {name!r} is not available: {BASELINES_MODULE}.BASELINES has no {name!r}")
    return function


def _schedule_json(schedule: Schedule) -> str:
    steps = [{"time": s.time, "robot": s.robot, "skill": s.skill, "args": list(s.args)} for s in schedule.steps]
    return json.dumps({"makespan": schedule.makespan, "steps": steps}, indent=2, sort_keys=True) + "\n"


def _baseline(task: BenchmarkTask, context: JobContext, *, name: str) -> JobResult:
    """Run a baseline (it plans over the full scene), then execute its schedule in ThorSim and score it."""
    from scaleplan.llm import CallLog, make_model
    from scaleplan.scoring.metrics import score_task
    from scaleplan.sim.executor import execute
    from scaleplan.sim.thorsim import ThorSim

    function = baseline_function(name)
    model = make_model(context.llm, base_url=context.base_url, timeout_s=context.llm_timeout,
                       no_cache=not context.use_cache)
    log = CallLog()
    start = time.perf_counter()
    made = function(task.instruction, context.scene, context.team, model, log,
                    planner_timeout=context.planner_timeout)
    seconds = {Stage.PLAN.value: time.perf_counter() - start}
    outcome = PlanOutcome(task.instruction, context.scene.name, Mode.SCALE_PLAN, failure=made.failure,
                          schedule=made.schedule, model_seconds=made.model_seconds)
    artefacts = {"calls.jsonl": log.to_jsonl()}
    if made.schedule is not None:
        artefacts["plan.json"] = _schedule_json(made.schedule)
        sim = ThorSim(agent_count=len(context.team), seed=context.key.seed)
        start = time.perf_counter()
        try:
            execution = execute(made.schedule, sim, context.scene, context.team)
        finally:
            sim.close()
        seconds[Stage.EXECUTE.value] = time.perf_counter() - start
        score = score_task(task.goals, execution.final_objects, execution.cleaned)
        outcome = replace(outcome, execution=execution, score=score)
    outcome = replace(outcome, seconds=seconds)
    result = result_from_outcome(context.key, task, outcome, artefacts)
    return replace(result, object_ratio=made.object_ratio, action_ratio=made.action_ratio,
                   objects_total=len(context.scene.objects), objects_kept=len(context.scene.objects))


def _entry(name: str, needs_model: bool, kind: str, description: str, run: Callable[..., JobResult]) -> Method:
    return Method(name, needs_model, kind, description, run)


METHODS: dict[str, Method] = {
    m.name: m
    for m in (
        _entry("scale-plan", False, "scale-plan", "the paper's method: action-graph filtering, plans run as written",
               partial(_pipeline, mode=Mode.SCALE_PLAN)),
        _entry("verified", False, "scale-plan",
               "scale-plan with relevance filtering, the deterministic merge, validation and repair",
               partial(_pipeline, mode=Mode.VERIFIED)),
        _entry("no-ef+jtp", True, "ablation",
               "no-ef with decomposition and allocation in one model call (needs a model: offline it is no-ef)",
               partial(_pipeline, mode=Mode.SCALE_PLAN, filtering=Filtering.NONE, joint=True)),
        _entry("no-ef", False, "ablation", "scale-plan without filtering: the whole scene goes to every stage",
               partial(_pipeline, mode=Mode.SCALE_PLAN, filtering=Filtering.NONE)),
        _entry("llm-sf", True, "ablation", "scale-plan with the model, not the action graph, choosing the objects",
               partial(_pipeline, mode=Mode.SCALE_PLAN, filtering=Filtering.MODEL_SHALLOW)),
        _entry("offline-fd", False, "reference", "the reasoner's goals, unfiltered problem, Fast Downward",
               partial(_pipeline, mode=Mode.SCALE_PLAN, filtering=Filtering.NONE, planner="fd-lama", offline=True)),
        _entry("oracle-goals", False, "reference", "the task's own goal entries, then the offline pipeline: "
               "the ceiling of every method (understanding taken out)",
               partial(_pipeline, mode=Mode.VERIFIED, offline=True, oracle=True)),
        _entry("llm-as-planner", True, "baseline", "the model writes the schedule, given the domain",
               partial(_baseline, name="llm-as-planner")),
        _entry("llm+p", True, "baseline",
               "LLM+P: the model writes the whole PDDL problem from the domain and a text scene; Fast Downward",
               partial(_baseline, name="llm+p")),
        _entry("llm+p-goal", True, "baseline",
               "ours: LLM+P with only the goal model-written and the true scene filled in",
               partial(_baseline, name="llm+p-goal")),
        _entry("lamma-p-pddl", True, "baseline",
               "LaMMA-P: decompose, allocate, a PDDL problem per subtask, FD seq-opt-lmcut, the model combines",
               partial(_baseline, name="lamma-p-pddl")),
        _entry("lamma-p-corrected", True, "baseline", "LaMMA-P plus a correcting model pass",
               partial(_baseline, name="lamma-p-corrected")),
    )
}


def parse_methods(spec: str) -> tuple[str, ...]:
    """``"a,b"`` -> ("a", "b") in the order given; ``"all"`` -> every method; unknown names are an error."""
    names = tuple(METHODS) if spec.strip() == "all" else tuple(dict.fromkeys(p.strip() for p in spec.split(",")))
    unknown = [n for n in names if n not in METHODS]
    if unknown or not names:
        raise InputError(f"unknown method(s) {', '.join(unknown) or '(none given)'}; choose from {', '.join(METHODS)}")
    return names
