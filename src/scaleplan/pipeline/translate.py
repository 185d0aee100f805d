"""Plan-to-code (paper §III-E): a validated schedule as a JSON plan and as a runnable AI2-THOR script.

The translation is deterministic and template-based. The script is a fixed template
(``templates/ai2thor_script.py.tmpl``) into which only data is placed: the schedule
as a JSON string literal. Skill names are checked against :data:`scaleplan.robots.SKILLS`
and robot names against the team, so nothing a model wrote can become code.

The script replays the executor's **primitive expansion**, not the skill list: :func:`expand`
runs the schedule once in ThorSim and records, per step, the primitives the executor sent
(CleanObject of a held object is PutObject into the basin and the faucet on and off; a
StoveBurner is switched through its knob). A piece made by slicing
(``<parentId>|<Type>Sliced_<k>``, an Egg's ``EggCracked_0``) is written as a reference the
script resolves at run time (the same rule as :mod:`scaleplan.sim.resolve`: a PickupObject
takes the lowest-numbered piece no pickup of the run used yet). A step the executor refused
before sending anything (a robot over its capacity, nothing to resolve) is written with the
reason; a joint partner's step names the robot that sent the joint action.

Real AI2-THOR has only its own scenes (``FloorPlanN``): for scaleplan's built-in scenes the
document says ``"ithor": false`` and the script refuses to start (unless told it runs against
a stand-in controller that knows the scene).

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
from scaleplan.pddl.ground import GroundAction
from scaleplan.robots import SKILLS, Robot, Team, make_team
from scaleplan.schedule import Schedule, Step
from scaleplan.sim.executor import SkillRecord, execute, execution_order
from scaleplan.sim.skills import Primitive
from scaleplan.task import GoalEntry, TerminalAction
from scaleplan.world.scene import Scene

PLAN_FORMAT = "scaleplan-plan/2"
"""Version 2 added what the plan is for (instruction, scene as asked, goals, terminal actions), its validation,
its PDDL actions and each step's primitives; version 1 files (scene, robots, steps only) are still read."""
READABLE_FORMATS = ("scaleplan-plan/1", PLAN_FORMAT)
ITHOR_SCENE = re.compile(r"^FloorPlan\d+(_physics)?$")
_PIECE = re.compile(r"^(?P<type>[A-Za-z]+)_(?P<k>\d+)$")

Expansion = Mapping[Step, SkillRecord]


def is_ithor_scene(name: str) -> bool:
    """Whether real AI2-THOR has this scene (``FloorPlan1`` .. ``FloorPlan430``, ``_physics`` variants)."""
    return bool(ITHOR_SCENE.match(name))


def expand(schedule: Schedule, scene: Scene, team: Team, *, force_action: bool = True) -> Expansion:
    """The executor's record of every step, from one deterministic ThorSim run of the schedule."""
    from scaleplan.sim.thorsim import ThorSim
    from scaleplan.sim.thorsim.simulator import MAX_AGENTS

    if len(team) > MAX_AGENTS:
        raise InputError(f"AI2-THOR runs at most {MAX_AGENTS} agents, the team has {len(team)} robots")
    result = execute(schedule, ThorSim(agent_count=max(1, len(team))), scene, team, force_action=force_action)
    return {record.step: record for record in result.records}


def _object_ref(object_id: str, initial: frozenset[str]) -> dict[str, Any]:
    """A concrete id, or a piece of a scene object (``Bread|..|BreadSliced_3``) to resolve at run time."""
    parent, _, tail = object_id.rpartition("|")
    match = _PIECE.match(tail)
    if object_id not in initial and parent in initial and match:
        return {"piece": {"of": parent, "type": match.group("type"), "recorded": object_id}}
    return {"objectId": object_id}


def _primitive_entry(call: Primitive, initial: frozenset[str]) -> dict[str, Any]:
    entry: dict[str, Any] = {"action": call.action}
    if call.object_id:
        entry.update(_object_ref(call.object_id, initial))
    if call.move_magnitude is not None:
        entry["moveMagnitude"] = call.move_magnitude
    return entry


def _expanded(record: SkillRecord, initial: frozenset[str]) -> dict[str, Any]:
    if record.lead:
        return {"joint_lead": record.lead}
    if not record.calls and not record.success:
        return {"refused": record.error}
    return {"primitives": [_primitive_entry(c, initial) for c in record.calls]}


def _call(step: Step, entry: Mapping[str, Any], held: dict[tuple[str, str], str]) -> str:
    """The step as people read it, a piece named as the piece it acts on ("PickupObject(TomatoSliced_0)"):
    the piece its primitives name, or for the object in hand, the piece the robot picked up."""
    pieces = {p["piece"]["of"]: p["piece"]["recorded"] for p in entry.get("primitives", ()) if "piece" in p}
    names = []
    for i, arg in enumerate(step.args):
        piece = pieces.get(arg) or (held.get((step.robot, arg)) if i == 0 else None)
        names.append((piece or arg).rpartition("|")[2] if piece else arg.split("|")[0])
        if piece and step.skill == "PickupObject":
            held[(step.robot, arg)] = piece
    return f"{step.skill}({', '.join(names)})"


def plan_document(schedule: Schedule, team: Team, scene: str, expansion: Expansion | None = None,
                  initial_ids: frozenset[str] = frozenset(), about: Mapping[str, Any] | None = None
                  ) -> dict[str, Any]:
    """The JSON plan: scene, robots, makespan, and time-indexed steps in execution order (with their
    primitives when ``expansion`` is given; ``initial_ids`` are the scene's objects, to tell pieces; then
    ``call`` says the step with a piece named as the piece, "PickupObject(TomatoSliced_0)", while ``args`` keep
    the whole object's id, which the executor resolves to a piece at run time), and the fields of ``about``
    (:func:`plan_context`: what the plan is for)."""
    names = {r.name for r in team}
    for step in schedule.steps:
        if step.skill not in SKILLS:
            raise InputError(f"cannot translate {step}: {step.skill} is not a skill ({', '.join(SKILLS)})")
        if step.robot not in names:
            raise InputError(f"cannot translate {step}: {step.robot} is not in the team ({', '.join(sorted(names))})")
    steps = []
    held: dict[tuple[str, str], str] = {}  # (robot, whole object's id) -> the piece it holds
    for s in execution_order(schedule, team):
        entry: dict[str, Any] = {"time": s.time, "robot": s.robot, "skill": s.skill, "args": list(s.args)}
        if expansion is not None and s in expansion:
            entry.update(_expanded(expansion[s], initial_ids))
            entry["call"] = _call(s, entry, held)
        steps.append(entry)
    return {
        "format": PLAN_FORMAT,
        "scene": scene,
        "ithor": is_ithor_scene(scene),
        "robots": [
            {"name": r.name, "skills": sorted(r.skills), "mass_capacity": r.mass_capacity} for r in team
        ],
        "makespan": schedule.makespan,
        "steps": steps,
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


def translate(schedule: Schedule, team: Team, scene: Scene, *, force_action: bool = True,
              about: Mapping[str, Any] | None = None) -> tuple[dict[str, Any], str]:
    """The JSON plan with each step's primitives (and ``about``), and the script that replays them."""
    plan_document(schedule, team, scene.name)  # checks skills and robots before anything runs
    expansion = expand(schedule, scene, team, force_action=force_action)
    initial = frozenset(o.object_id for o in scene.objects)
    document = plan_document(schedule, team, scene.name, expansion, initial, about)
    script = plan_script(plan_document(schedule, team, scene.name, expansion, initial))
    return document, script


def plan_script(document: Mapping[str, Any]) -> str:
    """A standalone Python script that replays a plan document's primitives in real AI2-THOR."""
    template = Template(
        resources.files("scaleplan.pipeline").joinpath("templates/ai2thor_script.py.tmpl").read_text()
    )
    name = re.sub(r"[^\w .-]", "_", str(document["scene"]))
    where = (f"AI2-THOR scene {name}" if document["ithor"] else
             f"scaleplan's built-in scene {name!r}, which real AI2-THOR does not have: this script cannot run "
             "on real AI2-THOR (plan on a FloorPlanN scene for that; --any-scene runs it against a stand-in "
             "controller that knows the scene)")
    # repr() of a str is always a plain string literal: the data cannot become code.
    return template.substitute(
        version=__version__,
        scene=where,
        plan_json=repr(json.dumps(document, sort_keys=True)),
    )
