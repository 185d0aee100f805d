"""What the offline reasoner returns: an :class:`Interpretation` of one instruction."""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum

from scaleplan.task import GoalEntry, TerminalAction


class Ordering(Enum):
    """The order the instruction asks for, over all its clauses."""

    UNORDERED = "unordered"  # "and": whatever the planner finds best
    SEQUENTIAL = "sequential"  # "first ... then ...", "after that"
    PARALLEL = "parallel"  # "at the same time", "while", "parallelly"
    MIXED = "mixed"  # both kinds of hints


@dataclass(frozen=True)
class ClauseReading:
    """One clause: its text, what it asks, and which earlier clauses it must follow (by index)."""

    text: str
    intent: str | None
    goals: tuple[GoalEntry, ...] = ()
    actions: tuple[TerminalAction, ...] = ()
    after: tuple[int, ...] = ()
    parallel: bool = False


@dataclass(frozen=True)
class Interpretation:
    """What the offline reasoner made of an instruction."""

    instruction: str
    goals: tuple[GoalEntry, ...]
    terminal_actions: tuple[TerminalAction, ...]
    order: Ordering
    clauses: tuple[ClauseReading, ...]
    ungrounded: tuple[str, ...]
    notes: tuple[str, ...]
    questions: tuple[str, ...] = ()
    """What a person would ask where the reader had to choose ("Which lamp: the desk lamp or the floor lamp?")."""
    confidence: float = 1.0
    """How sure the reading is, in [0, 1]: lower for each part not understood and each guess by similarity."""
    beyond_the_simulator: tuple[str, ...] = ()
    """Parts that ask what AI2-THOR cannot express ("wake me at 7"), each with the reason."""

    @property
    def partial(self) -> bool:
        """Whether part of the instruction was not understood or cannot be done in AI2-THOR."""
        return bool(self.ungrounded or self.beyond_the_simulator)

    @property
    def grounded(self) -> bool:
        """Whether anything usable came out (a goal or a terminal action)."""
        return bool(self.goals or self.terminal_actions)

    def dependencies(self) -> tuple[tuple[int, int], ...]:
        """(before, after) clause index pairs, sorted."""
        return tuple(sorted((b, i) for i, c in enumerate(self.clauses) for b in c.after))
