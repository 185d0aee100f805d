"""The offline reasoner's entry point: instruction -> goal entries, terminal actions, order.

>>> r = interpret("Put the apple in the fridge and switch off the light",
...               ("Apple", "Fridge", "LightSwitch", "CounterTop"))
>>> [str(g) for g in r.goals]
['Fridge contains Apple', 'LightSwitch is OFF']
>>> [str(a) for a in r.terminal_actions]
['PutObject(Apple, Fridge)', 'SwitchOff(LightSwitch)']
>>> interpret("asdfgh qwerty", ("Apple",)).ungrounded
('asdfgh', 'qwerty')
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Sequence
from dataclasses import replace

from scaleplan.reasoner import conventions as conv
from scaleplan.reasoner.areas import objects_on, relocations
from scaleplan.reasoner.beyond import beyond_reason
from scaleplan.reasoner.categories import known_type
from scaleplan.reasoner.clauses import Link, RawClause, split_clauses, tokenize, verb_lemma
from scaleplan.reasoner.commonsense import read_needs
from scaleplan.reasoner.complaints import as_complaint, as_denial, holds_at_start
from scaleplan.reasoner.discourse import (
    Discourse,
    clause_after,
    drop_passing_picks,
    drop_superseded_placements,
    remember,
    resolve_pronoun,
    reverse_links,
)
from scaleplan.reasoner.frames import Frame, corrections, read_frames
from scaleplan.reasoner.frames import verb_similarity as _verb_similarity
from scaleplan.reasoner.frames import vocabulary as frame_words
from scaleplan.reasoner.goal_actions import actions_for_goals, present_types
from scaleplan.reasoner.lexicon import (
    DESTINATION_WORDS,
    FILLERS,
    INTERJECTIONS,
    NEAR_WORDS,
    OPPOSITE_STATES,
    PHRASAL,
    PHRASAL_ONLY,
    SOURCE_WORDS,
    STATE_WORDS,
    VERBS,
    Intent,
)
from scaleplan.reasoner.mentions import ObjectGroup, ObjectReader, ObjectReading
from scaleplan.reasoner.nouns import SYNONYMS, NounIndex, names_object, split_camel
from scaleplan.reasoner.parse import MAX_CHARS
from scaleplan.reasoner.reading import ClauseReading, Interpretation, Ordering
from scaleplan.reasoner.realize import realize, unique
from scaleplan.reasoner.similarity import Similarity, default_similarity
from scaleplan.task import GoalEntry, GoalState, TerminalAction
from scaleplan.world import knowledge
from scaleplan.world.scene import Scene

_MULTI_PREPOSITIONS: tuple[tuple[str, ...], ...] = (
    ("on", "top", "of"), ("in", "front", "of"), ("next", "to"), ("inside", "of"), ("in", "to"), ("on", "to"),
    ("close", "to"), ("out", "of"), ("away", "from"), ("to", "the", "left", "of"), ("to", "the", "right", "of"),
    ("on", "the", "left", "of"), ("on", "the", "right", "of"), ("left", "of"), ("right", "of"), ("behind",),
    ("in", "front", "of"),
)
#: Places beside something rather than in or on it.
_NEAR_PHRASES = frozenset({"in front of", "to the left of", "to the right of", "on the left of", "on the right of",
                           "left of", "right of", "behind", "close to", "next to"})
_PARALLEL_MARKS = frozenset({"parallelly", "parallel", "simultaneously", "concurrently", "meanwhile", "while",
                             "whilst", "meantime"})
_COLD_WORDS = frozenset({w for w, state in STATE_WORDS.items() if state == "COLD"} | {"colder"})
_INSTRUMENT = frozenset({"with", "using", "via", "by"})
_SUBJECT_SKIP = frozenset({"please", "also", "now", "kindly", "go", "just", "you", "can", "could", "would",
                           "robot", "robots", "should", "must", "will", "i", "want", "need", "lets", "let", "us",
                           "me", "we", "carefully", "quickly", "immediately", "then", "and", "to", "try", "help",
                           "time", "it", "is", "the", "one", "two", "three", "four", "five", "all", "both", "each",
                           "of", "them", "team", "someone", "somebody", "sure", "make"}) | INTERJECTIONS


def _scene_parts(scene_types: Sequence[str] | Scene) -> tuple[tuple[str, ...], Counter[str]]:
    if isinstance(scene_types, Scene):
        counts = Counter(o.object_type for o in scene_types.objects)
    else:
        counts = Counter(str(t) for t in scene_types if str(t).strip())
        if all(n == 1 for n in counts.values()):  # a plain type list says nothing about how many
            return tuple(sorted(counts)), Counter()
    return tuple(sorted(counts)), counts


def _parents(scene_types: Sequence[str] | Scene) -> dict[str, str]:
    if not isinstance(scene_types, Scene):
        return {}
    parents: dict[str, str] = {}
    for obj in scene_types.objects:
        if obj.parent is not None and scene_types.has(obj.parent):
            parents.setdefault(obj.object_type, scene_types.get(obj.parent).object_type)
    return parents


def interpret(instruction: str, scene_types: Sequence[str] | Scene, *,
              similarity: Similarity | None = None) -> Interpretation:
    """Read an instruction against a scene's object types. Never raises on any text.

    ``scene_types`` is a :class:`Scene` or a list of type names (repeat a name to say
    the scene holds several). ``similarity`` grounds unknown words (default: string
    similarity, then sentence embeddings).
    """
    text = instruction if isinstance(instruction, str) else str(instruction)
    types, counts = _scene_parts(scene_types)
    present = present_types(types)
    index = NounIndex(types, present - frozenset(types))
    reader = ObjectReader(index, counts, similarity or default_similarity(), types)
    tokens = tokenize(text)
    notes: list[str] = []
    if len(text) > 20000:
        notes.append("instruction is very long; only its first 2000 words were read")
    frames = read_frames(text, _verb_similarity())
    notes += corrections(text[:MAX_CHARS])
    parents = _all_parents(scene_types)
    raw = _with_purposes(_clauses([_choose_reading(f, reader, parents, notes) for f in frames]))
    notes += [n for f in frames for n in f.notes]
    context = Discourse(parents=_parents(scene_types), scene=scene_types if isinstance(scene_types, Scene) else None)
    readings: list[ClauseReading] = []
    lost_by_clause: list[list[str]] = []
    where_things_are: list[GoalEntry] = []  # places statements said things are at ("the remote's on the chair")
    for raw_clause in raw:
        reading, lost, said = _read_clause(raw_clause, len(readings), reader, present, context)
        stated = reading.goals
        reading, lost = _as_said(raw_clause, reading, lost, said, scene_types, present)
        if raw_clause.described:
            where_things_are += [g for g in stated if g.contains and g.state is None and g not in reading.goals]
        if isinstance(scene_types, Scene):
            reading = _only_from_there(reading, raw_clause, reader, scene_types, present, said)
        notes += said
        readings.append(reading)
        lost_by_clause.append(lost)
    readings = _left_out(raw, readings, reader, notes)
    readings = _door_of_the_place(raw, readings, lost_by_clause, scene_types, present, notes)
    readings = _brought_to_the_speaker(raw, readings, where_things_are, reader, present, notes)
    readings = [_set_up(r, c.tokens, present, notes) for r, c in zip(readings, raw, strict=True)]
    readings = _with_needs(text, readings, [c.source for c in raw], lost_by_clause, scene_types, present, notes)
    impossible = _beyond_the_simulator(raw, readings, lost_by_clause)
    ungrounded = [w for lost in lost_by_clause for w in lost]
    readings = [_with_clearing(r, i, context, scene_types) for i, r in enumerate(readings)]
    readings = _placed_once(readings, context)
    notes = [n for n in notes if not any(n.startswith(f"emptying {s}:") for s in context.moved)]
    ungrounded += [f"nowhere to put the {t} from the cleared surface" for t in context.homeless]
    readings = reverse_links(raw, readings)
    readings = drop_passing_picks(readings, notes)
    readings = drop_superseded_placements(readings, notes)
    goals = _closed_with_contents(_last_state_wins(unique(g for r in readings for g in r.goals), notes))
    actions = _merge_actions(readings)
    if not tokens:
        notes.append("empty instruction")
    elif not goals and not actions:
        notes.append("nothing in the instruction could be turned into a goal")
    order = _ordering(raw, any(t in _PARALLEL_MARKS for t in tokens) or "same time" in " ".join(tokens))
    not_understood, remarks = tuple(_unique_str(ungrounded)), tuple(_unique_str(notes))
    return Interpretation(text, goals, actions, order, tuple(readings), not_understood, remarks,
                          questions=_questions(tokens, types, goals),
                          confidence=_confidence(goals, not_understood + impossible, remarks),
                          beyond_the_simulator=impossible)


#: Where a person sits or lies, said as where they are ("I'm on the sofa").
_SEATS = ("Sofa", "ArmChair", "Bed", "Chair", "Desk", "DiningTable", "CoffeeTable")
_AT_WORDS = frozenset({"on", "in", "at"})


def _brought_to_the_speaker(raw: Sequence[RawClause], readings: list[ClauseReading], elsewhere: Sequence[GoalEntry],
                            reader: ObjectReader, present: frozenset[str], notes: list[str]) -> list[ClauseReading]:
    """"I'm on the couch and the remote's way over on the armchair": a person who says where they are and
    where a thing is, away from them, wants it brought to them (unless something else is asked of it)."""
    if not elsewhere:
        return readings
    seat = next((s for c in raw for s in [_speaker_seat(c.tokens, reader)] if s is not None), None)
    if seat is None:
        return readings
    asked = {t for r in readings for g in r.goals for t in (g.name, *g.contains)}
    goals = tuple(GoalEntry(seat, (t,)) for g in elsewhere if g.name != seat for t in g.contains
                  if t not in asked and knowledge.can_place(t, seat, force=False))
    if not goals:
        return readings
    notes += [f"the speaker is at the {seat} and the {g.contains[0]} elsewhere: read as {g} wanted" for g in goals]
    out = list(readings)
    first = next(i for i, c in enumerate(raw) if c.described)
    out[first] = replace(out[first], goals=out[first].goals + goals,
                         actions=out[first].actions + actions_for_goals(goals, present))
    return out


def _speaker_seat(tokens: Sequence[str], reader: ObjectReader) -> str | None:
    """The seat in "I'm (sitting, already) on the sofa", if the clause says one."""
    for at, word in enumerate(tokens):
        if word != "i":
            continue
        near = tokens[at + 1:at + 6]
        if not near or near[0] not in ("m", "am", "ll", "will", "be", "sit", "lie"):
            continue
        where = next((k for k, w in enumerate(near) if w in _AT_WORDS), None)
        if where is None:
            continue
        rest = list(tokens[at + 2 + where:at + 6 + where])
        stop = next((k for k, w in enumerate(rest) if w in ("and", ",", "so", "but")), len(rest))
        found = [t for g in reader.read(rest[:stop]).groups for t in g.items if t in _SEATS]
        if found:
            return found[0]
    return None


_DOORS = frozenset({"door", "doors", "lid", "it"})
_SHUT_VERBS = frozenset({"close", "shut", "open", "closed", "opened"})
_SHUTTING = {Intent.CLOSE.value: GoalState.CLOSED, Intent.OPEN.value: GoalState.OPENED}


def _pronoun_only(words: Sequence[str]) -> bool:
    content = [w for w in words if w not in FILLERS and w not in NEAR_WORDS and w != "to"]
    return bool(content) and all(w in ("it", "them", "that", "this") for w in content)


def _door_of_the_place(raw: Sequence[RawClause], readings: list[ClauseReading], lost: list[list[str]],
                       scene_types: Sequence[str] | Scene, present: frozenset[str],
                       notes: list[str]) -> list[ClauseReading]:
    """"Put the spray in a cabinet and shut the door", "... in a cabinet with the door closed": the door (or lid)
    shut or opened right after a placement is that receptacle's, when it has one."""
    out = list(readings)
    for i in range(1, len(out)):
        state = _SHUTTING.get(out[i].intent or "")
        if out[i].intent is None:  # "... with the door closed": no verb, a state
            said = {STATE_WORDS.get(w) for w in raw[i].tokens}
            state = GoalState.CLOSED if "CLOSED" in said else GoalState.OPENED if "OPENED" in said else None
        words = [w for w in raw[i].tokens if w not in FILLERS and w not in _SHUT_VERBS]
        if state is None or (words and not set(words) <= _DOORS):
            continue
        if out[i].goals and not words:
            continue
        places = [g.name for g in out[i - 1].goals if g.contains and _openable(g.name, scene_types)]
        if not places:
            continue
        goal = GoalEntry(places[-1], (), state)
        notes.append(f"'{' '.join(raw[i].tokens)}' after a placement read as the {places[-1]}'s door: {goal}")
        out[i] = replace(out[i], goals=(goal,), actions=actions_for_goals((goal,), present))
        lost[i] = []
    return out


def _openable(type_name: str, scene_types: Sequence[str] | Scene) -> bool:
    if isinstance(scene_types, Scene):
        return any(o.openable for o in scene_types.objects if o.object_type == type_name)
    info = knowledge.object_type(type_name) if knowledge.canonical_type(type_name) else None
    return info is not None and info.openable


def _beyond_the_simulator(raw: Sequence[RawClause], readings: Sequence[ClauseReading],
                          lost: list[list[str]]) -> tuple[str, ...]:
    """Clauses that asked for nothing groundable and ask what AI2-THOR cannot express ("wake me at 7"):
    said as such, with the reason, and no longer counted as not understood."""
    found: list[str] = []
    for i, (clause, reading) in enumerate(zip(raw, readings, strict=True)):
        if reading.goals or reading.actions or not lost[i]:
            continue
        words = (clause.source or reading.text).strip(" ,.;:!?")
        why = beyond_reason(words)
        if why is not None:
            said = re.sub(r"^(?:(?:and|then|also|but)\s+)+", "", words, flags=re.IGNORECASE)
            found.append(f"'{said}': {why}")
            lost[i] = []
    return tuple(found)


def _confidence(goals: Sequence[GoalEntry], lost: Sequence[str], notes: Sequence[str]) -> float:
    """1 for a reading with nothing left out and nothing guessed; less for each gap and each guess."""
    if not goals:
        return 0.0
    guesses = sum(1 for n in notes if "similarity" in n) + 2 * sum(1 for n in notes if "household knowledge" in n)
    return round(max(0.05, 1.0 - 0.25 * len(lost) - 0.1 * guesses), 2)


def _questions(tokens: Sequence[str], types: Sequence[str], goals: Sequence[GoalEntry]) -> tuple[str, ...]:
    """"the lamp" with a desk lamp and a floor lamp in the scene: which one was meant."""
    present = set(types)
    named = {g.name for g in goals} | {c for g in goals for c in g.contains}
    asked = []
    for word in dict.fromkeys(tokens):
        candidates = [t for t in SYNONYMS.get(word, ()) if t in present]
        if len(candidates) >= 2 and candidates[0] in named and not word.endswith("s"):
            options = " or the ".join(" ".join(split_camel(t)).lower() for t in candidates)
            asked.append(f"Which {word}: the {options}? (read as the {' '.join(split_camel(candidates[0])).lower()})")
    return tuple(asked)


def _all_parents(scene_types: Sequence[str] | Scene) -> frozenset[tuple[str, str]]:
    """(object type, receptacle type) pairs where the scene has such an object in such a receptacle."""
    if not isinstance(scene_types, Scene):
        return frozenset()
    return frozenset((o.object_type, scene_types.get(o.parent).object_type) for o in scene_types.objects
                     if o.parent is not None and scene_types.has(o.parent))


def _choose_reading(frame: Frame, reader: ObjectReader, parents: frozenset[tuple[str, str]],
                    notes: list[str]) -> Frame:
    """"put the book on the shelf in the drawer": the shelf is where the book is when the scene says so."""
    if frame.ambiguous is None:
        return frame
    thing, preposition, landmark = frame.ambiguous
    things = {t for g in reader.read(thing.split()).groups for t in g.items}
    places = {t for g in reader.read(landmark.split()).groups for t in g.items}
    if any((a, b) in parents for a in things for b in places):
        notes.append(f"'{thing} {preposition} the {landmark}' picks out the {thing}: the scene has it there")
        return replace(frame, tokens=frame.alternative, locatives=(*frame.locatives, frame.ambiguous))
    return frame


def _clauses(frames: Sequence[Frame]) -> list[RawClause]:
    """Frames as the clause reader's clauses; a frame the parse left with a gapped second placement
    ("put the statue on the shelf and the watch in the box") is split by the word-level rules."""
    out: list[RawClause] = []
    for frame in frames:
        pieces = split_clauses(frame.tokens) if not frame.negated else [RawClause(frame.tokens, Link.START)]
        for k, piece in enumerate(pieces):
            link = frame.link if k == 0 else piece.link
            out.append(RawClause(piece.tokens, Link.START if not out else
                                 (Link.UNORDERED if link == Link.START else link),
                                 frame.parallel or piece.parallel_marked, frame.source, frame.described,
                                 frame.aside, frame.unknown_verb if k == 0 else "",
                                 tuple(landmark for _, _, landmark in frame.locatives), frame.denied))
    return out


#: "I go to sleep", "we're going to bed": 'go' with a place is read as 'put', and with no thing it is a wish.
_GOING = frozenset({"go", "goes", "going", "gone", "went"})


def _with_needs(text: str, readings: list[ClauseReading], sources: Sequence[str], lost: list[list[str]],
                scene_types: Sequence[str] | Scene, present: frozenset[str], notes: list[str]) -> list[ClauseReading]:
    """Wishes and situations ("I'm off to bed", "guests at eight"): goals from household knowledge.

    A clause that asked for nothing is read against the knowledge; when no clause asked for anything,
    the whole instruction is. What the knowledge explains is no longer counted as not understood."""
    readings = list(readings)
    # a clause that asked for nothing, or whose vague verb came to nothing ("make a sandwich", "make the room
    # dark", "I go to sleep now"); not "turn on the shower" with no shower head, nor "put the apple in the
    # dishwasher" with no apple: those are requests that failed
    empty = [i for i, r in enumerate(readings) if not r.goals and not r.actions and
             (r.intent is None or (r.intent == Intent.MAKE.value and lost[i]) or "make (what?)" in lost[i]
              or (r.intent == Intent.PUT.value and any(w.endswith("(what?)") for w in lost[i])
                  and _GOING & set(tokenize(sources[i] or r.text))))]
    if not empty:
        return readings
    whole = len(empty) == len(readings) or not any(r.goals or r.actions for r in readings)
    if whole:
        empty = list(range(len(readings)))
    targets = [(empty, text)] if whole else [([i], sources[i] or readings[i].text) for i in empty]
    asked = [g for r in readings for g in r.goals]
    for clauses, words in targets:
        needs = read_needs(words, scene_types)
        if not needs or (asked and needs[0].score < _SITUATION_BESIDE_REQUESTS):
            continue  # beside explicit requests, a clause like "I'm still reading" is an explanation
        best = needs[0].score
        chosen = [n for n in needs if n.score >= best - 0.05 and n.goals]
        goals = tuple(g for g in unique(g for n in chosen for g in n.goals) if not _contradicts(g, asked))
        if not goals:
            continue
        for need in chosen:
            notes.append(f"household knowledge: '{need.need}' ({need.score:.2f}, from {', '.join(need.cues)}): "
                         + "; ".join(str(g) for g in need.goals))
        first = clauses[0]
        readings[first] = replace(readings[first], intent="need", goals=goals,
                                  actions=actions_for_goals(goals, present))
        for i in clauses:
            lost[i] = []
    return readings


#: A situation said beside explicit requests adds goals only when its reading is this sure.
_SITUATION_BESIDE_REQUESTS = 0.9


def _last_state_wins(goals: Sequence[GoalEntry], notes: list[str]) -> tuple[GoalEntry, ...]:
    """"Open the safe, put the phone in it, then close it": only the last state asked of a thing is a goal."""
    out: list[GoalEntry] = []
    for goal in goals:
        opposite = OPPOSITE_STATES.get(goal.state) if goal.state is not None else None
        earlier = [g for g in out if opposite is not None and g.name == goal.name and g.state == opposite]
        for g in earlier:
            notes.append(f"'{g}' is a step: a later request leaves it {goal.state.value if goal.state else ''}")
        out = [g for g in out if g not in earlier] + [goal]
    return tuple(out)


def _as_said(clause: RawClause, reading: ClauseReading, lost: list[str], notes: list[str],
             scene_types: Sequence[str] | Scene, present: frozenset[str]) -> tuple[ClauseReading, list[str]]:
    """A clause that tells how things are (``complaints``) or that is the speaker talking about themselves:
    what it could not read is no part of a request."""
    words = " ".join(clause.tokens)
    if clause.unknown_verb and not reading.goals and not reading.actions and not clause.aside:
        lost = [clause.unknown_verb, *lost]  # the verb itself was not understood
    if clause.denied and isinstance(scene_types, Scene):
        reading = as_denial(reading, clause.tokens, scene_types, present, notes)
    elif clause.described and isinstance(scene_types, Scene):
        reading = as_complaint(reading, clause.tokens, scene_types, present, notes)
        if lost and not reading.goals:
            notes.append(f"'{words}' read as how things are: not understood ({'; '.join(lost)}), nothing asked")
            return reading, []
    if clause.aside and lost and not reading.goals and not reading.actions:
        notes.append(f"'{words}' read as the speaker talking about themselves")
        return reading, []
    return reading, lost


def _only_from_there(reading: ClauseReading, clause: RawClause, reader: ObjectReader, scene: Scene,
                     present: frozenset[str], notes: list[str]) -> ClauseReading:
    """"Put the cutlery from the sink on the counter", "slice every vegetable that's on the table": of the
    kinds a category or plural names, only those with a thing in that place at the start."""
    tokens = list(clause.tokens)
    said = list(clause.places)
    for at, word in enumerate(tokens):
        if word in ("from", "off") or (word == "out" and tokens[at + 1 : at + 2] == ["of"]):
            rest = tokens[at + (2 if word == "out" else 1) :]
            stop = next((k for k, w in enumerate(rest) if w in DESTINATION_WORDS or w in (",", "and")), len(rest))
            said.append(" ".join(rest[:stop]))
    places = {t for words in said if words for g in reader.read(words.split()).groups for t in g.items}
    if not places or not reading.goals:
        return reading
    places |= {f"{p}Basin" for p in places if p in ("Sink", "Bathtub")}  # a Sink's things are in its basin

    def there(type_name: str) -> bool:
        return any(holds_at_start(GoalEntry(p, (type_name,)), scene) for p in places)

    goals: list[GoalEntry] = []
    for goal in reading.goals:
        kinds = list(dict.fromkeys(goal.contains))
        kept = [t for t in kinds if there(t)]
        if goal.contains and len(kinds) >= 2 and kept and len(kept) < len(kinds):
            goal = replace(goal, contains=tuple(t for t in goal.contains if t in kept), num_contains=None)
        goals.append(goal)
    states = [g for g in goals if g.state is not None and not g.contains]
    kept_states = [g for g in states if there(g.name)]
    if len({g.name for g in states}) >= 2 and kept_states and len(kept_states) < len(states):
        goals = [g for g in goals if g not in states or g in kept_states]
    if goals == list(reading.goals):
        return reading
    notes.append(f"only what is {' / '.join(dict.fromkeys(said))} at the start: {'; '.join(map(str, goals))}")
    return replace(reading, goals=tuple(goals), actions=actions_for_goals(goals, present))


def _set_up(reading: ClauseReading, tokens: Sequence[str], present: frozenset[str],
            notes: list[str]) -> ClauseReading:
    """"Set the laptop up on the sofa", "get the laptop ready for my call": a device set up is switched on
    (the devices are ``set_up`` in ``reasoner/data/frames.yaml``); fetching it is not the point."""
    said = " ".join(tokens)
    if not (re.search(r"\bset\b(?: \w+){0,4} up\b|\bsetup\b", said) or re.search(r"\bready\b", said)):
        return reading
    devices = frame_words().set_up
    named = [t for g in reading.goals for t in (g.name, *g.contains) if t.lower() in devices and t in present]
    if not named:
        return reading
    goals = [g for g in reading.goals if not (g.state == GoalState.PICKED and g.name in named)]
    goals += [GoalEntry(t, (), GoalState.ON) for t in dict.fromkeys(named)
              if GoalEntry(t, (), GoalState.ON) not in goals]
    notes.append(f"setting up {', '.join(dict.fromkeys(named))} read as switching it on")
    return replace(reading, goals=tuple(goals), actions=actions_for_goals(goals, present))


def _closed_with_contents(goals: Sequence[GoalEntry]) -> tuple[GoalEntry, ...]:
    """"Put the keys in the box and close it": one goal, the box closed with the keys in it (not some box
    closed and some box holding the keys). Only where one placement and one open/closed state name the type."""
    out = list(goals)
    for state_goal in [g for g in goals if g.state in (GoalState.CLOSED, GoalState.OPENED) and not g.contains]:
        placed = [g for g in out if g.name == state_goal.name and g.contains and g.state is None]
        if len(placed) != 1 or sum(1 for g in out if g.name == state_goal.name and not g.contains) != 1:
            continue
        merged = replace(placed[0], state=state_goal.state)
        out = [merged if g is placed[0] else g for g in out if g is not state_goal]
    return tuple(out)


def _contradicts(goal: GoalEntry, asked: Sequence[GoalEntry]) -> bool:
    """A goal from household knowledge never overrides what the instruction asks ("... but not the lamp")."""
    opposite = OPPOSITE_STATES.get(goal.state) if goal.state is not None else None
    return opposite is not None and any(a.name == goal.name and a.state == opposite for a in asked)


def _with_clearing(reading: ClauseReading, position: int, context: Discourse,
                   scene_types: Sequence[str] | Scene) -> ClauseReading:
    """A cleared surface: move each thing on it to the place named, else to where it belongs."""
    if position not in context.cleared or not isinstance(scene_types, Scene):
        return reading
    surface, destination = context.cleared[position]
    moves, homeless = relocations(surface, scene_types, destination)
    if homeless:
        context.homeless += homeless
    goals = reading.goals
    if destination is not None and moves:
        goals = (*goals, GoalEntry(destination, tuple(a.args[0] for a in moves if a.args[1] == destination)))
    context.moved.update({surface} if moves else set())
    return replace(reading, goals=goals, actions=(*reading.actions, *moves))


def _left_out(raw: Sequence[RawClause], readings: list[ClauseReading], reader: ObjectReader,
              notes: list[str]) -> list[ClauseReading]:
    """"Put the fruit in the fridge, but leave the apple out": what is left out is taken from the request before."""
    out = list(readings)
    for i, clause in enumerate(raw):
        words = list(clause.tokens)
        if i == 0 or not words or words[0] not in ("leave", "keep") or "out" not in words[1:]:
            continue
        spared = {t for g in reader.read(words[1 : words.index("out", 1)]).groups for t in g.items}
        previous = out[i - 1]
        if not spared or not any(spared & set(g.contains) for g in previous.goals):
            continue
        goals = tuple(replace(g, contains=tuple(c for c in g.contains if c not in spared), num_contains=None)
                      if g.contains else g for g in previous.goals)
        out[i - 1] = replace(previous, goals=tuple(g for g in goals if g.contains or g.state is not None),
                             actions=tuple(a for a in previous.actions
                                           if not (a.skill == "PutObject" and a.args[0] in spared)))
        out[i] = replace(readings[i], goals=(), actions=())
        notes.append(f"'{' '.join(words)}': {', '.join(sorted(spared))} left out of the request before")
    return out


def _placed_once(readings: list[ClauseReading], context: Discourse) -> list[ClauseReading]:
    """"Tidy the table: the food into the fridge, ...": a thing the instruction places itself is not
    also moved to where it usually belongs."""
    named = {a.args[0] for i, r in enumerate(readings) if i not in context.cleared for a in r.actions
             if a.skill == "PutObject"}
    out = []
    for i, reading in enumerate(readings):
        if i in context.cleared:
            reading = replace(reading, actions=tuple(a for a in reading.actions
                                                     if a.skill != "PutObject" or a.args[0] not in named))
        out.append(reading)
    return out


def _unique_str(items: Sequence[str]) -> list[str]:
    return list(dict.fromkeys(items))


def _merge_actions(readings: Sequence[ClauseReading]) -> tuple[TerminalAction, ...]:
    """All clauses' actions in order; a device switch/open/close asked twice is kept once."""
    out: list[TerminalAction] = []
    for reading in readings:
        for action in reading.actions:
            if action.skill in ("SwitchOn", "SwitchOff", "OpenObject", "CloseObject") and action in out:
                continue
            out.append(action)
    return tuple(out)


def _ordering(raw: Sequence[RawClause], parallel_words: bool) -> Ordering:
    links = {c.link for c in raw[1:]}
    sequential = bool(links & {Link.SEQUENTIAL, Link.BEFORE_PREVIOUS})
    parallel = parallel_words or Link.PARALLEL in links or any(c.parallel_marked for c in raw)
    if sequential and parallel:
        return Ordering.MIXED
    if sequential:
        return Ordering.SEQUENTIAL
    if parallel:
        return Ordering.PARALLEL
    return Ordering.UNORDERED


def _with_purposes(clauses: Sequence[RawClause]) -> list[RawClause]:
    """"put the apple in the fridge to chill it" -> two clauses, the purpose after the main one."""
    out: list[RawClause] = []
    for clause in clauses:
        tokens = clause.tokens
        cut = next((i for i in range(1, len(tokens) - 1)
                    if tokens[i] == "to" and verb_lemma(tokens[i + 1]) in VERBS and tokens[i + 1] not in ("put",)
                    and not _is_particle_use(tokens, i)), None)
        if cut is None:
            out.append(clause)
            continue
        main, purpose = tokens[:cut], tokens[cut + 1 :]
        if len(purpose) == 1:
            purpose = (*purpose, "it")
        out.append(RawClause(main, clause.link, clause.parallel_marked, clause.source, clause.described))
        out.append(RawClause(purpose, Link.SEQUENTIAL, clause.parallel_marked, clause.source))
    return out


def _is_particle_use(tokens: Sequence[str], i: int) -> bool:
    """"go to" / "next to" are places, not purposes."""
    return tokens[i - 1] in ("next", "close", "go", "back", "due", "up")


_LOOSE_PARTICLES = frozenset({"off", "out", "up", "down", "over"})
_HAND_OVER = frozenset({"bring", "brings", "fetch", "carry", "carries", "take", "takes", "get"})
_EXCEPT = frozenset({"except", "excluding", "besides", "but"})


def _exclusions(rest: list[str], reader: ObjectReader) -> tuple[list[str], frozenset[str]]:
    """"all the food except the bread": the words after "except" name what to leave out."""
    for i, token in enumerate(rest):
        if token in _EXCEPT or tuple(rest[i : i + 2]) in (("other", "than"), ("apart", "from")):
            end = i + 1
            while end < len(rest) and rest[end] not in DESTINATION_WORDS:
                end += 1
            left_out = reader.read(rest[i + 1 : end])
            names = frozenset(t for g in left_out.groups for t in g.items)
            return rest[:i] + rest[end:], names
    return rest, frozenset()


def _without(group: ObjectGroup, excluded: frozenset[str]) -> ObjectGroup:
    if not excluded:
        return group
    items = tuple(t for t in group.items if t not in excluded)
    num = group.num if group.num is not None and group.num < len(items) else None
    return replace(group, items=items, num=num, holding=tuple(t for t in group.holding if t not in excluded))


_PART_OF_LAST = frozenset({"door", "doors", "lid"})
_CLEARING = frozenset({Intent.EMPTY, Intent.PICK, Intent.PUT, Intent.TRASH})
_UNIVERSAL = frozenset({"everything", "all", "stuff", "things", "whatever", "anything", "clutter", "mess", "junk"})


def groups_exist(objects: ObjectReading) -> bool:
    return bool(objects.groups and objects.groups[0].items)


_HANG_VERBS = frozenset({"hang", "hangs"})
_HOLDER_WORDS = frozenset({"holder", "hanger", "rack", "rail", "hook", "dispenser", "stand"})


def _held(objects: ObjectReading) -> set[str]:
    return {t for g in objects.groups for t in g.items}


def _own_holder(held: set[str], present: frozenset[str]) -> str | None:
    """The receptacle made for exactly these things ("the towel" -> TowelHolder), if the scene has it."""
    for receptacle, accepted in sorted(knowledge.SPECIFIC_RECEPTACLES.items()):
        if receptacle in present and held and held <= accepted:
            return receptacle
    return None


def _negated(tokens: tuple[str, ...]) -> bool:
    """"don't open the fridge", "do not ...", "never ...": a request not to act."""
    words = [t for t in tokens[:4] if t not in ("please", "and", "but", "you", "robot")]
    return bool(words) and (words[0] in ("never", "dont", "avoid") or tuple(words[:2]) in (("don", "t"),
                                                                                           ("do", "not")))


def _find_verb(tokens: tuple[str, ...]) -> int | None:
    i = 0
    while i < len(tokens) and (tokens[i] in _SUBJECT_SKIP or tokens[i].isdigit()):
        if tokens[i] == "make" and i + 1 < len(tokens) and tokens[i + 1] != "sure":
            break
        i += 1
    if i < len(tokens) and verb_lemma(tokens[i]) is not None and not names_object(tokens, i):
        return i
    return None


def _split_at(tokens: Sequence[str], words: frozenset[str]) -> tuple[list[str], list[str], str | None]:
    """Objects before the first preposition, the place after it (a last "off"/"on" is a state, not a place)."""
    for i, token in enumerate(tokens):
        if i == len(tokens) - 1 and token in STATE_WORDS:
            break
        for phrase in _MULTI_PREPOSITIONS:
            if tuple(tokens[i : i + len(phrase)]) == phrase:
                return list(tokens[:i]), list(tokens[i + len(phrase) :]), " ".join(phrase)
        if token in words:
            return list(tokens[:i]), list(tokens[i + 1 :]), token
    return list(tokens), [], None


def _read_clause(clause: RawClause, position: int, reader: ObjectReader, present: frozenset[str],
                 context: Discourse) -> tuple[ClauseReading, list[str], list[str]]:
    tokens = clause.tokens
    text = " ".join(tokens)
    notes: list[str] = []
    lost: list[str] = []
    if _negated(tokens):
        return ClauseReading(text, None), [], [f"negated request {text!r} left out (nothing to achieve)"]
    intent, verb, rest = _intent(tokens, notes)
    repeat = "same" in tokens and context.last_intent is not None and verb in ("do", "repeat", None)
    if repeat:  # "do the same with the tomato": the previous request, for new objects
        intent, verb = context.last_intent, context.last_verb
        rest = list(tokens[tokens.index("same") + 1 :])
        if rest and rest[0] in ("with", "for", "to"):
            rest = rest[1:]
    # drop instruments ("with the sponge"): tools are the planner's business
    for i, token in enumerate(rest):
        if token in _INSTRUMENT and i > 0:
            rest = rest[:i]
            break
    rest, excluded = _exclusions(rest, reader)
    explicit_cold = any(t in _COLD_WORDS for t in rest)
    objects_part, destination_part, preposition = _split_at(rest, DESTINATION_WORDS | SOURCE_WORDS)
    source = preposition in SOURCE_WORDS or preposition in ("out of", "away from")
    source_part: list[str] = []
    if source:  # "take the apple out of the fridge (and put it ...)": where it comes from is not a goal
        source_part, destination_part, preposition = _split_at(destination_part, DESTINATION_WORDS)
        if preposition is None:
            destination_part = []
    objects = reader.read(objects_part)
    clearing = False
    if source_part and (intent in _CLEARING or intent is None) and not objects.groups and \
            (intent == Intent.EMPTY or any(t in _UNIVERSAL for t in objects_part)):
        area = reader.read(source_part)  # "clear everything off the desk": the desk is what is emptied
        if area.groups:
            objects, intent, clearing = area, Intent.EMPTY, True
    lost += list(objects.unknown)
    notes += list(objects.notes)
    if preposition is not None and not source and not destination_part:
        destination_part = ["it"]  # "put the potato inside": inside the thing just mentioned
    near = preposition is not None and (preposition in _NEAR_PHRASES or preposition.split()[0] in NEAR_WORDS)
    if near and source:  # "grab the phone off the counter next to the bread": where the phone is, not a goal
        destination_part, preposition, near = [], None, False
    destination, destination_states = _destination(destination_part, reader, present, context, notes, lost)
    if intent == Intent.WASH and destination in ("Faucet", "ShowerHead", "SinkBasin", "BathtubBasin"):
        destination = None  # "rinse the cloth under the tap": where it is washed, which washing does anyway
    if intent == Intent.PUT and destination is not None and "and" in destination_part and objects.groups:
        more = reader.read(destination_part[destination_part.index("and") + 1:])
        carried = [g for g in more.groups if all(knowledge.can_place(t, destination, force=True) for t in g.items)]
        if carried and len(carried) == len(more.groups):  # "put the bread in the fridge, and the egg as well"
            objects = replace(objects, groups=objects.groups + tuple(carried))
            notes.append(f"'{' '.join(g.phrase for g in carried)}' after the place: into the {destination} too")
    if destination is None and any(t in _HOLDER_WORDS for t in destination_part):
        # "hang it on the holder": the holder for what "it" is
        destination = _own_holder(set(context.last_objects) if objects.pronoun else _held(objects), present)
        if destination is not None:  # "hang the towel on its rack": the receptacle made for it
            lost[:] = [w for w in lost if w not in _HOLDER_WORDS]
            notes.append(f"'{' '.join(destination_part)}' read as {destination}, the receptacle made for it")
    if repeat and destination is None:
        destination = context.last_destination
    if destination is None and intent == Intent.PUT and preposition is None and verb in _HANG_VERBS:
        destination = _own_holder(_held(objects), present)  # "hang the towel": on the holder made for towels
        if destination is not None:
            notes.append(f"'{verb}' with no place: the {destination} made for it")
    if near and destination is not None:
        _, second, again = _split_at(destination_part, DESTINATION_WORDS - NEAR_WORDS - {"to"})
        if again is not None and second:  # "next to the laptop on the sofa": the sofa is the place
            placed, _ = _destination(second, reader, present, context, [], [])
            if placed is not None:
                destination, near = placed, False
    if near and context.last_objects and _pronoun_only(destination_part):
        destination = context.last_objects[-1]  # "put the pen beside it": beside the thing just named
    if near and destination is not None:
        landmark = destination
        destination = context.put_at.get(landmark) or context.parents.get(landmark)
        if destination is None:
            lost.append(f"{preposition} {landmark} (not a receptacle; the scene does not say what it stands on)")
        else:
            notes.append(f"'{preposition} {landmark}': on the {destination} the {landmark} stands on")
    if intent == Intent.EMPTY and groups_exist(objects):
        clearing = True
    if clearing:  # the surface ends empty; its things go to the place named, if any
        surface = objects.groups[0].items[0]
        context.cleared[position] = (surface, destination)
        destination, near = None, False
        if context.scene is not None:  # "... and put it all on the desk": "it" is what was on the surface
            things = objects_on(surface, context.scene)
            if things:
                context.pending_objects = things
    states = list(objects.states) + destination_states
    if intent is None and verb is not None:
        lost.append(verb)
    if intent is None:
        intent = _verbless_intent(objects, destination, states, position, context)
    if intent == Intent.MAKE and destination is None and not states and objects.groups and all(
            conv.cookable_form(t) is not None and conv.has_flag(t, "pickupable") for g in objects.groups
            for t in g.items):
        intent = Intent.COOK  # "make me some toast", "make the potatoes": food is made by cooking it
    if intent in (Intent.MAKE, Intent.PUT, Intent.PICK) and destination is None and states:
        intent = conv.STATE_INTENT[GoalState(states[-1])]
        explicit_cold = explicit_cold or states[-1] == "COLD"
    if intent == Intent.SWITCH_ON and objects.groups and all(t in conv.STOVE_VESSELS for g in objects.groups
                                                             for t in g.items):
        intent = Intent.HEAT  # "put the kettle on": a kettle is not switched, it is heated
    if intent == Intent.PUT and destination is None and (source or verb in _HAND_OVER) and not states:
        intent = Intent.PICK  # "take the apple out of the fridge", "bring me an apple"
    if intent in (Intent.PICK, Intent.TRASH, Intent.THROW) and destination is not None:
        intent = Intent.TRASH if destination == "GarbageCan" else Intent.PUT
    groups = [g for g in (_without(g, excluded) for g in objects.groups) if g.items]
    if not groups and (objects.pronoun or intent is not None):
        said = objects.pronoun or any(t in _PART_OF_LAST for t in objects_part) or (  # "don't shut the door"
            destination is not None and not objects.unknown and position > 0)  # "slice it and put in fridge"
        groups = resolve_pronoun(intent, context, present, said, notes)
    if intent == Intent.MAKE and "coffee" in tokens:
        intent = Intent.COFFEE
        lost = [w for w in lost if w != "coffee"]
    realized = realize(intent, verb or "", groups, destination, explicit_cold, present, context, notes)
    lost += list(realized.failed)
    notes += list(realized.notes)
    after = clause_after(clause, position, groups, destination, context)
    remember(context, groups, destination, intent, position)
    if context.pending_objects:
        context.last_objects, context.pending_objects = context.pending_objects, []
        context.last_counts = {t: context.last_objects.count(t) for t in context.last_objects}
    if intent is not None:
        context.last_intent, context.last_verb, context.last_destination = intent, verb, destination
    reading = ClauseReading(text, intent.value if intent else None, realized.goals, realized.actions, after,
                            clause.link == Link.PARALLEL or clause.parallel_marked)
    if intent is None and not groups and not lost and tokens:
        notes.append(f"no request found in {text!r}")
    return reading, lost, notes


def _intent(tokens: tuple[str, ...], notes: list[str]) -> tuple[Intent | None, str | None, list[str]]:
    """The clause's verb (with its particle, next to it or at the end) and the words after it."""
    at = _find_verb(tokens)
    if at is None:
        return None, None, [t for t in tokens if t not in ("please", "make", "sure")]
    word = tokens[at]
    lemma = verb_lemma(word) or word
    rest = list(tokens[at + 1 :])
    if rest and (lemma, rest[0]) in PHRASAL:
        return PHRASAL[(lemma, rest[0])], word, rest[1:]
    trimmed = [t for t in rest if t not in ("please", "now", "too", "again", "also", "as", "well")]
    if trimmed and (lemma, trimmed[-1]) in PHRASAL and (lemma in PHRASAL_ONLY or trimmed[-1] in ("away", "up", "out")):
        last = len(rest) - 1 - rest[::-1].index(trimmed[-1])
        return PHRASAL[(lemma, trimmed[-1])], word, rest[:last] + rest[last + 1 :]
    if lemma in VERBS:
        if rest and rest[0] in _LOOSE_PARTICLES:  # "rinse off the apple", "wipe down the counter"
            rest = rest[1:]
        return VERBS[lemma], word, rest
    notes.append(f"'{word}' needs a particle (on/off/up/away) to say what to do")
    return None, word, rest


def _destination(tokens: Sequence[str], reader: ObjectReader, present: frozenset[str], context: Discourse,
                 notes: list[str], lost: list[str]) -> tuple[str | None, list[str]]:
    if not tokens:
        return None, []
    reading = reader.read(tokens)
    notes += list(reading.notes)
    lost += list(reading.unknown)
    if reading.groups:
        group = reading.groups[0]
        if group.from_category is not None and len(set(group.items)) > 1:
            notes.append(f"'{group.phrase}' as a place: chose {group.items[0]}")
        return conv.placement_target(group.items[0], present), []
    if reading.pronoun:
        for name in reversed(context.history):
            info = known_type(name)
            if info is None or info.receptacle:
                return conv.placement_target(name, present), []
    states = [STATE_WORDS[t] for t in tokens if t in STATE_WORDS]
    return None, states


def _verbless_intent(objects: ObjectReading, destination: str | None, states: Sequence[str], position: int,
                     context: Discourse) -> Intent | None:
    """"the apple in the fridge", "lights off": no verb, but a place or a state."""
    if not objects.groups and not objects.pronoun:
        return None
    if destination is not None:
        return Intent.PUT
    if states:
        return conv.STATE_INTENT[GoalState(states[-1])]
    return None


