"""`scaleplan bench --methods all --llm scripted:...` on the shipped fixtures: every method runs every stage it
has, and each method's model calls and artefacts differ from the others' where the paper says they differ.

The paper (§III, §IV-B and the ablations): Scale-Plan asks the model to propose, decompose, allocate and
integrate over the filtered scene; No-EF the same over the whole scene; No-EF + JTP joins decomposition
and allocation in one call; LLM-SF lets the model choose the objects; LLM as a Planner writes the plan
given the domain; LLM+P writes the whole PDDL problem; LaMMA-P decomposes, allocates, writes per-subtask
PDDL, plans with Fast Downward and combines the sub-plans with the model; LaMMA-P (corrected) adds a
correction pass. Ours: verified merges deterministically, validates and repairs; llm+p-goal writes only the
goal; offline-fd asks no model.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from scaleplan.bench.datasets import load_tasks
from scaleplan.bench.jobs import JobStatus
from scaleplan.bench.methods import METHODS
from scaleplan.bench.runner import JOBS_DIR
from scaleplan.bench.store import RESULTS_FILE, ResultStore
from scaleplan.cli.main import main

FIXTURES = Path(__file__).parent / "fixtures" / "bench"
SCRIPT = FIXTURES / "light-script.json"

CALLS: dict[str, list[str]] = {
    "scale-plan": ["propose", "decompose", "allocate", "integrate"],
    "verified": ["propose", "decompose", "allocate"],
    "no-ef": ["propose", "decompose", "allocate", "integrate"],
    "no-ef+jtp": ["propose", "decompose_allocate", "integrate"],
    "llm-sf": ["propose", "shallow_filter", "decompose", "allocate", "integrate"],
    "offline-fd": [],
    "llm-as-planner": ["llm_as_planner"],
    "llm+p": ["pddl_problem"],
    "llm+p-goal": ["pddl_goal"],
    "lamma-p-pddl": ["decompose", "allocate", "subtask_problem", "combine_plans"],
    "lamma-p-corrected": ["decompose", "allocate", "subtask_problem", "combine_plans", "correct_plan"],
}


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("all-methods")
    tasks = out / "tasks.jsonl"
    tasks.write_text((FIXTURES / "light-tasks.jsonl").read_text().splitlines()[0] + "\n")
    assert load_tasks(tasks).tasks[0].id == "light-kitchen"
    assert main(["bench", "--tasks", str(tasks), "--methods", "all", "--llm", f"scripted:{SCRIPT}",
                 "--workers", "1", "--out", str(out), "--quiet"]) == 0
    return out


def _job(run_dir: Path, method: str) -> tuple[list[dict[str, object]], dict[str, str]]:
    with ResultStore(run_dir / RESULTS_FILE) as store:
        (row,) = [r for r in store.results() if r.key.method == method]
    assert row.status in (JobStatus.RAN, JobStatus.STAGE_FAILED), (method, row.error)
    folder = run_dir / JOBS_DIR / row.key.slug
    files = {p.name: p.read_text() for p in folder.iterdir()}
    calls = [json.loads(line) for line in files.get("calls.jsonl", "").splitlines()]
    return calls, files


def test_the_table_covers_every_method_the_paper_names() -> None:
    assert set(CALLS) <= set(METHODS)


@pytest.mark.parametrize("method", sorted(CALLS))
def test_each_method_makes_the_calls_the_paper_gives_it(run_dir: Path, method: str) -> None:
    calls, files = _job(run_dir, method)
    first_attempts = [str(c["schema_name"]) for c in calls if c["attempt"] == 0]
    assert first_attempts == CALLS[method]
    assert all(not c["errors"] for c in calls), [c["errors"] for c in calls]  # the scripted answers are good
    assert "plan.json" in files


def _prompt(calls: list[dict[str, object]], schema: str) -> str:
    (call,) = [c for c in calls if c["schema_name"] == schema and c["attempt"] == 0]
    messages = call["messages"]
    assert isinstance(messages, list)
    return "\n".join(str(m["content"]) for m in messages)


def test_filtering_is_what_separates_scale_plan_from_no_ef(run_dir: Path) -> None:
    ours, ours_files = _job(run_dir, "scale-plan")
    unfiltered, unfiltered_files = _job(run_dir, "no-ef")
    filtered_objects = _prompt(ours, "decompose").count("\n- ")
    all_objects = _prompt(unfiltered, "decompose").count("\n- ")
    assert filtered_objects < all_objects
    assert len(ours_files["problem.pddl"]) < len(unfiltered_files["problem.pddl"])
    assert _prompt(ours, "propose") == _prompt(unfiltered, "propose")  # the same instruction and scene types


def test_baselines_are_given_what_their_papers_give_them(run_dir: Path) -> None:
    planner, _ = _job(run_dir, "llm-as-planner")
    assert "(:action putobject" in _prompt(planner, "llm_as_planner")  # conditioned on the domain
    whole, _ = _job(run_dir, "llm+p")
    prompt = _prompt(whole, "pddl_problem")
    assert "(:action putobject" in prompt and "lightswitch_1 (LightSwitch)" in prompt and "(:init" not in prompt
    goal_only, _ = _job(run_dir, "llm+p-goal")
    assert "(:action" not in _prompt(goal_only, "pddl_goal")
    lamma, _ = _job(run_dir, "lamma-p-pddl")
    assert "Sub-plans (subtask, robots, steps in order)" in _prompt(lamma, "combine_plans")
    corrected, _ = _job(run_dir, "lamma-p-corrected")
    assert _prompt(corrected, "combine_plans") == _prompt(lamma, "combine_plans")
    assert "correct_plan" not in {c["schema_name"] for c in lamma}


def test_joint_task_planning_shows_the_team_to_the_decomposition(run_dir: Path) -> None:
    jtp, _ = _job(run_dir, "no-ef+jtp")
    no_ef, _ = _job(run_dir, "no-ef")
    assert "robot1" in _prompt(jtp, "decompose_allocate") and "robot1" not in _prompt(no_ef, "decompose")
