"""Issue 10's reproductions: every hostile input, server fault and damaged store ends in a clear error,
a bounded run or a recorded failure (never a traceback, a hang or a silent wrong answer).

Inputs go through ``main()`` in this process (one line on stderr, the documented exit code); server
faults go through the real backend against ``llm_server.FAULTS`` on 127.0.0.1.
"""

from __future__ import annotations

import json
import sqlite3
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from llm_server import FAULTS, ChatServer, Reply, always
from scaleplan.bench.jobs import JobKey
from scaleplan.bench.store import RESULTS_FILE, lock_run_directory, open_results
from scaleplan.cli.main import main
from scaleplan.errors import ModelError, ModelUnreachableError
from scaleplan.files import write_files
from scaleplan.llm import CachedModel, ModelRequest, ResponseCache, thaw
from scaleplan.llm.openai_backend import OpenAIChatModel
from scaleplan.printable import markup_safe, printable

FIXTURES = Path(__file__).resolve().parent / "fixtures"
TASKS = str(FIXTURES / "bench" / "light-tasks.jsonl")
KEY = "sk-harden-SECRET-77"
LIGHT = "Switch off the light"


def _task(task_id: str = "t1", **fields: object) -> str:
    record: dict[str, object] = {"id": task_id, "floor_plan": "kitchen", "category": "simple", "task": LIGHT,
                                 "robot list": [1], "robots": "default",
                                 "object_states": [{"name": "LightSwitch", "contains": [], "state": "OFF"}]}
    record.update(fields)
    return json.dumps(record)


def _robots(name: str = "robot1", extra: str = "") -> str:
    return f"robots:\n  - name: {json.dumps(name)}\n    skills: [GoToObject, SwitchOff]\n{extra}"


def _kitchen_with_egg_mass(mass: float) -> str:
    scene = json.loads((Path(__file__).resolve().parent.parent / "src" / "scaleplan" / "world" / "scenes" /
                        "kitchen.json").read_text())
    for obj in scene["objects"]:
        if obj["type"] == "Egg":
            obj["mass"] = mass
    return json.dumps(scene)


FILES: dict[str, Callable[[], str]] = {
    "deep.jsonl": lambda: "[" * 5000 + "]" * 5000 + "\n",
    "deep-object.jsonl": lambda: '{"id": ' * 5000 + "1" + "}" * 5000 + "\n",
    "deep.yaml": lambda: "robots: " + "[" * 10_000 + "]" * 10_000 + "\n",
    "deep.json": lambda: "[" * 10_000 + "]" * 10_000,
    "laughs.yaml": lambda: "a: &a [x, x, x, x, x, x, x, x, x]\nb: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
                           "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]\nrobots: *c\n",
    "long-name.yaml": lambda: _robots("r" * 100_000),
    "nan-mass.yaml": lambda: _robots(extra="    mass_capacity: .nan\n"),
    "true-mass.yaml": lambda: _robots(extra="    mass_capacity: true\n"),
    "team-1000.yaml": lambda: "robots:\n" + "".join(f"  - name: r{i}\n    skills: [GoToObject]\n" for i in range(1000)),
    "empty-id.jsonl": lambda: _task("") + "\n",
    "long-line.jsonl": lambda: _task(object_states=[{"contains": ["x" * 100_000]}]) + "\n",
    "robot-id.jsonl": lambda: _task(**{"robot list": ["R"]}).replace('"R"', "9" * 5000) + "\n",
    "negative-mass.json": lambda: _kitchen_with_egg_mass(-1.0),
    "dup.pddl": lambda: "(define (domain d) (:predicates (p ?a ?b)) (:action a :parameters (?x ?x) "
                        ":precondition (p ?x ?x) :effect (not (p ?x ?x))))",
    "big.pddl": lambda: "(define (domain d) (:predicates " + "(p) " * 300_000 + "))",
}

# (command line with {tmp}/FILE, exit code, words the error must contain)
CASES: list[tuple[str, int, str]] = [
    ("bench --tasks {tmp}/deep.jsonl --out {tmp}/r", 2, "nested too deeply"),
    ("bench --tasks {tmp}/deep-object.jsonl --out {tmp}/r", 2, "nested too deeply"),
    (f"plan '{LIGHT}' --robots {{tmp}}/deep.yaml", 2, "nested too deeply"),
    (f"plan '{LIGHT}' --robots {{tmp}}/deep.json", 2, "nested too deeply"),
    (f"plan '{LIGHT}' --scene {{tmp}}/deep.json", 2, "nested too deeply"),
    ("bench --tasks {tmp}/empty-id.jsonl --out {tmp}/r", 2, "field 'id' must be 1 to 120 printable characters"),
    ("bench --tasks {tmp}/long-line.jsonl --out {tmp}/r", 2, "characters)"),
    ("bench --tasks {tmp}/robot-id.jsonl --out {tmp}/r", 2, "digits"),
    (f"plan '{LIGHT}' --robots ²", 2, "neither SMART-LLM ids"),
    (f"plan '{LIGHT}' --robots {'9' * 5000}", 2, "small whole numbers"),
    (f"plan '{LIGHT}' --scene FloorPlan{'9' * 5000}", 2, "unknown scene"),
    (f"filter --scene kitchen --goal-actions SwitchOff(LightSwitch) --clutter {'9' * 5000}", 2,
     "(5000 characters)"),
    (f"bench --tasks {TASKS} --clutter {'9' * 5000} --out {{tmp}}/r", 2, "--clutter takes whole numbers"),
    ("filter --scene kitchen --goal-actions SwitchOff(LightSwitch) --clutter 1000000", 2, "at most 100000"),
    (f"bench --tasks {TASKS} --seeds 1000000000 --out {{tmp}}/r", 2, "--seeds must be from 1 to 10000"),
    (f"bench --tasks {TASKS} --workers 1000000 --out {{tmp}}/r", 2, "--workers must be at most"),
    (f"plan '{LIGHT}' --llm openai:m --base-url http://[::1/v1", 2, "--base-url"),
    (f"plan '{LIGHT}' --llm openai:m --base-url http://127.0.0.1:99999/v1", 2, "Port out of range"),
    (f"plan '{LIGHT}' --llm openai:m --base-url 'not a url'", 2, "--base-url"),
    (f"plan '{LIGHT}' --llm openai:m --base-url ftp://host/v1", 2, "http:// or https://"),
    ("bench --tasks /dev/zero --out {tmp}/r", 2, "not a regular file"),
    ("solve --domain household --problem /dev/zero", 2, "not a regular file"),
    ("graph --domain {tmp}/big.pddl", 2, "larger than the 1 MB"),
    (f"plan '{LIGHT}' --scene /dev/zero", 2, "scene"),
    (f"plan '{LIGHT}' --llm scripted:/dev/zero", 5, "not a regular file"),
    (f"plan '{LIGHT}' --robots {{tmp}}/laughs.yaml", 2, "aliases"),
    (f"plan '{LIGHT}' --robots {{tmp}}/long-name.yaml", 2, "at most 64 printable characters"),
    (f"plan '{LIGHT}' --robots {{tmp}}/nan-mass.yaml", 2, "mass_capacity must be a finite number"),
    (f"plan '{LIGHT}' --robots {{tmp}}/true-mass.yaml", 2, "mass_capacity must be a finite number"),
    (f"plan '{LIGHT}' --robots {{tmp}}/team-1000.yaml", 2, "more than the 200"),
    (f"plan '{LIGHT}' --scene {{tmp}}/negative-mass.json", 2, "must be 0 or more kg"),
    ("graph --domain {tmp}/dup.pddl", 2, "parameter ?x is listed twice"),
]


def _run(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    try:
        code = main(argv)
    except SystemExit as exc:
        code = int(exc.code) if isinstance(exc.code, int) else 2
    captured = capsys.readouterr()
    return code, captured.out, captured.err


@pytest.fixture
def tmp(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    for var in ("SCALEPLAN_DATA", "SCALEPLAN_API_KEY", "OPENAI_API_KEY", "SCALEPLAN_BASE_URL"):
        monkeypatch.delenv(var, raising=False)
    monkeypatch.setenv("SCALEPLAN_CACHE", str(tmp_path / "cache.sqlite"))
    return tmp_path


@pytest.mark.parametrize(("line", "code", "words"), CASES, ids=[c[0][:60] for c in CASES])
def test_hostile_input_is_a_clear_error(line: str, code: int, words: str, tmp: Path,
                                        capsys: pytest.CaptureFixture[str]) -> None:
    import shlex

    argv = [part.replace("{tmp}", str(tmp)) for part in shlex.split(line)]
    for part in argv:
        name = Path(part).name
        if part.startswith(str(tmp)) and name in FILES:
            Path(part).write_text(FILES[name](), encoding="utf-8")
    got, _, err = _run(argv, capsys)
    assert got == code, err
    assert words in err
    assert "Traceback" not in err
    lines = err.strip().splitlines()
    if lines[0].startswith("usage:"):  # argparse's own: the usage, then one line
        lines = lines[-1:]
    assert len(lines) == 1 and len(lines[0]) < 1200, err  # one readable line, never a whole input
    assert not (tmp / "r").exists(), "a refused bench must not create its run directory"


@pytest.mark.parametrize("key", ["ключ", "sk-abc\nInjected: 1", "sk abc"])
def test_api_key_a_header_cannot_carry_is_bad_input(key: str, tmp: Path, monkeypatch: pytest.MonkeyPatch,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setenv("SCALEPLAN_API_KEY", key)
    got, _, err = _run(["plan", LIGHT, "--llm", "openai:m", "--base-url", "http://127.0.0.1:9/v1"], capsys)
    assert got == 2 and "API key in SCALEPLAN_API_KEY" in err
    assert key not in err


# --- printing what users and models wrote -----------------------------------------------------------------------

MARKUP = ["[/]", "[link=file:///etc/passwd]x[/link]", "[bold red]loud[/]", "[/bold]"]


@pytest.mark.parametrize("text", MARKUP)
def test_markup_in_the_instruction_is_printed_as_text(text: str, tmp: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    got, out, err = _run(["plan", f"{LIGHT} {text}"], capsys)
    assert got in (0, 3, 6), err
    assert text in out


@pytest.mark.parametrize("text", ["\x1b]0;pwned\x07", "\x1b[2J\x1b[H", "\x9b31m", "\u202eevil"])
def test_control_characters_never_reach_the_terminal(text: str, tmp: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    got, out, err = _run(["plan", f"{LIGHT} {text}"], capsys)
    assert got in (0, 3, 6), err
    assert not any(c in out + err for c in "\x1b\x07\x9b\u202e")


def test_robot_named_markup_in_plan_and_filter(tmp: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp / "r.yaml").write_text(_robots("[/]"))
    got, out, err = _run(["plan", LIGHT, "--robots", str(tmp / "r.yaml")], capsys)
    assert got == 0, err
    assert "[/]" in out
    got, out, err = _run(["filter", "--scene", "kitchen", "--goal-actions", "SwitchOff(LightSwitch)",
                          "--robots", str(tmp / "r.yaml")], capsys)
    assert got == 0, err
    assert "[/]" in out


def test_printable_cuts_long_text_and_says_so() -> None:
    assert printable("x" * 100_000).endswith("… (100000 characters)")
    assert len(printable("x" * 100_000)) == 400
    assert markup_safe("[/]") == "\\[/]"


# --- task ids and log directories ----------------------------------------------------------------------------


def test_long_task_id_is_stored_and_resumes(tmp: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp / "t.jsonl").write_text(_task("x" * 120) + "\n")
    argv = ["bench", "--tasks", str(tmp / "t.jsonl"), "--workers", "1", "--quiet", "--out", str(tmp / "run")]
    assert _run(argv, capsys)[0] == 0
    got, out, _ = _run(argv, capsys)
    assert got == 0 and "1 already done" in out
    (log,) = (tmp / "run" / "jobs").iterdir()
    assert len(log.name) <= 120 and (log / "result.json").is_file()


def test_ids_that_sanitise_alike_keep_their_own_logs(tmp: Path, capsys: pytest.CaptureFixture[str]) -> None:
    (tmp / "t.jsonl").write_text(_task("a/b") + "\n" + _task("a_b") + "\n")
    got, _, err = _run(["bench", "--tasks", str(tmp / "t.jsonl"), "--workers", "1", "--quiet",
                        "--out", str(tmp / "run")], capsys)
    assert got == 0, err
    logs = sorted((tmp / "run" / "jobs").iterdir())
    assert len(logs) == 2
    assert {json.loads((d / "result.json").read_text())["key"]["task_id"] for d in logs} == {"a/b", "a_b"}


def test_slugs_are_unique_and_bounded() -> None:
    keys = [JobKey(t, "scale-plan", 0, 0, llm) for t in ("a/b", "a_b", "a__b", "a b", "x" * 300)
            for llm in ("offline", "openai:gpt-4o")]
    slugs = [k.slug for k in keys]
    assert len(set(slugs)) == len(slugs)
    assert all(len(s) <= 120 for s in slugs)
    assert JobKey("mat2r-001", "scale-plan", 0, 100, "offline").slug == "mat2r-001__scale-plan__s0__c100__offline"


def test_logs_that_cannot_be_written_keep_the_row(tmp: Path, capsys: pytest.CaptureFixture[str]) -> None:
    run = tmp / "run"
    (run / "jobs").mkdir(parents=True)
    (run / "jobs" / "light-kitchen__scale-plan__s0__c0__offline").write_text("a file where the log dir goes")
    got, _, err = _run(["bench", "--tasks", TASKS, "--ids", "light-kitchen", "--workers", "1", "--quiet",
                        "--out", str(run)], capsys)
    assert got == 0, err
    assert "logs not written" in err
    with open_results(run) as store:
        assert store.count() == 1


# --- result stores --------------------------------------------------------------------------------------------


def _bench_once(run: Path, capsys: pytest.CaptureFixture[str]) -> list[str]:
    argv = ["bench", "--tasks", TASKS, "--ids", "light-kitchen", "--workers", "1", "--quiet", "--out", str(run)]
    assert _run(argv, capsys)[0] == 0
    return argv


def _sql(path: Path, statement: str) -> None:
    db = sqlite3.connect(path)
    db.execute(statement)
    db.commit()
    db.close()


def _overwrite_pages(path: Path) -> None:
    data = bytearray(path.read_bytes())
    for offset in range(4096, len(data), 4096):
        data[offset + 8: offset + 200] = b"\xa5" * 192
    path.write_bytes(bytes(data))


DAMAGE: dict[str, Callable[[Path], None]] = {
    "unparsable row": lambda p: _sql(p, "UPDATE jobs SET result = '{not json'"),
    "unknown status": lambda p: _sql(p, "UPDATE jobs SET result = replace(result, '\"ran\"', '\"exploded\"')"),
    "other schema": lambda p: _sql(p, "UPDATE meta SET value = '99' WHERE key = 'schema_version'"),
    "overwritten pages": _overwrite_pages,
    "empty file": lambda p: p.write_bytes(b""),
}
WORDS = {"unparsable row": "cannot be read", "unknown status": "cannot be read", "other schema": "schema version 99",
         "overwritten pages": "damaged", "empty file": "is empty (0 bytes)"}


@pytest.mark.parametrize("damage", sorted(DAMAGE))
def test_damaged_store_is_named_by_report_and_bench(damage: str, tmp: Path,
                                                    capsys: pytest.CaptureFixture[str]) -> None:
    run = tmp / "run"
    argv = _bench_once(run, capsys)
    DAMAGE[damage](run / RESULTS_FILE)
    for side in ("-wal", "-shm"):
        Path(str(run / RESULTS_FILE) + side).unlink(missing_ok=True)
    got, _, err = _run(["report", str(run), "--no-write"], capsys)
    assert got == 2 and WORDS[damage] in err and "Traceback" not in err, err
    if damage in ("unparsable row", "unknown status"):
        return  # bench reads keys only: those rows still count as done, as they are
    got, out, err = _run(argv, capsys)
    assert got == 2 and WORDS[damage] in err, out + err


def test_report_reads_a_read_only_run_directory(tmp: Path, capsys: pytest.CaptureFixture[str]) -> None:
    run = tmp / "run"
    _bench_once(run, capsys)
    paths = [run, *run.rglob("*")]
    try:
        for path in paths:
            path.chmod(0o555 if path.is_dir() else 0o444)
        got, out, err = _run(["report", str(run), "--no-write"], capsys)
    finally:
        for path in paths:
            path.chmod(0o755)
    assert got == 0, err
    assert "light-kitchen" in out or "scale-plan" in out


def test_second_bench_on_a_locked_directory_is_refused(tmp: Path, capsys: pytest.CaptureFixture[str]) -> None:
    run = tmp / "run"
    code = ("import sys, time; from pathlib import Path; from scaleplan.bench.store import lock_run_directory; "
            "lock = lock_run_directory(Path(sys.argv[1])); lock.__enter__(); print('locked', flush=True); "
            "time.sleep(60)")
    holder = subprocess.Popen([sys.executable, "-c", code, str(run)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "locked"
        got, _, err = _run(["bench", "--tasks", TASKS, "--ids", "light-kitchen", "--workers", "1", "--quiet",
                            "--out", str(run)], capsys)
    finally:
        holder.kill()
        holder.wait()
    assert got == 2 and "in use by another scaleplan bench" in err
    assert not (run / RESULTS_FILE).exists()
    with lock_run_directory(run):  # released when its holder died
        pass


# --- outputs ---------------------------------------------------------------------------------------------------


def test_out_is_all_or_nothing(tmp: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp / "out"
    (out / "plan.py").mkdir(parents=True)
    got, _, err = _run(["plan", LIGHT, "--out", str(out)], capsys)
    assert got == 2 and "cannot write the outputs" in err
    assert sorted(p.name for p in out.iterdir()) == ["plan.py"]


def test_write_files_leaves_no_partial_file(tmp_path: Path) -> None:
    write_files(tmp_path, {"a.txt": "1", "b.txt": "2"})
    assert sorted(p.name for p in tmp_path.iterdir()) == ["a.txt", "b.txt"]
    (tmp_path / "c.txt").mkdir()
    with pytest.raises(OSError):
        write_files(tmp_path, {"a.txt": "new", "c.txt": "3"})
    assert (tmp_path / "a.txt").read_text() == "1"
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".partial")]


# --- model server faults -------------------------------------------------------------------------------------

SCHEMA = {"type": "object", "required": ["objects"], "additionalProperties": False,
          "properties": {"objects": {"type": "array", "items": {"type": "string"}}}}


def _request() -> ModelRequest:
    return ModelRequest.chat("You plan.", "Which objects?", schema=SCHEMA, schema_name="relevant_objects")


# fault -> (error class, words); None: the answer comes back (as a parse failure for the repair round)
SERVER_FAULTS: dict[str, tuple[type[ModelError], str] | None] = {
    "not-json": (ModelError, "not a chat completion"),
    "truncated-json": (ModelError, "not a chat completion"),
    "deep-envelope": (ModelError, "nested too deeply"),
    "deep-answer": None,
    "empty-body": (ModelError, "not a chat completion"),
    "null-choices": (ModelError, "did not answer like an OpenAI chat-completions endpoint"),
    "retry-after-nan": (ModelUnreachableError, "kept answering HTTP 429"),
    "retry-after-inf": (ModelUnreachableError, "kept answering HTTP 429"),
    "retry-after-negative": (ModelUnreachableError, "kept answering HTTP 503"),
    "status-500": (ModelUnreachableError, "kept answering HTTP 500"),
    "drip": (ModelUnreachableError, "did not finish answering within 2 s"),
    "huge-body": (ModelError, "cap"),
    "redirect-other-origin": (ModelError, "another origin"),
    "hang": (ModelUnreachableError, "within 2 s"),
    "echo-key": None,
}


def test_every_fault_has_a_case() -> None:
    assert set(SERVER_FAULTS) == set(FAULTS)


@pytest.mark.parametrize("fault", sorted(SERVER_FAULTS))
def test_server_fault_is_a_model_error_within_the_deadline(fault: str) -> None:
    expected = SERVER_FAULTS[fault]
    with ChatServer(always(FAULTS[fault])) as server:
        model = OpenAIChatModel("m", base_url=server.url, api_key=KEY, timeout_s=2.0, backoff_s=0.01)
        started = time.monotonic()
        try:
            if expected is None:
                answer = model.complete(_request())
                assert KEY not in answer.text
                assert answer.value is not None or answer.parse_error
            else:
                with pytest.raises(expected[0], match=expected[1]) as raised:
                    model.complete(_request())
                assert KEY not in str(raised.value)
        finally:
            model.close()
        elapsed = time.monotonic() - started
    assert elapsed < 10, f"{fault}: the call outlived its 2 s deadline by far ({elapsed:.1f} s)"  # a hang guard


def test_echoed_key_is_stored_nowhere(tmp_path: Path) -> None:
    with ChatServer(always(Reply(content='{"objects": ["{key}"]}', echo_key=True))) as server:
        inner = OpenAIChatModel("m", base_url=server.url, api_key=KEY, timeout_s=5.0)
        model = CachedModel(inner, ResponseCache(tmp_path / "cache.sqlite"))
        answer: Any = model.complete(_request())
        inner.close()
        model.close() if hasattr(model, "close") else None
    assert thaw(answer.value) == {"objects": ["***"]}
    for path in tmp_path.iterdir():
        assert KEY.encode() not in path.read_bytes(), path.name


def test_plan_with_an_echoing_server_keeps_the_key_out_of_calls_jsonl(tmp: Path, monkeypatch: pytest.MonkeyPatch,
                                                                     capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setenv("SCALEPLAN_API_KEY", KEY)
    with ChatServer(always(FAULTS["echo-key"])) as server:
        got, _, err = _run(["plan", LIGHT, "--llm", "openai:m", "--base-url", server.url, "--llm-timeout", "5",
                            "--out", str(tmp / "out")], capsys)
    assert got in (0, 3, 6), err
    calls = (tmp / "out" / "calls.jsonl").read_text()
    assert calls and KEY not in calls and "***" in calls
