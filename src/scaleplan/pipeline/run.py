"""The Scale-Plan pipeline end to end: the top-level function reads like the paper's figure.

    instruction -> propose -> filter -> decompose -> allocate -> integrate
                -> validate/repair -> translate -> execute -> score

With the offline reasoner (``llm="offline"``), proposals come from
:mod:`scaleplan.reasoner` and sub-plans from the planner on the filtered problem.
With a model, each stage asks it (:mod:`scaleplan.pipeline.prompted`) and the model
writes the sub-plans itself; ``verified`` mode then validates and repairs them before
anything runs, ``scale-plan`` mode runs them as written (the paper's method).
"""

from __future__ import annotations

import json
import re
import time
from collections.abc import Callable
from dataclasses import replace
from types import MappingProxyType
from typing import TypeVar

from scaleplan.domains import load_domain
from scaleplan.errors import InputError, PlanningError
from scaleplan.graph.filtering import FilteredProblem
from scaleplan.llm import CallLog, ChatModel, make_model
from scaleplan.pddl.model import Domain
from scaleplan.pddl.write import domain_to_pddl, problem_to_pddl
from scaleplan.pipeline import translate
from scaleplan.pipeline.allocate import AllocationTask, Option, allocate
from scaleplan.pipeline.decompose import decompose_offline
from scaleplan.pipeline.integrate import ground_schedule, grounded_steps, integrate, step_subtasks, to_schedule
from scaleplan.pipeline.outcome import (
    Mode,
    PlanOutcome,
    Proposal,
    Stage,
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
from scaleplan.pipeline.subplans import State, SubtaskSolver, restricted_problem
from scaleplan.pipeline.tidy import tidy_stage
from scaleplan.planners.fast_downward import sas_plan_text
from scaleplan.planners.grounding import GroundAction
from scaleplan.robots import Team, parse_team
from scaleplan.scoring.metrics import score_task
from scaleplan.sim.executor import execute
from scaleplan.sim.protocol import Simulator
from scaleplan.world.library import load_scene
from scaleplan.world.scene import Scene

T = TypeVar("T")
Artefacts = dict[str, str]


class _Run:
    """Bookkeeping of one run: stage timings, and the outcome built up as stages finish."""

    def __init__(self, request: PlanRequest, scene: Scene, log: CallLog) -> None:
        self.outcome = PlanOutcome(request.instruction, scene.name, request.mode)
        self.log = log
        self.seconds: dict[str, float] = {}

    def timed(self, stage: Stage, work: Callable[[], T]) -> T:
        start = time.perf_counter()
        try:
            return work()
        finally:
            self.seconds[stage.value] = self.seconds.get(stage.value, 0.0) + time.perf_counter() - start

    def update(self, **values: object) -> None:
        self.outcome = replace(self.outcome, **values)  # type: ignore[arg-type]

    def fail(self, stage: Stage, message: str) -> PlanOutcome:
        self.update(failure=StageFailure(stage, message))
        return self.finish()

    def finish(self) -> PlanOutcome:
        model_seconds = sum(r.latency_s for r in self.log.records)
        self.update(seconds=MappingProxyType(dict(self.seconds)), model_seconds=model_seconds)
        return self.outcome


def _scene(request: PlanRequest) -> Scene:
    return request.scene if isinstance(request.scene, Scene) else load_scene(request.scene)


def _team(request: PlanRequest) -> Team:
    return request.robots if isinstance(request.robots, tuple) else parse_team(request.robots)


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
    outcome, artefacts = _plan_instruction(request, model, simulator, proposal)
    return replace(outcome, artefacts=MappingProxyType(dict(artefacts))), artefacts


def _plan_instruction(request: PlanRequest, model: ChatModel | None, simulator: Simulator | None,
                      proposal: Proposal | None) -> tuple[PlanOutcome, Artefacts]:
    scene = _scene(request)
    team = _team(request)
    domain = load_domain("household")
    offline = model is None and request.llm == "offline"
    if model is None and not offline:
        model = make_model(request.llm, base_url=request.base_url, timeout_s=request.llm_timeout,
                           no_cache=not request.use_cache)
    log = CallLog()
    run = _Run(request, scene, log)
    artefacts: Artefacts = {}

    # propose
    if proposal is None:
        proposed = run.timed(Stage.PROPOSE, lambda: _propose(request, scene, domain, model, log))
        if isinstance(proposed, StageFailure):
            return run.fail(proposed.stage, proposed.message), _calls(artefacts, log)
        proposal = proposed
    run.update(proposal=proposal, notes=proposal.notes)
    if not proposal.terminal_actions and not proposal.goals:
        unknown = f" (not understood: {', '.join(proposal.ungrounded)})" if proposal.ungrounded else ""
        return run.fail(Stage.PROPOSE, f"no goal could be read from the instruction{unknown}"), _calls(artefacts, log)

    # filter
    try:
        grounded = run.timed(Stage.FILTER, lambda: ground_proposal(proposal, scene, team,
                                                                    force_action=request.force_action,
                                                                    scoped=offline))
    except InputError as exc:
        return run.fail(Stage.FILTER, str(exc)), _calls(artefacts, log)
    run.update(notes=(*proposal.notes, *grounded.notes))
    filtered = run.timed(Stage.FILTER, lambda: _filter(request, domain, grounded, scene, proposal, model, log))
    if isinstance(filtered, StageFailure):
        return run.fail(filtered.stage, filtered.message), _calls(artefacts, log)
    run.update(filtered=filtered)
    artefacts["domain.pddl"] = domain_to_pddl(filtered.domain)
    artefacts["problem.pddl"] = problem_to_pddl(filtered.problem)

    # decompose, allocate
    hp = grounded.hp
    if offline:
        # one grounding of the filtered problem serves every subtask, robot and pair (robots masked)
        solver = SubtaskSolver(filtered.domain, filtered.problem, [hp.pddl_names[r.name] for r in team],
                               planner=request.planner, timeout=request.planner_timeout)
        try:
            subtasks, options = run.timed(Stage.DECOMPOSE, lambda: decompose_offline(
                grounded, proposal, filtered, team, planner=request.planner, timeout=request.planner_timeout,
                solver=solver))
        except InputError as exc:
            return run.fail(Stage.DECOMPOSE, str(exc)), _calls(artefacts, log)
        run.update(subtasks=subtasks)
        stuck = [f"{s.id} ({s.description}): {options[s.id].failure}" for s in subtasks if not options[s.id].plans]
        if stuck:
            return run.fail(Stage.DECOMPOSE, "no robot or pair of robots can do " + "; ".join(stuck)), \
                _calls(artefacts, log)
        choices = {s.id: options[s.id].options() for s in subtasks}
        produce = _planner_producer(grounded, solver)
        model_plans: tuple[SubtaskPlan, ...] | None = None
    else:
        assert model is not None
        made = run.timed(Stage.DECOMPOSE, lambda: _model_subtasks(request, model, log, proposal, filtered, grounded,
                                                                   team))
        if isinstance(made, StageFailure):
            return run.fail(made.stage, made.message), _calls(artefacts, log)
        subtasks, model_plans = made
        run.update(subtasks=subtasks)
        by_id = {p.subtask: p for p in model_plans}
        choices = {s.id: (Option(by_id[s.id].robots, len(by_id[s.id].steps)),) for s in subtasks
                   if s.id in by_id and by_id[s.id].robots}
        produce = _model_producer(filtered, grounded, by_id)
    run.update(subtask_options=MappingProxyType(choices))
    try:
        allocation = run.timed(Stage.ALLOCATE, lambda: allocate(
            [AllocationTask(s.id, s.depends_on) for s in subtasks], choices, [r.name for r in team]))
    except PlanningError as exc:
        return run.fail(Stage.ALLOCATE, str(exc)), _calls(artefacts, log)
    run.update(allocation=allocation)

    # integrate: with a model, scale-plan asks it (the paper's combiner); the deterministic merge is verified's
    # choice, and the fallback when the model's schedule fails its checks
    produce = _recorded(produce, filtered, grounded, artefacts)
    merged: tuple[TimedAction, ...] | StageFailure | None = None
    if model_plans is not None and request.mode is Mode.SCALE_PLAN:
        merged = run.timed(Stage.INTEGRATE, lambda: _model_integrate(model, log, subtasks, model_plans, team,
                                                                     grounded, filtered))
        if isinstance(merged, StageFailure):
            run.update(notes=(*run.outcome.notes, f"the model's integration was not usable ({merged.message}); "
                              "the subtask plans were merged deterministically"))
    if isinstance(merged, tuple):
        timed_plan = merged
    else:
        integration = run.timed(Stage.INTEGRATE, lambda: integrate(filtered.domain, hp, subtasks, allocation,
                                                                   filtered.problem.init, produce))
        if integration.failures and (offline or request.mode is Mode.SCALE_PLAN):
            return run.fail(Stage.INTEGRATE, "; ".join(integration.failures)), _calls(artefacts, log)
        timed_plan = integration.timed

    # validate, repair
    if request.mode is Mode.VERIFIED:
        repaired = run.timed(Stage.VALIDATE, lambda: repair(
            domain, filtered, hp, subtasks, timed_plan, planner=request.planner, timeout=request.planner_timeout,
            max_repairs=request.max_repairs))
        timed_plan, validation = repaired.timed, repaired.validation
        run.update(repairs=repaired.repairs)
    else:
        validation = run.timed(Stage.VALIDATE, lambda: validate(domain, hp, timed_plan))
    if request.tidy_used and validation.valid:
        tidied = run.timed(Stage.VALIDATE, lambda: tidy_stage(
            domain, filtered, hp, timed_plan, validation, (*request.goals, *proposal.goals), planner=request.planner,
            timeout=request.planner_timeout))
        timed_plan, validation = tidied.timed, tidied.validation
        run.update(tidy=tidied.report)
        artefacts.update(tidied.artefacts)
    run.update(timed_plan=timed_plan, validation=validation)
    if request.mode is Mode.VERIFIED and not validation.valid:
        return run.fail(Stage.VALIDATE, f"the plan is still invalid after repair: {validation.message}"), \
            _calls(artefacts, log)

    # translate
    schedule = run.timed(Stage.TRANSLATE, lambda: to_schedule(hp, timed_plan))
    run.update(schedule=schedule, step_subtasks=step_subtasks(hp, timed_plan))
    about = translate.plan_context(
        instruction=request.instruction, scene_spec=request.scene if isinstance(request.scene, str) else scene.name,
        mode=request.mode.value, goals=request.goals or proposal.goals, terminal_actions=proposal.terminal_actions,
        valid=validation.valid, validation=validation.message,
        pddl_plan=[(a.time, str(a.action), a.subtask) for a in timed_plan],
        step_subtasks=run.outcome.step_subtasks)
    try:  # the translator re-checks skills and robots: a schedule that slipped past them is a recorded failure
        document, script = run.timed(Stage.TRANSLATE, lambda: translate.translate(
            schedule, team, scene, force_action=request.force_action, about=about))
    except InputError as exc:
        return run.fail(Stage.TRANSLATE, str(exc)), _calls(artefacts, log)
    artefacts["plan.json"] = json.dumps(document, indent=2, sort_keys=True) + "\n"
    artefacts["plan.py"] = script

    # execute, score
    if request.execute:
        sim = simulator or make_simulator(request.sim, len(team), thor_platform=request.thor_platform)
        try:
            execution = run.timed(Stage.EXECUTE, lambda: execute(schedule, sim, scene, team,
                                                                 force_action=request.force_action))
            if request.mode is Mode.VERIFIED and execution.failures and request.max_execution_repairs > 0:
                def replan(observed: Scene, live: Team) -> PlanOutcome:
                    return plan_instruction(replace(request, scene=observed, robots=live, execute=False),
                                            model=model)[0]

                execution, fixes = run.timed(Stage.EXECUTE, lambda: recover(
                    execution, sim, scene, team, replan, force_action=request.force_action,
                    max_rounds=request.max_execution_repairs))
                run.update(execution_repairs=fixes)
        finally:
            sim.close()
        run.update(execution=execution)
        goals = request.goals or proposal.goals
        if goals:
            score = run.timed(Stage.SCORE, lambda: score_task(goals, execution.final_objects, execution.cleaned))
            run.update(score=score)
    return run.finish(), _calls(artefacts, log)


def _calls(artefacts: Artefacts, log: CallLog) -> Artefacts:
    artefacts["calls.jsonl"] = log.to_jsonl()
    return artefacts


def _propose(request: PlanRequest, scene: Scene, domain: Domain, model: ChatModel | None,
             log: CallLog) -> Proposal | StageFailure:
    if request.oracle_goals:
        return propose_from_goals(request.goals, scene)
    if model is None:
        return propose_offline(request.instruction, scene)
    from scaleplan.pipeline import prompted

    return prompted.propose(model, log, request.instruction, domain, scene)


def _filter(request: PlanRequest, domain: Domain, grounded: GroundedTask, scene: Scene, proposal: Proposal,
            model: ChatModel | None, log: CallLog) -> FilteredProblem | StageFailure:
    filtering = request.filtering_used
    if filtering is Filtering.NONE:
        return unfiltered(domain, grounded)
    if filtering is Filtering.MODEL_SHALLOW:
        if model is None:
            return StageFailure(Stage.FILTER, "shallow filtering by a model needs a model (--llm openai:MODEL)")
        from scaleplan.pipeline import prompted

        chosen = prompted.shallow_filter(model, log, request.instruction, proposal, grounded.hp, scene)
        if isinstance(chosen, StageFailure):
            return chosen
        return keep_objects(domain, grounded, chosen)
    try:
        return filter_task(domain, grounded, mode=filtering.value)
    except InputError as exc:
        return StageFailure(Stage.FILTER, str(exc))


def _model_subtasks(request: PlanRequest, model: ChatModel, log: CallLog, proposal: Proposal,
                    filtered: FilteredProblem, grounded: GroundedTask, team: Team
                    ) -> tuple[tuple[Subtask, ...], tuple[SubtaskPlan, ...]] | StageFailure:
    from scaleplan.pipeline import prompted

    hp = grounded.hp
    if request.joint_decompose_allocate:
        return prompted.decompose_and_allocate(model, log, request.instruction, proposal, filtered, hp, team)
    made = prompted.decompose(model, log, request.instruction, proposal, filtered, hp)
    if isinstance(made, StageFailure):
        return made
    subtasks, plans = made
    allocated = prompted.allocate(model, log, subtasks, plans, team, filtered, hp)
    if isinstance(allocated, StageFailure):
        return allocated
    return subtasks, allocated


def _model_integrate(model: ChatModel | None, log: CallLog, subtasks: tuple[Subtask, ...],
                     plans: tuple[SubtaskPlan, ...], team: Team, grounded: GroundedTask, filtered: FilteredProblem
                     ) -> tuple[TimedAction, ...] | StageFailure:
    from scaleplan.pipeline import prompted

    assert model is not None
    calls = prompted.integrate(model, log, subtasks, plans, team, grounded.hp)
    if isinstance(calls, StageFailure):
        return calls
    timed = ground_schedule(grounded.hp, filtered.domain, calls, plans, filtered.problem.init)
    return StageFailure(Stage.INTEGRATE, timed) if isinstance(timed, str) else timed


def _planner_producer(grounded: GroundedTask, solver: SubtaskSolver
                      ) -> Callable[[Subtask, tuple[str, ...], State], tuple[GroundAction, ...] | str]:
    hp = grounded.hp

    def produce(subtask: Subtask, robots: tuple[str, ...], state: State) -> tuple[GroundAction, ...] | str:
        result = solver.solve(state, [hp.pddl_names[r] for r in robots], subtask.goal)
        return result.plan if result.solved else result.message

    return produce


Producer = Callable[[Subtask, tuple[str, ...], State], tuple[GroundAction, ...] | str]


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


def _model_producer(filtered: FilteredProblem, grounded: GroundedTask, plans: dict[str, SubtaskPlan]
                    ) -> Callable[[Subtask, tuple[str, ...], State], tuple[GroundAction, ...] | str]:
    def produce(subtask: Subtask, robots: tuple[str, ...], state: State) -> tuple[GroundAction, ...] | str:
        plan = plans.get(subtask.id)
        if plan is None:
            return "the model gave no steps for it"
        return grounded_steps(grounded.hp, filtered.domain, plan, robots, state)

    return produce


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
