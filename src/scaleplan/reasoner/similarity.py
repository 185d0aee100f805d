"""Nearest scene type for a word the vocabulary does not know.

Two backends behind one small protocol, both deterministic:

* :class:`StringSimilarity` (always available): the best of difflib's ratio and
  character-trigram overlap between the word and each type's names, accepted at or
  above a threshold (0.8 by default) - catches misspellings like "tomatoe", "labtop".
* :class:`EmbeddingSimilarity` (default): cosine similarity of all-MiniLM-L6-v2 sentence
  embeddings (:mod:`scaleplan.reasoner.embeddings`) on onnxruntime - catches meaning, like
  "refrigerator unit" or "cushion". It is tried only after the string backend fails.

>>> StringSimilarity().nearest("tomatoe", ("Tomato", "Potato", "Fridge"))
('Tomato', 0.923)
>>> StringSimilarity().nearest("asdfgh", ("Tomato", "Potato", "Fridge")) is None
True
"""

from __future__ import annotations

import difflib
from collections.abc import Sequence
from functools import lru_cache
from typing import Protocol

from scaleplan.reasoner import embeddings
from scaleplan.reasoner.nouns import split_camel


class Similarity(Protocol):
    """Finds the closest type to a phrase, or None when nothing is close enough."""

    name: str

    def nearest(self, phrase: str, types: Sequence[str]) -> tuple[str, float] | None: ...


@lru_cache(maxsize=8192)
def _trigrams(text: str) -> frozenset[str]:
    padded = f"  {text} "
    return frozenset(padded[i : i + 3] for i in range(len(padded) - 2))


def string_score(a: str, b: str, floor: float = 0.0) -> float:
    """Similarity in [0, 1] of two lower-case strings (difflib ratio or trigram Jaccard, the higher).

    With ``floor``, a difflib ratio that cannot reach it (by difflib's cheap upper bounds) is not computed:
    the score is then exact wherever it is at least ``floor``."""
    if not a or not b:
        return 0.0
    ta, tb = _trigrams(a), _trigrams(b)
    jaccard = len(ta & tb) / len(ta | tb)
    matcher = difflib.SequenceMatcher(None, a, b)
    if floor > 0.0 and (matcher.real_quick_ratio() < floor or matcher.quick_ratio() < floor):
        return jaccard
    return max(matcher.ratio(), jaccard)


class StringSimilarity:
    """Misspelling-level similarity against each type's spaced and joined names."""

    name = "string"

    def __init__(self, threshold: float = 0.8) -> None:
        self.threshold = threshold

    def nearest(self, phrase: str, types: Sequence[str]) -> tuple[str, float] | None:
        phrase = phrase.lower().strip()
        if len(phrase) < 3 or len(phrase) > 60:  # no type name is longer; difflib is quadratic
            return None
        best: tuple[float, str] | None = None
        for name in sorted(set(types)):
            words = split_camel(name)
            score = max(string_score(phrase, " ".join(words), self.threshold),
                        string_score(phrase.replace(" ", ""), "".join(words), self.threshold))
            if best is None or score > best[0]:
                best = (score, name)
        if best is None or best[0] < self.threshold:
            return None
        return best[1], round(best[0], 3)


def embedding_available() -> bool:
    """Whether the embedding model files are installed (they are dependencies of scaleplan)."""
    return embeddings.available()


class EmbeddingSimilarity:
    """Sentence-embedding similarity (MiniLM, int8 ONNX; :mod:`scaleplan.reasoner.embeddings`).

    Loading happens on the first :meth:`nearest` call, not in the constructor.
    """

    name = "embedding"

    def __init__(self, threshold: float = 0.65) -> None:
        self.threshold = threshold

    def nearest(self, phrase: str, types: Sequence[str]) -> tuple[str, float] | None:
        phrase = phrase.lower().strip()
        names = tuple(sorted(set(types)))
        if not phrase or not names:
            return None
        vectors = embeddings.embed((phrase[:200], *(" ".join(split_camel(n)) for n in names)))
        scores = vectors[1:] @ vectors[0]
        best = int(scores.argmax())
        score = float(scores[best])
        if score < self.threshold:
            return None
        return names[best], round(score, 3)


class ChainedSimilarity:
    """Try each backend in turn; the first answer wins."""

    def __init__(self, backends: Sequence[Similarity]) -> None:
        self.backends = tuple(backends)
        self.name = "+".join(b.name for b in self.backends)

    def nearest(self, phrase: str, types: Sequence[str]) -> tuple[str, float] | None:
        for backend in self.backends:
            found = backend.nearest(phrase, types)
            if found is not None:
                return found
        return None


def default_similarity() -> Similarity:
    """String similarity, then embeddings (when their files are installed, as they are by default)."""
    if embedding_available():
        return ChainedSimilarity((StringSimilarity(), EmbeddingSimilarity()))
    return StringSimilarity()
