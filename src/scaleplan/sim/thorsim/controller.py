"""ThorSim behind the shape of ``ai2thor.controller.Controller``: run a generated ``plan.py`` with no Unity.

``plan.py`` builds ``Controller(scene=..., agentCount=...)`` and calls ``step(action=..., **kwargs)``,
``last_event`` and ``stop()``. Put a module ``ai2thor/controller.py`` whose ``Controller`` is this class on
the script's path and the script runs in ThorSim, primitive for primitive::

    >>> from scaleplan.sim.thorsim.controller import ThorSimController
    >>> c = ThorSimController(scene="kitchen", agentCount=2)
    >>> event = c.step(action="GetInteractablePoses", objectId="Fridge|-01.60|+00.00|-01.55", agentId=1)
    >>> event.metadata["lastActionSuccess"], len(event.metadata["actionReturn"])
    (True, 1)

Like AI2-THOR's, the constructor loads the scene (here from memory or scaleplan's scene library, no
process is started); ``scenes`` lets a test hand it scenes by name. :func:`replay_plan_script` runs a
generated script in this process against it and returns the script's per-step report.
"""

from __future__ import annotations

import contextlib
import functools
import io
import json
import sys
import tempfile
import types
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from scaleplan.errors import SimulatorError
from scaleplan.sim.thorsim.events import ThorEvent
from scaleplan.sim.thorsim.simulator import ThorSim
from scaleplan.world.scene import Scene


class ThorSimController:
    """``Controller(scene=, agentCount=)``, ``step()``, ``reset(scene=)``, ``last_event``, ``stop()`` over ThorSim."""

    def __init__(self, scene: str = "kitchen", agentCount: int = 1, *,  # ai2thor's keyword names
                 scenes: Mapping[str, Scene] | None = None, **options: Any) -> None:
        self.options = options
        self.scenes = dict(scenes or {})
        self.sim = ThorSim(agent_count=agentCount)
        self.stopped = False
        self.reset(scene)

    def reset(self, scene: str) -> ThorEvent:
        return self.sim.reset(self.scenes.get(scene, scene))

    def step(self, action: str | Mapping[str, Any] | None = None, **kwargs: Any) -> ThorEvent:
        return self.sim.step(action, **kwargs)

    @property
    def last_event(self) -> ThorEvent:
        return self.sim.last_event

    def stop(self) -> None:
        self.stopped = True
        self.sim.close()


def replay_plan_script(script: str, scenes: Mapping[str, Scene] | None = None,
                       args: tuple[str, ...] = ("--any-scene",)) -> list[dict[str, Any]]:
    """Run a ``plan.py`` (the text scaleplan generated) against ThorSim; its report: one dict per step
    (time, robot, skill, args, success, error). A script that stops (SystemExit) raises SimulatorError."""
    module = types.ModuleType("ai2thor.controller")
    module.Controller = functools.partial(ThorSimController, scenes=scenes or {})  # type: ignore[attr-defined]
    package = types.ModuleType("ai2thor")
    package.controller = module  # type: ignore[attr-defined]
    saved = {name: sys.modules.get(name) for name in ("ai2thor", "ai2thor.controller")}
    argv = sys.argv
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "report.json"
        sys.argv = ["plan.py", *args, "--report", str(report)]
        sys.modules["ai2thor"], sys.modules["ai2thor.controller"] = package, module
        try:
            with contextlib.redirect_stdout(io.StringIO()):
                exec(compile(script, "plan.py", "exec"), {"__name__": "__main__"})  # the fixed template, data only
        except SystemExit as stop:
            raise SimulatorError(f"plan.py stopped: {stop.code}") from None
        finally:
            sys.argv = argv
            for name, old in saved.items():
                if old is None:
                    sys.modules.pop(name, None)
                else:
                    sys.modules[name] = old
        steps: list[dict[str, Any]] = json.loads(report.read_text())["steps"]
    return steps
