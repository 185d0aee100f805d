"""Hostile input on every subcommand, every model-server fault, damaged stores: how each one ends.

    .venv/bin/python benchmarks/fuzz.py [--jobs 2] [--limit-s 60] [--random 60] [--seed 0] [--show KIND]

Each case runs ``scaleplan ...`` in a subprocess (the misbehaving model servers run here, on
127.0.0.1) and is put in one bin:

- **clear**: a documented exit code (0, 2, 3, 4, 5, 6), at most a few short lines on stderr, no
  traceback, and the case's own check passed (escaped markup printed as text, no key on disk, ...);
- **traceback**: a Python traceback, or an undocumented exit code (1, a signal);
- **hang**: still running after ``--limit-s`` seconds (then killed);
- **silently accepted**: a documented exit code but the wrong one (success for input that must be
  refused) or the case's check failed (a key stored, markup interpreted, rows lost);
- **unclear**: the right code, but an error message too long to read (a whole input echoed).

The table covers the bad inputs of ``tests/test_cli_bad_input.py``, the reproductions of issue 10
and ``--random`` generated ones (markup and control characters, junk task lines, junk YAML and
PDDL) from a fixed seed. Excluded on purpose: a 50 KB one-word instruction (the offline reasoner's
word similarity, tracked separately) and team sizes between 200 robots and the cap's error.
"""

from __future__ import annotations

import argparse
import os
import random
import sqlite3
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))

from llm_server import FAULTS, ChatServer, always  # noqa: E402
from test_hardening import _overwrite_pages  # noqa: E402
from test_hardening import _robots as _robots_yaml  # noqa: E402
from test_hardening import _task as _task_line  # noqa: E402

DOCUMENTED = frozenset({0, 2, 3, 4, 5, 6})
LIGHT_TASKS = ROOT / "tests" / "fixtures" / "bench" / "light-tasks.jsonl"
KEY = "sk-fuzz-SECRET-4242"
MAX_STDERR_CHARS = 1200
ESC = "\x1b"

Check = Callable[["Done"], str]
"""A case's own check of how it ended: '' when fine, else what went wrong."""


@dataclass(frozen=True)
class Done:
    code: int | None
    stdout: str
    stderr: str
    seconds: float
    tmp: Path


@dataclass(frozen=True)
class Case:
    kind: str
    name: str
    argv: tuple[str, ...]
    codes: frozenset[int]  # the acceptable exit codes
    check: Check | None = None
    env: tuple[tuple[str, str], ...] = ()
    setup: Callable[[Path], None] | None = None
    before: tuple[str, ...] = ()  # a scaleplan command run first (e.g. a bench to damage afterwards)


@dataclass
class Tally:
    bins: dict[str, list[str]] = field(default_factory=dict)

    def add(self, bin_name: str, what: str) -> None:
        self.bins.setdefault(bin_name, []).append(what)


BAD = frozenset({2})
MODEL = frozenset({3, 5})  # a failed stage (recorded) or an unusable backend
ANY = DOCUMENTED


def no_escape(done: Done) -> str:
    return "a raw ESC reached the terminal" if ESC in done.stdout + done.stderr else ""


def shows(text: str) -> Check:
    def check(done: Done) -> str:
        if ESC in done.stdout + done.stderr:
            return "a raw ESC reached the terminal"
        return "" if text in done.stdout + done.stderr else f"{text!r} was not printed as text"
    return check


def no_key_on_disk(done: Done) -> str:
    for path in done.tmp.rglob("*"):
        if path.is_file() and KEY.encode() in path.read_bytes():
            return f"the API key is stored in {path.name}"
    return ""


def says(*words: str) -> Check:
    def check(done: Done) -> str:
        missing = [w for w in words if w not in done.stderr]
        return f"stderr does not say {missing}" if missing else ""
    return check


def both(*checks: Check) -> Check:
    def check(done: Done) -> str:
        return next((m for m in (c(done) for c in checks) if m), "")
    return check


def _write(name: str, text: str | bytes) -> Callable[[Path], None]:
    def setup(tmp: Path) -> None:
        path = tmp / name
        path.parent.mkdir(parents=True, exist_ok=True)
        if isinstance(text, bytes):
            path.write_bytes(text)
        else:
            path.write_text(text, encoding="utf-8")
    return setup


def _team(n: int) -> str:
    return "robots:\n" + "".join(f"  - name: r{i}\n    skills: [GoToObject, SwitchOff]\n" for i in range(n))


LAUGHS = "a: &a [x, x, x, x, x, x, x, x, x]\n" + "".join(
    f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join('*' + chr(97 + i) for _ in range(9))}]\n" for i in range(8)
) + "robots: *i\n"


def _damage(path: Path, how: str) -> None:
    if how == "empty":
        path.write_bytes(b"")
    elif how == "pages":
        _overwrite_pages(path)
    else:
        db = sqlite3.connect(path)
        if how == "row":
            db.execute("UPDATE jobs SET result = '{not json'")
        elif how == "status":
            db.execute("UPDATE jobs SET status = 'exploded', result = replace(result, '\"ran\"', '\"exploded\"')")
        elif how == "schema":
            db.execute("UPDATE meta SET value = '99' WHERE key = 'schema_version'")
        db.commit()
        db.close()
    for side in ("-wal", "-shm"):
        Path(str(path) + side).unlink(missing_ok=True)


def _bench(out: str, *more: str) -> tuple[str, ...]:
    return ("bench", "--tasks", str(LIGHT_TASKS), "--ids", "light-kitchen", "--workers", "1", "--quiet",
            "--out", out, *more)


def _bench_file(out: str, *more: str) -> tuple[str, ...]:
    """A bench over the case's own {tmp}/tasks.jsonl."""
    return ("bench", "--tasks", "{tmp}/tasks.jsonl", "--workers", "1", "--quiet", "--out", out, *more)


def table_cases() -> list[Case]:
    """The bad inputs of tests/test_cli_bad_input.py (its table, run as a user runs them)."""
    import shlex

    import test_cli_bad_input as table

    cases = []
    for template, code, words in table.CASES:
        argv = tuple(shlex.split(template))
        cases.append(Case("cli table", template[:60], argv, frozenset({code}), says(words),
                          setup=table._files))
    return cases


def issue_cases(servers: dict[str, str]) -> list[Case]:
    """The reproductions listed in issue 10, one or more per bullet."""
    plan = ("plan",)
    light = "Switch off the light"
    cases = [
        # Rich markup and control characters, from the user and from the model.
        Case("markup", "closing tag in instruction", (*plan, f"{light} [/]"), ANY, shows("[/]")),
        Case("markup", "link markup in instruction", (*plan, f"{light} [link=file:///etc/passwd]x[/link]"), ANY,
             shows("[link=file:///etc/passwd]")),
        Case("markup", "bold markup in instruction", (*plan, f"{light} [bold red]loud[/]"), ANY,
             shows("[bold red]")),
        Case("markup", "OSC title escape", (*plan, f"{light} \x1b]0;pwned\x07"), ANY, no_escape),
        Case("markup", "clear-screen escape", (*plan, f"{light} \x1b[2J\x1b[H"), ANY, no_escape),
        Case("markup", "markup in --json", (*plan, f"{light} [/]", "--json"), ANY, no_escape),
        Case("markup", "robot named [/]", (*plan, light, "--robots", "{tmp}/r.yaml"), ANY, shows("[/]"),
             setup=_write("r.yaml", _robots_yaml("[/]"))),
        Case("markup", "robot named with ESC", (*plan, light, "--robots", "{tmp}/r.yaml"), ANY, no_escape,
             setup=_write("r.yaml", _robots_yaml("r\x1b[2J"))),
        Case("markup", "filter robot markup", ("filter", "--scene", "kitchen", "--goal-actions",
             "SwitchOff(LightSwitch)", "--robots", "{tmp}/r.yaml"), ANY, shows("[/]"),
             setup=_write("r.yaml", _robots_yaml("[/]"))),
        Case("markup", "markup in error message", ("filter", "--scene", "[/]nosuch", "--goal-actions",
             "SwitchOff(LightSwitch)"), BAD, shows("[/]nosuch")),
        Case("markup", "bench task with markup", _bench_file("{tmp}/run"), frozenset({0}), no_escape,
             setup=_write("tasks.jsonl", _task_line("[/]t", task=f"{light} [/] \x1b[2J"))),
        # Deep nesting.
        Case("nesting", "task line nested 5000 deep", ("bench", "--tasks", "{tmp}/deep.jsonl", "--out", "{tmp}/o"),
             BAD, setup=_write("deep.jsonl", "[" * 5000 + "]" * 5000 + "\n")),
        Case("nesting", "task object nested 5000 deep", ("bench", "--tasks", "{tmp}/deep.jsonl", "--out", "{tmp}/o"),
             BAD, setup=_write("deep.jsonl", '{"id": ' * 5000 + "1" + "}" * 5000 + "\n")),
        Case("nesting", "robots YAML nested 10000 deep", (*plan, light, "--robots", "{tmp}/deep.yaml"), BAD,
             setup=_write("deep.yaml", "robots: " + "[" * 10000 + "]" * 10000 + "\n")),
        Case("nesting", "robots JSON nested 10000 deep", (*plan, light, "--robots", "{tmp}/deep.json"), BAD,
             setup=_write("deep.json", '{"robots": ' + "[" * 10000 + "]" * 10000 + "}")),
        Case("nesting", "scene JSON nested 10000 deep", (*plan, light, "--scene", "{tmp}/deep.json"), BAD,
             setup=_write("deep.json", "[" * 10000 + "]" * 10000)),
        Case("nesting", "PDDL nested 10000 deep", ("graph", "--domain", "{tmp}/deep.pddl"), BAD,
             setup=_write("deep.pddl", "(" * 10000 + ")" * 10000)),
        # Task ids.
        Case("task ids", "300-character task id", _bench_file("{tmp}/run"), BAD, says("1 to 120"),
             setup=_write("tasks.jsonl", _task_line("x" * 300))),
        Case("task ids", "empty task id", _bench_file("{tmp}/run"), BAD,
             setup=_write("tasks.jsonl", _task_line(""))),
        Case("task ids", "blank task id", _bench_file("{tmp}/run"), BAD,
             setup=_write("tasks.jsonl", _task_line("   "))),
        Case("task ids", "ids a/b and a_b", ("bench", "--tasks", "{tmp}/tasks.jsonl", "--workers", "1", "--quiet",
             "--out", "{tmp}/run"), frozenset({0}), lambda d: _two_log_dirs(d),
             setup=_write("tasks.jsonl", _task_line("a/b") + "\n" + _task_line("a_b") + "\n")),
        Case("task ids", "id with control characters", _bench_file("{tmp}/run"), ANY, no_escape,
             setup=_write("tasks.jsonl", _task_line("t\x1b]0;x\x07\n"))),
        # int() limits and bad addresses.
        Case("numbers", "--robots superscript two", (*plan, light, "--robots", "²"), BAD),
        Case("numbers", "--robots 5000 digits", (*plan, light, "--robots", "9" * 5000), BAD),
        Case("numbers", "FloorPlan 5000 digits", (*plan, light, "--scene", "FloorPlan" + "9" * 5000), BAD),
        Case("numbers", "--clutter 5000 digits", ("filter", "--scene", "kitchen", "--goal-actions",
             "SwitchOff(LightSwitch)", "--clutter", "9" * 5000), BAD),
        Case("numbers", "bench --clutter 5000 digits", _bench("{tmp}/run", "--clutter", "9" * 5000), BAD,
             setup=_write("tasks.jsonl", _task_line())),
        Case("numbers", "task robot id 5000 digits", _bench_file("{tmp}/run"), BAD,
             setup=_write("tasks.jsonl", _task_line(**{"robot list": ["R"]}).replace('"R"', "9" * 5000))),
        Case("server", "base URL with a broken IPv6 host", (*plan, light, "--llm", "openai:m", "--base-url",
             "http://[::1/v1"), BAD, says("--base-url")),
        Case("server", "port above 65535", (*plan, light, "--llm", "openai:m", "--base-url",
             "http://127.0.0.1:99999/v1"), BAD, says("--base-url")),
        Case("server", "base URL not a URL", (*plan, light, "--llm", "openai:m", "--base-url", "not a url"), BAD,
             says("--base-url")),
        Case("server", "base URL ftp scheme", (*plan, light, "--llm", "openai:m", "--base-url", "ftp://x/v1"), BAD,
             says("--base-url")),
        Case("server", "non-ASCII API key", (*plan, light, "--llm", "openai:m", "--base-url", servers["ok"]), BAD,
             says("API key"), env=(("SCALEPLAN_API_KEY", "ключ"),)),
        Case("server", "multi-line API key", (*plan, light, "--llm", "openai:m", "--base-url", servers["ok"]), BAD,
             says("API key"), env=(("SCALEPLAN_API_KEY", "sk-abc\nInjected: 1"),)),
        Case("server", "bench non-ASCII API key", _bench("{tmp}/run", "--llm", "openai:m", "--base-url",
             servers["ok"]), BAD, env=(("SCALEPLAN_API_KEY", "ключ"),)),
        # Files that are not regular files, or too big.
        Case("files", "--tasks /dev/zero", ("bench", "--tasks", "/dev/zero", "--out", "{tmp}/o"), BAD),
        Case("files", "--problem /dev/zero", ("solve", "--domain", "household", "--problem", "/dev/zero"), BAD),
        Case("files", "--domain /dev/zero", ("graph", "--domain", "/dev/zero"), BAD),
        Case("files", "--scene /dev/zero", (*plan, light, "--scene", "/dev/zero"), BAD),
        Case("files", "--robots /dev/zero", (*plan, light, "--robots", "/dev/zero"), BAD),
        Case("files", "scripted:/dev/zero", (*plan, light, "--llm", "scripted:/dev/zero"), frozenset({5})),
        Case("files", "--tasks a directory", ("bench", "--tasks", "{tmp}", "--out", "{tmp}/o"), BAD),
        Case("files", "--tasks 40 MB", ("bench", "--tasks", "{tmp}/big.jsonl", "--out", "{tmp}/o"), BAD,
             setup=_write("big.jsonl", (_task_line() + "\n") * 200_000)),
        Case("files", "10 MB domain", ("graph", "--domain", "{tmp}/big.pddl"), BAD,
             setup=_write("big.pddl", "(define (domain d) (:predicates " + "(p) " * 2_500_000 + "))")),
        # Damaged result stores.
        *[Case("stores", f"report: {how}", ("report", "{tmp}/run"), BAD, before=_bench("{tmp}/run"),
               setup=None, check=None, env=(("FUZZ_DAMAGE", how),)) for how in ("row", "status", "schema", "pages")],
        *[Case("stores", f"bench resumes a store: {how}", _bench("{tmp}/run"), BAD, before=_bench("{tmp}/run"),
               env=(("FUZZ_DAMAGE", how),)) for how in ("empty", "pages", "schema")],
        Case("stores", "report on a read-only run directory", ("report", "{tmp}/run", "--no-write"), frozenset({0}),
             before=_bench("{tmp}/run"), env=(("FUZZ_DAMAGE", "readonly"),)),
        # YAML and robots.
        Case("robots", "YAML billion laughs", (*plan, light, "--robots", "{tmp}/laughs.yaml"), BAD,
             setup=_write("laughs.yaml", LAUGHS)),
        Case("robots", "YAML alias", (*plan, light, "--robots", "{tmp}/alias.yaml"), BAD,
             setup=_write("alias.yaml", "s: &s [GoToObject]\nrobots:\n  - name: r\n    skills: *s\n")),
        Case("robots", "100 000-character robot name", (*plan, light, "--robots", "{tmp}/r.yaml"), BAD,
             setup=_write("r.yaml", _robots_yaml("r" * 100_000))),
        Case("robots", "mass_capacity .nan", (*plan, light, "--robots", "{tmp}/r.yaml"), BAD,
             setup=_write("r.yaml", _robots_yaml(extra="    mass_capacity: .nan\n"))),
        Case("robots", "mass_capacity true", (*plan, light, "--robots", "{tmp}/r.yaml"), BAD,
             setup=_write("r.yaml", _robots_yaml(extra="    mass_capacity: true\n"))),
        Case("robots", "mass_capacity .inf", (*plan, light, "--robots", "{tmp}/r.yaml"), BAD,
             setup=_write("r.yaml", _robots_yaml(extra="    mass_capacity: -.inf\n"))),
        Case("robots", "1000 robots", (*plan, light, "--robots", "{tmp}/r.yaml"), BAD, says("robots"),
             setup=_write("r.yaml", _team(1000))),
        Case("robots", "skills not text", (*plan, light, "--robots", "{tmp}/r.yaml"), BAD,
             setup=_write("r.yaml", "robots:\n  - name: r\n    skills: [[GoToObject]]\n")),
        # Scenes and PDDL that would be silently wrong.
        Case("scenes", "negative object mass", (*plan, light, "--scene", "{tmp}/s.json"), BAD,
             setup=lambda tmp: _scene_with(tmp, mass=-1.0)),
        Case("scenes", "nan object mass", (*plan, light, "--scene", "{tmp}/s.json"), BAD,
             setup=lambda tmp: _scene_with(tmp, mass="nan")),
        Case("pddl", "duplicate action parameters", ("graph", "--domain", "{tmp}/dup.pddl"), BAD,
             setup=_write("dup.pddl", "(define (domain d) (:predicates (p ?a ?b)) (:action a :parameters (?x ?x) "
                                      ":precondition (p ?x ?x) :effect (not (p ?x ?x))))")),
        # Bounds.
        Case("bounds", "filter --clutter 1000000", ("filter", "--scene", "kitchen", "--goal-actions",
             "SwitchOff(LightSwitch)", "--clutter", "1000000"), BAD),
        Case("bounds", "bench --seeds 10^9", _bench_file("{tmp}/run", "--seeds", "1000000000"), BAD,
             setup=_write("tasks.jsonl", _task_line())),
        Case("bounds", "bench --workers 10^6", _bench("{tmp}/run", "--workers", "1000000"), BAD),
        Case("bounds", "error echoes a 100 000-character line", ("bench", "--tasks", "{tmp}/t.jsonl", "--out",
             "{tmp}/o"), BAD, setup=_write("t.jsonl", '{"id": "' + "x" * 100_000 + '", "floor_plan": 5}\n')),
        Case("bounds", "100 000-character instruction with spaces", (*plan, "light " * 20_000), ANY),
        Case("bounds", "100 000-character --goal-actions", ("filter", "--scene", "kitchen", "--goal-actions",
             "Fly(" + "A" * 100_000 + ")"), BAD),
        # Two runs on one directory.
        Case("bench", "second bench on a locked run directory", _bench("{tmp}/run"), BAD, says("in use"),
             env=(("FUZZ_LOCK", "1"),)),
        # --out written atomically.
        Case("out", "--out half written", (*plan, light, "--out", "{tmp}/out"), BAD,
             lambda d: "" if not (d.tmp / "out" / "domain.pddl").exists() else "a half set of files was left",
             setup=lambda tmp: (tmp / "out" / "plan.py").mkdir(parents=True)),
    ]
    for fault, url in servers.items():
        if fault == "ok":
            continue
        argv = (*plan, light, "--llm", "openai:m", "--base-url", url, "--no-cache", "--llm-timeout", "5",
                "--out", "{tmp}/out")
        check = both(no_key_on_disk, no_escape)
        codes = frozenset({0, 3}) if fault == "echo-key" else MODEL
        cases.append(Case("server", f"model server: {fault}", argv, codes, check, env=(("SCALEPLAN_API_KEY", KEY),)))
    cases.append(Case("server", "echoed key reaches the cache", (*plan, light, "--llm", "openai:m", "--base-url",
                      servers["echo-key"], "--llm-timeout", "5"), frozenset({0, 3}), no_key_on_disk,
                      env=(("SCALEPLAN_API_KEY", KEY), ("SCALEPLAN_CACHE", "{tmp}/cache.sqlite"))))
    return cases


def _two_log_dirs(done: Done) -> str:
    jobs = done.tmp / "run" / "jobs"
    dirs = [p for p in jobs.iterdir() if p.is_dir()] if jobs.is_dir() else []
    return "" if len(dirs) == 2 else f"{len(dirs)} log directories for 2 tasks"


def _scene_with(tmp: Path, *, mass: object) -> None:
    import json

    scene = json.loads((ROOT / "src" / "scaleplan" / "world" / "scenes" / "kitchen.json").read_text())
    for obj in scene["objects"]:
        if obj["type"] == "Egg":
            obj["mass"] = mass
    (tmp / "s.json").write_text(json.dumps(scene).replace('"nan"', "NaN"))


MARKUP = ["[/]", "[bold]", "[link=file:///etc/passwd]x[/link]", "[red on blue]", "\x1b[2J", "\x1b]0;t\x07", "\x07",
          "\x00", "\r", "\u202e", "[/", "]", "[[", "\\[/]", ":smile:", "\x9b31m", "[blink]"]


def random_cases(count: int, seed: int) -> list[Case]:
    """Generated inputs: markup and control characters in instructions and names, junk task lines, junk YAML."""
    rng = random.Random(seed)
    cases = []
    for i in range(count):
        pick = i % 4
        junk = "".join(rng.choice(MARKUP) + rng.choice(["", " ", "x", "Fridge"]) for _ in range(rng.randint(1, 6)))
        if pick == 0:
            cases.append(Case("random", f"instruction {i}", ("plan", f"Switch off the light {junk}"), ANY,
                              no_escape))
        elif pick == 1:
            cases.append(Case("random", f"robot name {i}", ("plan", "Switch off the light", "--robots",
                              "{tmp}/r.yaml"), frozenset({0, 2, 3}), no_escape,
                              setup=_write("r.yaml", _robots_yaml("r" + junk))))
        elif pick == 2:
            line = _task_line(f"t{i}")
            cut = rng.randint(0, len(line) - 1)
            mutated = line[:cut] + rng.choice(["", "[", "{", '"', "\\u0000", "\x00", junk]) + line[cut + 1:]
            codes = frozenset({0, 2}) if mutated != line else frozenset({0})
            cases.append(Case("random", f"task line {i}", ("bench", "--tasks", "{tmp}/t.jsonl",
                "--workers", "1", "--quiet", "--out", "{tmp}/run"), codes,
                no_escape, setup=_write("t.jsonl", mutated + "\n")))
        else:
            text = "".join(rng.choice(["robots:", "\n", "  - ", "name: ", "&a ", "*a ", "[", "]", "{", "}", ": ",
                                       "skills: [GoToObject]", "!!python/object:os.system ", "mass_capacity: ",
                                       "1e400", "-1", ".nan", "~", "'", '"', junk]) for _ in range(rng.randint(3, 20)))
            cases.append(Case("random", f"robots YAML {i}", ("plan", "Switch off the light", "--robots",
                              "{tmp}/r.yaml"), frozenset({0, 2, 3}), no_escape, setup=_write("r.yaml", text)))
    return cases


def _fill(value: str, tmp: Path) -> str:
    return value.replace("{tmp}", str(tmp))


def _scaleplan(argv: tuple[str, ...], tmp: Path, env: dict[str, str], limit_s: float) -> Done:
    started = time.monotonic()
    try:
        run = subprocess.run([sys.executable, "-m", "scaleplan.cli.main", *(_fill(a, tmp) for a in argv)],
                             capture_output=True, text=True, errors="replace", timeout=limit_s, env=env, cwd=tmp,
                             check=False)
    except subprocess.TimeoutExpired as exc:
        out = exc.stdout.decode("utf-8", "replace") if isinstance(exc.stdout, bytes) else exc.stdout or ""
        return Done(None, out, "", time.monotonic() - started, tmp)
    return Done(run.returncode, run.stdout, run.stderr, time.monotonic() - started, tmp)


def run_case(case: Case, limit_s: float) -> tuple[str, str, float]:
    """The bin a case falls in, why, and how long it took."""
    with tempfile.TemporaryDirectory(prefix="fuzz-") as name:
        tmp = Path(name)
        env = {k: v for k, v in os.environ.items() if k not in ("SCALEPLAN_API_KEY", "OPENAI_API_KEY")}
        env["SCALEPLAN_CACHE"] = str(tmp / "default-cache.sqlite")
        env.update({k: _fill(v, tmp) for k, v in case.env})
        if case.setup is not None:
            case.setup(tmp)
        if case.before:
            _scaleplan(case.before, tmp, env, limit_s)
        damage = env.pop("FUZZ_DAMAGE", "")
        if damage == "readonly":
            for path in (tmp / "run").rglob("*"):
                path.chmod(0o444 if path.is_file() else 0o555)
            (tmp / "run").chmod(0o555)
        elif damage:
            _damage(tmp / "run" / "results.sqlite", damage)
        holder = None
        if env.pop("FUZZ_LOCK", ""):
            holder = _hold_lock(tmp / "run", env)
        try:
            done = _scaleplan(case.argv, tmp, env, limit_s)
        finally:
            if holder is not None:
                holder.kill()
                holder.wait()
            if damage == "readonly":
                for path in [tmp / "run", *(tmp / "run").rglob("*")]:
                    path.chmod(0o755)
        return (*_judge(case, done), done.seconds)


def _hold_lock(run_dir: Path, env: dict[str, str]) -> subprocess.Popen[bytes]:
    """Another process holding the run directory's lock (as a running bench does)."""
    code = ("import sys, time; from pathlib import Path; from scaleplan.bench.store import lock_run_directory; "
            "lock = lock_run_directory(Path(sys.argv[1])); lock.__enter__(); print('locked', flush=True); "
            "time.sleep(120)")
    holder = subprocess.Popen([sys.executable, "-c", code, str(run_dir)], stdout=subprocess.PIPE, env=env)
    assert holder.stdout is not None
    holder.stdout.readline()
    return holder


def _judge(case: Case, done: Done) -> tuple[str, str]:
    if done.code is None:
        return "hang", f"still running after {done.seconds:.0f} s"
    if "Traceback" in done.stderr or done.code not in DOCUMENTED:
        last = done.stderr.strip().splitlines()[-1:] or [f"exit {done.code}"]
        return "traceback", last[0][:160]
    if done.code not in case.codes:
        return "silently accepted", f"exit {done.code}, expected {sorted(case.codes)}: {done.stderr.strip()[:160]}"
    problem = case.check(done) if case.check is not None else ""
    if problem:
        return "silently accepted", problem
    lines = done.stderr.strip().splitlines()
    if lines and lines[0].startswith("usage:"):  # argparse's own errors: the usage, then one line
        lines = lines[-1:]
    if sum(len(line) for line in lines) > MAX_STDERR_CHARS or len(lines) > 3:
        return "unclear", f"{len(done.stderr)} characters on stderr"
    return "clear", ""


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--jobs", type=int, default=2, help="cases run at once (default 2)")
    parser.add_argument("--limit-s", type=float, default=60.0, help="a case still running after this is a hang")
    parser.add_argument("--random", type=int, default=60, help="generated cases (default 60)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--only", default=None, help="only cases whose kind or name has one of these (comma-separated)")
    parser.add_argument("--show", default="", help="list the cases of these bins (comma-separated), or 'all'")
    args = parser.parse_args()
    servers: dict[str, ChatServer] = {}
    try:
        for fault, reply in {"ok": FAULTS["echo-key"], **FAULTS}.items():
            servers[fault] = ChatServer(always(reply))
            servers[fault].start()
        cases = table_cases() + issue_cases({k: s.url for k, s in servers.items()}) + random_cases(args.random,
                                                                                                   args.seed)
        if args.only:
            wanted = args.only.split(",")
            cases = [c for c in cases if any(w in c.kind or w in c.name for w in wanted)]
        tally = Tally()
        kinds: dict[str, dict[str, int]] = {}
        started = time.monotonic()
        with ThreadPoolExecutor(max_workers=args.jobs) as pool:
            outcomes = list(pool.map(lambda c: run_case(c, args.limit_s), cases))
        for case, (bin_name, why, _seconds) in zip(cases, outcomes, strict=True):
            tally.add(bin_name, f"{case.kind}: {case.name!r}: {why}")
            row = kinds.setdefault(case.kind, {})
            row[bin_name] = row.get(bin_name, 0) + 1
        elapsed = time.monotonic() - started
    finally:
        for server in servers.values():
            server.stop()
    bins = ("clear", "traceback", "hang", "silently accepted", "unclear")
    print(f"| kind | tried | {' | '.join(bins)} |")
    print(f"|---|---|{'---|' * len(bins)}")
    for kind, row in kinds.items():
        print(f"| {kind} | {sum(row.values())} | {' | '.join(str(row.get(b, 0)) for b in bins)} |")
    total = {b: len(tally.bins.get(b, [])) for b in bins}
    print(f"| **all** | **{len(cases)}** | {' | '.join(f'**{total[b]}**' for b in bins)} |")
    print(f"\ntried {len(cases)}: clear {total['clear']}, traceback {total['traceback']}, hang {total['hang']}, "
          f"silently accepted {total['silently accepted']}, unclear {total['unclear']} ({elapsed:.0f} s)")
    shown = bins if args.show == "all" else tuple(b for b in bins if b != "clear") if not args.show else \
        tuple(args.show.split(","))
    for bin_name in shown:
        for line in tally.bins.get(bin_name, []):
            print(f"  {bin_name}: {line}".replace(ESC, "\\x1b"))
    return 0 if total["clear"] == len(cases) else 1


if __name__ == "__main__":
    sys.exit(main())
