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
from scaleplan.pipeline.integrate import grounded_steps, integrate, to_schedule
from scaleplan.pipeline.outcome import (
    Mode,
    PlanOutcome,
    Proposal,
    Stage,
    StageFailure,
    Subtask,
    SubtaskPlan,
)
from scaleplan.pipeline.propose import propose_offline
from scaleplan.pipeline.recovery import recover
from scaleplan.pipeline.relevance import GroundedTask, filter_task, ground_proposal, keep_objects, unfiltered
from scaleplan.pipeline.repair import repair, validate
from scaleplan.pipeline.request import Filtering, PlanRequest
from scaleplan.pipeline.subplans import State, solve_subtask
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
                     simulator: Simulator | None = None) -> tuple[PlanOutcome, Artefacts]:
    """Plan (and, if asked, execute and score) one instruction.

    Bad input (unknown scene, robots, planner) raises an InputError; a model server that
    cannot be reached raises a ModelError; everything else that fails is a recorded
    :class:`StageFailure` in the outcome. ``model`` and ``simulator`` override the
    request's ``llm`` and ``sim`` (tests, benchmarks).
    """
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
    proposal = run.timed(Stage.PROPOSE, lambda: _propose(request, scene, domain, model, log))
    if isinstance(proposal, StageFailure):
        return run.fail(proposal.stage, proposal.message), _calls(artefacts, log)
    run.update(proposal=proposal, notes=proposal.notes)
    if not proposal.terminal_actions and not proposal.goals:
        unknown = f" (not understood: {', '.join(proposal.ungrounded)})" if proposal.ungrounded else ""
        return run.fail(Stage.PROPOSE, f"no goal could be read from the instruction{unknown}"), _calls(artefacts, log)

    # filter
    try:
        grounded = run.timed(Stage.FILTER, lambda: ground_proposal(proposal, scene, team,
                                                                    force_action=request.force_action))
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
        try:
            subtasks, options = run.timed(Stage.DECOMPOSE, lambda: decompose_offline(
                grounded, proposal, filtered, team, planner=request.planner, timeout=request.planner_timeout))
        except InputError as exc:
            return run.fail(Stage.DECOMPOSE, str(exc)), _calls(artefacts, log)
        run.update(subtasks=subtasks)
        stuck = [f"{s.id} ({s.description}): {options[s.id].failure}" for s in subtasks if not options[s.id].plans]
        if stuck:
            return run.fail(Stage.DECOMPOSE, "no robot or pair of robots can do " + "; ".join(stuck)), \
                _calls(artefacts, log)
        choices = {s.id: options[s.id].options() for s in subtasks}
        produce = _planner_producer(filtered, grounded, request)
    else:
        assert model is not None
        made = run.timed(Stage.DECOMPOSE, lambda: _model_subtasks(request, model, log, proposal, filtered, grounded,
                                                                   team))
        if isinstance(made, StageFailure):
            return run.fail(made.stage, made.message), _calls(artefacts, log)
        subtasks, plans = made
        run.update(subtasks=subtasks)
        by_id = {p.subtask: p for p in plans}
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

    # integrate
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
    run.update(timed_plan=timed_plan, validation=validation)
    if request.mode is Mode.VERIFIED and not validation.valid:
        return run.fail(Stage.VALIDATE, f"the plan is still invalid after repair: {validation.message}"), \
            _calls(artefacts, log)

    # translate
    schedule = run.timed(Stage.TRANSLATE, lambda: to_schedule(hp, timed_plan))
    run.update(schedule=schedule)
    try:  # the translator re-checks skills and robots: a schedule that slipped past them is a recorded failure
        document, script = run.timed(Stage.TRANSLATE, lambda: translate.translate(
            schedule, team, scene, force_action=request.force_action))
    except InputError as exc:
        return run.fail(Stage.TRANSLATE, str(exc)), _calls(artefacts, log)
    artefacts["plan.json"] = json.dumps(document, indent=2, sort_keys=True) + "\n"
    artefacts["plan.py"] = script

    # execute, score
    if request.execute:
        sim = simulator or _simulator(request, len(team))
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
    if model is None:
        return propose_offline(request.instruction, scene)
    from scaleplan.pipeline import prompted

    return prompted.propose(model, log, request.instruction, domain, scene)


def _filter(request: PlanRequest, domain: Domain, grounded: GroundedTask, scene: Scene, proposal: Proposal,
            model: ChatModel | None, log: CallLog) -> FilteredProblem | StageFailure:
    if request.filtering is Filtering.NONE:
        return unfiltered(domain, grounded)
    if request.filtering is Filtering.MODEL_SHALLOW:
        if model is None:
            return StageFailure(Stage.FILTER, "shallow filtering by a model needs a model (--llm openai:MODEL)")
        from scaleplan.pipeline import prompted

        chosen = prompted.shallow_filter(model, log, request.instruction, proposal, grounded.hp, scene)
        if isinstance(chosen, StageFailure):
            return chosen
        return keep_objects(domain, grounded, chosen)
    try:
        return filter_task(domain, grounded)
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


def _planner_producer(filtered: FilteredProblem, grounded: GroundedTask, request: PlanRequest
                      ) -> Callable[[Subtask, tuple[str, ...], State], tuple[GroundAction, ...] | str]:
    hp = grounded.hp
    team = sorted(o.name for o in filtered.problem.objects if o.type == "robot")

    def produce(subtask: Subtask, robots: tuple[str, ...], state: State) -> tuple[GroundAction, ...] | str:
        chosen = [hp.pddl_names[r] for r in robots]
        result = solve_subtask(filtered.domain, filtered.problem, state, chosen, team, subtask.goal,
                               planner=request.planner, timeout=request.planner_timeout)
        return result.plan if result.solved else result.message

    return produce


def _model_producer(filtered: FilteredProblem, grounded: GroundedTask, plans: dict[str, SubtaskPlan]
                    ) -> Callable[[Subtask, tuple[str, ...], State], tuple[GroundAction, ...] | str]:
    def produce(subtask: Subtask, robots: tuple[str, ...], state: State) -> tuple[GroundAction, ...] | str:
        plan = plans.get(subtask.id)
        if plan is None:
            return "the model gave no steps for it"
        return grounded_steps(grounded.hp, filtered.domain, plan, robots, state)

    return produce


def _simulator(request: PlanRequest, agents: int) -> Simulator:
    if request.sim == "thor":
        from scaleplan.sim.thor import ThorBackend

        backend = ThorBackend(agent_count=agents)
        backend.connect()
        return backend
    if request.sim != "thorsim":
        raise InputError(f"unknown simulator {request.sim!r}: choose thorsim or thor")
    from scaleplan.sim.thorsim import ThorSim

    return ThorSim(agent_count=agents)
