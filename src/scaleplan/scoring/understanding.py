"""Understanding: the predicted goal entries against the task's ground truth, before any planning.

A predicted entry matches a true one when they name the same type (a piece counts as its whole, a
SinkBasin as its Sink, as the scoring rules say), ask for the same state, contain the same items
(as a multiset, pieces as wholes) and the same ``num_contains``. Precision is the share of predicted
entries that match a true one, recall the share of true entries matched, and a task is read
*exactly* when both sets match one to one.

>>> from scaleplan.task import GoalEntry, GoalState
>>> truth = (GoalEntry("Fridge", ("Apple",)), GoalEntry("LightSwitch", (), GoalState.OFF))
>>> u = understanding((GoalEntry("Fridge", ("AppleSliced",)),), truth)
>>> u.precision, u.recall, u.exact
(1.0, 0.5, False)
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from scaleplan.scoring.metrics import BASIN_OF
from scaleplan.task import GoalEntry
from scaleplan.world.knowledge import base_type, canonical_type

_BASINS = {v: k for k, v in BASIN_OF.items()}


def _name(name: str) -> str:
    whole = base_type(name) if canonical_type(name) is not None else name
    low = whole.lower()
    return _BASINS.get(low, low)


def _key(entry: GoalEntry) -> tuple[object, ...]:
    items = tuple(sorted(Counter(_name(c) for c in entry.contains).items()))
    num = entry.num_contains if entry.num_contains is not None and entry.num_contains < len(entry.contains) else None
    return _name(entry.name), entry.state, items, num


@dataclass(frozen=True)
class Understanding:
    """How well one task's goals were read."""

    predicted: int
    true: int
    matched: int

    @property
    def precision(self) -> float:
        return self.matched / self.predicted if self.predicted else (1.0 if not self.true else 0.0)

    @property
    def recall(self) -> float:
        return self.matched / self.true if self.true else 1.0

    @property
    def exact(self) -> bool:
        return self.matched == self.predicted == self.true


def understanding(predicted: Sequence[GoalEntry], truth: Sequence[GoalEntry]) -> Understanding:
    """Match predicted goal entries to true ones, one to one."""
    left = Counter(_key(e) for e in truth)
    matched = 0
    for entry in predicted:
        key = _key(entry)
        if left[key] > 0:
            left[key] -= 1
            matched += 1
    return Understanding(len(predicted), len(truth), matched)


@dataclass(frozen=True)
class UnderstandingRow:
    """Totals over a group of tasks: micro-averaged precision and recall, exact-set accuracy."""

    group: str
    tasks: int
    precision: float
    recall: float
    exact: float


def summarise(group: str, results: Iterable[Understanding]) -> UnderstandingRow:
    rows = list(results)
    predicted = sum(r.predicted for r in rows)
    true = sum(r.true for r in rows)
    matched = sum(r.matched for r in rows)
    return UnderstandingRow(group, len(rows), matched / predicted if predicted else 0.0,
                            matched / true if true else 0.0, sum(r.exact for r in rows) / len(rows) if rows else 0.0)
