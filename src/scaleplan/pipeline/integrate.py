"""Integrate (paper §III-D): the subtasks' plans as one time-indexed multi-robot plan.

Subtasks are placed in the order allocation starts them. Each one starts when its
dependencies are done and its robots are free, and later still if its actions name an
object that a subtask already placed uses in an overlapping time span - so no two
robots ever work on the same object at once. Its actions then take one time index
each. The plan of a subtask comes from a *producer*: offline, the planner solving the
subtask from the state the subtasks before it leave; with a model, the model's own
action sequence grounded against that state (see :func:`grounded_steps`).

Parallel subtasks are planned one after the other against the sequential state. That
is sound: an action's preconditions name only its own arguments, so a subtask that
relied on an effect of one running beside it would name one of that subtask's
objects, and would have been made to wait for it.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from scaleplan.domains import household
from scaleplan.domains.household import HouseholdProblem
from scaleplan.errors import InputError
from scaleplan.pddl.ground import GroundAction, State, apply_all
from scaleplan.pddl.model import Domain
from scaleplan.pipeline.allocate import Allocation
from scaleplan.pipeline.decompose import touched_objects
from scaleplan.pipeline.navigation import place_navigation
from scaleplan.pipeline.outcome import Subtask, SubtaskPlan, TimedAction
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
    position = {s.id: i for i, s in enumerate(subtasks)}
    ordered = sorted(subtasks, key=lambda s: (allocation.start.get(s.id, 0), position[s.id]))
    robots_pddl = robot_objects(hp)
    state = init
    end: dict[str, int] = {}
    free: dict[str, int] = {}
    location: dict[str, str] = {}
    placed: list[tuple[int, int, frozenset[str]]] = []
    timed: list[TimedAction] = []
    failures: list[str] = []
    for subtask in ordered:
        option = allocation.assignment.get(subtask.id)
        if option is None:
            failures.append(f"{subtask.id} ({subtask.description}) has no robot")
            continue
        produced = produce(subtask, option.robots, state)
        if isinstance(produced, str):
            failures.append(f"{subtask.id} ({subtask.description}): {produced}")
            continue
        produced, places = place_navigation(domain, produced, location)
        location.update(places)
        objects = touched_objects(hp, produced, robots_pddl)
        start = max([end.get(d, 0) for d in subtask.depends_on] + [free.get(r, 0) for r in option.robots] + [0])
        start = _clear_of(placed, start, len(produced), objects)
        timed += [TimedAction(start + k, action, subtask.id) for k, action in enumerate(produced)]
        end[subtask.id] = start + len(produced)
        for robot in option.robots:
            free[robot] = end[subtask.id]
        placed.append((start, end[subtask.id], objects))
        state = apply_all(domain, state, produced)
    timed.sort(key=lambda t: (t.time, t.action))
    return Integration(tuple(timed), tuple(failures))


def robot_objects(hp: HouseholdProblem) -> frozenset[str]:
    """The PDDL names of the team's robots."""
    return frozenset(o.name for o in hp.problem.objects if o.type == "robot")


def _clear_of(placed: Sequence[tuple[int, int, frozenset[str]]], start: int, length: int,
              objects: frozenset[str]) -> int:
    moved = True
    while moved:
        moved = False
        for begin, finish, used in placed:
            if used & objects and begin < start + max(length, 1) and start < finish:
                start, moved = finish, True
    return start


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
