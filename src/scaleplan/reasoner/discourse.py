"""What earlier clauses said: pronouns, pieces of sliced things, and which clause must follow which."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace

from scaleplan.reasoner import conventions as conv
from scaleplan.reasoner.categories import known_type
from scaleplan.reasoner.clauses import Link, RawClause
from scaleplan.reasoner.lexicon import Intent
from scaleplan.reasoner.mentions import ObjectGroup
from scaleplan.reasoner.reading import ClauseReading
from scaleplan.task import GoalEntry, GoalState
from scaleplan.world.scene import Scene

_PLACING = frozenset({Intent.PUT, Intent.CHILL, Intent.HEAT, Intent.TRASH, Intent.COOK, Intent.TOAST, Intent.PICK,
                      Intent.THROW, Intent.DROP, Intent.FILL})


_PRONOUN_FLAG: dict[Intent, str] = {
    Intent.SWITCH_ON: "toggleable", Intent.SWITCH_OFF: "toggleable", Intent.OPEN: "openable",
    Intent.CLOSE: "openable", Intent.SLICE: "sliceable", Intent.BREAK: "breakable", Intent.EMPTY: "receptacle",
    Intent.FILL: "can_fill_with_liquid",
}


@dataclass
class Discourse:
    """What earlier clauses mentioned, for pronouns; and what was sliced, for pieces."""

    last_objects: list[str] = field(default_factory=list)
    history: list[str] = field(default_factory=list)
    sliced: set[str] = field(default_factory=set)
    last_clause: int | None = None
    refers: dict[str, int] = field(default_factory=dict)  # type -> clause that last touched it
    parents: dict[str, str] = field(default_factory=dict)  # type -> the type its first instance stands on
    placed_in: dict[str, int] = field(default_factory=dict)  # destination type -> clause that last used it
    put_at: dict[str, str] = field(default_factory=dict)  # thing -> where this instruction puts it
    last_intent: Intent | None = None
    last_verb: str | None = None
    last_destination: str | None = None
    cleared: dict[int, tuple[str, str | None]] = field(default_factory=dict)  # clause -> (surface, where to)
    moved: set[str] = field(default_factory=set)  # surfaces whose things were given a place
    homeless: list[str] = field(default_factory=list)
    last_counts: dict[str, int] = field(default_factory=dict)  # how many of each last object
    pending_objects: list[str] = field(default_factory=list)  # what a cleared surface held, for "it all"
    scene: Scene | None = None  # things on a cleared surface with nowhere to go


def reverse_links(raw: Sequence[RawClause], readings: list[ClauseReading]) -> list[ClauseReading]:
    """"put it away after washing it": the clause after "after" runs first."""
    for i, clause in enumerate(raw):
        if clause.link == Link.BEFORE_PREVIOUS and i > 0:
            readings[i] = replace(readings[i], after=tuple(a for a in readings[i].after if a != i - 1))
            readings[i - 1] = replace(readings[i - 1], after=tuple(sorted({*readings[i - 1].after, i})))
    return readings


def drop_passing_picks(readings: list[ClauseReading], notes: list[str]) -> list[ClauseReading]:
    """"pick up the mug and put it in the sink": holding the mug is a step, not where it must end.

    The same for any later action on the object ("get the egg and crack it").
    """
    for i, reading in enumerate(readings):
        if reading.intent != Intent.PICK.value:
            continue
        later = {a.args[0] for r in readings[i + 1 :] for a in r.actions if a.args}
        kept_goals = tuple(g for g in reading.goals if not (g.state == GoalState.PICKED and g.name in later))
        if len(kept_goals) != len(reading.goals):
            kept_actions = tuple(a for a in reading.actions if not (a.skill == "PickupObject" and a.args[0] in later))
            readings[i] = replace(reading, goals=kept_goals, actions=kept_actions)
            notes.append(f"clause {i + 1} picks up what a later clause acts on: no PICKED goal")
    return readings


def resolve_pronoun(intent: Intent | None, context: Discourse, present: frozenset[str], said: bool,
                     notes: list[str]) -> list[ObjectGroup]:
    if not said:
        return []
    flag = _PRONOUN_FLAG.get(intent) if intent is not None else None
    if flag is None and intent in _PLACING:
        flag = "pickupable"
    candidates = [t for t in context.last_objects if conv.has_flag(t, flag or "")]
    if intent in (Intent.OPEN, Intent.CLOSE) and context.last_destination is not None and \
            conv.has_flag(context.last_destination, "openable"):
        candidates = [context.last_destination]  # "... into the box and close it": the box
    if not candidates:
        candidates = next(([t] for t in reversed(context.history) if conv.has_flag(t, flag or "")), [])
    if not candidates:
        notes.append("a pronoun ('it', 'them') with nothing earlier to refer to")
        return []
    groups = []
    for name in dict.fromkeys(candidates):
        if intent in _PLACING and name in context.sliced:
            info = known_type(name)
            if info is not None and info.sliced_type is not None:
                notes.append(f"'it' after slicing {name} means its pieces ({info.sliced_type})")
                name = info.sliced_type
        times = context.last_counts.get(name, 1) if intent in _PLACING else 1  # "both CDs ... drop them in"
        groups.append(ObjectGroup("it", (name,) * max(times, 1)))
    return groups


def clause_after(clause: RawClause, position: int, groups: Sequence[ObjectGroup], destination: str | None,
           context: Discourse) -> tuple[int, ...]:
    """Earlier clauses this one must follow: by an order word, or because it uses what they touched."""
    before: set[int] = set()
    previous = context.last_clause
    if previous is not None and clause.link == Link.SEQUENTIAL:
        before.add(previous)
    if clause.link != Link.PARALLEL:
        acted_on = {t for g in groups for t in (*g.items, *g.holding)}
        for name in acted_on | ({destination} if destination else set()):
            info = known_type(name)
            for key in {name, info.base_type if info is not None and info.base_type else name}:
                if key in context.refers:  # acts on, or puts into, what an earlier clause acted on
                    before.add(context.refers[key])
                if name in acted_on and key in context.placed_in:  # "... in the machine and turn it on"
                    before.add(context.placed_in[key])
    before.discard(position)
    return tuple(sorted(before))


def remember(context: Discourse, groups: Sequence[ObjectGroup], destination: str | None, intent: Intent | None,
              position: int) -> None:
    names = [t for g in groups for t in dict.fromkeys(g.items)]
    if names:
        context.last_objects = names
        context.last_counts = {t: sum(g.items.count(t) for g in groups) for t in names}
    context.history += names + ([destination] if destination else [])
    if intent == Intent.SLICE:
        context.sliced |= set(names)
    if destination:  # a shared destination alone does not order two clauses
        context.placed_in[destination] = position
        if intent == Intent.PUT:
            context.put_at.update((name, destination) for name in names)
    for name in names:
        info = known_type(name)
        context.refers[info.base_type if info is not None and info.base_type else name] = position
        context.refers[name] = position
    context.last_clause = position


def drop_superseded_placements(readings: list[ClauseReading], notes: list[str]) -> list[ClauseReading]:
    """"put the knife in the sink, wash it and put it in the drawer": only the last place of an object is a goal."""
    for i, reading in enumerate(readings):
        moved_later = {a.args[0]: a.args[1] for r in readings[i + 1 :] for a in r.actions
                       if a.skill == "PutObject" and len(a.args) == 2}
        goals = []
        changed = False
        for entry in reading.goals:
            keep = tuple(t for t in entry.contains if moved_later.get(t, entry.name) == entry.name)
            if len(keep) == len(entry.contains):
                goals.append(entry)
                continue
            changed = True
            if keep:
                num = entry.num_contains if entry.num_contains is not None and entry.num_contains < len(keep) else None
                goals.append(GoalEntry(entry.name, keep, entry.state, num))
            elif entry.state is not None:
                goals.append(GoalEntry(entry.name, (), entry.state))
        if changed:
            means = reading.intent not in (Intent.PUT.value, Intent.CHILL.value, Intent.TRASH.value)
            actions = reading.actions if means else tuple(a for a in reading.actions if not (  # heating needs it
                a.skill == "PutObject" and len(a.args) == 2 and moved_later.get(a.args[0], a.args[1]) != a.args[1]))
            readings[i] = replace(reading, goals=tuple(goals), actions=actions)
            notes.append(f"clause {i + 1} puts down what a later clause moves elsewhere: only the last place is a goal")
    return readings
