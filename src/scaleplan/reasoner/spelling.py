"""Misspelt household words put right: "cabnet" -> "cabinet", "stik" -> "stick", "micowave" -> "microwave".

A word is corrected only when the English pipeline's vocabulary (about 85 000 strings seen in web
text) does not know it, and exactly one word the reasoner knows - an object's name, a verb, a state
word - lies one edit away (a letter added, dropped, changed, or two neighbours swapped). Short words
are left alone: below four letters too many words are one edit apart. So real words are never changed
("look" stays "look", not "book"), and a misspelling that could be two different words stays as written.

>>> spelled("cabnet"), spelled("kettel"), spelled("look"), spelled("Fridge")
('cabinet', 'kettle', 'look', 'Fridge')
"""

from __future__ import annotations

from functools import cache

_LETTERS = "abcdefghijklmnopqrstuvwxyz"
_SHORTEST = 4


@cache
def _known_words() -> frozenset[str]:
    """Words the reasoner knows: what corrections may produce."""
    from scaleplan.reasoner.frames import vocabulary
    from scaleplan.reasoner.lexicon import PHRASAL, STATE_WORDS, VERBS
    from scaleplan.reasoner.nouns import object_words

    frame_words = vocabulary()
    words = set(object_words()) | set(VERBS) | set(STATE_WORDS) | {v for v, _ in PHRASAL}
    words |= frame_words.placing_verbs | frame_words.light_verbs | set(frame_words.action_nouns)
    return frozenset(w for w in words if w.isalpha() and len(w) >= _SHORTEST - 1)


@cache
def _english() -> frozenset[str] | None:
    from scaleplan.reasoner.parse import english_strings

    return english_strings()


def _edits(word: str) -> set[str]:
    splits = [(word[:i], word[i:]) for i in range(len(word) + 1)]
    dropped = {a + b[1:] for a, b in splits if b}
    swapped = {a + b[1] + b[0] + b[2:] for a, b in splits if len(b) > 1}
    changed = {a + c + b[1:] for a, b in splits if b for c in _LETTERS}
    added = {a + c + b for a, b in splits for c in _LETTERS}
    return dropped | swapped | changed | added


@cache
def spelled(word: str) -> str:
    """The word, or the one known word it is a slip for (see the module's rule)."""
    lower = word.lower()
    if len(lower) < _SHORTEST or not lower.isalpha() or lower in _known_words():
        return word
    english = _english()
    if english is None or lower in english:
        return word
    candidates = _edits(lower) & _known_words()
    if len(candidates) != 1:
        return word
    (right,) = candidates
    return right.capitalize() if word[0].isupper() else right
