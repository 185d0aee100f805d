"""A saved plan (``plan.json``) run again in a simulator and scored: ``scaleplan execute``.

The plan's scene is loaded as it was asked for (a built-in name, ``FloorPlanN`` or a scene file, relative
to the plan's directory when not found from the current one), its team rebuilt from the robots it lists,
and its steps executed and scored against its goal entries exactly as ``scaleplan plan --execute`` does.
"""

from __future__ import annotations

import json
import time
from dataclasses import replace
from pathlib import Path
from types import MappingProxyType

from scaleplan.errors import InputError
from scaleplan.pipeline.outcome import Mode, PlanOutcome, Proposal, Stage, StageFailure
from scaleplan.pipeline.translate import SavedPlan, read_plan_document
from scaleplan.scoring.metrics import score_task
from scaleplan.sim.executor import execute
from scaleplan.sim.protocol import Simulator
from scaleplan.world.library import load_scene
from scaleplan.world.scene import Scene


def read_plan_file(path: Path) -> SavedPlan:
    """A ``plan.json`` read and checked; InputError saying what is wrong with it."""
    try:
        document = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read {path}: {getattr(exc, 'strerror', None) or exc}") from None
    except json.JSONDecodeError as exc:
        raise InputError(f"{path} is not JSON ({exc.msg}, line {exc.lineno}): give a plan.json from plan --out"
                         ) from None
    return read_plan_document(document, str(path))


def _scene(saved: SavedPlan, directory: Path) -> Scene:
    beside = directory / saved.scene_spec
    if not Path(saved.scene_spec).exists() and beside.is_file():
        return load_scene(str(beside))
    return load_scene(saved.scene_spec)


def execute_saved(path: Path, *, sim: str = "thorsim", thor_platform: str = "auto", force_action: bool = True,
                  simulator: Simulator | None = None) -> PlanOutcome:
    """Execute the plan in ``path`` and score it; a failed run is a recorded execute-stage failure."""
    from scaleplan.pipeline.run import make_simulator

    saved = read_plan_file(path)
    scene = _scene(saved, path.parent)
    outcome = PlanOutcome(saved.instruction, scene.name, Mode.VERIFIED,
                          proposal=Proposal(saved.goals, saved.terminal_actions), schedule=saved.schedule,
                          step_subtasks=saved.step_subtasks,
                          artefacts=MappingProxyType({"plan.json": path.read_text(encoding="utf-8")}))
    sim_used = simulator or make_simulator(sim, len(saved.team), thor_platform=thor_platform)
    started = time.perf_counter()
    try:
        execution = execute(saved.schedule, sim_used, scene, saved.team, force_action=force_action)
    finally:
        sim_used.close()
    seconds = {Stage.EXECUTE.value: time.perf_counter() - started}
    outcome = replace(outcome, execution=execution, seconds=MappingProxyType(seconds))
    if saved.goals:
        outcome = replace(outcome, score=score_task(saved.goals, execution.final_objects, execution.cleaned))
    if execution.first_failure is not None:
        first = execution.first_failure
        outcome = replace(outcome, failure=StageFailure(Stage.EXECUTE, f"{first.step}: {first.error}"))
    return outcome
