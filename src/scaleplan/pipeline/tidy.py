"""Tidy up (issue 11): after the task's own goals, leave nothing running, open, or in a robot's hand.

A person who fills a mug turns the tap off again, closes the fridge after putting the apple in, and puts the
knife back on the counter. The task's goals do not say so, so a planner that only reaches them leaves the tap
running. This stage looks at the state the validated plan reaches and finds three kinds of loose end:

========================  ==========================================  ==========================
loose end                 found when                                  clean-up goal
========================  ==========================================  ==========================
a device left running     on at the end, off at the start             ``(not (toggled d))``
a receptacle left open    open at the end, closed at the start        ``(not (opened r))``
an instrument in a hand   a slicer held at the end, not at the start  ``(in knife place)``
========================  ==========================================  ==========================

unless the task wants it so: a goal literal of the problem (``(toggled faucet_1)``, ``(held knife_1)``) or a
goal entry asking for that type ON or OPENED ("leave the fridge open" reads as *Fridge is OPENED*) keeps it
as it is. The instrument goes back where it came from when that is an open surface, else on a counter.

Each loose end is planned for by one robot (the planner, on a problem cut down to that robot and the objects
the clean-up names, from the state the plan reaches) and placed as early as it can go: after the last action
that names the object (so nothing still needs the device on or the door open), when the robot is free, and at
no time index where another robot acts on the same objects. The robot that can start soonest does it; an
instrument is put down by the robot holding it. The merged plan is validated after each clean-up; one that
breaks the plan or its goals is tried at the very end, and left out (and said so) if it still does. Tidying
therefore never undoes a goal: the validator checks the task's goal after every clean-up.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from types import MappingProxyType

from scaleplan.domains import household
from scaleplan.domains.household import HouseholdProblem
from scaleplan.graph.filtering import FilteredProblem
from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Atom, Domain, Literal, Problem
from scaleplan.pddl.write import domain_to_pddl, problem_to_pddl
from scaleplan.pipeline.integrate import robot_objects
from scaleplan.pipeline.navigation import NAVIGATION_ACTION, last_places, place_navigation
from scaleplan.pipeline.outcome import TidyUp, TimedAction
from scaleplan.pipeline.repair import validate
from scaleplan.planners.registry import PLANNERS
from scaleplan.task import GoalEntry, GoalState
from scaleplan.validator import ValidationResult
from scaleplan.world.knowledge import base_type

TIDY_SUBTASK = "tidy"
#: Where an instrument goes when the place it came from is not an open surface, in order of preference.
SURFACES = ("CounterTop", "DiningTable", "SideTable", "Desk", "Shelf")


@dataclass(frozen=True)
class LooseEnd:
    """One thing the plan leaves as a person would not: what it is, the goal that tidies it, in words."""

    target: str
    goal: tuple[Literal, ...]
    words: str
    holder: str | None = None
    """The robot that must do it (it holds the instrument), or None: any robot with the skills."""


def _wanted_types(entries: Sequence[GoalEntry], state: GoalState) -> frozenset[str]:
    return frozenset(base_type(e.name).lower() for e in entries if e.state is state)


def loose_ends(hp: HouseholdProblem, final: frozenset[Atom], entries: Sequence[GoalEntry] = ()) -> tuple[LooseEnd, ...]:
    """What the plan leaves running, open or in a hand that the task does not want so (module docstring).

    >>> from scaleplan.robots import DEFAULT_TEAM
    >>> from scaleplan.world.scene import Scene, SceneObject
    >>> scene = Scene("demo", "kitchen", (SceneObject("Fridge|1", "Fridge", openable=True),
    ...                                   SceneObject("Faucet|1", "Faucet")))
    >>> hp = household.problem_from_scene(scene, DEFAULT_TEAM)
    >>> final = hp.problem.init | {Atom("opened", ("fridge_1",)), Atom("toggled", ("faucet_1",))}
    >>> [end.words for end in loose_ends(hp, final)]
    ['switch the Faucet off', 'close the Fridge']
    >>> [end.words for end in loose_ends(hp, final, [GoalEntry("Fridge", (), GoalState.OPENED)])]
    ['switch the Faucet off']
    """
    start = hp.problem.init
    wanted = {lit.atom for lit in hp.problem.goal if lit.positive}
    on_types = _wanted_types(entries, GoalState.ON)
    open_types = _wanted_types(entries, GoalState.OPENED)
    held_types = _wanted_types(entries, GoalState.PICKED)

    def kept(atom: Atom, types: frozenset[str]) -> bool:
        return atom in wanted or base_type(hp.type_of(atom.args[-1])).lower() in types

    found: list[LooseEnd] = []
    for atom in sorted(final - start):
        name = atom.args[-1]
        if atom.predicate == "toggled" and not kept(atom, on_types):
            found.append(LooseEnd(name, (Literal(atom, positive=False),), f"switch the {hp.name_of(name)} off"))
        elif atom.predicate == "opened" and not kept(atom, open_types):
            found.append(LooseEnd(name, (Literal(atom, positive=False),), f"close the {hp.name_of(name)}"))
        elif atom.predicate == "holding" and Atom("slicer", (name,)) in start and not kept(
                Atom("held", (name,)), held_types):
            found += _instrument(hp, final, name, atom.args[0])
        elif (atom.predicate == "in" and Atom("slicer", (atom.args[0],)) in start and atom not in wanted
              and not _surface(final, atom.args[0], name)):
            found += _instrument(hp, final, atom.args[0], None)
    # the knife is put away before anything is closed (it may lie in what is closed), a device is switched off
    # before its door is closed (a Microwave)
    order = {"in": 0, "toggled": 1, "opened": 2}
    return tuple(sorted(found, key=lambda e: (order[e.goal[0].atom.predicate], e.target)))


def _kind(state: frozenset[Atom], item: str) -> str:
    return next((a.args[1] for a in state if a.predicate == "kind" and a.args[0] == item), "")


def _surface(state: frozenset[Atom], item: str, place: str) -> bool:
    """Whether ``place`` is an open fixed surface ``item`` fits on (a counter, a table, a sink: not a plate, a
    drawer, a toaster or the floor)."""
    return (all(Atom(p, (place,)) in state for p in ("receptacle", "destination"))
            and not any(Atom(p, (place,)) in state for p in ("openable", "pickupable", "single-slot", "floor"))
            and Atom("fits", (_kind(state, item), _kind(state, place))) in state)


def _instrument(hp: HouseholdProblem, state: frozenset[Atom], item: str, holder: str | None) -> list[LooseEnd]:
    """The instrument back where it came from, when that is a surface, else on the first counter or table."""
    origin = [a.args[1] for a in hp.problem.init if a.predicate == "in" and a.args[0] == item]
    by_type = [n for t in SURFACES for n in sorted(hp.types) if hp.types[n] == t]
    place = next((p for p in origin + by_type if _surface(state, item, p)), None)
    if place is None:
        return []
    return [LooseEnd(item, (Literal(Atom("in", (item, place))),),
                     f"put the {hp.name_of(item)} back on the {hp.name_of(place)}", holder=holder)]


@dataclass(frozen=True)
class Tidied:
    """The tidied plan, its validation, what was tidied or left (in words), and the filtered PDDL files widened
    to the actions and objects the clean-up used (so ``scaleplan validate`` accepts the saved plan)."""

    timed: tuple[TimedAction, ...]
    validation: ValidationResult
    report: TidyUp
    artefacts: Mapping[str, str]


def tidy_stage(domain: Domain, filtered: FilteredProblem, hp: HouseholdProblem, timed: Sequence[TimedAction],
               validation: ValidationResult, entries: Sequence[GoalEntry] = (), *, planner: str = "builtin",
               timeout: float = 30.0) -> Tidied:
    """The pipeline's tidy-up stage: :func:`tidy_up`, revalidated, with the PDDL artefacts that cover it."""
    tidied, report = tidy_up(domain, hp, timed, entries, planner=planner, timeout=timeout)
    if not report.done:
        return Tidied(tuple(timed), validation, report, MappingProxyType({}))
    covering = _covering(domain, filtered, hp, tidied)
    files = {"domain.pddl": domain_to_pddl(covering.domain), "problem.pddl": problem_to_pddl(covering.problem)}
    return Tidied(tidied, validate(domain, hp, tidied), report, MappingProxyType(files))


def _covering(domain: Domain, filtered: FilteredProblem, hp: HouseholdProblem,
              timed: Sequence[TimedAction]) -> FilteredProblem:
    """``filtered`` with the schemas and objects ``timed`` uses that it lacks (the clean-up's CloseObject, a
    counter)."""
    used = {t.action.name for t in timed}
    kept = {a.name for a in filtered.domain.actions}
    names = {o.name for o in filtered.problem.objects} | {a for t in timed for a in t.action.args}
    actions = filtered.domain.actions + tuple(a for a in domain.actions if a.name in used and a.name not in kept)
    objects = tuple(o for o in hp.problem.objects if o.name in names)
    init = filtered.problem.init | {a for a in hp.problem.init if all(x in names for x in a.args)}
    widened = replace(filtered.domain, types=domain.types, predicates=domain.predicates, actions=actions)
    return replace(filtered, domain=widened,
                   problem=replace(filtered.problem, objects=objects, init=frozenset(init)))


def tidy_up(domain: Domain, hp: HouseholdProblem, timed: Sequence[TimedAction], entries: Sequence[GoalEntry] = (),
            *, planner: str = "builtin", timeout: float = 30.0) -> tuple[tuple[TimedAction, ...], TidyUp]:
    """``timed`` with its loose ends tidied (module docstring), and what was tidied or left, in words.

    ``domain`` is the full household domain (the clean-up may need CloseObject where the task did not);
    ``entries`` are the task's goal entries, whose ON / OPENED / PICKED states are kept.
    """
    # time indices without actions (left by repairs) would become real steps once a clean-up fills them
    index = {t: i for i, t in enumerate(sorted({a.time for a in timed}))}
    current = tuple(TimedAction(index[a.time], a.action, a.subtask) for a in timed)
    verdict = validate(domain, hp, current)
    if not verdict.valid:
        return current, TidyUp((), (f"not tidied: the plan is not valid ({verdict.message})",))
    done: list[str] = []
    left: list[str] = []
    tried: set[LooseEnd] = set()
    state = verdict.state
    # one loose end at a time, looked for again after each: putting a knife away may open a drawer
    while (end := next((e for e in loose_ends(hp, state, entries) if e not in tried), None)) is not None:
        tried.add(end)
        placed = _place(domain, hp, current, end, planner, timeout)
        if isinstance(placed, str):
            left.append(f"{end.words}: {placed}")
            continue
        current, state = placed
        done.append(end.words)
    return current, TidyUp(tuple(done), tuple(left))


def _place(domain: Domain, hp: HouseholdProblem, timed: tuple[TimedAction, ...], end: LooseEnd, planner: str,
           timeout: float) -> tuple[tuple[TimedAction, ...], frozenset[Atom]] | str:
    """The plan with one loose end tidied and the state it reaches, or why it could not be.

    The clean-up is planned from the state at the time it can start (the plan's steps before then).
    """
    team = sorted(robot_objects(hp))
    shared = household.shared_objects(hp) | set(team)
    last_use = max((t.time for t in timed if end.target in t.action.args), default=-1)
    free = {r: 1 + max((t.time for t in timed if r in t.action.args), default=-1) for r in team}
    toucher = max(((t.time, r) for t in timed for r in team if r in t.action.args and end.target in t.action.args),
                  default=(0, ""))[1]
    candidates = [end.holder] if end.holder else sorted(team, key=lambda r: (max(free[r], last_use + 1),
                                                                            r != toucher, r))
    places = last_places([t.action for t in sorted(timed, key=lambda t: t.time)])
    reason = "no robot can do it"
    if end.holder and Atom("can-putobject", (end.holder,)) not in hp.problem.init:
        reason = f"{hp.name_of(end.holder)} holds it and cannot PutObject"
    for robot in candidates:  # first while a robot waits anyway (not on the plan's critical path)
        if last_use + 1 < free[robot]:
            found = _in_a_gap(domain, hp, timed, end, robot, last_use + 1, free[robot], shared, planner, timeout)
            if found is not None:
                return found
    for robot in candidates:
        earliest = max(free[robot], last_use + 1)
        before = validate(domain, hp, tuple(t for t in timed if t.time < earliest))
        plan = _solve(domain, hp, before.state, robot, end, planner, timeout)
        if plan is None:
            continue
        plan, _ = place_navigation(domain, plan, {robot: places.get(robot)})
        end_of_plan = 1 + max((t.time for t in timed), default=-1)
        # the first start at which it fits (before the plate the knife lies on is carried off), else the end
        for start in [*range(earliest, max(earliest, end_of_plan)), max(earliest, end_of_plan)]:
            times = _clear_times(timed, plan, start, shared)
            merged = tuple(sorted(timed + tuple(TimedAction(t, a, TIDY_SUBTASK) for t, a in zip(times, plan,
                                                                                                    strict=True)),
                                  key=lambda t: (t.time, t.action)))
            verdict = validate(domain, hp, merged)
            if verdict.valid:
                return merged, verdict.state
            if start == earliest or start >= end_of_plan:
                reason = f"it would break the plan ({verdict.message})"
    return reason


def _in_a_gap(domain: Domain, hp: HouseholdProblem, timed: tuple[TimedAction, ...], end: LooseEnd, robot: str,
              earliest: int, free: int, shared: frozenset[str] | set[str], planner: str,
              timeout: float) -> tuple[tuple[TimedAction, ...], frozenset[Atom]] | None:
    """The plan with the clean-up done by ``robot`` between ``earliest`` and the robot's next actions, where it
    would wait otherwise (closing the fridge while the faucet runs), going back to where it was when its next
    action needs it there; None when no such gap takes it."""
    ordered = sorted(timed, key=lambda t: t.time)
    mine = [t for t in ordered if robot in t.action.args]
    for start in range(earliest, free):
        later = [t for t in mine if t.time >= start]
        if not later:
            return None
        before = [t for t in ordered if t.time < start]
        here = last_places([t.action for t in before]).get(robot)
        plan = _solve(domain, hp, validate(domain, hp, tuple(before)).state, robot, end, planner, timeout)
        if plan is None:
            return None
        plan, there = place_navigation(domain, plan, {robot: here})
        if here is not None and there.get(robot) != here and later[0].action.name != NAVIGATION_ACTION:
            plan = (*plan, GroundAction(NAVIGATION_ACTION, (robot, here)))  # back to what it does next
        busy = {t.time for t in mine}
        times = _clear_times(timed, plan, start, shared, busy)
        if max(times) >= later[0].time:
            continue
        merged = tuple(sorted(timed + tuple(TimedAction(t, a, TIDY_SUBTASK) for t, a in zip(times, plan, strict=True)),
                              key=lambda t: (t.time, t.action)))
        verdict = validate(domain, hp, merged)
        if verdict.valid:
            return merged, verdict.state
    return None


def _clear_times(timed: Sequence[TimedAction], plan: Sequence[GroundAction], start: int,
                 shared: frozenset[str] | set[str], busy: frozenset[int] | set[int] = frozenset()) -> list[int]:
    """A time for each step of ``plan``, one after the other from ``start``, each the first at which it shares no
    object with another robot's action (GoToObject shares: going to an object neither holds nor moves it) and
    that is not in ``busy`` (the robot's own other steps)."""
    used: dict[int, set[str]] = {}
    for t in timed:
        if t.action.name != NAVIGATION_ACTION:
            used.setdefault(t.time, set()).update(a for a in t.action.args if a not in shared)
    times: list[int] = []
    when = start
    for action in plan:
        while when in busy or (action.name != NAVIGATION_ACTION
                               and used.get(when, set()) & (set(action.args) - shared)):
            when += 1
        times.append(when)
        when += 1
    return times


def _solve(domain: Domain, hp: HouseholdProblem, state: frozenset[Atom], robot: str, end: LooseEnd,
           planner: str, timeout: float) -> tuple[GroundAction, ...] | None:
    """A plan for the loose end by ``robot`` alone, on the problem cut down to what the clean-up names."""
    named = {robot} | {a for lit in end.goal for a in lit.atom.args}
    named |= {a.args[1] for a in state if a.predicate == "in" and a.args[0] in named}  # where it lies
    keep = named | set(household.shared_objects(hp))
    objects = tuple(o for o in hp.problem.objects if o.name in keep)
    init = frozenset(a for a in state if all(x in keep for x in a.args))
    problem = Problem(f"{hp.problem.name}-tidy", hp.problem.domain_name, objects, init, end.goal)
    result = PLANNERS[planner].solve(domain, problem, timeout=timeout)
    return result.plan if result.solved else None
