"""Plan-to-code (paper §III-E): a validated schedule as a JSON plan and as a runnable AI2-THOR script.

The translation is deterministic and template-based. The script is a fixed template
(``templates/ai2thor_script.py.tmpl``) into which only data is placed: the schedule
as a JSON string literal. Skill names are checked against :data:`scaleplan.robots.SKILLS`
and robot names against the team, so nothing a model wrote can become code.

>>> from scaleplan.robots import DEFAULT_TEAM
>>> from scaleplan.schedule import Schedule, Step
>>> plan = plan_document(Schedule((Step(0, "robot1", "SwitchOff", ("LightSwitch|1",)),)), DEFAULT_TEAM, "kitchen")
>>> plan["steps"]
[{'time': 0, 'robot': 'robot1', 'skill': 'SwitchOff', 'args': ['LightSwitch|1']}]
"""

from __future__ import annotations

import json
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from importlib import resources
from string import Template
from typing import Any

from scaleplan import __version__
from scaleplan.errors import InputError, ScaleplanError
from scaleplan.planners.grounding import GroundAction
from scaleplan.robots import SKILLS, Robot, Team, make_team
from scaleplan.schedule import Schedule, Step
from scaleplan.task import GoalEntry, TerminalAction

PLAN_FORMAT = "scaleplan-plan/2"
"""Version 2 added what the plan is for (instruction, scene as asked, goals, terminal actions), its validation
and its PDDL actions; version 1 files (scene, robots, steps only) are still read."""
READABLE_FORMATS = ("scaleplan-plan/1", PLAN_FORMAT)


def plan_document(schedule: Schedule, team: Team, scene: str, about: Mapping[str, Any] | None = None
                  ) -> dict[str, Any]:
    """The JSON plan: scene, robots, makespan, time-indexed steps, and the fields of ``about``.

    ``about`` (see :func:`plan_context`) says what the plan is for; ``plan.json`` has it, the copy
    embedded in ``plan.py`` does not need it.
    """
    names = {r.name for r in team}
    for step in schedule.steps:
        if step.skill not in SKILLS:
            raise InputError(f"cannot translate {step}: {step.skill} is not a skill ({', '.join(SKILLS)})")
        if step.robot not in names:
            raise InputError(f"cannot translate {step}: {step.robot} is not in the team ({', '.join(sorted(names))})")
    return {
        "format": PLAN_FORMAT,
        "scene": scene,
        "robots": [
            {"name": r.name, "skills": sorted(r.skills), "mass_capacity": r.mass_capacity} for r in team
        ],
        "makespan": schedule.makespan,
        "steps": [
            {"time": s.time, "robot": s.robot, "skill": s.skill, "args": list(s.args)} for s in schedule.steps
        ],
        **(about or {}),
    }


def plan_context(*, instruction: str, scene_spec: str, mode: str, goals: Sequence[GoalEntry],
                 terminal_actions: Sequence[object], valid: bool, validation: str,
                 pddl_plan: Sequence[tuple[int, str, str]],
                 step_subtasks: Sequence[tuple[int, str, str]] = ()) -> dict[str, Any]:
    """What a saved plan is for and how it was checked: the extra fields of ``plan.json``.

    ``pddl_plan`` is ``(time, ground action, subtask)`` per action; ``scaleplan validate`` replays it.
    ``step_subtasks`` is ``(time, robot, subtask)`` per step (``step_subtasks`` in the file).
    """
    return {
        "created_by": f"scaleplan {__version__}",
        "instruction": instruction,
        "scene_spec": scene_spec,
        "mode": mode,
        "goals": [g.to_json() for g in goals],
        "terminal_actions": [str(a) for a in terminal_actions],
        "validation": {"valid": valid, "message": validation},
        "pddl_plan": [{"time": t, "action": a, "subtask": sub} for t, a, sub in pddl_plan],
        "step_subtasks": [{"time": t, "robot": r, "subtask": sub} for t, r, sub in step_subtasks],
    }


@dataclass(frozen=True)
class SavedPlan:
    """A ``plan.json`` read back: what :func:`scaleplan.sim.executor.execute` and the scorer need."""

    scene_spec: str
    team: Team
    schedule: Schedule
    goals: tuple[GoalEntry, ...]
    instruction: str
    pddl_plan: tuple[tuple[int, GroundAction], ...]
    terminal_actions: tuple[TerminalAction, ...] = ()
    step_subtasks: tuple[tuple[int, str, str], ...] = ()


def read_plan_document(document: object, source: str) -> SavedPlan:
    """Check a ``plan.json`` document and read it; InputError naming the file and the field otherwise."""
    if not isinstance(document, dict):
        raise InputError(f"{source}: expected a JSON object written by scaleplan plan --out")
    if document.get("format") not in READABLE_FORMATS:
        raise InputError(f"{source}: format {document.get('format')!r} is not a scaleplan plan "
                         f"(readable: {', '.join(READABLE_FORMATS)})")
    try:
        robots = make_team(Robot(str(r["name"]), frozenset(r["skills"]), r.get("mass_capacity"))
                           for r in document["robots"])
        steps = tuple(Step(int(s["time"]), str(s["robot"]), str(s["skill"]), tuple(str(a) for a in s["args"]))
                      for s in document["steps"])
        goals = tuple(GoalEntry.from_json(g) for g in document.get("goals", []))
        pddl = tuple((int(p["time"]), GroundAction.parse(str(p["action"]))) for p in document.get("pddl_plan", []))
        terminal = tuple(TerminalAction.parse(str(a)) for a in document.get("terminal_actions", []))
        serves = tuple((int(x["time"]), str(x["robot"]), str(x["subtask"])) for x in document.get("step_subtasks", []))
        scene = str(document.get("scene_spec") or document["scene"])
        schedule = Schedule(steps)
        plan_document(schedule, robots, scene)  # the same skill and robot checks as when it was written
    except (KeyError, TypeError, ValueError, ScaleplanError) as exc:
        detail = f"missing field {exc}" if isinstance(exc, KeyError) else str(exc)
        raise InputError(f"{source}: not a readable scaleplan plan ({detail})") from None
    return SavedPlan(scene, robots, schedule, goals, str(document.get("instruction", "")), pddl, terminal,
                     serves)


def plan_script(schedule: Schedule, team: Team, scene: str) -> str:
    """A standalone Python script that runs the schedule in real AI2-THOR."""
    document = plan_document(schedule, team, scene)
    template = Template(
        resources.files("scaleplan.pipeline").joinpath("templates/ai2thor_script.py.tmpl").read_text()
    )
    # repr() of a str is always a plain string literal: the data cannot become code.
    return template.substitute(
        version=__version__,
        scene=re.sub(r"[^\w .-]", "_", scene),
        plan_json=repr(json.dumps(document, sort_keys=True)),
    )
