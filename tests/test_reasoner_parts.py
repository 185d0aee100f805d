"""The offline reasoner's parts: names, categories, clauses, similarity (string and embedding)."""

from __future__ import annotations

import pytest

from scaleplan.reasoner import interpret
from scaleplan.reasoner.categories import CATEGORIES, CATEGORY_NAMES, members
from scaleplan.reasoner.clauses import Link, intent_of, split_clauses, tokenize, verb_lemma
from scaleplan.reasoner.lexicon import Intent
from scaleplan.reasoner.nouns import SYNONYMS, NounIndex, singular, split_camel
from scaleplan.reasoner.similarity import (
    ChainedSimilarity,
    EmbeddingSimilarity,
    StringSimilarity,
    embedding_available,
    string_score,
)
from scaleplan.task import GoalEntry
from scaleplan.world import knowledge
from scaleplan.world.library import load_scene

ALL_TYPES = tuple(t.name for t in knowledge.object_types())


@pytest.mark.parametrize(
    ("word", "expected"),
    [("tomatoes", "tomato"), ("knives", "knife"), ("boxes", "box"), ("glasses", "glass"), ("dishes", "dish"),
     ("potatoes", "potato"), ("shelves", "shelf"), ("batteries", "battery"), ("apple", "apple"), ("bus", "bus"),
     ("lettuce", "lettuce"), ("pillows", "pillow")],
)
def test_singular(word: str, expected: str) -> None:
    assert singular(word) == expected


def test_split_camel() -> None:
    assert split_camel("StoveBurner") == ("stove", "burner")
    assert split_camel("TVStand") == ("tv", "stand")
    assert split_camel("CD") == ("cd",)
    assert split_camel("ToiletPaperHanger") == ("toilet", "paper", "hanger")


def test_every_type_answers_to_its_own_name() -> None:
    index = NounIndex(ALL_TYPES)
    for name in ALL_TYPES:
        spaced = " ".join(split_camel(name))
        for text in (spaced, spaced.replace(" ", ""), name.lower()):
            found = index.mentions(text.split())
            assert [m.types for m in found] == [(name,)], (text, found)


def test_synonyms_and_categories_name_known_types() -> None:
    known = set(ALL_TYPES)
    for phrase, candidates in SYNONYMS.items():
        assert set(candidates) <= known, phrase
    for category in CATEGORIES.values():
        assert category.listed <= known, category.name
    assert set(CATEGORY_NAMES.values()) <= set(CATEGORIES)


def test_synonym_prefers_the_first_type_present() -> None:
    assert NounIndex(("DiningTable", "SideTable")).mentions(["table"])[0].types == ("DiningTable", "SideTable")
    assert NounIndex(("SideTable", "Desk")).mentions(["table"])[0].types[0] == "SideTable"
    assert NounIndex(("Apple",)).mentions(["table"]) == []


def test_plural_compound_and_synonym_lookup() -> None:
    index = NounIndex(("GarbageCan", "DishSponge", "Knife", "Tomato"))
    found = index.mentions(tokenize("two trash cans, the dish sponges and knives and tomatoes"))
    assert [(m.types, m.plural) for m in found] == [
        (("GarbageCan",), True), (("DishSponge",), True), (("Knife",), True), (("Tomato",), True)]


def test_categories_come_from_lists_and_knowledge_flags() -> None:
    kitchen = load_scene("kitchen").types
    assert members("utensils", kitchen) == ("Fork", "Knife", "Spoon")
    assert members("heating appliance", kitchen) == ("CoffeeMachine", "Microwave", "StoveBurner", "Toaster")
    assert members("food", kitchen) == ("Apple", "Bread", "Egg", "Lettuce", "Potato", "Tomato")
    assert "Mug" in members("fragile", kitchen) and "Fridge" not in members("fragile", kitchen)
    assert members("electronics", load_scene("living_room").types) == (
        "CellPhone", "Laptop", "RemoteControl", "Television")
    assert members("spaceships", kitchen) == ()


def test_tokenize_and_verbs() -> None:
    assert tokenize("Put the dish-sponge in the sink, then turn OFF the light!") == (
        "put", "the", "dish", "sponge", "in", "the", "sink", ",", "then", "turn", "off", "the", "light", "!")
    assert intent_of("washing") == Intent.WASH and intent_of("sliced") == Intent.SLICE
    assert intent_of("chopped") == Intent.SLICE and intent_of("scrubbing") == Intent.WASH
    assert verb_lemma("placed") == "place" and verb_lemma("apple") is None


def test_lists_do_not_split_but_verbs_do() -> None:
    clauses = split_clauses(tokenize("put the apple, the egg and the bread in the fridge and close it"))
    assert [" ".join(c.tokens) for c in clauses] == ["put the apple the egg and the bread in the fridge", "close it"]
    assert [c.link for c in clauses] == [Link.START, Link.UNORDERED]


def test_string_similarity_threshold() -> None:
    sim = StringSimilarity()
    assert sim.nearest("fridg", ("Fridge", "Faucet")) == ("Fridge", 0.909)
    assert sim.nearest("microwav", ("Microwave",))[0] == "Microwave"  # type: ignore[index]
    assert sim.nearest("qqq", ALL_TYPES) is None
    assert sim.nearest("", ALL_TYPES) is None
    assert StringSimilarity(threshold=0.99).nearest("fridg", ("Fridge",)) is None
    assert string_score("abc", "abc") == 1.0 and string_score("", "abc") == 0.0


def test_chained_similarity_takes_the_first_answer() -> None:
    class Fixed:
        name = "fixed"

        def nearest(self, phrase: str, types: object) -> tuple[str, float] | None:
            return ("Apple", 0.5)

    chained = ChainedSimilarity((StringSimilarity(), Fixed()))
    assert chained.nearest("fridg", ("Fridge", "Apple")) == ("Fridge", 0.909)
    assert chained.nearest("zzzz", ("Fridge", "Apple")) == ("Apple", 0.5)
    assert chained.name == "string+fixed"


def test_a_custom_similarity_backend_grounds_unknown_words() -> None:
    class Always:
        name = "always"

        def nearest(self, phrase: str, types: object) -> tuple[str, float] | None:
            return ("Fridge", 1.0) if phrase == "cooler" else None

    result = interpret("put the apple in the cooler", ("Apple", "Fridge"), similarity=Always())
    assert result.goals == (GoalEntry("Fridge", ("Apple",)),)
    assert any("cooler" in n and "always" in n for n in result.notes)


needs_embed = pytest.mark.skipif(not embedding_available(), reason="the scaleplan[embed] extra is not installed")


@needs_embed
def test_embedding_similarity_finds_meaning() -> None:
    sim = EmbeddingSimilarity()
    types = ("Fridge", "Apple", "Television", "Sofa", "Laptop", "Mug", "CounterTop")
    assert sim.nearest("refrigerator unit", types)[0] == "Fridge"  # type: ignore[index]
    assert sim.nearest("coffee mug", types)[0] == "Mug"  # type: ignore[index]
    assert sim.nearest("asdfgh", types) is None
    assert EmbeddingSimilarity().nearest("refrigerator unit", types) == sim.nearest("refrigerator unit", types)


@needs_embed
def test_default_similarity_uses_embeddings_after_strings() -> None:
    result = interpret("put the mobile telephone in the box", load_scene("living_room"))
    assert result.goals == (GoalEntry("Box", ("CellPhone",)),)
    result = interpret("put the cup in the fridge", load_scene("kitchen"))  # no Cup in this kitchen
    assert result.goals == (GoalEntry("Fridge", ("Mug",)),)
    assert any("embedding" in n for n in result.notes)


@needs_embed
def test_embedding_backend_on_junk_never_raises() -> None:
    from hypothesis import given, settings
    from hypothesis import strategies as st

    kitchen = load_scene("kitchen")

    @settings(max_examples=30, deadline=None)
    @given(st.text(max_size=60))
    def check(text: str) -> None:
        assert interpret(text, kitchen) == interpret(text, kitchen)

    check()


def test_a_negated_clause_after_and_is_left_out_not_obeyed() -> None:
    from scaleplan.reasoner import interpret

    reading = interpret("put the apple in the fridge and don't open the microwave",
                        ["Apple", "Fridge", "Microwave", "CounterTop"])
    assert [str(a) for a in reading.terminal_actions] == ["PutObject(Apple, Fridge)"]
    assert all(g.name != "Microwave" for g in reading.goals)


@pytest.mark.parametrize(
    ("loader", "file", "old", "new", "message"),
    [
        ("vocabulary", "vocabulary.yaml", '[from, "off", out]', "[from, off, out]", "boolean"),
        ("names", "names.yaml", "fridge: [Fridge]", "fridge: [Refrigerator]", "Refrigerator"),
        ("categories", "categories.yaml", "members: [Apple]", "members: [Applle]", "Applle"),
    ],
)
def test_broken_vocabulary_files_are_refused(loader: str, file: str, old: str, new: str, message: str) -> None:
    from scaleplan.reasoner.categories import load_categories
    from scaleplan.reasoner.lexicon import VocabularyError, data_text, load_vocabulary
    from scaleplan.reasoner.nouns import load_names

    text = data_text(file)
    assert old in text
    load = {"vocabulary": load_vocabulary, "names": load_names, "categories": load_categories}[loader]
    load(text)  # the shipped file loads
    with pytest.raises(VocabularyError, match=message):
        load(text.replace(old, new, 1))
