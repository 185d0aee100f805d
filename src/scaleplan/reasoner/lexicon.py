"""Ordinary English words the offline reasoner knows: verbs, numbers, order words, fillers.

Every entry is general household English, not taken from any benchmark's sentences.
A verb maps to an :class:`Intent` (what the clause asks for); phrasal verbs are
listed with their particle ("turn off", "throw away"), which may also follow the
object ("turn the light off").

>>> VERBS["refrigerate"], PHRASAL[("turn", "off")]
(<Intent.CHILL: 'chill'>, <Intent.SWITCH_OFF: 'switch_off'>)
>>> number_word("three"), number_word("12"), number_word("apple")
(3, 12, None)
"""

from __future__ import annotations

from collections.abc import Mapping
from enum import Enum
from types import MappingProxyType


def _words(text: str) -> list[str]:
    return text.split()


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


#: Single-word verbs (lemma and common inflections).
VERBS: Mapping[str, Intent] = MappingProxyType(
    {
        **dict.fromkeys(
            _words("put puts putting place places placing set sets setting stash stashes store stores storing move "
                   "moves moving keep keeps transfer transfers bring brings carry carries take takes taking return "
                   "returns position lay lays arrange organize organise stack load insert deposit hang leave"),
            Intent.PUT,
        ),
        **dict.fromkeys(_words("chill chills chilling cool cools refrigerate refrigerates freeze"), Intent.CHILL),
        **dict.fromkeys(_words("heat heats heating warm warms reheat microwave microwaves nuke"), Intent.HEAT),
        **dict.fromkeys(_words("toast toasts toasting"), Intent.TOAST),
        **dict.fromkeys(_words("cook cooks cooking fry fries frying boil boils boiling bake roast grill"), Intent.COOK),
        **dict.fromkeys(
            _words("slice slices slicing cut cuts cutting chop chops chopping dice dices dicing halve carve mince"),
            Intent.SLICE,
        ),
        **dict.fromkeys(
            _words("wash washes washing rinse rinses clean cleans cleaning scrub scrubs wipe wipes cleanse"),
            Intent.WASH,
        ),
        **dict.fromkeys(_words("trash discard dispose bin toss tosses scrap junk"), Intent.TRASH),
        **dict.fromkeys(_words("open opens opening unlock uncover"), Intent.OPEN),
        **dict.fromkeys(_words("close closes closing shut shuts lock"), Intent.CLOSE),
        **dict.fromkeys(_words("break breaks smash smashes shatter shatters crack cracks destroy"), Intent.BREAK),
        **dict.fromkeys(_words("fill fills filling refill water"), Intent.FILL),
        **dict.fromkeys(_words("empty empties emptying clear clears unload declutter tidy tidies"), Intent.EMPTY),
        **dict.fromkeys(_words("ignite ignites"), Intent.SWITCH_ON),
        **dict.fromkeys(_words("grab grabs hold holds get fetch retrieve lift collect hand pass rescue"), Intent.PICK),
        **dict.fromkeys(_words("drop drops release"), Intent.DROP),
        **dict.fromkeys(_words("throw throws hurl"), Intent.THROW),
        **dict.fromkeys(_words("push pushes shove"), Intent.PUSH),
        **dict.fromkeys(_words("pull pulls tug drag"), Intent.PULL),
        **dict.fromkeys(_words("make makes ensure"), Intent.MAKE),
        **dict.fromkeys(_words("activate start"), Intent.SWITCH_ON),
        **dict.fromkeys(_words("deactivate stop"), Intent.SWITCH_OFF),
    }
)

#: Phrasal verbs: (verb, particle) -> intent. The particle may come right after the
#: verb or after its object.
PHRASAL: Mapping[tuple[str, str], Intent] = MappingProxyType(
    {
        **{(v, "on"): Intent.SWITCH_ON for v in ("turn", "turns", "switch", "switches", "power", "flip", "put")},
        **{(v, "off"): Intent.SWITCH_OFF for v in ("turn", "turns", "switch", "switches", "power", "shut", "flip")},
        **{(v, "up"): Intent.SWITCH_ON for v in ("power", "fire", "boot")},
        **{(v, "down"): Intent.SWITCH_OFF for v in ("power", "shut")},
        **{(v, "away"): Intent.TRASH for v in ("throw", "throws", "toss", "tosses", "chuck")},
        **{(v, "out"): Intent.TRASH for v in ("throw", "throws", "toss", "tosses", "chuck")},
        ("put", "away"): Intent.PUT,
        ("get", "rid"): Intent.TRASH,
        ("pick", "up"): Intent.PICK,
        ("picks", "up"): Intent.PICK,
        ("take", "out"): Intent.PICK,
        ("wash", "up"): Intent.WASH,
        ("clean", "up"): Intent.WASH,
        ("cut", "up"): Intent.SLICE,
        ("chop", "up"): Intent.SLICE,
        ("warm", "up"): Intent.HEAT,
        ("heat", "up"): Intent.HEAT,
        ("fill", "up"): Intent.FILL,
        ("break", "open"): Intent.BREAK,
        ("put", "down"): Intent.DROP,
        ("set", "down"): Intent.DROP,
        ("close", "up"): Intent.CLOSE,
        ("open", "up"): Intent.OPEN,
        ("tidy", "up"): Intent.EMPTY,
        ("clear", "off"): Intent.EMPTY,
        ("clear", "out"): Intent.EMPTY,
        ("clear", "up"): Intent.EMPTY,
        ("fish", "out"): Intent.PICK,
        ("blow", "out"): Intent.SWITCH_OFF,
        ("put", "out"): Intent.SWITCH_OFF,
    }
)

#: Verbs that are only ever particles' hosts (never a verb on their own).
PHRASAL_ONLY: frozenset[str] = frozenset({"turn", "turns", "switch", "switches", "power", "flip", "pick", "picks",
                                          "chuck", "fire", "boot"})

#: Prepositions that introduce where an object goes.
DESTINATION_WORDS: frozenset[str] = frozenset(
    {"in", "into", "inside", "on", "onto", "upon", "to", "at", "under", "beneath", "underneath", "beside", "near",
     "next", "by", "within", "atop", "over"}
)
#: Prepositions that introduce where an object comes from (its source, not a goal).
SOURCE_WORDS: frozenset[str] = frozenset({"from", "off", "out"})

#: Adjectives / participles naming a target state (used with MAKE and in verbless clauses).
STATE_WORDS: Mapping[str, str] = MappingProxyType(
    {
        "on": "ON", "off": "OFF", "open": "OPENED", "opened": "OPENED", "closed": "CLOSED", "shut": "CLOSED",
        "clean": "CLEANED", "cleaned": "CLEANED", "washed": "CLEANED", "rinsed": "CLEANED",
        "sliced": "SLICED", "cut": "SLICED", "chopped": "SLICED", "diced": "SLICED",
        "cooked": "COOKED", "fried": "COOKED", "boiled": "COOKED", "toasted": "COOKED",
        "hot": "HOT", "warm": "HOT", "heated": "HOT", "cold": "COLD", "chilled": "COLD", "cool": "COLD",
        "frozen": "COLD", "broken": "BROKEN", "smashed": "BROKEN", "filled": "FILLED", "full": "FILLED",
        "empty": "EMPTY", "emptied": "EMPTY", "bare": "EMPTY", "cleared": "EMPTY", "lit": "ON", "running": "ON",
        "lighted": "ON", "unlit": "OFF", "dark": "OFF",
        "boiling": "HOT", "spotless": "CLEANED", "sparkling": "CLEANED",
    }
)

NUMBER_WORDS: Mapping[str, int] = MappingProxyType(
    {
        "a": 1, "an": 1, "one": 1, "single": 1, "two": 2, "couple": 2, "pair": 2, "three": 3,
        "four": 4, "five": 5, "six": 6, "seven": 7, "eight": 8, "nine": 9, "ten": 10, "eleven": 11,
        "twelve": 12, "dozen": 12,
    }
)
#: "all/every/each ..." -> every instance of the matched types.
ALL_WORDS: frozenset[str] = frozenset({"all", "every", "each", "everything", "entire", "both"})
#: "any/some ..." of a category -> any matching instance will do.
ANY_WORDS: frozenset[str] = frozenset({"any", "some", "either", "anything", "something", "a", "an", "one", "another"})
#: Prepositions that place an object near another, not in/on it.
NEAR_WORDS: frozenset[str] = frozenset({"next", "beside", "near", "by", "besides", "alongside", "close"})
#: What a container holds, as in "a mug of coffee": not objects of their own.
LIQUIDS: frozenset[str] = frozenset({"coffee", "tea", "milk", "juice", "soup", "water", "liquid"})

#: Words that refer back to the last object(s).
PRONOUNS: frozenset[str] = frozenset({"it", "them", "they", "this", "that", "these", "those", "its", "one", "ones"})

#: Clause-leading words saying the clause must follow the previous one.
SEQUENTIAL_WORDS: frozenset[str] = frozenset(
    {"then", "after", "afterwards", "afterward", "next", "finally", "lastly", "later", "subsequently", "once",
     "before", "first", "firstly", "second", "secondly", "third", "thirdly", "last", "eventually"}
)
#: Words saying clauses may run at the same time.
PARALLEL_WORDS: frozenset[str] = frozenset(
    {"parallelly", "simultaneously", "meanwhile", "concurrently", "while", "whilst", "together", "parallel",
     "same", "time"}
)

#: Words that carry no task content.
FILLERS: frozenset[str] = frozenset(
    _words("""the a an please kindly can could would you robot robots i we me us my our your want need like to go and
    also too as well just now quickly carefully some of is are be been being should must will shall there here
    so that which who whose let lets let's do does done sure up down properly nicely gently help thing things
    item items object objects stuff all every each any piece pieces slice slices bit bits
    then first after that next finally lastly while at same time with using use by for it's its
    room kitchen living bedroom bathroom area house home""")
)
#: Adjectives that do not change the object type.
ADJECTIVES: frozenset[str] = frozenset(
    _words("""red green yellow blue white black brown orange purple pink grey gray silver golden big small large little
    tiny huge new old dirty clean fresh ripe raw whole entire nearby nearest closest left right other second
    used unused wooden metal glass plastic ceramic remaining extra spare cold hot warm""")
)


def number_word(word: str) -> int | None:
    """A count written as a word or digits, else None."""
    if word.isdigit():
        value = int(word)
        return value if 0 < value < 100 else None
    return NUMBER_WORDS.get(word)
