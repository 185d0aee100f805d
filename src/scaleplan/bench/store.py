"""Benchmark results in SQLite, one row per job, written as each job finishes.

The file (``DIR/results.sqlite``) is in WAL mode and every row is its own
transaction, keyed by (task id, method, seed, clutter, llm spec) with
``INSERT OR IGNORE``: a run killed at any moment (even ``kill -9``) loses at most
the jobs that were running, never duplicates a row, and the same command run again
skips every job already stored.

An existing file is checked when it is opened (not empty, SQLite's ``quick_check``, the
schema version), so a damaged store is an error that says so, never a silent fresh start
or a wrong "already done" count. ``report`` opens the store read-only
(:meth:`ResultStore.open` with ``read_only=True``); one ``bench`` at a time holds a run
directory (:func:`lock_run_directory`).

>>> import tempfile, pathlib
>>> from scaleplan.bench.jobs import JobKey, JobResult, JobStatus
>>> with tempfile.TemporaryDirectory() as d, ResultStore(pathlib.Path(d) / "r.sqlite") as store:
...     key = JobKey("t1", "scale-plan", 0, 0, "offline")
...     first = store.add(JobResult(key, JobStatus.RAN, complete=True, gcr=1.0, er=1.0))
...     second = store.add(JobResult(key, JobStatus.ERROR, error="second write is ignored"))
...     first, second, [r.status.value for r in store.results()], store.done_keys() == {key}
(True, False, ['ran'], True)
"""

from __future__ import annotations

import fcntl
import json
import sqlite3
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path
from types import TracebackType
from urllib.parse import quote

from scaleplan.bench.jobs import JobKey, JobResult
from scaleplan.errors import InputError
from scaleplan.printable import printable

RESULTS_FILE = "results.sqlite"
TASK_FILES_META = "task_files"  # meta key: JSON list of the task file names run into this store
SCHEMA_VERSION = 1

_SCHEMA = """
CREATE TABLE IF NOT EXISTS jobs (
    task_id TEXT NOT NULL,
    method TEXT NOT NULL,
    seed INTEGER NOT NULL,
    clutter INTEGER NOT NULL,
    llm TEXT NOT NULL,
    status TEXT NOT NULL,
    category TEXT NOT NULL,
    complete INTEGER NOT NULL,
    gcr REAL NOT NULL,
    er REAL NOT NULL,
    planning_seconds REAL NOT NULL,
    model_seconds REAL NOT NULL,
    result TEXT NOT NULL,
    PRIMARY KEY (task_id, method, seed, clutter, llm)
);
CREATE TABLE IF NOT EXISTS meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
"""


class DamagedStoreError(InputError):
    """A results file that exists but cannot be trusted (empty, corrupt, another schema, unreadable rows)."""


class ResultStore:
    """The results file of one benchmark directory. Opens the file on :meth:`open` / ``with``, not in ``__init__``."""

    def __init__(self, path: Path, *, read_only: bool = False) -> None:
        self.path = path
        self.read_only = read_only
        self._db: sqlite3.Connection | None = None

    def open(self) -> ResultStore:
        fresh = not self.path.exists()
        if not fresh and self.path.is_file() and self.path.stat().st_size == 0:
            raise DamagedStoreError(f"{self.path} is empty (0 bytes), not a results store: its rows are lost; "
                                    "move it away to start the run over, or choose another --out directory")
        try:
            if self.read_only:
                db = _connect_read_only(self.path)
            else:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                db = sqlite3.connect(self.path, timeout=30.0, isolation_level=None)
                db.execute("PRAGMA journal_mode=WAL")
                db.execute("PRAGMA synchronous=NORMAL")
        except (OSError, sqlite3.DatabaseError) as exc:
            raise InputError(f"{self.path}: cannot use the results file: {exc}; choose another --out directory"
                             ) from None
        try:
            if not fresh:
                _check(db, self.path)
            if not self.read_only:
                db.executescript(_SCHEMA)
                db.execute("INSERT OR IGNORE INTO meta VALUES ('schema_version', ?)", (str(SCHEMA_VERSION),))
        except sqlite3.DatabaseError as exc:
            db.close()
            raise DamagedStoreError(f"{self.path} is damaged ({exc}); its rows cannot be trusted: move it away "
                                    "and run again, or choose another --out directory") from None
        except DamagedStoreError:
            db.close()
            raise
        self._db = db
        return self

    def close(self) -> None:
        if self._db is not None:
            self._db.close()
            self._db = None

    def __enter__(self) -> ResultStore:
        return self.open()

    def __exit__(
        self, kind: type[BaseException] | None, value: BaseException | None, traceback: TracebackType | None
    ) -> None:
        self.close()

    @property
    def db(self) -> sqlite3.Connection:
        if self._db is None:
            raise RuntimeError("the result store is not open; use it in a with block")
        return self._db

    def add(self, result: JobResult) -> bool:
        """Store one job's row in its own transaction; False when the key was already stored."""
        key = result.key
        row = (
            key.task_id, key.method, key.seed, key.clutter, key.llm, result.status.value, result.category,
            int(result.complete), result.gcr, result.er, result.planning_seconds, result.model_seconds,
            json.dumps(result.to_json(), sort_keys=True),
        )
        # autocommit: the statement is its own transaction, durable when execute() returns
        cursor = self.db.execute(f"INSERT OR IGNORE INTO jobs VALUES ({', '.join('?' * len(row))})", row)
        return cursor.rowcount == 1

    def delete_errors(self, keys: set[JobKey]) -> int:
        """Forget the ``error`` rows among ``keys`` (so they run again); how many were deleted."""
        deleted = 0
        for key in sorted(keys):
            cursor = self.db.execute(
                "DELETE FROM jobs WHERE task_id = ? AND method = ? AND seed = ? AND clutter = ? AND llm = ? "
                "AND status = 'error'", (key.task_id, key.method, key.seed, key.clutter, key.llm))
            deleted += cursor.rowcount
        return deleted

    def done_keys(self) -> set[JobKey]:
        rows = self.db.execute("SELECT task_id, method, seed, clutter, llm FROM jobs").fetchall()
        return {JobKey(t, m, int(s), int(c), llm) for t, m, s, c, llm in rows}

    def results(self) -> tuple[JobResult, ...]:
        """Every stored job, sorted by key; a :class:`DamagedStoreError` naming the first row that cannot be read."""
        try:
            rows = self.db.execute(
                "SELECT task_id, method, seed, clutter, llm, result FROM jobs ORDER BY task_id, method, seed, "
                "clutter, llm").fetchall()
        except sqlite3.DatabaseError as exc:
            raise DamagedStoreError(f"{self.path} is damaged ({exc}); its rows cannot be read") from None
        results = []
        for *key, text in rows:
            try:
                results.append(JobResult.from_json(json.loads(text)))
            except (ValueError, TypeError, KeyError, AttributeError, RecursionError) as exc:
                where = printable(" / ".join(str(k) for k in key), 200)
                raise DamagedStoreError(
                    f"{self.path}: the row of job {where} cannot be read ({printable(exc, 200)}): the store is "
                    "damaged or written by another scaleplan version") from None
        return tuple(sorted(results, key=lambda r: r.key))

    def count(self) -> int:
        return int(self.db.execute("SELECT COUNT(*) FROM jobs").fetchone()[0])

    def set_meta(self, key: str, value: str) -> None:
        self.db.execute("INSERT OR REPLACE INTO meta VALUES (?, ?)", (key, value))

    def meta(self, key: str) -> str | None:
        row = self.db.execute("SELECT value FROM meta WHERE key = ?", (key,)).fetchone()
        return None if row is None else str(row[0])


def open_results(directory: Path) -> ResultStore:
    """The store of an existing run directory, read-only (for reports); an error when there is none."""
    path = directory / RESULTS_FILE
    if not path.is_file():
        raise InputError(f"{directory}: no {RESULTS_FILE} here; run `scaleplan bench --out {directory}` first")
    return ResultStore(path, read_only=True)


def _connect_read_only(path: Path) -> sqlite3.Connection:
    uri = f"file:{quote(str(path.resolve()))}?mode=ro"
    try:
        db = sqlite3.connect(uri, uri=True, isolation_level=None)
        db.execute("SELECT COUNT(*) FROM sqlite_master").fetchone()
        return db
    except sqlite3.OperationalError:
        # A WAL file in a directory we may not write to: SQLite cannot make its -shm file there. Nothing can be
        # writing to it then, so read the file as it is.
        return sqlite3.connect(uri + "&immutable=1", uri=True, isolation_level=None)


def _check(db: sqlite3.Connection, path: Path) -> None:
    """Refuse an existing file that is not a sound results store of this schema version."""
    verdict = db.execute("PRAGMA quick_check(1)").fetchone()
    if verdict is None or verdict[0] != "ok":
        raise DamagedStoreError(f"{path} is damaged (SQLite: {printable(verdict[0] if verdict else '?', 200)}); "
                                "its rows cannot be trusted: move it away and run again, or choose another --out")
    tables = {name for (name,) in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")}
    if not tables:
        return  # created, then killed before the schema was written
    if not {"jobs", "meta"} <= tables:
        raise DamagedStoreError(f"{path} is an SQLite file but not a scaleplan results store (tables: "
                                f"{printable(', '.join(sorted(tables)), 200)}); choose another --out directory")
    row = db.execute("SELECT value FROM meta WHERE key = 'schema_version'").fetchone()
    if row is not None and row[0] != str(SCHEMA_VERSION):
        raise DamagedStoreError(f"{path} has results schema version {printable(row[0], 20)}; this scaleplan "
                                f"reads version {SCHEMA_VERSION}: use the scaleplan that wrote it, or another --out")


LOCK_FILE = "bench.lock"


@contextmanager
def lock_run_directory(directory: Path) -> Iterator[None]:
    """Hold ``directory`` for one ``bench`` run: a second one on it is an error, not a race over its rows.

    An advisory ``flock`` on ``DIR/bench.lock``: the kernel releases it when the process ends in any way
    (even ``kill -9``), so a killed run never leaves the directory locked.
    """
    try:
        directory.mkdir(parents=True, exist_ok=True)
        handle = open(directory / LOCK_FILE, "a+")  # noqa: SIM115 - held for the whole run
    except OSError as exc:
        raise InputError(f"{directory}: cannot use the run directory: {exc.strerror or exc}; choose another --out "
                         "directory"
                         ) from None
    try:
        try:
            fcntl.flock(handle.fileno(), fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            raise InputError(f"{directory} is in use by another scaleplan bench (it holds {LOCK_FILE}); wait for it "
                             "to finish, or choose another --out directory") from None
        yield
    finally:
        handle.close()
