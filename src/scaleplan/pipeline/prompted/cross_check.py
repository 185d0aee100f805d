"""Cross-checks of a model's proposal: what AI2-THOR forbids (errors) and what the offline reading adds (hints).

Two kinds of finding, kept apart on purpose:

- **World errors** (:func:`world_errors`) come from the object-type table
  (:mod:`scaleplan.world.knowledge`): a placement AI2-THOR's receptacle rules refuse, a state the
  type cannot have, a skill the type does not support. No reading of the instruction makes these
  possible, so they go into the repair round as errors that must be fixed, each with what to do
  instead ("a Potato cannot go on a StoveBurner: put it in a Pan or Pot on the StoveBurner").
- **Coverage hints** (:func:`coverage_hints`) come from the offline reasoner's reading of the same
  instruction (:func:`scaleplan.reasoner.interpret`, and the household needs of
  :func:`scaleplan.reasoner.commonsense.read_needs`): object types the reading names that the
  answer leaves out entirely, and parts the reading found beyond the simulator while the answer
  lists nothing as ungrounded. The offline reader is the weaker reader, so these are shown once,
  never required: the model may be right.

Nothing the model returns is executed: its names are only looked up in the type table.

>>> from scaleplan.world.library import load_scene
>>> kitchen = load_scene("kitchen")
>>> answer = {"terminal_actions": [{"skill": "PutObject", "args": ["Potato", "StoveBurner"], "after": []}],
...           "goals": [{"name": "StoveBurner", "contains": ["Potato"], "state": None}], "ungrounded": []}
>>> world_errors(answer, kitchen, force_action=True)[0]
'terminal_actions[0]: a Potato cannot go on a StoveBurner: put it in a Pan or Pot on the StoveBurner'
>>> reading = OfflineReading(goals=("LightSwitch is OFF",), types=(("LightSwitch", "LightSwitch is OFF"),))
>>> coverage_hints(answer, reading)
['the instruction also mentions LightSwitch (offline reading: LightSwitch is OFF); include it if it is asked for']
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any

from scaleplan.errors import ScaleplanError
from scaleplan.task import GoalEntry, GoalState
from scaleplan.world import knowledge
from scaleplan.world.scene import Scene

#: The shell a basin belongs to, and the burner a knob works: one object for "was it mentioned".
_SAME_THING = {"SinkBasin": "Sink", "BathtubBasin": "Bathtub", "StoveKnob": "StoveBurner"}

#: Receptacles things go ON rather than in (only for the wording of an error).
_SURFACES = frozenset({"StoveBurner", "CounterTop", "DiningTable", "CoffeeTable", "SideTable", "Desk", "Shelf",
                       "Bed", "Sofa", "ArmChair", "Chair", "Floor", "TowelHolder", "HandTowelHolder",
                       "ToiletPaperHanger", "Dresser", "TVStand", "Ottoman", "Stool"})

#: A goal state -> the capability it needs (an ObjectType field) and what to say when the type lacks it.
#: HOT and COLD are left to planning: whether something can be heated depends on the scene's appliances.
#: CLEANED too: washing under a running faucet counts for any type that fits in a basin (the benchmarks wash
#: Lettuce and Knife, which are not dirtyable).
_STATE_NEEDS: Mapping[GoalState, tuple[str, str]] = {
    GoalState.ON: ("toggleable", "cannot be switched on or off"),
    GoalState.OFF: ("toggleable", "cannot be switched on or off"),
    GoalState.OPENED: ("openable", "cannot be opened or closed"),
    GoalState.CLOSED: ("openable", "cannot be opened or closed"),
    GoalState.SLICED: ("sliceable", "cannot be sliced"),
    GoalState.COOKED: ("cookable", "cannot be cooked"),
    GoalState.FILLED: ("can_fill_with_liquid", "cannot be filled with liquid"),
    GoalState.BROKEN: ("breakable", "cannot break"),
    GoalState.PICKED: ("pickupable", "cannot be picked up"),
    GoalState.EMPTY: ("receptacle", "holds nothing, so it cannot be emptied"),
}

#: A one-object skill -> the capability its object needs (GoToObject, PickupObject are checked elsewhere).
_SKILL_NEEDS: Mapping[str, GoalState] = {
    "OpenObject": GoalState.OPENED, "CloseObject": GoalState.CLOSED, "SwitchOn": GoalState.ON,
    "SwitchOff": GoalState.OFF, "SliceObject": GoalState.SLICED, "BreakObject": GoalState.BROKEN,
}


def _type(name: object) -> str | None:
    return knowledge.canonical_type(str(name).strip())


def _article(name: str) -> str:
    return "an" if name[:1].lower() in "aeiou" else "a"


def placement_error(held: str, receptacle: str, scene: Scene, *, force_action: bool) -> str | None:
    """Why AI2-THOR refuses to put ``held`` in/on ``receptacle``, with what to do instead; None when it allows it."""
    if any(knowledge.can_place(f.name, receptacle, force=force_action) for f in _forms(held)):
        return None
    target = receptacle
    prep = "on" if target in _SURFACES else "in"
    refused = f"{_article(held)} {held} cannot go {prep} {_article(target)} {target}"
    if not knowledge.is_receptacle_type(target):
        return f"{_article(target)} {target} holds nothing: nothing can be put in or on it"
    if not knowledge.object_type(held).pickupable:
        return f"{held} cannot be picked up, so it cannot be put {prep} {_article(target)} {target}"
    if target in knowledge.SPECIFIC_RECEPTACLES:
        takes = sorted(knowledge.SPECIFIC_RECEPTACLES[target])
        carriers = [c for c in takes if knowledge.can_place(held, c, force=force_action)]
        if carriers:
            return f"{refused}: put it in {_article(carriers[0])} {' or '.join(carriers)} on the {target}"
        return f"{refused}: {_article(target)} {target} takes only {', '.join(takes)}"
    allowed = sorted(r for r in knowledge.object_type(held).receptacles if scene.of_type(r))
    where = f": here it can go in or on {', '.join(allowed)}" if allowed else ""
    return f"{refused} (AI2-THOR's placement rules){where}"


def _forms(type_name: str) -> tuple[knowledge.ObjectType, ...]:
    """A type and the pieces it is or becomes: goals write "Bread" in a Toaster for its slice, "Egg" cooked for
    the cracked egg."""
    info = knowledge.object_type(type_name)
    names = (info.name, info.base_type, info.sliced_type, info.broken_type)
    return tuple(knowledge.object_type(n) for n in dict.fromkeys(n for n in names if n))


def state_error(type_name: str, state: GoalState) -> str | None:
    """Why a type can never be in ``state`` (from its capability flags, or its pieces'); None when it can."""
    need = _STATE_NEEDS.get(state)
    if need is None:
        return None
    if state in (GoalState.ON, GoalState.OFF) and knowledge.object_type(type_name).name == "StoveBurner":
        return None  # switched through its StoveKnob
    field, why = need
    return None if any(getattr(f, field) for f in _forms(type_name)) else f"{type_name} {why}"


def _carried(held: str, receptacle: str, contents: list[str], force_action: bool) -> bool:
    """Goal containment is recursive: "the StoveBurner contains the Pot and the Potato" is the potato in the pot."""
    return any(c != held and knowledge.can_place(held, c, force=force_action)
               and knowledge.can_place(c, receptacle, force=force_action) for c in contents)


def world_errors(answer: Mapping[str, Any], scene: Scene, *, force_action: bool) -> list[str]:
    """Placements, states and skills AI2-THOR forbids in a schema-valid propose answer (types it knows only)."""
    errors: list[str] = []
    for i, action in enumerate(answer["terminal_actions"]):
        where = f"terminal_actions[{i}]"
        skill = str(action["skill"]).strip()
        types = [_type(a) for a in action["args"]]
        if None in types:
            continue  # an unknown type is already an error of check_proposal
        if skill.lower() == "putobject" and len(types) == 2:
            found = placement_error(str(types[0]), str(types[1]), scene, force_action=force_action)
        elif len(types) == 1 and skill.lower() in {s.lower() for s in _SKILL_NEEDS}:
            state = next(v for k, v in _SKILL_NEEDS.items() if k.lower() == skill.lower())
            found = state_error(str(types[0]), state)
        else:
            found = None
        if found:
            errors.append(f"{where}: {found}")
    for i, goal in enumerate(answer["goals"]):
        where = f"goals[{i}]"
        name = _type(goal["name"])
        if name is None:
            continue
        contents = [t for t in (_type(item) for item in goal["contains"]) if t is not None]
        for held in contents:
            found = placement_error(held, name, scene, force_action=force_action)
            if found and not _carried(held, name, contents, force_action):
                errors.append(f"{where}: {found}")
        state = goal["state"]
        if state is not None and state in GoalState.__members__:
            found = state_error(name, GoalState(state))
            if found:
                errors.append(f"{where}: {found}")
    return errors


# ------------------------------------------------------------------------------------------- coverage


@dataclass(frozen=True)
class OfflineReading:
    """What the offline reasoner reads in the instruction, reduced to what the hints compare.

    ``types`` pairs each object type the reading names with the goal (in words) that names it;
    ``needs`` pairs a household need with its cues and its goals in words; ``beyond`` lists the parts
    the reading found beyond the simulator.
    """

    goals: tuple[str, ...] = ()
    types: tuple[tuple[str, str], ...] = ()
    needs: tuple[tuple[str, str, tuple[str, ...], tuple[str, ...]], ...] = ()  # (need, cues, goals, types)
    beyond: tuple[str, ...] = ()
    unavailable: str = ""  # why there is no reading (the offline reader could not run)


def _same_thing(type_name: str) -> str:
    base = knowledge.base_type(type_name)
    return _SAME_THING.get(base, base)


def _entry_types(entry: GoalEntry) -> tuple[str, ...]:
    return tuple(dict.fromkeys(t for t in (entry.name, *entry.contains) if knowledge.canonical_type(t)))


def read_offline(instruction: str, scene: Scene) -> OfflineReading:
    """The offline reading of ``instruction`` in ``scene``; an empty reading saying why when it cannot be made."""
    from scaleplan.reasoner import interpret
    from scaleplan.reasoner.commonsense import read_needs

    try:
        reading = interpret(instruction, scene)
        needs = read_needs(instruction, scene)
    except ScaleplanError as exc:  # e.g. the parser model is not installed
        return OfflineReading(unavailable=str(exc))
    from_needs = {g for n in needs for g in n.goals}
    types: dict[str, str] = {}
    for goal in reading.goals:
        if goal in from_needs:
            continue
        for t in _entry_types(goal):
            types.setdefault(t, str(goal))
    # the terminal actions say how (a pan on the burner), which the model may choose differently: only without goals
    for action in () if reading.goals else reading.terminal_actions:
        for t in action.args:
            if knowledge.canonical_type(t):
                types.setdefault(t, str(action))
    need_rows = tuple(
        (n.need, ", ".join(n.cues), tuple(str(g) for g in n.goals),
         tuple(dict.fromkeys(t for g in n.goals for t in _entry_types(g))))
        for n in needs if n.goals
    )
    return OfflineReading(tuple(str(g) for g in reading.goals), tuple(types.items()), need_rows,
                          tuple(reading.beyond_the_simulator))


def answer_types(answer: Mapping[str, Any]) -> frozenset[str]:
    """Every object type a propose answer names, as the thing it is (a slice is its fruit, a basin its sink)."""
    names: list[object] = [a for action in answer["terminal_actions"] for a in action["args"]]
    for goal in answer["goals"]:
        names += [goal["name"], *goal["contains"]]
    return frozenset(_same_thing(t) for t in (_type(n) for n in names) if t is not None)


def coverage_hints(answer: Mapping[str, Any], reading: OfflineReading) -> list[str]:
    """What the offline reading names and the answer leaves out entirely, as hints (never errors)."""
    named = answer_types(answer)
    said_ungrounded = bool(answer["ungrounded"])
    hints: list[str] = []
    missing: dict[str, list[str]] = {}
    for type_name, goal in reading.types:
        if _same_thing(type_name) not in named:
            missing.setdefault(type_name, []).append(goal)
    for type_name, goals in missing.items():
        hints.append(f"the instruction also mentions {type_name} (offline reading: {'; '.join(goals)}); "
                     "include it if it is asked for")
    for need, cues, need_goals, types in reading.needs:
        if types and not any(_same_thing(t) in named for t in types):
            hints.append(f"the instruction reads as the household need '{need}' (words: {cues}); household "
                         f"knowledge would ground it as {'; '.join(need_goals)}; include these if they are wished")
    if reading.beyond and not said_ungrounded:
        hints.append(f"the offline reading finds a part AI2-THOR cannot do ({'; '.join(reading.beyond)}); if so, "
                     "leave it out of the goals and list its words in ungrounded")
    return hints


def fired(kind: str, findings: Iterable[str]) -> tuple[str, ...]:
    """Notes naming the checks that fired (``"propose check: ..."``), for the Proposal and the JSON."""
    return tuple(f"propose {kind}: {f}" for f in findings)
