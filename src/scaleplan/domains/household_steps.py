"""Between the household domain's PDDL actions and the skill level: terminal actions, goals, steps.

Every PDDL action maps to one robot skill (:data:`SKILL_OF`), except the bookkeeping
actions (``heat``, ``cook``, ``chill``, ``wash``, ``fill``, ``brew``, ...) that stand for
effects the simulator applies by itself: they map to ``None`` and produce no step.

Arguments that name a type resolve to an instance by one rule: the instances of the type
(a sliced or cracked type means its base type; ``Sink`` means its ``SinkBasin`` when the
scene has one), in PDDL-name order (= sorted scene id), and the first one is taken.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterable, Mapping, Sequence
from types import MappingProxyType

from scaleplan.domains.household_problem import (
    BURNER,
    VIRTUAL_FLOOR,
    HouseholdProblem,
    kind_name,
)
from scaleplan.domains.household_problem import facts as _facts
from scaleplan.errors import InputError, UnknownObjectError
from scaleplan.pddl.ground import GroundAction
from scaleplan.pddl.model import Atom, Literal
from scaleplan.robots import SKILLS
from scaleplan.schedule import Step
from scaleplan.task import TerminalAction
from scaleplan.world import knowledge
from scaleplan.world.scene import Scene

State = frozenset[Atom]

#: PDDL action -> (skill or None for bookkeeping, positions of robot args, positions of object args).
ACTIONS: Mapping[str, tuple[str | None, tuple[int, ...], tuple[int, ...]]] = MappingProxyType({
    "gotoobject": ("GoToObject", (0,), (1,)),
    "pickupobject": ("PickupObject", (0,), (1,)),
    "pickupobject-nested": ("PickupObject", (0,), (1,)),
    "pickupobject-together": ("PickupObject", (0, 1), (2,)),
    "pickupobject-together-nested": ("PickupObject", (0, 1), (2,)),
    "putobject": ("PutObject", (0,), (1, 2)),
    "putobject-nested": ("PutObject", (0,), (1, 2)),
    "putobject-together": ("PutObject", (0, 1), (2, 3)),
    "putobject-together-nested": ("PutObject", (0, 1), (2, 3)),
    "putobject-slot": ("PutObject", (0,), (1, 2)),
    "putobject-together-slot": ("PutObject", (0, 1), (2, 3)),
    "drophandobject": ("DropHandObject", (0,), (1,)),
    "throwobject": ("ThrowObject", (0,), (1,)),
    "openobject": ("OpenObject", (0,), (1,)),
    "openobject-off": ("OpenObject", (0,), (1,)),
    "closeobject": ("CloseObject", (0,), (1,)),
    "closeobject-container": ("CloseObject", (0,), (1,)),
    "switchon": ("SwitchOn", (0,), (1,)),
    "switchoff": ("SwitchOff", (0,), (1,)),
    "sliceobject": ("SliceObject", (0,), (1,)),
    "sliceobject-nested": ("SliceObject", (0,), (1,)),
    "cleanobject": ("CleanObject", (0,), (1,)),
    "cleanobject-held": ("CleanObject", (0,), (1,)),
    "breakobject": ("BreakObject", (0,), (1,)),
    "pushobject": ("PushObject", (0,), (1,)),
    "pullobject": ("PullObject", (0,), (1,)),
    "heat": (None, (), ()),
    "cook": (None, (), ()),
    "heat-on-stove": (None, (), ()),
    "heat-in-pan": (None, (), ()),
    "cook-in-pan": (None, (), ()),
    "chill": (None, (), ()),
    "wash": (None, (), ()),
    "fill": (None, (), ()),
    "brew": (None, (), ()),
})

#: PDDL action -> the skill it executes (None: bookkeeping, done by the simulator itself).
SKILL_OF: Mapping[str, str | None] = MappingProxyType({name: spec[0] for name, spec in ACTIONS.items()})

#: PDDL action -> (predicate, argument positions, positive): the goal literal the action achieves.
_GOAL_EFFECT: Mapping[str, tuple[str, tuple[int, ...], bool]] = MappingProxyType({
    "gotoobject": ("at", (0, 1), True),
    "pickupobject": ("held", (1,), True),
    "pickupobject-nested": ("held", (1,), True),
    "pickupobject-together": ("held", (2,), True),
    "pickupobject-together-nested": ("held", (2,), True),
    "putobject": ("in", (1, 2), True),
    "putobject-nested": ("in", (1, 2), True),
    "putobject-together": ("in", (2, 3), True),
    "putobject-together-nested": ("in", (2, 3), True),
    "putobject-slot": ("in", (1, 2), True),
    "putobject-together-slot": ("in", (2, 3), True),
    "drophandobject": ("held", (1,), False),
    "throwobject": ("held", (1,), False),
    "openobject": ("opened", (1,), True),
    "openobject-off": ("opened", (1,), True),
    "closeobject": ("opened", (1,), False),
    "closeobject-container": ("opened", (1,), False),
    "switchon": ("toggled", (1,), True),
    "switchoff": ("toggled", (1,), False),
    "sliceobject": ("sliced", (1,), True),
    "sliceobject-nested": ("sliced", (1,), True),
    "cleanobject": ("cleaned", (1,), True),
    "cleanobject-held": ("cleaned", (1,), True),
    "breakobject": ("broken", (1,), True),
    "pushobject": ("moved", (1,), True),
    "pullobject": ("moved", (1,), True),
    "heat": ("hot", (0,), True),
    "cook": ("cooked", (0,), True),
    "heat-on-stove": ("hot", (0,), True),
    "heat-in-pan": ("hot", (0,), True),
    "cook-in-pan": ("cooked", (0,), True),
    "chill": ("cold", (0,), True),
    "wash": ("cleaned", (0,), True),
    "fill": ("filled", (0,), True),
    "brew": ("filled", (0,), True),
})

ROBOT_VARIABLE = "?r"
_ARITY = {"PutObject": 2}


def is_unbound(arg: str) -> bool:
    return arg.startswith("?")


# ----------------------------------------------------------------------------- resolving names
def _instances(hp: HouseholdProblem, type_name: str) -> list[str]:
    wanted = type_name.lower()
    return sorted(n for n, t in hp.types.items() if t.lower() == wanted and n != VIRTUAL_FLOOR)


def resolve_object(hp: HouseholdProblem, scene: Scene | None, arg: str, *,
                   receptacle: bool = False) -> tuple[str, bool]:
    """(PDDL item name, whether the argument named the sliced pieces) for a scene id, PDDL name or type.

    ``receptacle=True`` maps Sink/Bathtub to their basins when the scene has them.
    Unknown names raise UnknownObjectError naming the closest types in the scene.
    """
    text = arg.strip()
    if text in hp.pddl_names and hp.pddl_names[text] in hp.types:
        return hp.pddl_names[text], False
    if text.lower() in hp.types:
        return text.lower(), False
    canonical = knowledge.canonical_type(text) or text
    base = knowledge.base_type(canonical)
    pieces = base != canonical
    if receptacle and base in ("Sink", "Bathtub") and _instances(hp, base + "Basin"):
        base = base + "Basin"
    found = _instances(hp, base) or _instances(hp, canonical)
    if not found:
        scene_types = sorted({t for n, t in hp.types.items() if n != VIRTUAL_FLOOR})
        close = difflib.get_close_matches(text, scene_types, n=3, cutoff=0.5)
        hint = f"; close matches: {', '.join(close)}" if close else f"; it has {len(scene_types)} types"
        where = f"scene {scene.name}" if scene is not None else f"problem {hp.problem.name}"
        raise UnknownObjectError(f"{where} has no object or type {arg!r}{hint}")
    return sorted(found, key=lambda n: _free_first(hp, n))[0], pieces


def _free_first(hp: HouseholdProblem, item: str) -> tuple[bool, str]:
    """Sort key: a single-slot receptacle taken at the start (a Pot on the burner) comes last, and a StoveKnob
    sorts by its burner, so ``PutObject(Pan, StoveBurner)`` and ``SwitchOn(StoveKnob)`` pick the same free one."""
    init = hp.problem.init
    burners = sorted(a.args[1] for a in init if a.predicate == "knob-for" and a.args[0] == item)
    slot = burners[0] if burners else item
    return Atom("occupied", (slot,)) in init, slot


def _value(state: State, predicate: str, first: str, default: str) -> str:
    found = _facts(state, predicate, first)
    return found[0].args[1] if found else default


def _floor(hp: HouseholdProblem) -> str:
    floors = _facts(hp.problem.init, "floor")
    return floors[0].args[0] if floors else VIRTUAL_FLOOR


def _knob_of(hp: HouseholdProblem, item: str) -> str:
    """A StoveBurner is switched through its StoveKnob."""
    if hp.type_of(item) != BURNER:
        return item
    knobs = sorted(a.args[0] for a in hp.problem.init if a.predicate == "knob-for" and a.args[1] == item)
    return knobs[0] if knobs else item


def _sliced_kind(hp: HouseholdProblem, item: str) -> str:
    info = knowledge.object_type(hp.type_of(item)) if knowledge.canonical_type(hp.type_of(item)) else None
    if info is not None and info.sliced_type:
        return kind_name(info.sliced_type)
    return _value(hp.problem.init, "kind", item, "?k")


def _has(state: State, predicate: str, *args: str) -> bool:
    return Atom(predicate, args) in state


def _schema(hp: HouseholdProblem, skill: str, items: list[str], robot: str, state: State,
            pieces: bool) -> GroundAction:
    """The PDDL action for a skill on resolved items, the robot given or unbound."""
    init = hp.problem.init
    obj = items[0] if items else ""
    if skill == "GoToObject":
        return GroundAction("gotoobject", (robot, obj))
    if skill == "PickupObject":
        source = _value(state, "in", obj, "?from")
        args: tuple[str, ...] = (robot, obj, source, _value(init, "mass-class", obj, "?c"))
        return _nested(hp, "pickupobject", args, source, state)
    if skill == "PutObject":
        kind = _sliced_kind(hp, obj) if pieces else _value(state, "kind", obj, "?k")
        args = (robot, obj, items[1], kind, _value(state, "kind", items[1], "?kp"))
        if _has(init, "single-slot", items[1]):
            return GroundAction("putobject-slot", args)
        return _nested(hp, "putobject", args, items[1], state)
    if skill in ("DropHandObject", "ThrowObject"):
        return GroundAction(skill.lower(), (robot, obj, _floor(hp)))
    if skill == "OpenObject":
        return GroundAction("openobject-off" if _has(init, "interlocked", obj) else "openobject", (robot, obj))
    if skill == "CloseObject":
        name = "closeobject-container" if _has(init, "must-open", obj) else "closeobject"
        return GroundAction(name, (robot, obj))
    if skill in ("SwitchOn", "SwitchOff"):
        return GroundAction(skill.lower(), (robot, _knob_of(hp, obj)))
    if skill == "SliceObject":
        knives = [a.args[1] for a in _facts(state, "holding", robot) if _has(init, "slicer", a.args[1])]
        knife = knives[0] if knives else "?knife"
        kind = _value(state, "kind", obj, "?k")
        on = _value(state, "in", obj, "?on")
        args = (robot, obj, knife, kind, _value(init, "slices-into", kind, "?ks"), on)
        return _nested(hp, "sliceobject", args, on, state)
    if skill == "CleanObject" and _has(state, "holding", robot, obj):
        basins = sorted(a.args[0] for a in init if a.predicate == "basin")
        near = [b for b in basins if _has(state, "at", robot, b)]
        return GroundAction("cleanobject-held", (robot, obj, (near or basins or ["?b"])[0]))
    return GroundAction(skill.lower(), (robot, obj))


def _nested(hp: HouseholdProblem, name: str, args: tuple[str, ...], receptacle: str, state: State) -> GroundAction:
    """``name`` on ``args``, or its ``-nested`` form naming what ``receptacle`` lies in when it is portable."""
    if not _has(hp.problem.init, "pickupable", receptacle):
        return GroundAction(name, args)
    return GroundAction(f"{name}-nested", (*args, _value(state, "in", receptacle, "?outer")))


def render(hp: HouseholdProblem, action: GroundAction) -> str:
    """An action for people: its skill and scene-friendly object names ("PutObject(Apple, Fridge)");
    bookkeeping actions keep their PDDL name ("cook(Potato, Microwave)")."""
    spec = ACTIONS.get(action.name)
    if spec is None or spec[0] is None:
        shown = [a for a in action.args if not a.startswith(("kind-", "mass-"))]
        return f"{action.name}({', '.join(hp.name_of(a) for a in shown)})"
    skill, _, objects = spec
    names = [hp.name_of(action.args[i]) for i in objects]
    kinds = [hp.kinds[a] for a in action.args if a in hp.kinds]
    if names and kinds and knowledge.base_type(kinds[0]) == hp.type_of(action.args[objects[0]]) != kinds[0]:
        # the object's kind argument says it is in pieces (PutObject of a sliced tomato): name the pieces
        names[0] = kinds[0] if names[0] == hp.type_of(action.args[objects[0]]) else f"{kinds[0]} ({names[0]})"
    return f"{skill}({', '.join(names)})"


def _check_skill(skill: str, args: Sequence[str]) -> str:
    by_lower = {s.lower(): s for s in SKILLS}
    canonical = by_lower.get(skill.strip().lower())
    if canonical is None:
        raise InputError(f"unknown skill {skill!r}; the household domain has {', '.join(SKILLS)}")
    wanted = _ARITY.get(canonical, 1)
    if len(args) != wanted:
        what = "an object and a receptacle" if wanted == 2 else "one object"
        raise InputError(f"{canonical} takes {what}, got {len(args)} argument(s): {', '.join(args) or 'none'}")
    return canonical


def ground_terminal_action(hp: HouseholdProblem, scene: Scene, action: TerminalAction) -> GroundAction:
    """The PDDL action for a proposed terminal action; the robot (and where-from) stay unbound (``?r``).

    ``PutObject(TomatoSliced, Plate)`` binds the kind argument to ``kind-tomatosliced``, so
    :func:`goal_for` also asks for the tomato to be sliced; ``SwitchOn(StoveBurner)`` becomes
    the switching of its StoveKnob.
    """
    skill = _check_skill(action.skill, action.args)
    resolved = [resolve_object(hp, scene, a, receptacle=i == 1) for i, a in enumerate(action.args)]
    items = [name for name, _ in resolved]
    pieces = bool(resolved) and resolved[0][1]
    return _schema(hp, skill, items, ROBOT_VARIABLE, hp.problem.init, pieces)


def to_ground_action(hp: HouseholdProblem, step: Step, state: State | None = None) -> GroundAction:
    """The PDDL action for a skill-level step, with hidden arguments (where from, kinds, the knife) read
    from ``state`` (default: the initial state). Step args may be scene ids, PDDL names or types."""
    current = hp.problem.init if state is None else state
    skill = _check_skill(step.skill, step.args)
    robot = hp.pddl_names.get(step.robot)
    if robot is None or robot in hp.types:
        raise UnknownObjectError(f"robot {step.robot!r} is not in the team of this problem")
    items: list[str] = []
    pieces = False
    for i, arg in enumerate(step.args):
        name, sliced = _resolve_in_state(hp, arg, robot, current, receptacle=i == 1)
        items.append(name)
        pieces = pieces or (i == 0 and sliced)
    return _schema(hp, skill, items, robot, current, pieces)


def _resolve_in_state(hp: HouseholdProblem, arg: str, robot: str, state: State, *,
                      receptacle: bool) -> tuple[str, bool]:
    """Like resolve_object, but a type the robot is holding resolves to the held instance."""
    held = [a.args[1] for a in _facts(state, "holding", robot)]
    canonical = knowledge.canonical_type(arg.strip()) or arg.strip()
    base = knowledge.base_type(canonical).lower()
    for item in held:
        if not receptacle and hp.type_of(item).lower() == base:
            return item, base != canonical.lower()
    return resolve_object(hp, None, arg, receptacle=receptacle)


# ----------------------------------------------------------------------------- steps and goals
def to_steps(hp: HouseholdProblem, action: GroundAction, time: int) -> tuple[Step, ...]:
    """The skill-level steps of a PDDL action: none for bookkeeping, two (same skill, same objects,
    same time) for a two-robot coalition action, else one."""
    spec = ACTIONS.get(action.name)
    if spec is None:
        raise InputError(f"{action} is not an action of the household domain")
    skill, robots, objects = spec
    if skill is None:
        return ()
    args = tuple(hp.object_ids[action.args[i]] for i in objects)
    return tuple(Step(time, hp.object_ids[action.args[i]], skill, args) for i in robots)


def to_step(hp: HouseholdProblem, action: GroundAction, time: int) -> Step | None:
    """The step of a PDDL action (the first robot's for a coalition action); None for bookkeeping."""
    steps = to_steps(hp, action, time)
    return steps[0] if steps else None


def goal_for(hp: HouseholdProblem, terminal_actions: Iterable[GroundAction]) -> tuple[Literal, ...]:
    """The goal literals the terminal actions achieve, in order, later ones overriding earlier ones."""
    chosen: dict[Atom, bool] = {}
    for action in terminal_actions:
        effect = _GOAL_EFFECT.get(action.name)
        if effect is None:
            raise InputError(f"{action} is not an action of the household domain")
        predicate, positions, positive = effect
        args = tuple(action.args[i] for i in positions)
        if any(is_unbound(a) for a in args):
            continue
        if action.name.startswith("putobject"):
            kind = action.args[positions[0] + 2]
            kind_type = hp.kinds.get(kind, "")
            if kind_type and knowledge.base_type(kind_type) != kind_type:
                chosen.pop(Atom("sliced", (args[0],)), None)
                chosen[Atom("sliced", (args[0],))] = True
        atom = Atom(predicate, args)
        chosen.pop(atom, None)
        chosen[atom] = positive
    return tuple(Literal(atom, positive) for atom, positive in chosen.items())


def automatic_actions(hp: HouseholdProblem, state: State) -> tuple[GroundAction, ...]:
    """The bookkeeping actions that apply in ``state`` and change it: what the simulator would do by itself.

    A schedule written at the skill level (by a model, say) has no ``heat``/``cook``/``wash``...
    actions; replaying it, apply these after each time step (they never conflict with each other).
    """
    static = hp.problem.init
    inside: dict[str, list[str]] = {}
    for atom in state:
        if atom.predicate == "in":
            inside.setdefault(atom.args[1], []).append(atom.args[0])
    kinds = {a.args[0]: a.args[1] for a in state if a.predicate == "kind"}
    knobs = {a.args[1]: a.args[0] for a in static if a.predicate == "knob-for"}
    faucets = {a.args[1]: a.args[0] for a in static if a.predicate == "faucet-serves"}
    found: list[GroundAction] = []

    def new(predicate: str, obj: str, positive: bool = True) -> bool:
        return (Atom(predicate, (obj,)) in state) != positive

    for place, contents in inside.items():
        on = _has(state, "toggled", place)
        for obj in contents:
            k, kp = kinds.get(obj, "?k"), kinds.get(place, "?k")
            if _has(static, "heat-source", place) and on:
                if new("hot", obj) or new("cold", obj, False):
                    found.append(GroundAction("heat", (obj, place)))
                if _has(static, "cooks", kp, k) and new("cooked", obj):
                    found.append(GroundAction("cook", (obj, place, k, kp)))
            if _has(static, "brewer", place) and on and _has(static, "fillable", obj) and \
                    (new("filled", obj) or new("hot", obj)):
                found.append(GroundAction("brew", (obj, place)))
            if _has(static, "cold-source", place) and (new("cold", obj) or new("hot", obj, False)):
                found.append(GroundAction("chill", (obj, place)))
            faucet = faucets.get(place)
            if faucet is not None and _has(state, "toggled", faucet):
                if new("cleaned", obj) or new("dirty", obj, False):
                    found.append(GroundAction("wash", (obj, place, faucet)))
                if _has(static, "fillable", obj) and new("filled", obj):
                    found.append(GroundAction("fill", (obj, place, faucet)))
            knob = knobs.get(place)
            if knob is not None and _has(state, "toggled", knob):
                if new("hot", obj) or new("cold", obj, False):
                    found.append(GroundAction("heat-on-stove", (obj, place, knob)))
                for food in inside.get(obj, []):
                    kf = kinds.get(food, "?k")
                    if new("hot", food) or new("cold", food, False):
                        found.append(GroundAction("heat-in-pan", (food, obj, place, knob)))
                    if _has(static, "cooks", kp, kf) and new("cooked", food):
                        found.append(GroundAction("cook-in-pan", (food, obj, place, knob, kf, kp)))
    return tuple(sorted(set(found)))
