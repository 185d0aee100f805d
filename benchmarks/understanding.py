"""Understanding of the offline reasoner on a task file: goal precision, recall and exact-set accuracy
per category and per kind of language, and the time per instruction once the models are loaded.

    SCALEPLAN_DATA=... .venv/bin/python benchmarks/understanding.py corpus/household-dev.jsonl [--show-misses]

This reads goals only (no planning): `scaleplan bench` gives task completion for the same files.
"""

from __future__ import annotations

import argparse
import statistics
import time
from collections import defaultdict
from pathlib import Path

from scaleplan.bench.datasets import load_tasks
from scaleplan.reasoner import interpret
from scaleplan.reasoner.parse import load
from scaleplan.scoring.understanding import Understanding, summarise, understanding
from scaleplan.world.library import load_scene


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("tasks", type=Path)
    parser.add_argument("--show-misses", action="store_true", help="print each task whose goals differ")
    args = parser.parse_args()
    tasks = load_tasks(args.tasks).tasks
    load()
    interpret("Put the apple in the fridge", load_scene("kitchen"))  # warm up parser and embeddings
    by_group: dict[str, list[Understanding]] = defaultdict(list)
    seconds: list[float] = []
    partial = defaultdict(int)
    for task in tasks:
        scene = load_scene(task.floor_plan)
        start = time.perf_counter()
        reading = interpret(task.instruction, scene)
        seconds.append(time.perf_counter() - start)
        result = understanding(reading.goals, task.goals)
        for group in ("overall", task.category, f"kind: {task.kind or '-'}"):
            by_group[group].append(result)
            partial[group] += bool(reading.ungrounded)
        if args.show_misses and not result.exact:
            print(f"- {task.id} [{task.category}/{task.kind}] {task.instruction}")
            print(f"    truth: {'; '.join(map(str, task.goals))}")
            read = "; ".join(map(str, reading.goals)) or "-"
            print(f"    read:  {read}   not understood: {list(reading.ungrounded)}")
    order = ["overall", "simple", "complex", "vague", *sorted(g for g in by_group if g.startswith("kind"))]
    print(f"\n{args.tasks}: {len(tasks)} tasks\n")
    print("| group | tasks | precision % | recall % | exact % | partly understood |")
    print("|---|---|---|---|---|---|")
    for group in order:
        if group in by_group:
            row = summarise(group, by_group[group])
            print(f"| {group} | {row.tasks} | {100 * row.precision:.1f} | {100 * row.recall:.1f} | "
                  f"{100 * row.exact:.1f} | {partial[group]} |")
    print(f"\nper instruction: median {1000 * statistics.median(seconds):.1f} ms, "
          f"p90 {1000 * sorted(seconds)[int(0.9 * len(seconds))]:.1f} ms (models loaded)")


if __name__ == "__main__":
    main()
