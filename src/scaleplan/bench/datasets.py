"""Benchmark task files in the MAT-THOR / MAT2-THOR format (JSON lines).

Each line: ``id``, ``floor_plan`` ("FloorPlan15"), ``category``, ``task`` (the
instruction), ``robot list`` (1-based SMART-LLM robot ids), ``object_states`` (goal
entries ``{"name", "contains", "state", "num_contains"?}``); an optional ``robots``
names a team another way (``"default"`` for the built-in team, or a robots file, as
``--robots`` takes it) so a task file can run without the data directory; other
fields are ignored. A bad line is reported as ``file:line: what is wrong``; by default the
whole file is refused before anything runs, with ``skip_bad=True`` the bad lines are
listed and left out.

Historic defects of the raw MAT-THOR release (misspelled or space-padded names, a
lower-case "Sliced" state) are kept, so it is scored as published; only the state
word is read case-insensitively.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from scaleplan.errors import TaskFileError
from scaleplan.files import MB, read_text
from scaleplan.printable import printable
from scaleplan.task import GoalEntry

MAX_TASK_FILE_BYTES = 16 * MB  # MAT2-THOR-R is 32 KB
MAX_TASK_ID_CHARS = 120


@dataclass(frozen=True)
class BenchmarkTask:
    """One benchmark task; ``line`` is its 1-based line number in ``source``."""

    id: str
    floor_plan: str
    category: str
    instruction: str
    robot_ids: tuple[int, ...]
    goals: tuple[GoalEntry, ...]
    source: str
    line: int
    team: str | None = None
    """A team spec (``robots.parse_team``) used instead of ``robot_ids`` when given."""
    kind: str = ""
    """The kind of language the task tests (optional ``kind`` field of our own corpus)."""


@dataclass(frozen=True)
class TaskSet:
    """The tasks read from a file, and the bad lines left out (only with ``skip_bad``)."""

    tasks: tuple[BenchmarkTask, ...]
    skipped: tuple[str, ...] = ()

    @property
    def categories(self) -> tuple[str, ...]:
        return tuple(dict.fromkeys(t.category for t in self.tasks))


def _goal(entry: Any) -> GoalEntry:
    return GoalEntry.from_json(entry)


def _task(record: Any) -> BenchmarkTask:
    if not isinstance(record, dict):
        raise ValueError("a task line must be a JSON object")
    for key, kind in (("id", str), ("floor_plan", str), ("task", str), ("robot list", list), ("object_states", list)):
        if key not in record:
            raise ValueError(f"missing field {key!r}")
        if not isinstance(record[key], kind):
            raise ValueError(f"field {key!r} must be a {kind.__name__}")
    task_id = record["id"]
    if not task_id.strip() or len(task_id) > MAX_TASK_ID_CHARS or not task_id.isprintable():
        raise ValueError(f"field 'id' must be 1 to {MAX_TASK_ID_CHARS} printable characters, "
                         f"got {printable(task_id, 60)!r}")
    robots = record["robot list"]
    if not robots or not all(isinstance(r, int) and not isinstance(r, bool) and 1 <= r <= 10_000 for r in robots):
        raise ValueError("'robot list' must be a non-empty list of robot ids (whole numbers from 1)")
    if not record["object_states"]:
        raise ValueError("'object_states' is empty: a task needs at least one goal entry")
    team = record.get("robots")
    if team is not None and (not isinstance(team, str) or not team.strip()):
        raise ValueError("field 'robots' must be a team spec: 'default' or a robots file")
    return BenchmarkTask(
        id=record["id"],
        floor_plan=record["floor_plan"].strip(),
        category=str(record.get("category", "uncategorised")),
        instruction=record["task"],
        robot_ids=tuple(robots),
        goals=tuple(_goal(e) for e in record["object_states"]),
        source="",
        line=0,
        team=team.strip() if team is not None else None,
        kind=str(record.get("kind", "")),
    )


def read_tasks(lines: Iterable[str], source: str, *, skip_bad: bool = False) -> TaskSet:
    """Tasks from JSON lines; see the module docstring for the error rules."""
    tasks: list[BenchmarkTask] = []
    problems: list[str] = []
    seen: set[str] = set()
    for number, text in enumerate(lines, start=1):
        if not text.strip():
            continue
        try:
            task = _task(json.loads(text))
            if task.id in seen:
                raise ValueError(f"task id {task.id!r} appears twice")
        except (json.JSONDecodeError, ValueError) as exc:
            problems.append(f"{source}:{number}: {printable(exc, 300)}")
            continue
        except RecursionError:
            problems.append(f"{source}:{number}: nested too deeply to be a task")
            continue
        seen.add(task.id)
        tasks.append(BenchmarkTask(**{**task.__dict__, "source": source, "line": number}))
    if problems and not skip_bad:
        more = f" (and {len(problems) - 5} more)" if len(problems) > 5 else ""
        raise TaskFileError("; ".join(problems[:5]) + more + "; fix the file or pass --skip-bad")
    if not tasks:
        raise TaskFileError(f"{source}: no tasks in the file")
    return TaskSet(tuple(tasks), tuple(problems))


def load_tasks(path: Path, *, skip_bad: bool = False) -> TaskSet:
    """Tasks from a JSON-lines file."""
    try:
        text = read_text(path, limit=MAX_TASK_FILE_BYTES)
    except (OSError, UnicodeDecodeError) as exc:
        raise TaskFileError(f"{path}: cannot read the task file: {exc}") from None
    return read_tasks(text.splitlines(), str(path), skip_bad=skip_bad)


def select(
    tasks: Sequence[BenchmarkTask],
    *,
    categories: Sequence[str] | None = None,
    ids: Sequence[str] | None = None,
    floor_plans: Sequence[str] | None = None,
) -> tuple[BenchmarkTask, ...]:
    """The tasks matching every filter given (None: no filter); unknown ids are an error."""
    if ids:
        known = {t.id for t in tasks}
        missing = [i for i in ids if i not in known]
        if missing:
            raise TaskFileError(f"no task with id {', '.join(missing)}")
    return tuple(
        t
        for t in tasks
        if (not categories or t.category in categories)
        and (not ids or t.id in ids)
        and (not floor_plans or t.floor_plan in floor_plans)
    )
