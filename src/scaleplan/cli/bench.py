"""Run benchmark tasks with one or more methods; results go to DIR/results.sqlite as each job finishes.

Examples:
  scaleplan bench --tasks $SCALEPLAN_DATA/benchmarks/mat2-thor-r.jsonl \\
      --methods scale-plan,verified,no-ef,offline-fd,oracle-goals --out runs/mat2r
  scaleplan bench --tasks tasks.jsonl --methods all --llm openai:gpt-4o-mini --base-url http://localhost:8000/v1
  scaleplan bench --tasks tasks.jsonl --methods scale-plan,no-ef --clutter 0,100,1000 --out runs/clutter

A run killed at any moment resumes when the same command is run again: jobs already stored are skipped.
Methods that need a model are stored as "needs a model" (not run) with --llm offline.
Then: scaleplan report DIR.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from rich.console import Console
from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

from scaleplan.bench.datasets import load_tasks, select
from scaleplan.bench.jobs import JobResult, JobStatus
from scaleplan.bench.methods import METHODS, parse_methods
from scaleplan.bench.runner import BenchConfig, default_workers, parse_counts, run_bench
from scaleplan.cli.numbers import whole_number
from scaleplan.cli.output import PIPED_WIDTH, stdout_console
from scaleplan.errors import InputError
from scaleplan.llm import add_model_arguments, make_model
from scaleplan.printable import MAX_MESSAGE_CHARS as LONG
from scaleplan.printable import markup_safe, printable


def _names(value: str | None) -> list[str] | None:
    return [p.strip() for p in value.split(",") if p.strip()] if value else None


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("--tasks", type=Path, required=True, help="benchmark task file (JSON lines)")
    parser.add_argument("--methods", default="scale-plan",
                        help=f"comma-separated methods or 'all' (default: scale-plan); known: {', '.join(METHODS)}")
    add_model_arguments(parser)
    parser.add_argument("--workers", type=whole_number, default=default_workers(),
                        help=f"local worker processes (default {default_workers()})")
    parser.add_argument("--seeds", type=whole_number, default=1,
                        help="seeds per job, 0..K-1 (clutter placement; default 1)")
    parser.add_argument("--out", type=Path, default=Path("bench-out"), help="run directory (default: bench-out)")
    parser.add_argument("--category", default=None, help="only these categories (comma-separated)")
    parser.add_argument("--ids", default=None, help="only these task ids (comma-separated)")
    parser.add_argument("--floor-plan", default=None, help="only these floor plans (comma-separated)")
    parser.add_argument("--skip-bad", action="store_true", help="leave out malformed task lines instead of stopping")
    parser.add_argument("--clutter", default="0", help="objects added per scene, e.g. 0,100,1000 (default 0)")
    parser.add_argument("--ray", default=None, metavar="ADDRESS",
                        help="run the jobs on an existing Ray cluster (needs scaleplan[ray])")
    parser.add_argument("--planner-timeout", type=float, default=30.0, help="seconds per planner call (default 30)")
    parser.add_argument("--job-timeout", type=float, default=600.0,
                        help="seconds per job before it is stopped and stored as a timeout (default 600)")
    parser.add_argument("--retry-errors", action="store_true",
                        help="run again the jobs stored as errors (exceptions inside a job)")
    parser.add_argument("--quiet", action="store_true",
                        help="no progress (a bar on a terminal, else one line per finished job on stderr)")


def run(args: argparse.Namespace) -> int:
    console = Console(stderr=True)
    if not (math.isfinite(args.llm_timeout) and args.llm_timeout > 0):
        raise InputError(f"--llm-timeout must be positive (a finite number of seconds), got {args.llm_timeout:g}")
    # A bad --llm spec (unknown backend, no model name, unreadable script) is the same for every job: stop here.
    make_model(args.llm, base_url=args.base_url, timeout_s=args.llm_timeout, no_cache=True)
    task_set = load_tasks(args.tasks, skip_bad=args.skip_bad)
    for problem in task_set.skipped:
        console.print(f"[yellow]skipped[/yellow] {markup_safe(problem, LONG)}", highlight=False)
    tasks = select(task_set.tasks, categories=_names(args.category), ids=_names(args.ids),
                   floor_plans=_names(args.floor_plan))
    if not tasks:
        raise InputError(f"{args.tasks}: no task matches --category/--ids/--floor-plan")
    config = BenchConfig(
        methods=parse_methods(args.methods),
        llm=args.llm,
        base_url=args.base_url,
        use_cache=not args.no_cache,
        seeds=args.seeds,
        clutter=parse_counts(args.clutter),
        workers=args.workers,
        ray_address=args.ray,
        planner_timeout=args.planner_timeout,
        llm_timeout=args.llm_timeout,
        job_timeout=args.job_timeout,
        retry_errors=args.retry_errors,
    )
    show = console.is_terminal and not args.quiet
    lines = not console.is_terminal and not args.quiet  # a log, not a terminal: one plain line per finished job
    log = Console(stderr=True, width=PIPED_WIDTH, soft_wrap=True, no_color=True, highlight=False)
    counts = {"done": 0, "total": 0}
    began = time.monotonic()
    progress = Progress(
        TextColumn("[bold]bench[/bold]"), BarColumn(), MofNCompleteColumn(), TextColumn("{task.fields[last]}"),
        TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(),
        console=console, disable=not show, transient=False,
    )
    bar = progress.add_task("jobs", total=None, last="")

    def started(todo: int, already: int) -> None:
        progress.update(bar, total=todo)
        counts["total"] = todo
        if already:
            console.print(f"resuming: {already} job(s) already in {markup_safe(args.out)}", highlight=False)
        if lines:
            log.print(f"bench: {todo} job(s) to run", markup=False)

    def finished(result: JobResult) -> None:
        mark = "ok" if result.complete else result.status.value if result.status is not JobStatus.RAN else "unmet"
        progress.update(bar, advance=1, last=markup_safe(f"{result.key.task_id} {result.key.method}: {mark}", 80))
        counts["done"] += 1
        if lines:
            log.print(printable(f"[{counts['done']}/{counts['total']}] {time.monotonic() - began:.0f} s  "
                                f"{result.key.task_id} {result.key.method} clutter {result.key.clutter} "
                                f"seed {result.key.seed}: {mark}"), markup=False)

    with progress:
        summary = run_bench(tasks, config, args.out, on_start=started, on_result=finished)
    for problem in summary.unwritten_logs[:10]:
        console.print(f"[yellow]logs not written[/yellow] (the row is stored): {markup_safe(problem)}",
                      highlight=False)
    if len(summary.unwritten_logs) > 10:
        console.print(f"[yellow]logs not written[/yellow] for {len(summary.unwritten_logs) - 10} more job(s)")
    out = stdout_console()
    where = markup_safe(args.out)
    out.print(
        f"{summary.total} job(s): {summary.already_done} already done, {summary.ran} ran, "
        f"{summary.errors} error(s), {summary.needs_model} need a model; results in {where}/results.sqlite",
        highlight=False,
    )
    out.print(f"tables: scaleplan report {where}", highlight=False)
    return 0
