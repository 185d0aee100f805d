"""The Scale-Plan paper's Tables II-IV, in full, to print beside ours (``published_scale_plan.json``).

Every number is the paper's own (MAT2-THOR, GPT-5.2); nothing comes from a secondary source and nothing is
estimated. We run MAT2-THOR-R (a reconstruction, see the data README) with whatever ``--llm`` was given,
so the paper's rows are a reference, not a like-for-like comparison.

>>> published("scale-plan", "overall", "tcr")
0.78
>>> published("no-ef+jtp", "complex", "gcr", table="table3")
0.65
>>> published("lamma-p-corrected", "vague", "planning_seconds", table="table4")
83.0
>>> published("verified", "overall", "tcr") is None
True
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from importlib.resources import files

METRICS = ("tcr", "gcr", "er")
TABLES = ("table2", "table3", "table4")


@dataclass(frozen=True)
class PaperRow:
    """One method's row of a paper table: per category, (TCR, GCR, ER) as fractions, or the planning time."""

    paper_name: str
    method: str  # our method name
    values: tuple[tuple[str, tuple[float, ...]], ...]

    def get(self, category: str) -> tuple[float, ...] | None:
        return dict(self.values).get(category)


@dataclass(frozen=True)
class PaperTables:
    citation: str
    model: str
    categories: tuple[str, ...]
    tasks: tuple[tuple[str, int], ...]
    titles: tuple[tuple[str, str], ...]
    rows: tuple[tuple[str, tuple[PaperRow, ...]], ...]

    def table(self, name: str) -> tuple[PaperRow, ...]:
        return dict(self.rows)[name]

    def title(self, name: str) -> str:
        return dict(self.titles)[name]


@cache
def paper_tables() -> PaperTables:
    """The stored tables, checked once: every row has every category with the right number of values."""
    data = json.loads(files("scaleplan.bench").joinpath("published_scale_plan.json").read_text(encoding="utf-8"))
    categories = tuple(data["categories"])
    rows = []
    for name in TABLES:
        width = 1 if name == "table4" else len(METRICS)
        table = []
        for row in data[name]["rows"]:
            values = []
            for category in (*categories, "overall"):
                cell = row[category]
                numbers = tuple(float(v) for v in (cell if isinstance(cell, list) else [cell]))
                if len(numbers) != width:
                    raise ValueError(f"{name} {row['paper']} {category}: {len(numbers)} values, expected {width}")
                values.append((category, numbers if name == "table4" else tuple(v / 100 for v in numbers)))
            table.append(PaperRow(row["paper"], row["method"], tuple(values)))
        rows.append((name, tuple(table)))
    return PaperTables(data["citation"], data["model"], categories, tuple(data["tasks"].items()),
                       tuple((n, data[n]["title"]) for n in TABLES), tuple(rows))


def published(method: str, category: str, metric: str, *, table: str = "table2") -> float | None:
    """The paper's ``metric`` (tcr, gcr, er; planning_seconds in table4) for ``method`` on ``category``."""
    for row in paper_tables().table(table):
        if row.method == method:
            values = row.get(category)
            if values is None:
                return None
            if table == "table4":
                return values[0] if metric == "planning_seconds" else None
            return values[METRICS.index(metric)] if metric in METRICS else None
    return None
