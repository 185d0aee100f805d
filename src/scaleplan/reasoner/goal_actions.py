"""Goal entries -> the terminal actions that reach them (by the same conventions as the reader).

Used where goals come without a request to read: the ground-truth goals of the ``oracle-goals``
benchmark method, and the goals that household knowledge infers from a wish.

>>> present = frozenset({"Apple", "Fridge", "LightSwitch", "Potato", "Microwave"})
>>> [str(a) for a in actions_for_goals((GoalEntry("Fridge", ("Apple",)), GoalEntry("LightSwitch", (), GoalState.OFF),
...                                     GoalEntry("Potato", (), GoalState.HOT)), present)]
['PutObject(Apple, Fridge)', 'SwitchOff(LightSwitch)', 'PutObject(Potato, Microwave)', 'SwitchOn(Microwave)']
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence

from scaleplan.reasoner import conventions as conv
from scaleplan.task import GoalEntry, GoalState, TerminalAction
from scaleplan.world import knowledge

_STATE_SKILL: dict[GoalState, str] = {
    GoalState.ON: "SwitchOn", GoalState.OFF: "SwitchOff", GoalState.OPENED: "OpenObject",
    GoalState.CLOSED: "CloseObject", GoalState.SLICED: "SliceObject", GoalState.CLEANED: "CleanObject",
    GoalState.BROKEN: "BreakObject", GoalState.PICKED: "PickupObject",
}


def _actions_for(goal: GoalEntry, present: frozenset[str]) -> tuple[TerminalAction, ...]:
    actions: list[TerminalAction] = []
    if goal.contains:
        place = conv.placement_target(goal.name, present)
        chosen = goal.contains if goal.num_contains is None else goal.contains[: goal.num_contains]
        actions += [TerminalAction("PutObject", (item, place)) for item in chosen]
    state = goal.state
    if state is None or state == GoalState.EMPTY:
        return tuple(actions)
    if state in (GoalState.ON, GoalState.OFF):
        actions.append(TerminalAction(_STATE_SKILL[state], (conv.switch_target(goal.name, present),)))
    elif state in _STATE_SKILL:
        actions.append(TerminalAction(_STATE_SKILL[state], (goal.name,)))
    elif state == GoalState.COLD:
        actions.append(TerminalAction("PutObject", (goal.name, "Fridge")))
    elif state == GoalState.HOT:
        actions += conv.heat(goal.name, present, None).actions
    elif state == GoalState.COOKED:
        cooked = conv.cook(goal.name, present, "cook", None)
        actions += cooked.actions
    elif state == GoalState.FILLED:
        actions += conv.fill(goal.name, present).actions
    return tuple(actions)


def actions_for_goals(goals: Iterable[GoalEntry], present: frozenset[str]) -> tuple[TerminalAction, ...]:
    """Terminal actions for goal entries, in order, without repeats of a switch, open or close."""
    out: list[TerminalAction] = []
    for goal in goals:
        for action in _actions_for(goal, present):
            if action.skill in ("SwitchOn", "SwitchOff", "OpenObject", "CloseObject") and action in out:
                continue
            out.append(action)
    return tuple(out)


def present_types(types: Sequence[str]) -> frozenset[str]:
    """The scene's types with the pieces their objects can be cut into."""
    pieces = {knowledge.object_type(t).sliced_type for t in types if knowledge.canonical_type(t) is not None}
    return frozenset(types) | frozenset(p for p in pieces if p)

