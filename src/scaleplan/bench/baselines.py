"""The paper's model-needing baselines, each a function from an instruction to a schedule (not executed here).

================================  ==========================================================================
``run_llm_as_planner``            the model maps the instruction straight to a time-indexed multi-robot
                                  schedule over the full scene, given the PDDL domain
                                  (``llm_as_planner`` v2)
``run_llm_p``                     LLM+P: the model writes the **whole** PDDL problem (objects, initial state,
                                  goal) from the instruction, the domain and a text description of the
                                  scene (``pddl_problem``); Fast Downward ``lama-first`` solves it with the
                                  domain. A problem that does not parse, names objects the scene lacks or
                                  has no plan is this baseline's failure, recorded with its cause
``run_llm_p_goal``                ours, an extra: the model writes only the goal (``pddl_goal``) and the
                                  true scene is filled in (method ``llm+p-goal``)
``run_lamma_p_pddl``              LaMMA-P: the model decomposes and allocates over the full scene
                                  (``decompose``, ``allocate``), writes each subtask's whole PDDL problem
                                  from the domain and a text description of the scene as the earlier
                                  sub-plans leave it (``subtask_problem``; validation = our parser and the
                                  scene's objects, one repair round); Fast Downward ``seq-opt-lmcut``
                                  (``astar(lmcut())``, with the time limit) solves it; the model combines
                                  the sub-plans into one parallel schedule (``combine_plans``, LaMMA-P's
                                  combiner), executed as is
``run_lamma_p_corrected``         the same, plus one model pass that corrects the combined plan
                                  (``correct_plan``)
================================  ==========================================================================

Every answer is checked against the world (one repair round) before anything is
built from it, exactly as in the Scale-Plan stages. Each returns a :class:`BaselinePlan`:
a schedule of skill steps with scene object ids (``household.to_steps``), or the
:class:`~scaleplan.pipeline.outcome.StageFailure` that stopped it. The benchmark runner
executes the schedule in ThorSim and scores it.

Where a failure is recorded: a schedule answer that stays wrong (``llm_as_planner``,
``combine_plans``, ``correct_plan``) is ``Stage.INTEGRATE``; the llm+p problem or goal ``Stage.PROPOSE``; LaMMA-P's
decomposition and subtask problems ``Stage.DECOMPOSE``, its allocation ``Stage.ALLOCATE``;
a goal Fast Downward finds no plan for (unsolvable, timeout, planner error) ``Stage.PLAN``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from scaleplan.domains import load_domain
from scaleplan.domains.household import HouseholdProblem, problem_from_scene, to_ground_action, to_steps
from scaleplan.errors import InputError, PDDLError
from scaleplan.llm import CallLog, ChatModel, ask
from scaleplan.pddl.ground import GroundAction, State, apply, holds
from scaleplan.pddl.model import Domain, Literal, Problem
from scaleplan.pddl.parse import parse_problem
from scaleplan.pddl.write import domain_to_pddl
from scaleplan.pipeline.allocate import AllocationTask, dependency_order
from scaleplan.pipeline.outcome import Proposal, Stage, StageFailure, Subtask, SubtaskPlan
from scaleplan.pipeline.prompted.allocate import allocate
from scaleplan.pipeline.prompted.checks import ObjectIndex
from scaleplan.pipeline.prompted.decompose import decompose
from scaleplan.pipeline.prompted.integrate import CheckedCall, coverage_errors, timed_steps
from scaleplan.pipeline.prompted.pddl_goal import ask_goal
from scaleplan.pipeline.prompted.render import (
    goal_predicates_text,
    objects_text,
    skills_of,
    skills_text,
    subtasks_text,
    team_text,
    unfiltered,
)
from scaleplan.pipeline.prompted.templates import load_template
from scaleplan.planners.registry import PLANNERS
from scaleplan.robots import Team
from scaleplan.schedule import Schedule, Step
from scaleplan.task import TerminalAction
from scaleplan.world.scene import Scene

LLM_P_PLANNER = "fd-lama"
LAMMA_P_PLANNER = "fd-lmcut"


@dataclass(frozen=True)
class BaselinePlan:
    """What a baseline produced: a schedule (scene object ids) or the failure that stopped it.

    ``plan`` is the PDDL plan when a planner made one (llm+p, lamma-p-pddl); ``goal`` the
    goal literals the model wrote. The baselines plan over the full scene, so the filter
    ratios are 1.0.
    """

    method: str
    problem: HouseholdProblem
    schedule: Schedule | None = None
    failure: StageFailure | None = None
    plan: tuple[GroundAction, ...] = ()
    goal: tuple[Literal, ...] = ()
    model_seconds: float = 0.0
    planner_seconds: float = 0.0
    object_ratio: float = 1.0
    action_ratio: float = 1.0

    def __post_init__(self) -> None:
        if (self.schedule is None) == (self.failure is None):
            raise ValueError("a baseline plan has a schedule or a failure, not both and not neither")

    @property
    def ok(self) -> bool:
        return self.failure is None


class _Run:
    """What one baseline run shares: the problem, the log position, the planner time so far."""

    def __init__(self, method: str, instruction: str, scene: Scene, team: Team, log: CallLog) -> None:
        if not isinstance(instruction, str) or not instruction.strip():
            raise InputError(f"{method}: the task instruction must be non-empty text, got {type(instruction).__name__}")
        self.method = method
        self.scene = scene
        self.team = team
        self.log = log
        self.start = len(log.records)
        self.domain: Domain = load_domain("household")
        self.hp = problem_from_scene(scene, team)
        self.planner_seconds = 0.0

    def model_seconds(self) -> float:
        return sum(r.latency_s for r in self.log.records[self.start:])

    def done(self, schedule: Schedule, plan: Sequence[GroundAction] = (), goal: Sequence[Literal] = ()) -> BaselinePlan:
        return BaselinePlan(self.method, self.hp, schedule, None, tuple(plan), tuple(goal), self.model_seconds(),
                            self.planner_seconds)

    def failed(self, stage: Stage, message: str, goal: Sequence[Literal] = ()) -> BaselinePlan:
        return BaselinePlan(self.method, self.hp, None, StageFailure(stage, message), (), tuple(goal),
                            self.model_seconds(), self.planner_seconds)

    def objects(self, state: State | None = None) -> str:
        problem = self.hp.problem
        if state is not None:
            problem = type(problem)(problem.name, problem.domain_name, problem.objects, state, problem.goal)
        return objects_text(self.hp, None, problem)


def schedule_of_plan(hp: HouseholdProblem, plan: Sequence[GroundAction]) -> Schedule:
    """A sequential PDDL plan as a schedule: one time index per skill action (bookkeeping actions skipped)."""
    steps: list[Step] = []
    time = 0
    for action in plan:
        made = to_steps(hp, action, time)
        if made:
            steps.extend(made)
            time += 1
    return Schedule(tuple(steps))


def schedule_of_calls(hp: HouseholdProblem, domain: Domain, calls: Sequence[CheckedCall]) -> Schedule:
    """Checked (time, robot, call) triples as a schedule with scene object ids.

    Times are renumbered 0, 1, ... in order (gaps closed); each call becomes its PDDL action
    (:func:`~scaleplan.domains.household.to_ground_action`, hidden arguments read from the state the
    calls so far reach, effects applied without checking preconditions) and then its steps.
    """
    times = {t: i for i, t in enumerate(sorted({t for t, _, _ in calls}))}
    state: State = hp.problem.init
    steps: list[Step] = []
    for time, robot, call in sorted(calls, key=lambda c: (c[0], c[1])):
        action = to_ground_action(hp, Step(times[time], robot, call.skill, call.items), state)
        steps.extend(to_steps(hp, action, times[time]))
        if not any(a.startswith("?") for a in action.args):
            state = apply(domain, state, action)
    return Schedule(tuple(steps))


def _ask_schedule(run: _Run, model: ChatModel, template: str, values: dict[str, str],
                  stage: Stage) -> Schedule | StageFailure:
    index = ObjectIndex(run.hp, what=f"scene {run.scene.name}")
    request = load_template(template).request(values, max_tokens=4096)
    result = ask(model, request, lambda a: timed_steps(a["schedule"], run.team, run.hp, index)[0],
                 stage=stage.value, log=run.log)
    if not result.ok:
        return StageFailure(stage, result.message())
    calls = timed_steps(result.value["schedule"], run.team, run.hp, index)[1]
    return schedule_of_calls(run.hp, run.domain, calls)


def _skills(run: _Run) -> str:
    return skills_text(skills_of(run.domain))


def run_llm_as_planner(task_instruction: str, scene: Scene, team: Team, model: ChatModel, log: CallLog, *,
                       planner_timeout: float = 30.0) -> BaselinePlan:
    """The model writes the multi-robot schedule directly (no planner; ``planner_timeout`` is unused)."""
    run = _Run("llm-as-planner", task_instruction, scene, team, log)
    values = {"instruction": task_instruction, "domain": domain_to_pddl(run.domain), "skills": _skills(run),
              "objects": run.objects(), "team": team_text(team)}
    made = _ask_schedule(run, model, "llm_as_planner", values, Stage.INTEGRATE)
    return run.failed(made.stage, made.message) if isinstance(made, StageFailure) else run.done(made)


def problem_errors(text: str, domain: Domain, hp: HouseholdProblem) -> tuple[list[str], Problem | None]:
    """(errors, problem): the model's PDDL problem parsed against the domain, over objects of the scene."""
    try:
        problem = parse_problem(text, domain, "the model's problem")
    except PDDLError as exc:
        return [str(exc)], None
    unknown = sorted(o.name for o in problem.objects if o.name not in hp.object_ids and o.name not in
                     {n.name for n in hp.problem.objects})
    errors = [f"the problem declares objects the scene does not have: {', '.join(unknown[:10])}"] if unknown else []
    if not problem.goal:
        errors.append("the problem has no goal")
    return errors, problem


def run_llm_p(task_instruction: str, scene: Scene, team: Team, model: ChatModel, log: CallLog, *,
              planner_timeout: float = 30.0) -> BaselinePlan:
    """LLM+P: the model writes the whole PDDL problem from a text description of the scene; Fast Downward solves it."""
    run = _Run("llm+p", task_instruction, scene, team, log)
    values = {"instruction": task_instruction, "domain": domain_to_pddl(run.domain), "scene": run.objects(),
              "team": team_text(team)}
    request = load_template("pddl_problem").request(values, max_tokens=16384)
    result = ask(model, request, lambda a: problem_errors(str(a["problem"]), run.domain, run.hp)[0],
                 stage=Stage.PROPOSE.value, log=log)
    if not result.ok:
        return run.failed(Stage.PROPOSE, f"the model's PDDL problem is not usable: {result.message()}")
    problem = problem_errors(str(result.value["problem"]), run.domain, run.hp)[1]
    assert problem is not None
    return _solve_model_problem(run, problem, planner_timeout)


def _solve_model_problem(run: _Run, problem: Problem, planner_timeout: float) -> BaselinePlan:
    solved = PLANNERS[LLM_P_PLANNER].solve(run.domain, problem, timeout=planner_timeout)
    run.planner_seconds += solved.seconds
    if not solved.solved:
        return run.failed(Stage.PLAN, f"{LLM_P_PLANNER} found no plan for the model's problem: "
                                      f"{solved.status.value}: {solved.message}", problem.goal)
    try:
        schedule = schedule_of_plan(run.hp, solved.plan)
    except InputError as exc:
        return run.failed(Stage.PLAN, f"the plan of the model's problem is not a plan of the scene: {exc}",
                          problem.goal)
    return run.done(schedule, solved.plan, problem.goal)


def run_llm_p_goal(task_instruction: str, scene: Scene, team: Team, model: ChatModel, log: CallLog, *,
                   planner_timeout: float = 30.0) -> BaselinePlan:
    """Ours, an extra beside LLM+P: a model-written goal over the true full problem, Fast Downward lama-first."""
    run = _Run("llm+p-goal", task_instruction, scene, team, log)
    values = {"instruction": task_instruction, "predicates": goal_predicates_text(), "objects": run.objects()}
    request = load_template("pddl_goal").request(values)
    goal, message = ask_goal(model, log, request, run.domain, run.hp.problem, Stage.PROPOSE.value)
    if goal is None:
        return run.failed(Stage.PROPOSE, message)
    problem = type(run.hp.problem)(run.hp.problem.name, run.hp.problem.domain_name, run.hp.problem.objects,
                                   run.hp.problem.init, goal)
    return _solve_model_problem(run, problem, planner_timeout)


@dataclass(frozen=True)
class SubPlans:
    """LaMMA-P's planner output: the subtasks, each one's robots and sub-plan, and the goals written."""

    subtasks: tuple[Subtask, ...]
    plans: tuple[tuple[str, tuple[str, ...], tuple[GroundAction, ...]], ...]  # (subtask id, robots, sub-plan)
    goal: tuple[Literal, ...]

    @property
    def sequential(self) -> tuple[GroundAction, ...]:
        return tuple(a for _, _, plan in self.plans for a in plan)


def _lamma_p_plan(run: _Run, task_instruction: str, model: ChatModel,
                  planner_timeout: float) -> SubPlans | StageFailure:
    """LaMMA-P up to the sub-plans: decompose, allocate, a model-written PDDL problem per subtask (validated),
    Fast Downward per subtask; the true state advances by each sub-plan, for the next subtask's scene."""
    full = unfiltered(run.domain, run.hp)
    made = decompose(model, run.log, task_instruction, Proposal((), ()), full, run.hp, require_steps=False)
    if isinstance(made, StageFailure):
        return made
    subtasks, plans = made
    allocated = allocate(model, run.log, subtasks, plans, run.team, full, run.hp)
    if isinstance(allocated, StageFailure):
        return allocated
    robots_of = {p.subtask: p.robots for p in allocated}
    by_id: dict[str, Subtask] = {s.id: s for s in subtasks}
    order = dependency_order(tuple(AllocationTask(s.id, s.depends_on) for s in subtasks))
    state: State = run.hp.problem.init
    subplans: list[tuple[str, tuple[str, ...], tuple[GroundAction, ...]]] = []
    goals: list[Literal] = []
    for item in order:
        subtask = by_id[item.id]
        robots = robots_of[subtask.id]
        values = {
            "instruction": task_instruction,
            "subtask": f"{subtask.id}: {subtask.description}",
            "robots": team_text(tuple(r for r in run.team if r.name in robots)),
            "domain": domain_to_pddl(run.domain),
            "scene": run.objects(state),
        }
        request = load_template("subtask_problem").request(values, max_tokens=16384)
        answer = ask(model, request, lambda a: problem_errors(str(a["problem"]), run.domain, run.hp)[0],
                     stage=Stage.DECOMPOSE.value, log=run.log)
        if not answer.ok:
            return StageFailure(Stage.DECOMPOSE, f"subtask {subtask.id}: the model's PDDL problem is not usable: "
                                                 f"{answer.message()}")
        problem = problem_errors(str(answer.value["problem"]), run.domain, run.hp)[1]
        assert problem is not None
        goals.extend(problem.goal)
        if holds(state, problem.goal):
            subplans.append((subtask.id, tuple(robots), ()))
            continue
        result = PLANNERS[LAMMA_P_PLANNER].solve(run.domain, problem, timeout=planner_timeout)
        run.planner_seconds += result.seconds
        if not result.solved:
            return StageFailure(Stage.PLAN, f"subtask {subtask.id}: {LAMMA_P_PLANNER} found no plan for the "
                                            f"model's problem: {result.status.value}: {result.message}")
        for action in result.plan:
            state = apply(run.domain, state, action)
        subplans.append((subtask.id, tuple(robots), tuple(result.plan)))
    return SubPlans(tuple(subtasks), tuple(subplans), tuple(dict.fromkeys(goals)))


def _skill_plans(run: _Run, made: SubPlans) -> tuple[SubtaskPlan, ...]:
    """Each sub-plan at the skill level with PDDL object names (what the combiner is shown and checked against)."""
    plans = []
    for subtask_id, robots, plan in made.plans:
        calls = [TerminalAction(step.skill, tuple(run.hp.pddl_names.get(a, a) for a in step.args))
                 for action in plan for step in to_steps(run.hp, action, 0)[:1]]
        plans.append(SubtaskPlan(subtask_id, robots, tuple(calls)))
    return tuple(plans)


def _combine(run: _Run, task_instruction: str, model: ChatModel, made: SubPlans) -> Schedule | StageFailure:
    """LaMMA-P's combiner: the model merges the sub-plans into one parallel schedule, checked like integrate."""
    plans = _skill_plans(run, made)
    index = ObjectIndex(run.hp, what=f"scene {run.scene.name}")
    allowed = frozenset(r for p in plans for r in p.robots) or None
    values = {"instruction": task_instruction, "subplans": subtasks_text(made.subtasks, plans),
              "team": team_text(run.team)}
    request = load_template("combine_plans").request(values, max_tokens=4096)

    def check(answer: Mapping[str, Any]) -> list[str]:
        errors, calls = timed_steps(answer["schedule"], run.team, run.hp, index, allowed)
        return errors or coverage_errors(made.subtasks, plans, calls, run.hp)

    result = ask(model, request, check, stage=Stage.INTEGRATE.value, log=run.log)
    if not result.ok:
        return StageFailure(Stage.INTEGRATE, f"the combiner: {result.message()}")
    calls = timed_steps(result.value["schedule"], run.team, run.hp, index, allowed)[1]
    return schedule_of_calls(run.hp, run.domain, calls)


def run_lamma_p_pddl(task_instruction: str, scene: Scene, team: Team, model: ChatModel, log: CallLog, *,
                     planner_timeout: float = 30.0) -> BaselinePlan:
    """LaMMA-P: sub-plans by Fast Downward per model-written subtask goal, combined by the model, as is."""
    run = _Run("lamma-p-pddl", task_instruction, scene, team, log)
    made = _lamma_p_plan(run, task_instruction, model, planner_timeout)
    if isinstance(made, StageFailure):
        return run.failed(made.stage, made.message)
    combined = _combine(run, task_instruction, model, made)
    if isinstance(combined, StageFailure):
        return run.failed(combined.stage, combined.message, made.goal)
    return run.done(combined, made.sequential, made.goal)


def plan_text(hp: HouseholdProblem, schedule: Schedule) -> str:
    """A schedule for a prompt, with PDDL object names: ``t=0 robot1: PickupObject(plunger_1)``."""
    lines = [f"t={s.time} {s.robot}: {s.skill}({', '.join(hp.pddl_names.get(a, a) for a in s.args)})"
             for s in schedule.steps]
    return "\n".join(lines) or "(empty plan)"


def run_lamma_p_corrected(task_instruction: str, scene: Scene, team: Team, model: ChatModel, log: CallLog, *,
                          planner_timeout: float = 30.0) -> BaselinePlan:
    """LaMMA-P plus one model pass that corrects the combined plan (the corrected plan is what runs)."""
    run = _Run("lamma-p-corrected", task_instruction, scene, team, log)
    made = _lamma_p_plan(run, task_instruction, model, planner_timeout)
    if isinstance(made, StageFailure):
        return run.failed(made.stage, made.message)
    combined = _combine(run, task_instruction, model, made)
    if isinstance(combined, StageFailure):
        return run.failed(combined.stage, combined.message, made.goal)
    values = {"instruction": task_instruction, "plan": plan_text(run.hp, combined),
              "skills": _skills(run), "objects": run.objects(), "team": team_text(team)}
    corrected = _ask_schedule(run, model, "correct_plan", values, Stage.INTEGRATE)
    if isinstance(corrected, StageFailure):
        return run.failed(corrected.stage, corrected.message, made.goal)
    return run.done(corrected, made.sequential, made.goal)


Baseline = Callable[..., BaselinePlan]

#: Method name -> baseline function (the benchmark registers these as methods).
BASELINES: dict[str, Baseline] = {
    "llm-as-planner": run_llm_as_planner,
    "llm+p": run_llm_p,
    "llm+p-goal": run_llm_p_goal,
    "lamma-p-pddl": run_lamma_p_pddl,
    "lamma-p-corrected": run_lamma_p_corrected,
}

__all__ = ["BASELINES", "BaselinePlan", "plan_text", "problem_errors", "run_lamma_p_corrected",
           "run_lamma_p_pddl", "run_llm_as_planner", "run_llm_p", "run_llm_p_goal", "schedule_of_calls",
           "schedule_of_plan"]
