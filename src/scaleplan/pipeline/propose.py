"""Propose (paper §III-A): the instruction's goal entries and terminal actions, by the offline reasoner.

The model-driven version is :func:`scaleplan.pipeline.prompted.propose`; both return a
:class:`~scaleplan.pipeline.outcome.Proposal`.

>>> from scaleplan.world.library import load_scene
>>> p = propose_offline("Put the apple in the fridge and switch off the light", load_scene("kitchen"))
>>> [str(a) for a in p.terminal_actions]
['PutObject(Apple, Fridge)', 'SwitchOff(LightSwitch)']
"""

from __future__ import annotations

from collections.abc import Sequence

from scaleplan.pipeline.outcome import Proposal
from scaleplan.reasoner.goal_actions import actions_for_goals, present_types
from scaleplan.reasoner.interpret import interpret
from scaleplan.task import GoalEntry
from scaleplan.world.scene import Scene


def propose_offline(instruction: str, scene: Scene) -> Proposal:
    """Goal entries and terminal actions read from the instruction with no model."""
    reading = interpret(instruction, scene)
    actions = reading.terminal_actions
    clause_of = []
    for action in actions:
        clause_of.append(next((i for i, c in enumerate(reading.clauses) if action in c.actions), -1))
    after: list[tuple[int, ...]] = []
    for i, clause in enumerate(clause_of):
        before = reading.clauses[clause].after if clause >= 0 else ()
        after.append(tuple(j for j, c in enumerate(clause_of) if c in before and j != i))
    return Proposal(
        goals=reading.goals,
        terminal_actions=actions,
        ungrounded=reading.ungrounded,
        after=tuple(after),
        notes=reading.notes,
        questions=reading.questions,
        confidence=reading.confidence,
        beyond_the_simulator=reading.beyond_the_simulator,
    )


def propose_from_goals(goals: Sequence[GoalEntry], scene: Scene) -> Proposal:
    """The reference ``oracle-goals``: known goal entries, with the terminal actions that reach them."""
    present = present_types(sorted({o.object_type for o in scene.objects}))
    return Proposal(goals=tuple(goals), terminal_actions=actions_for_goals(goals, present),
                    notes=("goals given (oracle-goals), not read from the instruction",))
