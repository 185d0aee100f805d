"""Benchmark goal entries as household goal literals, and household literals in words.

>>> from scaleplan.domains.household_problem import problem_from_scene
>>> from scaleplan.robots import Robot
>>> from scaleplan.world.scene import Scene, SceneObject
>>> scene = Scene("demo", "kitchen", (SceneObject("Fridge|1", "Fridge", openable=True),
...                                   SceneObject("Apple|1", "Apple", parent="Fridge|1")))
>>> hp = problem_from_scene(scene, (Robot("robot1", frozenset({"PickupObject"})),))
>>> describe(hp, Literal(Atom("shut", ("fridge_1",))))
'Fridge is closed'
>>> describe_unmet(hp, Literal(Atom("handempty", ("robot1",))), frozenset({Atom("holding", ("robot1", "apple_1"))}))
'robot1 is already holding Apple'
>>> [str(g) for g in goal_from_entries(hp, scene, [GoalEntry("Fridge", ("Apple",), GoalState.CLOSED)])]
['(not (opened fridge_1))', '(in apple_1 fridge_1)']
"""

from __future__ import annotations

from collections.abc import Sequence

from scaleplan.domains.household_problem import HEAVIEST_CLASS, HouseholdProblem
from scaleplan.domains.household_steps import _knob_of, resolve_object
from scaleplan.errors import InputError
from scaleplan.pddl.model import EQUALITY, Atom, Literal
from scaleplan.robots import SKILLS
from scaleplan.task import GoalEntry, GoalState
from scaleplan.world.scene import Scene

_STATE_PREDICATE: dict[GoalState, tuple[str, bool]] = {
    GoalState.SLICED: ("sliced", True),
    GoalState.COOKED: ("cooked", True),
    GoalState.CLEANED: ("cleaned", True),
    GoalState.ON: ("toggled", True),
    GoalState.OFF: ("toggled", False),
    GoalState.OPENED: ("opened", True),
    GoalState.CLOSED: ("opened", False),
    GoalState.BROKEN: ("broken", True),
    GoalState.HOT: ("hot", True),
    GoalState.COLD: ("cold", True),
    GoalState.FILLED: ("filled", True),
    GoalState.PICKED: ("held", True),
}


def goal_from_entries(hp: HouseholdProblem, scene: Scene, entries: Sequence[GoalEntry]) -> tuple[Literal, ...]:
    """Goal literals for benchmark goal entries, over chosen instances.

    The benchmark's "some object of type T" is existential; a STRIPS goal is not, so each
    entry commits to the first instance of its type (PDDL-name order; a piece type such
    as BreadSliced means its base type, sliced; Sink means its SinkBasin). Containment
    becomes direct ``in`` (stronger than the scorer's recursive containment); with
    ``num_contains=k`` the first k listed items are asked for; repeated item types get
    distinct instances. EMPTY becomes "none of the pickupable objects in it at the start
    is still in it".
    """
    goal: dict[Atom, bool] = {}
    for entry in entries:
        item, pieces = resolve_object(hp, scene, entry.name, receptacle=bool(entry.contains))
        if pieces:
            goal[Atom("sliced", (item,))] = True
        if entry.state is GoalState.EMPTY:
            for atom in sorted(hp.problem.init):
                if atom.predicate == "in" and atom.args[1] == item and Atom("pickupable", (atom.args[0],)) in \
                        hp.problem.init:
                    goal[atom] = False
        elif entry.state is not None:
            predicate, positive = _STATE_PREDICATE[entry.state]
            target = _knob_of(hp, item) if predicate == "toggled" else item
            goal[Atom(predicate, (target,))] = positive
        wanted = entry.contains[: entry.num_contains] if entry.num_contains else entry.contains
        used: set[str] = set()
        for content in wanted:
            inside = _distinct_instance(hp, scene, content, used)
            used.add(inside[0])
            if inside[1]:
                goal[Atom("sliced", (inside[0],))] = True
            goal[Atom("in", (inside[0], item))] = True
    return tuple(Literal(atom, positive) for atom, positive in goal.items())


def _distinct_instance(hp: HouseholdProblem, scene: Scene, type_name: str, used: set[str]) -> tuple[str, bool]:
    first, pieces = resolve_object(hp, scene, type_name)
    if first not in used:
        return first, pieces
    same = sorted(n for n, t in hp.types.items() if t == hp.types[first] and n not in used)
    if not same:
        raise InputError(f"the goal asks for more {type_name} than scene {scene.name} has")
    return same[0], pieces


# ----------------------------------------------------------------------------- words
_SKILL_WORDS = {"can-" + s.lower(): s for s in SKILLS}

# predicate -> (words when true, words when false); {0}, {1}, {2} are the arguments' names.
_WORDS: dict[str, tuple[str, str]] = {
    "at": ("{0} is at {1}", "{0} is not at {1}"),
    "handempty": ("{0} is not holding anything", "{0} is already holding something"),
    "holding": ("{0} is holding {1}", "{0} is not holding {1}"),
    "held": ("{0} is being held", "{0} is not held by anyone"),
    "joint": ("{0} is carried by two robots together", "{0} is not carried by two robots"),
    "in": ("{0} is in/on {1}", "{0} is not in/on {1}"),
    "opened": ("{0} is open", "{0} is closed"),
    "shut": ("{0} is closed", "{0} is open"),
    "door-open": ("{0} is open", "{0} is closed"),
    "toggled": ("{0} is on", "{0} is off"),
    "sliced": ("{0} is sliced", "{0} is not sliced"),
    "broken": ("{0} is broken", "{0} is not broken"),
    "dirty": ("{0} is dirty", "{0} is not dirty"),
    "cleaned": ("{0} has been washed", "{0} has not been washed"),
    "filled": ("{0} is filled", "{0} is not filled"),
    "cooked": ("{0} is cooked", "{0} is not cooked"),
    "hot": ("{0} is hot", "{0} is not hot"),
    "cold": ("{0} is cold", "{0} is not cold"),
    "moved": ("{0} has been pushed or pulled", "{0} has not been pushed or pulled"),
    "occupied": ("{0} already holds something (it takes one object)", "{0} is free"),
    "single-slot": ("{0} takes one object at a time", "{0} takes several objects"),
    "pickupable": ("{0} can be picked up", "{0} cannot be picked up"),
    "receptacle": ("{0} can hold objects", "{0} cannot hold objects"),
    "openable": ("{0} can be opened", "{0} cannot be opened"),
    "must-open": ("{0} takes objects only while open", "{0} need not be open to take objects"),
    "interlocked": ("{0} must be closed to switch on and off to open", "{0} has no door interlock"),
    "toggleable": ("{0} can be switched on and off", "{0} cannot be switched on or off"),
    "sliceable": ("{0} can be sliced", "{0} cannot be sliced"),
    "breakable": ("{0} can be broken", "{0} cannot be broken"),
    "movable": ("{0} can be pushed and pulled", "{0} cannot be pushed or pulled"),
    "fillable": ("{0} can be filled with liquid", "{0} cannot be filled with liquid"),
    "slicer": ("{0} is a knife", "{0} is not a knife"),
    "basin": ("{0} is a sink or bathtub basin", "{0} is not a sink or bathtub basin"),
    "floor": ("{0} is the floor", "{0} is not the floor"),
    "heat-source": ("{0} heats what is in it while on", "{0} does not heat what is in it"),
    "cold-source": ("{0} chills what is in it", "{0} does not chill what is in it"),
    "brewer": ("{0} fills a mug in it while on", "{0} does not brew"),
    "faucet-serves": ("{0} runs water into {1}", "{0} does not run water into {1}"),
    "knob-for": ("{0} switches {1}", "{0} does not switch {1}"),
    "kind": ("{0} is a {1}", "{0} is not a {1}"),
    "fits": ("a {0} may be put in/on a {1}", "a {0} cannot be put in/on a {1}"),
    "slices-into": ("a {0} slices into {1}", "a {0} does not slice into {1}"),
    "cooks": ("a {0} cooks {1}", "a {0} does not cook {1}"),
    "mass-class": ("{0} weighs {1}", "{0} does not weigh {1}"),
    "lifts": ("{0} can lift objects weighing {1}", "{0} cannot lift objects weighing {1}"),
    "lifts-together": ("{0} and {1} together can lift objects weighing {2}",
                       "{0} and {1} together cannot lift objects weighing {2}"),
    EQUALITY: ("{0} and {1} are the same object", "{0} and {1} are different objects"),
}


def _name(hp: HouseholdProblem, arg: str) -> str:
    if arg in hp.kinds:
        return hp.kinds[arg]
    if arg == HEAVIEST_CLASS:
        return "more than any robot or pair of robots can lift"
    if arg in hp.mass_limits:
        limits = sorted(hp.mass_limits.values())
        upper = hp.mass_limits[arg]
        lower = max((v for v in limits if v < upper), default=0.0)
        return f"{lower:g}-{upper:g} kg" if lower else f"up to {upper:g} kg"
    return hp.name_of(arg)


def describe(hp: HouseholdProblem, literal: Literal, state: frozenset[Atom] | None = None) -> str:
    """The literal as a statement about the scene, with scene-friendly names ("Fridge is closed").

    With ``state``, "robot2 is already holding something" names what it holds.
    """
    atom = literal.atom
    names = [_name(hp, a) for a in atom.args]
    if atom.predicate in _SKILL_WORDS:
        skill = _SKILL_WORDS[atom.predicate]
        return f"{names[0]} has the skill {skill}" if literal.positive else f"{names[0]} lacks the skill {skill}"
    if atom.predicate == "handempty" and not literal.positive and state is not None:
        held = sorted(a.args[1] for a in state if a.predicate == "holding" and a.args[0] == atom.args[0])
        if held:
            return f"{names[0]} is already holding {', '.join(hp.name_of(h) for h in held)}"
    words = _WORDS.get(atom.predicate)
    if words is None:
        return str(literal)
    return (words[0] if literal.positive else words[1]).format(*names)


def describe_unmet(hp: HouseholdProblem, literal: Literal, state: frozenset[Atom] | None = None) -> str:
    """Why a required literal fails: the words for its negation ("Fridge is closed" for (not (shut fridge_1)))."""
    return describe(hp, Literal(literal.atom, not literal.positive), state)


def unmet_message(hp: HouseholdProblem, robot: str, skill_text: str, literal: Literal,
                  state: frozenset[Atom] | None = None) -> str:
    """ "robot2 cannot PutObject(Apple, Fridge): Fridge is closed"."""
    return f"{hp.name_of(robot)} cannot {skill_text}: {describe_unmet(hp, literal, state)}"
