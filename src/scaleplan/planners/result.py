"""What every planner returns, and the one method every planner has.

>>> r = PlanResult(PlanStatus.SOLVED, (GroundAction("noop"),), "", 0.01)
>>> r.solved, len(r.plan)
(True, 1)
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Protocol

from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Domain, Problem


class PlanStatus(enum.Enum):
    SOLVED = "solved"
    UNSOLVABLE = "unsolvable"  # proved: no plan exists
    TIMEOUT = "timeout"
    ERROR = "error"  # the planner failed (bad input, out of memory, crash); see the message


@dataclass(frozen=True)
class PlanResult:
    """A planner's answer: a status, the plan (empty unless SOLVED), a message in words, wall-clock seconds."""

    status: PlanStatus
    plan: tuple[GroundAction, ...] = ()
    message: str = ""
    seconds: float = 0.0

    def __post_init__(self) -> None:
        if self.plan and self.status is not PlanStatus.SOLVED:
            raise ValueError(f"a {self.status.value} result cannot carry a plan")

    @property
    def solved(self) -> bool:
        return self.status is PlanStatus.SOLVED


class Planner(Protocol):
    """A sequential planner for the PDDL fragment of :mod:`scaleplan.pddl.model`."""

    def solve(self, domain: Domain, problem: Problem, *, timeout: float = 60.0) -> PlanResult: ...
