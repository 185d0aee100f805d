"""Filtering modes on a benchmark: the paper's action-graph search (``graph``) against ours (``relevance``).

For every task (MAT2-THOR-R by default) and clutter count N: the offline reasoner proposes, the proposal is
grounded in the task's floor plan with N clutter objects, and each mode filters the full problem. Per mode:

- ``|A_fil|/|A|`` and ``|O_fil|/|O|``, averaged over tasks;
- sufficiency failures: the filtered problem (whole goal, whole team) has no plan although the full problem
  has one. A plan of either filtered problem, validated on the full problem, shows the full one solvable;
  when neither has a plan the full problem is searched (``unknown`` if that runs out of time);
- TCR: the ``scale-plan`` pipeline with that filtering, executed in ThorSim and scored on the task's goals.

A script, not a test (it needs the reference data: ``SCALEPLAN_DATA`` or ``--data-dir``):

    .venv/bin/python benchmarks/filtering_modes.py --clutter 0 100 1000
"""

from __future__ import annotations

import argparse
import statistics
import sys
from dataclasses import dataclass
from pathlib import Path

from scaleplan import settings
from scaleplan.bench.datasets import BenchmarkTask, load_tasks
from scaleplan.bench.runner import job_scene, task_team
from scaleplan.domains import load_domain
from scaleplan.errors import ScaleplanError
from scaleplan.graph.filtering import FILTER_MODES, FilteredProblem
from scaleplan.pddl.model import Domain, Problem
from scaleplan.pipeline.outcome import Mode
from scaleplan.pipeline.propose import propose_offline
from scaleplan.pipeline.relevance import filter_task, ground_proposal
from scaleplan.pipeline.request import Filtering, PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.planners.registry import PLANNERS, PlanStatus
from scaleplan.validator import validate_plan


@dataclass(frozen=True)
class Row:
    """One task at one clutter count, in one mode."""

    action_ratio: float | None  # None: the proposal could not be grounded (no filtering happened)
    object_ratio: float | None
    solvable: bool | None  # the filtered problem has a plan (None: not decided in time)
    completed: bool


def _solved(domain: Domain, full: Problem, filtered: FilteredProblem, timeout: float) -> bool | None:
    result = PLANNERS["builtin"].solve(filtered.domain, filtered.problem, timeout=timeout)
    if result.status is PlanStatus.SOLVED:
        if not validate_plan(domain, full, result.plan).valid:
            raise AssertionError(f"a filtered plan is not a plan of the full problem {full.name}")
        return True
    return False if result.status is PlanStatus.UNSOLVABLE else None


def measure(task: BenchmarkTask, clutter: int, timeout: float) -> tuple[dict[str, Row], bool | None]:
    """Per mode, its row; and whether the full problem is solvable (None: unknown)."""
    domain = load_domain("household")
    scene = job_scene(task, clutter, 0)
    team = task_team(task)
    rows: dict[str, Row] = {}
    solvable: dict[str, bool | None] = {}
    full: Problem | None = None
    for mode in FILTER_MODES:
        request = PlanRequest(task.instruction, scene=scene, robots=team, mode=Mode.SCALE_PLAN, execute=True,
                              goals=task.goals, filtering=Filtering(mode), planner_timeout=timeout)
        outcome, _ = plan_instruction(request)
        completed = outcome.score is not None and outcome.score.complete
        try:
            grounded = ground_proposal(propose_offline(task.instruction, scene), scene, team)
            filtered = filter_task(domain, grounded, mode=mode)
        except ScaleplanError:
            rows[mode] = Row(None, None, None, completed)
            continue
        full = grounded.hp.problem
        solvable[mode] = _solved(domain, full, filtered, timeout)
        rows[mode] = Row(filtered.action_ratio, filtered.object_ratio, solvable[mode], completed)
    if any(solvable.values()):
        return rows, True
    if full is None:
        return rows, None
    result = PLANNERS["builtin"].solve(domain, full, timeout=timeout)
    return rows, {PlanStatus.SOLVED: True, PlanStatus.UNSOLVABLE: False}.get(result.status)


def _mean(values: list[float]) -> str:
    return f"{statistics.fmean(values):.3f}" if values else "-"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--tasks", type=Path, default=None, help="a task file (default: MAT2-THOR-R)")
    parser.add_argument("--data-dir", type=Path, default=None, help="the reference data directory")
    parser.add_argument("--clutter", type=int, nargs="+", default=[0, 100, 1000])
    parser.add_argument("--timeout", type=float, default=30.0, help="planner seconds per problem")
    parser.add_argument("--limit", type=int, default=None, help="only the first N tasks")
    args = parser.parse_args(argv)
    if args.data_dir is not None:
        settings.set_data_dir(args.data_dir)
    root = settings.data_dir()
    if args.tasks is None and root is None:
        print("set SCALEPLAN_DATA or --data-dir (or give --tasks)", file=sys.stderr)
        return 2
    path = args.tasks or root / "benchmarks" / "mat2-thor-r.jsonl"
    tasks = load_tasks(path).tasks[: args.limit]
    print(f"{path.name}: {len(tasks)} tasks; planner limit {args.timeout:g} s")
    print("| mode | N clutter | mean \\|A_fil\\|/\\|A\\| | mean \\|O_fil\\|/\\|O\\| "
          "| sufficiency failures | full problem unknown | TCR % |")
    print("|---|---|---|---|---|---|---|")
    for clutter in args.clutter:
        measured = [measure(task, clutter, args.timeout) for task in tasks]
        for mode in FILTER_MODES:
            rows = [r[mode] for r, _ in measured]
            actions = [r.action_ratio for r in rows if r.action_ratio is not None]
            objects = [r.object_ratio for r in rows if r.object_ratio is not None]
            failures = sum(1 for r, full in measured if full and r[mode].solvable is False)
            unknown = sum(1 for r, full in measured if full is None and r[mode].solvable is not True)
            tcr = 100 * sum(r.completed for r in rows) / len(rows) if rows else 0.0
            print(f"| `{mode}` | {clutter} | {_mean(actions)} | {_mean(objects)} | {failures}/{len(rows)} "
                  f"| {unknown} | {tcr:.1f} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
