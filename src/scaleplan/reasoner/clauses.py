"""Splitting an instruction into clauses and reading their order words.

Sentences always split; ``,`` / ``and`` / ``or`` split only when a verb (or an order
word) follows, so "the apple, the egg and the bread" stays one list. Order words
set each clause's link to the one before it:

* ``then``, ``after that``, ``next``, ``finally``, ``first ... then`` -> sequential;
* ``while``, ``meanwhile``, ``simultaneously``, ``at the same time``, ``in parallel`` -> parallel;
* ``X after Y`` (mid-sentence) -> Y comes first (reversed);
* otherwise unordered ("and").

>>> [(c.link.value, " ".join(c.tokens)) for c in split_clauses(tokenize("Wash the mug, then put it away."))]
[('start', 'wash the mug'), ('sequential', 'put it away')]
>>> [c.link.value for c in split_clauses(tokenize("Open the fridge while turning on the TV"))]
['start', 'parallel']
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum

from scaleplan.reasoner.lexicon import PHRASAL, PHRASAL_ONLY, VERBS, Intent
from scaleplan.reasoner.nouns import names_object

_TOKEN = re.compile(r"[a-z0-9]+|[.,;!?]")
_HARD = frozenset({".", ";", "!", "?"})
_SOFT = frozenset({",", "and", "or", "plus", "but"})
_MAX_TOKENS = 2000  # longer text is cut; the cut is reported as a note by interpret()

_SEQ_STARTERS: tuple[tuple[str, ...], ...] = (
    ("and", "then"), ("then",), ("after", "that"), ("after", "this"), ("afterwards",), ("afterward",),
    ("next",), ("finally",), ("lastly",), ("later",), ("subsequently",), ("and", "finally"), ("and", "lastly"),
    ("once", "done"), ("when", "done"), ("once", "finished"), ("when", "finished"), ("after", "which"),
    ("and", "after", "that"), ("and", "next"), ("second",), ("secondly",), ("third",), ("thirdly",),
    ("last",), ("eventually",), ("before", "that"),
)
_PAR_STARTERS: tuple[tuple[str, ...], ...] = (
    ("while",), ("whilst",), ("meanwhile",), ("simultaneously",), ("concurrently",), ("and", "meanwhile"),
    ("and", "simultaneously"), ("at", "the", "same", "time"), ("and", "at", "the", "same", "time"),
    ("in", "parallel"), ("parallelly",), ("and", "parallelly"), ("and", "in", "parallel"), ("and", "while"),
    ("in", "the", "meantime"),
)
_PAR_ANYWHERE: tuple[tuple[str, ...], ...] = (
    ("at", "the", "same", "time"), ("in", "parallel"), ("parallelly",), ("simultaneously",), ("concurrently",),
    ("together",),
)
_FIRST_WORDS: tuple[tuple[str, ...], ...] = (("first", "of", "all"), ("first",), ("firstly",), ("to", "start"),
                                             ("to", "begin"), ("begin", "by"), ("start", "by"))
_PLACE_WORDS = frozenset({"in", "into", "inside", "on", "onto", "to", "under"})
#: Verbs that are not also common nouns, so they can start a clause without "and".
_RUN_ON_VERBS = frozenset({"put", "turn", "switch", "slice", "wash", "rinse", "open", "close", "throw", "pick",
                           "grab", "heat", "chill", "cook", "fry", "boil", "chop", "bring", "take", "move", "place"})
_TRAILING_SEQ = frozenset({"afterwards", "afterward", "later", "last", "finally", "next", "after"})
_REVERSERS = frozenset({"after", "once"})  # "X after Y": Y first
_SKIP_BEFORE_VERB = frozenset({"please", "also", "then", "now", "kindly", "and", "but", "go", "just", "you", "can",
                               "could", "would", "robot", "robots", "should", "must", "will", "to", "i", "want",
                               "need", "lets", "let", "us", "me", "we", "carefully", "quickly", "immediately",
                               "next", "finally", "lastly", "first", "firstly"})
_NEGATION = frozenset({"don", "t", "dont", "never", "not"})  # skipped to find the verb; interpret drops the clause


class Link(Enum):
    """How a clause relates to the clause before it."""

    START = "start"
    UNORDERED = "unordered"
    SEQUENTIAL = "sequential"
    PARALLEL = "parallel"
    BEFORE_PREVIOUS = "before_previous"  # "put it away after washing it": this clause runs first


@dataclass(frozen=True)
class RawClause:
    tokens: tuple[str, ...]
    link: Link
    parallel_marked: bool = False  # "... at the same time" inside the clause
    source: str = ""  # the words as written (for matching household knowledge)
    described: bool = False  # a statement of how things are ("my phone's switched off"), not a request
    aside: bool = False  # the speaker talking about themselves ("I've hated them for years")
    unknown_verb: str = ""  # a verb the vocabulary does not know, left out of the words
    places: tuple[str, ...] = ()  # where the things it names are ("the cutlery *in the sink*"), as words
    denied: bool = False  # says a thing should not be as it is ("the knife shouldn't be on the counter")


def tokenize(text: str) -> tuple[str, ...]:
    """Lower-case word and punctuation tokens; hyphens and apostrophes split words.

    >>> tokenize("Put the dish-sponge in the sink, then turn OFF the light!")[:5]
    ('put', 'the', 'dish', 'sponge', 'in')
    """
    text = text.lower().replace("&", " and ").replace("'s", " ").replace("'", " ")
    return tuple(_TOKEN.findall(text))[:_MAX_TOKENS]


def verb_lemma(word: str) -> str | None:
    """The verb a word inflects, when it is one the lexicon knows ("washing" -> "wash")."""
    if word in VERBS or word in PHRASAL_ONLY or any(word == v for v, _ in PHRASAL):
        return word
    candidates = []
    if word.endswith("ing") and len(word) > 5:
        stem = word[:-3]
        candidates += [stem, stem + "e", stem[:-1] if len(stem) > 2 and stem[-1] == stem[-2] else stem]
    if word.endswith("ed") and len(word) > 4:
        stem = word[:-2]
        candidates += [stem, stem + "e", word[:-1], stem[:-1] if len(stem) > 2 and stem[-1] == stem[-2] else stem]
    if word.endswith("s") and len(word) > 3:
        candidates += [word[:-1], word[:-2]]
    for candidate in candidates:
        if candidate in VERBS or candidate in PHRASAL_ONLY or any(candidate == v for v, _ in PHRASAL):
            return candidate
    return None


def starts_with_verb(tokens: tuple[str, ...], at: int) -> bool:
    """Whether a verb opens the text at ``at`` (after politeness and order words)."""
    i = at
    while i < len(tokens) and (tokens[i] in _SKIP_BEFORE_VERB or tokens[i].isdigit() or tokens[i] in _NEGATION
                               or tokens[i : i + 2] == ("do", "not")):  # "... and don't open X": its own clause
        i += 1
    if i >= len(tokens) or names_object(tokens, i):
        return False
    lemma = verb_lemma(tokens[i])
    return lemma is not None and (lemma in VERBS or lemma in PHRASAL_ONLY or _has_particle(tokens, i))


def _has_particle(tokens: tuple[str, ...], i: int) -> bool:
    return i + 1 < len(tokens) and (tokens[i], tokens[i + 1]) in PHRASAL


def _match(tokens: tuple[str, ...], at: int, patterns: tuple[tuple[str, ...], ...]) -> int:
    """Length of the longest pattern found at ``at`` (0 if none)."""
    best = 0
    for pattern in patterns:
        if tokens[at : at + len(pattern)] == pattern:
            best = max(best, len(pattern))
    return best


def _remove_all(tokens: tuple[str, ...], patterns: tuple[tuple[str, ...], ...]) -> tuple[tuple[str, ...], bool]:
    out: list[str] = []
    found = False
    i = 0
    while i < len(tokens):
        size = _match(tokens, i, patterns)
        if size:
            found = True
            i += size
        else:
            out.append(tokens[i])
            i += 1
    return tuple(out), found


def split_clauses(tokens: tuple[str, ...]) -> list[RawClause]:
    """Clauses in text order, each with its link to the previous clause."""
    pieces: list[tuple[list[str], Link]] = [([], Link.START)]
    i = 0
    while i < len(tokens):
        token = tokens[i]
        current = pieces[-1][0]
        link: Link | None = None
        size = 0
        if token in _HARD:
            link, size = Link.UNORDERED, 1
        elif (size := _match(tokens, i, _SEQ_STARTERS)) and (starts_with_verb(tokens, i + size) or not current):
            link = Link.SEQUENTIAL
        elif (size := _match(tokens, i, _PAR_STARTERS)) and (starts_with_verb(tokens, i + size) or not current):
            link = Link.PARALLEL
        elif token in _REVERSERS and current and starts_with_verb(tokens, i + 1):
            link, size = Link.BEFORE_PREVIOUS, 1
        elif token == "before" and current and starts_with_verb(tokens, i + 1):
            link, size = Link.SEQUENTIAL, 1
        elif token in _SOFT and (starts_with_verb(tokens, i + 1) or _another_placement(current, tokens, i + 1)):
            link, size = Link.UNORDERED, 1
        elif token in _RUN_ON_VERBS and len(current) >= 3 and current[-1] not in _SKIP_BEFORE_VERB \
                and any(t in _PLACE_WORDS for t in current) and starts_with_verb(tokens, i):
            link, size = Link.UNORDERED, 0  # "put the apple in the fridge put the egg ...": a new clause
        elif token == "with" and current and i + 1 < len(tokens) and tokens[i + 1].endswith("ing") \
                and starts_with_verb(tokens, i + 1):
            link, size = Link.PARALLEL, 1  # "slice the tomato simultaneously with washing the bowl"
        if link is None:
            current.append(token)
            i += 1
            continue
        if current:
            pieces.append(([], link))
        elif link in (Link.SEQUENTIAL, Link.PARALLEL) and pieces[-1][1] in (Link.UNORDERED, Link.START):
            # "..., then ..." / ". Then ...": the order word decides the link of the clause it opens
            pieces[-1] = (current, link if len(pieces) > 1 else Link.START)
        i += size
    clauses: list[RawClause] = []
    for words, link in pieces:
        cleaned = _strip_first(tuple(words))
        cleaned, parallel = _remove_all(cleaned, _PAR_ANYWHERE)
        cleaned = tuple(t for t in cleaned if t != ",")
        if len(cleaned) > 1 and cleaned[-1] in _TRAILING_SEQ:  # "... and switch off the light afterwards"
            cleaned = cleaned[:-1]
            link = Link.SEQUENTIAL if link in (Link.UNORDERED, Link.START) else link
        if cleaned:
            clauses.append(RawClause(cleaned, link if clauses else Link.START, parallel))
    return clauses


def _another_placement(current: list[str], tokens: tuple[str, ...], at: int) -> bool:
    """"put the statue on the shelf and the watch in the box": a second object-and-place pair, verb left out."""
    if not any(t in _PLACE_WORDS for t in current):
        return False
    end = at
    while end < len(tokens) and tokens[end] not in _HARD and tokens[end] not in _SOFT:
        end += 1
    segment = tokens[at:end]
    return len(segment) > 1 and segment[0] not in _PLACE_WORDS and any(t in _PLACE_WORDS for t in segment[1:])


def _strip_first(tokens: tuple[str, ...]) -> tuple[str, ...]:
    return tokens[_match(tokens, 0, _FIRST_WORDS) :]


def intent_of(word: str) -> Intent | None:
    """The intent a single-word verb names, if any."""
    lemma = verb_lemma(word)
    return VERBS.get(lemma) if lemma is not None else None
