"""Put each robot's navigation where it is used.

In the household domain ``(at ?r ?o)`` means "r has gone to o" and is never undone
(undoing it would need the robot's previous place, a quadratic grounding), so a
planner may send a robot to the knife, then to the tomato, and only then pick up the
knife. That plan is valid, but it is not what a robot should do. This pass drops a
sub-plan's GoToObject actions and puts one back right before each action that needs
the robot at an object it is not at now (its last destination). The result is valid
whenever the input was: GoToObject can always be repeated, and every ``at``
precondition is re-established just before it is needed.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Domain

NAVIGATION_ACTION = "gotoobject"
LOCATION_PREDICATE = "at"


def _needed_places(domain: Domain, action: GroundAction) -> list[tuple[str, str]]:
    """(robot, object) pairs the action needs ``(at robot object)`` for, in precondition order."""
    schema = domain.action(action.name)
    binding = {p.name: a for p, a in zip(schema.parameters, action.args, strict=True)}
    return [
        (binding.get(lit.atom.args[0], lit.atom.args[0]), binding.get(lit.atom.args[1], lit.atom.args[1]))
        for lit in schema.preconditions
        if lit.positive and lit.atom.predicate == LOCATION_PREDICATE and len(lit.atom.args) == 2
    ]


def place_navigation(domain: Domain, plan: Sequence[GroundAction],
                     start: Mapping[str, str | None] | None = None) -> tuple[tuple[GroundAction, ...], dict[str, str]]:
    """The plan with GoToObject moved next to its use, and where each robot ends up.

    ``start`` gives each robot's place before the plan (None or absent: unknown, so it goes first).
    """
    where: dict[str, str | None] = dict(start or {})
    out: list[GroundAction] = []
    for action in plan:
        if action.name == NAVIGATION_ACTION:
            continue
        for robot, place in _needed_places(domain, action):
            if where.get(robot) != place:
                out.append(GroundAction(NAVIGATION_ACTION, (robot, place)))
                where[robot] = place
        out.append(action)
    return tuple(out), {r: p for r, p in where.items() if p is not None}


def last_places(actions: Sequence[GroundAction]) -> dict[str, str]:
    """Each robot's last GoToObject destination in ``actions`` (in order)."""
    return {a.args[0]: a.args[1] for a in actions if a.name == NAVIGATION_ACTION and len(a.args) == 2}
