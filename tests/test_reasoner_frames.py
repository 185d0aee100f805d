"""The parse-based frame reader: kinds of language the word-level reader missed (sentences written here).

Each row: built-in scene, instruction, expected goal entries (shorthand as in test_reasoner_table.py).
"""

from __future__ import annotations

import pytest
from tests.test_reasoner_table import goal, scene

from scaleplan.reasoner import interpret
from scaleplan.reasoner.clauses import Link
from scaleplan.reasoner.frames import normalise, read_frames, vocabulary
from scaleplan.reasoner.similarity import StringSimilarity

K, L, B, W = "kitchen", "living_room", "bedroom", "bathroom"

ROWS = [
    # light verbs and nominalisations
    (K, "Give the mug a good scrub", ["Mug=CLEANED"]),
    (K, "Could you give the plate a quick rinse?", ["Plate=CLEANED"]),
    # placing verbs whose meaning depends on the place
    (K, "Drop the apple into the bowl", ["Bowl<Apple"]),
    (K, "Pop the egg in the fridge", ["Fridge<Egg"]),
    (K, "Chuck the bread in the bin", ["GarbageCan<Bread"]),
    (K, "Take the pot off the stove", ["Pot=PICKED"]),
    # the thing placed as the subject
    (K, "The knife goes in the drawer", ["Drawer<Knife"]),
    # informal spellings
    (K, "cn u put the apple in the fridge pls", ["Fridge<Apple"]),
    # negation: a constraint, or a state to keep
    (K, "Don't open the fridge but put the apple on the counter", ["CounterTop<Apple"]),
    (K, "Put the tomato in the fridge but don't shut the door", ["Fridge<Tomato=OPENED"]),
    (K, "Make sure the tap is not running", ["Faucet=OFF"]),
    # conditions and order
    (K, "After washing the mug, put it in the cabinet", ["Mug=CLEANED", "Cabinet<Mug"]),
    # a misparsed imperative ("Slice" as a noun) is still a verb
    (K, "Slice tomato and put in fridge", ["Tomato=SLICED", "Fridge<TomatoSliced"]),
]


@pytest.mark.parametrize(("scene_name", "instruction", "goals"), ROWS, ids=[r[1][:40] for r in ROWS])
def test_frames_read(scene_name: str, instruction: str, goals: list[str]) -> None:
    result = interpret(instruction, scene(scene_name), similarity=StringSimilarity())
    assert result.goals == tuple(goal(g) for g in goals), (result.goals, result.notes)


def test_order_from_the_tree() -> None:
    frames = read_frames("Put it in the cabinet after washing it")
    assert [f.link for f in frames] == [Link.START, Link.BEFORE_PREVIOUS]
    frames = read_frames("Turn off the lights before you leave, then close the door")
    assert frames[-1].link == Link.SEQUENTIAL


def test_locatives_come_out_of_the_request() -> None:
    frame = read_frames("Put the knife that is on the counter in the drawer")[0]
    assert " ".join(frame.tokens) == "put the knife in the drawer"
    assert frame.locatives and frame.locatives[0][1] == "on"


def test_scene_decides_between_two_places() -> None:
    # the kitchen's apple lies on the counter: "on the counter" picks out the apple, the bowl is the place
    result = interpret("Put the apple on the counter in the bowl", scene(K), similarity=StringSimilarity())
    assert [str(g) for g in result.goals] == ["Bowl contains Apple"]
    assert any("picks out" in n for n in result.notes)


def test_negation_is_not_obeyed() -> None:
    result = interpret("Don't switch on the light", scene(K), similarity=StringSimilarity())
    assert result.goals == ()


def test_informal_words_are_ordinary_words() -> None:
    assert normalise("cn u shut the lappy pls") == "can you shut the laptop please"


def test_vocabulary_refuses_yaml_booleans() -> None:
    vocab = vocabulary()
    assert "on" in vocab.goal_prepositions and "off" in vocab.source_prepositions
    assert "true" not in vocab.goal_prepositions
    from importlib import resources

    from scaleplan.reasoner.frames import load_frame_words

    text = resources.files("scaleplan.reasoner").joinpath("data/frames.yaml").read_text("utf-8")
    assert '"on"' in text
    with pytest.raises(ValueError, match="boolean"):
        load_frame_words(text.replace('"on"', "on", 1))


def test_partial_understanding_is_reported() -> None:
    result = interpret("Put the apple in the fridge and launch the rocket to the moon", scene(K),
                       similarity=StringSimilarity())
    assert [str(g) for g in result.goals] == ["Fridge contains Apple"]
    assert result.partial and "rocket" in " ".join(result.ungrounded)
    assert result.confidence < 1.0


def test_ambiguous_word_gives_a_question() -> None:
    # a type list with both kinds of lamp (the built-in bedroom has only a desk lamp)
    result = interpret("Turn on the lamp", ("DeskLamp", "FloorLamp", "Bed"), similarity=StringSimilarity())
    assert any(q.startswith("Which lamp") for q in result.questions)


def test_whole_area_clears_to_usual_places() -> None:
    result = interpret("Clear the counter", scene(K), similarity=StringSimilarity())
    assert [str(g) for g in result.goals] == ["CounterTop is EMPTY"]
    on_counter = {o.object_type for o in scene(K).objects
                  if o.parent and scene(K).get(o.parent).object_type == "CounterTop" and "pickupable" in o.flags}
    moved = {a.args[0] for a in result.terminal_actions if a.skill == "PutObject"}
    assert moved == on_counter and all(a.args[1] != "CounterTop" for a in result.terminal_actions)
