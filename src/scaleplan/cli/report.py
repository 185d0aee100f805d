"""Print the tables of a benchmark run directory and write them there as Markdown and CSV.

Example:
  scaleplan report runs/mat2r          # prints Tables II-IV, clutter, failures; writes runs/mat2r/report.md,
                                       # report.html (bar charts, clutter curve) and <table>.csv

Filters: --methods a,b and --llm SPEC keep only those jobs.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from rich.table import Table as RichTable

from scaleplan.bench.report import Table, build_tables, report_markdown, shows_paper
from scaleplan.bench.store import TASK_FILES_META, open_results
from scaleplan.cli.numbers import whole_number
from scaleplan.cli.output import stdout_console
from scaleplan.errors import InputError
from scaleplan.files import write_files
from scaleplan.pages.bench_page import bench_page
from scaleplan.printable import MAX_MESSAGE_CHARS as LONG
from scaleplan.printable import markup_safe

REPORT_FILE = "report.md"
PAGE_FILE = "report.html"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.add_argument("directory", type=Path, help="a run directory written by scaleplan bench --out")
    parser.add_argument("--methods", default=None, help="only these methods (comma-separated)")
    parser.add_argument("--llm", default=None, help="only jobs run with this model spec")
    parser.add_argument("--no-write", action="store_true",
                        help="print only; do not write report.md, report.html and CSV files")
    parser.add_argument("--max-failures", type=whole_number, default=60, help="failure rows to print (all are written)")


def _rich(table: Table, limit: int | None = None) -> RichTable:
    out = RichTable(title=table.title, title_justify="left", show_lines=False)
    for column in table.columns:
        out.add_column(markup_safe(column), overflow="fold")
    rows = table.rows if limit is None else table.rows[:limit]
    for row in rows:
        out.add_row(*(markup_safe(cell) for cell in row))
    if limit is not None and len(table.rows) > limit:
        out.caption = f"{len(table.rows) - limit} more row(s) in the CSV file"
    return out


def run(args: argparse.Namespace) -> int:
    if args.max_failures < 0:
        raise InputError(f"--max-failures must be 0 or more, got {args.max_failures}")
    with open_results(args.directory) as store:
        jobs = list(store.results())
        task_files = store.meta(TASK_FILES_META)
    if args.methods:
        wanted = {m.strip() for m in args.methods.split(",")}
        jobs = [j for j in jobs if j.key.method in wanted]
    if args.llm:
        jobs = [j for j in jobs if j.key.llm == args.llm]
    if not jobs:
        raise InputError(f"{args.directory}: no stored job matches the filters")
    paper = shows_paper(json.loads(task_files) if task_files else None)
    tables = build_tables(jobs, paper=paper)
    console = stdout_console()
    for table in tables:
        console.print(_rich(table, args.max_failures if table.name == "failures" else None))
        for note in table.notes:
            console.print(f"[dim]{markup_safe(note, LONG)}[/dim]", highlight=False)
        console.print()
    if not args.no_write:
        files = {REPORT_FILE: report_markdown(tables, jobs), PAGE_FILE: bench_page(jobs, paper=paper),
                 **{f"{t.name}.csv": t.to_csv() for t in tables}}
        try:
            write_files(args.directory, files)
        except OSError as exc:
            raise InputError(f"cannot write the report files to {args.directory}: {exc}; pass --no-write "
                             "to print only") from None
        console.print(f"[dim]wrote {REPORT_FILE}, {PAGE_FILE} and {', '.join(t.name + '.csv' for t in tables)} "
                      f"to {markup_safe(args.directory)}[/dim]", highlight=False)
    return 0
