"""The Python API: plan an instruction for a robot team, run it, keep the files.

>>> import scaleplan
>>> outcome = scaleplan.plan("Put the apple in the fridge", execute=True)
>>> outcome.ok, outcome.score.complete
(True, True)
>>> [str(g) for g in outcome.proposal.goals]
['Fridge contains Apple']
>>> print(outcome.schedule.steps[0])
t=0 robot1: GoToObject(Apple|+01.30|+01.00|-01.60)
>>> print(outcome.schedule.steps[3])  # meanwhile another robot opens the fridge
t=1 robot2: OpenObject(Fridge|-01.60|+00.00|-01.55)

Scenes and teams are values too:

>>> kitchen = scaleplan.load_scene("kitchen")
>>> team = (scaleplan.Robot("arm", frozenset({"GoToObject", "SwitchOff"})),)
>>> outcome = scaleplan.plan("Switch off the light", scene=kitchen, robots=team)
>>> [(s.robot, s.skill) for s in outcome.schedule.steps]
[('arm', 'GoToObject'), ('arm', 'SwitchOff')]

A failure is a value, not an exception: ``outcome.failure`` names the stage and the reason. Bad input (an
unknown scene, a robot with an unknown skill) raises :class:`scaleplan.InputError`, and an unusable model
backend :class:`scaleplan.ModelError`; both are :class:`scaleplan.ScaleplanError`.
"""

from __future__ import annotations

from scaleplan.pipeline.outcome import Mode, PlanOutcome
from scaleplan.pipeline.request import PlanRequest
from scaleplan.pipeline.run import plan_instruction
from scaleplan.robots import Team
from scaleplan.world.scene import Scene


def plan(
    instruction: str,
    *,
    scene: str | Scene = "kitchen",
    robots: str | Team | None = None,
    execute: bool = False,
    llm: str = "offline",
    base_url: str | None = None,
    mode: str | Mode = Mode.VERIFIED,
    planner: str = "builtin",
    sim: str = "thorsim",
    llm_timeout: float = 60.0,
    tidy: bool | None = None,
) -> PlanOutcome:
    """Plan ``instruction`` (and with ``execute=True`` run it in the simulator and score it).

    The arguments are those of ``scaleplan plan``: ``scene`` a built-in name (kitchen, living_room,
    bedroom, bathroom), ``FloorPlanN`` (with the reference data), a scene file or a :class:`Scene`;
    ``robots`` SMART-LLM ids ("1,2,3"), a robots file, a tuple of :class:`Robot`, or None for the
    built-in team; ``llm`` "offline" (no model), "openai:MODEL" or "scripted:FILE"; ``mode``
    "verified" (validate and repair) or "scale-plan" (the paper's method as published); ``tidy`` switches
    the tidy-up (devices off, receptacles closed, knives put back; None: on in verified mode only).
    ``outcome.write(directory)`` writes plan.json, plan.py, report.html and the rest.
    """
    request = PlanRequest(instruction=instruction, scene=scene, robots=robots, llm=llm, base_url=base_url,
                          mode=Mode(mode), planner=planner, execute=execute, sim=sim, llm_timeout=llm_timeout,
                          tidy=tidy)
    outcome, _ = plan_instruction(request)
    return outcome
