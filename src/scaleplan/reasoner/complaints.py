"""Statements of how things are, read as what the speaker wants changed.

"My phone's switched off and I'm waiting on a call", "the shower curtain's been pulled shut for days",
"my tea's gone stone cold", "the mug's been sat dirty in the sink all day": a person who tells a helper
how something is, when it is so, is pointing at it to have it changed. The frame builder marks such
clauses (a thing as the subject, no request, no modal: see ``Frame.described``); this pass reads them
against the scene:

* a state that already holds is turned round where it has an opposite (on/off, open/closed,
  cold/hot), and dropped otherwise;
* a place that already holds ("it's sitting on the table") says where the thing is, not where it
  should go: it is dropped;
* a word of dirt ("dirty", "filthy", "covered in toothpaste") asks for the thing to be cleaned;
* what does not hold yet is kept as said ("the lights are off by the time I'm back").

The opposites and the words of dirt are data (``reasoner/data/vocabulary.yaml``).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import replace

from scaleplan.reasoner.areas import home_for
from scaleplan.reasoner.goal_actions import actions_for_goals
from scaleplan.reasoner.lexicon import DIRT_WORDS, OPPOSITE_STATES
from scaleplan.reasoner.reading import ClauseReading
from scaleplan.task import GoalEntry, GoalState
from scaleplan.world import knowledge
from scaleplan.world.scene import Scene, SceneObject


def as_complaint(reading: ClauseReading, tokens: Sequence[str], scene: Scene, present: frozenset[str],
                 notes: list[str]) -> ClauseReading:
    """The clause's goals as a statement of how things are (see the module)."""
    goals: list[GoalEntry] = []
    for goal in reading.goals:
        if not holds_at_start(goal, scene):
            goals.append(goal)
            continue
        opposite = OPPOSITE_STATES.get(goal.state) if goal.state is not None and not goal.contains else None
        if opposite is not None:
            goals.append(GoalEntry(goal.name, (), opposite))
            notes.append(f"'{' '.join(tokens)}' says how the {goal.name} is now: read as {opposite.value} wanted")
        else:
            notes.append(f"'{' '.join(tokens)}' says how things are now ({goal}): no change asked")
    if any(t in DIRT_WORDS for t in tokens):
        named = [t for g in reading.goals for t in (g.name, *g.contains)]
        for type_name in dict.fromkeys(named):
            info = knowledge.object_type(type_name) if knowledge.canonical_type(type_name) else None
            if info is not None and info.dirtyable:
                goals = [g for g in goals if not (g.name == type_name and g.state is None)]
                goals.append(GoalEntry(type_name, (), GoalState.CLEANED))
                notes.append(f"the {type_name} is said to be dirty: read as cleaned wanted")
    if tuple(goals) == reading.goals:
        return reading
    return replace(reading, goals=tuple(goals), actions=actions_for_goals(goals, present))


def as_denial(reading: ClauseReading, tokens: Sequence[str], scene: Scene, present: frozenset[str],
              notes: list[str]) -> ClauseReading:
    """"The knife shouldn't be on the counter", "the lamp can't stay on": what is said not to be so, where it
    is so, is changed - a thing goes to where it usually belongs, a state is turned round; otherwise nothing
    is asked."""
    goals: list[GoalEntry] = []
    for goal in reading.goals:
        if not holds_at_start(goal, scene):
            notes.append(f"'{' '.join(tokens)}': {goal} does not hold, so nothing to change")
            continue
        if goal.contains:
            for item in goal.contains:
                home = home_for(item, goal.name, present)
                if home is not None:
                    goals.append(GoalEntry(home, (item,)))
                    notes.append(f"the {item} is said not to belong on the {goal.name}: read as {home}, where it "
                                 "usually goes")
        elif goal.state is not None and goal.state in OPPOSITE_STATES:
            goals.append(GoalEntry(goal.name, (), OPPOSITE_STATES[goal.state]))
            notes.append(f"the {goal.name} is said not to be {goal.state.value}: read as "
                         f"{OPPOSITE_STATES[goal.state].value} wanted")
    return replace(reading, goals=tuple(goals), actions=actions_for_goals(goals, present))


def holds_at_start(goal: GoalEntry, scene: Scene) -> bool:
    """Whether some object of the goal's type already meets it in the scene as it starts."""
    state = goal.state
    for obj in (o for o in scene.objects if o.object_type == goal.name):
        if goal.contains and not _holds_all(obj, goal.contains, scene):
            continue
        if state is None or _has_state(obj, state):
            return True
    return False


def _has_state(obj: SceneObject, state: GoalState) -> bool:
    checks = {
        GoalState.ON: obj.is_toggled, GoalState.OFF: not obj.is_toggled,
        GoalState.OPENED: obj.openable and obj.is_open, GoalState.CLOSED: obj.openable and not obj.is_open,
        GoalState.HOT: obj.temperature == "Hot", GoalState.COLD: obj.temperature == "Cold",
        GoalState.FILLED: obj.is_filled_with_liquid, GoalState.SLICED: obj.is_sliced,
        GoalState.BROKEN: obj.is_broken, GoalState.COOKED: obj.is_cooked,
    }
    return checks.get(state, False)


def _holds_all(receptacle: SceneObject, items: Sequence[str], scene: Scene) -> bool:
    inside = [o.object_type for o in scene.objects if _within(o, receptacle.object_id, scene)]
    return all(inside.count(t) >= items.count(t) for t in set(items))


def _within(obj: SceneObject, receptacle_id: str, scene: Scene) -> bool:
    parent, seen = obj.parent, 0
    while parent is not None and scene.has(parent) and seen < 32:
        if parent == receptacle_id:
            return True
        parent, seen = scene.get(parent).parent, seen + 1
    return False
