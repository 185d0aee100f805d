"""Goal conventions: what each kind of request becomes as goal entries and terminal actions.

These follow the benchmark's goal format (``GoalEntry``: name, contains, state,
num_contains) and how it is scored (a goal holds at the end of the episode):

* put X in/on Y -> Y contains X; PutObject(X, Y)
* chill/refrigerate X -> Fridge contains X (+ X COLD when "cold" is said); PutObject(X, Fridge)
* heat/warm/microwave X -> Microwave contains X, X HOT; PutObject(X, Microwave), SwitchOn(Microwave)
* toast bread -> Toaster contains BreadSliced, BreadSliced COOKED; PutObject(BreadSliced, Toaster),
  SwitchOn(Toaster)
* cook/fry/boil X -> X COOKED (or its pieces when only they cook); the appliance as in :func:`cook`
* slice/cut/chop X -> X SLICED; SliceObject(X)
* wash/rinse/clean X -> X CLEANED; CleanObject(X)
* throw away/trash X -> GarbageCan contains X; PutObject(X, GarbageCan)
* switch on/off X -> X ON / OFF; SwitchOn(X) / SwitchOff(X) (the stove through its StoveKnob)
* open / close X -> X OPENED / CLOSED; OpenObject(X) / CloseObject(X)
* break/smash X -> X BROKEN; BreakObject(X)
* fill X -> X FILLED; PutObject(X, SinkBasin), SwitchOn(Faucet)
* empty/clear X -> X EMPTY; no terminal action (it depends on what X holds)
* pick up/grab X -> X PICKED; PickupObject(X) (dropped when a later clause puts X somewhere)
* make coffee -> CoffeeMachine contains Mug and is ON; PutObject(Mug, CoffeeMachine), SwitchOn(CoffeeMachine)
* drop / throw / push / pull X -> no goal state; DropHandObject / ThrowObject / PushObject / PullObject
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from scaleplan.reasoner.categories import known_type
from scaleplan.reasoner.lexicon import Intent
from scaleplan.task import GoalEntry, GoalState, TerminalAction

#: Devices switched through another object: the stove through its knob, the sink through its tap.
SWITCHED_BY: dict[str, tuple[str, ...]] = {
    "StoveBurner": ("StoveKnob",),
    "Sink": ("Faucet",),
    "SinkBasin": ("Faucet",),
    "Bathtub": ("ShowerHead", "Faucet"),
    "BathtubBasin": ("ShowerHead", "Faucet"),
    "RemoteControl": ("Television",),
}
#: Where an object actually goes when the instruction names the container's frame.
PLACED_IN: dict[str, tuple[str, ...]] = {"Sink": ("SinkBasin",), "Bathtub": ("BathtubBasin",)}

STATE_INTENT: dict[GoalState, Intent] = {
    GoalState.ON: Intent.SWITCH_ON, GoalState.OFF: Intent.SWITCH_OFF, GoalState.OPENED: Intent.OPEN,
    GoalState.CLOSED: Intent.CLOSE, GoalState.CLEANED: Intent.WASH, GoalState.SLICED: Intent.SLICE,
    GoalState.COOKED: Intent.COOK, GoalState.HOT: Intent.HEAT, GoalState.COLD: Intent.CHILL,
    GoalState.BROKEN: Intent.BREAK, GoalState.FILLED: Intent.FILL, GoalState.EMPTY: Intent.EMPTY,
    GoalState.PICKED: Intent.PICK,
}

_SIMPLE_STATE: dict[Intent, tuple[GoalState, str, str]] = {
    # intent -> (state, skill, capability flag the object needs)
    Intent.SLICE: (GoalState.SLICED, "SliceObject", "sliceable"),
    Intent.WASH: (GoalState.CLEANED, "CleanObject", ""),
    Intent.SWITCH_ON: (GoalState.ON, "SwitchOn", "toggleable"),
    Intent.SWITCH_OFF: (GoalState.OFF, "SwitchOff", "toggleable"),
    Intent.OPEN: (GoalState.OPENED, "OpenObject", "openable"),
    Intent.CLOSE: (GoalState.CLOSED, "CloseObject", "openable"),
    Intent.BREAK: (GoalState.BROKEN, "BreakObject", "breakable"),
    Intent.PICK: (GoalState.PICKED, "PickupObject", "pickupable"),
}
_NO_GOAL: dict[Intent, str] = {Intent.DROP: "DropHandObject", Intent.THROW: "ThrowObject",
                               Intent.PUSH: "PushObject", Intent.PULL: "PullObject"}


@dataclass(frozen=True)
class Realized:
    """What one request over one group of objects becomes."""

    goals: tuple[GoalEntry, ...] = ()
    actions: tuple[TerminalAction, ...] = ()
    notes: tuple[str, ...] = ()
    failed: tuple[str, ...] = ()  # phrases that could not be turned into a goal


def has_flag(type_name: str, flag: str) -> bool:
    """Whether the object knowledge gives the type a capability (unknown types: True, left to later stages)."""
    if not flag:
        return True
    info = known_type(type_name)
    return True if info is None else bool(getattr(info, flag))


def first_present(candidates: Sequence[str], present: frozenset[str]) -> str | None:
    return next((c for c in candidates if c in present), None)


def switch_target(type_name: str, present: frozenset[str]) -> str:
    """The object to toggle for a device: StoveBurner -> StoveKnob, Sink -> Faucet (when present)."""
    return first_present(SWITCHED_BY.get(type_name, ()), present) or type_name


def placement_target(type_name: str, present: frozenset[str]) -> str:
    """Where things go for a named receptacle: Sink -> SinkBasin, Bathtub -> BathtubBasin (when present)."""
    return first_present(PLACED_IN.get(type_name, ()), present) or type_name


def contain(receptacle: str, items: tuple[str, ...], num: int | None) -> Realized:
    """Y contains X: one entry, one PutObject per item (a count or an 'any k of' choice).

    A thing that cannot be carried, or that AI2-THOR never lets into that receptacle, is not a goal:
    it is reported ("put Window on CoffeeTable (Window cannot be picked up)")."""
    refused = [t for t in dict.fromkeys(items) if _cannot_place(t, receptacle)]
    if refused:
        items = tuple(t for t in items if t not in refused)
        failed = tuple(f"put {t} in/on {receptacle} ({_why_not(t, receptacle)})" for t in refused)
        rest = contain(receptacle, items, num if num is None or num <= len(items) else None)
        return Realized(rest.goals, rest.actions, rest.notes, failed + rest.failed)
    if not items:
        return Realized()
    num = None if num is not None and num >= len(items) else num
    goal = GoalEntry(receptacle, items, None, num)
    chosen = items if num is None else items[:num]
    return Realized((goal,), tuple(TerminalAction("PutObject", (item, receptacle)) for item in chosen))


def _cannot_place(item: str, receptacle: str) -> bool:
    from scaleplan.world import knowledge

    if knowledge.canonical_type(item) is None or knowledge.canonical_type(receptacle) is None:
        return False  # unknown to the object knowledge: left to later stages
    return not knowledge.object_type(item).pickupable or not knowledge.can_place(item, receptacle, force=True)


def _why_not(item: str, receptacle: str) -> str:
    from scaleplan.world import knowledge

    if not knowledge.object_type(item).pickupable:
        return f"{item} cannot be picked up"
    return f"AI2-THOR does not let a {item} into a {receptacle}"


def simple_state(intent: Intent, type_name: str, times: int = 1) -> Realized:
    """Goals that are one state of the object itself (sliced, cleaned, on, opened, ...)."""
    state, skill, flag = _SIMPLE_STATE[intent]
    if not has_flag(type_name, flag):
        return Realized(failed=(f"{intent.value} {type_name} ({type_name} is not {flag})",))
    action = TerminalAction(skill, (type_name,))
    return Realized((GoalEntry(type_name, (), state),), (action,) * max(times, 1))


def no_goal(intent: Intent, type_name: str) -> Realized:
    skill = _NO_GOAL[intent]
    return Realized((), (TerminalAction(skill, (type_name,)),),
                    (f"{skill}({type_name}) has no goal state in the benchmark's format; kept as a terminal action",))


#: Vessels that go on a burner themselves; heating or boiling one with nothing named in it means water.
STOVE_VESSELS = ("Kettle", "Pot", "Pan")


def boil_water(vessel: str, present: frozenset[str]) -> Realized:
    """"put the kettle on", "boil the kettle": the vessel filled at the tap, then hot on the stove."""
    filled = fill(vessel, present) if vessel != "Pan" else Realized()
    stove = _on_stove(vessel, present, GoalState.HOT, None)
    if stove.failed or "StoveBurner" not in present:
        return Realized(failed=(f"heat {vessel} (no StoveBurner in the scene)",))
    return Realized(filled.goals + stove.goals, filled.actions + stove.actions,
                    (f"heating the {vessel} means heating water in it on the stove",))


def heat(type_name: str, present: frozenset[str], via: str | None) -> Realized:
    """X HOT in the Microwave (default), on the stove, or toasted, when the instruction names those."""
    if via == "Toaster" and "Toaster" in present:
        return toast(present)
    if type_name in STOVE_VESSELS and "StoveBurner" in present:
        return boil_water(type_name, present)
    if via in ("StoveBurner", "Pan", "Pot") and "StoveBurner" in present:
        return _on_stove(type_name, present, GoalState.HOT, via)
    if "Microwave" in present:
        goals = (GoalEntry("Microwave", (type_name,)), GoalEntry(type_name, (), GoalState.HOT))
        actions = (TerminalAction("PutObject", (type_name, "Microwave")), TerminalAction("SwitchOn", ("Microwave",)))
        return Realized(goals, actions)
    if "StoveBurner" in present:
        return _on_stove(type_name, present, GoalState.HOT, None)
    return Realized(failed=(f"heat {type_name} (no Microwave or StoveBurner in the scene)",))


def _on_stove(type_name: str, present: frozenset[str], state: GoalState, vessel: str | None) -> Realized:
    goals = [GoalEntry(type_name, (), state)]
    actions = []
    if type_name in ("Pot", "Pan", "Kettle"):
        actions.append(TerminalAction("PutObject", (type_name, "StoveBurner")))
    else:
        vessel = vessel if vessel in ("Pan", "Pot") else first_present(("Pan", "Pot"), present)
        if vessel is None:
            return Realized(failed=(f"cook {type_name} on the stove (no Pan or Pot in the scene)",))
        actions += [TerminalAction("PutObject", (type_name, vessel)),
                    TerminalAction("PutObject", (vessel, "StoveBurner"))]
    knob = switch_target("StoveBurner", present)
    actions.append(TerminalAction("SwitchOn", (knob,)))
    return Realized(tuple(goals), tuple(actions))


def cookable_form(type_name: str) -> str | None:
    """The type itself if it cooks, else its pieces if they do (Egg -> EggCracked), else None."""
    info = known_type(type_name)
    if info is None:
        return type_name
    if info.cookable:
        return type_name
    if info.sliced_type is not None:
        piece = known_type(info.sliced_type)
        if piece is not None and piece.cookable:
            return info.sliced_type
    return None


def cook(type_name: str, present: frozenset[str], verb: str, via: str | None) -> Realized:
    """X COOKED: bread pieces in the Toaster; fry/boil or a named pan/stove on the stove; else the Microwave."""
    form = cookable_form(type_name)
    if form is None and type_name in STOVE_VESSELS:  # "boil the kettle"
        return boil_water(type_name, present)
    if form is None:
        return Realized(failed=(f"cook {type_name} ({type_name} cannot be cooked in AI2-THOR)",))
    notes = () if form == type_name else (f"cooking {type_name} means cooking its pieces ({form})",)
    stove_words = {"fry", "fries", "frying", "boil", "boils", "boiling"}
    if form == "BreadSliced" and "Toaster" in present and via not in ("StoveBurner", "Pan"):
        result = toast(present)
    elif (verb in stove_words or via in ("StoveBurner", "Pan", "Pot")) and "StoveBurner" in present:
        vessel = via if via in ("Pan", "Pot") else ("Pot" if verb.startswith("boil") else "Pan")
        result = _on_stove(form, present, GoalState.COOKED, vessel if vessel in present else None)
        if verb.startswith("boil") and vessel == "Pot" and "Pot" in present and not result.failed:
            water = fill("Pot", present)  # boiling is in water: the pot is filled before it goes on
            result = Realized(water.goals + result.goals, water.actions + result.actions,
                              ("boiling means cooking in a pot of water",), water.failed)
    elif "Microwave" in present:
        actions = (TerminalAction("PutObject", (form, "Microwave")), TerminalAction("SwitchOn", ("Microwave",)))
        result = Realized((GoalEntry(form, (), GoalState.COOKED),), actions)
    elif "StoveBurner" in present:
        result = _on_stove(form, present, GoalState.COOKED, None)
    else:
        return Realized(failed=(f"cook {type_name} (no Microwave, Toaster or StoveBurner in the scene)",))
    return Realized(result.goals, result.actions, notes + result.notes, result.failed)


def toast(present: frozenset[str]) -> Realized:
    """Toaster contains BreadSliced and the slice ends COOKED (the toaster's effect; an ON toaster is the means)."""
    if "Toaster" not in present:
        return Realized(failed=("toast (no Toaster in the scene)",))
    goals = (GoalEntry("Toaster", ("BreadSliced",)), GoalEntry("BreadSliced", (), GoalState.COOKED))
    actions = (TerminalAction("PutObject", ("BreadSliced", "Toaster")), TerminalAction("SwitchOn", ("Toaster",)))
    return Realized(goals, actions)


def fill(type_name: str, present: frozenset[str]) -> Realized:
    if not has_flag(type_name, "can_fill_with_liquid"):
        return Realized(failed=(f"fill {type_name} ({type_name} cannot hold liquid)",))
    goal = GoalEntry(type_name, (), GoalState.FILLED)
    if not has_flag(type_name, "pickupable"):
        return Realized((goal,), (), (f"{type_name} cannot be carried to a tap; filling it is left to the planner",))
    basin = first_present(("SinkBasin", "BathtubBasin"), present)
    tap = first_present(("Faucet", "ShowerHead"), present)
    if basin is None or tap is None:
        return Realized((goal,), (), (f"no sink and tap in the scene to fill {type_name} from",))
    return Realized((goal,), (TerminalAction("PutObject", (type_name, basin)), TerminalAction("SwitchOn", (tap,))))


def empty(type_name: str) -> Realized:
    if not has_flag(type_name, "receptacle"):
        return Realized(failed=(f"empty {type_name} ({type_name} holds nothing)",))
    return Realized((GoalEntry(type_name, (), GoalState.EMPTY),), (),
                    (f"emptying {type_name}: the terminal actions depend on what it holds; left to the planner",))


def make_coffee(present: frozenset[str]) -> Realized:
    if "CoffeeMachine" not in present or "Mug" not in present:
        return Realized(failed=("make coffee (needs a CoffeeMachine and a Mug in the scene)",))
    actions = (TerminalAction("PutObject", ("Mug", "CoffeeMachine")), TerminalAction("SwitchOn", ("CoffeeMachine",)))
    return Realized((GoalEntry("CoffeeMachine", ("Mug",), GoalState.ON),), actions)
