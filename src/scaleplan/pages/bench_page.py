"""``report.html`` of a benchmark run: TCR / GCR / ER per category beside the paper's numbers as bar charts,
planning time per method, the clutter curve, failure causes, then every table of the text report.

>>> from scaleplan.bench.jobs import JobKey, JobResult, JobStatus
>>> job = JobResult(JobKey("t1", "scale-plan", 0, 0, "offline"), JobStatus.RAN, category="simple", complete=True,
...                 gcr=1.0, er=1.0, goals=1, planning_seconds=0.1)
>>> html_text = bench_page([job], paper=True)
>>> html_text.count("<svg"), "paper scale-plan" in html_text
(4, True)
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from scaleplan.bench.jobs import Cause, JobResult
from scaleplan.bench.published import published
from scaleplan.bench.report import Results, build_tables, status_counts
from scaleplan.pages.svg import Points, Series, bar_chart, esc, html_table, line_chart, page

METRICS = (("TCR", "tcr", lambda j: float(j.complete)), ("GCR", "gcr", lambda j: j.gcr), ("ER", "er", lambda j: j.er))


def _mean(jobs: Sequence[JobResult], get: Callable[[JobResult], float | None]) -> float | None:
    values = [v for v in (get(j) for j in jobs) if v is not None]
    return sum(values) / len(values) if values else None


def _percent(value: float | None) -> float | None:
    return None if value is None else 100 * value


def _label(method: str, llm: str, runs: Sequence[tuple[str, str]]) -> str:
    return method if len({m for m, _ in runs}) == len(runs) else f"{method} ({llm})"


def rate_charts(results: Results) -> list[str]:
    runs = results.runs()
    charts = []
    for title, metric, get in METRICS:
        groups: list[tuple[str, Series]] = []
        for category in results.categories():
            bars: list[tuple[str, float | None]] = []
            for method, llm in runs:
                scored = [j for j in results.select(method, llm, category=category) if j.status.scored]
                bars.append((_label(method, llm, runs), _percent(_mean(scored, get))))
            if results.paper:
                for method in dict.fromkeys(m for m, _ in runs):
                    value = published(method, category, metric)
                    if value is not None:
                        bars.append((f"paper {method}", 100 * value))
            groups.append((category, bars))
        beside = " (beside the paper's)" if results.paper else ""
        charts.append(bar_chart(f"{title} per category, %{beside}", groups, unit="%", maximum=100.0))
    return charts


def time_chart(results: Results) -> str:
    runs = results.runs()
    groups: list[tuple[str, Series]] = []
    for method, llm in runs:
        ran = [j for j in results.select(method, llm) if j.status.scored]
        groups.append((_label(method, llm, runs), [
            ("planning s", _mean(ran, lambda j: j.planning_seconds)),
            ("model s", _mean(ran, lambda j: j.model_seconds)),
        ]))
    return bar_chart("planning time per task, s (mean)", groups, unit="")


def clutter_charts(results: Results) -> list[str]:
    levels = sorted({j.key.clutter for j in results.jobs})
    if len(levels) < 2:
        return []
    runs = results.runs()
    planning: list[tuple[str, Points]] = []
    completion: list[tuple[str, Points]] = []
    for method, llm in runs:
        name = _label(method, llm, runs)
        per_level = {n: [j for j in results.select(method, llm, clutter=n) if j.status.scored] for n in levels}
        planning.append((name, [(float(n), _mean(jobs, lambda j: j.planning_seconds)) for n, jobs in
                                per_level.items()]))
        completion.append((name, [(float(n), _percent(_mean(jobs, lambda j: float(j.complete)))) for n, jobs in
                                  per_level.items()]))
    xs = [float(n) for n in levels]
    return [line_chart("planning time against clutter, s", xs, planning, x_label="N irrelevant objects"),
            line_chart("TCR against clutter, %", xs, completion, unit="%", x_label="N irrelevant objects",
                       maximum=100.0)]


def cause_chart(results: Results) -> str:
    runs = results.runs()
    failed = [j for j in results.jobs if j.status.scored and not j.complete]
    causes = [c for c in Cause if any(j.cause is c for j in failed)]
    groups: list[tuple[str, Series]] = [
        (cause.value or "unknown", [(_label(m, llm, runs), float(sum(
            j.cause is cause and j.key.method == m and j.key.llm == llm for j in failed))) for m, llm in runs])
        for cause in causes]
    if not groups:
        return '<p class="ok">no failed job</p>'
    return bar_chart("jobs that did not complete, by cause", groups)


def bench_page(jobs: Sequence[JobResult], *, paper: bool = True) -> str:
    """The whole page (see the module docstring)."""
    results = Results(tuple(jobs), paper)
    counts = ", ".join(f"{n} {status}" for status, n in status_counts(jobs).items() if n)
    parts = ["<h1>Benchmark report</h1>", f"<p>{len(jobs)} job(s): {esc(counts)}.</p>",
             "<h2>Task completion, goal-condition recall, executability</h2>", *rate_charts(results),
             "<h2>Planning time</h2>", time_chart(results)]
    clutter = clutter_charts(results)
    if clutter:
        parts += ["<h2>Clutter</h2>", *clutter]
    parts += ["<h2>Failure causes</h2>", cause_chart(results)]
    if paper:
        parts.append('<p class="dim">paper numbers: the Scale-Plan paper on MAT2-THOR (see the text report for '
                     "their sources); categories without a published number show none.</p>")
    for table in build_tables(jobs, paper=paper):
        parts.append(f"<h2>{esc(table.title)}</h2>")
        parts.append(html_table(table.columns, table.rows))
        parts += [f'<p class="dim">{esc(note)}</p>' for note in table.notes]
    return page("scaleplan benchmark report", "\n".join(parts))
