"""Integrate (paper §III-D): the subtasks' plans as one time-indexed multi-robot plan.

Subtasks are planned in the instruction's order (each after those it depends on), each
from the state the ones before it leave. Each action then goes at the first time index
after its robot's previous one at which nothing placed before interferes with it (see
:class:`_Uses`): two puts into one open fridge run side by side, closing it waits for
them. A subtask that follows another ("first A, then B") fetches beside it and waits
only to reach its goal. When the robots allocated cannot do a subtask from the state
reached, a free robot that can does it, or the whole team together. The plan of a
subtask comes from a *producer*: offline, the planner solving the subtask from the
state the subtasks before it leave; with a model, the model's own action sequence
grounded against that state (see :func:`grounded_steps`).

Parallel subtasks are planned one after the other against the sequential state. That
is sound: an action that relied on an effect of a subtask running beside it needs a
fact that subtask changes, and waits for it (see :class:`_Uses`).
"""

from __future__ import annotations

import copy
from collections.abc import Callable, Sequence
from dataclasses import dataclass

from scaleplan.domains import household
from scaleplan.domains.household import HouseholdProblem
from scaleplan.errors import InputError
from scaleplan.pddl.ground import GroundAction, GroundEffects, State, apply_all, instantiate
from scaleplan.pddl.model import Atom, Domain, Literal
from scaleplan.pipeline.allocate import Allocation
from scaleplan.pipeline.navigation import LOCATION_PREDICATE, NAVIGATION_ACTION, place_navigation
from scaleplan.pipeline.outcome import Subtask, SubtaskPlan, TimedAction
from scaleplan.pipeline.relevance import PLACE_PREDICATE
from scaleplan.planners.grounding import static_predicates
from scaleplan.schedule import Schedule, Step
from scaleplan.task import TerminalAction

# (subtask, its robots (scene names), the state so far) -> its actions, or a reason it has none.
Producer = Callable[[Subtask, tuple[str, ...], State], "tuple[GroundAction, ...] | str"]


@dataclass(frozen=True)
class Integration:
    timed: tuple[TimedAction, ...]
    failures: tuple[str, ...] = ()


def integrate(domain: Domain, hp: HouseholdProblem, subtasks: Sequence[Subtask], allocation: Allocation,
              init: State, produce: Producer) -> Integration:
    """See the module docstring. Subtasks whose producer fails are left out and named in ``failures``."""
    ordered = _in_order(subtasks)
    uses = _Uses(domain, hp, init)
    team = sorted(hp.object_ids[r] for r in robot_objects(hp))
    state = init
    end: dict[str, int] = {}
    free: dict[str, int] = {}
    location: dict[str, str] = {}
    timed: list[TimedAction] = []
    failures: list[str] = []
    for subtask in ordered:
        option = allocation.assignment.get(subtask.id)
        if option is None:
            failures.append(f"{subtask.id} ({subtask.description}) has no robot")
            continue
        robots = option.robots
        produced = produce(subtask, robots, state)
        # side by side, an earlier subtask may keep what this one needs (the one knife in robot1's hand):
        # then a robot that can do it from here does it, the first free first
        for other in sorted(team, key=lambda r: (free.get(r, 0), r)):
            if not isinstance(produced, str):
                break
            if (other,) != robots:
                again = produce(subtask, (other,), state)
                if not isinstance(again, str):
                    robots, produced = (other,), again
        if isinstance(produced, str) and len(team) > 1:
            # or only several together can (an earlier subtask left the plate in the closed, running microwave:
            # one robot switches it off, one opens it, one puts the tomato on the plate)
            again = produce(subtask, tuple(team), state)
            if not isinstance(again, str):
                robots, produced = tuple(team), again
        if isinstance(produced, str):
            failures.append(f"{subtask.id} ({subtask.description}): {produced}")
            continue
        # "first A, then B": B's goal is reached after A's; fetching for B may run beside A (robots and
        # objects wait action by action, _Uses)
        start = max([end.get(d, 0) for d in subtask.depends_on] + [0])
        trial = _placed(domain, state, produced, subtask.goal, start, location, uses)
        soonest = max(start, min(uses.free.get(r, 0) for r in uses.robots)) if uses.robots else start
        if trial.end > soonest + option.duration:
            # later than a free robot could end it (the robot must first put down the knife it kept, or it is
            # still opening the fridge for another subtask): another robot that gets it done sooner does it
            for other in team:
                if (other,) == robots:
                    continue
                again = produce(subtask, (other,), state)
                if isinstance(again, str):
                    continue
                tried = _placed(domain, state, again, subtask.goal, start, location, uses)
                if tried.end < trial.end:
                    robots, produced, trial = (other,), again, tried
        for k, action in enumerate(produced):
            for other in _handovers(domain, hp, action, sorted(uses.robots)):
                changed = (*produced[:k], _with_robot(domain, action, other), *produced[k + 1:])
                tried = _placed(domain, state, changed, subtask.goal, start, location, uses)
                if tried.end < trial.end:
                    produced, trial = changed, tried
        uses = trial.uses
        location.update(trial.places)
        produced, times = trial.actions, trial.times
        timed += [TimedAction(t, action, subtask.id) for t, action in zip(times, produced, strict=True)]
        end[subtask.id] = max(times, default=start - 1) + 1
        for robot in robots:
            free[robot] = end[subtask.id]
        state = apply_all(domain, state, produced)
    timed.sort(key=lambda t: (t.time, t.action))
    return Integration(tuple(timed), tuple(failures))


@dataclass(frozen=True)
class _Placement:
    """A subtask's actions with navigation, their times, the robots' places after them, and the uses after."""

    actions: tuple[GroundAction, ...]
    times: tuple[int, ...]
    places: dict[str, str]
    uses: _Uses

    @property
    def end(self) -> int:
        return max(self.times, default=-1) + 1


def _placed(domain: Domain, state: State, plan: Sequence[GroundAction], goal: Sequence[Literal], start: int,
            location: dict[str, str], uses: _Uses) -> _Placement:
    """``plan`` placed on a copy of ``uses``: its goal reached no sooner than ``start``."""
    actions, places = place_navigation(domain, plan, location)
    gate = _first_goal_change(domain, state, actions, goal)
    starts = [0] * gate + [start] * (len(actions) - gate)
    trial = uses.fork()
    times = trial.place(actions, starts, _reach(domain, state, actions, trial.portable))
    return _Placement(actions, tuple(times), places, trial)


def _handovers(domain: Domain, hp: HouseholdProblem, action: GroundAction, team: Sequence[str]) -> list[str]:
    """The other robots that could do ``action`` in its robot's place: it needs of its one robot only a skill
    (static facts) and to be at an object, and changes nothing about it - opening the fridge, switching off the
    microwave, not picking up (the hand) or slicing (the knife in it)."""
    schema = domain.action(action.name)
    robots = [i for i, p in enumerate(schema.parameters) if p.type == "robot"]
    if len(robots) != 1 or action.name == NAVIGATION_ACTION:
        return []
    variable = schema.parameters[robots[0]].name
    if any(variable in a.args for a in (*schema.add_effects, *schema.del_effects)):
        return []
    static = static_predicates(domain)
    needs = [lit for lit in schema.preconditions if variable in lit.atom.args]
    if any(lit.atom.predicate not in static and lit.atom.predicate != LOCATION_PREDICATE for lit in needs):
        return []
    mine = action.args[robots[0]]
    found = []
    for other in team:
        if other == mine:
            continue
        effects = instantiate(schema, _with_robot(domain, action, other).args)
        if all((lit.atom in hp.problem.init) == lit.positive for lit in effects.preconditions
               if lit.atom.predicate in static and other in lit.atom.args):
            found.append(other)
    return found


def _with_robot(domain: Domain, action: GroundAction, robot: str) -> GroundAction:
    """``action`` by ``robot`` (its one robot argument replaced)."""
    schema = domain.action(action.name)
    return GroundAction(action.name, tuple(robot if p.type == "robot" else a
                                           for p, a in zip(schema.parameters, action.args, strict=True)))


def _first_goal_change(domain: Domain, state: State, plan: Sequence[GroundAction], goal: Sequence[Literal]) -> int:
    """The index of the first action of ``plan`` that changes a goal literal's atom (0 if none does): what
    comes before it only prepares."""
    atoms = [lit.atom for lit in goal]
    for i, action in enumerate(plan):
        after = apply_all(domain, state, [action])
        if any((a in state) != (a in after) for a in atoms):
            return i
        state = after
    return 0


@dataclass(frozen=True)
class _Reach:
    """What an action affects besides its arguments: ``above``, what holds them through portable objects (the
    plate the lettuce lies on, the counter under it); ``along``, what lies in or on what it moves (the lettuce
    on the plate it carries away)."""

    above: frozenset[str]
    along: frozenset[str]


def _moved(effects: GroundEffects) -> frozenset[str]:
    """The objects an action moves: whose place or holder it changes."""
    changed = effects.add | effects.delete
    return frozenset({a.args[0] for a in changed if a.predicate == PLACE_PREDICATE}
                     | {a.args[1] for a in changed if a.predicate == "holding"})


def _reach(domain: Domain, state: State, plan: Sequence[GroundAction], portable: frozenset[str]) -> list[_Reach]:
    """Per action, its :class:`_Reach` in the state it runs in. What does not move (a fridge, a counter, the
    floor) carries nothing: putting the lettuce into the fridge leaves the apple in it alone."""
    found: list[_Reach] = []
    for action in plan:
        inside = [a.args for a in state if a.predicate == PLACE_PREDICATE and len(a.args) == 2]
        above: set[str] = set()
        frontier = set(action.args) & portable
        while frontier:
            step = {p for o, p in inside if o in frontier} - above - set(action.args)
            above |= step
            frontier = step & portable
        along: set[str] = set()
        frontier = set(_moved(instantiate(domain.action(action.name), action.args)))
        while frontier:
            frontier = {o for o, p in inside if p in frontier} - along
            along |= frontier
        found.append(_Reach(frozenset(above), frozenset(along)))
        state = apply_all(domain, state, [action])
    return found


def _in_order(subtasks: Sequence[Subtask]) -> list[Subtask]:
    """The instruction's order, each subtask after those it depends on: subtasks that share objects are planned
    in the order the instruction gives them (the first's effects are the second's start), even when they run
    side by side."""
    done: set[str] = set()
    ordered: list[Subtask] = []
    remaining = list(subtasks)
    while remaining:
        ready = next((s for s in remaining if all(d in done or d not in {x.id for x in remaining}
                                                  for d in s.depends_on)), remaining[0])
        remaining.remove(ready)
        ordered.append(ready)
        done.add(ready.id)
    return ordered


def robot_objects(hp: HouseholdProblem) -> frozenset[str]:
    """The PDDL names of the team's robots."""
    return frozenset(o.name for o in hp.problem.objects if o.type == "robot")


#: Unary facts that can change: an object with none of them (a counter, a table) is an *open surface*.
_CHANGEABLE = ("pickupable", "openable", "toggleable", "single-slot", "sliceable", "breakable", "dirty", "movable",
               "fillable")


class _Uses:
    """When each fact, object and robot is used, so that an action goes as early as only real conflicts allow.

    An action waits for its robots' previous actions and for every action placed before it that *interferes*
    with it: one that changes a fact it needs, makes true a fact it makes false or the other way round, or needs
    a fact it changes (the ground preconditions and effects of both; putting the apple and the lettuce into one
    open fridge do not interfere, closing it and putting into it do). That is sound: each subtask's plan is
    valid from the state the subtasks placed before it leave, and a reordering that keeps every interfering
    pair in order keeps a valid plan valid (actions of one time index interfere with none of the others, as
    the validator asks). Besides, an action that moves something that can be carried (picks it up, puts it
    down) and an action on it, on what holds it or on what it holds keep their order, as in the simulator a
    plate carried away takes the lettuce on it (putting the apple and the egg on one plate do not move it, so
    they need not wait for each other); no two actions of one time index name one object
    (other than bookkeeping objects), and open surfaces (counters, tables) are not used twice in one time
    index. GoToObject goes right before the action it serves.
    """

    def __init__(self, domain: Domain, hp: HouseholdProblem, init: State) -> None:
        self.domain = domain
        self.robots = robot_objects(hp)
        self.ignored = household.shared_objects(hp) | self.robots
        fixed = {a.args[0] for a in init if len(a.args) == 1 and a.predicate in _CHANGEABLE}
        self.surfaces = frozenset(a.args[0] for a in init if a.predicate == "receptacle" and a.args[0] not in fixed)
        self.portable = frozenset(a.args[0] for a in init if a.predicate == "pickupable")
        self.static = static_predicates(domain)
        self.moved: dict[str, int] = {}
        self.touched: dict[str, int] = {}
        self.added: dict[Atom, int] = {}
        self.deleted: dict[Atom, int] = {}
        self.read: dict[Atom, int] = {}
        self.at: dict[str, set[int]] = {}
        self.free: dict[str, int] = {}

    def fork(self) -> _Uses:
        """A copy to place a trial plan on (this one unchanged)."""
        other = copy.copy(self)
        for name in ("moved", "touched", "added", "deleted", "read", "free"):
            setattr(other, name, dict(getattr(self, name)))
        other.at = {o: set(times) for o, times in self.at.items()}
        return other

    def place(self, plan: Sequence[GroundAction], starts: Sequence[int], reach: Sequence[_Reach]) -> list[int]:
        """A time for each action of ``plan`` (none before its entry of ``starts``), recorded as used; ``reach``
        gives per action what it affects besides its arguments."""
        times = list(starts)
        pending: dict[str, list[int]] = {}  # per robot, its GoToObject actions waiting for the action they serve
        for i, action in enumerate(plan):
            robots = [a for a in action.args if a in self.robots]
            if action.name == NAVIGATION_ACTION and robots:
                pending.setdefault(robots[0], []).append(i)
                continue
            effects = instantiate(self.domain.action(action.name), action.args)
            reads = {lit.atom for lit in effects.preconditions if lit.atom.predicate not in self.static}
            writes = effects.add | effects.delete
            named = {a for a in action.args if a not in self.ignored}
            carried = sorted(o for o in named | (reach[i].above - self.ignored) if o in self.portable)
            moves = sorted((_moved(effects) | reach[i].along) - self.ignored)
            once = sorted(named | (reach[i].above & self.surfaces))  # not two of them in one time index
            when = max([starts[i]] + [self.free.get(r, 0) + len(pending.get(r, ())) for r in robots]
                       + [self.added[x] + 1 for x in reads | effects.delete if x in self.added]
                       + [self.deleted[x] + 1 for x in reads | effects.add if x in self.deleted]
                       + [self.read[x] + 1 for x in writes if x in self.read]
                       + [self.moved[o] + 1 for o in {*carried, *moves} if o in self.moved]
                       + [self.touched[o] + 1 for o in moves if o in self.touched])
            while any(when in self.at.get(o, ()) for o in once):
                when += 1
            for r in robots:
                waiting = pending.pop(r, [])
                for k, index in enumerate(waiting):
                    times[index] = when - len(waiting) + k
                self.free[r] = when + 1
            times[i] = when
            for x in effects.add:
                self.added[x] = max(self.added.get(x, -1), when)
            for x in effects.delete:
                self.deleted[x] = max(self.deleted.get(x, -1), when)
            for x in reads:
                self.read[x] = max(self.read.get(x, -1), when)
            for o in carried:
                self.touched[o] = max(self.touched.get(o, -1), when)
            for o in moves:
                self.moved[o] = max(self.moved.get(o, -1), when)
            for o in once:
                self.at.setdefault(o, set()).add(when)
        for robot, waiting in pending.items():  # a plan ending in GoToObject
            first = max(starts[waiting[0]], self.free.get(robot, 0))
            for k, index in enumerate(waiting):
                times[index] = first + k
            self.free[robot] = first + len(waiting)
        return times


def _read_call(hp: HouseholdProblem, robot: str, call: TerminalAction, state: State,
               where: str) -> GroundAction | str:
    """One skill call by ``robot`` as its ground action in ``state``, or why it cannot be read."""
    try:
        action = household.to_ground_action(hp, Step(0, robot, call.skill, call.args), state)
    except InputError as exc:
        return f"step {call}{where} cannot be read: {exc}"
    if any(a.startswith("?") for a in action.args):
        return f"step {call}{where} leaves {household.render(hp, action)} underdetermined in this state"
    return action


def grounded_steps(hp: HouseholdProblem, domain: Domain, plan: SubtaskPlan, robots: tuple[str, ...],
                   state: State) -> tuple[GroundAction, ...] | str:
    """A model's skill-level steps as ground actions, read against the evolving state (no checking:
    the validator judges them). Each step goes to the plan's first robot, as the model allocated."""
    actions: list[GroundAction] = []
    robot = (plan.robots or robots)[0]
    for call in plan.steps:
        action = _read_call(hp, robot, call, state, "")
        if isinstance(action, str):
            return action
        actions.append(action)
        state = apply_all(domain, state, [action])
    return tuple(actions)


def ground_schedule(hp: HouseholdProblem, domain: Domain, calls: Sequence[tuple[int, str, TerminalAction]],
                    plans: Sequence[SubtaskPlan], state: State) -> tuple[TimedAction, ...] | str:
    """A model's merged schedule (time, robot, skill call) as timed ground actions, read against the state
    the calls before it leave (in time order), or why it cannot be read. Each action is labelled with the
    first subtask given to its robot that has a step of the same skill."""
    timed: list[TimedAction] = []
    for time, robot, call in sorted(calls, key=lambda c: (c[0], c[1])):
        action = _read_call(hp, robot, call, state, f" at time {time}")
        if isinstance(action, str):
            return action
        label = next((p.subtask for p in plans if robot in p.robots and any(s.skill == call.skill for s in p.steps)),
                     next((p.subtask for p in plans if robot in p.robots), ""))
        timed.append(TimedAction(time, action, label))
        state = apply_all(domain, state, [action])
    return tuple(timed)


def to_schedule(hp: HouseholdProblem, timed: Sequence[TimedAction]) -> Schedule:
    """Skill-level steps with scene ids; time indices holding only bookkeeping actions are dropped."""
    return Schedule(tuple(step for step, _ in _skill_steps(hp, timed)))


def step_subtasks(hp: HouseholdProblem, timed: Sequence[TimedAction]) -> tuple[tuple[int, str, str], ...]:
    """``(time, robot, subtask)`` of each step :func:`to_schedule` makes: which subtask a step serves."""
    return tuple(sorted((step.time, step.robot, subtask) for step, subtask in _skill_steps(hp, timed)))


def _skill_steps(hp: HouseholdProblem, timed: Sequence[TimedAction]) -> list[tuple[Step, str]]:
    steps: list[tuple[Step, str]] = []
    index = -1
    last_time: int | None = None
    for entry in sorted(timed, key=lambda t: (t.time, t.action)):
        produced = household.to_steps(hp, entry.action, 0)
        if not produced:
            continue
        if entry.time != last_time:
            index += 1
            last_time = entry.time
        steps += [(Step(index, s.robot, s.skill, s.args), entry.subtask) for s in produced]
    return steps
