"""Household common sense: what a sentence says people need, as goal entries grounded in a scene.

The knowledge is data (``data/household_needs.yaml``, described in ``docs/household-knowledge.md``):
entries for needs and situations ("going to bed", "guests are coming", "a headache"), each with cue
phrases, example phrasings and goal templates over object *roles* ("lamps", "screens", "dirty dishes").
This module holds the mechanisms: loading and validating that file, matching a text against the
entries (cue phrases, then sentence-embedding similarity to the examples), and grounding each
matched entry's templates in the scene's actual objects, keeping only goals that can be reached.
Where things usually belong (``into: home``) is not in that file but in ``data/homes.yaml``, read through
``scaleplan.reasoner.areas``, so that the reasoner keeps one table of homes.

>>> [(r.need, [str(g) for g in r.goals]) for r in read_needs("I'm off to bed", ["LightSwitch", "Television"])]
[('sleep', ['LightSwitch is OFF', 'Television is OFF'])]
>>> read_needs("put the apple in the fridge", ["Apple", "Fridge"])
()
"""

from __future__ import annotations

import math
import re
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from importlib import resources
from types import MappingProxyType
from typing import Any

import yaml

from scaleplan.errors import InputError
from scaleplan.reasoner import embeddings
from scaleplan.reasoner.areas import usual_homes
from scaleplan.reasoner.nouns import NounIndex
from scaleplan.task import GoalEntry, GoalState
from scaleplan.world import knowledge
from scaleplan.world.scene import Scene, SceneObject

#: A need is read when its score reaches this (calibrated on tests/test_reasoner_commonsense.py's sentences).
THRESHOLD = 0.55

#: Embedding similarity is rescaled from [LOW, HIGH] to [0, 1] before it enters a score.
SIMILARITY_LOW = 0.3
SIMILARITY_HIGH = 0.8

#: Within one clause, needs scoring this much below the clause's best are not read from it.
CLAUSE_MARGIN = 0.1

STATE_TESTS: tuple[str, ...] = ("on", "off", "open", "closed", "dirty", "filled")
_BASINS = ("SinkBasin", "BathtubBasin")
_WATER = ("Faucet", "ShowerHead")
_SLICERS = ("Knife", "ButterKnife")
_NEGATIONS = frozenset({"not", "no", "never", "dont", "without"})


class HouseholdKnowledgeError(InputError):
    """The household knowledge file is malformed (the message names the entry and what to fix)."""


# ------------------------------------------------------------------------------------------- the knowledge


@dataclass(frozen=True)
class Place:
    """A location test over an object's direct receptacle: its type is (``inside``) or is not in ``role``."""

    name: str
    role: str
    inside: bool
    narrow_by_text: bool = False


@dataclass(frozen=True)
class GoalTemplate:
    """One goal of an entry, over a role; see the file header of ``household_needs.yaml``."""

    role: str
    why: str
    state: GoalState | None = None
    holds: str | None = None
    into: str | None = None
    pick: str = "all"
    when: tuple[str, ...] = ()
    count: int | None = None  # None: each selected instance
    if_present: tuple[str, ...] = ()
    unless_present: tuple[str, ...] = ()
    named: str | None = None       # prefer / only: narrow the role to the types the text names
    into_named: str | None = None  # prefer / only: narrow the receptacles of ``into`` to those the text names
    unless_named: tuple[str, ...] = ()  # roles: the template does not apply when the text names one of their types


@dataclass(frozen=True)
class Cue:
    """A cue phrase as written and as the stems it is matched by."""

    phrase: str
    stems: tuple[str, ...]


@dataclass(frozen=True)
class Need:
    """One need or situation: how it is said and what it asks of the home."""

    need: str
    description: str
    strong: tuple[Cue, ...]
    weak: tuple[Cue, ...]
    examples: tuple[str, ...]
    goals: tuple[GoalTemplate, ...]
    context: bool = False  # a setting for other needs ("guests are coming"): read only when no other need has goals


@dataclass(frozen=True, eq=False)  # identity hash: the embedding cache is per loaded knowledge
class HouseholdKnowledge:
    """A loaded, validated knowledge file (:func:`load_knowledge`); stems stand for cue and mask phrases."""

    roles: Mapping[str, tuple[str, ...]]
    places: Mapping[str, Place]
    surface_words: Mapping[tuple[str, ...], tuple[str, ...]]
    masks: tuple[tuple[str, ...], ...]
    command_verbs: frozenset[str]
    command_fillers: frozenset[str]
    needs: tuple[Need, ...]


def _fail(source: str, where: str, what: str) -> HouseholdKnowledgeError:
    return HouseholdKnowledgeError(f"{source}: {where}: {what}")


def _words(raw: Any, source: str, where: str) -> tuple[str, ...]:
    if raw is None:
        return ()
    if isinstance(raw, str):
        raw = [raw]
    if not isinstance(raw, list) or not all(isinstance(w, str) and w.strip() for w in raw):
        raise _fail(source, where, "expected a list of words")
    return tuple(raw)


def _role(raw: Any, name: str, source: str) -> tuple[str, ...]:
    where = f"role {name!r}"
    if not isinstance(raw, dict) or not set(raw) <= {"types", "flags", "except"}:
        raise _fail(source, where, "expected a mapping with types, flags and/or except")
    chosen: list[str] = []
    for type_name in _words(raw.get("types"), source, where):
        canonical = knowledge.canonical_type(type_name)
        if canonical is None or canonical != type_name:
            raise _fail(source, where, f"unknown object type {type_name!r} (AI2-THOR spelling, e.g. LightSwitch)")
        chosen.append(canonical)
    flags = _words(raw.get("flags"), source, where)
    known_flags = {word for _, word in knowledge.FLAG_LETTERS.values()}
    for flag in flags:
        if flag not in known_flags:
            raise _fail(source, where, f"unknown flag {flag!r}; known: {', '.join(sorted(known_flags))}")
    if flags:
        chosen += [t.name for t in knowledge.object_types() if flags and set(flags) <= t.flags and not t.derived]
    excluded = _words(raw.get("except"), source, where)
    for type_name in excluded:
        if knowledge.canonical_type(type_name) != type_name:
            raise _fail(source, where, f"unknown object type {type_name!r} in except")
    types = tuple(dict.fromkeys(t for t in chosen if t not in excluded))
    if not types:
        raise _fail(source, where, "names no object type")
    return types


def _template(raw: Any, need: str, index: int, roles: Mapping[str, tuple[str, ...]],
              places: Mapping[str, Place], source: str) -> GoalTemplate:
    where = f"need {need!r}, goal {index + 1}"
    allowed = {"role", "why", "state", "holds", "into", "pick", "when", "count", "if_present", "unless_present",
               "named", "into_named", "unless_named"}
    if not isinstance(raw, dict) or not set(raw) <= allowed:
        extra = sorted(set(raw) - allowed) if isinstance(raw, dict) else []
        raise _fail(source, where, f"expected a mapping of {', '.join(sorted(allowed))}"
                    + (f"; unknown keys {extra}" if extra else ""))

    def role(key: str, value: Any) -> str:
        if not isinstance(value, str) or value not in roles:
            raise _fail(source, where, f"{key}: unknown role {value!r}")
        return value

    state = None
    if raw.get("state") is not None:
        try:
            state = GoalState(str(raw["state"]).upper())
        except ValueError:
            raise _fail(source, where, f"unknown state {raw['state']!r}; known: "
                        + ", ".join(s.value for s in GoalState)) from None
    into = raw.get("into")
    if into is not None and into != "home":
        into = role("into", into)
    if not isinstance(raw.get("pick", "all"), str):
        raise _fail(source, where, "pick must be all or first")
    holds = role("holds", raw["holds"]) if raw.get("holds") is not None else None
    if state is None and into is None and holds is None:
        raise _fail(source, where, "a goal needs a state, holds or into")
    if into is not None and holds is not None:
        raise _fail(source, where, "into cannot be combined with holds (write two goals)")
    pick = raw.get("pick", "all")
    if pick not in ("all", "first"):
        raise _fail(source, where, f"pick must be all or first, not {pick!r}")
    when = _words(raw.get("when"), source, where)
    for test in when:
        if test not in STATE_TESTS and test not in places:
            raise _fail(source, where, f"unknown test {test!r} in when; state tests are {', '.join(STATE_TESTS)}, "
                        f"places are {', '.join(places)}")
    count = raw.get("count")
    if count == "each":
        count = None
    if count is not None and (isinstance(count, bool) or not isinstance(count, int) or count < 1 or into is None):
        raise _fail(source, where, "count must be each or a positive number, and only with into")
    for key in ("named", "into_named"):
        if raw.get(key) not in (None, "prefer", "only"):
            raise _fail(source, where, f"{key} must be prefer or only, not {raw.get(key)!r}")
    if raw.get("into_named") is not None and (into is None or into == "home"):
        raise _fail(source, where, "into_named needs into: ROLE")
    why = raw.get("why")
    if not isinstance(why, str) or not why.strip():
        raise _fail(source, where, "why: say why the goal belongs to the need")
    return GoalTemplate(
        role=role("role", raw.get("role")), why=why.strip(), state=state, holds=holds, into=into, pick=pick,
        when=when, count=count,
        if_present=tuple(role("if_present", r) for r in _words(raw.get("if_present"), source, where)),
        unless_present=tuple(role("unless_present", r) for r in _words(raw.get("unless_present"), source, where)),
        named=raw.get("named"), into_named=raw.get("into_named"),
        unless_named=tuple(role("unless_named", r) for r in _words(raw.get("unless_named"), source, where)),
    )


def _cues(raw: Any, source: str, where: str) -> tuple[tuple[Cue, ...], tuple[Cue, ...]]:
    if not isinstance(raw, dict) or not set(raw) <= {"strong", "weak"} or not raw.get("strong"):
        raise _fail(source, where, "cues: expected strong (required) and weak phrase lists")
    strong: dict[tuple[str, ...], Cue] = {}
    weak: dict[tuple[str, ...], Cue] = {}
    for kind, table in (("strong", strong), ("weak", weak)):
        for phrase in _words(raw.get(kind), source, f"{where}, cues"):
            stems = lemmas(phrase)
            if not stems:
                raise _fail(source, where, f"cue {phrase!r} has no words")
            if stems not in strong:
                table.setdefault(stems, Cue(phrase, stems))
    return tuple(strong.values()), tuple(weak.values())


class _UniqueKeyLoader(yaml.SafeLoader):
    """A YAML loader that refuses a key given twice (a second entry with one id would replace the first)."""

    def construct_mapping(self, node: yaml.MappingNode, deep: bool = False) -> dict[Any, Any]:
        keys = [self.construct_object(k, deep=deep) for k, _ in node.value]
        for i, key in enumerate(keys):
            if isinstance(key, str) and key in keys[:i]:
                raise yaml.constructor.ConstructorError(None, None, f"{key!r} is given twice", node.start_mark)
        return super().construct_mapping(node, deep=deep)


def _mapping(raw: Any, source: str, where: str) -> dict[str, Any]:
    if raw is None:
        return {}
    if not isinstance(raw, dict) or not all(isinstance(k, str) for k in raw):
        raise _fail(source, where, "expected a mapping with names as keys")
    return raw


def _known_role(value: Any, roles: Mapping[str, tuple[str, ...]], source: str, where: str) -> str:
    if not isinstance(value, str) or value not in roles:
        raise _fail(source, where, f"unknown role {value!r}")
    return value


def load_knowledge(text: str | None = None, *, source: str = "household_needs.yaml") -> HouseholdKnowledge:
    """Parse and validate household knowledge (the shipped file when ``text`` is None).

    Every error names the entry: unknown object types, roles, states, tests or keys.

    >>> try:
    ...     load_knowledge("roles: {lamp: {types: [Lamp]}}", source="mine.yaml")
    ... except HouseholdKnowledgeError as error:
    ...     print(error)
    mine.yaml: role 'lamp': unknown object type 'Lamp' (AI2-THOR spelling, e.g. LightSwitch)
    """
    if text is None:
        text = resources.files("scaleplan.reasoner").joinpath("data", "household_needs.yaml").read_text("utf-8")
    try:
        data = yaml.load(text, Loader=_UniqueKeyLoader)  # a SafeLoader: no arbitrary objects
    except yaml.YAMLError as error:
        raise _fail(source, "file", f"not valid YAML ({error})") from None
    sections = ("roles", "places", "surface_words", "masks", "command_verbs", "command_fillers", "needs")
    if not isinstance(data, dict) or not set(data) <= set(sections):
        raise _fail(source, "file", f"expected a mapping of {', '.join(sections)}")
    roles = {name: _role(value, name, source) for name, value in _mapping(data.get("roles"), source, "roles").items()}
    if "home" in roles:
        raise _fail(source, "role 'home'", "home is reserved for into: home (where each thing belongs)")

    places: dict[str, Place] = {}
    for name, value in _mapping(data.get("places"), source, "places").items():
        where = f"place {name!r}"
        if not isinstance(value, dict) or len({"in", "not_in"} & set(value)) != 1 \
                or not set(value) <= {"in", "not_in", "narrow_by_text"}:
            raise _fail(source, where, "expected exactly one of in / not_in (a role), and narrow_by_text")
        inside = "in" in value
        role_name = _known_role(value["in" if inside else "not_in"], roles, source, where)
        if name in STATE_TESTS:
            raise _fail(source, where, "a place cannot be named like a state test")
        places[name] = Place(name, role_name, inside, bool(value.get("narrow_by_text", False)))

    surface_words: dict[tuple[str, ...], tuple[str, ...]] = {}
    for phrase, types in _mapping(data.get("surface_words"), source, "surface_words").items():
        where = f"surface word {phrase!r}"
        names = _words(types, source, where)
        for type_name in names:
            if knowledge.canonical_type(type_name) != type_name or not knowledge.is_receptacle_type(type_name):
                raise _fail(source, where, f"{type_name!r} is not a receptacle type")
        if not lemmas(phrase) or not names:
            raise _fail(source, where, "expected a phrase and the receptacle types it names")
        surface_words[lemmas(phrase)] = names
    masks = tuple(m for m in (lemmas(m) for m in _words(data.get("masks"), source, "masks")) if m)
    verbs = frozenset(_stem(w.lower()) for w in _words(data.get("command_verbs"), source, "command_verbs"))
    fillers = frozenset(_stem(w.lower()) for w in _words(data.get("command_fillers"), source, "command_fillers"))

    needs = []
    for need_id, entry in _mapping(data.get("needs"), source, "needs").items():
        where = f"need {need_id!r}"
        if not isinstance(entry, dict) or not set(entry) <= {"description", "cues", "examples", "goals", "context"}:
            raise _fail(source, where, "expected description, cues, examples and goals (and context)")
        if not isinstance(entry.get("context", False), bool):
            raise _fail(source, where, "context must be true or false")
        if not isinstance(entry.get("description"), str):
            raise _fail(source, where, "description: one line saying what the need is")
        strong, weak = _cues(entry.get("cues"), source, where)
        examples = _words(entry.get("examples"), source, where + ", examples")
        if not examples:
            raise _fail(source, where, "examples: give at least one phrasing")
        goals = entry.get("goals")
        if not isinstance(goals, list) or not goals:
            raise _fail(source, where, "goals: expected a non-empty list")
        templates = tuple(_template(g, need_id, i, roles, places, source) for i, g in enumerate(goals))
        needs.append(Need(need_id, entry["description"], strong, weak, examples, templates,
                          bool(entry.get("context", False))))
    return HouseholdKnowledge(MappingProxyType(roles), MappingProxyType(places),
                              MappingProxyType(surface_words), masks, verbs, fillers, tuple(needs))


@cache
def default_knowledge() -> HouseholdKnowledge:
    """The shipped knowledge, loaded and validated once per process."""
    return load_knowledge()


# --------------------------------------------------------------------------------------------- words

_IRREGULAR = MappingProxyType({
    "slept": "sleep", "went": "go", "gone": "go", "ate": "eat", "eaten": "eat", "made": "make", "woke": "wake",
    "woken": "wake", "got": "get", "gotten": "get", "children": "child", "kids": "kid", "feet": "foot",
    "grandchildren": "grandchild",
    "left": "leave", "brought": "bring", "bought": "buy", "drank": "drink", "drunk": "drink", "came": "come",
    "fed": "feed", "took": "take", "taken": "take", "felt": "feel", "dishes": "dish", "clothes": "cloth", "ran": "run",
    "men": "man", "women": "woman", "people": "person", "is": "be", "are": "be", "was": "be", "were": "be",
    "am": "be", "has": "have", "had": "have", "does": "do", "did": "do", "done": "do",
    "going": "go", "doing": "do", "being": "be", "dying": "die", "lying": "lie", "getting": "get",
})
_WORD = re.compile(r"[a-z0-9]+")


def _stem(word: str) -> str:
    """A crude, consistent stem: both cues and texts go through it, so only consistency matters."""
    if word in _IRREGULAR:
        word = _IRREGULAR[word]
        return word[:-1] if len(word) > 3 and word.endswith("e") else word
    for suffix, keep in (("ies", "y"), ("ing", ""), ("ied", "y"), ("ed", ""), ("es", ""), ("s", "")):
        shortest = 2 if suffix == "s" else 3  # "break-ins" -> "in", but "bed" stays "bed"
        if word.endswith(suffix) and len(word) - len(suffix) >= shortest and not word.endswith("ss"):
            word = word[: len(word) - len(suffix)] + keep
            if keep == "" and len(word) > 3 and word[-1] == word[-2] and word[-1] not in "lsz":
                word = word[:-1]  # getting -> get, running -> run
            break
    return word[:-1] if len(word) > 3 and word.endswith("e") else word


def lemmas(text: str) -> tuple[str, ...]:
    """Lower-case word stems of a text ("I'm going to bed" -> ('i', 'm', 'go', 'to', 'bed')).

    >>> lemmas("The kids aren't sleeping")
    ('the', 'kid', 'be', 'not', 'sleep')
    """
    lowered = text.lower().replace("n't", " not").replace("’", "'")
    return tuple(_stem(w) for w in _WORD.findall(lowered))


_BREAK_WORDS = ("and", "but", "while", "because", "then", "also", "plus", "though", "although")
_CLAUSE_BREAK = re.compile(r"[.;!?:\n]+|,|\b(?:" + "|".join(_BREAK_WORDS) + r")\b", re.IGNORECASE)


@cache
def _joined_cues(base: HouseholdKnowledge) -> tuple[tuple[re.Pattern[str], str], ...]:
    """Cue phrases with a clause-break word in them ("rise and shine"), to be kept in one clause."""
    found = []
    for need in base.needs:
        for cue in (*need.strong, *need.weak):
            words = _WORD.findall(cue.phrase.lower())
            if len(words) > 1 and set(words) & set(_BREAK_WORDS):
                pattern = re.compile(r"\b" + r"\W+".join(map(re.escape, words)) + r"\b", re.IGNORECASE)
                found.append((pattern, "_".join(words)))
    return tuple(found)


def _clauses(text: str, base: HouseholdKnowledge) -> tuple[str, ...]:
    """At most six clauses: split at sentence marks, commas and "and/but/while/...", but not inside a cue."""
    for pattern, joined in _joined_cues(base):
        text = pattern.sub(joined, text)
    parts = [p.strip() for p in _CLAUSE_BREAK.split(text)]
    return tuple(p for p in parts if _WORD.search(p.lower()))[:6]


def _find(tokens: tuple[str, ...], phrase: tuple[str, ...]) -> int:
    """Index of the phrase in the tokens, or -1."""
    n = len(phrase)
    return next((i for i in range(len(tokens) - n + 1) if tokens[i:i + n] == phrase), -1)


def _masked(tokens: tuple[str, ...], masks: Iterable[tuple[str, ...]]) -> tuple[str, ...]:
    """The tokens with object names that contain cue words ("coffee table") blanked out."""
    out = list(tokens)
    for mask in masks:
        n = len(mask)
        for i in range(len(out) - n + 1):
            if tuple(out[i:i + n]) == mask:
                out[i:i + n] = ["_"] * n
    return tuple(out)


# ------------------------------------------------------------------------------------------- matching


@dataclass(frozen=True)
class NeedReading:
    """One need the text expresses, with its goals grounded in the scene."""

    need: str                      # entry id, e.g. "sleep"
    score: float                   # match confidence in [0, 1]
    cues: tuple[str, ...]          # words/phrases that triggered it
    goals: tuple[GoalEntry, ...]   # grounded in the scene's types
    notes: tuple[str, ...]         # why each goal, which instances were chosen


@cache
def _example_vectors(base: HouseholdKnowledge) -> tuple[Any, tuple[int, ...]] | None:
    """All entries' example embeddings (one matrix) and the entry index of each row; None without embeddings."""
    if not embeddings.available():
        return None
    texts = [e for need in base.needs for e in need.examples]
    owners = tuple(i for i, need in enumerate(base.needs) for _ in need.examples)
    try:
        return embeddings.embed(texts), owners
    except Exception:  # a broken model install degrades to cue matching rather than failing the reader
        return None


def _similarities(base: HouseholdKnowledge, clauses: Sequence[str]) -> list[list[float]] | None:
    """Per clause, per entry: the best cosine similarity to the entry's examples."""
    table = _example_vectors(base)
    if table is None or not clauses:
        return None
    matrix, owners = table
    try:
        vectors = embeddings.embed(list(clauses))
    except Exception:  # as above: the reader never fails on a text
        return None
    sims = vectors @ matrix.T
    result = []
    for row in sims:
        best = [-1.0] * len(base.needs)
        for value, owner in zip(row.tolist(), owners, strict=True):
            if value > best[owner]:
                best[owner] = value
        result.append(best)
    return result


def _rescale(similarity: float) -> float:
    if math.isnan(similarity):
        return 0.0
    return min(1.0, max(0.0, (similarity - SIMILARITY_LOW) / (SIMILARITY_HIGH - SIMILARITY_LOW)))


def _score(strong: list[Cue], weak: list[Cue], similarity: float | None) -> float:
    """Strong cue: 0.92-1.0 by phrase length. Weak cue: 0.45 plus up to 0.5 from meaning. Meaning alone: up to 0.85."""
    if strong:
        return round(min(1.0, 0.9 + 0.02 * min(max(len(c.stems) for c in strong), 5)), 4)
    e = _rescale(similarity) if similarity is not None else 0.0
    if weak:
        return round(0.45 + 0.5 * e, 4)
    return round(0.85 * e, 4)


def _is_command(tokens: tuple[str, ...], base: HouseholdKnowledge) -> bool:
    """Whether the clause opens with an action verb ("please put the apple ...", "turn off the tv")."""
    first = next((t for t in tokens if t not in base.command_fillers), None)
    return first in base.command_verbs


@cache
def _cue_index(base: HouseholdKnowledge) -> Mapping[str, tuple[tuple[int, Cue, bool], ...]]:
    """Every cue by its first stem: (entry index, cue, strong?)."""
    index: dict[str, list[tuple[int, Cue, bool]]] = {}
    for n, need in enumerate(base.needs):
        for strong, cues in ((True, need.strong), (False, need.weak)):
            for cue in cues:
                index.setdefault(cue.stems[0], []).append((n, cue, strong))
    return MappingProxyType({k: tuple(v) for k, v in index.items()})


def _cue_matches(tokens: tuple[str, ...], base: HouseholdKnowledge) -> list[tuple[list[Cue], list[Cue]] | None]:
    """Per entry, its strong and weak cues in one clause's tokens (None: the clause denies the entry's cue).

    A strong cue inside a longer strong cue of another entry does not count: "after dinner" is about
    cleaning up, so its "dinner" does not also ask for a meal.
    """
    strong_at: list[list[tuple[Cue, int]]] = [[] for _ in base.needs]
    weak_found: list[list[Cue]] = [[] for _ in base.needs]
    denied = [False] * len(base.needs)
    index = _cue_index(base)
    for i, token in enumerate(tokens):
        for n, cue, is_strong in index.get(token, ()):
            if tokens[i:i + len(cue.stems)] != cue.stems:
                continue
            if _NEGATIONS & set(tokens[max(0, i - 3):i]):
                denied[n] = True
            elif is_strong:
                strong_at[n].append((cue, i))
            elif cue not in weak_found[n]:
                weak_found[n].append(cue)

    def covered(n: int, cue: Cue, start: int) -> bool:
        end = start + len(cue.stems)
        return any(m != n and len(other.stems) > len(cue.stems) and o <= start and end <= o + len(other.stems)
                   for m, row in enumerate(strong_at) for other, o in row)

    result: list[tuple[list[Cue], list[Cue]] | None] = []
    for n in range(len(base.needs)):
        strong = list(dict.fromkeys(c for c, start in strong_at[n] if not covered(n, c, start)))
        if not strong and denied[n]:
            result.append(None)  # "I'm not tired" is not read as sleep at all, not even by meaning
        else:
            result.append((strong, [] if strong else weak_found[n]))
    return result


def match_needs(text: str, base: HouseholdKnowledge | None = None) -> tuple[tuple[Need, float, tuple[str, ...]], ...]:
    """Entries the text expresses with their scores and cues, best first (no grounding, no limit)."""
    base = base or default_knowledge()
    clauses = _clauses(text, base) or (text,)
    tokens = [_masked(lemmas(c), base.masks) for c in clauses]
    found = [_cue_matches(toks, base) for toks in tokens]
    commands = {i for i, toks in enumerate(tokens) if _is_command(toks, base)}
    # An explicit instruction is a need only by a strong cue; so is a clause that denies a cue ("I'm not hungry"
    # says nothing about breakfast either).
    cue_only = commands | {i for i, row in enumerate(found) if any(m is None for m in row)}
    for i in cue_only:
        found[i] = [(m[0], []) if m is not None else None for m in found[i]]
    # Meaning is needed only where no cue decides: clauses with a strong cue, and cue-only ones, skip the model.
    pending = [i for i, row in enumerate(found) if not any(m and m[0] for m in row) and i not in cue_only]
    sims = _similarities(base, [clauses[i] for i in pending])
    sim_of = dict(zip(pending, sims, strict=True)) if sims is not None else {}
    best: dict[int, tuple[float, list[str]]] = {}
    for c, row in enumerate(found):
        scores = [0.0 if m is None or (c in cue_only and not m[0])
                  else _score(m[0], m[1], sim_of[c][n] if c in sim_of else None) for n, m in enumerate(row)]
        top = max(scores, default=0.0)
        for n, score in enumerate(scores):
            if score < THRESHOLD or score < top - CLAUSE_MARGIN:
                continue
            match = row[n]
            assert match is not None
            cues = [c.phrase for c in match[0] or match[1]]
            if not cues:
                cues = [f"~{clauses[c].strip().lower()}"]
            if n not in best or score > best[n][0]:
                best[n] = (score, cues)
    ranked = sorted(best.items(), key=lambda item: (-item[1][0], item[0]))
    return tuple((base.needs[n], score, tuple(cues)) for n, (score, cues) in ranked)


# ------------------------------------------------------------------------------------------- grounding


@dataclass(frozen=True)
class _World:
    """What grounding may know: the types present and, with a Scene, the instances and their states."""

    counts: Mapping[str, int]
    scene: Scene | None

    @property
    def types(self) -> frozenset[str]:
        return frozenset(self.counts)

    def has(self, type_name: str) -> bool:
        return type_name in self.counts

    def can_make(self, type_name: str) -> bool:
        """Present, or a piece of a present type that a present knife can cut."""
        if self.has(type_name):
            return True
        info = knowledge.object_type(type_name)
        return info.derived and self.has(info.base_type or "") and any(self.has(k) for k in _SLICERS)

    def instances(self, type_name: str) -> tuple[SceneObject, ...]:
        return self.scene.of_type(type_name) if self.scene is not None else ()

    def parent_type(self, obj: SceneObject) -> str | None:
        if self.scene is None or obj.parent is None or not self.scene.has(obj.parent):
            return None
        return self.scene.get(obj.parent).object_type


def _world(scene: Sequence[str] | Scene) -> _World:
    if isinstance(scene, Scene):
        return _World(MappingProxyType(dict(Counter(o.object_type for o in scene.objects))), scene)
    counts: Counter[str] = Counter()
    for name in scene if isinstance(scene, (list, tuple, set, frozenset)) else ():
        canonical = knowledge.canonical_type(name) if isinstance(name, str) else None
        if canonical is not None:
            counts[canonical] += 1
    return _World(MappingProxyType(dict(counts)), None)


def _state_reachable(type_name: str, state: GoalState, world: _World) -> str | None:
    """None when the world can reach the state for some object of the type, else why not."""
    info = knowledge.object_type(type_name)
    has = world.has
    if state in (GoalState.ON, GoalState.OFF):
        return None if info.toggleable else f"{type_name} cannot be switched"
    if state in (GoalState.OPENED, GoalState.CLOSED):
        return None if info.openable else f"{type_name} cannot be opened or closed"
    if state is GoalState.PICKED:
        return None if info.pickupable else f"{type_name} cannot be picked up"
    if state is GoalState.EMPTY:
        return None if info.receptacle else f"{type_name} holds nothing"
    if state is GoalState.BROKEN:
        return None if info.breakable else f"{type_name} cannot break"
    if state is GoalState.SLICED:
        return None if info.sliceable and any(has(k) for k in _SLICERS) else f"{type_name} cannot be sliced here"
    washable = info.pickupable and any(has(b) and knowledge.can_place(type_name, b, force=False) for b in _BASINS) \
        and any(has(w) for w in _WATER)
    if state is GoalState.CLEANED:
        dirty_here = any(o.is_dirty for o in world.instances(type_name))
        if info.dirtyable and (washable or dirty_here):
            return None
        return f"{type_name} cannot be washed here" if info.dirtyable else f"{type_name} never gets dirty"
    if state is GoalState.FILLED:
        brewed = type_name in knowledge.SPECIFIC_RECEPTACLES["CoffeeMachine"] and has("CoffeeMachine")
        return None if info.can_fill_with_liquid and (washable or brewed) else f"{type_name} cannot be filled here"
    if state is GoalState.COLD:
        return None if has("Fridge") and knowledge.can_place(type_name, "Fridge", force=False) \
            else f"{type_name} cannot go in a fridge here"
    stove = has("StoveBurner") and has("StoveKnob")
    in_pan = stove and any(has(p) and knowledge.can_place(type_name, p, force=False) for p in ("Pan", "Pot"))
    microwave = has("Microwave") and knowledge.can_place(type_name, "Microwave", force=False)
    toaster = type_name == "BreadSliced" and has("Toaster")
    if state is GoalState.HOT:
        on_stove = stove and type_name in knowledge.SPECIFIC_RECEPTACLES["StoveBurner"]
        brewed = type_name == "Mug" and has("CoffeeMachine")
        return None if microwave or toaster or in_pan or on_stove or brewed else f"nothing here heats {type_name}"
    if state is GoalState.COOKED:
        microwave = microwave and knowledge.base_type(type_name) != "Bread"
        return None if info.cookable and (microwave or toaster or in_pan) else f"nothing here cooks {type_name}"
    return f"{state.value} is not supported"  # pragma: no cover - every GoalState is handled above


def _passes(test: str, obj: SceneObject, world: _World, base: HouseholdKnowledge,
            named: frozenset[str]) -> bool:
    if test in STATE_TESTS:
        return {"on": obj.is_toggled, "off": not obj.is_toggled, "open": obj.is_open, "closed": not obj.is_open,
                "dirty": obj.is_dirty, "filled": obj.is_filled_with_liquid}[test]
    place = base.places[test]
    where = world.parent_type(obj)
    targets = frozenset(base.roles[place.role])
    if place.narrow_by_text and named & targets:
        targets = named & targets
    return (where in targets) if place.inside else (where not in targets)


def _assumed(test: str, base: HouseholdKnowledge) -> bool:
    """Whether a ``when`` test is taken to pass when only the scene's types are known."""
    if test in STATE_TESTS:
        return test != "dirty"
    return not base.places[test].inside


def _select(template: GoalTemplate, candidates: Sequence[str], world: _World, base: HouseholdKnowledge,
            named: frozenset[str]) -> tuple[dict[str, tuple[str, ...]], str]:
    """The types the template is about, each with the chosen instance ids (() when only a type list is known).

    The ``when`` alternatives are tried in order over the whole role: "dirty, else in the sink" washes the
    dirty dishes if there are any, and only otherwise those in the sink. The second value says why none.
    """
    if world.scene is None:
        # States are unknown. A test passes when the goal costs nothing if it already holds (a lamp to switch off
        # "if on", a knife to put away "if not already there"); which things are dirty, and what lies in a
        # place, cannot be known, and washing everything would not be the smallest reading.
        if not template.when or any(_assumed(test, base) for test in template.when):
            return {t: () for t in candidates}, ""
        return {}, f"{' or '.join(template.when)} needs a Scene, not a type list"
    if not template.when:
        return {t: tuple(o.object_id for o in world.instances(t)) for t in candidates}, ""
    for test in template.when:
        chosen = {t: tuple(o.object_id for o in world.instances(t) if _passes(test, o, world, base, named))
                  for t in candidates}
        chosen = {t: ids for t, ids in chosen.items() if ids}
        if chosen:
            return chosen, ""
    return {}, f"nothing is {' or '.join(template.when)}"


def _count(world: _World, type_name: str, ids: tuple[str, ...]) -> int:
    return len(ids) if ids else max(1, world.counts.get(type_name, 1))


def _why(template: GoalTemplate, goal: GoalEntry, ids: Iterable[str]) -> str:
    chosen = ", ".join(ids)
    return f"{goal}: {template.why}" + (f" (chosen: {chosen})" if chosen else "")


def _receptacles_for(held: str, template: GoalTemplate, world: _World, base: HouseholdKnowledge,
                     said: _Said) -> tuple[str, ...]:
    """The receptacle types of ``into`` present that take ``held``, in order.

    ``home``: the one place it usually lives (``data/homes.yaml``, read by ``scaleplan.reasoner.areas``): its
    first usual home present that takes it, else the first of the general fallback list.
    """
    if template.into == "home":
        homes, fallback = usual_homes()
        usual = homes.get(held) or homes.get(knowledge.base_type(held), ())
        return next(((t,) for t in (*usual, *fallback)
                     if world.has(t) and knowledge.can_place(held, t, force=False)), ())
    assert template.into is not None
    types = base.roles[template.into]
    if template.into_named is not None:
        narrowed = tuple(t for t in types if t in said.types)
        types = narrowed if narrowed or template.into_named == "only" else types
    return tuple(t for t in types if world.has(t) and knowledge.can_place(held, t, force=False))


def _contents_for(template: GoalTemplate, type_name: str, world: _World, base: HouseholdKnowledge) -> str | None:
    """For ``holds``: the first type of that role present that the object takes."""
    assert template.holds is not None
    return next((h for h in base.roles[template.holds]
                 if world.can_make(h) and knowledge.can_place(h, type_name, force=False)), None)


def _obstacle(template: GoalTemplate, type_name: str, world: _World, base: HouseholdKnowledge,
              said: _Said) -> str | None:
    """Why the template's goal cannot be reached for this type in this world, or None."""
    if template.into is not None:  # a state goes to the receptacle, and does not stop the placement
        if not _receptacles_for(type_name, template, world, base, said):
            named = " named" if template.into_named == "only" else ""
            return f"no{named} receptacle of {template.into} here takes {type_name}"
        return None
    problem = _state_reachable(type_name, template.state, world) if template.state else None
    if problem is None and template.holds is not None and _contents_for(template, type_name, world, base) is None:
        problem = f"no {template.holds} fits {type_name}"
    return problem


def _applies(template: GoalTemplate, world: _World, base: HouseholdKnowledge) -> bool:
    present = [any(world.has(t) for t in base.roles[r]) for r in template.if_present]
    absent = [not any(world.has(t) for t in base.roles[r]) for r in template.unless_present]
    return all(present) and all(absent)


def _ground_template(template: GoalTemplate, world: _World, base: HouseholdKnowledge, said: _Said,
                     prefer: str | None = None) -> tuple[list[GoalEntry], list[str]]:
    role = base.roles[template.role]
    if any(t in said.types for r in template.unless_named for t in base.roles[r]):
        return [], [f"skipped ({template.why}): the text names a {' or '.join(template.unless_named)}"]
    if not _applies(template, world, base):
        missing = [r for r in template.if_present if not any(world.has(t) for t in base.roles[r])]
        return [], [f"skipped ({template.why}): no {' or '.join(missing)} here"] if missing else []
    candidates = [t for t in role if (world.can_make(t) if template.into or template.state else world.has(t))]
    if template.named is not None:  # "the egg is going off": that egg, not all the food
        mentioned = [t for t in candidates if t in said.types]
        if not mentioned and template.named == "only":
            return [], [f"skipped ({template.why}): the text names no {template.role}"]
        candidates = mentioned or candidates
    if prefer is not None and prefer in candidates:
        candidates = [prefer]
    if not candidates:
        return [], [f"skipped ({template.why}): no {template.role} here"]
    selected, reason = _select(template, candidates, world, base, said.surfaces)
    if not selected:
        return [], [f"skipped ({template.why}): {reason}"]
    goals: list[GoalEntry] = []
    notes: list[str] = []
    placed: dict[str, list[str]] = {}
    placed_ids: dict[str, list[str]] = {}
    for type_name in candidates:
        if type_name not in selected:
            continue
        ids = selected[type_name]
        problem = _obstacle(template, type_name, world, base, said)
        goal = None
        if problem is None and template.into is not None:
            places = _receptacles_for(type_name, template, world, base, said)
            target = places[0] if places else None
            scene = world.scene
            if ids and scene is not None:  # what already is in one of those places stays there
                ids = tuple(i for i in ids if world.parent_type(scene.get(i)) not in places)
                if not ids:
                    notes.append(f"{type_name} is already where it belongs ({template.why})")
                    continue
            if target is not None:
                available = _count(world, type_name, ids)
                count = available if template.count is None else template.count
                if count > available:
                    notes.append(f"{type_name}: {count} wanted, {available} present")
                    count = available
                placed.setdefault(target, []).extend([type_name] * count)
                placed_ids.setdefault(target, []).extend(ids[:count])
        elif problem is None:
            inner = _contents_for(template, type_name, world, base) if template.holds is not None else None
            goal = GoalEntry(type_name, (inner,) if inner else (), template.state)
        if problem is not None:
            notes.append(f"skipped {type_name} ({template.why}): {problem}")
            continue
        if goal is not None:
            goals.append(goal)
            notes.append(_why(template, goal, ids if template.when else ()))
        if template.pick == "first":
            break
    for target, things in placed.items():
        # with into, a state is the receptacle's ("shut away in the safe"), where that receptacle can take it
        state = template.state if template.state and _state_reachable(target, template.state, world) is None else None
        goal = GoalEntry(target, tuple(things), state)
        goals.append(goal)
        notes.append(_why(template, goal, placed_ids[target]))
    return goals, notes


@dataclass(frozen=True)
class _Said:
    """What the text names: surfaces (``surface_words``) and object types (a piece counts when its whole does)."""

    surfaces: frozenset[str] = frozenset()
    types: frozenset[str] = frozenset()


@cache
def _noun_index() -> NounIndex:
    return NounIndex(t.name for t in knowledge.object_types() if not t.derived)


def _said(text: str, base: HouseholdKnowledge) -> _Said:
    tokens = lemmas(text)
    surfaces: set[str] = set()
    for phrase in sorted(base.surface_words, key=len, reverse=True):
        if _find(tokens, phrase) >= 0:
            surfaces.update(base.surface_words[phrase])
            tokens = _masked(tokens, [phrase])
    words = _WORD.findall(text.lower().replace("’", "'"))
    wholes = {t for m in _noun_index().mentions(words) for t in m.types}
    pieces = {t.name for t in knowledge.object_types() if t.derived and t.base_type in wholes}
    return _Said(frozenset(surfaces), frozenset(wholes | pieces))


def ground(need: Need, scene: Sequence[str] | Scene, text: str = "",
           base: HouseholdKnowledge | None = None) -> tuple[tuple[GoalEntry, ...], tuple[str, ...]]:
    """An entry's goals in a scene, with notes; goals the scene cannot reach are left out (and noted).

    ``text`` narrows surface places to the ones it names ("the desk is a mess" -> Desk), and roles and
    receptacles of templates with ``named`` / ``into_named`` to the types it names.
    """
    base = base or default_knowledge()
    return _ground(need, _world(scene), _said(text, base), base)


def _ground(need: Need, world: _World, said: _Said,
            base: HouseholdKnowledge) -> tuple[tuple[GoalEntry, ...], tuple[str, ...]]:
    # Goals that each pick the first of one role pick the same one: the Cup that is filled is the Cup chilled.
    shared: dict[str, str] = {}
    firsts = [t for t in need.goals if t.pick == "first" and _applies(t, world, base)]
    for role in dict.fromkeys(t.role for t in firsts):
        group = [t for t in firsts if t.role == role]
        if len(group) > 1:
            choice = next((c for c in base.roles[role] if world.can_make(c)
                           and all(_obstacle(t, c, world, base, said) is None for t in group)), None)
            if choice is not None:
                shared[role] = choice
    goals: list[GoalEntry] = []
    notes: list[str] = []
    for template in need.goals:
        prefer = shared.get(template.role) if template.pick == "first" else None
        more, why = _ground_template(template, world, base, said, prefer)
        goals += [g for g in more if g not in goals]
        notes += why
    return tuple(goals), tuple(notes)


def read_needs(text: str, scene: Sequence[str] | Scene, *, limit: int = 3,
               knowledge_base: HouseholdKnowledge | None = None) -> tuple[NeedReading, ...]:
    """Needs/situations the text expresses, best first, above a calibrated threshold; () when none.

    ``scene`` is a Scene or a list of type names (all present, states unknown; a repeated name is a count).
    Never raises on any text; the same inputs give the same readings.

    >>> [r.need for r in read_needs("I'm off to bed, and the kids are still up", ["LightSwitch", "Knife", "Drawer"])]
    ['child_safety', 'sleep']
    """
    if not isinstance(text, str) or not text.strip() or limit < 1:
        return ()
    base = knowledge_base or default_knowledge()
    world = _world(scene)
    said = _said(text[:2000], base)
    readings = []
    contexts = set()
    for need, score, cues in match_needs(text[:2000], base)[:limit]:
        goals, notes = _ground(need, world, said, base)
        readings.append(NeedReading(need.need, round(score, 4), cues, goals, notes))
        if need.context:
            contexts.add(need.need)
    # "The in-laws are coming and the mirror is filthy": the visit frames the request, it adds no chores of its own
    if any(r.goals and r.need not in contexts for r in readings):
        readings = [r for r in readings if r.need not in contexts]
    return tuple(readings)
