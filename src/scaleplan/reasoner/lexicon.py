"""Ordinary English words the offline reasoner knows: verbs, numbers, order words, fillers.

The words are data, in ``reasoner/data/vocabulary.yaml`` (general household English, not taken from
any benchmark's sentences); this module loads and checks that file once, at import, and holds the
mechanism. A verb maps to an :class:`Intent` (what the clause asks for); phrasal verbs are listed
with their particle ("turn off", "throw away"), which may also follow the object ("turn the light off").

>>> VERBS["refrigerate"], PHRASAL[("turn", "off")]
(<Intent.CHILL: 'chill'>, <Intent.SWITCH_OFF: 'switch_off'>)
>>> number_word("three"), number_word("12"), number_word("apple")
(3, 12, None)

The checks (``as_word``, ``as_type``, ...) also serve ``names.yaml`` (:mod:`scaleplan.reasoner.nouns`)
and ``categories.yaml`` (:mod:`scaleplan.reasoner.categories`). Every error names the file and the entry;
a bare on/off/yes/no, which YAML 1.1 reads as a boolean, is refused where a word is expected:

>>> shipped = data_text("vocabulary.yaml")
>>> for broken in (shipped.replace('[from, "off", out]', "[from, off, out]"),
...                shipped.replace("  drop: [drop,", "  dropped: [drop,")):
...     try:
...         load_vocabulary(broken)
...     except VocabularyError as error:
...         print(error)
vocabulary.yaml: source_words: a boolean (False), not a word: YAML reads a bare on/off/yes/no as one; quote the word
vocabulary.yaml: verbs: unknown intent 'dropped'
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from enum import Enum
from importlib import resources
from types import MappingProxyType
from typing import Any, TypeVar

import yaml

from scaleplan.errors import UnknownObjectError
from scaleplan.task import GoalState
from scaleplan.world import knowledge


class Intent(Enum):
    """What one clause asks for, before grounding."""

    PUT = "put"
    CHILL = "chill"
    HEAT = "heat"
    TOAST = "toast"
    COOK = "cook"
    SLICE = "slice"
    WASH = "wash"
    TRASH = "trash"
    SWITCH_ON = "switch_on"
    SWITCH_OFF = "switch_off"
    OPEN = "open"
    CLOSE = "close"
    BREAK = "break"
    FILL = "fill"
    EMPTY = "empty"
    PICK = "pick"
    DROP = "drop"
    THROW = "throw"
    PUSH = "push"
    PULL = "pull"
    MAKE = "make"  # causative: "make/get/leave/keep X <state>"
    COFFEE = "coffee"  # "make coffee": a mug in the coffee machine, switched on


class VocabularyError(ValueError):
    """A vocabulary data file that does not load; the message names the file and the entry."""


#: libyaml's parser when PyYAML was built with it (ten times faster at import), else the pure-Python one
_SafeLoader: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


class _UniqueKeyLoader(_SafeLoader):
    """A safe YAML loader that refuses a key given twice (the second would silently replace the first)."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        keys = [self.construct_object(k, deep=deep) for k, _ in node.value]
        for i, key in enumerate(keys):
            if key in keys[:i]:
                raise yaml.constructor.ConstructorError(None, None, f"{key!r} is given twice",
                                                        node.value[i][0].start_mark)
        return super().construct_mapping(node, deep=deep)


def data_text(name: str) -> str:
    """The text of the shipped data file ``reasoner/data/<name>``."""
    return resources.files("scaleplan.reasoner").joinpath("data", name).read_text("utf-8")


def read_data(source: str, text: str | None = None) -> Any:
    """The YAML document ``text`` (the shipped file ``source`` when None); a key given twice is an error."""
    try:
        return yaml.load(data_text(source) if text is None else text, Loader=_UniqueKeyLoader)  # a SafeLoader
    except yaml.YAMLError as error:
        raise VocabularyError(f"{source}: not valid YAML ({error})") from None


def _refuse_boolean(value: Any, source: str, where: str) -> None:
    if isinstance(value, bool):
        raise VocabularyError(f"{source}: {where}: a boolean ({value}), not a word: YAML reads a bare on/off/yes/no as "
                              "one; quote the word")


def as_word(value: Any, source: str, where: str, *, phrase: bool = False) -> str:
    """``value`` when it is one lower-case word (or, with ``phrase``, words separated by single spaces)."""
    _refuse_boolean(value, source, where)
    if not isinstance(value, str):
        raise VocabularyError(f"{source}: {where}: expected a word, got {value!r}")
    words = value.split()
    if not words or value != " ".join(words) or value != value.lower() or (len(words) > 1 and not phrase):
        raise VocabularyError(f"{source}: {where}: {value!r} is not a lower-case {'phrase' if phrase else 'word'}")
    return value


def as_words(value: Any, source: str, where: str, *, phrase: bool = False) -> tuple[str, ...]:
    """A YAML list of distinct words (phrases with ``phrase``), in order."""
    if not isinstance(value, list):
        raise VocabularyError(f"{source}: {where}: expected a list of words, got {value!r}")
    out: list[str] = []
    for item in value:
        word = as_word(item, source, where, phrase=phrase)
        if word in out:
            raise VocabularyError(f"{source}: {where}: {word!r} is given twice")
        out.append(word)
    return tuple(out)


def as_type(value: Any, source: str, where: str) -> str:
    """``value`` when it is an AI2-THOR object type, spelled exactly (``world/object_types.txt``)."""
    _refuse_boolean(value, source, where)
    if not isinstance(value, str):
        raise VocabularyError(f"{source}: {where}: expected an object type, got {value!r}")
    try:
        canonical = knowledge.object_type(value).name
    except UnknownObjectError as error:
        raise VocabularyError(f"{source}: {where}: {error}") from None
    if canonical != value:
        raise VocabularyError(f"{source}: {where}: {value!r} is spelled {canonical!r}")
    return value


def as_types(value: Any, source: str, where: str) -> tuple[str, ...]:
    """A non-empty YAML list of distinct AI2-THOR object types, in order."""
    if not isinstance(value, list) or not value:
        raise VocabularyError(f"{source}: {where}: expected a list of object types, got {value!r}")
    types = tuple(as_type(item, source, where) for item in value)
    if len(set(types)) != len(types):
        raise VocabularyError(f"{source}: {where}: a type is given twice")
    return types


def as_mapping(value: Any, source: str, where: str) -> dict[Any, Any]:
    """``value`` when it is a YAML mapping."""
    if not isinstance(value, dict):
        raise VocabularyError(f"{source}: {where}: expected a mapping, got {value!r}")
    return value


def as_sections(value: Any, source: str, sections: tuple[str, ...]) -> dict[str, Any]:
    """The file's top-level mapping, when its keys are exactly ``sections``."""
    data = as_mapping(value, source, "file")
    if set(data) != set(sections):
        unknown = ", ".join(sorted(map(str, set(data) - set(sections)))) or "none"
        missing = ", ".join(s for s in sections if s not in data) or "none"
        raise VocabularyError(f"{source}: file: expected the sections {', '.join(sections)} "
                              f"(unknown: {unknown}; missing: {missing})")
    return data


_T = TypeVar("_T")


def inverted(value: Any, source: str, section: str, key: Callable[[Any, str, str], _T], *,
             phrase: bool = False) -> dict[str, _T]:
    """A section written as ``key: [words]`` read as word -> key; a word may stand under one key only."""
    out: dict[str, _T] = {}
    for raw, words in as_mapping(value, source, section).items():
        meaning = key(raw, source, section)
        where = f"{section} {raw!r}"
        for word in as_words(words, source, where, phrase=phrase):
            if word in out:
                first = out[word]
                raise VocabularyError(f"{source}: {where}: {word!r} is also under {getattr(first, 'value', first)!r}")
            out[word] = meaning
    return out


def _as_intent(value: Any, source: str, where: str) -> Intent:
    name = as_word(value, source, where)
    try:
        return Intent(name)
    except ValueError:
        raise VocabularyError(f"{source}: {where}: unknown intent {value!r}") from None


def _as_state(value: Any, source: str, where: str) -> str:
    _refuse_boolean(value, source, where)
    try:
        return GoalState(value).value
    except ValueError:
        raise VocabularyError(f"{source}: {where}: unknown goal state {value!r}") from None


def _as_count(value: Any, source: str, where: str) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value <= 0:
        raise VocabularyError(f"{source}: {where}: expected a positive whole number, got {value!r}")
    return value


@dataclass(frozen=True)
class Lexicon:
    """The contents of ``vocabulary.yaml``, as this module exports them (``VERBS``, ``PHRASAL``, ...)."""

    verbs: Mapping[str, Intent]
    phrasal: Mapping[tuple[str, str], Intent]
    phrasal_only: frozenset[str]
    destination_words: frozenset[str]
    source_words: frozenset[str]
    state_words: Mapping[str, str]
    number_words: Mapping[str, int]
    all_words: frozenset[str]
    any_words: frozenset[str]
    near_words: frozenset[str]
    liquids: frozenset[str]
    pronouns: frozenset[str]
    sequential_words: frozenset[str]
    parallel_words: frozenset[str]
    fillers: frozenset[str]
    adjectives: frozenset[str]
    dirt_words: frozenset[str]
    interjections: frozenset[str]
    opposite_states: Mapping[GoalState, GoalState]


_WORD_SETS = ("phrasal_only", "destination_words", "source_words", "all_words", "any_words", "near_words", "liquids",
              "pronouns", "sequential_words", "parallel_words", "fillers", "adjectives", "dirt_words",
              "interjections")


def load_vocabulary(text: str | None = None, *, source: str = "vocabulary.yaml") -> Lexicon:
    """Parse and check the vocabulary (the shipped ``reasoner/data/vocabulary.yaml`` when ``text`` is None)."""
    data = as_sections(read_data(source, text), source,
                       ("verbs", "phrasal_verbs", "state_words", "number_words", "opposite_states", *_WORD_SETS))
    phrasal: dict[tuple[str, str], Intent] = {}
    for phrase, intent in inverted(data["phrasal_verbs"], source, "phrasal_verbs", _as_intent, phrase=True).items():
        verb, *particle = phrase.split()
        if len(particle) != 1:
            raise VocabularyError(f"{source}: phrasal_verbs {intent.value!r}: {phrase!r} is not 'verb particle'")
        phrasal[(verb, particle[0])] = intent
    numbers = {as_word(word, source, "number_words"): _as_count(count, source, f"number_words {word!r}")
               for word, count in as_mapping(data["number_words"], source, "number_words").items()}
    return Lexicon(
        verbs=MappingProxyType(inverted(data["verbs"], source, "verbs", _as_intent)),
        phrasal=MappingProxyType(phrasal),
        state_words=MappingProxyType(inverted(data["state_words"], source, "state_words", _as_state)),
        number_words=MappingProxyType(numbers),
        opposite_states=MappingProxyType({
            GoalState(_as_state(k, source, "opposite_states")): GoalState(_as_state(v, source, "opposite_states"))
            for k, v in as_mapping(data["opposite_states"], source, "opposite_states").items()}),
        **{name: frozenset(as_words(data[name], source, name)) for name in _WORD_SETS},
    )


_LEXICON = load_vocabulary()

#: Single-word verbs (lemma and common inflections) -> intent.
VERBS: Mapping[str, Intent] = _LEXICON.verbs
#: Phrasal verbs: (verb, particle) -> intent. The particle may come right after the
#: verb or after its object.
PHRASAL: Mapping[tuple[str, str], Intent] = _LEXICON.phrasal
#: Verbs that are only ever particles' hosts (never a verb on their own).
PHRASAL_ONLY: frozenset[str] = _LEXICON.phrasal_only
#: Prepositions that introduce where an object goes.
DESTINATION_WORDS: frozenset[str] = _LEXICON.destination_words
#: Prepositions that introduce where an object comes from (its source, not a goal).
SOURCE_WORDS: frozenset[str] = _LEXICON.source_words
#: Adjectives / participles naming a target state (used with MAKE and in verbless clauses) -> GoalState value.
STATE_WORDS: Mapping[str, str] = _LEXICON.state_words
#: Counts written as words ("a", "couple", "dozen"); see :func:`number_word`.
NUMBER_WORDS: Mapping[str, int] = _LEXICON.number_words
#: "all/every/each ..." -> every instance of the matched types.
ALL_WORDS: frozenset[str] = _LEXICON.all_words
#: "any/some ..." of a category -> any matching instance will do.
ANY_WORDS: frozenset[str] = _LEXICON.any_words
#: Prepositions that place an object near another, not in/on it.
NEAR_WORDS: frozenset[str] = _LEXICON.near_words
#: What a container holds, as in "a mug of coffee": not objects of their own.
LIQUIDS: frozenset[str] = _LEXICON.liquids
#: Words that refer back to the last object(s).
PRONOUNS: frozenset[str] = _LEXICON.pronouns
#: Clause-leading words saying the clause must follow the previous one.
SEQUENTIAL_WORDS: frozenset[str] = _LEXICON.sequential_words
#: Words saying clauses may run at the same time.
PARALLEL_WORDS: frozenset[str] = _LEXICON.parallel_words
#: Words that carry no task content.
FILLERS: frozenset[str] = _LEXICON.fillers
#: Adjectives that do not change the object type.
ADJECTIVES: frozenset[str] = _LEXICON.adjectives
#: Words that open a request without being part of it ("yo, can you ...").
INTERJECTIONS: frozenset[str] = _LEXICON.interjections
#: Words saying a thing is dirty ("filthy", "covered in ..."), in a statement of how things are.
DIRT_WORDS: frozenset[str] = _LEXICON.dirt_words
#: A state said to hold -> the state a person saying so wants instead ("it's stone cold": hot).
OPPOSITE_STATES: Mapping[GoalState, GoalState] = _LEXICON.opposite_states


def number_word(word: str) -> int | None:
    """A count written as a word or digits, else None."""
    if word.isdigit():
        value = int(word)
        return value if 0 < value < 100 else None
    return NUMBER_WORDS.get(word)
