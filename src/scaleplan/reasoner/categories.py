"""Categories of objects ("fruit", "utensils", "electronics", ...) over a scene's types.

A category is a general membership list (ordinary English usage over AI2-THOR's
types) and/or a rule over the object knowledge's capability flags
(:mod:`scaleplan.world.knowledge`), intersected with the types in the scene.
The categories, their English names, members and rules are data, in
``reasoner/data/categories.yaml``, loaded and checked once at import; this
module holds the mechanism.

>>> members("fruit", ("Apple", "Tomato", "Fridge", "Lettuce"))
('Apple',)
>>> members("vegetables", ("Apple", "Tomato", "Fridge", "Lettuce"))
('Lettuce', 'Tomato')
>>> members("heating appliance", ("Toaster", "Microwave", "Fridge", "StoveBurner"))
('Microwave', 'StoveBurner', 'Toaster')
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any

from scaleplan.reasoner.lexicon import (
    VocabularyError,
    as_mapping,
    as_types,
    as_word,
    as_words,
    read_data,
)
from scaleplan.world import knowledge
from scaleplan.world.knowledge import ObjectType


@dataclass(frozen=True)
class Category:
    """Members by name, plus a rule over object knowledge (either may be empty)."""

    name: str
    listed: frozenset[str] = frozenset()
    rule: Callable[[ObjectType], bool] | None = None
    #: pieces (AppleSliced, ...) of listed sliceable members belong too
    with_pieces: bool = True


@dataclass(frozen=True)
class FlagRule:
    """A category rule over an :class:`ObjectType`'s true/false facts: every one of ``all_of``, and at least
    one of ``any_of`` when it is not empty.

    >>> FlagRule(("pickupable",), ("sliceable", "cookable"))(knowledge.object_type("Apple"))
    True
    """

    all_of: tuple[str, ...]
    any_of: tuple[str, ...] = ()

    def __call__(self, info: ObjectType) -> bool:
        return all(getattr(info, f) for f in self.all_of) and (
            not self.any_of or any(getattr(info, f) for f in self.any_of))


def _flags() -> frozenset[str]:
    """The facts a rule may test: ObjectType's true/false attributes (pickupable, receptacle, ..., is_food)."""
    sample = ObjectType("Sample")
    return frozenset(n for n in dir(sample) if not n.startswith("_") and isinstance(getattr(sample, n), bool))


_FLAGS = _flags()


def _as_rule(value: Any, source: str, where: str) -> FlagRule:
    spec = as_mapping(value, source, where)
    if not {"all"} <= set(spec) <= {"all", "any"}:
        raise VocabularyError(f"{source}: {where}: expected all: [flags] and optionally any: [flags]")
    flags = {key: as_words(spec.get(key, []), source, f"{where} {key}") for key in ("all", "any")}
    for flag in (*flags["all"], *flags["any"]):
        if flag not in _FLAGS:
            raise VocabularyError(f"{source}: {where}: unknown flag {flag!r} (one of {', '.join(sorted(_FLAGS))})")
    return FlagRule(flags["all"], flags["any"])


def load_categories(text: str | None = None, *,
                    source: str = "categories.yaml") -> tuple[Mapping[str, Category], Mapping[str, str]]:
    """Categories by name and English phrases -> category name, from ``text`` (the shipped
    ``reasoner/data/categories.yaml`` when None).

    >>> from scaleplan.reasoner.lexicon import data_text
    >>> try:
    ...     load_categories(data_text("categories.yaml").replace("[Apple]", "[Appel]"))
    ... except VocabularyError as error:
    ...     print(error)
    categories.yaml: category 'fruit' members: unknown object type 'Appel'; did you mean Apple?
    """
    categories: dict[str, Category] = {}
    names: dict[str, str] = {}
    for key, value in as_mapping(read_data(source, text), source, "file").items():
        name = as_word(key, source, "file", phrase=True)
        where = f"category {name!r}"
        spec = as_mapping(value, source, where)
        unknown = sorted(map(str, set(spec) - {"names", "members", "rule", "with_pieces"}))
        if unknown or not {"members", "rule"} & set(spec):
            raise VocabularyError(f"{source}: {where}: needs members, a rule or both (keys: names, members, rule, "
                                  f"with_pieces{'; unknown: ' + ', '.join(unknown) if unknown else ''})")
        for phrase in as_words(spec.get("names", []), source, f"{where} names", phrase=True):
            if phrase in names:
                raise VocabularyError(f"{source}: {where} names: {phrase!r} already names {names[phrase]!r}")
            names[phrase] = name
        with_pieces = spec.get("with_pieces", True)
        if not isinstance(with_pieces, bool):
            raise VocabularyError(f"{source}: {where} with_pieces: expected true or false, got {with_pieces!r}")
        listed = as_types(spec["members"], source, f"{where} members") if "members" in spec else ()
        rule = _as_rule(spec["rule"], source, f"{where} rule") if "rule" in spec else None
        categories[name] = Category(name, frozenset(listed), rule, with_pieces)
    return MappingProxyType(categories), MappingProxyType(names)


_LOADED = load_categories()
#: Categories by name (singular).
CATEGORIES: Mapping[str, Category] = _LOADED[0]
#: English phrases -> category (singular; the noun index reduces plurals before lookup).
CATEGORY_NAMES: Mapping[str, str] = _LOADED[1]

TypeFacts = Callable[[str], ObjectType | None]


def known_type(name: str) -> ObjectType | None:
    """The object knowledge for a type, or None when the knowledge does not list it."""
    canonical = knowledge.canonical_type(name)
    return knowledge.object_type(canonical) if canonical is not None else None


def members(category: str, scene_types: Iterable[str], facts: TypeFacts = known_type) -> tuple[str, ...]:
    """The scene types that belong to a category (by its name or an English alias), sorted.

    Pieces (``AppleSliced``) are left out unless the scene lists them: a category
    names whole things unless the instruction says "slices".
    """
    spec = None
    for name in (category, category[:-1], category[:-2]):  # "vegetables", "dishes"
        spec = CATEGORIES.get(CATEGORY_NAMES.get(name, name))
        if spec is not None:
            break
    if spec is None:
        return ()
    chosen = []
    for name in sorted(set(scene_types)):
        info = facts(name)
        in_list = name in spec.listed or (spec.with_pieces and info is not None and info.base_type in spec.listed)
        by_rule = spec.rule is not None and info is not None and spec.rule(info)
        if in_list or by_rule:
            chosen.append(name)
    return tuple(chosen)
