"""How often the model-backed propose stage's cross-checks fire on answers that are right: each task's own
ground-truth goals are given as the model's answer, and the table counts world errors and coverage hints.

    SCALEPLAN_DATA=... .venv/bin/python benchmarks/propose_cross_check.py $SCALEPLAN_DATA/benchmarks/mat2-thor-r.jsonl \
        corpus/household-dev.jsonl [--show]

A world error on a ground truth is a check that is too strict (or a ground truth AI2-THOR cannot reach); a hint is
a point the offline reading would raise, shown once to the model. No model is called.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

from scaleplan.bench.datasets import load_tasks
from scaleplan.pipeline.prompted.cross_check import coverage_hints, read_offline, world_errors
from scaleplan.world.library import load_scene


def as_answer(task: Any) -> dict[str, Any]:
    return {"terminal_actions": [], "ungrounded": [],
            "goals": [{"name": g.name, "contains": list(g.contains), "state": g.state.value if g.state else None}
                      for g in task.goals]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", type=Path, nargs="+")
    parser.add_argument("--show", action="store_true", help="print each finding")
    args = parser.parse_args()
    print("| task file | tasks | world error (forceAction) | world error (no forceAction) | hint |")
    print("|---|---|---|---|---|")
    for path in args.tasks:
        tasks = load_tasks(path).tasks
        forced = unforced = hinted = 0
        for task in tasks:
            scene, answer = load_scene(task.floor_plan), as_answer(task)
            errors = world_errors(answer, scene, force_action=True)
            forced += bool(errors)
            unforced += bool(world_errors(answer, scene, force_action=False))
            hints = coverage_hints(answer, read_offline(task.instruction, scene))
            hinted += bool(hints)
            if args.show:
                for finding in [*errors, *hints]:
                    print(f"  {task.id} {task.instruction!r}: {finding}")
        print(f"| {path.name} | {len(tasks)} | {forced} | {unforced} | {hinted} |")


if __name__ == "__main__":
    main()
