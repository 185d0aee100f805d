"""Check a task file's ground truths against its floor plans and the receptacle rules, and print a summary.

    SCALEPLAN_DATA=... .venv/bin/python benchmarks/check_corpus.py corpus/household-*.jsonl

For every goal entry: its types exist in the floor plan (or are pieces of an object that does), a placement is
allowed (``knowledge.can_place`` with forceAction, as the executor places), and the state fits the type's
capabilities. Exits 1 when any record fails.
"""

from __future__ import annotations

import json
import sys
from collections import Counter
from pathlib import Path

from scaleplan.task import GoalState
from scaleplan.world import knowledge
from scaleplan.world.library import load_scene

_NEEDS = {
    GoalState.SLICED: "sliceable", GoalState.ON: "toggleable", GoalState.OFF: "toggleable",
    GoalState.OPENED: "openable", GoalState.CLOSED: "openable", GoalState.BROKEN: "breakable",
    GoalState.FILLED: "can_fill_with_liquid", GoalState.CLEANED: "dirtyable", GoalState.COOKED: "cookable",
    GoalState.EMPTY: "receptacle", GoalState.PICKED: "pickupable",
}


def problems(record: dict[str, object]) -> list[str]:
    from scaleplan.bench.datasets import read_tasks

    task = read_tasks([json.dumps(record)], "record").tasks[0]
    scene = load_scene(task.floor_plan)
    present = {o.object_type for o in scene.objects}
    found: list[str] = []

    def exists(name: str) -> bool:
        return name in present or knowledge.base_type(name) in present

    for goal in task.goals:
        for name in (goal.name, *goal.contains):
            if not exists(name):
                found.append(f"{name} is not in {task.floor_plan}")
        for item in goal.contains:
            # contents may be nested: "StoveBurner contains Pot, Potato" is the potato in the pot on the burner
            holders = [goal.name, *(other for other in goal.contains if other != item
                                    and knowledge.can_place(other, goal.name, force=True))]
            if not any(knowledge.can_place(item, holder, force=True) for holder in holders):
                found.append(f"{item} cannot be placed in {goal.name}")
        flag = _NEEDS.get(goal.state) if goal.state is not None else None
        known = knowledge.canonical_type(goal.name) is not None
        if flag is not None and known and not getattr(knowledge.object_type(goal.name), flag):
            found.append(f"{goal.name} cannot be {goal.state.value if goal.state else ''} (not {flag})")
    return found


def main(paths: list[str]) -> int:
    bad = 0
    for path in paths:
        records = [json.loads(line) for line in Path(path).read_text("utf-8").splitlines() if line.strip()]
        plans = Counter(r["floor_plan"] for r in records)
        print(f"{path}: {len(records)} tasks over {len(plans)} floor plans; "
              + ", ".join(f"{k} {v}" for k, v in sorted(Counter(r["category"] for r in records).items())))
        for record in records:
            for problem in problems(record):
                bad += 1
                print(f"  {record['id']}: {problem}")
    print("all ground truths check out" if not bad else f"{bad} problems")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
