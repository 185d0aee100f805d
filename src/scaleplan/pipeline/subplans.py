"""Sub-plans by planner: solve one subtask's goal for chosen robots from a given state.

The problem solved is the filtered one with three changes: the initial state is the
state reached so far (restricted to the filtered objects), robots not chosen are
removed with every atom that mentions them, and the goal is the subtask's goal.
Plans therefore only ever name the chosen robots.

States are frozensets of ground atoms over the full problem (:mod:`scaleplan.pddl.ground`
applies an action to one without grounding the whole problem).

A job solves many subtasks on one filtered problem (every robot, every pair, every
subtask). :class:`SubtaskSolver` answers each call, for the built-in planners, on a
grounding it keeps: first the call's *scope* (the objects its goal needs), else the
whole filtered problem, grounded once. Robots are *masked*: the operators of robots
not chosen are left out (the operators of a set of robots are encoded once), the
initial state and goal are the call's. That is the task the regrounded restricted
problem gives (its operators are a subset reachable from the same state, and every
masked-in extra is unreachable from it), without the grounding.
"""

from __future__ import annotations

from collections.abc import Collection, Iterable, Sequence
from dataclasses import dataclass, replace

from scaleplan.errors import InputError
from scaleplan.graph.filtering import filter_problem
from scaleplan.pddl.ground import State
from scaleplan.pddl.model import Atom, Domain, Literal, Problem
from scaleplan.planners.grounding import GroundTask, ground, split_goal, static_predicates
from scaleplan.planners.heuristics import BitTask, RelaxedExploration, SuccessorGenerator
from scaleplan.planners.registry import PLANNERS, PlanResult
from scaleplan.planners.search import BuiltinPlanner, Searched, search_bits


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

    Each call is first searched on its *scope*: the problem from the call's state cut down to the objects its
    goal needs (the relevance closure of :func:`~scaleplan.graph.filtering.filter_problem` from the initial
    state, once per goal), every robot and what the chosen robots are at or hold. One job's filtered problem
    holds every goal's objects, and a put can take any of them to any destination, so its grounding grows
    with the square of the number of goals; a scope holds one goal's. A plan of the scope is a plan of the
    filtered problem (a subset of its objects, the same state); when the scope finds none, the call is
    searched on the whole filtered problem, grounded once.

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
        self._static = static_predicates(domain)
        self._full: _Grounding | None = None
        self._needed: dict[tuple[Literal, ...], frozenset[str] | None] = {}
        self._scopes: dict[tuple[frozenset[str], State], _Grounding] = {}

    def solve(self, state: State, robots: Collection[str], goal: Sequence[Literal]) -> PlanResult:
        engine = PLANNERS[self.planner]
        if not isinstance(engine, BuiltinPlanner):
            return solve_subtask(self.domain, self.problem, state, robots, self.all_robots, goal,
                                 planner=self.planner, timeout=self.timeout)
        return engine.solve_with(lambda deadline: self._search(engine, state, frozenset(robots), goal, deadline),
                                 timeout=self.timeout)

    def _search(self, engine: BuiltinPlanner, state: State, chosen: frozenset[str], goal: Sequence[Literal],
                deadline: float) -> Searched:
        scope = self._scope(state, chosen, tuple(goal), deadline)
        if scope is not None:
            found = scope.search(engine, state, chosen, goal, deadline)
            if found[0] is not None:
                return found
        if self._full is None:
            self._full = _Grounding(self.domain, self.problem, self.all_robots, self._static, deadline)
        return self._full.search(engine, state, chosen, goal, deadline)

    def _scope(self, state: State, chosen: frozenset[str], goal: tuple[Literal, ...],
               deadline: float) -> _Grounding | None:
        if goal not in self._needed:
            try:
                needed = filter_problem(self.domain, replace(self.problem, goal=goal), (), goal,
                                        mode="relevance").relevant_objects
            except InputError:  # a goal over objects the filtered problem does not have: the full search says so
                self._needed[goal] = None
            else:
                self._needed[goal] = frozenset(needed) | self.all_robots | {c.name for c in self.domain.constants}
        needed_objects = self._needed[goal]
        if needed_objects is None:
            return None
        keep = needed_objects | {x for a in state if a.args and a.args[0] in chosen for x in a.args}
        init = frozenset(a for a in state if all(x in keep for x in a.args))
        key = (frozenset(keep), init)
        if key not in self._scopes:
            objects = tuple(o for o in self.problem.objects if o.name in keep)
            scoped = Problem(self.problem.name, self.problem.domain_name, objects, init, goal)
            self._scopes[key] = _Grounding(self.domain, scoped, self.all_robots, self._static, deadline)
        return self._scopes[key]


class _Grounding:
    """One grounding of a problem, searched for many states, goals and robot sets (robots masked)."""

    def __init__(self, domain: Domain, problem: Problem, all_robots: frozenset[str], static: frozenset[str],
                 deadline: float) -> None:
        self.task = ground(domain, problem, deadline=deadline)
        reached = set(self.task.init)
        for op in self.task.operators:
            reached |= op.add
        self.reached = frozenset(reached)
        self.static = static
        self.robots_of = tuple(frozenset(a for a in op.action.args if a in all_robots) for op in self.task.operators)
        self.by_robots: dict[frozenset[str], _Encoded] = {}

    def search(self, engine: BuiltinPlanner, state: State, chosen: frozenset[str], goal: Sequence[Literal],
               deadline: float) -> Searched:
        full = self.task
        encoded = self.by_robots.get(chosen)
        if encoded is None:  # one encoding per set of robots; each call brings its own state and goal
            ops = tuple(op for op, used in zip(full.operators, self.robots_of, strict=True) if used <= chosen)
            bits = BitTask.encode(GroundTask(full.init, frozenset(), frozenset(), ops))
            encoded = self.by_robots[chosen] = _Encoded(bits, SuccessorGenerator(bits), RelaxedExploration(bits),
                                                        {atom: i for i, atom in enumerate(bits.fluents)})
        bits, successors, index = encoded.bits, encoded.successors, encoded.index
        pos, neg, impossible = split_goal(tuple(goal), full.init, self.reached, self.static)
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
