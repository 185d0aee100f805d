"""Noun phrases -> the scene's object types.

Names come first from the type names themselves (CamelCase split, and joined:
``DishSponge`` answers to "dish sponge" and "dishsponge"), then from general
English synonyms, each listing candidate types in order of preference (the first
one present in the scene wins), then from category names (:mod:`categories`).
Plurals are reduced to the singular before lookup. The synonyms, the words for
pieces, the irregular plurals and the synonyms that are plural are data, in
``reasoner/data/names.yaml``, loaded and checked once at import; this module
holds the mechanism.

>>> index = NounIndex(("Fridge", "Apple", "DishSponge", "GarbageCan", "CounterTop"))
>>> [m.types for m in index.mentions("the dish sponge and two apples".split())]
[('DishSponge',), ('Apple',)]
>>> index.mentions(["refrigerator"])[0].types
('Fridge',)
>>> singular("knives"), singular("tomatoes"), singular("boxes"), singular("glasses")
('knife', 'tomato', 'box', 'glass')
"""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from types import MappingProxyType

from scaleplan.reasoner.categories import CATEGORY_NAMES
from scaleplan.reasoner.lexicon import (
    VocabularyError,
    as_mapping,
    as_sections,
    as_types,
    as_word,
    as_words,
    read_data,
)

_CAMEL = re.compile(r"[A-Z]+(?=[A-Z][a-z]|$)|[A-Z]?[a-z]+|[0-9]+")


@dataclass(frozen=True)
class Names:
    """The contents of ``names.yaml``, as this module exports them (``SYNONYMS``, ``PIECE_WORDS``)."""

    synonyms: Mapping[str, tuple[str, ...]]
    piece_words: frozenset[str]
    irregular_plurals: Mapping[str, str]
    plural_synonyms: frozenset[str]


def load_names(text: str | None = None, *, source: str = "names.yaml") -> Names:
    """Parse and check the names (the shipped ``reasoner/data/names.yaml`` when ``text`` is None).

    >>> from scaleplan.reasoner.lexicon import data_text
    >>> try:
    ...     load_names(data_text("names.yaml").replace("fridge: [Fridge]", "fridge: [Refrigerator]"))
    ... except VocabularyError as error:
    ...     print(error)
    names.yaml: synonym 'fridge': unknown object type 'Refrigerator'
    """
    data = as_sections(read_data(source, text), source,
                       ("synonyms", "piece_words", "irregular_plurals", "plural_synonyms"))
    synonyms: dict[str, tuple[str, ...]] = {}
    for phrase, types in as_mapping(data["synonyms"], source, "synonyms").items():
        name = as_word(phrase, source, "synonyms", phrase=True)
        synonyms[name] = as_types(types, source, f"synonym {name!r}")
    irregular = {as_word(plural, source, "irregular_plurals"): as_word(single, source, f"irregular_plurals {plural!r}")
                 for plural, single in as_mapping(data["irregular_plurals"], source, "irregular_plurals").items()}
    plural_synonyms = frozenset(as_words(data["plural_synonyms"], source, "plural_synonyms"))
    unknown = sorted(plural_synonyms - set(synonyms))
    if unknown:
        raise VocabularyError(f"{source}: plural_synonyms: {unknown[0]!r} is no synonym")
    return Names(synonyms=MappingProxyType(synonyms),
                 piece_words=frozenset(as_words(data["piece_words"], source, "piece_words")),
                 irregular_plurals=MappingProxyType(irregular), plural_synonyms=plural_synonyms)


_NAMES = load_names()

#: General English names for AI2-THOR types: phrase -> candidate types, preferred first.
SYNONYMS: Mapping[str, tuple[str, ...]] = _NAMES.synonyms
#: Words that make a sliceable type's pieces ("tomato slices", "sliced bread").
PIECE_WORDS: frozenset[str] = _NAMES.piece_words
_IRREGULAR = _NAMES.irregular_plurals


def split_camel(name: str) -> tuple[str, ...]:
    """``"StoveBurner"`` -> ``("stove", "burner")``; ``"TVStand"`` -> ``("tv", "stand")``."""
    return tuple(part.lower() for part in _CAMEL.findall(name))


def singular(word: str) -> str:
    """A plural English noun's singular (rule-based; unchanged when it does not look plural)."""
    if word in _IRREGULAR:
        return _IRREGULAR[word]
    if len(word) <= 3 or word.endswith(("ss", "us", "is")):
        return word
    if word.endswith("ies"):
        return word[:-3] + "y"
    if word.endswith("ves"):
        return word[:-3] + "fe" if word[:-3].endswith("i") else word[:-3] + "f"
    if word.endswith(("oes", "xes", "ches", "shes", "sses", "zes")):
        return word[:-2]
    if word.endswith("s"):
        return word[:-1]
    return word


@dataclass(frozen=True)
class NounSense:
    """What a name can mean: candidate types (preferred first) or a category name."""

    types: tuple[str, ...] = ()
    category: str | None = None


@dataclass(frozen=True)
class Mention:
    """A noun phrase found in a token list: tokens [start, end), its types, how it was written."""

    start: int
    end: int
    text: str
    types: tuple[str, ...]
    category: str | None = None
    plural: bool = False
    pieces: bool = False


class NounIndex:
    """Names of one scene's types (plus the types' pieces), for longest-match lookup."""

    def __init__(self, scene_types: Iterable[str], extra_types: Iterable[str] = ()) -> None:
        self.types: tuple[str, ...] = tuple(sorted(set(scene_types) | set(extra_types)))
        present = set(self.types)
        phrases: dict[tuple[str, ...], NounSense] = {}
        for phrase, category in sorted(CATEGORY_NAMES.items()):
            phrases[tuple(phrase.split())] = NounSense(category=category)
        for phrase, candidates in sorted(SYNONYMS.items()):
            chosen = tuple(t for t in candidates if t in present)
            if chosen:
                phrases[tuple(phrase.split())] = NounSense(types=chosen)  # preferred first
        for name in self.types:  # type names win over synonyms and categories
            words = split_camel(name)
            phrases[words] = NounSense(types=(name,))
            phrases[("".join(words),)] = NounSense(types=(name,))
        self._phrases: Mapping[tuple[str, ...], NounSense] = MappingProxyType(phrases)
        self._longest = max((len(p) for p in phrases), default=1)
        self.vocabulary: frozenset[str] = frozenset(w for p in phrases for w in p)

    def lookup(self, words: Sequence[str]) -> NounSense | None:
        return self._phrases.get(tuple(words))

    def normal(self, word: str) -> tuple[str, bool]:
        """The word as the index knows it and whether it was plural: "tomatoes" -> ("tomato", True)."""
        if word in self.vocabulary and (word, ) in self._phrases:
            return word, False
        single = singular(word)
        if single != word and single in self.vocabulary:
            return single, True
        if word.endswith("es") and word[:-1] in self.vocabulary:
            return word[:-1], True
        return word, False

    def mentions(self, tokens: Sequence[str]) -> list[Mention]:
        """Longest-first, left-to-right matches of known names in ``tokens``."""
        normal = [self.normal(t) for t in tokens]
        found: list[Mention] = []
        i = 0
        while i < len(tokens):
            for size in range(min(self._longest, len(tokens) - i), 0, -1):
                words = [w for w, _ in normal[i : i + size]]
                sense = self.lookup(words)
                if sense is None and size > 1 and normal[i + size - 1][1]:
                    continue
                if sense is not None:
                    plural = normal[i + size - 1][1] or tokens[i + size - 1] in _NAMES.plural_synonyms
                    found.append(Mention(i, i + size, " ".join(tokens[i : i + size]), sense.types,
                                         sense.category, plural=plural))
                    i += size
                    break
            else:
                i += 1
        return found


@cache
def object_words() -> frozenset[str]:
    """Every word of every AI2-THOR type name and of the English names for them ("lettuce", "watering")."""
    from scaleplan.world.knowledge import object_types

    words = {w.lower() for t in object_types() for w in split_camel(t.name)}
    words |= {w for phrase in SYNONYMS for w in phrase.split()}
    return frozenset(words)


@cache
def object_phrases() -> frozenset[str]:
    """Two-word names of AI2-THOR types and their English names ("watering can", "paper towel")."""
    from scaleplan.world.knowledge import object_types

    names = [" ".join(split_camel(t.name)).lower() for t in object_types()] + list(SYNONYMS)
    return frozenset(" ".join(n.split()[:2]) for n in names if len(n.split()) >= 2)


def names_object(tokens: Sequence[str], at: int) -> bool:
    """Whether the words at ``at`` begin an object's name ("watering can"), so are no verb."""
    return " ".join(tokens[at : at + 2]) in object_phrases()
