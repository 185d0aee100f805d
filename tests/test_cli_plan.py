"""`scaleplan plan`: outputs, files, exit codes."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from scaleplan.cli.main import main
from scaleplan.errors import ModelError


def test_json_output_and_out_directory(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["plan", "Put the apple in the fridge", "--execute", "--json", "--out", str(tmp_path)])
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    assert data["ok"] and data["score"]["complete"]
    assert data["terminal_actions"] == ["PutObject(Apple, Fridge)"]
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "calls.jsonl", "domain.pddl", "plan.json", "plan.py", "problem.pddl", "report.html",
        "subtask-s1.plan", "subtask-s1.problem.pddl", "trace.jsonl"]
    plan = json.loads((tmp_path / "plan.json").read_text())
    # verified mode tidies up: the fridge the plan opened is closed again after the apple is in
    assert [s["skill"] for s in plan["steps"]][-2:] == ["PutObject", "CloseObject"]
    assert data["tidy"] == {"done": ["close the Fridge"], "left": []}
    compile((tmp_path / "plan.py").read_text(), "plan.py", "exec")


def test_no_tidy_leaves_the_plan_as_the_goals_make_it(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["plan", "Put the apple in the fridge", "--no-tidy", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert data["tidy"] is None
    assert [s["skill"] for s in data["schedule"]][-1] == "PutObject"


def test_exit_codes(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["plan", "Put the apple in the fridge", "--scene", "no-such-scene"]) == 2
    assert "unknown scene" in capsys.readouterr().err
    assert main(["plan", "florp the zorblax"]) == 3
    assert main(["plan", "Put the apple in the fridge", "--robots", "robots-file-that-is-missing.yaml"]) == 2


def test_robots_file(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    team = tmp_path / "team.yaml"
    team.write_text("robots:\n  - name: solo\n    skills: [GoToObject, SwitchOn, SwitchOff]\n")
    assert main(["plan", "Switch off the light", "--robots", str(team), "--execute", "--json"]) == 0
    data = json.loads(capsys.readouterr().out)
    assert {s["robot"] for s in data["schedule"]} == {"solo"}
    # The same robot cannot pick anything up: no plan, said as such.
    assert main(["plan", "Put the apple in the fridge", "--robots", str(team)]) == 3
    assert "no robot" in capsys.readouterr().out


def test_llm_timeout_reaches_the_backend(monkeypatch: pytest.MonkeyPatch) -> None:
    import scaleplan.pipeline.run as run_module

    seen: dict[str, float] = {}

    def fake_make_model(spec: str, **options: object) -> object:
        seen["timeout_s"] = float(options["timeout_s"])  # type: ignore[arg-type]
        raise ModelError("stop here")

    monkeypatch.setattr(run_module, "make_model", fake_make_model)
    assert main(["plan", "Switch off the light", "--llm", "openai:m", "--llm-timeout", "7.5"]) == 5
    assert seen["timeout_s"] == 7.5
    assert main(["plan", "Switch off the light", "--llm-timeout", "nan"]) == 2


def test_plan_py_for_a_built_in_scene_says_it_cannot_run_on_real_ai2thor(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["plan", "Switch off the light", "--out", str(tmp_path)]) == 0
    out = " ".join(capsys.readouterr().out.split())
    assert "built-in scene 'kitchen', which real AI2-THOR does not have: it cannot run on real AI2-THOR" in out
    assert json.loads((tmp_path / "plan.json").read_text())["ithor"] is False
    assert "cannot run on real AI2-THOR" in (tmp_path / "plan.py").read_text()
