"""Noun phrases -> the scene's object types.

Names come first from the type names themselves (CamelCase split, and joined:
``DishSponge`` answers to "dish sponge" and "dishsponge"), then from a table of
general English synonyms, each listing candidate types in order of preference
(the first one present in the scene wins). Plurals are reduced to the singular
before lookup.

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

_CAMEL = re.compile(r"[A-Z]+(?=[A-Z][a-z]|$)|[A-Z]?[a-z]+|[0-9]+")

#: General English names for AI2-THOR types: phrase -> candidate types, preferred first.
SYNONYMS: Mapping[str, tuple[str, ...]] = MappingProxyType(
    {
        "fridge": ("Fridge",), "refrigerator": ("Fridge",), "icebox": ("Fridge",), "freezer": ("Fridge",),
        "trash": ("GarbageCan",), "trash can": ("GarbageCan",), "trashcan": ("GarbageCan",),
        "trash bin": ("GarbageCan",), "bin": ("GarbageCan",), "garbage": ("GarbageCan",),
        "garbage bin": ("GarbageCan",), "waste bin": ("GarbageCan",), "wastebasket": ("GarbageCan",),
        "waste basket": ("GarbageCan",), "dustbin": ("GarbageCan",), "rubbish bin": ("GarbageCan",),
        "rubbish": ("GarbageCan",), "litter bin": ("GarbageCan",), "recycling bin": ("GarbageCan",),
        "tv": ("Television",), "telly": ("Television",), "television set": ("Television",),
        "tv set": ("Television",), "screen": ("Television",),
        "light": ("LightSwitch",), "lights": ("LightSwitch",), "light switch": ("LightSwitch",),
        "switch": ("LightSwitch",), "ceiling light": ("LightSwitch",), "room light": ("LightSwitch",),
        "lamp": ("DeskLamp", "FloorLamp", "LightSwitch"), "table lamp": ("DeskLamp", "FloorLamp"),
        "reading lamp": ("DeskLamp", "FloorLamp"), "standing lamp": ("FloorLamp", "DeskLamp"),
        "couch": ("Sofa",), "settee": ("Sofa",), "armchair": ("ArmChair",), "recliner": ("ArmChair",),
        "phone": ("CellPhone",), "cellphone": ("CellPhone",), "mobile": ("CellPhone",),
        "mobile phone": ("CellPhone",), "smartphone": ("CellPhone",), "smart phone": ("CellPhone",),
        "remote": ("RemoteControl",), "tv remote": ("RemoteControl",), "clicker": ("RemoteControl",),
        "stove": ("StoveBurner",), "burner": ("StoveBurner",), "stovetop": ("StoveBurner",),
        "stove top": ("StoveBurner",), "cooktop": ("StoveBurner",), "hob": ("StoveBurner",),
        "cooker": ("StoveBurner",), "knob": ("StoveKnob",), "stove knob": ("StoveKnob",),
        "sink": ("SinkBasin", "Sink"), "basin": ("SinkBasin", "BathtubBasin"), "washbasin": ("SinkBasin",),
        "tub": ("BathtubBasin", "Bathtub"), "bath": ("BathtubBasin", "Bathtub"),
        "bathtub": ("BathtubBasin", "Bathtub"),
        "counter": ("CounterTop",), "countertop": ("CounterTop",), "worktop": ("CounterTop",),
        "table": ("DiningTable", "CoffeeTable", "SideTable", "Desk", "CounterTop"),
        "kitchen table": ("DiningTable",), "nightstand": ("SideTable",), "night stand": ("SideTable",),
        "bedside table": ("SideTable",), "end table": ("SideTable",),
        "cupboard": ("Cabinet",), "closet": ("Cabinet",), "chest of drawers": ("Dresser",),
        "bureau": ("Dresser",), "bookshelf": ("Shelf", "ShelvingUnit"), "bookcase": ("ShelvingUnit", "Shelf"),
        "shelves": ("Shelf", "ShelvingUnit"), "shelving": ("ShelvingUnit", "Shelf"),
        "tv stand": ("TVStand",), "tv table": ("TVStand",), "tv cabinet": ("TVStand",),
        "loaf": ("Bread",), "bread loaf": ("Bread",), "breadloaf": ("Bread",), "loaf of bread": ("Bread",),
        "toast": ("BreadSliced",),
        "sponge": ("DishSponge",), "scrubber": ("ScrubBrush", "DishSponge"), "brush": ("ScrubBrush",),
        "toilet brush": ("ScrubBrush",),
        "glass": ("Cup",), "tumbler": ("Cup",), "coffee cup": ("Mug", "Cup"), "teacup": ("Cup", "Mug"),
        "saucer": ("Plate",),
        "knife": ("Knife", "ButterKnife"), "kitchen knife": ("Knife",), "butter knife": ("ButterKnife",),
        "key": ("KeyChain",), "keys": ("KeyChain",), "key ring": ("KeyChain",), "keyring": ("KeyChain",),
        "computer": ("Laptop", "Desktop"), "notebook computer": ("Laptop",), "pc": ("Desktop", "Laptop"),
        "desktop computer": ("Desktop",), "monitor": ("Desktop", "Television"),
        "plant": ("HousePlant",), "houseplant": ("HousePlant",), "potted plant": ("HousePlant",),
        "flower": ("HousePlant",), "flowers": ("HousePlant",),
        "cushion": ("Pillow",), "throw pillow": ("Pillow",),
        "bath towel": ("Towel",), "towel rack": ("TowelHolder",), "towel rail": ("TowelHolder",),
        "towel bar": ("TowelHolder",), "hand towel rack": ("HandTowelHolder",),
        "toilet roll": ("ToiletPaper",), "loo roll": ("ToiletPaper",), "tissue roll": ("ToiletPaper",),
        "toilet paper holder": ("ToiletPaperHanger",), "toilet roll holder": ("ToiletPaperHanger",),
        "tissue": ("TissueBox",), "tissues": ("TissueBox",), "kleenex": ("TissueBox",),
        "soap": ("SoapBar", "SoapBottle"), "bar of soap": ("SoapBar",), "liquid soap": ("SoapBottle",),
        "hand soap": ("SoapBottle", "SoapBar"), "dish soap": ("SoapBottle",), "soap dispenser": ("SoapBottle",),
        "detergent": ("SoapBottle",), "spray": ("SprayBottle",), "cleaner": ("SprayBottle",),
        "salt": ("SaltShaker",), "pepper": ("PepperShaker",),
        "paper towel": ("PaperTowelRoll",), "paper towels": ("PaperTowelRoll",), "kitchen roll": ("PaperTowelRoll",),
        "foil": ("AluminumFoil",), "tin foil": ("AluminumFoil",), "aluminium foil": ("AluminumFoil",),
        "bat": ("BaseballBat",), "ball": ("BasketBall",), "basketball": ("BasketBall",),
        "racket": ("TennisRacket",), "racquet": ("TennisRacket",), "tennis racquet": ("TennisRacket",),
        "clock": ("AlarmClock",), "alarm": ("AlarmClock",), "wristwatch": ("Watch",),
        "card": ("CreditCard",), "bank card": ("CreditCard",), "debit card": ("CreditCard",),
        "disc": ("CD",), "disk": ("CD",), "compact disc": ("CD",), "dvd": ("CD",),
        "teddy": ("TeddyBear",), "stuffed animal": ("TeddyBear",), "stuffed toy": ("TeddyBear",),
        "soft toy": ("TeddyBear",), "plush": ("TeddyBear",), "weight": ("Dumbbell",), "weights": ("Dumbbell",),
        "paper": ("Newspaper",), "magazine": ("Newspaper", "Book"), "novel": ("Book",), "notebook": ("Book",),
        "sculpture": ("Statue",), "figurine": ("Statue",), "picture": ("Painting",), "artwork": ("Painting",),
        "painting": ("Painting",), "photo": ("Painting",),
        "footrest": ("Footstool", "Ottoman"), "pouf": ("Ottoman",),
        "laundry basket": ("LaundryHamper",), "hamper": ("LaundryHamper",), "laundry bin": ("LaundryHamper",),
        "wine": ("WineBottle",), "water bottle": ("Bottle",),
        "vacuum": ("VacuumCleaner",), "hoover": ("VacuumCleaner",),
        "teapot": ("Kettle",), "tea kettle": ("Kettle",), "saucepan": ("Pot",), "cooking pot": ("Pot",),
        "frying pan": ("Pan",), "skillet": ("Pan",), "wok": ("Pan",), "spoons": ("Spoon",),
        "tap": ("Faucet",), "water tap": ("Faucet",), "shower": ("ShowerHead",),
        "coffee maker": ("CoffeeMachine",), "coffeemaker": ("CoffeeMachine",), "espresso machine": ("CoffeeMachine",),
        "microwave oven": ("Microwave",), "oven": ("Microwave",),
        "egg": ("Egg",), "cracked egg": ("EggCracked",), "spud": ("Potato",),
        "bag": ("GarbageBag",), "trash bag": ("GarbageBag",), "bin bag": ("GarbageBag",),
        "garbage bag": ("GarbageBag",),
        "ground": ("Floor",), "dog bed": ("DogBed",), "pet bed": ("DogBed",), "shoes": ("Boots",),
        "shoe": ("Boots",), "boot": ("Boots",), "lockbox": ("Safe",), "candles": ("Candle",),
        "shower curtain": ("ShowerCurtain",), "curtain": ("Curtains", "ShowerCurtain"),
        "blind": ("Blinds",), "door": ("ShowerDoor",), "decoration": ("TableTopDecor", "RoomDecor"),
        "ornament": ("TableTopDecor", "RoomDecor"),
    }
)

#: Words that make a sliceable type's pieces ("tomato slices", "sliced bread").
PIECE_WORDS: frozenset[str] = frozenset({"slice", "sliced", "piece", "chopped", "diced", "cut", "wedge", "cracked",
                                         "chunk", "half"})

_IRREGULAR = MappingProxyType({"knives": "knife", "leaves": "leaf", "shelves": "shelf", "loaves": "loaf",
                               "children": "child", "feet": "foot", "mice": "mouse", "dice": "dice"})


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
                    plural = normal[i + size - 1][1] or tokens[i + size - 1] in ("lights", "keys", "tissues")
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
