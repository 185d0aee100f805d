"""Filter (paper §III-A.1): ground the proposal in the scene and keep what its terminal actions need.

Grounding turns type arguments into scene instances (the household domain's rule)
and derives the PDDL goal (:func:`final_goal`). Entries the domain cannot express are
reported, not silently dropped.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from scaleplan.domains import household
from scaleplan.domains.household import HouseholdProblem
from scaleplan.errors import InputError
from scaleplan.graph.filtering import FilteredProblem, filter_problem
from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Domain, Literal, TypedName
from scaleplan.pddl.model import Problem as PDDLProblem
from scaleplan.pipeline.outcome import Proposal
from scaleplan.robots import Team
from scaleplan.world.scene import Scene

PLACE_PREDICATE = "in"  # the household domain's (in ?o ?p): an object is directly in one place


@dataclass(frozen=True)
class GroundedTask:
    """The proposal over PDDL objects: the full problem (with goal), terminal actions, per-action goals."""

    hp: HouseholdProblem
    terminal: tuple[GroundAction, ...]
    action_goals: tuple[tuple[Literal, ...], ...]
    entry_goals: tuple[Literal, ...]
    sources: tuple[int, ...] = ()
    """Per terminal action, its index in the proposal's terminal actions (some may not have grounded)."""
    notes: tuple[str, ...] = ()

    @property
    def goal(self) -> tuple[Literal, ...]:
        return self.hp.problem.goal


def ground_proposal(proposal: Proposal, scene: Scene, team: Team, *, force_action: bool = True,
                    scoped: bool = True) -> GroundedTask:
    """Raises InputError (naming the action or entry) when nothing of the proposal can be grounded.

    ``scoped`` limits PutObject to the destinations the task can need (:func:`household.scoped_to_task`):
    right when a planner writes every sub-plan; a model's plan may stage objects anywhere, so the model
    path passes False.
    """
    hp = household.problem_from_scene(scene, team, force_action=force_action)
    terminal: list[GroundAction] = []
    action_goals: list[tuple[Literal, ...]] = []
    notes: list[str] = []
    sources: list[int] = []
    for index, action in enumerate(proposal.terminal_actions):
        try:
            ground = household.ground_terminal_action(hp, scene, action)
        except InputError as exc:
            notes.append(f"left out {action}: {exc}")
            continue
        terminal.append(ground)
        sources.append(index)
        action_goals.append(household.goal_for(hp, [ground]))
    entry_goals: list[Literal] = []
    for entry in proposal.goals:
        try:
            entry_goals += household.goal_from_entries(hp, scene, [entry])
        except InputError as exc:
            notes.append(f"goal '{entry}' is not expressible in the domain: {exc}")
    if not terminal and not entry_goals:
        reasons = "; ".join(notes or ["no goals"])
        raise InputError(f"nothing in the instruction could be grounded in the scene: {reasons}")
    hp = household.with_goal(hp, final_goal(entry_goals, action_goals))
    if scoped:
        named = {a for action in terminal for a in action.args}
        named |= {a for literals in (*action_goals, entry_goals, hp.problem.goal) for lit in literals
                  for a in lit.atom.args}
        hp = household.scoped_to_task(hp, named)
    return GroundedTask(hp, tuple(terminal), tuple(action_goals), tuple(entry_goals), tuple(sources), tuple(notes))


def final_goal(entry_goals: Sequence[Literal], action_goals: Sequence[Sequence[Literal]]) -> tuple[Literal, ...]:
    """What must hold at the end.

    The goal entries say the final state; terminal actions may be means to it ("cook the
    potato and put it in the fridge" passes through the microwave), so their effects are
    the goal only when no entry could be grounded. Later literals override earlier ones,
    and a later place of an object replaces an earlier one (an object is in one place).
    """
    chosen: dict[Literal, None] = {}
    sources = [entry_goals] if entry_goals else list(action_goals)
    for literals in sources:
        for lit in literals:
            chosen.pop(Literal(lit.atom, not lit.positive), None)
            if lit.positive and lit.atom.predicate == PLACE_PREDICATE:
                for old in [g for g in chosen if g.positive and g.atom.predicate == PLACE_PREDICATE
                            and g.atom.args[0] == lit.atom.args[0]]:
                    chosen.pop(old)
            chosen[lit] = None
    return tuple(chosen)


def filter_task(domain: Domain, task: GroundedTask, *, mode: str = "graph") -> FilteredProblem:
    """The actions and objects the terminal actions and the goal need (``mode``: graph or relevance)."""
    return filter_problem(domain, task.hp.problem, task.terminal, task.goal, mode=mode)


def unfiltered(domain: Domain, task: GroundedTask) -> FilteredProblem:
    """No filtering (ablation "no-ef"): the whole problem, in the same wrapper."""
    problem = task.hp.problem
    objects = tuple(o.name for o in problem.objects)
    return FilteredProblem(domain, problem, tuple(a.name for a in domain.actions), objects,
                           full_action_count=len(domain.actions), full_object_count=len(objects), mode="none")


def keep_objects(domain: Domain, task: GroundedTask, objects: frozenset[str]) -> FilteredProblem:
    """The problem cut down to ``objects`` (plus robots and the domain's bookkeeping objects), all actions kept.

    For the ablation "llm-sf", where a model, not the action graph, says what is relevant.
    """
    problem = task.hp.problem
    keep = set(objects) | set(household.shared_objects(task.hp))
    keep |= {o.name for o in problem.objects if o.type == "robot"}
    keep |= {a for lit in problem.goal for a in lit.atom.args}
    kept: tuple[TypedName, ...] = tuple(o for o in problem.objects if o.name in keep)
    init = frozenset(a for a in problem.init if all(x in keep for x in a.args))
    sub = PDDLProblem(problem.name, problem.domain_name, kept, init, problem.goal)
    names = tuple(sorted(o.name for o in kept))
    return FilteredProblem(domain, sub, tuple(a.name for a in domain.actions), names,
                           full_action_count=len(domain.actions), full_object_count=len(problem.objects))
