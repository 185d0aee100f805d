"""One benchmark job (task x method x seed x clutter x model) and what it gave.

A :class:`JobResult` is what the store keeps, one row per :class:`JobKey`; it is
plain data (JSON round trip) so a killed run resumes from the rows alone.

>>> key = JobKey("mat2r-001", "scale-plan", 0, 100, "offline")
>>> key.slug
'mat2r-001__scale-plan__s0__c100__offline'
>>> JobResult.from_json(JobResult(key, JobStatus.NEEDS_MODEL).to_json()).status
<JobStatus.NEEDS_MODEL: 'needs-model'>
"""

from __future__ import annotations

import enum
import hashlib
import json
import re
from collections.abc import Mapping
from dataclasses import dataclass, field, fields
from typing import Any

from scaleplan.bench.datasets import BenchmarkTask
from scaleplan.llm.protocol import FrozenDict

_UNSAFE = re.compile(r"[^A-Za-z0-9._+-]+")
_MAX_SLUG = 120


class JobStatus(enum.Enum):
    """``ran``: planned, executed and scored (complete or not); ``stage-failed``: the method
    returned a failure at some stage (scored as incomplete); ``error``: an exception inside the
    job (a bug or the environment; scored as incomplete, listed apart); ``needs-model``: the
    method needs a language model and got ``--llm offline`` (not run, not scored)."""

    RAN = "ran"
    STAGE_FAILED = "stage-failed"
    ERROR = "error"
    NEEDS_MODEL = "needs-model"

    @property
    def scored(self) -> bool:
        return self is not JobStatus.NEEDS_MODEL


class Cause(enum.Enum):
    """Why a task was not completed (the failure analysis groups by this)."""

    NONE = ""
    GROUNDING = "grounding"  # propose/filter failed, words not grounded, or a clean run met the wrong goals
    MISSING_PRECONDITION = "missing-precondition"  # no plan reaches the goal, or the validator/executor saw one unmet
    ALLOCATION = "allocation"  # no robot or coalition can do a subtask, or integration failed
    IMPOSSIBLE = "impossible-in-simulator"  # no robot could reach a goal in AI2-THOR (a type lacks the capability)
    EXECUTION = "execution"  # the simulator refused a step
    ERROR = "error"  # an exception inside the job
    TIMEOUT = "timeout"  # the job ran out of --job-timeout, or a planner ran out of time


@dataclass(frozen=True, order=True)
class JobKey:
    """The unique key of a job, and of its row in the store."""

    task_id: str
    method: str
    seed: int
    clutter: int
    llm: str

    @property
    def slug(self) -> str:
        """A directory name for the job's logs (``DIR/jobs/<slug>/``), unique per key and at most 120 characters.

        Keys whose parts are already safe names keep their readable slug; any other key (``a/b``, a model spec
        ``openai:gpt-4o``, a 300-character id) gets a shortened readable part and a hash of the exact key, so
        ``a/b`` and ``a_b`` never share a directory.

        >>> JobKey("a/b", "scale-plan", 0, 0, "offline").slug != JobKey("a_b", "scale-plan", 0, 0, "offline").slug
        True
        >>> len(JobKey("x" * 300, "scale-plan", 0, 0, "offline").slug) <= 120
        True
        """
        parts = (self.task_id, self.method, f"s{self.seed}", f"c{self.clutter}", self.llm)
        safe = [_UNSAFE.sub("_", p) for p in parts]
        readable = "__".join(safe)
        if safe == list(parts) and len(readable) <= _MAX_SLUG:
            return readable
        digest = hashlib.sha256(json.dumps(parts).encode("utf-8")).hexdigest()[:12]
        return f"{readable[: _MAX_SLUG - len(digest) - 1]}~{digest}"


@dataclass(frozen=True)
class JobSpec:
    """Everything a worker needs to run one job (picklable: sent to processes and Ray)."""

    key: JobKey
    task: BenchmarkTask
    base_url: str | None = None
    use_cache: bool = True
    planner_timeout: float = 30.0
    llm_timeout: float = 60.0
    data_dir: str | None = None
    job_timeout: float | None = None  # seconds for the whole job; None: no limit


@dataclass(frozen=True)
class JobResult:
    """What one job gave. Timings (``*_seconds``, ``stage_seconds``) are the only fields that vary between reruns."""

    key: JobKey
    status: JobStatus
    category: str = ""
    floor_plan: str = ""
    complete: bool = False
    gcr: float = 0.0
    er: float = 0.0
    goals: int = 0
    unmet: tuple[str, ...] = ()
    cause: Cause = Cause.NONE
    failure_stage: str = ""
    failure_message: str = ""
    first_failure: str = ""
    error: str = ""
    planning_seconds: float = 0.0
    model_seconds: float = 0.0
    compute_seconds: float = 0.0
    execution_seconds: float = 0.0
    stage_seconds: Mapping[str, float] = field(default_factory=FrozenDict)
    model_calls: int = 0
    prompt_tokens: int = 0
    completion_tokens: int = 0
    objects_total: int = 0
    objects_kept: int = 0
    object_ratio: float | None = None
    action_ratio: float | None = None
    makespan: int | None = None
    robots_used: int | None = None
    repairs: int = 0
    steps: int = 0
    kind: str = ""
    """The task's kind of language (our corpus's ``kind`` field), for the understanding table."""
    goals_predicted: int | None = None
    goals_matched: int | None = None
    """Understanding: how many goal entries were proposed and how many match the ground truth."""
    partial: bool = False
    """Part of the instruction was not understood (``not_understood`` is not empty)."""
    artefacts: Mapping[str, str] = field(default_factory=FrozenDict, compare=False)
    """Log files for ``DIR/jobs/<slug>/`` (plan.json, calls.jsonl, trace.jsonl, ...); not kept in the store."""

    def __post_init__(self) -> None:
        if not 0.0 <= self.gcr <= 1.0 or not 0.0 <= self.er <= 1.0:
            raise ValueError(f"job {self.key.slug}: gcr and er must be in [0, 1], got {self.gcr}, {self.er}")
        if self.complete and self.status is not JobStatus.RAN:
            raise ValueError(f"job {self.key.slug}: only a job that ran can be complete")
        object.__setattr__(self, "unmet", tuple(self.unmet))
        object.__setattr__(self, "stage_seconds", FrozenDict(self.stage_seconds))  # picklable, read-only
        object.__setattr__(self, "artefacts", FrozenDict(self.artefacts))

    @property
    def tokens(self) -> int:
        return self.prompt_tokens + self.completion_tokens

    def to_json(self) -> dict[str, Any]:
        """Every field but ``artefacts``, as plain JSON."""
        out: dict[str, Any] = {}
        for f in fields(self):
            if f.name == "artefacts":
                continue
            value = getattr(self, f.name)
            if isinstance(value, JobKey):
                value = {k.name: getattr(value, k.name) for k in fields(JobKey)}
            elif isinstance(value, enum.Enum):
                value = value.value
            elif isinstance(value, tuple):
                value = list(value)
            elif isinstance(value, Mapping):
                value = dict(sorted(value.items()))
            out[f.name] = value
        return out

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> JobResult:
        values = dict(data)
        values["key"] = JobKey(**values["key"])
        values["status"] = JobStatus(values["status"])
        values["cause"] = Cause(values.get("cause", ""))
        values["unmet"] = tuple(values.get("unmet", ()))
        known = {f.name for f in fields(cls)}
        return cls(**{k: v for k, v in values.items() if k in known})
