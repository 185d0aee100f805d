"""A clause's request over its objects -> goal entries and terminal actions (see :mod:`.conventions`)."""

from __future__ import annotations

from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import replace
from typing import TypeVar

from scaleplan.reasoner import conventions as conv
from scaleplan.reasoner.categories import known_type
from scaleplan.reasoner.discourse import Discourse
from scaleplan.reasoner.lexicon import Intent
from scaleplan.reasoner.mentions import ObjectGroup
from scaleplan.task import GoalEntry, GoalState
from scaleplan.world import knowledge

T = TypeVar("T")


def unique(items: Iterable[T]) -> tuple[T, ...]:
    """Items in first-seen order, each once."""
    seen: list[T] = []
    for item in items:
        if item not in seen:
            seen.append(item)
    return tuple(seen)


def realize(intent: Intent | None, verb: str, groups: Sequence[ObjectGroup], destination: str | None,
             explicit_cold: bool, present: frozenset[str], context: Discourse, notes: list[str]) -> conv.Realized:
    if intent is None:
        return conv.Realized()
    if intent == Intent.TOAST:
        return conv.toast(present)
    if intent == Intent.COFFEE:
        return conv.make_coffee(present)
    if not groups and intent in (Intent.HEAT, Intent.COOK) and destination in conv.STOVE_VESSELS:
        return conv.boil_water(destination, present)  # "boil some water in the pot": what is heated is water
    if not groups:
        return conv.Realized(failed=(f"{verb or intent.value} (what?)",))
    parts: list[conv.Realized] = []
    if intent in (Intent.PUT, Intent.CHILL, Intent.TRASH):
        target = destination
        if intent == Intent.CHILL and target is None:
            target = "Fridge" if "Fridge" in present else None
        if intent == Intent.TRASH and target is None:
            target = "GarbageCan" if "GarbageCan" in present else None
        if target is None:
            where = {Intent.CHILL: "a Fridge", Intent.TRASH: "a GarbageCan"}.get(intent, "where to")
            return conv.Realized(failed=(f"{verb} {' '.join(g.phrase for g in groups)} ({where}?)",))
        groups = [fit_pieces(g, target, notes) for g in groups]
        for group in groups:  # "a plate of sliced lettuce": first onto the plate
            if group.holding:
                parts.append(conv.contain(group.items[0], tuple(t for t in group.holding if t != group.items[0]),
                                          None))
        plain = tuple(t for g in groups if g.num is None for t in g.items if t != target)
        parts.append(conv.contain(target, plain, None))
        for group in groups:
            if group.num is not None:
                parts.append(conv.contain(target, tuple(t for t in group.items if t != target), group.num))
        if explicit_cold and conv.has_flag(target, "cold_source"):
            parts += [conv.Realized((GoalEntry(t, (), GoalState.COLD),))
                      for g in groups for t in dict.fromkeys(g.items[: g.num])]
        return _join(parts)
    for group in groups:  # "microwave a plate of an egg and a tomato": the plate carries them
        if group.holding:
            parts.append(conv.contain(group.items[0], tuple(t for t in group.holding if t != group.items[0]), None))
    for group in groups:
        chosen = group.items if group.num is None else group.items[: group.num]
        if group.num is not None:
            notes.append(f"'{group.phrase}': any {group.num} will do; chose {', '.join(chosen)}")
        for name, times in Counter(chosen).items():
            parts.append(_one(intent, verb, name, times, destination, present))
    return _join(parts)


def fit_pieces(group: ObjectGroup, target: str, notes: list[str]) -> ObjectGroup:
    """Pieces instead of the whole where only pieces fit (bread into a Toaster -> BreadSliced)."""
    items = []
    for name in group.items:
        info = known_type(name)
        if (info is not None and info.sliced_type is not None and knowledge.canonical_type(target) is not None
                and not knowledge.can_place(name, target, force=True)
                and knowledge.can_place(info.sliced_type, target, force=True)):
            notes.append(f"a {target} takes only {info.sliced_type}, not a whole {name}")
            name = info.sliced_type
        items.append(name)
    return replace(group, items=tuple(items))


def _one(intent: Intent, verb: str, name: str, times: int, destination: str | None,
         present: frozenset[str]) -> conv.Realized:
    if intent in (Intent.SWITCH_ON, Intent.SWITCH_OFF):
        return conv.simple_state(intent, conv.switch_target(name, present))
    if intent in (Intent.SLICE, Intent.WASH, Intent.OPEN, Intent.CLOSE, Intent.BREAK, Intent.PICK):
        return conv.simple_state(intent, name, times)
    if intent == Intent.HEAT:
        return conv.heat(name, present, destination)
    if intent == Intent.COOK:
        return conv.cook(name, present, verb, destination)
    if intent == Intent.FILL:
        return conv.fill(name, present)
    if intent == Intent.EMPTY:
        return conv.empty(conv.placement_target(name, present))
    if intent in (Intent.DROP, Intent.THROW, Intent.PUSH, Intent.PULL):
        return conv.no_goal(intent, name)
    if intent == Intent.MAKE:
        return conv.Realized(failed=(f"make {name} (into what state?)",))
    return conv.Realized(failed=(f"{verb} {name}",))


def _join(parts: Sequence[conv.Realized]) -> conv.Realized:
    return conv.Realized(
        unique(g for p in parts for g in p.goals),
        tuple(a for p in parts for a in p.actions),
        tuple(n for p in parts for n in p.notes),
        tuple(f for p in parts for f in p.failed),
    )
