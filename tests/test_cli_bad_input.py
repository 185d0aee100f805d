"""Bad input on every subcommand gives one clear line on stderr and a documented exit code, never a traceback."""

from __future__ import annotations

import shlex
import subprocess
import sys
from pathlib import Path

import pytest

from scaleplan.cli.main import main

FIXTURES = Path(__file__).resolve().parent / "fixtures"
TASKS = str(FIXTURES / "bench" / "light-tasks.jsonl")
BINARY = "{tmp}/binary"  # a copy of some bytes that are not UTF-8


def _files(tmp: Path) -> None:
    """The bad files the table below names with {tmp}/..."""
    (tmp / "empty.txt").write_text("")
    (tmp / "adir").mkdir()
    (tmp / "binary").write_bytes(b"\x7fELF\x02\x01\x01\x00\xd0\xd1\xff\xfe" * 64)
    (tmp / "bad.yaml").write_text("robots: [1, 2\n")
    (tmp / "wrongtype.yaml").write_text("robots:\n  - name: 5\n    skills: GoToObject\n")
    (tmp / "bad.json").write_text("{bad json")
    (tmp / "bad.jsonl").write_text('{"id": 1}\nnot json\n')
    (tmp / "trunc.pddl").write_text("(define (domain d")
    (tmp / "other.pddl").write_text("(define (problem p) (:domain other) (:objects) (:init) (:goal (p)))")
    (tmp / "problem.pddl").write_text(
        "(define (problem p) (:domain household) (:objects) (:init) (:goal (and)))"
    )
    (tmp / "junk-script.txt").write_text("not a script")
    (tmp / "run").mkdir()
    (tmp / "run" / "results.sqlite").write_bytes(b"this is not a database" * 10)


CASES: list[tuple[str, int, str]] = [
    # graph
    ("graph --domain nosuch", 2, "not a built-in domain"),
    ("graph --domain {tmp}/adir", 2, "is a directory"),
    ("graph --domain {tmp}/empty.txt", 2, "the file is empty"),
    (f"graph --domain {BINARY}", 2, "binary data"),
    ("graph --domain {tmp}/trunc.pddl", 2, "unbalanced parentheses"),
    ("graph --domain {tmp}/bad.json", 2, "this is not PDDL"),
    ("graph --domain household --format xml", 2, "invalid choice"),
    # solve
    ("solve --domain household --problem {tmp}/nosuch.pddl", 2, "cannot read the file"),
    ("solve --domain household --problem {tmp}/adir", 2, "cannot read the file"),
    ("solve --domain household --problem {tmp}/other.pddl", 2, "is for domain 'other'"),
    ("solve --domain household --problem {tmp}/problem.pddl --timeout -5", 2, "--timeout must be positive"),
    ("solve --domain household --problem {tmp}/problem.pddl --timeout nan", 2, "--timeout must be positive"),
    ("solve --domain household --problem {tmp}/problem.pddl --timeout inf", 2, "--timeout must be positive"),
    ("solve --domain household --problem {tmp}/problem.pddl --planner nope", 2, "invalid choice"),
    # filter
    ("filter --scene nosuch --goal-actions SwitchOff(LightSwitch)", 2, "unknown scene 'nosuch'"),
    ("filter --scene {tmp}/bad.json --goal-actions SwitchOff(LightSwitch)", 2, "not valid JSON"),
    ("filter --scene kitchen --goal-actions ;;", 2, "--goal-actions is empty"),
    ("filter --scene kitchen --goal-actions Fly(Apple)", 2, "unknown skill 'Fly'"),
    ("filter --scene kitchen --goal-actions PutObject(Unicorn,Fridge)", 2, "no object or type 'Unicorn'"),
    ("filter --scene kitchen --goal-actions SwitchOff(LightSwitch) --clutter -5", 2, "--clutter must be 0 or more"),
    ("filter --scene kitchen --goal-actions SwitchOff(LightSwitch) --clutter abc", 2, "expected a whole number"),
    (f"filter --scene kitchen --goal-actions SwitchOff(LightSwitch) --robots {BINARY}", 2,
     "cannot read robots file"),
    ("filter --scene kitchen --goal-actions SwitchOff(LightSwitch) --robots {tmp}/bad.yaml", 2,
     "cannot read robots file"),
    ("filter --scene kitchen --goal-actions SwitchOff(LightSwitch) --robots {tmp}/wrongtype.yaml", 2,
     "needs a 'name'"),
    ("filter --scene kitchen --goal-actions SwitchOff(LightSwitch) --robots {tmp}/adir", 2, "neither SMART-LLM"),
    ("filter --scene kitchen --goal-actions SwitchOff(LightSwitch) --out {tmp}/empty.txt", 2, "cannot write"),
    # plan
    ("plan ''", 2, "the instruction is empty"),
    ("plan '   '", 2, "the instruction is empty"),
    ("plan 'Switch off the light' --planner nope", 2, "invalid choice"),
    ("plan 'Switch off the light' --robots 1,2", 2, "pass --data-dir DIR"),
    ("plan 'Switch off the light' --scene FloorPlan1", 2, "pass --data-dir DIR"),
    (f"plan 'Switch off the light' --robots {BINARY}", 2, "cannot read robots file"),
    ("plan 'Switch off the light' --llm openai:", 2, "needs a model name"),
    ("plan 'Switch off the light' --llm foo:bar", 2, "unknown model backend 'foo'"),
    ("plan 'Switch off the light' --llm scripted:", 2, "needs a file"),
    ("plan 'Switch off the light' --llm scripted:{tmp}/nosuch.json", 5, "cannot read the model script"),
    ("plan 'Switch off the light' --llm scripted:{tmp}/junk-script.txt", 5, "a script is JSON or JSONL"),
    ("plan 'Switch off the light' --execute --sim nope", 2, "invalid choice"),
    ("plan 'Switch off the light' --out {tmp}/empty.txt", 2, "cannot write the outputs"),
    # bench (every one of these must stop before any job runs)
    ("bench --tasks {tmp}/nosuch.jsonl --out {tmp}/r", 2, "cannot read the task file"),
    (f"bench --tasks {BINARY} --out {{tmp}}/r", 2, "cannot read the task file"),
    ("bench --tasks {tmp}/empty.txt --out {tmp}/r", 2, "no tasks in the file"),
    ("bench --tasks {tmp}/bad.jsonl --out {tmp}/r", 2, "pass --skip-bad"),
    (f"bench --tasks {TASKS} --methods nope --out {{tmp}}/r", 2, "unknown method(s) nope"),
    (f"bench --tasks {TASKS} --workers 0 --out {{tmp}}/r", 2, "--workers must be at least 1"),
    (f"bench --tasks {TASKS} --clutter -5 --out {{tmp}}/r", 2, "--clutter takes counts"),
    (f"bench --tasks {TASKS} --job-timeout nan --out {{tmp}}/r", 2, "--job-timeout must be positive"),
    (f"bench --tasks {TASKS} --planner-timeout -1 --out {{tmp}}/r", 2, "--planner-timeout must be positive"),
    (f"bench --tasks {TASKS} --llm-timeout 0 --out {{tmp}}/r", 2, "--llm-timeout must be positive"),
    (f"bench --tasks {TASKS} --llm foo:bar --out {{tmp}}/r", 2, "unknown model backend 'foo'"),
    (f"bench --tasks {TASKS} --llm openai: --out {{tmp}}/r", 2, "needs a model name"),
    (f"bench --tasks {TASKS} --llm scripted:{{tmp}}/nosuch --out {{tmp}}/r", 5, "cannot read the model script"),
    (f"bench --tasks {TASKS} --llm openai:gpt --out {{tmp}}/r", 5, "no API key"),
    (f"bench --tasks {TASKS} --out {{tmp}}/empty.txt", 2, "choose another --out directory"),
    (f"bench --tasks {TASKS} --ids nope --out {{tmp}}/r", 2, "no task with id nope"),
    # report
    ("report {tmp}/adir", 2, "no results.sqlite here"),
    ("report {tmp}/nosuch", 2, "no results.sqlite here"),
    ("report {tmp}/empty.txt", 2, "no results.sqlite here"),
    ("report {tmp}/run", 2, "file is not a database"),
]


def _run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str]:
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse rejects the flags itself
        code = int(exc.code) if isinstance(exc.code, int) else 2
    return code, capsys.readouterr().err


def _argv(line: str, tmp: Path) -> list[str]:
    return [part.replace("{tmp}", str(tmp)) for part in shlex.split(line)]


@pytest.mark.parametrize(("line", "code", "fragment"), CASES, ids=[c[0][:70] for c in CASES])
def test_bad_input_gives_a_clear_error(
    line: str, code: int, fragment: str, tmp_path: Path, capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    for var in ("SCALEPLAN_DATA", "SCALEPLAN_API_KEY", "OPENAI_API_KEY", "SCALEPLAN_BASE_URL"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("SCALEPLAN_CACHE", str(tmp_path / "cache.sqlite"))
    _files(tmp_path)
    got, err = _run(_argv(line, tmp_path), capsys)
    assert got == code, err
    assert fragment in err
    assert "Traceback" not in err
    if code != 2 or ("invalid choice" not in fragment and "expected a whole number" not in fragment):
        assert len(err.strip().splitlines()) == 1, err  # our errors are one line (argparse prints its usage too)
    assert not (tmp_path / "r").exists(), "a bad bench command must stop before it creates the run directory"


@pytest.mark.parametrize(("ids", "fragment"), [("99", "run from 1 to"), ("0", "run from 1 to")])
def test_smart_llm_ids_out_of_range(
    ids: str, fragment: str, data_dir: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, err = _run(["plan", "Switch off the light", "--robots", ids], capsys)
    assert code == 2
    assert fragment in err and "Traceback" not in err


def test_report_cannot_write(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    run = tmp_path / "run"
    assert main(["bench", "--tasks", TASKS, "--ids", "light-kitchen", "--workers", "1", "--quiet",
                 "--out", str(run)]) == 0
    (run / "report.md").mkdir()  # the report file cannot be written
    capsys.readouterr()
    code, err = _run(["report", str(run)], capsys)
    assert code == 2
    assert "cannot write the report files" in err and "--no-write" in err and "Traceback" not in err
    code, err = _run(["report", str(run), "--max-failures", "-1"], capsys)
    assert code == 2 and "--max-failures must be 0 or more" in err
    assert main(["report", str(run), "--no-write"]) == 0




def test_huge_clutter_is_a_recorded_timeout_not_a_hang(tmp_path: Path) -> None:
    """Building the cluttered scene counts against --job-timeout, so a silly --clutter cannot run on for minutes.

    Run in a subprocess: the job time limit uses SIGALRM, which pytest-timeout already holds in this process.
    """
    from scaleplan.bench.jobs import Cause
    from scaleplan.bench.store import open_results

    run = tmp_path / "run"
    argv = ["bench", "--tasks", TASKS, "--ids", "light-kitchen", "--workers", "1", "--quiet",
            "--clutter", "100000", "--job-timeout", "0.2", "--out", str(run)]
    done = subprocess.run([sys.executable, "-m", "scaleplan.cli.main", *argv], capture_output=True, text=True,
                          timeout=30, check=False)  # a hang guard: without the limit this runs ~1 min
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr
    with open_results(run) as store:
        (job,) = list(store.results())
    assert job.cause is Cause.TIMEOUT, job
