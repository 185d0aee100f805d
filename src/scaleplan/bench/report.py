"""Tables from stored benchmark results, in the layout of the paper's Tables II-IV.

- Table II: per method, per category No. Tasks, TCR, GCR, ER, then overall - one row per run, the paper's row
  (every method it reports, :mod:`scaleplan.bench.published`) after ours, in the paper's order;
- Table III: the ablations (and Scale-Plan) in the same layout, with the filtering ratios |O_fil|/|O|, |A_fil|/|A|;
- Table IV: planning time per category, ours and the paper's; table4-detail splits ours into model and
  compute time, model calls and tokens, makespan, robots used, repairs;
- clutter: TCR and planning time per number of added objects, per method;
- failures: every job that did not complete, grouped by cause, with its unmet goal entries and first failing step.

Rates are means over jobs (seeds count as separate runs); No. tasks counts distinct
tasks. Tables II-IV use the clutter-0 jobs (or the lowest clutter level run). Jobs of
a method that needs a model and had none are listed as "needs a model", not scored;
``error`` jobs (an exception inside the job) count as incomplete and are listed
among the failures.
"""

from __future__ import annotations

import csv
import io
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from scaleplan.bench.jobs import Cause, JobResult, JobStatus
from scaleplan.bench.methods import METHODS
from scaleplan.bench.published import PaperRow, paper_tables
from scaleplan.scoring.metrics import CATEGORY_ORDER, OVERALL

NEEDS_MODEL = "needs a model"


@dataclass(frozen=True)
class Table:
    """A titled table of text cells (already formatted), with notes printed under it."""

    name: str  # file stem: table2, table3, ...
    title: str
    columns: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]
    notes: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        bad = [r for r in self.rows if len(r) != len(self.columns)]
        if bad:
            raise ValueError(f"table {self.name}: a row has {len(bad[0])} cells for {len(self.columns)} columns")

    def to_csv(self) -> str:
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow(self.columns)
        writer.writerows(self.rows)
        return buffer.getvalue()

    def to_markdown(self) -> str:
        def line(cells: Sequence[str]) -> str:
            return "| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |"

        lines = [f"### {self.title}", "", line(self.columns), line(["---"] * len(self.columns))]
        lines += [line(r) for r in self.rows]
        lines += [""] + [f"- {n}" for n in self.notes] if self.notes else []
        return "\n".join(lines) + "\n"


def _pct(value: float | None) -> str:
    return "" if value is None else f"{100 * value:.1f}"


def _num(value: float | None, digits: int = 2) -> str:
    return "" if value is None else f"{value:.{digits}f}"


def _mean(values: Sequence[float]) -> float | None:
    return sum(values) / len(values) if values else None


def _mean_of(jobs: Sequence[JobResult], get: Callable[[JobResult], float | int | None]) -> float | None:
    values = [float(v) for v in (get(j) for j in jobs) if v is not None]
    return _mean(values)


def _category_key(category: str) -> tuple[int, str]:
    if category == OVERALL:
        return (len(CATEGORY_ORDER) + 1, "")
    return (CATEGORY_ORDER.index(category), "") if category in CATEGORY_ORDER else (len(CATEGORY_ORDER), category)


def _method_key(method: str) -> tuple[int, str]:
    order = list(METHODS)
    return (order.index(method), "") if method in order else (len(order), method)


def _kind(method: str) -> str:
    return METHODS[method].kind if method in METHODS else "reference"


@dataclass(frozen=True)
class Results:
    """Stored job results, sliced the way the tables need them."""

    jobs: tuple[JobResult, ...]
    paper: bool = True  # show the paper's numbers (only for MAT2-THOR task files)

    def runs(self) -> list[tuple[str, str]]:
        """(method, llm) pairs, methods in registry order."""
        pairs = {(j.key.method, j.key.llm) for j in self.jobs}
        return sorted(pairs, key=lambda p: (_method_key(p[0]), p[1]))

    @property
    def base_clutter(self) -> int:
        return min((j.key.clutter for j in self.jobs), default=0)

    def select(self, method: str, llm: str, *, category: str = OVERALL, clutter: int | None = None) -> list[JobResult]:
        level = self.base_clutter if clutter is None else clutter
        return [
            j for j in self.jobs
            if j.key.method == method and j.key.llm == llm and j.key.clutter == level
            and (category == OVERALL or j.category == category)
        ]

    def categories(self) -> list[str]:
        return [*sorted({j.category for j in self.jobs}, key=_category_key), OVERALL]


def _rates(jobs: Sequence[JobResult]) -> tuple[str, str, str, str]:
    """(No. tasks, TCR, GCR, ER) cells of scored jobs, or "needs a model"."""
    scored = [j for j in jobs if j.status.scored]
    if not scored:
        return (str(len({j.key.task_id for j in jobs})), NEEDS_MODEL, "", "")
    return (
        str(len({j.key.task_id for j in scored})),
        _pct(_mean_of(scored, lambda j: float(j.complete))),
        _pct(_mean_of(scored, lambda j: j.gcr)),
        _pct(_mean_of(scored, lambda j: j.er)),
    )


def _table_categories(results: Results) -> list[str]:
    """The category columns: ours, and the paper's when its numbers are shown (overall last)."""
    ours = {c for c in results.categories() if c != OVERALL}
    if results.paper:
        ours |= set(paper_tables().categories)
    return [*sorted(ours, key=_category_key), OVERALL]


def _wide_columns(categories: Sequence[str], metrics: Sequence[str] = ("TCR", "GCR", "ER")) -> tuple[str, ...]:
    """The paper's layout: per category its No. Tasks and metrics; overall without a task count."""
    columns = ["Method", "LLM"]
    for category in categories:
        title = category.capitalize()
        columns += ([] if category == OVERALL or len(metrics) == 1 else [f"{title} No. Tasks"])
        columns += [f"{title} {m}" for m in metrics]
    return tuple(columns)


def _our_wide_row(results: Results, method: str, llm: str, categories: Sequence[str]) -> list[str]:
    cells = [method, llm]
    for category in categories:
        jobs = results.select(method, llm, category=category)
        rates = _rates(jobs) if jobs else ("0", "", "", "")
        cells += list(rates[1:] if category == OVERALL else rates)
    return cells


def _paper_wide_row(row: PaperRow, categories: Sequence[str]) -> list[str]:
    paper = paper_tables()
    tasks = dict(paper.tasks)
    cells = [row.paper_name, paper.model]
    for category in categories:
        values = row.get(category)
        shown = [f"{100 * v:.0f}" for v in values] if values is not None else ["", "", ""]
        cells += shown if category == OVERALL else [str(tasks.get(category, "")) if values else "", *shown]
    return cells


def _paper_order(results: Results, table: str, kinds: Sequence[str]) -> list[tuple[str, str] | PaperRow]:
    """Rows in the paper's order: each paper method's runs of ours, then the paper's row; then our other runs."""
    runs = [r for r in results.runs() if _kind(r[0]) in kinds]
    order: list[tuple[str, str] | PaperRow] = []
    if results.paper:
        for row in paper_tables().table(table):
            order += [r for r in runs if r[0] == row.method]
            order.append(row)
    order += [r for r in runs if r not in order]
    return order


def table_ii(results: Results) -> Table:
    categories = _table_categories(results)
    rows = [tuple(_paper_wide_row(r, categories) if isinstance(r, PaperRow)
                  else _our_wide_row(results, *r, categories))
            for r in _paper_order(results, "table2", ("scale-plan", "baseline", "reference"))]
    return Table(
        "table2",
        "Table II: task completion (TCR), goal-condition recall (GCR) and executability (ER), %",
        _wide_columns(categories),
        tuple(rows),
        (*_differences(results, ("scale-plan", "baseline", "reference")), *_paper_notes(results.paper)),
    )


def table_iii(results: Results) -> Table:
    categories = _table_categories(results)
    rows = []
    for r in _paper_order(results, "table3", ("ablation", "scale-plan")):
        if isinstance(r, PaperRow):
            rows.append((*_paper_wide_row(r, categories), "", ""))
            continue
        scored = [j for j in results.select(*r) if j.status.scored]
        rows.append((*_our_wide_row(results, *r, categories),
                     _num(_mean_of(scored, lambda j: j.object_ratio), 3),
                     _num(_mean_of(scored, lambda j: j.action_ratio), 3)))
    return Table(
        "table3",
        "Table III: ablations, %, per category, with the filtered share of objects and actions (ours)",
        (*_wide_columns(categories), "|O_fil|/|O|", "|A_fil|/|A|"),
        tuple(rows),
        ("no-ef, no-ef+jtp: no filtering, so the ratios are 1 (or blank when the pipeline reports none).",
         *_differences(results, ("ablation", "scale-plan")), *_paper_notes(results.paper)),
    )


def table_iv(results: Results) -> Table:
    categories = _table_categories(results)
    rows = []
    for r in _paper_order(results, "table4", tuple({_kind(m) for m, _ in results.runs()} | {"baseline"})):
        if isinstance(r, PaperRow):
            rows.append((r.paper_name, paper_tables().model,
                         *(f"{v[0]:g}" if (v := r.get(c)) is not None else "" for c in categories)))
            continue
        cells = [r[0], r[1]]
        for category in categories:
            jobs = [j for j in results.select(*r, category=category)
                    if j.status in (JobStatus.RAN, JobStatus.STAGE_FAILED)]
            cells.append(_num(_mean_of(jobs, lambda j: j.planning_seconds), 3))
        rows.append(tuple(cells))
    return Table(
        "table4",
        "Table IV: planning time (PT) per task, s (mean): every stage before execution, model and compute",
        _wide_columns(categories, ("PT (s)",)),
        tuple(rows),
        ("jobs that ran (not error or needs-model jobs); the split into model and compute time, model calls, "
         "tokens and schedules is in table4-detail.", *_paper_notes(results.paper)),
    )


def table_iv_detail(results: Results) -> Table:
    rows = []
    for method, llm in results.runs():
        for category in results.categories():
            jobs = [j for j in results.select(method, llm, category=category)
                    if j.status in (JobStatus.RAN, JobStatus.STAGE_FAILED)]
            if not jobs:
                continue
            rows.append((
                method, llm, category, str(len({j.key.task_id for j in jobs})),
                _num(_mean_of(jobs, lambda j: j.planning_seconds), 3),
                _num(_mean_of(jobs, lambda j: j.model_seconds), 3),
                _num(_mean_of(jobs, lambda j: j.compute_seconds), 3),
                _num(_mean_of(jobs, lambda j: j.model_calls), 1),
                _num(_mean_of(jobs, lambda j: j.tokens), 0),
                _num(_mean_of(jobs, lambda j: j.makespan), 1),
                _num(_mean_of(jobs, lambda j: j.robots_used), 1),
                _num(_mean_of(jobs, lambda j: j.repairs), 2),
            ))
    return Table(
        "table4-detail",
        "Table IV detail: planning time split into model and compute time, model use, schedules (means)",
        ("Method", "LLM", "Category", "No. tasks", "planning s", "model s", "compute s", "model calls", "tokens",
         "makespan", "robots used", "repairs"),
        tuple(rows),
        ("jobs that ran (not error or needs-model jobs); planning = every stage before execution; "
         "compute = planning - model time; cached model answers report the latency of the original call.",),
    )


def clutter_table(results: Results) -> Table:
    levels = sorted({j.key.clutter for j in results.jobs})
    rows = []
    for method, llm in results.runs():
        for level in levels:
            jobs = [j for j in results.select(method, llm, clutter=level) if j.status.scored]
            if not jobs:
                continue
            ran = [j for j in jobs if j.status is not JobStatus.ERROR]
            rows.append((
                method, llm, str(level), str(len({j.key.task_id for j in jobs})),
                _pct(_mean_of(jobs, lambda j: float(j.complete))),
                _num(_mean_of(ran, lambda j: j.planning_seconds), 3),
                _num(_mean_of(ran, lambda j: j.compute_seconds), 3),
                _num(_mean_of(ran, lambda j: j.objects_total or None), 0),
                _num(_mean_of(ran, lambda j: j.object_ratio), 3),
                str(sum(j.cause is Cause.TIMEOUT for j in jobs)),
                str(sum(j.cause is Cause.ERROR for j in jobs)),
            ))
    return Table(
        "clutter",
        "Clutter scaling: N irrelevant objects added to every scene",
        ("Method", "LLM", "N", "No. tasks", "TCR", "planning s", "compute s", "|O|", "|O_fil|/|O|", "timeouts",
         "errors"),
        tuple(rows),
        ("TCR counts timeouts and errors as incomplete; times, |O| and ratios are means over the jobs that ran.",),
    )


def understanding_table(results: Results) -> Table:
    """Per method, category and kind of language: how well the goals were read, before any planning."""
    rows = []
    for method, llm in results.runs():
        jobs = [j for j in results.select(method, llm) if j.goals_predicted is not None]
        if not jobs or method == "oracle-goals":
            continue
        groups: list[tuple[str, list[JobResult]]] = [
            (c, [j for j in jobs if c == OVERALL or j.category == c]) for c in results.categories()]
        kinds = sorted({j.kind for j in jobs if j.kind})
        groups += [(f"kind: {k}", [j for j in jobs if j.kind == k]) for k in kinds]
        for group, members in groups:
            if not members:
                continue
            predicted = sum(j.goals_predicted or 0 for j in members)
            matched = sum(j.goals_matched or 0 for j in members)
            true = sum(j.goals for j in members)
            exact = sum(1 for j in members if j.goals_matched == j.goals_predicted == j.goals)
            partial = sum(1 for j in members if j.partial)
            rows.append((method, llm, group, str(len(members)), _pct(matched / predicted if predicted else None),
                         _pct(matched / true if true else None), _pct(exact / len(members)), str(partial),
                         _pct(_mean_of([j for j in members if j.status.scored], lambda j: float(j.complete)))))
    return Table(
        "understanding",
        "Understanding: predicted goal entries against the ground truth, %",
        ("Method", "LLM", "Group", "No. tasks", "precision", "recall", "exact set", "partly understood", "TCR"),
        tuple(rows),
        ("an entry matches when type (pieces as wholes, a SinkBasin as its Sink), state, contained items and "
         "num_contains agree (scaleplan.scoring.understanding); precision and recall are over all entries of the "
         "group; exact set: the task's entries all match one to one; partly understood: words were left "
         "ungrounded",),
    )


def failures_table(results: Results) -> Table:
    order = {cause: i for i, cause in enumerate(Cause)}
    failed = [j for j in results.jobs if j.status.scored and not j.complete]
    failed.sort(key=lambda j: (order[j.cause], j.key))
    rows = []
    for j in failed:
        step = j.first_failure or (f"{j.failure_stage}: {j.failure_message}" if j.failure_stage else j.error)
        rows.append((
            j.cause.value or "unknown", j.key.task_id, j.key.method, j.key.llm, str(j.key.clutter), str(j.key.seed),
            "; ".join(j.unmet), step.replace("\n", " ")[:300],
        ))
    counts: dict[str, int] = {}
    for j in failed:
        counts[j.cause.value] = counts.get(j.cause.value, 0) + 1
    summary = ", ".join(f"{cause}: {n}" for cause, n in counts.items()) or "none"
    return Table(
        "failures",
        "Failure analysis: jobs that did not complete, by cause",
        ("Cause", "Task", "Method", "LLM", "Clutter", "Seed", "Unmet goal entries", "First failing step"),
        tuple(rows),
        (f"by cause: {summary}",
         "grounding: propose/filter failed, words not grounded, or the plan ran cleanly but met other goals; "
         "missing-precondition: no plan for a subtask, or the validator/simulator saw a precondition unmet; "
         "allocation: no robot or coalition could do a subtask; execution: the simulator refused a step; "
         "timeout: the job ran out of --job-timeout or a planner out of time; error: an exception inside the job."),
    )


def _differences(results: Results, kinds: Sequence[str]) -> tuple[str, ...]:
    """What each method's rows actually change (the registry's description), so no row silently repeats another."""
    names = dict.fromkeys(m for m, _ in results.runs() if _kind(m) in kinds and m in METHODS)
    return tuple(f"{m}: {METHODS[m].description}" for m in names)


def _paper_notes(show: bool) -> tuple[str, ...]:
    if not show:
        return ("the paper's rows are left out: its numbers are for MAT2-THOR, and these tasks are not from a "
                "mat2-thor task file",)
    return (f"rows marked {paper_tables().model}: the paper's published numbers, in full - {paper_tables().citation}; "
            "on MAT2-THOR, not MAT2-THOR-R, so a reference, not a like-for-like comparison",)


def shows_paper(task_files: Sequence[str] | None) -> bool:
    """Whether the paper's numbers belong beside results on these task files (MAT2-THOR ones; unknown: yes).

    >>> shows_paper(["mat2-thor-r.jsonl"]), shows_paper(["mat-thor.jsonl"]), shows_paper(None)
    (True, False, True)
    """
    return task_files is None or all(name.lower().startswith("mat2-thor") for name in task_files)


def build_tables(jobs: Sequence[JobResult], *, paper: bool = True) -> tuple[Table, ...]:
    """Every table of a report, in order; the clutter table only when more than one level was run."""
    results = Results(tuple(jobs), paper)
    tables = [table_ii(results), table_iii(results), table_iv(results), table_iv_detail(results)]
    if len({j.key.clutter for j in results.jobs}) > 1:
        tables.append(clutter_table(results))
    if any(j.goals_predicted is not None for j in results.jobs):
        tables.append(understanding_table(results))
    tables.append(failures_table(results))
    return tuple(tables)


def status_counts(jobs: Sequence[JobResult]) -> dict[str, int]:
    counts = {s.value: 0 for s in JobStatus}
    for j in jobs:
        counts[j.status.value] += 1
    return counts


def report_markdown(tables: Sequence[Table], jobs: Sequence[JobResult]) -> str:
    counts = ", ".join(f"{n} {status}" for status, n in status_counts(jobs).items() if n)
    head = f"# Benchmark report\n\n{len(jobs)} job(s): {counts}.\n\n"
    return head + "\n".join(t.to_markdown() for t in tables)
