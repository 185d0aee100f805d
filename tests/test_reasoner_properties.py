"""Any text gives an Interpretation (never an exception), the same one every time."""

from __future__ import annotations

from functools import cache

from hypothesis import given, settings
from hypothesis import strategies as st

from scaleplan.reasoner import Interpretation, interpret
from scaleplan.reasoner.similarity import StringSimilarity
from scaleplan.world.library import load_scene
from scaleplan.world.scene import Scene

WORDS = ("put", "the", "apple", "in", "fridge", "and", "then", "turn", "off", "on", "light", "slice", "it", "them",
         "two", "all", "any", "a", "vegetables", "wash", "mug", "first", "while", "heat", "toast", "bread", "sink",
         "away", "throw", "of", "out", "next", "to", ",", ".", "except", "same", "do", "with", "cold", "open",
         "make", "coffee", "xyzzy", "3", "slices", "tomatoes", "knives", "fill", "empty", "pick", "up")


@cache
def kitchen() -> Scene:
    return load_scene("kitchen")


def _check(text: str) -> Interpretation:
    first = interpret(text, kitchen(), similarity=StringSimilarity())
    again = interpret(text, kitchen(), similarity=StringSimilarity())
    assert first == again
    assert isinstance(first, Interpretation)
    types = set(kitchen().types)
    for entry in first.goals:  # every grounded type is the scene's, or a piece of one
        for name in (entry.name, *entry.contains):
            assert name in types or name.endswith(("Sliced", "Cracked")), name
    for action in first.terminal_actions:
        assert action.args
    return first


def test_the_checks_see_a_plain_instruction() -> None:
    """The property checks below would also pass a reasoner that returns nothing; this one would not."""
    first = _check("put the apple in the fridge and turn off the light")
    assert {str(a) for a in first.terminal_actions} >= {"SwitchOff(LightSwitch)"}
    assert any(g.name == "Fridge" and "Apple" in g.contains for g in first.goals)


@settings(max_examples=150, deadline=None)
@given(st.text(max_size=200))
def test_any_text(text: str) -> None:
    _check(text)


@settings(max_examples=150, deadline=None)
@given(st.lists(st.sampled_from(WORDS), max_size=25))
def test_word_salad(words: list[str]) -> None:
    _check(" ".join(words))


@settings(max_examples=50, deadline=None)
@given(st.lists(st.text(alphabet="abcdefghijklmnopqrstuvwxyzABC", min_size=1, max_size=12), max_size=12),
       st.text(max_size=80))
def test_any_type_list(types: list[str], text: str) -> None:
    result = interpret(text, types, similarity=StringSimilarity())
    assert result == interpret(text, types, similarity=StringSimilarity())
