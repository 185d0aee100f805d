"""``kill -9`` a running ``scaleplan bench`` again and again, resume it each time, and count what was lost.

    .venv/bin/python benchmarks/kill_resume.py [--kills 12] [--seed 0] [--workers 2]

Each round starts the same bench command on one run directory and sends SIGKILL to its whole
process group (the CLI and its worker processes) after a random 4-16 s; after the last kill the
command runs to the end. Printed: the rows stored after each kill, and at the end the rows expected,
the rows stored, rows lost, duplicate keys, rows that do not parse, and SQLite's integrity check.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
TASKS = ROOT / "tests" / "fixtures" / "bench" / "builtin-tasks.jsonl"
METHODS = "scale-plan,verified,no-ef"
SEEDS = 2


def _rows(store: Path) -> int:
    if not store.exists():
        return 0
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True)
    try:
        return int(db.execute("SELECT COUNT(*) FROM jobs").fetchone()[0])
    except sqlite3.DatabaseError:
        return 0
    finally:
        db.close()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--kills", type=int, default=12)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    tasks = [json.loads(line) for line in TASKS.read_text().splitlines() if line.strip()]
    expected = len(tasks) * len(METHODS.split(",")) * SEEDS
    with tempfile.TemporaryDirectory(prefix="kill-resume-") as name:
        run = Path(name) / "run"
        store = run / "results.sqlite"
        command = [sys.executable, "-m", "scaleplan.cli.main", "bench", "--tasks", str(TASKS), "--methods", METHODS,
                   "--seeds", str(SEEDS), "--clutter", "0,50", "--workers", str(args.workers), "--quiet",
                   "--out", str(run)]
        expected *= 2  # two clutter levels
        after: list[int] = []
        for _ in range(args.kills):
            process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                       start_new_session=True)
            time.sleep(rng.uniform(4.0, 16.0))
            if process.poll() is None:
                os.killpg(process.pid, signal.SIGKILL)
            process.wait()
            after.append(_rows(store))
        final = subprocess.run(command, capture_output=True, text=True, check=False)
        db = sqlite3.connect(store)
        rows = db.execute("SELECT task_id, method, seed, clutter, llm, result FROM jobs").fetchall()
        integrity = db.execute("PRAGMA integrity_check").fetchone()[0]
        db.close()
        keys = [tuple(r[:5]) for r in rows]
        unreadable = 0
        for row in rows:
            try:
                json.loads(row[5])
            except ValueError:
                unreadable += 1
    print(f"rows stored after each of {args.kills} kill -9: {', '.join(map(str, after))}")
    print("| kills | jobs expected | rows stored | rows lost | duplicate keys | unreadable rows | integrity | "
          "last run exit |")
    print("|---|---|---|---|---|---|---|---|")
    print(f"| {args.kills} | {expected} | {len(rows)} | {expected - len(set(keys))} | {len(keys) - len(set(keys))} | "
          f"{unreadable} | {integrity} | {final.returncode} |")
    return 0 if len(set(keys)) == expected and integrity == "ok" and final.returncode == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
