"""The household domain's Python side: problems from scenes, terminal actions, goals, steps, words.

The domain itself is ``household.pddl`` next to this module (``load_domain("household")``);
docs/household-domain.md explains it. This module gathers the public API:

>>> from scaleplan.robots import DEFAULT_TEAM
>>> from scaleplan.task import TerminalAction
>>> from scaleplan.world.scene import Scene, SceneObject
>>> scene = Scene("demo", "kitchen", (SceneObject("Fridge|1", "Fridge", openable=True),
...                                   SceneObject("CounterTop|1", "CounterTop"),
...                                   SceneObject("Apple|1", "Apple", parent="CounterTop|1", mass=0.2)))
>>> hp = problem_from_scene(scene, DEFAULT_TEAM)
>>> put = ground_terminal_action(hp, scene, TerminalAction.parse("PutObject(Apple, Fridge)"))
>>> str(put), [str(g) for g in goal_for(hp, [put])]
('(putobject ?r apple_1 fridge_1 kind-apple kind-fridge)', ['(in apple_1 fridge_1)'])
>>> to_step(hp, GroundAction("putobject", ("robot2", "apple_1", "fridge_1", "kind-apple", "kind-fridge")), 3)
Step(time=3, robot='robot2', skill='PutObject', args=('Apple|1', 'Fridge|1'))
"""

from __future__ import annotations

from scaleplan.domains.household_problem import (
    VIRTUAL_FLOOR,
    VIRTUAL_FLOOR_ID,
    HouseholdProblem,
    mass_class_of,
    mass_thresholds,
    problem_from_scene,
    scoped_to_task,
    shared_objects,
    with_goal,
)
from scaleplan.domains.household_steps import (
    ACTIONS,
    ROBOT_VARIABLE,
    SKILL_OF,
    automatic_actions,
    goal_for,
    ground_terminal_action,
    is_unbound,
    render,
    resolve_object,
    to_ground_action,
    to_step,
    to_steps,
)
from scaleplan.domains.household_words import describe, describe_unmet, goal_from_entries, unmet_message
from scaleplan.pddl.ground import GroundAction

__all__ = [
    "ACTIONS",
    "ROBOT_VARIABLE",
    "SKILL_OF",
    "VIRTUAL_FLOOR",
    "VIRTUAL_FLOOR_ID",
    "GroundAction",
    "HouseholdProblem",
    "automatic_actions",
    "describe",
    "describe_unmet",
    "goal_for",
    "goal_from_entries",
    "ground_terminal_action",
    "is_unbound",
    "mass_class_of",
    "mass_thresholds",
    "problem_from_scene",
    "render",
    "resolve_object",
    "scoped_to_task",
    "shared_objects",
    "to_ground_action",
    "to_step",
    "to_steps",
    "unmet_message",
    "with_goal",
]
