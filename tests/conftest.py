"""Shared fixtures. Tests that need the reference data skip, saying why, when it is absent."""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from hypothesis import settings as hypothesis_settings

from scaleplan import settings

# CI runs the property tests on a fixed sequence of examples, so a landing never depends on luck; local runs
# explore new examples each time (and keep failures in .hypothesis/ to replay them).
hypothesis_settings.register_profile("ci", derandomize=True, print_blob=True)
if os.environ.get("CI"):
    hypothesis_settings.load_profile("ci")

REPO = Path(__file__).resolve().parent.parent


@pytest.fixture
def data_dir() -> Path:
    """The reference data directory ($SCALEPLAN_DATA); skips the test when it is not set."""
    root = settings.data_dir()
    if root is None or not root.is_dir():
        pytest.skip(f"reference data not available: set {settings.ENV_VAR} to the shared data directory")
    return root


@pytest.fixture(autouse=True)
def _no_data_dir_override() -> Iterator[None]:
    yield
    settings.set_data_dir(None)


def replay_mismatches(schedule: Any, scene: Any, team: Any, force_action: bool, result: Any) -> list[str]:
    """Where the plan.py of an executed schedule, run against a ThorSim-backed Controller, does not do what
    the executor did (a step that succeeded in one and failed in the other); [] when it replays exactly."""
    from scaleplan.pipeline.translate import translate
    from scaleplan.sim.thorsim.controller import replay_plan_script

    _, script = translate(schedule, team, scene, force_action=force_action)
    args = ("--any-scene",) if force_action else ("--any-scene", "--no-force")
    replayed = replay_plan_script(script, {scene.name: scene}, args)
    executed = [(r.step.time, r.step.robot, r.step.skill, r.success, r.error) for r in result.records]
    scripted = [(s["time"], s["robot"], s["skill"], s["success"], s["error"]) for s in replayed]
    if len(executed) != len(scripted):
        return [f"{len(executed)} steps executed, {len(scripted)} in plan.py"]
    return [f"t={e[0]} {e[1]} {e[2]}: executor {'ok' if e[3] else e[4]!r}, plan.py {'ok' if s[3] else s[4]!r}"
            for e, s in zip(executed, scripted, strict=True) if e[3] != s[3]]


REPLAYED: list[str] = []  # one entry per executed plan whose plan.py was replayed (the count is reported)


def pytest_terminal_summary(terminalreporter: Any) -> None:
    terminalreporter.write_line(f"plan.py replayed exactly what --execute did for {len(REPLAYED)} executed plans")


@pytest.fixture(autouse=True)
def _plan_py_replays_every_executed_plan(monkeypatch: pytest.MonkeyPatch) -> Iterator[None]:
    """Every plan a test executes in ThorSim through the pipeline or the benchmark (in this process): its
    plan.py, run against a ThorSim-backed ``ai2thor`` Controller, must succeed exactly where ``--execute`` did."""
    from scaleplan.pipeline import run as pipeline_run
    from scaleplan.sim import executor
    from scaleplan.sim.thorsim import ThorSim
    from scaleplan.sim.thorsim.simulator import MAX_AGENTS

    executed: list[tuple[Any, ...]] = []
    real = executor.execute

    def recording(schedule: Any, sim: Any, scene: Any, team: Any, *, force_action: bool = True,
                  reset: bool = True) -> Any:
        result = real(schedule, sim, scene, team, force_action=force_action, reset=reset)
        # not a fake, faulty or real simulator; not an execution repair's continuation
        if type(sim) is ThorSim and reset and 0 < len(team) <= MAX_AGENTS:
            executed.append((schedule, scene, team, force_action, result))
        return result

    monkeypatch.setattr(executor, "execute", recording)
    monkeypatch.setattr(pipeline_run, "execute", recording)
    yield
    for schedule, scene, team, force_action, result in executed:
        wrong = replay_mismatches(schedule, scene, team, force_action, result)
        assert not wrong, f"plan.py does not replay the execution on {scene.name}: " + "; ".join(wrong)
        REPLAYED.append(scene.name)
