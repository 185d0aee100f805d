"""Output to a pipe or a file: plain text, no wrapping, and `bench` says what it did as it goes."""

from __future__ import annotations

import subprocess
import sys

from conftest import REPO

LONG = "Put the apple in the fridge and switch off the light and then open the cabinet and close the drawer"


def scaleplan(*argv: str) -> subprocess.CompletedProcess[str]:
    command = [sys.executable, "-m", "scaleplan.cli.main", *argv]
    return subprocess.run(command, capture_output=True, text=True, timeout=300, cwd=REPO,
                          env={"PATH": "/usr/bin:/bin", "COLUMNS": "80", "TERM": "xterm-256color"})


def test_piped_plan_output_is_plain_and_unwrapped() -> None:
    done = scaleplan("plan", LONG)
    assert done.returncode == 0, done.stderr
    first = done.stdout.splitlines()[0]
    assert first.startswith(LONG) and len(first) > 80  # the instruction's line was not wrapped at 80 columns
    assert "\x1b[" not in done.stdout  # no colour codes


def test_bench_prints_a_line_per_finished_job_when_not_on_a_terminal(tmp_path: object) -> None:
    done = scaleplan("bench", "--tasks", "tests/fixtures/bench/builtin-tasks.jsonl", "--methods", "scale-plan",
                     "--workers", "1", "--out", str(tmp_path))
    assert done.returncode == 0, done.stderr
    progress = [line for line in done.stderr.splitlines() if line.startswith("[")]
    assert [line.split("]")[0] for line in progress] == ["[1/4", "[2/4", "[3/4", "[4/4"]
    assert all(line.endswith(": ok") for line in progress)
