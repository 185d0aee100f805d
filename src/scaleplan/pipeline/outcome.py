"""What a pipeline run returns: every stage's value, or which stage failed and why.

A run never raises for a failure the world or a model can cause: it returns a
:class:`PlanOutcome` whose ``failure`` names the stage and the reason, with
everything the earlier stages produced (STYLE.md point 8). Inside the run a stage
returns its value or raises :class:`StageFailed`, and the orchestrator records it.
"""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import TYPE_CHECKING

from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Literal
from scaleplan.schedule import Schedule, Step
from scaleplan.task import GoalEntry, TerminalAction

if TYPE_CHECKING:
    from scaleplan.graph.filtering import FilteredProblem
    from scaleplan.pipeline.allocate import Allocation, Option
    from scaleplan.scoring.metrics import TaskScore
    from scaleplan.sim.executor import ExecutionResult
    from scaleplan.validator import ValidationResult


class Mode(enum.Enum):
    """``scale-plan``: the paper's method; ``verified``: plus validation and repair (the default)."""

    SCALE_PLAN = "scale-plan"
    VERIFIED = "verified"


class Stage(enum.Enum):
    PROPOSE = "propose"
    FILTER = "filter"
    DECOMPOSE = "decompose"
    ALLOCATE = "allocate"
    INTEGRATE = "integrate"
    VALIDATE = "validate"
    TRANSLATE = "translate"
    EXECUTE = "execute"
    SCORE = "score"
    PLAN = "plan"  # a classical planner inside a baseline (llm+p, lamma-p-*)


@dataclass(frozen=True)
class Proposal:
    """The propose stage's answer: goal entries, terminal actions over types, what was not understood."""

    goals: tuple[GoalEntry, ...]
    terminal_actions: tuple[TerminalAction, ...]
    ungrounded: tuple[str, ...] = ()
    after: tuple[tuple[int, ...], ...] = ()
    """Per terminal action, the indices of the terminal actions it must follow ("first ... then ...")."""
    notes: tuple[str, ...] = ()
    questions: tuple[str, ...] = ()
    """What a person would ask where the reading had to choose between meanings."""
    confidence: float | None = None
    """The offline reader's confidence in [0, 1] (None when a model proposed)."""
    beyond_the_simulator: tuple[str, ...] = ()
    """Parts that ask what AI2-THOR cannot express ("wake me at 7"), each with the reason."""

    @property
    def partial(self) -> bool:
        """Part of the instruction was not understood or cannot be done in AI2-THOR: planning covers the rest."""
        return bool(self.ungrounded or self.beyond_the_simulator)

    def __post_init__(self) -> None:
        if self.after and len(self.after) != len(self.terminal_actions):
            raise ValueError("Proposal.after needs one entry per terminal action")
        for i, before in enumerate(self.after):
            if any(not 0 <= b < len(self.terminal_actions) or b == i for b in before):
                raise ValueError(f"Proposal.after[{i}] = {before} names no other terminal action")

    def predecessors(self, index: int) -> tuple[int, ...]:
        return self.after[index] if self.after else ()


@dataclass(frozen=True)
class Subtask:
    """A piece of the task: the terminal actions it ends with and the goal literals it achieves."""

    id: str
    description: str
    terminal_actions: tuple[GroundAction, ...]
    goal: tuple[Literal, ...]
    depends_on: tuple[str, ...] = ()


@dataclass(frozen=True)
class SubtaskPlan:
    """A subtask's action sequence at the skill level, and who does it (``()``: not allocated yet).

    Step arguments are object types or PDDL object names; the orchestrator grounds them
    with :func:`scaleplan.domains.household.to_ground_action` against the state reached.
    """

    subtask: str
    robots: tuple[str, ...]
    steps: tuple[TerminalAction, ...]


@dataclass(frozen=True)
class TimedAction:
    """A ground action at a time index, labelled with the subtask it serves."""

    time: int
    action: GroundAction
    subtask: str


@dataclass(frozen=True)
class Repair:
    """One repair: what failed, in words, and the actions the repaired subtask gained or lost."""

    subtask: str
    failure: str
    inserted: tuple[GroundAction, ...]
    removed: tuple[GroundAction, ...]


@dataclass(frozen=True)
class ExecutionRepair:
    """One execution repair (verified mode): the failure seen, in words, what was observed and done."""

    failure: str
    stopped: tuple[str, ...]
    set_aside: tuple[str, ...]
    result: str
    replanned_steps: int = 0


@dataclass(frozen=True)
class TidyUp:
    """What the tidy-up stage did (:mod:`scaleplan.pipeline.tidy`): loose ends tidied, and those left, with why."""

    done: tuple[str, ...] = ()
    left: tuple[str, ...] = ()


class FailureReason(enum.Enum):
    """Why no plan was found, when it is known (``"reason"`` of the failure in plan.json and ``--json``)."""

    IMPOSSIBLE_IN_SIMULATOR = "impossible-in-simulator"
    """No robot could do it in AI2-THOR: an object type lacks the capability, or the placement rules forbid it."""
    BEYOND_THE_TEAM = "beyond-the-team"
    """A robot with the right skills and strength could, this team cannot (a skill missing, an object too heavy)."""


@dataclass(frozen=True)
class StageFailure:
    stage: Stage
    message: str
    reason: FailureReason | None = None


class StageFailed(Exception):
    """What a stage raises when it cannot produce its value; the orchestrator records it as the run's failure.

    ``had`` are the :class:`PlanOutcome` fields the stage produced before it failed (recorded with the
    failure), ``notes`` what it noted on the way. Not a :class:`~scaleplan.errors.ScaleplanError`: it is the
    stages' channel to the orchestrator, and never leaves :func:`scaleplan.pipeline.run.plan_instruction`.

    >>> failed = StageFailed(Stage.DECOMPOSE, "no robot can do s1", subtasks=())
    >>> failed.failure, dict(failed.had)
    (StageFailure(stage=<Stage.DECOMPOSE: 'decompose'>, message='no robot can do s1', reason=None), {'subtasks': ()})
    """

    def __init__(self, stage: Stage, message: str, *, notes: tuple[str, ...] = (),
                 reason: FailureReason | None = None, **had: object) -> None:
        super().__init__(f"{stage.value}: {message}")
        self.stage = stage
        self.message = message
        self.notes = notes
        self.reason = reason
        self.had: Mapping[str, object] = MappingProxyType(had)

    @property
    def failure(self) -> StageFailure:
        return StageFailure(self.stage, self.message, self.reason)


@dataclass(frozen=True)
class PlanOutcome:
    """Everything one run produced. ``failure`` is None when every stage that ran succeeded."""

    instruction: str
    scene: str
    mode: Mode
    failure: StageFailure | None = None
    proposal: Proposal | None = None
    filtered: FilteredProblem | None = None
    subtasks: tuple[Subtask, ...] = ()
    allocation: Allocation | None = None
    subtask_options: Mapping[str, tuple[Option, ...]] = field(default_factory=lambda: MappingProxyType({}))
    """Per subtask, who could do it and how long it takes (the allocation's choices)."""
    timed_plan: tuple[TimedAction, ...] = ()
    validation: ValidationResult | None = None
    repairs: tuple[Repair, ...] = ()
    tidy: TidyUp | None = None
    """What tidying up did; None when it was off (``--no-tidy``, or ``scale-plan`` mode by default)."""
    schedule: Schedule | None = None
    execution: ExecutionResult | None = None
    score: TaskScore | None = None
    execution_repairs: tuple[ExecutionRepair, ...] = ()
    seconds: Mapping[str, float] = field(default_factory=lambda: MappingProxyType({}))
    model_seconds: float = 0.0
    notes: tuple[str, ...] = ()
    """What the stages left out or assumed, in words (parts of the instruction not grounded, ...)."""
    step_subtasks: tuple[tuple[int, str, str], ...] = ()
    """``(time, robot, subtask)`` per schedule step: which subtask the step serves."""
    step_calls: tuple[tuple[int, str, str], ...] = ()
    """``(time, robot, call)`` per schedule step as plan.json says it, a piece named as the piece it acts on
    ("PickupObject(TomatoSliced_0)"; the schedule's args keep the whole object's id)."""

    def call_of(self, step: Step) -> str:
        """How the step reads: its ``step_calls`` entry, else its skill and object types."""
        said = {(t, r): c for t, r, c in self.step_calls}.get((step.time, step.robot))
        return said or f"{step.skill}({', '.join(a.split('|')[0] for a in step.args)})"
    artefacts: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))
    """The files of ``--out`` by name: plan.json, plan.py, domain.pddl, problem.pddl, calls.jsonl, ..."""

    @property
    def ok(self) -> bool:
        return self.failure is None

    @property
    def partial(self) -> bool:
        """Part of the instruction was not understood (``proposal.ungrounded``): the plan covers only the rest."""
        return self.proposal is not None and self.proposal.partial

    def write(self, directory: str | Path) -> tuple[str, ...]:
        """Write the run's files into ``directory`` (created if missing); returns their names.

        The artefacts, ``trace.jsonl`` when the plan was executed, and ``report.html``.
        """
        from scaleplan.pipeline.report import write_outputs

        return write_outputs(Path(directory), self)
