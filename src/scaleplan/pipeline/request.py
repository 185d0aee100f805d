"""What a pipeline run is asked to do.

>>> PlanRequest("Put the apple in the fridge").mode.value
'verified'
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from types import MappingProxyType

from scaleplan.pipeline.outcome import Mode
from scaleplan.robots import Team
from scaleplan.task import GoalEntry
from scaleplan.world.scene import Scene


class Filtering(enum.Enum):
    """How the problem is cut down before decomposition (the paper's method, ours, and the ablations)."""

    GRAPH = "graph"  # Scale-Plan: backward DFS over the action graph (scaleplan.graph.filtering, mode graph)
    RELEVANCE = "relevance"  # ours: the ground-atom relevance closure (mode relevance)
    NONE = "none"  # no environment filtering (ablation "no-ef")
    MODEL_SHALLOW = "model-shallow"  # the model picks relevant objects itself (ablation "llm-sf")


DEFAULT_FILTERING = MappingProxyType({Mode.SCALE_PLAN: Filtering.GRAPH, Mode.VERIFIED: Filtering.RELEVANCE})
"""Per mode, the filtering used when a request names none (the README's filtering table says why)."""


@dataclass(frozen=True)
class PlanRequest:
    """One instruction to plan (and maybe execute and score).

    ``scene`` and ``robots`` are names/specs as on the command line, or values.
    ``goals`` are known goal entries (benchmark tasks): when given, the executed
    result is scored against them.
    """

    instruction: str
    scene: str | Scene = "kitchen"
    robots: str | Team | None = None
    llm: str = "offline"
    base_url: str | None = None
    mode: Mode = Mode.VERIFIED
    planner: str = "builtin"
    execute: bool = False
    sim: str = "thorsim"
    thor_platform: str = "auto"  # with sim="thor": auto, cloud (CloudRendering) or x11
    force_action: bool = True
    use_cache: bool = True
    llm_timeout: float = 60.0  # seconds per model request
    goals: tuple[GoalEntry, ...] = ()
    filtering: Filtering | None = None  # None: DEFAULT_FILTERING[mode]
    joint_decompose_allocate: bool = False  # ablation "no-ef+jtp": decomposition and allocation in one call
    planner_timeout: float = 30.0
    max_repairs: int = 5
    max_execution_repairs: int = 2  # verified mode: replans after a failed executed step
    oracle_goals: bool = False  # reference "oracle-goals": ``goals`` go straight to filtering and planning
    allow_partial: bool = False  # a partly understood instruction counts as a success
    tidy: bool | None = None  # tidy-up goals after the task's (pipeline.tidy); None: on in verified mode only

    @property
    def tidy_used(self) -> bool:
        """Whether the plan is tidied up: ``tidy`` when given, else on for ``verified``, off for ``scale-plan``
        (the paper's method as published).

        >>> PlanRequest("x").tidy_used, PlanRequest("x", mode=Mode.SCALE_PLAN).tidy_used
        (True, False)
        """
        return self.mode is Mode.VERIFIED if self.tidy is None else self.tidy

    @property
    def filtering_used(self) -> Filtering:
        return DEFAULT_FILTERING[self.mode] if self.filtering is None else self.filtering
