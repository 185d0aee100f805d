"""A benchmark run killed with SIGKILL mid-run and restarted with the same command loses and duplicates nothing."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

TESTS = Path(__file__).parent
TASKS = TESTS / "fixtures" / "bench" / "builtin-tasks.jsonl"

# The CLI, with the test double methods registered (a fake that sleeps $SCALEPLAN_FAKE_SLEEP per job).
LAUNCH = (
    "import sys; sys.path.insert(0, sys.argv[1]); import bench_fakes; bench_fakes.register(); "
    "from scaleplan.cli.main import main; sys.exit(main(sys.argv[2:]))"
)


def _command(out: Path, workers: int) -> list[str]:
    return [sys.executable, "-c", LAUNCH, str(TESTS), "bench", "--tasks", str(TASKS), "--methods", "fake,fake-model",
            "--clutter", "0,5,10", "--out", str(out), "--workers", str(workers), "--quiet"]


def _rows(out: Path) -> list[tuple[object, ...]]:
    db = sqlite3.connect(out / "results.sqlite")
    try:
        return db.execute("SELECT task_id, method, seed, clutter, llm, status, complete, gcr, result FROM jobs "
                          "ORDER BY task_id, method, seed, clutter, llm").fetchall()
    finally:
        db.close()


def _count(out: Path) -> int:
    try:
        return len(_rows(out))
    except sqlite3.Error:
        return 0


@pytest.mark.parametrize("workers", [1, 2])
def test_kill_minus_nine_then_resume(tmp_path: Path, workers: int) -> None:
    env = {**os.environ, "SCALEPLAN_FAKE_SLEEP": "0.4"}  # slow enough that a loaded machine still kills mid-run
    out = tmp_path / "run"
    total = 4 * 2 * 3  # tasks x methods x clutter levels
    process = subprocess.Popen(_command(out, workers), env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               start_new_session=True)
    deadline = time.monotonic() + 60
    while _count(out) < 14 and time.monotonic() < deadline and process.poll() is None:
        time.sleep(0.05)
    if process.poll() is not None:
        _, stderr = process.communicate()
        pytest.fail(f"the run ended (exit {process.returncode}) before it could be killed: {stderr.decode()[-2000:]}")
    os.killpg(process.pid, signal.SIGKILL)  # the CLI and its worker processes, at once
    process.wait()
    process.communicate()
    partial = _count(out)
    assert 12 <= partial < total, f"the kill should land mid-run, got {partial} of {total} rows"

    rerun = subprocess.run(_command(out, workers), env=env, capture_output=True, text=True, timeout=120)
    assert rerun.returncode == 0, rerun.stderr
    assert f"{partial} already done" in rerun.stdout
    rows = _rows(out)
    keys = [r[:5] for r in rows]
    assert len(rows) == total and len(set(keys)) == total

    clean = tmp_path / "clean"
    fresh = subprocess.run(_command(clean, workers), env={**env, "SCALEPLAN_FAKE_SLEEP": "0"}, capture_output=True,
                           text=True, timeout=60)
    assert fresh.returncode == 0, fresh.stderr
    assert [r[:8] for r in _rows(clean)] == [r[:8] for r in rows]
