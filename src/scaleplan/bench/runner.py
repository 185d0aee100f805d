"""Run benchmark jobs (task x method x clutter x seed), locally in a process pool or on Ray, resumably.

Jobs are listed in a fixed order (task file order, then methods as given, clutter
levels, seeds); those already in the store are skipped; each finished job is
stored at once (see :mod:`scaleplan.bench.store`) and its logs written to
``DIR/jobs/<slug>/``. An exception inside a job becomes an ``error`` row, never a
crashed run. A job's result depends only on its spec, so the worker count, the
order jobs finish in and the backend (local or Ray) do not change any row except
its timings (unless a job hits ``job_timeout``, which depends on the machine).

A job's scene is the task's floor plan with ``clutter`` irrelevant objects added by
:func:`scaleplan.world.clutter.add_clutter` seeded with the job's seed (which also
seeds the baselines' simulator). Methods that need a model and get ``offline`` are stored
as ``needs-model`` without running.
"""

from __future__ import annotations

import json
import math
import os
import re
import signal
import threading
import traceback
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from scaleplan import settings
from scaleplan.bench.datasets import BenchmarkTask
from scaleplan.bench.jobs import Cause, JobKey, JobResult, JobSpec, JobStatus
from scaleplan.bench.methods import METHODS, JobContext
from scaleplan.bench.store import RESULTS_FILE, TASK_FILES_META, ResultStore, lock_run_directory
from scaleplan.errors import InputError
from scaleplan.printable import printable
from scaleplan.robots import Team, parse_team, smart_llm_team
from scaleplan.world.clutter import MAX_CLUTTER, add_clutter
from scaleplan.world.library import load_scene
from scaleplan.world.scene import Scene

JOBS_DIR = "jobs"
MAX_SEEDS = 10_000
MAX_WORKERS = 256
MAX_JOBS = 1_000_000


def default_workers() -> int:
    return max(1, min(2, os.cpu_count() or 1))


@dataclass(frozen=True)
class BenchConfig:
    """What ``scaleplan bench`` was asked to run (everything but the task selection)."""

    methods: tuple[str, ...]
    llm: str = "offline"
    base_url: str | None = None
    use_cache: bool = True
    seeds: int = 1
    clutter: tuple[int, ...] = (0,)
    workers: int = 1
    ray_address: str | None = None
    planner_timeout: float = 30.0
    llm_timeout: float = 60.0  # seconds per model request
    job_timeout: float | None = 600.0
    retry_errors: bool = False  # run again the jobs stored as ``error`` (e.g. after fixing a bug)

    def __post_init__(self) -> None:
        unknown = [m for m in self.methods if m not in METHODS]
        if unknown:
            raise InputError(f"unknown method(s) {', '.join(unknown)}; choose from {', '.join(METHODS)}")
        if not 1 <= self.seeds <= MAX_SEEDS:
            raise InputError(f"--seeds must be from 1 to {MAX_SEEDS}, got {self.seeds}")
        if self.workers < 1:
            raise InputError(f"--workers must be at least 1, got {self.workers}")
        if self.workers > MAX_WORKERS:
            raise InputError(f"--workers must be at most {MAX_WORKERS}, got {self.workers}")
        if self.job_timeout is not None and not (math.isfinite(self.job_timeout) and self.job_timeout > 0):
            raise InputError(f"--job-timeout must be positive (a finite number of seconds), got {self.job_timeout}")
        if not (math.isfinite(self.planner_timeout) and self.planner_timeout > 0):
            raise InputError(
                f"--planner-timeout must be positive (a finite number of seconds), got {self.planner_timeout}")
        if any(n < 0 for n in self.clutter) or not self.clutter:
            raise InputError(f"--clutter takes counts >= 0 like 0,100,1000, got {self.clutter}")
        if any(n > MAX_CLUTTER for n in self.clutter):
            raise InputError(f"--clutter takes counts up to {MAX_CLUTTER}, got {max(self.clutter)}")


@dataclass(frozen=True)
class RunSummary:
    """How many jobs there were, how many were already stored, and how this run's jobs ended."""

    total: int
    already_done: int
    ran: int
    errors: int
    needs_model: int
    unwritten_logs: tuple[str, ...] = ()
    """Jobs whose log directory could not be written (their rows are stored): 'slug: why'."""


def parse_counts(spec: str) -> tuple[int, ...]:
    """``"0,100,1000"`` -> (0, 100, 1000).

    >>> parse_counts("0, 100,1000")
    (0, 100, 1000)
    """
    parts = [p.strip() for p in spec.split(",") if p.strip()]
    if not all(_WHOLE.fullmatch(p) for p in parts):
        raise InputError(f"--clutter takes whole numbers like 0,100,1000, got {printable(spec, 60)!r}")
    counts = tuple(dict.fromkeys(int(p) for p in parts))
    if not counts or any(n < 0 for n in counts):
        raise InputError(f"--clutter takes counts >= 0 like 0,100,1000, got {printable(spec, 60)!r}")
    if any(n > MAX_CLUTTER for n in counts):
        raise InputError(f"--clutter takes counts up to {MAX_CLUTTER}, got {printable(spec, 60)!r}")
    return counts


_WHOLE = re.compile(r"-?[0-9]{1,9}")  # ASCII digits, and few enough for int()


def job_count(tasks: Sequence[BenchmarkTask], config: BenchConfig) -> int:
    return len(tasks) * len(config.methods) * len(config.clutter) * config.seeds


def plan_jobs(tasks: Sequence[BenchmarkTask], config: BenchConfig) -> Iterator[JobSpec]:
    """Every job of the run, in a fixed order, made one at a time (a run may have up to MAX_JOBS)."""
    root = settings.data_dir()
    return (
        JobSpec(
            JobKey(task.id, method, seed, clutter, config.llm),
            task,
            base_url=config.base_url,
            use_cache=config.use_cache,
            planner_timeout=config.planner_timeout,
            llm_timeout=config.llm_timeout,
            data_dir=str(root) if root is not None else None,
            job_timeout=config.job_timeout,
        )
        for task in tasks
        for method in config.methods
        for clutter in config.clutter
        for seed in range(config.seeds)
    )


def task_team(task: BenchmarkTask) -> Team:
    """The task's own team spec when it has one, else its SMART-LLM robot ids."""
    return parse_team(task.team) if task.team is not None else smart_llm_team(task.robot_ids)


def job_scene(task: BenchmarkTask, clutter: int, seed: int) -> Scene:
    scene = load_scene(task.floor_plan)
    return add_clutter(scene, clutter, seed) if clutter else scene


class JobTimeoutError(BaseException):
    """A job ran out of its time limit (``--job-timeout``).

    A BaseException (like KeyboardInterrupt) so that no ``except Exception`` inside a method
    swallows it and carries on; the alarm also repeats every second until the job is out.
    """


@contextmanager
def time_limit(seconds: float | None) -> Iterator[None]:
    """Raise :class:`JobTimeoutError` in the block after ``seconds``.

    Uses SIGALRM, so only in a process's main thread and when no other real-time timer is
    running (e.g. pytest-timeout's); otherwise the block runs without a limit. Pure-Python
    work is interrupted between bytecodes, a sleep or a wait for a subprocess too; a long call
    inside C code when it returns.
    """
    if (seconds is None or threading.current_thread() is not threading.main_thread()
            or signal.getitimer(signal.ITIMER_REAL)[0] > 0):
        yield
        return
    limit = seconds

    def expire(signum: int, frame: object) -> None:
        raise JobTimeoutError(f"the job ran out of its {limit:g} s limit; raise --job-timeout to give it longer")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, limit, 1.0)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0.0)
        signal.signal(signal.SIGALRM, previous)


def _error_result(spec: JobSpec, exc: BaseException) -> JobResult:
    detail = "".join(traceback.format_exception_only(type(exc), exc)).strip()
    return JobResult(
        spec.key,
        JobStatus.ERROR,
        category=spec.task.category,
        floor_plan=spec.task.floor_plan,
        goals=len(spec.task.goals),
        unmet=tuple(str(g) for g in spec.task.goals),
        cause=Cause.TIMEOUT if isinstance(exc, JobTimeoutError) else Cause.ERROR,
        error=detail,
        artefacts={"error.txt": "".join(traceback.format_exception(exc))},
    )


def needs_model(spec: JobSpec) -> bool:
    return METHODS[spec.key.method].needs_model and spec.key.llm == "offline"


def run_job(spec: JobSpec) -> JobResult:
    """Run one job; never raises for what happens inside it (an ``error`` result instead)."""
    task = spec.task
    if needs_model(spec):
        return JobResult(spec.key, JobStatus.NEEDS_MODEL, category=task.category, floor_plan=task.floor_plan,
                         goals=len(task.goals))
    if spec.data_dir is not None:
        settings.set_data_dir(spec.data_dir)
    try:
        with time_limit(spec.job_timeout):  # building a huge cluttered scene counts against the limit too
            context = JobContext(
                key=spec.key,
                scene=job_scene(task, spec.key.clutter, spec.key.seed),
                team=task_team(task),
                llm=spec.key.llm,
                base_url=spec.base_url,
                use_cache=spec.use_cache,
                planner_timeout=spec.planner_timeout,
                llm_timeout=spec.llm_timeout,
            )
            return METHODS[spec.key.method].run(task, context)
    except (Exception, JobTimeoutError) as exc:  # a job's failure is data, not a crash of the run
        return _error_result(spec, exc)


def write_job_logs(out_dir: Path, result: JobResult) -> None:
    """``DIR/jobs/<slug>/``: the method's artefacts (plan.json, calls.jsonl, trace.jsonl, ...) and result.json."""
    job_dir = out_dir / JOBS_DIR / result.key.slug
    job_dir.mkdir(parents=True, exist_ok=True)
    for old in job_dir.iterdir():  # left by an earlier attempt (killed mid-write, or a retried error)
        if old.is_file():
            old.unlink()
    for name, text in sorted(result.artefacts.items()):
        (job_dir / Path(name).name).write_text(text, encoding="utf-8")
    (job_dir / "result.json").write_text(json.dumps(result.to_json(), indent=2, sort_keys=True) + "\n")


def _local(specs: Sequence[JobSpec], workers: int) -> Iterator[JobResult]:
    if workers == 1 or len(specs) <= 1:
        for spec in specs:
            yield run_job(spec)
        return
    queue = list(specs)
    while queue:  # a new pool after a worker process died (the pool is unusable then)
        with ProcessPoolExecutor(max_workers=workers) as pool:
            pending: dict[Future[JobResult], JobSpec] = {}
            broken = False
            while (queue and not broken) or pending:
                while queue and not broken and len(pending) < 2 * workers:  # a killed run loses few submitted jobs
                    try:
                        pending[pool.submit(run_job, queue[0])] = queue[0]
                    except BrokenProcessPool:  # broke since the last result: the job goes to the next pool
                        broken = True
                        break
                    queue.pop(0)
                if not pending:
                    break
                done, _ = wait(pending, return_when=FIRST_COMPLETED)
                for future in done:
                    spec = pending.pop(future)
                    try:
                        yield future.result()
                    except BrokenProcessPool as exc:  # a worker process died (crash, OOM, signal)
                        broken = True
                        yield _error_result(spec, exc)
                    except Exception as exc:  # the result could not come back (e.g. not picklable)
                        yield _error_result(spec, exc)


def require_ray() -> None:
    """An error saying how to install Ray when it is missing."""
    try:
        import ray  # noqa: F401
    except ModuleNotFoundError:
        raise InputError("--ray needs Ray: pip install 'scaleplan[ray]' (or run without --ray)") from None


def connect_ray(address: str) -> None:
    """Join the Ray cluster at ``address`` ("auto", "ray://host:10001", "host:6379"; "local" starts one here)."""
    require_ray()
    import ray

    try:
        ray.init(address=None if address == "local" else address, ignore_reinit_error=True, log_to_driver=False)
    except Exception as exc:  # Ray raises ConnectionError, RuntimeError, ValueError... for a bad address
        raise InputError(f"--ray {address}: cannot join the Ray cluster: {exc}; start one with `ray start --head` "
                         "or pass its address") from None


def _ray(specs: Sequence[JobSpec]) -> Iterator[JobResult]:
    import ray

    remote_job = ray.remote(run_job)
    pending = {remote_job.remote(spec): spec for spec in specs}
    while pending:
        done, _ = ray.wait(list(pending), num_returns=1)
        for ref in done:
            spec = pending.pop(ref)
            try:
                yield ray.get(ref)
            except Exception as exc:  # a Ray task or worker failure
                yield _error_result(spec, exc)


def run_bench(
    tasks: Sequence[BenchmarkTask],
    config: BenchConfig,
    out_dir: Path,
    *,
    on_start: Callable[[int, int], None] | None = None,
    on_result: Callable[[JobResult], None] | None = None,
) -> RunSummary:
    """Run every job not yet stored in ``out_dir``; ``on_start(todo, already_done)`` then ``on_result`` per job."""
    if config.ray_address:
        require_ray()
    total = job_count(tasks, config)
    if total > MAX_JOBS:
        raise InputError(f"{total} jobs ({len(tasks)} tasks x {len(config.methods)} methods x {len(config.clutter)} "
                         f"clutter levels x {config.seeds} seeds) is more than {MAX_JOBS}; run fewer")
    with lock_run_directory(out_dir), ResultStore(out_dir / RESULTS_FILE) as store:
        sources = set(json.loads(store.meta(TASK_FILES_META) or "[]"))
        sources |= {Path(t.source).name for t in tasks if t.source}
        store.set_meta(TASK_FILES_META, json.dumps(sorted(sources)))
        if config.retry_errors:
            store.delete_errors({s.key for s in plan_jobs(tasks, config)})
        done = store.done_keys()
        todo = [s for s in plan_jobs(tasks, config) if s.key not in done]
        already = total - len(todo)
        if on_start is not None:
            on_start(len(todo), already)
        counts = {"ran": 0, "errors": 0, "needs_model": 0}
        unwritten: list[str] = []
        offline = [s for s in todo if needs_model(s)]
        runnable = [s for s in todo if not needs_model(s)]
        if config.ray_address and runnable:
            connect_ray(config.ray_address)
        results = (run_job(s) for s in offline)
        for result in _chain(results, _ray(runnable) if config.ray_address else _local(runnable, config.workers)):
            store.add(result)  # the row first: logs that cannot be written must not lose it (or block a resume)
            try:
                write_job_logs(out_dir, result)
            except OSError as exc:
                unwritten.append(f"{result.key.slug}: {exc.strerror or exc}")
            if result.status is JobStatus.NEEDS_MODEL:
                counts["needs_model"] += 1
            elif result.status is JobStatus.ERROR:
                counts["errors"] += 1
            else:
                counts["ran"] += 1
            if on_result is not None:
                on_result(result)
    return RunSummary(total, already, counts["ran"], counts["errors"], counts["needs_model"], tuple(unwritten))


def _chain(*iterators: Iterator[JobResult]) -> Iterator[JobResult]:
    for iterator in iterators:
        yield from iterator
