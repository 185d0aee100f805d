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
left out (the operators of a set of robots are encoded once), the initial state and
goal are the call's. That is the task the regrounded restricted problem gives (its
operators are a subset reachable from the same state, and every masked-in extra is
unreachable from it), without the grounding.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass, replace

from scaleplan.errors import InputError
from scaleplan.pddl.model import Atom, Domain, Literal, Problem
from scaleplan.planners.grounding import (
    GroundAction,
    GroundTask,
    ground,
    split_goal,
    static_predicates,
    substitute,
)
from scaleplan.planners.heuristics import BitTask, RelaxedExploration, SuccessorGenerator
from scaleplan.planners.registry import PLANNERS, PlanResult
from scaleplan.planners.search import BuiltinPlanner, Searched, search_bits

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
        self._by_robots: dict[frozenset[str], _Encoded] = {}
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
        return engine.solve_with(lambda deadline: self._search(engine, state, frozenset(robots), goal, deadline),
                                 timeout=self.timeout)

    def _search(self, engine: BuiltinPlanner, state: State, chosen: frozenset[str], goal: Sequence[Literal],
                deadline: float) -> Searched:
        full = self._grounded(deadline)
        encoded = self._by_robots.get(chosen)
        if encoded is None:  # one encoding per set of robots; each call brings its own state and goal
            ops = tuple(op for op, used in zip(full.operators, self._robots_of, strict=True) if used <= chosen)
            bits = BitTask.encode(GroundTask(full.init, frozenset(), frozenset(), ops))
            encoded = self._by_robots[chosen] = _Encoded(bits, SuccessorGenerator(bits), RelaxedExploration(bits),
                                                         {atom: i for i, atom in enumerate(bits.fluents)})
        bits, successors, index = encoded.bits, encoded.successors, encoded.index
        pos, neg, impossible = split_goal(tuple(goal), full.init, self._reached, self._static)
        # A goal atom no operator touches keeps its value from the state: met, or never met.
        unmet = tuple(Literal(a) for a in sorted(pos) if a not in index and a not in state)
        unmet += tuple(Literal(a, positive=False) for a in sorted(neg) if a not in index and a in state)
        if impossible or unmet:
            return None, 0, len(bits.actions), impossible + unmet
        task = replace(bits, init=_mask(index[a] for a in state if a in index),
                       goal_pos=_mask(index[a] for a in pos if a in index),
                       goal_neg=_mask(index[a] for a in neg if a in index))
        plan, expanded = search_bits(task, algorithm=engine.algorithm, successors=successors,
                                     relaxed=encoded.relaxed, deadline=deadline)
        return plan, expanded, len(bits.actions), ()


@dataclass(frozen=True)
class _Encoded:
    """The operators of one set of robots, encoded once: bit task, successor generator, relaxed exploration
    and the index of its fluents."""

    bits: BitTask
    successors: SuccessorGenerator
    relaxed: RelaxedExploration
    index: dict[Atom, int]


def _mask(indices: Iterable[int]) -> int:
    m = 0
    for i in indices:
        m |= 1 << i
    return m
