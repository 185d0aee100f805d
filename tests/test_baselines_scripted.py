"""The model-needing baselines with scripted models on two tasks over built-in scenes.

Each returns a schedule of skill steps over scene object ids (not executed here: the
benchmark runner executes it), or a clear StageFailure for junk. Plans that Fast Downward
made are replayed by the validator against the model's goal.
"""

from __future__ import annotations

import re
from functools import cache
from typing import Any

import pytest

from scaleplan.bench import baselines
from scaleplan.bench.baselines import BASELINES, BaselinePlan, schedule_of_plan
from scaleplan.domains import load_domain
from scaleplan.domains.household import problem_from_scene, with_goal
from scaleplan.graph.filtering import filter_problem
from scaleplan.llm import CallLog, ModelRequest
from scaleplan.llm.scripted import ScriptedModel
from scaleplan.pddl.model import Problem
from scaleplan.pddl.write import problem_to_pddl
from scaleplan.pipeline.outcome import Stage
from scaleplan.pipeline.prompted.pddl_goal import read_literal
from scaleplan.robots import DEFAULT_TEAM
from scaleplan.validator import validate_plan
from scaleplan.world.library import load_scene


def timed(*rows: tuple[int, str, str, list[str]]) -> dict[str, Any]:
    return {"schedule": [{"time": t, "robot": r, "skill": s, "args": a} for t, r, s, a in rows]}


def subtask(sid: str, description: str, depends_on: list[str]) -> dict[str, Any]:
    return {"id": sid, "description": description, "depends_on": depends_on, "terminal_actions": [], "steps": []}


PLUNGER_SCHEDULE = timed(
    (0, "robot2", "GoToObject", ["plunger_1"]), (0, "robot3", "GoToObject", ["lightswitch_1"]),
    (1, "robot2", "PickupObject", ["plunger_1"]), (1, "robot3", "SwitchOff", ["LightSwitch"]),
    (2, "robot2", "GoToObject", ["cabinet_1"]), (3, "robot2", "OpenObject", ["cabinet_1"]),
    (4, "robot2", "PutObject", ["plunger_1", "cabinet_1"]),
)
APPLE_SCHEDULE = timed(
    (0, "robot1", "GoToObject", ["apple_1"]), (0, "robot3", "GoToObject", ["LightSwitch"]),
    (1, "robot1", "PickupObject", ["Apple"]), (1, "robot3", "SwitchOff", ["LightSwitch"]),
    (2, "robot1", "GoToObject", ["Fridge"]), (3, "robot1", "OpenObject", ["Fridge"]),
    (5, "robot1", "PutObject", ["Apple", "Fridge"]),
)

TASKS: dict[str, dict[str, Any]] = {
    "bathroom": {
        "scene": "bathroom",
        "instruction": "put the plunger in the cabinet and turn off the light",
        "schedule": PLUNGER_SCHEDULE,
        "goal": ["(in plunger_1 cabinet_1)", "(not (toggled lightswitch_1))"],
        "subtasks": [subtask("s1", "put the plunger in the cabinet", []), subtask("s2", "turn off the light", [])],
        "allocations": [{"subtask": "s1", "robots": ["robot2"]}, {"subtask": "s2", "robots": ["robot3"]}],
        "subtask_goals": [["(in plunger_1 cabinet_1)"], ["(not (toggled lightswitch_1))"]],
    },
    "kitchen": {
        "scene": "kitchen",
        "instruction": "Put the apple in the fridge and switch off the light",
        "schedule": APPLE_SCHEDULE,
        "goal": ["(in apple_1 fridge_1)", "(not (toggled lightswitch_1))"],
        "subtasks": [subtask("s1", "switch off the light", []), subtask("s2", "put the apple in the fridge", ["s1"])],
        "allocations": [{"subtask": "s1", "robots": ["robot3"]}, {"subtask": "s2", "robots": ["robot1"]}],
        "subtask_goals": [["(not (toggled lightswitch_1))"], ["(in apple_1 fridge_1)"]],
    },
}


def model_problem(scene_name: str, goal_text: list[str] | None = None, robots: list[str] | None = None) -> str:
    """What a model that gets it right writes for LLM+P (or one LaMMA-P subtask, only its robots): the scene's
    relevant objects, their facts, the goal."""
    hp = problem_from_scene(load_scene(scene_name), DEFAULT_TEAM)
    goal = tuple(read_literal(g) for g in (goal_text or TASKS[scene_name]["goal"]))
    problem = filter_problem(load_domain("household"), hp.problem, [], goal, mode="relevance").problem
    if robots is not None:
        dropped = {o.name for o in problem.objects if o.type == "robot" and o.name not in robots}
        problem = Problem(problem.name, problem.domain_name, tuple(o for o in problem.objects if o.name not in dropped),
                          frozenset(a for a in problem.init if not dropped & set(a.args)), problem.goal)
    return problem_to_pddl(problem)


def combiner(request: ModelRequest) -> dict[str, Any]:
    """A scripted combiner that reads the sub-plans in its prompt and runs independent ones in parallel."""
    text = request.messages[-1].content.split("Sub-plans (subtask, robots, steps in order):")[1]
    end: dict[str, int] = {}
    schedule = []
    for block in text.split("\nSubtask ")[0:]:
        head = re.search(r"(s\d+):.*?(?:\(after ([^)]*)\))?\s*\[robots: ([^\]]*)\]", block)
        if head is None:
            continue
        after = [d.strip() for d in (head.group(2) or "").split(",") if d.strip()]
        start = max([end[d] for d in after] + [0])
        steps = re.findall(r"^\s+\d+\. (\w+)\(([^)]*)\)", block, re.MULTILINE)
        for k, (skill, args) in enumerate(steps):
            schedule.append({"time": start + k, "robot": head.group(3).split(",")[0].strip(), "skill": skill,
                             "args": [a.strip() for a in args.split(",")]})
        end[head.group(1)] = start + len(steps)
    return {"schedule": schedule}


def script(method: str, task: dict[str, Any]) -> dict[str, list[Any]]:
    if method == "llm-as-planner":
        return {"llm_as_planner": [task["schedule"]]}
    if method == "llm+p":
        return {"pddl_problem": [{"problem": model_problem(task["scene"])}]}
    if method == "llm+p-goal":
        return {"pddl_goal": [{"goal": task["goal"]}]}
    lamma = {
        "decompose": [{"subtasks": task["subtasks"]}],
        "allocate": [{"allocations": task["allocations"]}],
        "subtask_problem": [{"problem": model_problem(task["scene"], g, a["robots"])}
                            for g, a in zip(task["subtask_goals"], task["allocations"], strict=True)],
    }
    if method == "lamma-p-corrected":
        lamma["correct_plan"] = [task["schedule"]]
    return lamma


class Answers:
    """Scripted answers per schema, with the combiner answering from its prompt."""

    def __init__(self, answers: dict[str, list[Any]]) -> None:
        self.model = ScriptedModel(answers)

    def __call__(self, request: ModelRequest) -> Any:
        if request.schema_name == "combine_plans" and "combine_plans" not in self.model._script:  # type: ignore
            return combiner(request)
        return self.model._next(request)


def run(method: str, scene_name: str, answers: dict[str, list[Any]]) -> tuple[BaselinePlan, CallLog]:
    log = CallLog()
    plan = BASELINES[method](TASKS[scene_name]["instruction"], load_scene(scene_name), DEFAULT_TEAM,
                             ScriptedModel(Answers(answers)), log, planner_timeout=60.0)
    return plan, log


@cache
def planned(method: str, scene_name: str) -> tuple[BaselinePlan, CallLog]:
    """The good scripted run (cached: Fast Downward runs once per method and task)."""
    return run(method, scene_name, script(method, TASKS[scene_name]))


CASES = [(m, s) for m in sorted(BASELINES) for s in sorted(TASKS)]


def test_the_registry_names_the_papers_baselines() -> None:
    assert sorted(BASELINES) == ["lamma-p-corrected", "lamma-p-pddl", "llm+p", "llm+p-goal", "llm-as-planner"]
    for name, function in BASELINES.items():  # run_<name> with + and - as _ (llm+p -> run_llm_p)
        assert getattr(baselines, "run_" + name.replace("+", "_").replace("-", "_").replace("__", "_")) is function


@pytest.mark.parametrize(("method", "scene_name"), CASES)
def test_baseline_returns_a_schedule_over_scene_ids(method: str, scene_name: str) -> None:
    plan, log = planned(method, scene_name)
    assert plan.ok, plan.failure
    assert plan.schedule is not None and plan.schedule.steps
    scene = load_scene(scene_name)
    robots = {r.name for r in DEFAULT_TEAM}
    for step in plan.schedule.steps:
        assert step.robot in robots
        assert all(scene.has(a) for a in step.args), step
    assert all(r.errors == () for r in log.records)
    assert plan.object_ratio == 1.0 and plan.model_seconds >= 0.0


@pytest.mark.parametrize("scene_name", sorted(TASKS))
def test_llm_as_planner_keeps_the_models_schedule(scene_name: str) -> None:
    plan, _ = planned("llm-as-planner", scene_name)
    assert plan.schedule is not None
    hp = plan.problem
    written = TASKS[scene_name]["schedule"]["schedule"]
    assert len(plan.schedule.steps) == len(written)
    assert plan.schedule.makespan == len({row["time"] for row in written})  # gaps closed
    first = plan.schedule.steps[0]
    expected = {"kitchen": ("robot1", "apple_1"), "bathroom": ("robot2", "plunger_1")}[scene_name]
    assert (first.robot, first.skill, hp.pddl_names[first.args[0]]) == (expected[0], "GoToObject", expected[1])


PLANNED = ("llm+p", "llm+p-goal", "lamma-p-pddl")


@pytest.mark.parametrize(("method", "scene_name"), [(m, s) for m in PLANNED for s in TASKS])
def test_planned_baselines_reach_the_models_goal(method: str, scene_name: str) -> None:
    plan, _ = planned(method, scene_name)
    assert plan.ok and plan.plan
    domain = load_domain("household")
    result = validate_plan(domain, with_goal(plan.problem, plan.goal).problem, plan.plan)
    assert result.valid, result.message
    sequential = schedule_of_plan(plan.problem, plan.plan)
    assert plan.schedule is not None
    if method.startswith("llm+p"):
        assert plan.schedule == sequential
    else:  # the combiner reorders the same steps
        def steps(s: Any) -> list[tuple[str, str, tuple[str, ...]]]:
            return sorted((x.robot, x.skill, x.args) for x in s.steps)

        assert steps(plan.schedule) == steps(sequential)
    assert plan.planner_seconds > 0.0


def test_llm_p_writes_the_whole_problem_and_llm_p_goal_only_the_goal() -> None:
    _, whole = planned("llm+p", "kitchen")
    _, goal_only = planned("llm+p-goal", "kitchen")
    assert [r.schema_name for r in whole.records] == ["pddl_problem"]
    assert [r.schema_name for r in goal_only.records] == ["pddl_goal"]
    prompt = whole.records[0].messages[-1].content
    assert "(:action pickupobject" in prompt and "apple_1 (Apple)" in prompt  # the domain and the scene, as text
    assert "(:init" not in prompt  # the scene is described, not given as a PDDL problem


def test_llm_as_planner_is_given_the_domain() -> None:
    _, log = planned("llm-as-planner", "kitchen")
    assert "(:action putobject" in log.records[0].messages[-1].content


def test_lamma_p_plans_each_subtask_with_its_robots_and_combines_them_in_parallel() -> None:
    plan, log = planned("lamma-p-pddl", "bathroom")
    assert plan.schedule is not None
    by_robot = {s.skill: s.robot for s in plan.schedule.steps if s.skill in ("PutObject", "SwitchOff")}
    assert by_robot == {"PutObject": "robot2", "SwitchOff": "robot3"}
    # the model's combiner runs the two independent sub-plans side by side
    times = {s.robot: [x.time for x in plan.schedule.steps if x.robot == s.robot] for s in plan.schedule.steps}
    assert min(times["robot2"]) == min(times["robot3"]) == 0
    assert [r.schema_name for r in log.records] == ["decompose", "allocate", "subtask_problem", "subtask_problem",
                                                   "combine_plans"]
    assert "(:action pickupobject" in log.records[2].messages[-1].content  # each subtask's problem from the domain


def test_a_combiner_that_drops_a_step_is_a_stage_failure() -> None:
    answers = script("lamma-p-pddl", TASKS["bathroom"])
    answers["combine_plans"] = [timed((0, "robot3", "GoToObject", ["lightswitch_1"]))] * 2
    plan, _ = run("lamma-p-pddl", "bathroom", answers)
    assert plan.failure is not None and plan.failure.stage is Stage.INTEGRATE
    assert "the combiner" in plan.failure.message and "missing from the schedule" in plan.failure.message


JUNK: dict[str, tuple[dict[str, list[Any]], Stage, str]] = {
    "llm-as-planner": ({"llm_as_planner": [timed((0, "robot1", "GoToObject", ["banana_1"]))] * 2},
                       Stage.INTEGRATE, "'banana_1'"),
    "llm+p": ({"pddl_problem": [{"problem": "(define (problem p) (:domain household"},
                                {"problem": "(define (problem p) (:domain household) (:objects banana_1 - item) "
                                            "(:init) (:goal (held banana_1)))"}]},
              Stage.PROPOSE, "objects the scene does not have: banana_1"),
    "llm+p-goal": ({"pddl_goal": [{"goal": ["(in banana_1 fridge_1)"]}, {"goal": ["(ontop apple_1 fridge_1)"]}]},
                   Stage.PROPOSE, "'ontop' is not a goal predicate"),
    "lamma-p-pddl": ({"decompose": ["not json at all", {"subtasks": [subtask("s1", "x", ["s0"])]}]},
                     Stage.DECOMPOSE, "'s0' is not a subtask id"),
    "lamma-p-corrected": ({**script("lamma-p-pddl", TASKS["kitchen"]),
                           "correct_plan": [timed((0, "robot3", "SliceObject", ["Apple"]))] * 2},
                          Stage.INTEGRATE, "robot3 lacks the skill SliceObject"),
}


@pytest.mark.parametrize("method", sorted(BASELINES))
def test_junk_is_a_clear_stage_failure(method: str) -> None:
    answers, stage, words = JUNK[method]
    plan, log = run(method, "kitchen", answers)
    assert [r.attempt for r in log.records][-2:] == [0, 1]  # one repair round, then the failure
    assert not plan.ok and plan.schedule is None
    assert plan.failure is not None and plan.failure.stage is stage
    assert words in plan.failure.message


def test_llm_p_problem_that_does_not_parse_names_the_cause() -> None:
    bad = {"problem": "(define (problem p) (:domain household) (:objects apple_1 - item) (:init (in apple_1)) "
                      "(:goal (held apple_1)))"}
    plan, _ = run("llm+p", "kitchen", {"pddl_problem": [bad, bad]})
    assert plan.failure is not None and plan.failure.stage is Stage.PROPOSE
    assert "the model's PDDL problem is not usable" in plan.failure.message and "in takes 2" in plan.failure.message


def test_llm_p_goal_without_a_plan_is_a_planning_failure() -> None:
    plan, _ = run("llm+p-goal", "kitchen", {"pddl_goal": [{"goal": ["(in fridge_1 apple_1)"]}]})
    assert plan.failure is not None and plan.failure.stage is Stage.PLAN
    assert "fd-lama found no plan" in plan.failure.message
    assert [str(g) for g in plan.goal] == ["(in fridge_1 apple_1)"]


def test_lamma_p_problem_without_a_plan_is_a_planning_failure() -> None:
    """The model's problem for s1 gives robot3 a goal nothing in it can reach (no knife, no slicing skill)."""
    answers = script("lamma-p-pddl", TASKS["kitchen"])
    answers["subtask_problem"][0] = {"problem": model_problem("kitchen", ["(in apple_1 fridge_1)"], ["robot3"])
                                     .replace("(in apple_1 fridge_1)))", "(sliced apple_1)))")}
    plan, _ = run("lamma-p-pddl", "kitchen", answers)
    assert plan.failure is not None and plan.failure.stage is Stage.PLAN
    assert "subtask s1" in plan.failure.message


def test_instruction_must_be_text() -> None:
    from scaleplan.errors import InputError

    with pytest.raises(InputError, match="instruction must be non-empty text"):
        BASELINES["llm+p"](object(), load_scene("kitchen"), DEFAULT_TEAM, ScriptedModel([]), CallLog())
