"""The propose stage with a model (Scale-Plan §III-A): terminal actions and goals from shallow reasoning.

The model sees the instruction, the skills (with what their arguments mean) and the
scene's object TYPES only - never the object list. Its answer is checked: skills the
domain has, the right number of arguments, types the scene has, and what AI2-THOR's
object types allow (placements, states; :mod:`~scaleplan.pipeline.prompted.cross_check`).
The offline reasoner reads the same instruction; types or household needs it finds that
the answer leaves out become hints, shown once in the repair or review round. The checks
that fired are the Proposal's notes (``propose check: ...``, ``propose hint: ...``).

>>> from scaleplan.domains import load_domain
>>> from scaleplan.llm import CallLog
>>> from scaleplan.llm.scripted import ScriptedModel
>>> from scaleplan.world.library import load_scene
>>> answer = {"terminal_actions": [{"skill": "SwitchOff", "args": ["LightSwitch"], "after": []}],
...           "goals": [{"name": "LightSwitch", "contains": [], "state": "OFF"}], "ungrounded": []}
>>> proposal = propose(ScriptedModel([answer]), CallLog(), "Turn off the light", load_domain("household"),
...                    load_scene("kitchen"))
>>> [str(a) for a in proposal.terminal_actions], [str(g) for g in proposal.goals]
(['SwitchOff(LightSwitch)'], ['LightSwitch is OFF'])
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from scaleplan.llm import AskResult, AskStatus, CallLog, ChatModel, ask, thaw
from scaleplan.llm.schema import validate
from scaleplan.pddl.model import Domain
from scaleplan.pipeline.outcome import FailureReason, Proposal, Stage, StageFailure
from scaleplan.pipeline.prompted.checks import canonical_skill, scene_type, skill_errors, type_errors
from scaleplan.pipeline.prompted.cross_check import OfflineReading, coverage_hints, fired, read_offline, world_errors
from scaleplan.pipeline.prompted.render import object_types_text, skills_of, skills_text
from scaleplan.pipeline.prompted.templates import load_template
from scaleplan.task import GoalEntry, GoalState, TerminalAction
from scaleplan.world.scene import Scene

TEMPLATE = "propose"


def propose_request_values(instruction: str, domain: Domain, scene: Scene) -> dict[str, str]:
    return {"instruction": instruction, "skills": skills_text(skills_of(domain)),
            "object_types": object_types_text(scene)}


def check_proposal(answer: Mapping[str, Any], domain: Domain, scene: Scene, *, force_action: bool = True) -> list[str]:
    """Skills exist in the domain, the arity fits, every argument and goal type is in the scene, and AI2-THOR
    allows the placements and states asked for."""
    skills = skills_of(domain)
    errors: list[str] = []
    count = len(answer["terminal_actions"])
    for i, action in enumerate(answer["terminal_actions"]):
        where = f"terminal_actions[{i}]"
        args = tuple(action["args"])
        bad_after = [int(b) for b in action["after"] if not 0 <= int(b) < count or int(b) == i]
        if bad_after:
            errors.append(f"{where}: after {bad_after} names no other terminal action (positions 0 to {count - 1})")
        found = skill_errors(where, action["skill"], skills, args)
        if not found:
            for arg in args:
                found += type_errors(where, arg, scene)
        errors += found
    for i, goal in enumerate(answer["goals"]):
        where = f"goals[{i}]"
        errors += type_errors(where, goal["name"], scene)
        for item in goal["contains"]:
            errors += type_errors(where, item, scene)
    return errors + world_errors(answer, scene, force_action=force_action)


def to_proposal(answer: Mapping[str, Any], scene: Scene, notes: tuple[str, ...] = ()) -> Proposal:
    """A checked answer as a Proposal, with canonical skill and type names."""
    def canonical(arg: str) -> str:
        return scene_type(scene, arg) or arg

    actions = []
    for action in answer["terminal_actions"]:
        skill = canonical_skill(action["skill"])
        assert skill is not None  # checked
        actions.append(TerminalAction(skill, tuple(canonical(a) for a in action["args"])))
    goals = tuple(
        GoalEntry(canonical(g["name"]), tuple(canonical(c) for c in g["contains"]),
                  GoalState(g["state"]) if g["state"] is not None else None)
        for g in answer["goals"]
    )
    after = tuple(tuple(sorted({int(b) for b in a["after"]})) for a in answer["terminal_actions"])
    return Proposal(goals, tuple(actions), tuple(str(w) for w in answer["ungrounded"]),
                    after if any(after) else (), notes=notes)


def propose(model: ChatModel, log: CallLog, instruction: str, domain: Domain, scene: Scene, *,
            force_action: bool = True, reading: OfflineReading | None = None) -> Proposal | StageFailure:
    """Terminal actions (skill + type args) and goal entries, or a StageFailure naming the errors.

    ``reading`` is the offline reading the hints compare against (default: read now).
    """
    template = load_template(TEMPLATE)
    request = template.request(propose_request_values(instruction, domain, scene))
    offline = read_offline(instruction, scene) if reading is None else reading
    result = ask(model, request, lambda a: check_proposal(a, domain, scene, force_action=force_action),
                 stage=Stage.PROPOSE.value, log=log, hints=lambda a: coverage_hints(a, offline))
    notes = (*fired("check", result.first_errors), *fired("hint", result.hints))
    if result.review_failure:
        notes += (f"propose: the review round got no answer ({result.review_failure}); the first answer stands",)
    if offline.unavailable:
        notes += (f"propose: no offline cross-check ({offline.unavailable})",)
    if not result.ok:
        return StageFailure(Stage.PROPOSE, result.message(), reason=_impossible(result, domain, scene, force_action))
    if result.status is not AskStatus.OK:
        notes += (f"propose: the model's answer was {result.status.value}",)
    return to_proposal(result.value, scene, notes)


def _impossible(result: AskResult, domain: Domain, scene: Scene, force_action: bool) -> FailureReason | None:
    """IMPOSSIBLE_IN_SIMULATOR when the last answer is wrong only in what AI2-THOR allows ("slice the plate":
    the model read it right, the simulator forbids it)."""
    last = result.answers[-1] if result.answers else None
    if last is None or not last.parsed or validate(last.value, load_template(TEMPLATE).schema):
        return None
    value = thaw(last.value)
    world = world_errors(value, scene, force_action=force_action)
    if world and check_proposal(value, domain, scene, force_action=force_action) == world:
        return FailureReason.IMPOSSIBLE_IN_SIMULATOR
    return None
