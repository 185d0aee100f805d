"""Requests AI2-THOR cannot express ("wake me at 7", "charge my phone"), from ``data/beyond_the_simulator.yaml``.

A clause the reader could not ground that says one of these is reported as beyond the simulator, with the
reason, instead of as words not understood: the user learns that no plan could do it, not that they should
say it differently.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

from scaleplan.reasoner.commonsense import lemmas
from scaleplan.reasoner.lexicon import VocabularyError, as_mapping, as_words, read_data

PREFIX = "not something these robots can do in AI2-THOR: "


@dataclass(frozen=True)
class Beyond:
    phrases: tuple[tuple[str, ...], ...]  # word stems
    why: str


def load_beyond(text: str | None = None, *, source: str = "beyond_the_simulator.yaml") -> tuple[Beyond, ...]:
    data = as_mapping(read_data(source, text), source, "the file")
    entries = data.get("entries")
    if not isinstance(entries, list) or not entries:
        raise VocabularyError(f"{source}: expected a non-empty 'entries' list")
    found = []
    for n, raw in enumerate(entries, start=1):
        entry = as_mapping(raw, source, f"entry {n}")
        why = entry.get("why")
        if not isinstance(why, str) or not why.strip():
            raise VocabularyError(f"{source}: entry {n} needs a 'why' (text)")
        phrases = tuple(lemmas(p) for p in as_words(entry.get("phrases"), source, f"entry {n} phrases", phrase=True))
        found.append(Beyond(tuple(p for p in phrases if p), why.strip()))
    return tuple(found)


@cache
def _entries() -> tuple[Beyond, ...]:
    return load_beyond()


def beyond_reason(text: str) -> str | None:
    """The reason ``text`` asks for something AI2-THOR cannot express, or None."""
    words = lemmas(text)
    for entry in _entries():
        if any(_contains(words, phrase) for phrase in entry.phrases):
            return PREFIX + entry.why
    return None


def _contains(words: Sequence[str], phrase: Sequence[str]) -> bool:
    n = len(phrase)
    return any(tuple(words[i:i + n]) == tuple(phrase) for i in range(len(words) - n + 1))
