"""Replay a plan or a multi-robot schedule against the full domain and problem, and say what breaks, in words.

The validator is independent of the planners' grounding: it instantiates each
action schema with the plan's arguments and checks it against the full state
(static atoms included), so it also checks plans from Fast Downward, from a
language model, or from repair.

Parallel steps (:func:`validate_schedule`): the actions with the same time index
run together. Each must be applicable in the state *before* the step; one robot
does one action per step; two actions of a step may not share a non-robot object
argument (two robots may not hold or move the same object at once); and no action
may delete what another one of the same step needs or adds. Their effects are then
applied together.

Texts: ``describe(literal)`` renders a literal *as a fact* ("Fridge is closed" for
``(not (isopen fridge))``). The validator hands it what is actually true in the
state, i.e. the negation of each unmet precondition or goal literal. ``render(action)``
names an action for people; the default is ``pickupobject(apple_1)`` (robot left out).

>>> from scaleplan.pddl.model import ActionSchema, Atom, Domain, Literal, Predicate, Problem, TypedName
>>> push = ActionSchema("push", (TypedName("?r", "robot"), TypedName("?b")),
...     (Literal(Atom("free", ("?b",))),), add_effects=(Atom("moved", ("?b",)),))
>>> d = Domain("d", types=(("robot", "object"),),
...     predicates=(Predicate("free", (TypedName("?b"),)), Predicate("moved", (TypedName("?b"),))), actions=(push,))
>>> p = Problem("p", "d", (TypedName("r1", "robot"), TypedName("box")), goal=(Literal(Atom("moved", ("box",))),))
>>> validate_plan(d, p, [GroundAction("push", ("r1", "box"))]).message
'step 0: r1 cannot push(box): (free box) is false'
"""

from __future__ import annotations

import enum
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass

from scaleplan.pddl.ground import GroundAction, GroundEffects, instantiate
from scaleplan.pddl.model import EQUALITY, ActionSchema, Atom, Domain, Literal, Problem
from scaleplan.planners.grounding import objects_of

Describe = Callable[[Literal], str]
RobotOf = Callable[[GroundAction], "str | None"]


class ValidationStatus(enum.Enum):
    VALID = "valid"
    UNKNOWN_ACTION = "unknown action"
    BAD_ARGUMENTS = "bad arguments"  # wrong arity, unknown object, wrong type, negative time
    PRECONDITION = "precondition unmet"
    CONFLICT = "parallel conflict"
    GOAL_UNMET = "goal unmet"


@dataclass(frozen=True)
class ValidationResult:
    """The outcome of a replay.

    ``failed_index`` is the plan position (or the schedule's time index) of the first failing step; ``unmet``
    the preconditions it lacks; ``goal_unmet`` the goal literals false in ``state``, the state reached (before
    the failing step, or at the end).
    """

    valid: bool
    failed_index: int | None
    failed_action: GroundAction | None
    unmet: tuple[Literal, ...]
    message: str
    goal_unmet: tuple[Literal, ...]
    status: ValidationStatus = ValidationStatus.VALID
    state: frozenset[Atom] = frozenset()

    def __post_init__(self) -> None:
        if self.valid != (self.status is ValidationStatus.VALID):
            raise ValueError(f"valid={self.valid} contradicts status {self.status.value}")


def typed_robots(domain: Domain, problem: Problem) -> frozenset[str]:
    """Objects whose type is ``robot`` or a subtype of it."""
    return frozenset(o for o, t in objects_of(domain, problem).items() if domain.is_subtype(t, "robot"))


def robot_arguments(domain: Domain, problem: Problem) -> RobotOf:
    """The default ``robot_of``: an action's first argument whose type is ``robot`` (or a subtype), else None."""
    robots = typed_robots(domain, problem)

    def robot_of(action: GroundAction) -> str | None:
        return next((a for a in (x.lower() for x in action.args) if a in robots), None)

    return robot_of


class _Replay:
    def __init__(self, domain: Domain, problem: Problem, robot_of: RobotOf, describe: Describe | None,
                 render: Callable[[GroundAction], str] | None, share_actions: frozenset[str] = frozenset(),
                 share_objects: frozenset[str] = frozenset()) -> None:
        self.share_actions = frozenset(name.lower() for name in share_actions)
        self.share_objects = frozenset(name.lower() for name in share_objects)
        self.domain = domain
        self.problem = problem
        self.typed = objects_of(domain, problem)
        self.robot_of = robot_of
        self.describe = describe
        self.render = render
        self.state = frozenset(problem.init)

    # -- words -------------------------------------------------------------------------------------------
    def who(self, action: GroundAction) -> str:
        robot = self.robot_of(action)
        if self.render is not None:
            text = self.render(action)
        else:
            shown = [a for a in action.args if a.lower() != robot]
            text = f"{action.name}({', '.join(shown)})"
        return f"{robot} cannot {text}" if robot else f"cannot {text}"

    def fact(self, unmet: Literal) -> str:
        """What is true instead of ``unmet``, in words."""
        if unmet.atom.predicate == EQUALITY:
            a, b = unmet.atom.args
            return f"{a} and {b} are different objects" if unmet.positive else f"{a} and {b} are the same object"
        actual = Literal(unmet.atom, not unmet.positive)
        if self.describe is not None:
            return self.describe(actual)
        return f"{unmet.atom} is false" if unmet.positive else f"{unmet.atom} is true"

    # -- checks ------------------------------------------------------------------------------------------
    def resolve(self, action: GroundAction) -> tuple[ActionSchema | None, str, ValidationStatus]:
        """The schema of ``action`` or (None, what is wrong, status)."""
        try:
            schema = self.domain.action(action.name)
        except KeyError:
            known = ", ".join(a.name for a in self.domain.actions)
            return None, f"unknown action {action.name!r} (the domain has: {known})", ValidationStatus.UNKNOWN_ACTION
        if len(action.args) != len(schema.parameters):
            return None, (f"{action} has {len(action.args)} arguments, {schema.name} takes "
                          f"{len(schema.parameters)} ({' '.join(str(p) for p in schema.parameters)})"), \
                ValidationStatus.BAD_ARGUMENTS
        for value, param in zip(action.args, schema.parameters, strict=True):
            obj = value.lower()
            if obj not in self.typed:
                return None, f"{action} names unknown object {value!r}", ValidationStatus.BAD_ARGUMENTS
            if not self.domain.is_subtype(self.typed[obj], param.type):
                return None, (f"{action}: {value} is a {self.typed[obj]}, but {param.name} of {schema.name} "
                              f"must be a {param.type}"), ValidationStatus.BAD_ARGUMENTS
        return schema, "", ValidationStatus.VALID

    def holds(self, lit: Literal) -> bool:
        if lit.atom.predicate == EQUALITY:
            return (lit.atom.args[0] == lit.atom.args[1]) == lit.positive
        return (lit.atom in self.state) == lit.positive

    def goal_unmet(self) -> tuple[Literal, ...]:
        return tuple(lit for lit in self.problem.goal if not self.holds(lit))

    def fail(self, index: int, action: GroundAction | None, status: ValidationStatus, text: str,
             unmet: tuple[Literal, ...] = ()) -> ValidationResult:
        return ValidationResult(False, index, action, unmet, f"step {index}: {text}", self.goal_unmet(), status,
                                self.state)

    def step(self, index: int, actions: Sequence[GroundAction], robots: frozenset[str]) -> ValidationResult | None:
        """Apply one (parallel) step; a failed result, or None when it went through."""
        effects: list[tuple[GroundAction, GroundEffects]] = []
        for action in actions:
            schema, problem, status = self.resolve(action)
            if schema is None:
                return self.fail(index, action, status, problem)
            effects.append((action, instantiate(schema, [a.lower() for a in action.args])))
        conflict = self.conflict(index, effects, robots)
        if conflict is not None:
            return conflict
        for action, ground in effects:
            unmet = tuple(lit for lit in ground.preconditions if not self.holds(lit))
            if unmet:
                reasons = "; ".join(self.fact(lit) for lit in unmet)
                return self.fail(index, action, ValidationStatus.PRECONDITION, f"{self.who(action)}: {reasons}", unmet)
        deleted = set().union(*(g.delete for _, g in effects))
        added = set().union(*(g.add for _, g in effects))
        self.state = frozenset((self.state - deleted) | added)
        return None

    def conflict(self, index: int, effects: list[tuple[GroundAction, GroundEffects]],
                 robots: frozenset[str]) -> ValidationResult | None:
        for i, (a, ground_a) in enumerate(effects):
            robot_a = self.robot_of(a)
            for b, ground_b in effects[i + 1:]:
                robot_b = self.robot_of(b)
                if robot_a is not None and robot_a == robot_b:
                    return self.fail(index, b, ValidationStatus.CONFLICT,
                                     f"{robot_a} is given two actions at once: {a} and {b}")
                shared = sorted({x.lower() for x in a.args} & {x.lower() for x in b.args} - robots - self.share_objects)
                if shared and not {a.name.lower(), b.name.lower()} & self.share_actions:
                    return self.fail(index, b, ValidationStatus.CONFLICT,
                                     f"{a} and {b} use {', '.join(shared)} at the same time")
                for (x, ground_x), (y, ground_y) in (((a, ground_a), (b, ground_b)), ((b, ground_b), (a, ground_a))):
                    clash = _interference(ground_x, ground_y)
                    if clash is not None:
                        return self.fail(index, b, ValidationStatus.CONFLICT,
                                         f"{y} and {x} interfere: {y} changes {clash}, which {x} relies on")
        return None

    def finish(self, steps: int) -> ValidationResult:
        unmet = self.goal_unmet()
        if unmet:
            reasons = "; ".join(self.fact(lit) for lit in unmet)
            return ValidationResult(False, None, None, (), f"goal not reached after {steps} steps: {reasons}", unmet,
                                    ValidationStatus.GOAL_UNMET, self.state)
        return ValidationResult(True, None, None, (), f"valid: {steps} steps reach the goal", (),
                                ValidationStatus.VALID, self.state)


def _interference(this: GroundEffects, other: GroundEffects) -> Atom | None:
    """An atom the other action deletes that this one needs or adds, or adds that this one needs false."""
    needed = {lit.atom for lit in this.preconditions if lit.positive} | this.add
    clash = sorted(other.delete & needed) or sorted({lit.atom for lit in this.preconditions if not lit.positive}
                                                     & other.add)
    return clash[0] if clash else None


def validate_plan(domain: Domain, problem: Problem, plan: Sequence[GroundAction], describe: Describe | None = None,
                  *, robot_of: RobotOf | None = None,
                  render: Callable[[GroundAction], str] | None = None) -> ValidationResult:
    """Replay a sequential plan from the initial state; the first failing step, or the unmet goal literals."""
    replay = _Replay(domain, problem, robot_of or robot_arguments(domain, problem), describe, render)
    for index, action in enumerate(plan):
        failed = replay.step(index, (action,), frozenset())
        if failed is not None:
            return failed
    return replay.finish(len(plan))


def validate_schedule(domain: Domain, problem: Problem, timed: Sequence[tuple[int, GroundAction]],
                      robot_of: RobotOf, describe: Describe | None = None, *,
                      render: Callable[[GroundAction], str] | None = None,
                      share_actions: Collection[str] = (), share_objects: Collection[str] = ()) -> ValidationResult:
    """Replay time-indexed ground actions; those with the same time index run in parallel (see the module doc).

    Objects that are robots (``robot_of`` of any action, or typed ``robot``) may be shared within a step, and
    so may the objects in ``share_objects`` (a domain's bookkeeping objects, e.g. the household domain's kinds
    and mass classes, which two robots picking up two apples both name); every other shared argument is a
    conflict, unless one of the two actions is named in ``share_actions`` (e.g. ``{"gotoobject"}``: going to
    an object neither holds nor moves it). Interference (one action deleting what the other needs or adds)
    is a conflict regardless.
    """
    replay = _Replay(domain, problem, robot_of, describe, render, frozenset(share_actions), frozenset(share_objects))
    for time, action in timed:
        if time < 0:
            return replay.fail(time, action, ValidationStatus.BAD_ARGUMENTS, f"{action} has negative time {time}")
    named = {robot_of(a) for _, a in timed}
    robots = typed_robots(domain, problem) | {r.lower() for r in named if r}
    times = sorted({t for t, _ in timed})
    for time in times:
        failed = replay.step(time, [a for t, a in timed if t == time], robots)
        if failed is not None:
            return failed
    return replay.finish(len(times))
