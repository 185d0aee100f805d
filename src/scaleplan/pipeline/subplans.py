"""Sub-plans by planner: solve one subtask's goal for chosen robots from a given state.

The problem solved is the filtered one with three changes: the initial state is the
state reached so far (restricted to the filtered objects), robots not chosen are
removed with every atom that mentions them, and the goal is the subtask's goal.
Plans therefore only ever name the chosen robots.

States are frozensets of ground atoms over the full problem; an action's effects come
from instantiating its schema (no grounding of the whole problem is needed).

A job solves many subtasks on one filtered problem (every robot, every pair, every
subtask). :class:`SubtaskSolver` grounds that problem once and, for the built-in
planners, answers each call by *masking*: the operators of robots not chosen are
left out, the initial state and goal are the call's, and only the operators
backward-relevant to the call's goal are searched (each subtask filtered to what it
needs). Masking gives the task the regrounded restricted problem gives (its operators
are a subset reachable from the same state, and every masked-in extra is unreachable
from it), without the grounding; relevance pruning loses no plan.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Sequence

from scaleplan.errors import InputError
from scaleplan.pddl.model import Atom, Domain, Literal, Problem
from scaleplan.planners.grounding import (
    GroundAction,
    GroundTask,
    Operator,
    ground,
    split_goal,
    static_predicates,
    substitute,
)
from scaleplan.planners.registry import PLANNERS, PlanResult
from scaleplan.planners.search import BuiltinPlanner

State = frozenset[Atom]


def apply(domain: Domain, state: State, action: GroundAction) -> State:
    """The state after ``action`` (its effects applied, preconditions not checked)."""
    try:
        schema = domain.action(action.name)
    except KeyError:
        raise InputError(f"{action} is not an action of domain {domain.name}") from None
    if len(schema.parameters) != len(action.args):
        raise InputError(f"{action} has {len(action.args)} arguments; {schema.name} takes {len(schema.parameters)}")
    binding = {p.name: a for p, a in zip(schema.parameters, action.args, strict=True)}
    added = {substitute(a, binding) for a in schema.add_effects}
    deleted = {substitute(a, binding) for a in schema.del_effects} - added
    return frozenset((state - deleted) | added)


def apply_all(domain: Domain, state: State, actions: Iterable[GroundAction]) -> State:
    for action in actions:
        state = apply(domain, state, action)
    return state


def holds(state: State, goal: Sequence[Literal]) -> bool:
    return all((lit.atom in state) == lit.positive for lit in goal)


def restricted_problem(problem: Problem, state: State, robots: Collection[str], all_robots: Collection[str],
                       goal: Sequence[Literal]) -> Problem:
    """``problem`` from ``state`` with only ``robots`` of ``all_robots`` left, and ``goal``."""
    dropped = set(all_robots) - set(robots)
    objects = tuple(o for o in problem.objects if o.name not in dropped)
    known = {o.name for o in objects}
    init = frozenset(a for a in state if all(x in known for x in a.args))
    return Problem(problem.name, problem.domain_name, objects, init, tuple(goal))


def solve_subtask(domain: Domain, problem: Problem, state: State, robots: Collection[str],
                  all_robots: Collection[str], goal: Sequence[Literal], *, planner: str = "builtin",
                  timeout: float = 30.0) -> PlanResult:
    """A plan for ``goal`` from ``state`` using only ``robots`` (see the module docstring)."""
    if planner not in PLANNERS:
        raise InputError(f"unknown planner {planner!r}; choose one of {', '.join(sorted(PLANNERS))}")
    sub = restricted_problem(problem, state, robots, all_robots, goal)
    return PLANNERS[planner].solve(domain, sub, timeout=timeout)


class SubtaskSolver:
    """:func:`solve_subtask` for many calls on one problem, grounded once (see the module docstring).

    Planners other than the built-in ones (Fast Downward) get the restricted problem, as before.
    """

    def __init__(self, domain: Domain, problem: Problem, all_robots: Collection[str], *,
                 planner: str = "builtin", timeout: float = 30.0) -> None:
        if planner not in PLANNERS:
            raise InputError(f"unknown planner {planner!r}; choose one of {', '.join(sorted(PLANNERS))}")
        self.domain = domain
        self.problem = problem
        self.all_robots = frozenset(all_robots)
        self.planner = planner
        self.timeout = timeout
        self._task: GroundTask | None = None
        self._reached: frozenset[Atom] = frozenset()
        self._static = static_predicates(domain)
        self._achievers: dict[frozenset[str], tuple[tuple[Operator, ...], dict[Atom, list[int]],
                                                    dict[Atom, list[int]]]] = {}
        self._robots_of: tuple[frozenset[str], ...] = ()

    def _grounded(self, deadline: float) -> GroundTask:
        if self._task is None:
            task = ground(self.domain, self.problem, deadline=deadline)
            reached = set(task.init)
            for op in task.operators:
                reached |= op.add
            self._task, self._reached = task, frozenset(reached)
            self._robots_of = tuple(frozenset(a for a in op.action.args if a in self.all_robots)
                                    for op in task.operators)
        return self._task

    def solve(self, state: State, robots: Collection[str], goal: Sequence[Literal]) -> PlanResult:
        engine = PLANNERS[self.planner]
        if not isinstance(engine, BuiltinPlanner):
            return solve_subtask(self.domain, self.problem, state, robots, self.all_robots, goal,
                                 planner=self.planner, timeout=self.timeout)
        return engine.solve_task(lambda deadline: self._subtask(state, frozenset(robots), goal, deadline),
                                 timeout=self.timeout)

    def _subtask(self, state: State, chosen: frozenset[str], goal: Sequence[Literal], deadline: float) -> GroundTask:
        full = self._grounded(deadline)
        achievers = self._achievers.get(chosen)
        if achievers is None:  # per set of robots: its operators, and which add / delete each atom
            ops = tuple(op for op, used in zip(full.operators, self._robots_of, strict=True) if used <= chosen)
            adders: dict[Atom, list[int]] = {}
            deleters: dict[Atom, list[int]] = {}
            for i, op in enumerate(ops):
                for atom in op.add:
                    adders.setdefault(atom, []).append(i)
                for atom in op.delete:
                    deleters.setdefault(atom, []).append(i)
            achievers = self._achievers[chosen] = (ops, adders, deleters)
        pos, neg, impossible = split_goal(tuple(goal), full.init, self._reached, self._static)
        return GroundTask(frozenset(state), pos, neg, _goal_relevant(*achievers, pos, neg), impossible)


def _goal_relevant(ops: tuple[Operator, ...], adders: dict[Atom, list[int]], deleters: dict[Atom, list[int]],
                   pos: frozenset[Atom], neg: frozenset[Atom]) -> tuple[Operator, ...]:
    """The operators backward-relevant to a goal: those adding a needed atom or deleting one needed false,
    where the goal's atoms and the preconditions of relevant operators are needed. Dropping the others loses
    no plan (taking them out of any plan leaves a plan), and a subtask's search no longer pays for every
    other subtask's objects."""
    kept: set[int] = set()
    need_pos, need_neg = set(pos), set(neg)
    todo = [(a, True) for a in sorted(pos)] + [(a, False) for a in sorted(neg)]
    while todo:
        atom, positive = todo.pop()
        for i in (adders if positive else deleters).get(atom, ()):
            if i in kept:
                continue
            kept.add(i)
            for p in ops[i].pre_pos:
                if p not in need_pos:
                    need_pos.add(p)
                    todo.append((p, True))
            for n in ops[i].pre_neg:
                if n not in need_neg:
                    need_neg.add(n)
                    todo.append((n, False))
    return tuple(ops[i] for i in sorted(kept))
