"""The Scale-Plan pipeline end to end: :func:`plan_instruction` reads like the paper's Fig. 3.

    instruction -> propose -> filter -> decompose -> allocate -> integrate
                -> validate/repair -> translate -> execute -> score

Each stage returns its value or raises :class:`~scaleplan.pipeline.outcome.StageFailed`;
:func:`plan_instruction` records either in the :class:`~scaleplan.pipeline.outcome.PlanOutcome`.
Which implementation a stage uses is chosen once per run, from :data:`STAGES`:

============================  ====================  =====================  ========================  ===========
backend, mode                 propose               decompose (+allocate)  integrate                 validate
============================  ====================  =====================  ========================  ===========
offline, verified             offline reasoner      planner per subtask    merge                     repair
offline, scale-plan           offline reasoner      planner per subtask    merge                     as written
model, verified               model                 model                  merge, repair after       repair
model, scale-plan             model                 model                  model (merge if unusable) as written
============================  ====================  =====================  ========================  ===========

``oracle_goals`` replaces proposing with the task's own goals; filtering is chosen by
the request's filtering (:data:`FILTERS`). With the offline reasoner the planner writes
every sub-plan; with a model the model writes them, ``verified`` mode validates and
repairs them before anything runs, ``scale-plan`` mode runs them as written (the paper's
method) and, in execution, does not recover from a failed step.
"""

from __future__ import annotations

import json
import re
import time
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, replace
from types import MappingProxyType
from typing import TYPE_CHECKING, Literal, ParamSpec, TypeVar

from scaleplan.domains import load_domain
from scaleplan.errors import InputError, PlanningError
from scaleplan.graph.filtering import FilteredProblem
from scaleplan.llm import CallLog, ChatModel, make_model
from scaleplan.pddl.ground import GroundAction, State
from scaleplan.pddl.model import Domain
from scaleplan.pddl.model import Literal as GoalLiteral
from scaleplan.pddl.write import domain_to_pddl, problem_to_pddl
from scaleplan.pipeline import translate
from scaleplan.pipeline.allocate import Allocation, AllocationTask, Option, allocate
from scaleplan.pipeline.decompose import decompose_offline
from scaleplan.pipeline.explain import beyond_the_simulator, beyond_the_team
from scaleplan.pipeline.integrate import ground_schedule, grounded_steps, integrate, step_subtasks, to_schedule
from scaleplan.pipeline.outcome import (
    ExecutionRepair,
    FailureReason,
    Mode,
    PlanOutcome,
    Proposal,
    Repair,
    Stage,
    StageFailed,
    StageFailure,
    Subtask,
    SubtaskPlan,
    TimedAction,
)
from scaleplan.pipeline.propose import propose_from_goals, propose_offline
from scaleplan.pipeline.recovery import recover
from scaleplan.pipeline.relevance import GroundedTask, filter_task, ground_proposal, keep_objects, unfiltered
from scaleplan.pipeline.repair import repair, validate
from scaleplan.pipeline.request import Filtering, PlanRequest
from scaleplan.pipeline.subplans import SubtaskSolver, restricted_problem
from scaleplan.pipeline.tidy import tidy_stage
from scaleplan.planners.fast_downward import sas_plan_text
from scaleplan.robots import Team, parse_team
from scaleplan.schedule import Schedule
from scaleplan.scoring.metrics import score_task
from scaleplan.sim.executor import execute
from scaleplan.sim.protocol import Simulator
from scaleplan.world.library import load_scene
from scaleplan.world.scene import Scene

if TYPE_CHECKING:
    from scaleplan.sim.executor import ExecutionResult
    from scaleplan.validator import ValidationResult

T = TypeVar("T")
P = ParamSpec("P")
Artefacts = dict[str, str]
Producer = Callable[[Subtask, tuple[str, ...], State], tuple[GroundAction, ...] | str]
"""A subtask's ground actions for the chosen robots from a state, or why there are none."""


def plan_instruction(request: PlanRequest, *, model: ChatModel | None = None,
                     simulator: Simulator | None = None, proposal: Proposal | None = None
                     ) -> tuple[PlanOutcome, Artefacts]:
    """Plan (and, if asked, execute and score) one instruction.

    Bad input (unknown scene, robots, planner) raises an InputError; a model server that
    cannot be reached raises a ModelError; everything else that fails is a recorded
    :class:`StageFailure` in the outcome. ``model`` and ``simulator`` override the
    request's ``llm`` and ``sim`` (tests, benchmarks); a given ``proposal`` replaces the propose
    stage (benchmarks that scale the number of goals). The artefacts are also the outcome's ``artefacts``.
    """
    job = _job(request, model)
    stages = stages_for(request, offline=job.model is None)
    run = _Run(request, job.scene, job.log)
    try:
        if proposal is None:
            proposal = run.stage(Stage.PROPOSE, stages.propose, job)
        run.record(proposal=proposal, notes=proposal.notes)
        _require_goals(proposal)
        grounded = run.stage(Stage.FILTER, _ground, job, proposal, scoped=stages.scoped)
        run.note(*grounded.notes)
        filtered = run.stage(Stage.FILTER, FILTERS[request.filtering_used], job, grounded, proposal)
        run.record(filtered=filtered)
        run.keep({"domain.pddl": domain_to_pddl(filtered.domain), "problem.pddl": problem_to_pddl(filtered.problem)})
        parts = run.stage(Stage.DECOMPOSE, stages.decompose, job, proposal, grounded, filtered)
        run.record(subtasks=parts.subtasks, subtask_options=MappingProxyType(parts.options))
        allocation = run.stage(Stage.ALLOCATE, _allocate, parts, job.team)
        run.record(allocation=allocation)
        parts = replace(parts, produce=_recorded(parts.produce, filtered, grounded, run.artefacts))
        integrated = run.stage(Stage.INTEGRATE, stages.integrate, job, parts, allocation, grounded, filtered)
        run.note(*integrated.notes)
        checked = run.stage(Stage.VALIDATE, stages.validate, job, parts, integrated.timed, grounded, filtered)
        if request.tidy_used and checked.validation.valid:
            checked = run.stage(Stage.VALIDATE, _tidy, job, run, checked, grounded, filtered, proposal)
        run.record(timed_plan=checked.timed, validation=checked.validation, repairs=checked.repairs)
        if checked.validation.valid and not checked.timed:
            run.note(_already_true(request, proposal))
        schedule = run.stage(Stage.TRANSLATE, to_schedule, grounded.hp, checked.timed)
        steps = step_subtasks(grounded.hp, checked.timed)
        run.record(schedule=schedule, step_subtasks=steps)
        files, calls = run.stage(Stage.TRANSLATE, _translate, job, proposal, checked, schedule, steps)
        run.keep(files)
        run.record(step_calls=calls)
        if request.execute:
            with _simulator(job, simulator) as sim:
                execution, fixes = run.stage(Stage.EXECUTE, stages.execute, job, sim, schedule)
            run.record(execution=execution, execution_repairs=fixes)
            goals = request.goals or proposal.goals
            if goals:
                run.record(score=run.stage(Stage.SCORE, score_task, goals, execution.final_objects, execution.cleaned))
    except StageFailed as failed:
        run.record(failure=failed.failure, **failed.had)
        run.note(*failed.notes)
    return run.finish(), run.artefacts


# -- the stage table ---------------------------------------------------------------------------------------

@dataclass(frozen=True)
class Job:
    """What every stage may read: the request, the scene and team, the domain, the model and its call log."""

    request: PlanRequest
    scene: Scene
    team: Team
    domain: Domain
    model: ChatModel | None
    log: CallLog


@dataclass(frozen=True)
class Decomposition:
    """The subtasks, who could do each (the allocation's choices), and how a subtask's actions are produced."""

    subtasks: tuple[Subtask, ...]
    options: Mapping[str, tuple[Option, ...]]
    produce: Producer
    plans: tuple[SubtaskPlan, ...] = ()
    """The sub-plans a model wrote (none when the planner writes them)."""


@dataclass(frozen=True)
class Integrated:
    """The integrate stage's time-indexed plan, and what it noted (a model's schedule it could not use)."""

    timed: tuple[TimedAction, ...]
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class Checked:
    """The validate stage's plan (repaired, or as written), the validator's verdict on it, and the repairs."""

    timed: tuple[TimedAction, ...]
    validation: ValidationResult
    repairs: tuple[Repair, ...] = ()


Executed = tuple["ExecutionResult", tuple[ExecutionRepair, ...]]
"""The execute stage's result, and the execution repairs made on the way (verified mode)."""


@dataclass(frozen=True)
class Stages:
    """One row of :data:`STAGES`: the implementation of each stage that differs between backends and modes."""

    propose: Callable[[Job], Proposal]
    scoped: bool
    """Grounding limits PutObject to the task's destinations: right when a planner writes every sub-plan."""
    decompose: Callable[[Job, Proposal, GroundedTask, FilteredProblem], Decomposition]
    integrate: Callable[[Job, Decomposition, Allocation, GroundedTask, FilteredProblem], Integrated]
    validate: Callable[[Job, Decomposition, tuple[TimedAction, ...], GroundedTask, FilteredProblem], Checked]
    execute: Callable[[Job, Simulator, Schedule], Executed]


Backend = Literal["offline", "model"]


def stages_for(request: PlanRequest, *, offline: bool) -> Stages:
    """The row of :data:`STAGES` for a run; ``oracle_goals`` replaces proposing with the task's own goals."""
    stages = STAGES["offline" if offline else "model", request.mode]
    return replace(stages, propose=_propose_from_goals) if request.oracle_goals else stages


# -- propose ----------------------------------------------------------------------------------------------

def _propose_offline(job: Job) -> Proposal:
    return propose_offline(job.request.instruction, job.scene)


def _propose_from_goals(job: Job) -> Proposal:
    return propose_from_goals(job.request.goals, job.scene)


def _propose_by_model(job: Job) -> Proposal:
    from scaleplan.pipeline import prompted

    return _unless_failed(prompted.propose(_model(job), job.log, job.request.instruction, job.domain, job.scene,
                                           force_action=job.request.force_action))


def _require_goals(proposal: Proposal) -> None:
    if not proposal.terminal_actions and not proposal.goals:
        if proposal.beyond_the_simulator and not proposal.ungrounded:
            raise StageFailed(Stage.PROPOSE, "; ".join(proposal.beyond_the_simulator),
                              reason=FailureReason.IMPOSSIBLE_IN_SIMULATOR)
        unknown = f" (not understood: {', '.join(proposal.ungrounded)})" if proposal.ungrounded else ""
        raise StageFailed(Stage.PROPOSE, f"no goal could be read from the instruction{unknown}")


# -- filter -----------------------------------------------------------------------------------------------

def _ground(job: Job, proposal: Proposal, *, scoped: bool) -> GroundedTask:
    with failing_as(Stage.FILTER, InputError):
        return ground_proposal(proposal, job.scene, job.team, force_action=job.request.force_action, scoped=scoped)


def _no_filtering(job: Job, grounded: GroundedTask, proposal: Proposal) -> FilteredProblem:
    return unfiltered(job.domain, grounded)


def _filter_by_closure(job: Job, grounded: GroundedTask, proposal: Proposal) -> FilteredProblem:
    with failing_as(Stage.FILTER, InputError):
        return filter_task(job.domain, grounded, mode=job.request.filtering_used.value)


def _filter_by_model(job: Job, grounded: GroundedTask, proposal: Proposal) -> FilteredProblem:
    if job.model is None:
        raise StageFailed(Stage.FILTER, "shallow filtering by a model needs a model (--llm openai:MODEL)")
    from scaleplan.pipeline import prompted

    chosen = prompted.shallow_filter(job.model, job.log, job.request.instruction, proposal, grounded.hp, job.scene)
    return keep_objects(job.domain, grounded, _unless_failed(chosen))


FILTERS: Mapping[Filtering, Callable[[Job, GroundedTask, Proposal], FilteredProblem]] = MappingProxyType({
    Filtering.GRAPH: _filter_by_closure,
    Filtering.RELEVANCE: _filter_by_closure,
    Filtering.NONE: _no_filtering,
    Filtering.MODEL_SHALLOW: _filter_by_model,
})
"""The filter stage by the request's filtering (the paper's, ours, and the ablations')."""


# -- decompose, allocate ----------------------------------------------------------------------------------

def _decompose_by_planner(job: Job, proposal: Proposal, grounded: GroundedTask,
                          filtered: FilteredProblem) -> Decomposition:
    request, hp = job.request, grounded.hp
    # one grounding of the filtered problem serves every subtask, robot and pair (robots masked)
    solver = SubtaskSolver(filtered.domain, filtered.problem, [hp.pddl_names[r.name] for r in job.team],
                           planner=request.planner, timeout=request.planner_timeout)
    with failing_as(Stage.DECOMPOSE, InputError):
        subtasks, options = decompose_offline(grounded, proposal, filtered, job.team, planner=request.planner,
                                              timeout=request.planner_timeout, solver=solver)
    stuck = [s for s in subtasks if not options[s.id].plans]
    if stuck:
        raise _no_plan(job, stuck, {s.id: options[s.id].failure for s in stuck}, subtasks)

    def produce(subtask: Subtask, robots: tuple[str, ...], state: State) -> tuple[GroundAction, ...] | str:
        result = solver.solve(state, [hp.pddl_names[r] for r in robots], subtask.goal)
        return result.plan if result.solved else result.message

    return Decomposition(subtasks, {s.id: options[s.id].options() for s in subtasks}, produce)


def _no_plan(job: Job, stuck: list[Subtask], why: Mapping[str, str], subtasks: tuple[Subtask, ...]) -> StageFailed:
    """Subtasks without a plan, said in the user's words when AI2-THOR itself or the team is the reason
    (:mod:`scaleplan.pipeline.explain`), else with the planner's message."""
    goal = tuple(dict.fromkeys(lit for s in stuck for lit in s.goal))
    force = job.request.force_action
    impossible = beyond_the_simulator(job.domain, job.scene, goal, force_action=force)
    if impossible:
        return StageFailed(Stage.DECOMPOSE, "; ".join(impossible), reason=FailureReason.IMPOSSIBLE_IN_SIMULATOR,
                           subtasks=subtasks)
    which = "; ".join(f"{s.id} ({s.description})" for s in stuck)
    lacking = beyond_the_team(job.domain, job.scene, job.team, goal, force_action=force)
    if lacking:
        return StageFailed(Stage.DECOMPOSE, f"no robot or pair of robots can do {which}: {'; '.join(lacking)}",
                           reason=FailureReason.BEYOND_THE_TEAM, subtasks=subtasks)
    said = "; ".join(f"{s.id} ({s.description}): {why[s.id]}" for s in stuck)
    return StageFailed(Stage.DECOMPOSE, "no robot or pair of robots can do " + said, subtasks=subtasks)


@contextmanager
def _impossible_first(job: Job, goal: tuple[GoalLiteral, ...]) -> Iterator[None]:
    """A stage failure whose cause is a goal AI2-THOR cannot reach says that instead (a model's answer about an
    impossible goal fails its checks, or its plan its validation, for reasons that hide the real one)."""
    try:
        yield
    except StageFailed as failed:
        impossible = beyond_the_simulator(job.domain, job.scene, goal, force_action=job.request.force_action)
        if not impossible:
            raise
        raise StageFailed(failed.stage, "; ".join(impossible), notes=failed.notes,
                          reason=FailureReason.IMPOSSIBLE_IN_SIMULATOR, **failed.had) from failed


def _decompose_by_model(job: Job, proposal: Proposal, grounded: GroundedTask,
                        filtered: FilteredProblem) -> Decomposition:
    from scaleplan.pipeline import prompted

    model, log, instruction, hp = _model(job), job.log, job.request.instruction, grounded.hp
    with _impossible_first(job, grounded.goal):
        if job.request.joint_decompose_allocate:
            made = prompted.decompose_and_allocate(model, log, instruction, proposal, filtered, hp, job.team)
            subtasks, plans = _unless_failed(made)
        else:
            subtasks, unallocated = _unless_failed(prompted.decompose(model, log, instruction, proposal, filtered,
                                                                      hp))
            plans = _unless_failed(prompted.allocate(model, log, subtasks, unallocated, job.team, filtered, hp))
    by_id = {p.subtask: p for p in plans}
    options = {s.id: (Option(by_id[s.id].robots, len(by_id[s.id].steps)),) for s in subtasks
               if s.id in by_id and by_id[s.id].robots}

    def produce(subtask: Subtask, robots: tuple[str, ...], state: State) -> tuple[GroundAction, ...] | str:
        plan = by_id.get(subtask.id)
        if plan is None:
            return "the model gave no steps for it"
        return grounded_steps(hp, filtered.domain, plan, robots, state)

    return Decomposition(subtasks, options, produce, plans)


def _allocate(parts: Decomposition, team: Team) -> Allocation:
    with failing_as(Stage.ALLOCATE, PlanningError):
        return allocate([AllocationTask(s.id, s.depends_on) for s in parts.subtasks], dict(parts.options),
                        [r.name for r in team])


# -- integrate --------------------------------------------------------------------------------------------

def _merge(job: Job, parts: Decomposition, allocation: Allocation, grounded: GroundedTask,
           filtered: FilteredProblem, *, notes: tuple[str, ...] = ()) -> Integrated:
    """The deterministic merge; a subtask it could not place fails the stage."""
    merged = integrate(filtered.domain, grounded.hp, parts.subtasks, allocation, filtered.problem.init, parts.produce)
    if merged.failures:
        raise StageFailed(Stage.INTEGRATE, "; ".join(merged.failures), notes=notes)
    return Integrated(merged.timed, notes)


def _merge_for_repair(job: Job, parts: Decomposition, allocation: Allocation, grounded: GroundedTask,
                      filtered: FilteredProblem) -> Integrated:
    """The deterministic merge of a model's sub-plans; a subtask it could not place is left to the repair."""
    return Integrated(integrate(filtered.domain, grounded.hp, parts.subtasks, allocation, filtered.problem.init,
                                parts.produce).timed)


def _integrate_by_model(job: Job, parts: Decomposition, allocation: Allocation, grounded: GroundedTask,
                        filtered: FilteredProblem) -> Integrated:
    """The paper's combiner; the deterministic merge when the model's schedule fails its checks."""
    from scaleplan.pipeline import prompted

    try:
        calls = _unless_failed(prompted.integrate(_model(job), job.log, parts.subtasks, parts.plans, job.team,
                                                  grounded.hp))
        timed = ground_schedule(grounded.hp, filtered.domain, calls, parts.plans, filtered.problem.init)
        if isinstance(timed, str):
            raise StageFailed(Stage.INTEGRATE, timed)
        return Integrated(timed)
    except StageFailed as unusable:
        note = f"the model's integration was not usable ({unusable.message}); the subtask plans were merged " \
               "deterministically"
    return _merge(job, parts, allocation, grounded, filtered, notes=(note,))


# -- validate, translate, execute -------------------------------------------------------------------------

def _repair(job: Job, parts: Decomposition, timed: tuple[TimedAction, ...], grounded: GroundedTask,
            filtered: FilteredProblem) -> Checked:
    request = job.request
    repaired = repair(job.domain, filtered, grounded.hp, parts.subtasks, timed, planner=request.planner,
                      timeout=request.planner_timeout, max_repairs=request.max_repairs)
    if not repaired.validation.valid:
        with _impossible_first(job, grounded.goal):
            raise StageFailed(Stage.VALIDATE, "the plan is still invalid after repair: "
                              f"{repaired.validation.message}", timed_plan=repaired.timed,
                              validation=repaired.validation, repairs=repaired.repairs)
    return Checked(repaired.timed, repaired.validation, repaired.repairs)


def _validate_as_written(job: Job, parts: Decomposition, timed: tuple[TimedAction, ...], grounded: GroundedTask,
                         filtered: FilteredProblem) -> Checked:
    return Checked(timed, validate(job.domain, grounded.hp, timed))


def _already_true(request: PlanRequest, proposal: Proposal) -> str:
    """What to say when the goal holds before anything is done (issue 11: outcomes in the user's words)."""
    goals = request.goals or proposal.goals
    said = "; ".join(str(g) for g in goals) or "; ".join(str(a) for a in proposal.terminal_actions)
    return f"already true: {said} - nothing to do"


def _tidy(job: Job, run: _Run, checked: Checked, grounded: GroundedTask, filtered: FilteredProblem,
          proposal: Proposal) -> Checked:
    """Devices switched off, receptacles closed, knives put back (``pipeline/tidy.py``), revalidated."""
    request = job.request
    tidied = tidy_stage(job.domain, filtered, grounded.hp, checked.timed, checked.validation,
                        (*request.goals, *proposal.goals), planner=request.planner, timeout=request.planner_timeout)
    run.record(tidy=tidied.report)
    run.keep(tidied.artefacts)
    return replace(checked, timed=tidied.timed, validation=tidied.validation)


def _translate(job: Job, proposal: Proposal, checked: Checked, schedule: Schedule,
               steps: tuple[tuple[int, str, str], ...]) -> tuple[Artefacts, tuple[tuple[int, str, str], ...]]:
    """plan.json and plan.py, and each step as plan.json says it (pieces named as pieces); the translator
    re-checks skills and robots, so a schedule that slipped past them is a recorded failure."""
    request = job.request
    about = translate.plan_context(
        instruction=request.instruction, scene_spec=request.scene if isinstance(request.scene, str) else job.scene.name,
        mode=request.mode.value, goals=request.goals or proposal.goals, terminal_actions=proposal.terminal_actions,
        valid=checked.validation.valid, validation=checked.validation.message,
        pddl_plan=[(a.time, str(a.action), a.subtask) for a in checked.timed], step_subtasks=steps)
    with failing_as(Stage.TRANSLATE, InputError):
        document, script = translate.translate(schedule, job.team, job.scene, force_action=request.force_action,
                                               about=about)
    calls = tuple((int(s["time"]), str(s["robot"]), str(s["call"])) for s in document["steps"] if "call" in s)
    return {"plan.json": json.dumps(document, indent=2, sort_keys=True) + "\n", "plan.py": script}, calls


def _execute_as_written(job: Job, sim: Simulator, schedule: Schedule) -> Executed:
    return execute(schedule, sim, job.scene, job.team, force_action=job.request.force_action), ()


def _execute_and_recover(job: Job, sim: Simulator, schedule: Schedule) -> Executed:
    """Verified mode: after a failed step, observe, replan the rest from what is seen, and go on."""
    request = job.request
    execution, _ = _execute_as_written(job, sim, schedule)
    if not execution.failures or request.max_execution_repairs <= 0:
        return execution, ()

    def replan(observed: Scene, live: Team) -> PlanOutcome:
        return plan_instruction(replace(request, scene=observed, robots=live, execute=False), model=job.model)[0]

    return recover(execution, sim, job.scene, job.team, replan, force_action=request.force_action,
                   max_rounds=request.max_execution_repairs)


STAGES: Mapping[tuple[Backend, Mode], Stages] = MappingProxyType({
    ("offline", Mode.VERIFIED): Stages(_propose_offline, True, _decompose_by_planner, _merge, _repair,
                                       _execute_and_recover),
    ("offline", Mode.SCALE_PLAN): Stages(_propose_offline, True, _decompose_by_planner, _merge,
                                         _validate_as_written, _execute_as_written),
    ("model", Mode.VERIFIED): Stages(_propose_by_model, False, _decompose_by_model, _merge_for_repair, _repair,
                                     _execute_and_recover),
    ("model", Mode.SCALE_PLAN): Stages(_propose_by_model, False, _decompose_by_model, _integrate_by_model,
                                       _validate_as_written, _execute_as_written),
})
"""Per backend and mode, each stage's implementation (the table in the module docstring)."""


# -- bookkeeping ------------------------------------------------------------------------------------------

class _Run:
    """Bookkeeping of one run: stage timings, the artefacts, and the outcome built up as stages finish."""

    def __init__(self, request: PlanRequest, scene: Scene, log: CallLog) -> None:
        self.outcome = PlanOutcome(request.instruction, scene.name, request.mode)
        self.log = log
        self.seconds: dict[str, float] = {}
        self.artefacts: Artefacts = {}

    def stage(self, stage: Stage, work: Callable[P, T], /, *args: P.args, **kwargs: P.kwargs) -> T:
        """``work(*args, **kwargs)``, its time added to ``stage``'s."""
        start = time.perf_counter()
        try:
            return work(*args, **kwargs)
        finally:
            self.seconds[stage.value] = self.seconds.get(stage.value, 0.0) + time.perf_counter() - start

    def record(self, **values: object) -> None:
        self.outcome = replace(self.outcome, **values)  # type: ignore[arg-type]

    def note(self, *notes: str) -> None:
        self.record(notes=(*self.outcome.notes, *notes))

    def keep(self, files: Mapping[str, str]) -> None:
        self.artefacts.update(files)

    def finish(self) -> PlanOutcome:
        self.artefacts["calls.jsonl"] = self.log.to_jsonl()
        model_seconds = sum(r.latency_s for r in self.log.records)
        self.record(seconds=MappingProxyType(dict(self.seconds)), model_seconds=model_seconds,
                    artefacts=MappingProxyType(dict(self.artefacts)))
        return self.outcome


@contextmanager
def failing_as(stage: Stage, *errors: type[Exception]) -> Iterator[None]:
    """``errors`` raised inside fail ``stage`` (the world or a model caused them, not the user's input)."""
    try:
        yield
    except errors as exc:
        raise StageFailed(stage, str(exc)) from exc


def _unless_failed(result: T | StageFailure) -> T:
    """The value of a model-driven stage (:mod:`scaleplan.pipeline.prompted` returns its failures)."""
    if isinstance(result, StageFailure):
        raise StageFailed(result.stage, result.message, reason=result.reason)
    return result


def _model(job: Job) -> ChatModel:
    assert job.model is not None, "the model stages run only with a model (STAGES)"
    return job.model


def _job(request: PlanRequest, model: ChatModel | None) -> Job:
    """The run's inputs; the model is made from ``request.llm`` unless given, and is None offline."""
    scene, team, domain = _scene(request), _team(request), load_domain("household")
    if model is None and request.llm != "offline":
        model = make_model(request.llm, base_url=request.base_url, timeout_s=request.llm_timeout,
                           no_cache=not request.use_cache)
    return Job(request, scene, team, domain, model, CallLog())


@contextmanager
def _simulator(job: Job, given: Simulator | None) -> Iterator[Simulator]:
    """``given``, or the request's simulator connected; closed when the run is done with it."""
    request = job.request
    sim = given or make_simulator(request.sim, len(job.team), thor_platform=request.thor_platform)
    try:
        yield sim
    finally:
        sim.close()


def _scene(request: PlanRequest) -> Scene:
    return request.scene if isinstance(request.scene, Scene) else load_scene(request.scene)


def _team(request: PlanRequest) -> Team:
    return request.robots if isinstance(request.robots, tuple) else parse_team(request.robots)


def _recorded(produce: Producer, filtered: FilteredProblem, grounded: GroundedTask, artefacts: Artefacts) -> Producer:
    """``produce``, keeping each subtask's PDDL problem and plan as artefacts (as LaMMA-P logs them).

    The problem is the filtered one from the state the subtask starts in, with only its robots and its goal;
    the plan is the one first produced for it (``subtask-ID.plan``, in Fast Downward's ``sas_plan`` form).
    """
    hp = grounded.hp
    team = sorted(o.name for o in filtered.problem.objects if o.type == "robot")

    def produce_and_keep(subtask: Subtask, robots: tuple[str, ...], state: State) -> tuple[GroundAction, ...] | str:
        produced = produce(subtask, robots, state)
        chosen = [hp.pddl_names[r] for r in robots if r in hp.pddl_names]
        problem = restricted_problem(filtered.problem, state, chosen, team, subtask.goal)
        name = re.sub(r"[^\w.-]", "_", subtask.id)
        artefacts[f"subtask-{name}.problem.pddl"] = problem_to_pddl(replace(problem, name=f"{problem.name}-{name}"))
        artefacts[f"subtask-{name}.plan"] = (sas_plan_text(produced) if not isinstance(produced, str)
                                             else f"; no plan: {produced}\n")
        return produced

    return produce_and_keep


def make_simulator(sim: str, agents: int, *, thor_platform: str = "auto") -> Simulator:
    """A connected simulator by name: ``thorsim`` (our emulator) or ``thor`` (real AI2-THOR on ``thor_platform``)."""
    if sim == "thor":
        from scaleplan.sim.thor import ThorBackend

        backend = ThorBackend(agent_count=agents, platform=thor_platform)
        backend.connect()
        return backend
    if sim != "thorsim":
        raise InputError(f"unknown simulator {sim!r}: choose thorsim or thor")
    from scaleplan.sim.thorsim import ThorSim

    return ThorSim(agent_count=agents)
