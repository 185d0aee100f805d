"""Validate and repair (beyond the paper): replay the plan on the full problem, fix what breaks.

The plan is replayed by :func:`scaleplan.validator.validate_schedule` against the full
domain and problem. On the first failing step, the subtask it belongs to is replanned
with the planner on the filtered problem, from the state reached just before the
failure, by the same robots (the whole team if they cannot); its remaining actions are
replaced by the new plan, and every other action from that time on moves after it.
When every step goes through but the goal is not reached, the missing goal literals
are planned for from the final state and appended. Each repair is recorded with the
actions it inserted and removed; after ``max_repairs`` the last verdict stands.

The same procedure serves both a model's plan (missing "open the cabinet", "put the
knife down") and a planner's, which should already pass.
"""

from __future__ import annotations

from collections import Counter
from collections.abc import Sequence
from dataclasses import dataclass

from scaleplan.domains import household
from scaleplan.domains.household import HouseholdProblem
from scaleplan.graph.filtering import FilteredProblem
from scaleplan.pddl.ground import GroundAction, State
from scaleplan.pddl.model import Domain, Literal
from scaleplan.pipeline.integrate import robot_objects
from scaleplan.pipeline.navigation import last_places, place_navigation
from scaleplan.pipeline.outcome import Repair, Subtask, TimedAction
from scaleplan.pipeline.subplans import solve_subtask
from scaleplan.validator import ValidationResult, ValidationStatus, validate_schedule

GOAL_SUBTASK = "goal"


def robot_of(action: GroundAction) -> str | None:
    """The (first) robot of a household action; None for bookkeeping actions."""
    spec = household.ACTIONS.get(action.name)
    if spec is None or not spec[1]:
        return None
    return action.args[spec[1][0]] if len(action.args) > spec[1][0] else None


def validate(domain: Domain, hp: HouseholdProblem, timed: Sequence[TimedAction]) -> ValidationResult:
    """The plan replayed on the full problem, with messages in the scene's words."""
    return validate_schedule(
        domain,
        hp.problem,
        [(t.time, t.action) for t in timed],
        robot_of,
        lambda literal: household.describe(hp, literal),
        render=lambda action: household.render(hp, action),
        share_actions={"gotoobject"},  # going to an object neither holds nor moves it
        share_objects=household.shared_objects(hp),
    )


@dataclass(frozen=True)
class RepairResult:
    timed: tuple[TimedAction, ...]
    validation: ValidationResult
    repairs: tuple[Repair, ...]


def _difference(new: Sequence[GroundAction], old: Sequence[GroundAction]) -> tuple[GroundAction, ...]:
    return tuple(sorted((Counter(new) - Counter(old)).elements()))


def repair(domain: Domain, filtered: FilteredProblem, hp: HouseholdProblem, subtasks: Sequence[Subtask],
           timed: Sequence[TimedAction], *, planner: str = "builtin", timeout: float = 30.0,
           max_repairs: int = 5) -> RepairResult:
    """Validate ``timed``; repair and revalidate up to ``max_repairs`` times (module docstring)."""
    goals = {s.id: s.goal for s in subtasks}
    goals[GOAL_SUBTASK] = hp.problem.goal
    team = robot_objects(hp)
    current = tuple(timed)
    repairs: list[Repair] = []
    verdict = validate(domain, hp, current)
    while not verdict.valid and len(repairs) < max_repairs:
        state = verdict.state  # solve_subtask keeps only the atoms over the filtered objects
        if verdict.status is ValidationStatus.GOAL_UNMET or verdict.failed_index is None:
            fixed = _plan(filtered, state, team, team, verdict.goal_unmet, planner, timeout)
            if fixed is None:
                break
            fixed, _ = place_navigation(domain, fixed, last_places([t.action for t in current]))
            start = max((t.time for t in current), default=-1) + 1
            current += tuple(TimedAction(start + k, a, GOAL_SUBTASK) for k, a in enumerate(fixed))
            repairs.append(Repair(GOAL_SUBTASK, verdict.message, fixed, ()))
        else:
            when = verdict.failed_index
            failing = next((t for t in current if t.time == when and t.action == verdict.failed_action), None)
            label = failing.subtask if failing is not None else GOAL_SUBTASK
            rest = tuple(t for t in current if t.subtask == label and t.time >= when)
            robots = frozenset(r for t in current if t.subtask == label for r in [robot_of(t.action)] if r) or team
            fixed = _plan(filtered, state, robots, team, goals.get(label, hp.problem.goal), planner, timeout)
            if fixed is None and robots != team:
                fixed = _plan(filtered, state, team, team, goals.get(label, hp.problem.goal), planner, timeout)
            if fixed is None:
                break
            before = tuple(t for t in current if t.time < when)
            fixed, _ = place_navigation(domain, fixed, last_places([t.action for t in before]))
            later = tuple(t for t in current if t.time >= when and t.subtask != label)
            shift = len(fixed)
            current = (before + tuple(TimedAction(when + k, a, label) for k, a in enumerate(fixed))
                       + tuple(TimedAction(t.time + shift, t.action, t.subtask) for t in later))
            old = [t.action for t in rest]
            repairs.append(Repair(label, verdict.message, _difference(fixed, old), _difference(old, fixed)))
        current = tuple(sorted(current, key=lambda t: (t.time, t.action)))
        verdict = validate(domain, hp, current)
    return RepairResult(current, verdict, tuple(repairs))


def _plan(filtered: FilteredProblem, state: State, robots: frozenset[str], team: frozenset[str],
          goal: Sequence[Literal], planner: str, timeout: float) -> tuple[GroundAction, ...] | None:
    result = solve_subtask(filtered.domain, filtered.problem, state, sorted(robots), sorted(team), tuple(goal),
                           planner=planner, timeout=timeout)
    return result.plan if result.solved else None
