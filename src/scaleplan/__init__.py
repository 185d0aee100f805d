"""scaleplan: natural-language instructions to verified plans for heterogeneous robot teams.

The pipeline (see :mod:`scaleplan.pipeline`) reads like the Scale-Plan paper's figure::

    instruction -> propose -> filter (action graph) -> decompose -> allocate
                -> integrate -> validate/repair -> translate -> execute -> score

The Python API (:mod:`scaleplan.api`) is the names in :data:`__all__`; they are imported on first use,
so ``import scaleplan`` stays cheap:

>>> import scaleplan
>>> outcome = scaleplan.plan("Switch off the light")
>>> outcome.ok, len(outcome.schedule.steps)
(True, 2)
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

_EXPORTS: dict[str, str] = {
    "plan": "scaleplan.api",
    "PlanOutcome": "scaleplan.pipeline.outcome",
    "PlanRequest": "scaleplan.pipeline.request",
    "Mode": "scaleplan.pipeline.outcome",
    "Stage": "scaleplan.pipeline.outcome",
    "load_scene": "scaleplan.world.library",
    "Scene": "scaleplan.world.scene",
    "Robot": "scaleplan.robots",
    "Team": "scaleplan.robots",
    "DEFAULT_TEAM": "scaleplan.robots",
    "load_team": "scaleplan.robots",
    "ScaleplanError": "scaleplan.errors",
    "InputError": "scaleplan.errors",
    "ModelError": "scaleplan.errors",
}

__all__ = [
    "DEFAULT_TEAM",
    "InputError",
    "Mode",
    "ModelError",
    "PlanOutcome",
    "PlanRequest",
    "Robot",
    "ScaleplanError",
    "Scene",
    "Stage",
    "Team",
    "__version__",
    "load_scene",
    "load_team",
    "plan",
]

if TYPE_CHECKING:
    from scaleplan.api import plan
    from scaleplan.errors import InputError, ModelError, ScaleplanError
    from scaleplan.pipeline.outcome import Mode, PlanOutcome, Stage
    from scaleplan.pipeline.request import PlanRequest
    from scaleplan.robots import DEFAULT_TEAM, Robot, Team, load_team
    from scaleplan.world.library import load_scene
    from scaleplan.world.scene import Scene


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'scaleplan' has no attribute {name!r}")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(__all__)
