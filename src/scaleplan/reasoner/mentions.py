"""Reading the object part of a clause: which types, how many, and which words stayed unknown.

>>> from scaleplan.reasoner.nouns import NounIndex
>>> from scaleplan.reasoner.similarity import StringSimilarity
>>> reader = ObjectReader(NounIndex(("Apple", "Tomato", "Fridge")), {"Apple": 3}, StringSimilarity())
>>> [(g.items, g.num) for g in reader.read(_words("all the apples and a tomatoe")).groups]
[(('Apple', 'Apple', 'Apple'), None), (('Tomato',), None)]
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

from scaleplan.reasoner.categories import known_type, members
from scaleplan.reasoner.clauses import verb_lemma
from scaleplan.reasoner.lexicon import (
    ADJECTIVES,
    ALL_WORDS,
    ANY_WORDS,
    DESTINATION_WORDS,
    FILLERS,
    INTERJECTIONS,
    LIQUIDS,
    PRONOUNS,
    SOURCE_WORDS,
    STATE_WORDS,
    number_word,
)
from scaleplan.reasoner.nouns import PIECE_WORDS, Mention, NounIndex, singular, split_camel
from scaleplan.reasoner.similarity import Similarity


def _words(text: str) -> list[str]:
    return text.split()

#: Words naming a part of the thing before them ("the fridge door"): not objects of their own.
PART_WORDS: frozenset[str] = frozenset(
    _words("door doors lid handle handles top surface inside interior side front back middle corner edge compartment "
    "bottom contents content rest remaining roll rolls bar bars pack packet bunch head")
)
_PLURAL_UNITS = frozenset({"rolls", "bars", "packs", "packets", "bunches", "heads", "bottles", "boxes"})
_SEPARATORS = frozenset({"and", "or", ",", "plus", "as", "well"})
_IGNORABLE = (FILLERS | INTERJECTIONS | ADJECTIVES | frozenset(STATE_WORDS) | PIECE_WORDS | ALL_WORDS | ANY_WORDS
              | PRONOUNS | DESTINATION_WORDS | SOURCE_WORDS | PART_WORDS | _SEPARATORS | LIQUIDS
              | frozenset({"same", "one", "ones", "of", "sure", "only", "again", "away", "back", "out", "place",
                           "where", "belong", "belongs", "if", "when", "not", "no", "than", "more", "many", "few",
                           "couple", "pair", "dozen", "both", "single", "x", "robot", "water", "once", "before",
                           "until", "till"}))


@dataclass(frozen=True)
class ObjectGroup:
    """One noun phrase's reading: the types it stands for, repeated per instance, and 'any k of' if so."""

    phrase: str
    items: tuple[str, ...]
    num: int | None = None  # any `num` of `items` will do (categories: "a fruit", "two vegetables")
    from_category: str | None = None
    holding: tuple[str, ...] = ()  # "a plate of sliced lettuce": what the container carries


@dataclass(frozen=True)
class ObjectReading:
    groups: tuple[ObjectGroup, ...] = ()
    pronoun: bool = False
    unknown: tuple[str, ...] = ()  # phrases nothing matched, not even by similarity
    notes: tuple[str, ...] = ()
    states: tuple[str, ...] = ()  # state words seen after the objects ("leave the fridge open")


@dataclass
class ObjectReader:
    """Reads noun phrases against one scene's names, counts and a similarity fallback."""

    index: NounIndex
    counts: Mapping[str, int]
    similarity: Similarity
    scene_types: tuple[str, ...] = field(default=())

    def __post_init__(self) -> None:
        if not self.scene_types:
            self.scene_types = tuple(sorted(self.counts)) or self.index.types

    def read(self, tokens: Sequence[str]) -> ObjectReading:
        tokens = list(tokens)
        found = list(self.index.mentions(tokens))
        notes: list[str] = []
        unknown: list[str] = []
        covered = {i for m in found for i in range(m.start, m.end)}
        # contiguous unknown content words: try similarity, else report them
        run: list[int] = []
        extra: list[Mention] = []
        for i in [*range(len(tokens)), len(tokens)]:
            word = tokens[i] if i < len(tokens) else ""
            if i < len(tokens) and i not in covered and self._content(word):
                run.append(i)
                continue
            if run:
                phrase = " ".join(tokens[j] for j in run)
                hit = self.similarity.nearest(phrase, self.index.types)
                if hit is None and len(run) > 1:
                    hit = self.similarity.nearest(tokens[run[-1]], self.index.types)
                neighbour = next((m for m in found if m.start == run[-1] + 1 or m.end == run[0]), None)
                if neighbour is not None and (hit is None or hit[0] in neighbour.types):
                    # "the mobile telephone", "the shiny apple": a word of the same noun phrase
                    notes.append(f"{phrase!r} read as part of {neighbour.text!r}")
                elif hit is None:
                    unknown.append(phrase)
                else:
                    extra.append(Mention(run[0], run[-1] + 1, phrase, (hit[0],), plural=phrase.endswith("s")))
                    notes.append(f"{phrase!r} read as {hit[0]} by {self.similarity.name} similarity {hit[1]}")
                run = []
        mentions = sorted(found + extra, key=lambda m: m.start)
        groups: list[ObjectGroup] = []
        previous_end = 0
        for position, mention in enumerate(mentions):
            following_end = mentions[position + 1].start if position + 1 < len(mentions) else len(tokens)
            prefix = tokens[previous_end : mention.start]
            suffix = tokens[mention.end : following_end]
            group = self._group(mention, prefix, suffix, notes)
            if group is not None and groups and (
                    self._carried(tokens, mentions[position - 1], mention, groups[-1])
                    or (groups[-1].holding and self._listed(tokens, mentions[position - 1], mention))):
                groups[-1] = replace(groups[-1], holding=groups[-1].holding + group.items)
                notes.append(f"'{groups[-1].phrase} of {mention.text}': the {groups[-1].items[0]} carries it")
            elif group is not None:
                groups.append(group)
            else:
                unknown.append(mention.text)
            previous_end = mention.end
        # "it", "them", "the same", or bare "the slices": the object(s) of an earlier clause
        pronoun = not mentions and any(t in PRONOUNS or t == "same" or singular(t) in PIECE_WORDS for t in tokens)
        tail = tokens[mentions[-1].end :] if mentions else tokens
        states = tuple(STATE_WORDS[t] for t in tail if t in STATE_WORDS)
        return ObjectReading(tuple(groups), pronoun, tuple(unknown), tuple(notes), states)

    def _content(self, word: str) -> bool:
        return not (word in _IGNORABLE or word.isdigit() or number_word(word) is not None
                    or verb_lemma(word) is not None or len(word) < 2)

    def _group(self, mention: Mention, prefix: Sequence[str], suffix: Sequence[str],
               notes: list[str]) -> ObjectGroup | None:
        after = suffix[:1]  # "tomato slices"; but not "a plate of sliced lettuce"
        pieces = any(t in PIECE_WORDS or t.rstrip("s") in PIECE_WORDS for t in (*prefix, *after))
        numbers = [n for t in prefix if (n := number_word(t)) is not None]
        count = numbers[-1] if numbers else None
        plural = mention.plural or (bool(after) and after[0] in _PLURAL_UNITS)  # "toilet paper rolls"
        wants_all = any(t in ALL_WORDS for t in prefix) or (plural and count is None)
        wants_any = any(t in ANY_WORDS for t in prefix)
        if mention.category is not None:
            chosen = members(mention.category, self.scene_types)
            if pieces:
                chosen = tuple(self._piece(t, notes) for t in chosen)
            if not chosen:
                notes.append(f"no {mention.text} in this scene")
                return None
            items = tuple(t for t in chosen for _ in range(max(self.counts.get(t, 1), 1)))
            # "the fruit", "all vegetables", "cutlery": all of them; "a fruit", "any two vegetables": some
            if count is not None and count > 1:
                num: int | None = count
            elif wants_any and not wants_all:
                num = 1
            else:
                num = None
            if num is not None and num >= len(items):
                num = None
            return ObjectGroup(mention.text, items, num, mention.category)
        head = singular(mention.text.split()[-1])
        kinds = [t for t in mention.types if (t in self.scene_types or not self.counts)
                 and head in (w.lower() for w in split_camel(t))]  # "lamps": desk and floor lamps, not switches
        if len(kinds) > 1 and not pieces and (wants_all or (count is not None and count > 1)):
            # "both lamps" with a desk lamp and a floor lamp: a plural spans every kind the word names
            instances = [t for t in kinds for _ in range(max(self.counts.get(t, 1), 1))]
            chosen_items = tuple(instances if count is None else instances[:count])
            if count is None or len(chosen_items) == count:
                notes.append(f"'{mention.text}' covers {', '.join(dict.fromkeys(chosen_items))}")
                return ObjectGroup(mention.text, chosen_items)
        type_name = mention.types[0]
        if pieces:
            type_name = self._piece(type_name, notes)
        if count is not None and count > 1:
            available = self.counts.get(type_name)
            if available is not None and available < count:
                notes.append(f"asked for {count} {type_name}, the scene has {available}")
                count = available
            times = count
        elif wants_all and count is None:
            times = max(self.counts.get(type_name, 1), 1)
        else:
            times = 1
        return ObjectGroup(mention.text, (type_name,) * times)

    @staticmethod
    def _listed(tokens: Sequence[str], before: Mention, mention: Mention) -> bool:
        """"a plate of an egg and a tomato": the next item of what the container carries."""
        between = [t for t in tokens[before.end : mention.start] if t not in ("a", "an", "the", "some", ",")]
        return between == ["and"]

    def _carried(self, tokens: Sequence[str], before: Mention, mention: Mention, group: ObjectGroup) -> bool:
        """"a bowl of apples": a carried container, "of", then what it holds."""
        between = [t for t in tokens[before.end : mention.start] if t not in PIECE_WORDS and t.rstrip("s")
                   not in PIECE_WORDS and t not in ADJECTIVES and t not in ("the", "a", "an", "some")]
        if between != ["of"] or group.from_category is not None:
            return False
        info = known_type(group.items[0])
        return info is not None and info.pickupable and info.receptacle

    def _piece(self, type_name: str, notes: list[str]) -> str:
        info = known_type(type_name)
        if info is not None and info.sliced_type is not None:
            return info.sliced_type
        if info is not None and info.base_type is None:
            notes.append(f"{type_name} has no pieces; read as the whole {type_name}")
        return type_name

