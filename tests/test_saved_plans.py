"""Saved plans are first-class: plan.json says what it is for, `execute` re-runs it, `validate` checks it (or a
sas_plan), `solve --plan-file` writes one, and --out keeps the trace and each subtask's PDDL problem and plan."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from scaleplan.cli.main import main
from scaleplan.pipeline.translate import PLAN_FORMAT

DEMO = "Put the apple in the fridge and switch off the light"


@pytest.fixture(scope="module")
def saved(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("saved") / "out"
    assert main(["plan", DEMO, "--execute", "--out", str(out)]) == 0
    return out


def test_plan_json_records_what_the_plan_is_for(saved: Path) -> None:
    plan = json.loads((saved / "plan.json").read_text())
    assert plan["format"] == PLAN_FORMAT
    assert plan["instruction"] == DEMO and plan["scene"] == "kitchen" and plan["scene_spec"] == "kitchen"
    assert [r["name"] for r in plan["robots"]] == ["robot1", "robot2", "robot3"]
    assert {"name": "Fridge", "contains": ["Apple"], "state": None, "num_contains": None} in plan["goals"]
    assert plan["terminal_actions"] == ["PutObject(Apple, Fridge)", "SwitchOff(LightSwitch)"]
    assert plan["validation"]["valid"] is True
    assert plan["pddl_plan"][0]["action"].startswith("(gotoobject ")
    assert {p["subtask"] for p in plan["pddl_plan"]} == {"s1", "s2", "tidy"}  # tidy: the fridge is closed again


def test_trace_has_every_executed_step_with_where_the_robot_stood_and_what_changed(saved: Path) -> None:
    lines = [json.loads(x) for x in (saved / "trace.jsonl").read_text().splitlines()]
    assert len(lines) == 9 and all(x["success"] for x in lines)
    assert all(len(x["robot_position"]) == 3 for x in lines)
    assert {x["robot"] for x in lines} == {"robot1", "robot2", "robot3"}  # robot3 opens the fridge meanwhile
    put = next(x for x in lines if x["skill"] == "PutObject")
    apple = next(oid for oid in put["state_after"] if oid.startswith("Apple"))
    assert put["state_after"][apple]["parentReceptacles"][0].startswith("Fridge")
    switch = next(x for x in lines if x["skill"] == "SwitchOff")
    assert next(iter(switch["state_after"].values()))["isToggled"] is False


def test_execute_replays_the_saved_plan_and_scores_it(saved: Path, tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["execute", str(saved / "plan.json"), "--json", "--out", str(tmp_path)]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["score"]["complete"] and data["execution"]["succeeded"] == 9
    assert (tmp_path / "trace.jsonl").read_text() == (saved / "trace.jsonl").read_text()
    assert (tmp_path / "report.html").is_file()


def test_execute_reports_a_plan_that_no_longer_works(saved: Path, tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    plan = json.loads((saved / "plan.json").read_text())
    plan["steps"] = [s for s in plan["steps"] if s["skill"] != "OpenObject"]  # the fridge stays closed
    broken = tmp_path / "plan.json"
    broken.write_text(json.dumps(plan))
    assert main(["execute", str(broken)]) == 4
    out = capsys.readouterr().out
    assert "goals unmet" in out and "Fridge" in out


@pytest.mark.parametrize(("content", "message"), [
    ("not json", "is not JSON"),
    ('{"format": "other/1"}', "is not a scaleplan plan"),
    ('{"format": "scaleplan-plan/2", "scene": "kitchen", "robots": []}', "not a readable scaleplan plan"),
    ('{"format": "scaleplan-plan/2", "scene": "kitchen", "robots": [{"name": "r", "skills": ["Fly"]}], '
     '"steps": []}', "unknown skills Fly"),
])
def test_execute_rejects_what_is_not_a_plan(tmp_path: Path, capsys: pytest.CaptureFixture[str], content: str,
                                            message: str) -> None:
    path = tmp_path / "plan.json"
    path.write_text(content)
    assert main(["execute", str(path)]) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err


def test_validate_checks_plan_json_and_sas_plan(saved: Path, tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    domain, problem = str(saved / "domain.pddl"), str(saved / "problem.pddl")
    assert main(["validate", "--domain", domain, "--problem", problem, "--plan", str(saved / "plan.json")]) == 0
    assert "valid: 9 steps reach the goal" in capsys.readouterr().out
    for subtask in ("s1", "s2"):
        assert main(["validate", "--domain", "household", "--problem", str(saved / f"subtask-{subtask}.problem.pddl"),
                     "--plan", str(saved / f"subtask-{subtask}.plan")]) == 0
    short = tmp_path / "sas_plan"
    short.write_text("".join(line + "\n" for line in (saved / "subtask-s1.plan").read_text().splitlines()[1:]))
    assert main(["validate", "--domain", domain, "--problem", str(saved / "subtask-s1.problem.pddl"),
                 "--plan", str(short)]) == 1
    assert "cannot" in capsys.readouterr().out
    assert main(["validate", "--domain", domain, "--problem", problem, "--plan", str(saved / "plan.py")]) == 2
    assert "not a sas_plan file" in capsys.readouterr().err


def test_solve_writes_a_sas_plan_that_validate_accepts(saved: Path, tmp_path: Path) -> None:
    problem = str(saved / "subtask-s2.problem.pddl")
    plan_file = tmp_path / "sas_plan"
    assert main(["solve", "--domain", "household", "--problem", problem, "--plan-file", str(plan_file)]) == 0
    assert plan_file.read_text().splitlines()[-1] == "; cost = 2 (unit cost)"
    assert main(["validate", "--domain", "household", "--problem", problem, "--plan", str(plan_file)]) == 0
