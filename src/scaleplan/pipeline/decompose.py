"""Decompose (paper §III-B), offline: one subtask per terminal action, its options found by planning.

Each terminal action becomes a subtask whose goal is what that action achieves; goal
entries' states no action covers join the subtask that shares an object with them
(or form their own). Subtasks with the same goal are merged.

Options (who can do a subtask, how long it takes) come from the planner on the
filtered problem: every single robot; two-robot coalitions only when no robot can
do it alone (an object too heavy, a skill missing); the whole team only when no pair
can. Interchangeable robots (same skills, same capacity, same state) are planned for
once per class and the plan renamed for the others, so a team of a hundred robots of
three kinds costs three plans, not a hundred. A subtask impossible from the
initial state is planned from the state after the subtasks before it, and then waits
for them.

Dependencies: what the instruction orders ("first ... then"), and a subtask impossible
from the initial state waits for those before it. Subtasks that merely share an object
(a fridge, a drawer) are not chained: integration serialises only their conflicting
steps (:mod:`scaleplan.pipeline.integrate`), so fetching runs in parallel.
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass, replace

from scaleplan.domains import household
from scaleplan.domains.household import HouseholdProblem
from scaleplan.graph.filtering import FilteredProblem
from scaleplan.pddl.ground import GroundAction, State, apply_all
from scaleplan.pddl.model import Literal
from scaleplan.pipeline.allocate import Option
from scaleplan.pipeline.outcome import Proposal, Subtask
from scaleplan.pipeline.relevance import GroundedTask
from scaleplan.pipeline.subplans import SubtaskSolver
from scaleplan.robots import Team

MAX_COALITION = 2


@dataclass(frozen=True)
class SubtaskOptions:
    """Who can do a subtask, each with the plan found for them."""

    subtask: str
    plans: tuple[tuple[tuple[str, ...], tuple[GroundAction, ...]], ...]
    failure: str = ""

    def options(self) -> tuple[Option, ...]:
        return tuple(Option(robots, skill_length(plan)) for robots, plan in self.plans)

    def best_plan(self) -> tuple[GroundAction, ...]:
        return min(self.plans, key=lambda p: (skill_length(p[1]), len(p[0])))[1] if self.plans else ()


def skill_length(plan: Sequence[GroundAction]) -> int:
    """Time steps a plan takes: its skill actions (bookkeeping actions take no robot time)."""
    return sum(1 for a in plan if household.SKILL_OF.get(a.name) is not None)


def subtasks_from(task: GroundedTask, proposal: Proposal) -> tuple[Subtask, ...]:
    """One subtask per terminal action (merged when goals coincide), plus uncovered entry goals."""
    goals: list[list[Literal]] = []
    terminals: list[list[GroundAction]] = []
    origin: list[list[int]] = []
    for source, action, achieved in zip(task.sources, task.terminal, task.action_goals, strict=True):
        same = next((i for i, g in enumerate(goals) if set(g) == set(achieved)), None)
        if same is not None:
            terminals[same].append(action)
            origin[same].append(source)
            continue
        goals.append(list(achieved))
        terminals.append([action])
        origin.append([source])
    covered = {lit.atom for g in goals for lit in g}
    for lit in task.entry_goals:
        if lit.atom in covered:
            continue
        host = next((i for i, g in enumerate(goals) if set(lit.atom.args) & {a for x in g for a in x.atom.args}), None)
        if host is None:
            goals.append([lit])
            terminals.append([])
            origin.append([])
        else:
            goals[host].append(lit)
        covered.add(lit.atom)
    subtasks = []
    ids = [f"s{i + 1}" for i in range(len(goals))]
    for i, (literals, actions) in enumerate(zip(goals, terminals, strict=True)):
        before = {b for source in origin[i] for b in proposal.predecessors(source)}
        depends = sorted({ids[j] for j in range(len(goals)) if j != i and set(origin[j]) & before})
        text = ", ".join(household.render(task.hp, a) for a in actions) or ", ".join(str(g) for g in literals)
        subtasks.append(Subtask(ids[i], text, tuple(actions), tuple(literals), tuple(depends)))
    return tuple(subtasks)


def robot_classes(hp: HouseholdProblem, team: Team, state: State) -> dict[str, str]:
    """PDDL robot name -> its class representative: robots with the same skills and capacity whose state
    atoms are the same up to their name (same place, same hands) are interchangeable.

    >>> from scaleplan.robots import Robot
    >>> from scaleplan.world.scene import Scene
    >>> team = (Robot("a", frozenset({"GoToObject"})), Robot("b", frozenset({"GoToObject"})),
    ...         Robot("c", frozenset({"GoToObject"}), mass_capacity=1.0))
    >>> hp = household.problem_from_scene(Scene("empty", "kitchen", ()), team)
    >>> robot_classes(hp, team, hp.problem.init)
    {'a': 'a', 'b': 'a', 'c': 'c'}
    """
    names = {hp.pddl_names[r.name]: r for r in team}
    about: dict[str, set[tuple[str, tuple[str, ...]]]] = {n: set() for n in names}
    for atom in state:
        mentioned = [a for a in atom.args if a in names]
        if len(mentioned) == 1:  # pair facts follow from capacities, which the key holds
            about[mentioned[0]].add((atom.predicate, tuple("*" if a in names else a for a in atom.args)))
    classes: dict[str, str] = {}
    first: dict[tuple[object, ...], str] = {}
    for name, robot in names.items():
        key = (robot.skills, robot.mass_capacity, frozenset(about[name]))
        classes[name] = first.setdefault(key, name)
    return classes


def _renamed(plan: tuple[GroundAction, ...], names: dict[str, str]) -> tuple[GroundAction, ...]:
    return tuple(GroundAction(a.name, tuple(names.get(x, x) for x in a.args)) for a in plan)


def plan_options(filtered: FilteredProblem, hp: HouseholdProblem, team: Team, subtask: Subtask, state: State, *,
                 planner: str, timeout: float, solver: SubtaskSolver | None = None) -> SubtaskOptions:
    """Plans for the subtask by each robot alone, else by each pair of robots, else the whole team."""
    # robots in name order, the order joint-lift facts name a pair in ((lifts-together r1 r2 c) with r1 < r2), so
    # a pair's plan renamed onto another pair of the same classes keeps its joint actions valid (robot2/robot10)
    robots = tuple(sorted(hp.pddl_names[r.name] for r in team))
    solver = solver or SubtaskSolver(filtered.domain, filtered.problem, robots, planner=planner, timeout=timeout)
    classes = robot_classes(hp, team, state)
    found: list[tuple[tuple[str, ...], tuple[GroundAction, ...]]] = []
    last = ""
    # One plan per class of groups: a group's class is its members' classes (a pair of one class needs two).
    solved: dict[tuple[str, ...], tuple[tuple[str, ...], tuple[GroundAction, ...] | None]] = {}
    groups = [list(itertools.combinations(robots, size)) for size in range(1, min(MAX_COALITION, len(robots)) + 1)]
    if len(robots) > MAX_COALITION:
        groups.append([robots])  # the whole team, when no pair has every skill the subtask needs
    for candidates in groups:
        for group in candidates:
            key = tuple(classes[r] for r in group) if len(group) <= MAX_COALITION else group
            if key not in solved:
                result = solver.solve(state, group, subtask.goal)
                solved[key] = (group, result.plan if result.solved else None)
                if not result.solved:
                    last = result.message
            representative, plan = solved[key]
            if plan is not None:
                found.append((tuple(hp.object_ids[r] for r in group),
                              _renamed(plan, dict(zip(representative, group, strict=True)))))
        if found:
            break
    return SubtaskOptions(subtask.id, tuple(found), "" if found else last)


def decompose_offline(task: GroundedTask, proposal: Proposal, filtered: FilteredProblem, team: Team, *,
                      planner: str = "builtin", timeout: float = 30.0, solver: SubtaskSolver | None = None
                      ) -> tuple[tuple[Subtask, ...], dict[str, SubtaskOptions]]:
    """Subtasks with their dependencies, and each one's options (see the module docstring)."""
    hp = task.hp
    solver = solver or SubtaskSolver(filtered.domain, filtered.problem, [hp.pddl_names[r.name] for r in team],
                                     planner=planner, timeout=timeout)
    subtasks = list(subtasks_from(task, proposal))
    init = filtered.problem.init
    sequential_state = init
    options: dict[str, SubtaskOptions] = {}
    for i, subtask in enumerate(subtasks):
        found = plan_options(filtered, hp, team, subtask, init, planner=planner, timeout=timeout, solver=solver)
        if not found.plans and i > 0:
            found = plan_options(filtered, hp, team, subtask, sequential_state, planner=planner, timeout=timeout,
                                 solver=solver)
            if found.plans:
                earlier = tuple(s.id for s in subtasks[:i])
                subtask = replace(subtask, depends_on=tuple(sorted(set(subtask.depends_on) | set(earlier))))
        best = found.best_plan()
        subtasks[i] = subtask
        options[subtask.id] = found
        sequential_state = apply_all(filtered.domain, sequential_state, best)
    return tuple(subtasks), options
