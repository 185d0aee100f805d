"""Start-up: wall and CPU time of short ``scaleplan`` commands, each a fresh process.

    .venv/bin/python benchmarks/startup.py [--repeat 7]

Every command runs once to warm the caches (byte code, the parsed built-in domain, lark's grammar),
then ``--repeat`` times; the table gives the median wall time, the fastest and slowest run, and the
median CPU time (user + system) of the process. Byte code is written and used as an installed package
would (``PYTHONDONTWRITEBYTECODE`` is removed from the commands' environment). Then one process calls
:func:`scaleplan.plan` twice: the first call pays for whatever loads once per process (language models of
the offline reasoner, if it has any), the second is the pipeline alone. The last row is the demo request
sent to a warm ``scaleplan serve`` over HTTP (its first request, which waits for the worker, not counted).
"""

from __future__ import annotations

import argparse
import http.client
import json
import os
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

DEMO = "Put the apple in the fridge and switch off the light"
BIN = Path(sys.executable).parent
SCALEPLAN = str(BIN / "scaleplan")
PYTHON = sys.executable

IN_PROCESS = f"""
import time
import scaleplan
start = time.perf_counter()
scaleplan.plan({DEMO!r}, execute=True)
first = time.perf_counter()
scaleplan.plan({DEMO!r}, execute=True)
second = time.perf_counter()
print(first - start, second - first)
"""

COMMANDS: list[tuple[str, list[str], str]] = [
    ("scaleplan --version", [SCALEPLAN, "--version"], "< 0.3 s"),
    ("scaleplan --help", [SCALEPLAN, "--help"], ""),
    ('python -c "import scaleplan"', [PYTHON, "-c", "import scaleplan"], ""),
    ("scaleplan graph --domain household", [SCALEPLAN, "graph", "--domain", "household"], ""),
    ("scaleplan plan DEMO (offline)", [SCALEPLAN, "plan", DEMO], ""),
    ("scaleplan plan DEMO --execute (the demo)", [SCALEPLAN, "plan", DEMO, "--execute"], "< 0.8 s"),
    ('python -c "import openai" (paid only with --llm openai:...)', [PYTHON, "-c", "import openai"], ""),
]

#: The offline reasoner's language models (spaCy's English pipeline and MiniLM), loaded as the demo loads them.
MODELS = "from scaleplan.reasoner import embeddings, parse; parse.load(); embeddings.embed(('warm up',))"
MODELS_LABEL = "loading the reasoner's language models (spaCy + MiniLM), in a fresh process"


def environment() -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    env["COLUMNS"] = "120"
    return env


def run_once(command: list[str], env: dict[str, str]) -> tuple[float, float, str]:
    """(wall seconds, CPU seconds, stdout) of one run; a failing command stops the benchmark."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True, env=env, check=False)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(command)} exited {done.returncode}: {done.stderr[-500:]}")
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, done.stdout


def seconds(value: float) -> str:
    return f"{value:.3f}"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7, help="timed runs per command (default 7; at least 5)")
    args = parser.parse_args()
    if args.repeat < 5:
        parser.error("--repeat must be at least 5 (the table reports medians)")
    env = environment()
    print(f"{args.repeat} runs each after one warm-up; {os.cpu_count()} CPUs; load average "
          f"{os.getloadavg()[0]:.2f} at the start\n")
    print("| command | median wall s | fastest | slowest | median CPU s | target |")
    print("|---|---|---|---|---|---|")
    medians: dict[str, tuple[float, float]] = {}
    for label, command, target in [*COMMANDS, (MODELS_LABEL, [PYTHON, "-c", MODELS], "")]:
        run_once(command, env)
        runs = [run_once(command, env) for _ in range(args.repeat)]
        walls = [w for w, _, _ in runs]
        cpus = [c for _, c, _ in runs]
        medians[label] = (statistics.median(walls), statistics.median(cpus))
        shown = label if label == MODELS_LABEL else f"`{label}`"
        print(f"| {shown} | {seconds(statistics.median(walls))} | {seconds(min(walls))} | "
              f"{seconds(max(walls))} | {seconds(statistics.median(cpus))} | {target} |", flush=True)
    demo, models = medians["scaleplan plan DEMO --execute (the demo)"], medians[MODELS_LABEL]
    share = models[0] / demo[0] if demo[0] else 0.0
    note = (f"\nthe models' load alone takes {share:.0%} of the demo's median wall time (it also imports much of"
            " what the demo needs, so the two do not subtract); the pipeline alone is the second in-process call")
    run_once([PYTHON, "-c", IN_PROCESS], env)
    pairs = [run_once([PYTHON, "-c", IN_PROCESS], env)[2].split() for _ in range(args.repeat)]
    for index, label in enumerate(("first scaleplan.plan() in a process (imports the pipeline)",
                                   "second scaleplan.plan(), same process")):
        values = [float(p[index]) for p in pairs]
        print(f"| {label} | {seconds(statistics.median(values))} | {seconds(min(values))} | "
              f"{seconds(max(values))} | | |")
    served = serve_times(env, args.repeat)
    print(f"| POST /plan to a warm `scaleplan serve` (--execute) | {seconds(statistics.median(served))} | "
          f"{seconds(min(served))} | {seconds(max(served))} | | |")
    print(note)
    print(f"\nload average {os.getloadavg()[0]:.2f} at the end")


def serve_times(env: dict[str, str], repeat: int) -> list[float]:
    """Wall seconds of POST /plan (the demo, executed) to a warm ``scaleplan serve``, one request at a time."""
    server = subprocess.Popen([SCALEPLAN, "serve", "--port", "0"], env=env, stderr=subprocess.PIPE, text=True)
    try:
        assert server.stderr is not None
        banner = server.stderr.readline()
        port = int(banner.split("http://127.0.0.1:")[1].split()[0])
        body = json.dumps({"instruction": DEMO, "execute": True})
        times = []
        for _ in range(repeat + 1):  # the first waits for the worker's start and warm-up: not counted
            connection = http.client.HTTPConnection("127.0.0.1", port, timeout=600)
            start = time.perf_counter()
            connection.request("POST", "/plan", body=body, headers={"Content-Type": "application/json"})
            answer = connection.getresponse()
            answer.read()
            times.append(time.perf_counter() - start)
            connection.close()
            if answer.status != 200:
                raise SystemExit(f"POST /plan answered {answer.status}")
        return times[1:]
    finally:
        server.terminate()
        server.wait(30)


if __name__ == "__main__":
    main()
