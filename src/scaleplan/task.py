"""What a task asks for: goal entries (the benchmark's format) and terminal actions.

A goal entry is satisfied when some object of type ``name`` (or a piece made from
it) has ``state`` (if given) and contains the listed types (or ``num_contains`` of
them). A terminal action is the last action that achieves part of the goal, with
object arguments, as Scale-Plan's propose stage emits them.

>>> TerminalAction.parse("PutObject(Apple, Fridge)")
TerminalAction(skill='PutObject', args=('Apple', 'Fridge'))
>>> str(TerminalAction("SwitchOff", ("LightSwitch",)))
'SwitchOff(LightSwitch)'
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum
from typing import Any

from scaleplan.errors import InputError


class GoalState(Enum):
    SLICED = "SLICED"
    COOKED = "COOKED"
    CLEANED = "CLEANED"
    ON = "ON"
    OFF = "OFF"
    OPENED = "OPENED"
    CLOSED = "CLOSED"
    BROKEN = "BROKEN"
    HOT = "HOT"
    COLD = "COLD"
    FILLED = "FILLED"
    EMPTY = "EMPTY"
    PICKED = "PICKED"


@dataclass(frozen=True)
class GoalEntry:
    """One goal condition, over object types (``{"name": ..., "contains": [...], "state": ...}``)."""

    name: str
    contains: tuple[str, ...] = ()
    state: GoalState | None = None
    num_contains: int | None = None

    def __post_init__(self) -> None:
        if not self.name:
            raise ValueError("a goal entry needs an object type name")
        if self.num_contains is not None and not 0 < self.num_contains <= max(len(self.contains), 1):
            raise ValueError(f"goal {self.name}: num_contains={self.num_contains} with {len(self.contains)} items")

    def __str__(self) -> str:
        parts = [self.name]
        if self.state is not None:
            parts.append(f"is {self.state.value}")
        if self.contains:
            parts.append("contains " + ", ".join(self.contains))
        return " ".join(parts)

    def to_json(self) -> dict[str, Any]:
        """The benchmark's form (MAT-THOR ``object_states`` entries); :meth:`from_json` reads it back.

        >>> entry = GoalEntry("Fridge", ("Apple",))
        >>> entry.to_json()
        {'name': 'Fridge', 'contains': ['Apple'], 'state': None, 'num_contains': None}
        >>> GoalEntry.from_json(entry.to_json()) == entry
        True
        """
        return {"name": self.name, "contains": list(self.contains),
                "state": None if self.state is None else self.state.value, "num_contains": self.num_contains}

    @classmethod
    def from_json(cls, entry: object) -> GoalEntry:
        """A goal entry from its benchmark form (see :meth:`to_json`); ValueError saying what is wrong."""
        if not isinstance(entry, dict):
            raise ValueError("each object_states entry must be an object with name, contains, state")
        name = entry.get("name")
        if not isinstance(name, str) or not name.strip():
            raise ValueError(f"goal entry without a name: {entry}")
        contains = entry.get("contains", [])
        if not isinstance(contains, list) or not all(isinstance(c, str) for c in contains):
            raise ValueError(f"goal {name}: 'contains' must be a list of type names")
        state_word = entry.get("state")
        state = None
        if state_word is not None:
            try:
                state = GoalState(str(state_word).upper())
            except ValueError:
                known = ", ".join(s.value for s in GoalState)
                raise ValueError(f"goal {name}: unknown state {state_word!r} (known: {known})") from None
        num = entry.get("num_contains")
        if num is not None and (not isinstance(num, int) or isinstance(num, bool)):
            raise ValueError(f"goal {name}: num_contains must be a whole number")
        return cls(name, tuple(contains), state, num)


_CALL = re.compile(r"^\s*([A-Za-z][A-Za-z0-9_]*)\s*\(\s*(.*?)\s*\)\s*$")


@dataclass(frozen=True)
class TerminalAction:
    """A skill with object arguments (types or object ids): ``PutObject(Apple, Fridge)``."""

    skill: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"{self.skill}({', '.join(self.args)})"

    @classmethod
    def parse(cls, text: str) -> TerminalAction:
        match = _CALL.match(text)
        if match is None:
            raise InputError(f"cannot read {text!r} as an action: write it like PutObject(Apple, Fridge)")
        skill, inner = match.groups()
        args = tuple(a.strip() for a in inner.split(",") if a.strip()) if inner else ()
        return cls(skill, args)

    @classmethod
    def parse_many(cls, text: str) -> tuple[TerminalAction, ...]:
        """Actions separated by ``;``: ``"PutObject(Apple,Fridge); SwitchOff(LightSwitch)"``."""
        return tuple(cls.parse(part) for part in text.split(";") if part.strip())
