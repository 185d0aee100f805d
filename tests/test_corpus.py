"""Our own corpus (corpus/): every file reads as a task file, the halves of a set share no instruction, and
(with the reference data) every ground truth fits its floor plan and the receptacle rules."""

from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

from scaleplan.bench.datasets import load_tasks

CORPUS = Path(__file__).resolve().parents[1] / "corpus"
SETS = (("household-dev.jsonl", "household-test.jsonl"), ("household2-dev.jsonl", "household2-test.jsonl"),
        ("household3-dev.jsonl", "household3-test.jsonl"), ("household4-dev.jsonl", "household4-test.jsonl"))
FILES = [name for pair in SETS for name in pair]


@pytest.mark.parametrize("name", FILES)
def test_every_corpus_file_is_a_task_file_with_kinds(name: str) -> None:
    tasks = load_tasks(CORPUS / name).tasks
    assert len(tasks) >= 100
    assert all(t.kind for t in tasks)
    assert {t.category for t in tasks} == {"simple", "complex", "vague"}


@pytest.mark.parametrize(("dev", "test"), SETS)
def test_the_halves_of_a_set_share_no_instruction_and_no_id(dev: str, test: str) -> None:
    def records(name: str) -> list[dict[str, object]]:
        return [json.loads(line) for line in (CORPUS / name).read_text("utf-8").splitlines() if line.strip()]

    left, right = records(dev), records(test)
    assert not {r["id"] for r in left} & {r["id"] for r in right}
    assert not {str(r["task"]).lower() for r in left} & {str(r["task"]).lower() for r in right}


@pytest.mark.parametrize("name", FILES)
def test_every_ground_truth_fits_its_floor_plan(name: str, data_dir: Path) -> None:
    sys.path.insert(0, str(CORPUS.parent / "benchmarks"))
    try:
        from check_corpus import problems
    finally:
        sys.path.pop(0)
    records = [json.loads(line) for line in (CORPUS / name).read_text("utf-8").splitlines() if line.strip()]
    found = {str(r["id"]): problems(r) for r in records}
    assert not {k: v for k, v in found.items() if v}


def test_the_checker_allows_nested_contents_and_refuses_a_misplacement(data_dir: Path) -> None:
    sys.path.insert(0, str(CORPUS.parent / "benchmarks"))
    try:
        from check_corpus import problems
    finally:
        sys.path.pop(0)

    def record(contains: list[str]) -> dict[str, object]:
        return {"id": "x", "floor_plan": "FloorPlan5", "category": "complex", "task": "boil the potato",
                "robot list": [1], "object_states": [{"name": "StoveBurner", "contains": contains, "state": None}]}

    assert problems(record(["Pot", "Potato"])) == []  # the potato in the pot on the burner
    assert problems(record(["Potato"])) == ["Potato cannot be placed in StoveBurner"]
