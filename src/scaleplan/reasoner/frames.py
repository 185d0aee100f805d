"""Frames from the dependency parse: one per request the instruction makes.

A frame is a predicate with the words it governs. The parse decides what belongs to which
predicate (so "rinse the bowl and the plate, then stack them" is two frames whatever the verbs
are), and the frame builder then reads, from the tree:

* **order** - "then/next/finally/afterwards" (sequential), "while/meanwhile" (parallel), the
  subordinators "after/once/when X" (X first) and "before/until X" (X later), purpose "to X";
* **negation** - a negated predicate is a constraint, not a request;
* **light verbs** - "give the mug a scrub" is "scrub the mug" (``action_nouns`` in the data);
* **placing verbs** - "drop the keys into the bowl", "pop the bread in the toaster": with a goal
  place, a verb of putting means a placement, whatever it means alone;
* **unknown verbs** - a verb the vocabulary does not know is a placement when it has a goal place,
  else it is matched to the nearest known verb (string, then embedding similarity);
* **locatives** - "the book on the bed", "the mug that is by the sink": a place that picks out an
  object, not where it goes. It is taken out of the clause and kept as the frame's ``locatives``.

The frame's words (``tokens``) are what the clause reader (:mod:`scaleplan.reasoner.interpret`)
grounds; the vocabulary is in ``reasoner/data/frames.yaml``.

>>> [(f.link.value, " ".join(f.tokens)) for f in read_frames("Give the mug a scrub, then pop it in the sink.")]
[('start', 'scrub the mug'), ('sequential', 'put it in the sink')]
>>> f = read_frames("Put the book that is on the bed into the drawer")[0]
>>> " ".join(f.tokens), f.locatives
('put the book into the drawer', (('book', 'on', 'bed'),))
"""

from __future__ import annotations

import re
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from functools import cache, lru_cache
from importlib import resources
from typing import Any

import yaml

from scaleplan.reasoner.clauses import Link, tokenize, verb_lemma
from scaleplan.reasoner.lexicon import PHRASAL, PHRASAL_ONLY, STATE_WORDS, VERBS, Intent
from scaleplan.reasoner.mentions import PART_WORDS
from scaleplan.reasoner.nouns import object_phrases, object_words
from scaleplan.reasoner.parse import parse_sentences
from scaleplan.reasoner.spelling import spelled

#: Dependency labels a predicate can have in an instruction.
_CLAUSAL = frozenset({"ROOT", "conj", "dep", "advcl", "xcomp", "ccomp", "pcomp", "parataxis"})
#: Labels the small model gives an imperative it mistakes for a noun ("Slice lettuce ...").
_MISTAGGED = frozenset({"compound", "nmod", "npadvmod", "amod", "nsubj", "appos", "dobj"})
_START_WORDS = frozenset({"and", "then", "please", "also", "now", "just", "next", "finally", "first", "kindly",
                          ",", "but", "or", "so", "lastly", "later", "afterwards", "you"})
_THEME_LABELS = frozenset({"dobj", "dative", "nsubjpass", "attr", "oprd", "conj", "appos", "pobj", "ROOT",
                           "compound", "npadvmod", "nsubj"})


@dataclass(frozen=True)
class Vocabulary:
    wrappers: frozenset[str]
    light_verbs: frozenset[str]
    action_nouns: dict[str, str]
    verb_synonyms: dict[str, str]
    informal: dict[str, str]
    placing_verbs: frozenset[str]
    subject_placing: frozenset[str]
    politeness: frozenset[str]
    goal_prepositions: frozenset[str]
    source_prepositions: frozenset[str]
    sequential: frozenset[str]
    first: frozenset[str]
    parallel: frozenset[str]
    marks_first: frozenset[str]
    marks_later: frozenset[str]
    placing_and_closing: frozenset[str]
    left_alone: frozenset[str]
    set_up: frozenset[str]


@cache
def vocabulary() -> Vocabulary:
    """The frame builder's word lists (``reasoner/data/frames.yaml``), loaded once."""
    return load_frame_words(resources.files("scaleplan.reasoner").joinpath("data/frames.yaml").read_text("utf-8"))


def load_frame_words(text: str) -> Vocabulary:
    """Parse and check ``frames.yaml``'s text; a YAML boolean where a word belongs is a ValueError."""
    raw = yaml.safe_load(text)
    sets = {k: frozenset(str(w).lower() for w in v) for k, v in raw.items() if isinstance(v, list)}
    for name in ("informal", "action_nouns", "verb_synonyms"):
        if any(isinstance(v, bool) or isinstance(k, bool) for k, v in raw[name].items()):
            raise ValueError(f"frames.yaml: {name!r} holds a boolean; quote words like \"on\" and \"off\"")
    for name, words in sets.items():  # YAML reads a bare on/off/yes/no as a boolean: quote them
        if words & {"true", "false"}:
            raise ValueError(f"frames.yaml: list {name!r} holds a boolean; quote words like \"on\" and \"off\"")
    return Vocabulary(action_nouns={str(k): str(v) for k, v in raw["action_nouns"].items()},
                      informal={str(k): str(v) for k, v in raw["informal"].items()},
                      verb_synonyms={str(k): str(v) for k, v in raw["verb_synonyms"].items()}, **sets)


@dataclass(frozen=True)
class Frame:
    """One request: its words for the clause reader, how it is ordered, what the parse told."""

    tokens: tuple[str, ...]
    link: Link
    parallel: bool = False
    negated: bool = False
    predicate: str | None = None  # the verb as read (after light-verb and placing-verb readings)
    locatives: tuple[tuple[str, str, str], ...] = ()  # (object word, preposition, landmark words)
    notes: tuple[str, ...] = ()
    alternative: tuple[str, ...] = ()  # the words if ``ambiguous`` is where the object is, not where it goes
    ambiguous: tuple[str, str, str] | None = None
    condition: tuple[str, ...] = ()  # a state asked for before this request ("once the TV is on, ...")
    source: str = ""  # the request's words as written
    described: bool = False  # says how things are ("the mug's been sat in the sink all day"), asks nothing
    then: tuple[str, ...] = ()  # a request the verb brings with it ("lock it away in the safe": close the safe)
    aside: bool = False  # the speaker talking about themselves ("I've hated them for years"), no request
    unknown_verb: str = ""  # the request's verb when the vocabulary does not know it (left out of ``tokens``)
    denied: bool = False  # a thing should not be as it is ("the knife shouldn't be on the counter")


def known_verb(word: str) -> bool:
    """Whether the vocabulary knows the word as a verb (any inflection)."""
    vocab = vocabulary()
    lemma = verb_lemma(word)
    return lemma is not None or word in vocab.placing_verbs or word in vocab.light_verbs


def _lemma(token: Any) -> str:
    text = token.lower_
    known = verb_lemma(text)
    if known is not None:
        return known
    lemma = str(token.lemma_).lower()
    return lemma if lemma and lemma.isalpha() else text


def _phrase(tokens: Sequence[Any], at: int) -> tuple[str, int]:
    """The preposition starting at position ``at`` (one or more words) and how many words it takes."""
    vocab = vocabulary()
    words = [t.lower_ for t in tokens[at : at + 4]]
    for size in (4, 3, 2):
        phrase = " ".join(words[:size])
        if len(words) >= size and (phrase in vocab.goal_prepositions or phrase in vocab.source_prepositions):
            return phrase, size
    return (words[0], 1) if words else ("", 0)


def _starts_clause(token: Any, sentence: Sequence[Any]) -> bool:
    position = sentence.index(token)
    before = [t for t in sentence[:position] if t.lower_ not in ("please", "kindly", "you", "just", "now", "also")]
    return not before or before[-1].lower_ in _START_WORDS or before[-1].pos_ in ("PUNCT", "CCONJ")


def _is_predicate(token: Any, sentence: Sequence[Any]) -> bool:
    vocab = vocabulary()
    if token.dep_ in ("aux", "auxpass", "prt", "det", "neg", "mark", "cc", "punct", "relcl", "acl", "prep"):
        return False
    lemma = _lemma(token)
    if lemma == "make" and any(c.lower_ == "sure" for c in token.children) and \
            any(c.dep_ == "ccomp" for c in token.children):
        return False  # "make sure the laptop isn't left open": what follows is the request
    if lemma in vocab.wrappers and any(c.dep_ in ("xcomp", "ccomp") and c.pos_ in ("VERB", "AUX") and
                                       _lemma(c) != "be" for c in token.children):
        return False  # "I want you to put ...": the wrapped verb is the request
    if any(c.dep_ == "nsubj" for c in token.children) and any(c.dep_ in ("acomp", "oprd") and c.lower_ in
                                                              STATE_WORDS for c in token.children) and \
            not (token.dep_ == "conj" and any(c.lower_ in ("then", "next", "finally") for c in token.children)):
        return False  # "so it gets cold": a state said of something, part of the request before it; but "and
        # then the box gets closed" is a request of its own
    speaker = any(c.dep_ in ("nsubj", "nsubjpass") and c.lower_ in _FIRST_PERSON for c in token.children)
    if speaker and (token.lower_ in STATE_WORDS or (token.tag_ in ("VBN", "JJ") and any(
            c.dep_ in ("aux", "auxpass") and _lemma(c) == "be" for c in token.children))):
        return False  # "I'm chilled to the bone", "I'm shattered": how the speaker feels, not a request
    pronoun_subject = any(c.dep_ in ("nsubj", "nsubjpass") and c.pos_ == "PRON" for c in token.children)
    if lemma in ("do", "finish") and pronoun_subject and \
            any(c.lower_ in vocab.marks_first | vocab.marks_later for c in token.children):
        return False  # "once that's done", "when you're finished": the end of the step before, not a request
    following = token.nbor().lower_ if token.i + 1 < len(token.doc) else ""
    previous = token.nbor(-1) if token.i > 0 else None
    if lemma in PHRASAL_ONLY and following in ("on", "off") and \
            (previous is None or previous.pos_ not in ("DET", "ADJ", "NOUN", "PROPN", "NUM")):
        return True  # "... once that's done switch off the lamp": "switch" taken for the light switch
    if f"{token.lower_} {following}" in object_phrases():
        return False  # "watering can", "dish sponge": the first word of an object's name
    said_of = any(c.dep_ in ("aux", "nsubj") for c in token.children) and token.pos_ == "VERB"
    if token.lower_ in vocab.verb_synonyms and token.i + 1 < len(token.doc) and \
            token.nbor().lower_ in ("it", "them", "the", "a", "an", "my", "your", "that", "this", "those", "these") \
            and (token.i == 0 or token.nbor(-1).lower_ in ("and", ",", "then", "please", "n", "to", "also", "just")):
        return True  # "... and light it", "then bin the peel": a verb that is also a noun, used as a verb
    if not known_verb(lemma) and not known_verb(token.lower_) and (
            ((token.lower_ in object_words() or token.lower_.rstrip("s") in object_words()) and not said_of)
            or (token.dep_ == "conj" and token.head.pos_ in ("NOUN", "PROPN"))):
        return False  # "the pen and pencil", "apple and lettuce": a noun the tagger took for a verb
    if lemma in vocab.subject_placing and token.tag_ == "VBG" and token.i > 0 and \
            token.nbor(-1).pos_ in ("NOUN", "PROPN") and not any(c.dep_ == "aux" for c in token.children):
        return False  # "... and the phone lying on the bed into a drawer": where the phone is, not a request
    if token.pos_ == "VERB" and token.dep_ in _CLAUSAL and lemma != "be":
        return True
    if lemma in vocab.subject_placing and token.i + 1 < len(token.doc) and _is_goal_prep(token.nbor()) and \
            token.i > 0 and token.nbor(-1).pos_ in ("NOUN", "PROPN", "PRON"):
        return True  # "the pen and book sitting on the dresser belong in a drawer", parsed as a noun
    known = lemma in VERBS or lemma in PHRASAL_ONLY or any(lemma == v for v, _ in PHRASAL) \
        or lemma in vocab.placing_verbs
    if known and token.dep_ in _CLAUSAL and any(c.dep_ == "nsubj" for c in token.children):
        return True  # "while robot 2 slices the tomato"
    return known and token.dep_ in _CLAUSAL | _MISTAGGED and _starts_clause(token, sentence)


def _owner(token: Any, predicates: Sequence[Any], sentence: Sequence[Any]) -> Any:
    """The predicate a token belongs to: the nearest one before it in the text (the first predicate takes
    what comes before it). Instructions are lists of requests, and on them the small parser's attachments
    are less reliable than word order ("put apple and lettuce in the fridge" makes "lettuce" a verb whose
    object is the fridge); the tree is used for the roles inside each request. Order words and conjunctions
    just before a predicate belong to it ("..., then stack them")."""
    if ((_order_word(token) and token.lower_ not in _TRAILING) or token.lower_ in ("and", "but", ",")) and \
            token.dep_ in ("advmod", "cc", "punct", "npadvmod", "prep"):
        after = [p for p in predicates if 0 < p.i - token.i <= 3]
        if after:
            return after[0]
    before = [p for p in predicates if p.i <= token.i]
    linear = before[-1] if before else predicates[0]
    node = token  # the tree's own predicate, when no other request lies between them ("but don't shut it")
    subject = False  # the path went up through a subject ("..., and the remote and the card go on the table")
    for _ in range(64):
        if node in predicates:
            low, high = sorted((node.i, token.i))
            if node.i > token.i and not subject and \
                    any(t.lower_ in ("but", "and", ",", ";") for t in token.doc[token.i + 1 : node.i]):
                return linear  # "put A, B and C in a cabinet, but leave D": the list belongs to "put"
            return node if not any(low < p.i < high for p in predicates) else linear
        if node.head.i == node.i:
            break
        subject = subject or (node.dep_ == "nsubj" and node.head in predicates
                              and _lemma(node.head) in vocabulary().subject_placing)
        node = node.head
    return linear


def _subtree(token: Any) -> list[Any]:
    return list(token.subtree)


_THEM_THINGS = re.compile(r"\bthem (\w+s)\b", re.I)
#: "get the laptop going", "get it brewing", "have the tap running": a device made to run is switched on
#: "I want the shower going", "I need the tap running": wanted on
_WANT_GOING = re.compile(r"\b(want|need|like)\s+((?:the|my|a)\s+[a-z]+(?:\s+[a-z]+)?|it)\s+(?:going|running)\b", re.I)
#: "dark and no water running", "no lights on": the thing off (running water is a tap's)
_NONE_RUNNING = re.compile(r"\bno\s+([a-z]+)\s+(?:running|on|going|burning)\b", re.I)
#: "read on the sofa, with the big lamp on": a state said alongside, as one more request
_WITH_STATE = re.compile(r",\s*with\s+((?:the|my|a|that)\s+[a-z]+(?:\s+[a-z]+)?)\s+(on|off|open|closed|shut)\b", re.I)
_GET_GOING = re.compile(r"\b(?:get|have)\s+((?:(?:the|a|an|that|this|my|your)\s+)?[a-z]+(?:\s+[a-z]+)?|it|that|this)\s+"
                        r"(?:going|running|started|brewing|working)\b", re.I)
_WORD = re.compile(r"[A-Za-z0-9&']+(?:-[A-Za-z]+)*")


def normalise(text: str) -> str:
    """Text-speak, informal spellings and misspelt household words as ordinary words ("cn u shut teh
    lappy pls", "stik it in the cabnet"); a hyphenated word is looked up whole ("a once-over"), then
    word by word."""
    informal = vocabulary().informal
    text = _THEM_THINGS.sub(r"those \1", text)  # "smash one of them vases": dialect "them" for "those"
    text = _GET_GOING.sub(r"switch \1 on", text)
    text = _WANT_GOING.sub(r"\1 \2 on", text)
    text = _NONE_RUNNING.sub(lambda m: f"the {'tap' if m.group(1).lower() == 'water' else m.group(1)} off", text)
    text = _WITH_STATE.sub(r", and make \1 \2", text)

    def word(m: re.Match[str]) -> str:
        said = m.group(0)
        whole = informal.get(said.lower())
        if whole is not None:
            return whole
        parts = said.split("-")
        return "-".join(informal.get(p.lower()) or spelled(p) for p in parts)

    return _WORD.sub(word, text)


def corrections(text: str) -> list[str]:
    """Notes for the misspelt words :func:`normalise` puts right ("'cabnet' read as 'cabinet'")."""
    informal = vocabulary().informal
    out = []
    for match in _WORD.finditer(text):
        for part in match.group(0).split("-"):
            right = spelled(part) if part.lower() not in informal else part
            if right != part:
                out.append(f"'{part}' read as '{right}' (spelling)")
    return list(dict.fromkeys(out))


def read_frames(text: str, similar_verb: Callable[[str], str | None] | None = None) -> list[Frame]:
    """The instruction's frames, in text order. ``similar_verb`` maps an unknown verb to a known one."""
    frames: list[Frame] = []
    for number, sentence in enumerate(parse_sentences(normalise(text))):
        sentence = [t for t in sentence if not t.is_space]
        if not sentence:
            continue
        predicates = [t for t in sentence if _is_predicate(t, sentence)]
        if not predicates:
            words = tuple(w for t in sentence for w in tokenize(t.text) if w not in (",", "."))
            better = _better_place(sentence)
            if better:  # "the drawer would be a better home for it": put it in the drawer
                frames.append(Frame(better, Link.START if not frames else Link.UNORDERED,
                                    notes=(f"'{' '.join(words)}' read as '{' '.join(better)}'",),
                                    source="".join(t.text_with_ws for t in sentence).strip()))
                continue
            if words:
                root = next((t for t in sentence if t.dep_ == "ROOT"), None)
                # "the remote's over on the armchair", "I'm on the couch and the remote's on the armchair"
                copulas = [root, *(c for c in root.children if c.dep_ == "conj")] if root is not None else []
                said = any(_says_how_things_are(c) for c in copulas)
                denied = not said and any(_says_how_things_are(c, negated=True) for c in copulas)
                frames.append(Frame(words, Link.START if not frames else Link.UNORDERED, described=said or denied,
                                    source="".join(t.text_with_ws for t in sentence).strip(), denied=denied))
            continue
        lead = _verbless_lead(sentence, predicates[0])
        if lead:  # "both loo rolls into a drawer please, and close it after": a request without a verb first
            frames.append(Frame(tuple(w for t in lead for w in tokenize(t.text) if w not in (",", ".")),
                                Link.START if not frames else Link.UNORDERED,
                                source="".join(t.text_with_ws for t in lead).strip()))
            sentence = [t for t in sentence if t not in lead]
        owned: dict[int, list[Any]] = {p.i: [] for p in predicates}
        for token in sentence:
            owned[_owner(token, predicates, sentence).i].append(token)
        sentence_frames = [_frame(p, owned[p.i], predicates, similar_verb) for p in predicates]
        for frame in _order(sentence_frames, predicates, first_sentence=number == 0 and not frames):
            if frame.condition:
                frames.append(Frame(frame.condition, frame.link if not frames else Link.UNORDERED))
                frame = replace(frame, link=Link.SEQUENTIAL)
            frames.append(frame)
            if frame.then:
                frames.append(Frame(frame.then, Link.SEQUENTIAL, source=frame.source))
    return frames


def _polite_negative(predicate: Any) -> bool:
    """"You wouldn't pass me the remote?", "would you not grab the phone?", "can't you shut the window?": a
    negated 'you' with would/could/can/will, asked as a question, is a request."""
    children = list(predicate.children)
    asks = any(c.tag_ == "MD" and c.lower_ in ("would", "could", "can", "will", "wo", "ca") for c in children)
    to_you = any(c.dep_ == "nsubj" and c.lower_ in ("you", "u", "ya") for c in children)
    question = any(t.text == "?" for t in predicate.doc[predicate.i:])
    return asks and to_you and question


def _thing_like(token: Any) -> bool:
    """A noun or pronoun, or a word the small parser mistags that names an object ("the remote" as ADJ)."""
    return token.pos_ in ("NOUN", "PROPN", "PRON") or token.lower_ in object_words()


def _says_how_things_are(copula: Any, *, negated: bool = False) -> bool:
    """A clause of 'be' with a thing as its subject and no modal or negation: how things are. With
    ``negated``: one that says, with a negation, how a thing should not be ("the knife can't be there")."""
    subject = next((c for c in copula.children if c.dep_ == "nsubj"), None)
    denial = any(c.dep_ == "neg" for c in copula.children)
    if _lemma(copula) != "be" or denial != negated or (not negated and any(c.tag_ == "MD" for c in copula.children)):
        return False
    return _describes(copula, subject, False) is not None and subject is not None and \
        subject.lower_ not in _SPEAKERS and _thing_like(subject)


#: "... would be better/safer/a good home": a place said to suit a thing better.
_BETTER = frozenset({"better", "safer", "best", "nicer", "tidier", "good", "home", "place", "spot", "somewhere"})


def _better_place(sentence: Sequence[Any]) -> tuple[str, ...]:
    """"The drawer would be a better home for it", "somewhere up on a shelf would be safer": a placement."""
    root = next((t for t in sentence if t.dep_ == "ROOT"), None)
    if root is None or _lemma(root) != "be" or not any(c.tag_ == "MD" and c.lower_ in ("would", "'d", "might")
                                                       for c in root.children):
        return ()
    said = [t for t in root.subtree if t.dep_ in ("attr", "acomp", "amod") and t.lower_ in _BETTER]
    place = [t for t in sentence if t.i < root.i and t.pos_ in ("NOUN", "PROPN") and t.lower_ in object_words()]
    if not said or not place:
        return ()
    thing = next((c for t in said for p in t.children if p.dep_ == "prep" and p.lower_ == "for"
                  for c in p.children if c.dep_ == "pobj"), None)
    thing_words = [w for t in thing.subtree for w in tokenize(t.text)] if thing is not None else ["it"]
    where = [w for t in sentence if t.i < root.i and t.lower_ not in ("somewhere", "up", "down", "over")
             and t.dep_ != "aux" for w in tokenize(t.text)]
    preposition = [] if where and where[0] in vocabulary().goal_prepositions else ["in"]
    return ("put", *thing_words, *preposition, *where)


def _verbless_lead(sentence: Sequence[Any], first: Any) -> list[Any]:
    """The words before the first predicate when they are a request of their own: a thing and where it goes,
    then a break ("," / "and" / "then") before the predicate."""
    lead = [t for t in sentence if t.i < first.i]
    cut = max((k for k, t in enumerate(lead) if t.lower_ in (",", "and", "then", ";")), default=None)
    if cut is None or cut == 0:
        return []
    words = lead[:cut]
    has_thing = any(t.pos_ in ("NOUN", "PROPN") and t.lower_ in object_words() for t in words)
    has_place = any(_is_goal_prep(t) for t in words)
    said_of = any(t.dep_ in ("nsubj", "nsubjpass") and t.head.i == first.i for t in words)
    return lead if has_thing and has_place and not said_of else []


def _frame(predicate: Any, tokens: list[Any], predicates: Sequence[Any],
           similar_verb: Callable[[str], str | None] | None) -> Frame:
    vocab = vocabulary()
    notes: list[str] = []
    drop: set[int] = set()
    locatives: list[tuple[str, str, str]] = []
    alternative: set[int] = set()
    ambiguous: tuple[str, str, str] | None = None
    lemma = _lemma(predicate)
    verb = predicate.lower_
    # order, negation and subordinating words are read, then left out of the words
    negated = any(t.dep_ == "neg" or t.lower_ in ("never", "dont") for t in tokens if t.head.i == predicate.i) or \
        any(t.lower_ in ("never",) for t in tokens)
    if negated and _polite_negative(predicate):  # "you wouldn't fetch me the phone, love?": a request
        negated = False
        notes.append(f"'{predicate.lower_}' in a polite negative question read as a request")
    alone = lemma in ("leave", "let") and any(t.lower_ in vocab.left_alone for t in tokens if t.i > predicate.i)
    if alone:  # "leave the keys on the table alone": a constraint, nothing to do
        notes.append(f"'{predicate.lower_} ... alone' read as 'do not touch'")
    for token in tokens:
        word = token.lower_
        if token.i == predicate.i:
            continue
        if _structural(token, predicate) or (token.dep_ == "prep" and word in vocab.marks_first | vocab.marks_later
                                             and not any(c.dep_ == "pobj" for c in token.children)):
            drop.add(token.i)
    # "once it's there, switch it on", "when they're clean": a condition on the state, not a request;
    # but a state of something named ("once the TV is on") is asked for too, first
    waits = False
    condition: tuple[str, ...] = ()
    for child in predicate.children:
        marks = {c.lower_ for c in child.children if c.dep_ in ("mark", "advmod")}
        if child.dep_ == "advcl" and child not in predicates and _lemma(child) in ("be", "get", "look", "seem") \
                and marks & (vocab.marks_first | vocab.marks_later):
            drop.update(t.i for t in child.subtree)
            waits = True
            said = [t for t in child.subtree if t.dep_ not in ("mark", "aux", "punct") and t.i != child.i]
            if any(t.lower_ in STATE_WORDS for t in said) and any(t.pos_ in ("NOUN", "PROPN") for t in said):
                condition = ("make", *(w for t in said for w in tokenize(t.text)))  # "once the TV is on"
    for child in predicate.children:  # "when it's done, switch the burner off": after the step before
        if child.dep_ == "advcl" and _lemma(child) in ("do", "finish") and child not in predicates and \
                any(c.lower_ in vocab.marks_first for c in child.children):
            drop.update(t.i for t in child.subtree)
            waits = True
    if waits:
        notes.append("a condition on an earlier step ('once ... is ...') read as 'after it'")
    # light verbs: "give the mug a scrub" -> "scrub the mug"
    if lemma in vocab.light_verbs:
        for child in predicate.children:
            action = vocab.action_nouns.get(str(child.lemma_).lower())
            if child.dep_ in ("dobj", "attr") and action is not None:
                drop.update(t.i for t in child.subtree if t.dep_ in ("det", "amod", "advmod") or t.i == child.i)
                drop.update(p.i for p in (*child.children, *predicate.children)  # "have a go at the mug"
                            if p.dep_ == "prep" and p.lower_ in ("at", "on", "with") and p.i > child.i)
                notes.append(f"'{verb} ... a {child.lower_}' read as '{action}'")
                verb, lemma = action, action
                break
    subject = next((c for c in predicate.children if c.dep_ in ("nsubj", "nsubjpass")), None)
    imperative = subject is None or subject.lower_ in ("you", "u", "ya")
    if lemma in vocab.light_verbs | {"fix", "prepare", "cook"}:  # "do me a fried egg": fry the egg
        for child in predicate.children:
            if child.dep_ not in ("dobj", "dative", "attr"):
                continue
            done = next((a for a in child.children if a.dep_ == "amod" and _MADE_BY.get(STATE_WORDS.get(a.lower_, ""))
                         and a.lower_.endswith("ed")), None)
            if done is not None:
                verb = lemma = _PARTICIPLE_VERB.get(done.lower_) or _MADE_BY[STATE_WORDS[done.lower_]]
                drop.add(done.i)
                notes.append(f"'a {done.lower_} {child.lower_}' read as '{verb} the {child.lower_}'")
                break
    if lemma in vocab.verb_synonyms and predicate.pos_ == "VERB" and imperative:
        verb = lemma = vocab.verb_synonyms[lemma]
    goal_pps = [c for c in predicate.children if c.dep_ in ("prep", "prt", "advmod") and _is_goal_prep(c)]
    goal_pps += [g for c in predicate.children if c.lower_ in _IDLE_ADVERBS | {"away", "down", "up"}
                 for g in c.children if g.dep_ == "prep" and _is_goal_prep(g)]  # "lock it away in the safe"
    goal_pps += [g for t in predicate.children if t.dep_ == "dobj" for n in (t, *t.conjuncts) for c in n.children
                 if c.lower_ in ("away", "back") for g in c.children if g.dep_ == "prep" and _is_goal_prep(g)
                 and g not in goal_pps]  # "clear the book and the remote away into the drawers"
    if not goal_pps and not _phrasal(predicate, lemma):  # "put the apple in the fridge" may attach the place
        # to the object; "throw out the bottle on the table" is an idiom, and the table is where the bottle is
        themes = [t for t in tokens if t.head.i == predicate.i and t.dep_ in ("dobj", "dative")]
        themes += [c for t in themes for c in t.conjuncts]
        goal_pps = [c for t in themes for c in t.children if c.dep_ == "prep" and _is_goal_prep(c) and
                    _placing(lemma)]
    stated = any(t.lower_ in STATE_WORDS and t.i > predicate.i and t.dep_ not in ("prep",) for t in tokens)
    wanted_at = _wanted_at(predicate) if lemma in ("want", "like", "need", "prefer") and not negated and \
        not stated else None
    if wanted_at is not None:
        goal_pps = [*goal_pps, wanted_at]
    # "shut the lid on the laptop", "open the door of the fridge": the part stands for the thing it is part of
    for child in [c for c in predicate.children if c.dep_ in ("dobj", "nsubjpass")]:
        if child.lower_ not in PART_WORDS or _placing(lemma) or VERBS.get(lemma) == Intent.PUT:
            continue
        whole = [p for p in (*child.children, *goal_pps) if p.dep_ == "prep" and p.lower_ in ("on", "of")
                 and any(g.dep_ == "pobj" and g.pos_ in ("NOUN", "PROPN") for g in p.children)]
        if whole:
            drop.update({child.i, whole[0].i} | {t.i for t in child.children if t.dep_ == "det"})
            goal_pps = [g for g in goal_pps if g.i != whole[0].i]
            notes.append(f"'the {child.lower_} {whole[0].lower_} ...' read as the thing it is part of")
    # locatives: relative clauses and places on the object that are not where it goes
    for token in tokens:
        if token.i in drop or token.i == predicate.i:
            continue
        if _lemma(token) in vocab.subject_placing and token.tag_ == "VBG" and token not in predicates:
            # "... and the phone lying on the bed into a drawer": where the phone lies, then where it goes
            where = [c for c in token.children if c.dep_ == "prep" and _is_goal_prep(c)]
            thing = next((c for c in token.children if c.dep_ == "nsubj"), None)
            if len(where) >= 2 and thing is not None:
                drop.update({token.i} | {t.i for t in where[0].subtree})
                locatives.append(_locative(thing, where[0]))
                continue
        if token.head.i == predicate.i:
            continue
        head = token.head
        if head.dep_ not in _THEME_LABELS or head.pos_ not in ("NOUN", "PROPN", "PRON"):
            continue
        if token.dep_ in ("relcl", "acl") and token not in predicates and wanted_at is not None and \
                wanted_at.i in {t.i for t in token.subtree}:
            drop.add(token.i)  # "I'd like the watch tucked into a drawer": the wish's place, not where it is
            continue
        if token.dep_ in ("relcl", "acl") and token not in predicates:
            place = next((c for c in token.subtree if c.dep_ == "prep" and _is_goal_prep(c)), None)
            if place is not None or token.dep_ == "relcl":
                places = [c for c in token.subtree if c.dep_ == "prep" and _is_goal_prep(c)]
                # the request's own verb, parsed inside the clause ("the pen sitting on the dresser belong in
                # a drawer") stays out of it
                inside = {t.i for t in token.subtree}
                owns_request = predicate.i in inside
                keep = {predicate.i} | {t.i for t in predicate.subtree if t.i > predicate.i} if owns_request else set()
                places = [p for p in places if p.i not in keep]
                if len(places) >= 2 and (not goal_pps or head.dep_ == "conj") and _placing(lemma):
                    keep |= {t.i for t in places[-1].subtree}  # "the knife that is on the counter in the drawer"
                    goal_pps = goal_pps if goal_pps else [places[-1]]
                drop.update(t.i for t in token.subtree if t.i not in keep)
                if place is not None and place.i not in keep:
                    locatives.append(_locative(head, place, stop=predicate.i if owns_request else None))
        elif token.dep_ == "prep" and _is_goal_prep(token) and token not in goal_pps and \
                token.lower_ not in ("into", "onto") and \
                head.dep_ != "pobj" and any(c.dep_ == "pobj" for c in token.children) and \
                not (head.dep_ == "conj" and (_placing(lemma) or lemma in vocab.subject_placing)):
            # ("... and the watch in the box", "the soap goes on the counter and the spray in a cabinet": a gapped
            # place, not where the thing is; "into" and "onto" say where a thing goes, never where it is)
            drop.update(t.i for t in token.subtree)
            locatives.append(_locative(head, token))
    if len(goal_pps) >= 2 and _placing(lemma) and goal_pps[0].lower_ not in ("next", "beside", "near", "by",
                                                                          "behind", "close"):
        # "put the book on the shelf in the drawer" (the book is on the shelf) or "put the apple in the bowl
        # on the table" (the bowl is): the scene decides, so both readings are kept
        first = goal_pps[0]
        theme = next((c for c in predicate.children if c.dep_ in ("dobj", "dative")), None)
        if theme is not None and first.i < goal_pps[-1].i:
            alternative = {t.i for t in first.subtree}
            ambiguous = _locative(theme, first)
    # "crack the egg into the pan": the cracked egg goes into the pan
    cracked_into = lemma == "crack" and any(g.lower_ in ("into", "in") and g.head.i == predicate.i for g in goal_pps)
    # "smash the vase on the shelf", "slice the bread on the board": a verb that puts nothing anywhere; its place
    # is where the thing is
    # ("lock the phone in the safe" puts it there; "shut the laptop on the dresser" does not)
    shut_inside = lemma in vocab.placing_and_closing and any(g.lower_ in ("in", "into", "inside") for g in goal_pps)
    if VERBS.get(lemma) in _NO_PLACE and not _phrasal(predicate, lemma) and not shut_inside and not cracked_into:
        theme = next((c for c in predicate.children if c.dep_ in ("dobj", "nsubjpass")), None)
        for place in [g for g in goal_pps if g.head.i == predicate.i and g.lower_ in ("on", "in", "by", "near",
                                                                                   "beside", "next", "under")]:
            if theme is not None:
                drop.update(t.i for t in place.subtree)
                locatives.append(_locative(theme, place))
            goal_pps = [g for g in goal_pps if g.i != place.i]
    # what the verb means here
    then: tuple[str, ...] = ()
    unknown = ""
    has_goal_place = bool(goal_pps) and not any(_phrase([c], 0)[0] in vocab.source_prepositions for c in goal_pps
                                                if c.lower_ in ("out", "off"))
    intent = VERBS.get(lemma)
    if has_goal_place and (lemma in vocab.placing_verbs | vocab.placing_and_closing or
                           (intent is None and imperative) or intent == Intent.EMPTY) and \
            lemma not in PHRASAL_ONLY and \
            (intent not in _OWN_PLACE or lemma in vocab.placing_and_closing) and \
            (not _phrasal(predicate, lemma) or intent == Intent.EMPTY):  # "clear the books away into the drawer"
        notes.append(f"'{predicate.lower_}' with a place read as 'put'")
        verb = "put"
        if lemma in vocab.placing_and_closing:
            place = goal_pps[-1]
            then = ("close", *(w for t in place.subtree if t.i != place.i for w in tokenize(t.text)))
            notes.append(f"'{predicate.lower_} ... {place.lower_} ...' also closes it")
    elif intent is None and not _phrasal(predicate, lemma) and lemma not in vocab.light_verbs \
            and lemma not in vocab.wrappers and similar_verb is not None:
        nearest = similar_verb(lemma)
        if nearest is not None and nearest != lemma:
            notes.append(f"'{predicate.lower_}' read as '{nearest}' by similarity")
            verb = nearest
        elif lemma not in PHRASAL_ONLY and lemma not in vocab.placing_verbs and predicate.pos_ == "VERB" and \
                predicate.lower_ not in object_words():
            unknown = predicate.lower_  # "sit and read at the table": a verb, never an object ("read" is no bread)
    if lemma in ("want", "like", "need", "prefer", "wish") and stated and \
            any(c.dep_ in ("dobj", "ccomp", "xcomp", "oprd") for c in predicate.children):
        verb = "make"  # "I'd like the blinds open", "I want the bowl spotless": the state is the request
        notes.append(f"'{predicate.lower_} ... <state>' read as 'make ... <state>'")
    elif wanted_at:
        verb = "put"  # "they'll want the remote handy on the coffee table": a thing wanted in a place
        notes.append(f"'{predicate.lower_} the ... on/in ...' read as 'put'")
    front = False
    described = _describes(predicate, subject, negated) and not then
    if lemma in vocab.subject_placing and subject is not None and _thing_like(subject) and \
            subject.lower_ not in _SPEAKERS and goal_pps and not described:
        verb, front = "put", True  # "the cutlery goes in the drawer": put the cutlery in the drawer
        notes.append(f"'{predicate.lower_}' with the thing as its subject read as 'put'")
    said_of = [c for c in predicate.children if c.dep_ == "nsubjpass" or  # "the potato's": the parser's possessive
               (c.dep_ == "poss" and any(g.dep_ == "case" for g in c.children))]
    passive = predicate.tag_ == "VBN" and bool(said_of) and not described and not front and not negated and \
        VERBS.get(lemma) is not None and verb == predicate.lower_
    if passive:  # "once the potato's cooked in the microwave": cook the potato in the microwave (first)
        verb, front = lemma, True
        drop.update(c.i for c in predicate.children if c.dep_ in ("auxpass", "aux"))
        drop.update(g.i for c in said_of for g in c.children if g.dep_ == "case")
    drop |= _trailing_politeness(tokens, predicate)
    words = _words(tokens, drop, predicate, verb, negated)
    aside = subject is not None and subject.lower_ in _FIRST_PERSON and intent is None and not front and \
        lemma not in vocab.wrappers | vocab.light_verbs and verb == predicate.lower_
    if unknown and len(words) > 1 and words[0] == unknown:
        words = words[1:]
    else:
        unknown = ""
    if cracked_into:
        theme = next((c for c in predicate.children if c.dep_ == "dobj"), None)
        if theme is not None and theme.lower_ in words:
            at = words.index(theme.lower_)
            words = ("put", *(w for w in words[1:at] if w != "crack"), "cracked", *words[at:])
            notes.append(f"'crack the {theme.lower_} into ...' read as 'put the cracked {theme.lower_} into ...'")
    while len(words) > 1 and words[-1] in ("and", "but", "or", "then", ",", ";"):
        words = words[:-1]  # "switch the TV on and, while ...": the "and" joins the next request
    if alone:
        words, negated = ("dont", *words), True
    if front:
        words = (verb, *(w for w in words if w != verb))
    other = _words(tokens, drop | alternative, predicate, verb, negated) if ambiguous else ()
    source = "".join(t.text_with_ws for t in sorted(tokens, key=lambda t: t.i)).strip()
    return Frame(words, Link.SEQUENTIAL if waits else Link.UNORDERED, negated=negated, predicate=verb, source=source,
                 locatives=tuple(locatives), notes=tuple(notes), alternative=other, ambiguous=ambiguous,
                 condition=condition, described=described, then=then, aside=aside, unknown_verb=unknown)


#: Intents whose place belongs to the request as it is ("heat the soup in the pan", "close the lid on ..."): a
#: place with them is not a placement.
_OWN_PLACE = frozenset({Intent.PUT, Intent.TRASH, Intent.CHILL, Intent.HEAT, Intent.COOK, Intent.TOAST, Intent.FILL,
                        Intent.WASH, Intent.SLICE, Intent.SWITCH_ON, Intent.SWITCH_OFF, Intent.OPEN, Intent.CLOSE})
#: Intents that move nothing: a place said with them is where the thing is.
_NO_PLACE = frozenset({Intent.BREAK, Intent.SLICE, Intent.OPEN, Intent.CLOSE, Intent.SWITCH_ON, Intent.SWITCH_OFF})
#: Subjects that are the speaker or the helper: their clauses are requests or wishes, not how things are.
_FIRST_PERSON = frozenset({"i", "we"})
_SPEAKERS = _FIRST_PERSON | {"you", "u", "ya", "someone", "somebody", "anyone", "anybody", "everyone", "one"}
#: "I think my phone's off": verbs of opinion whose clause still says how things are.
_OPINION = frozenset({"think", "reckon", "guess", "believe", "suppose", "notice", "see", "bet", "swear", "feel"})
#: Auxiliaries that make a clause say how things should be, not how they are.
_MODALS = frozenset({"should", "must", "could", "would", "can", "will", "shall", "might", "may", "ought", "'d",
                     "'ll", "need", "needs", "wo", "ca", "have", "has", "got"})


def _wanted_at(predicate: Any) -> Any:
    """"I want my phone on the bedside table": the object of a wish, with a place, is a thing to put there.
    The place's preposition, or None."""
    theme = next((c for c in predicate.children if c.dep_ == "dobj" and c.pos_ in ("NOUN", "PROPN")), None)
    if theme is None:
        return None
    named = [t for t in (theme, *theme.children) if t.dep_ in ("dobj", "amod", "compound") and
             t.lower_ in object_words()]  # "the remote handy": the small parser makes "remote" the adjective
    if not named:
        return None
    places = [c for c in (*theme.children, *predicate.children) if c.dep_ == "prep" and _is_goal_prep(c)]
    around = [c for n in (theme, *theme.conjuncts) for c in n.children] + list(predicate.children)
    places += [g for c in around if c.dep_ in ("amod", "oprd", "acomp", "advmod")
               or (c.dep_ in ("acl", "relcl") and _placing(_lemma(c)))  # "the watch tucked into a drawer"
               for g in c.children if g.dep_ == "prep" and _is_goal_prep(g)]  # "the remote handy on the table"
    return next((p for p in places if _names_a_place(p)), None)


def _names_a_place(prep: Any) -> bool:
    """"on the table", "into one of the drawers": the preposition's object is a thing of the house."""
    for g in prep.children:
        if g.dep_ != "pobj":
            continue
        if g.lower_ in object_words() or g.lower_.rstrip("s") in object_words():
            return True
        if g.lower_ in ("one", "any", "either", "each") and any(
                o.dep_ == "pobj" and o.lower_.rstrip("s") in object_words() for p in g.children for o in p.children):
            return True
    return False


def _describes(predicate: Any, subject: Any, negated: bool) -> bool:
    """"my phone's switched off", "the mug's been sat in the sink", "the credit card is lying on the table":
    a thing as the subject, a participle or past, no modal, no negation - how things are, not a request."""
    if subject is not None and subject.lower_ in _FIRST_PERSON and _lemma(predicate) == "leave" and \
            predicate.tag_ in ("VBD", "VBN") and not negated:
        return True  # "I left my mobile switched off": how the mobile is now
    if subject is None or subject.lower_ in _SPEAKERS or subject.pos_ not in ("NOUN", "PROPN", "PRON") or negated:
        return False
    if subject.pos_ == "PRON" and subject.lower_ not in ("it", "they", "that", "this", "these", "those", "he", "she"):
        return False
    if any(c.dep_ in ("aux", "auxpass") and c.lower_ in _MODALS and c.tag_ == "MD" for c in predicate.children):
        return False
    opinion = predicate.dep_ == "ccomp" and _lemma(predicate.head) in _OPINION
    if any(c.dep_ == "mark" for c in predicate.children) or (predicate.dep_ in ("advcl", "xcomp", "ccomp")
                                                             and not opinion):
        return False  # "once it's cooked", "so it gets cold", "make sure it is off": not a statement
    return predicate.tag_ in ("VBN", "VBG", "VBD")


#: A state word and the word for the opposite state, for "isn't left open", "don't switch it off".
_OPPOSITE = {"open": "closed", "opened": "closed", "closed": "open", "shut": "open", "on": "off", "off": "on",
             "running": "off", "lit": "off"}
_KEEP = {Intent.CLOSE: "open", Intent.SWITCH_OFF: "on"}


def _words(tokens: Sequence[Any], drop: set[int], predicate: Any, verb: str, negated: bool) -> tuple[str, ...]:
    words: list[str] = []
    flip = False  # "make sure the laptop isn't left open": the opposite state
    for token in sorted(tokens, key=lambda t: t.i):
        if token.i in drop:
            if token.dep_ == "neg" and token.head.i != predicate.i:
                flip = True
            continue
        if flip and token.lower_ in _OPPOSITE and token.i > predicate.i:
            words.append(_OPPOSITE[token.lower_])
            flip = False
            continue
        if token.dep_ == "acl" and str(token.lemma_).lower() in ("contain", "hold", "carry"):
            words.append("of")  # "a plate containing an egg": a plate of an egg
            continue
        words += [verb] if token.i == predicate.i else [w for w in tokenize(token.text) if w not in (",", ".")]
    if negated and words and any(w in _OPPOSITE for w in words[1:]) and \
            (verb_lemma(verb) or verb) in ("leave", "left", "be", "is", "get", "keep", "stay", "make", "running",
                                           "sit", "sitting", "stand", "standing", "lie", "lying", "remain"):
        flipped = [_OPPOSITE.get(w, w) for w in words
                   if w not in ("not", "dont", "never", "n", "t") and (w != verb or w in _OPPOSITE)]
        return ("make", *flipped)  # "the tap isn't left running": make it off
    if negated and words:
        rest = [w for w in words if w not in ("not", "dont", "never", "n", "t", verb)]
        intent = VERBS.get(verb_lemma(verb) or verb)
        keep = _KEEP.get(intent) if intent is not None and _phrasal_free(words, verb) else None
        if keep is not None:  # "don't shut the fridge": leave it open
            return ("make", *rest, keep)
        words = ["dont", *[w for w in words if w not in ("not", "dont", "never", "n", "t")]]
    return tuple(words)


def _phrasal_free(words: Sequence[str], verb: str) -> bool:
    """Only a plain close/shut/switch-off verb can be kept the other way ("don't shut the door")."""
    return not any((verb, w) in PHRASAL and PHRASAL[(verb, w)] != VERBS.get(verb) for w in words)


#: "a fried egg", "some chopped lettuce": the verb that makes the state the adjective names.
_MADE_BY = {"COOKED": "cook", "SLICED": "slice", "CLEANED": "wash", "HOT": "heat", "COLD": "chill"}
_PARTICIPLE_VERB = {"fried": "fry", "boiled": "boil", "toasted": "toast", "chopped": "chop", "diced": "dice"}

#: Order words said at the end of the request they belong to ("slice them simultaneously, and ...").
_TRAILING = frozenset({"parallelly", "simultaneously", "concurrently", "together", "later"})

#: Adverbs of direction that say nothing about the goal ("bring the CD over", "put it back").
_IDLE_ADVERBS = frozenset({"over", "back", "along", "around", "round", "here", "there"})


def _structural(token: Any, predicate: Any) -> bool:
    """Punctuation, negation, subordinators, "do"-support, order words, idle adverbs: read, not grounded."""
    word = token.lower_
    return (token.dep_ in ("punct", "neg", "mark") or (token.dep_ == "aux" and word in ("do", "did", "does"))
            or (token.dep_ == "cc" and token.i < predicate.i)
            or (token.dep_ in ("advmod", "npadvmod", "cc") and _order_word(token))
            or (token.dep_ in ("advmod", "prt") and word in _IDLE_ADVERBS and token.head.i == predicate.i))


def _order_word(token: Any) -> bool:
    """"then", "next", "finally", "meanwhile" as order words ("next to the salt" is a place)."""
    vocab = vocabulary()
    word = token.lower_
    if token.i + 1 < len(token.doc) and token.nbor().lower_ == "to":
        return False
    return word in vocab.sequential or word in vocab.first or word in vocab.parallel


def _trailing_politeness(tokens: Sequence[Any], predicate: Any) -> set[int]:
    """"..., would you?", "... for me, mate", "... thanks": words after the request that ask nothing."""
    polite = vocabulary().politeness
    ordered = sorted((t for t in tokens if t.i > predicate.i), key=lambda t: t.i)
    out: set[int] = set()
    for token in reversed(ordered):
        if token.lower_ in polite or token.is_punct:
            out.add(token.i)
        else:
            break
    return out


def _phrasal(predicate: Any, lemma: str) -> bool:
    """"turn it off", "get rid of": the verb with a particle (or a light verb before it) is one idiom."""
    return any((lemma, c.lower_) in PHRASAL for c in predicate.children if c.dep_ in ("prt", "prep", "advmod")) or \
        any((c.lower_, lemma) in PHRASAL for c in predicate.children if c.dep_ in ("aux", "auxpass"))


def _placing(lemma: str) -> bool:
    vocab = vocabulary()
    if lemma in vocab.wrappers or lemma in vocab.light_verbs - vocab.placing_verbs:
        return False  # "I want the bowl on the table spotless": the table is where the bowl is
    return lemma in vocab.placing_verbs or VERBS.get(lemma) in (Intent.PUT, Intent.TRASH, Intent.PICK,
                                                               Intent.DROP, Intent.THROW, None)


def _is_goal_prep(token: Any) -> bool:
    vocab = vocabulary()
    word = token.lower_
    if word in ("next", "close", "front", "top") or word in vocab.goal_prepositions:
        return word not in ("to",) or any(c.dep_ == "pobj" for c in token.children)
    return False


def _locative(head: Any, prep: Any, stop: int | None = None) -> tuple[str, str, str]:
    landmark = " ".join(t.lower_ for t in prep.subtree if t.i != prep.i and t.dep_ not in ("det", "prep")
                        and (stop is None or t.i < stop))
    return head.lower_, prep.lower_, landmark


def _order(frames: list[Frame], predicates: Sequence[Any], first_sentence: bool) -> list[Frame]:
    """Each frame's link to the frame before it, from order words, subordinators and purposes."""
    vocab = vocabulary()
    links = [f.link for f in frames]
    parallel = [False] * len(frames)
    for k, predicate in enumerate(predicates):
        words = {t.lower_ for t in predicate.children} | {" ".join((t.lower_, t.nbor().lower_))
                                                           for t in predicate.children if t.i + 1 < len(t.doc)}
        before_words = _words_before(predicate)
        if words & vocab.sequential or before_words & vocab.sequential:
            links[k] = Link.SEQUENTIAL
        if words & vocab.parallel or before_words & vocab.parallel:
            links[k] = Link.PARALLEL
            parallel[k] = True
        mark = _subordinator(predicate)
        head = predicate.head if predicate.dep_ in ("advcl", "pcomp", "xcomp") else None
        while head is not None and head not in predicates and head.head.i != head.i:
            head = head.head
        if head is not None and head in predicates and head.i != predicate.i:
            h = list(predicates).index(head)
            if mark in vocab.marks_first:
                if k > h:
                    links[k] = Link.BEFORE_PREVIOUS  # "put it away after washing it"
                else:
                    links[h] = Link.SEQUENTIAL  # "after washing it, put it away"
            elif mark in vocab.marks_later:
                if k > h:
                    links[k] = Link.SEQUENTIAL  # "wash it before putting it away"
                else:
                    links[h] = Link.BEFORE_PREVIOUS  # "before you leave, switch off the light"
            elif mark in vocab.parallel:
                links[k], parallel[k] = Link.PARALLEL, True
            elif any(c.dep_ == "aux" and c.lower_ == "to" for c in predicate.children) and k > h:
                links[k] = Link.SEQUENTIAL  # a purpose: "put the apple in the fridge to chill it"
    out = []
    for k, frame in enumerate(frames):
        link = Link.START if k == 0 and first_sentence else links[k]
        out.append(replace(frame, link=link, parallel=parallel[k]))
    return out


def _words_before(predicate: Any) -> set[str]:
    """Order words just before the predicate ("..., then put", "and finally turn")."""
    doc = predicate.doc
    words = [doc[i].lower_ for i in range(max(1, predicate.i - 3), predicate.i)]
    return set(words) | {" ".join(words[i : i + 2]) for i in range(len(words) - 1)}


def _subordinator(predicate: Any) -> str | None:
    for child in predicate.children:
        if child.dep_ == "mark" or (child.dep_ == "advmod" and child.lower_ in ("when", "once", "while")):
            return str(child.lower_)
    if predicate.dep_ == "pcomp":
        return str(predicate.head.lower_)  # "after washing it"
    return None


#: Below these scores an unknown verb stays unknown (calibrated on our own sentences:
#: docs/offline-reasoner.md, "Unknown words").
VERB_STRING_THRESHOLD = 0.8
VERB_EMBEDDING_THRESHOLD = 0.68


@cache
def verb_similarity() -> Callable[[str], str | None]:
    """Unknown verb -> the nearest verb the vocabulary knows: misspellings by string similarity,
    other words by embedding similarity (when the embedding model is installed)."""
    from scaleplan.reasoner import embeddings
    from scaleplan.reasoner.similarity import string_score

    verbs = tuple(sorted(v for v in VERBS if len(v) > 2 and not v.endswith("ing") and not v.endswith("ed")
                         and not (v.endswith("s") and (v[:-1] in VERBS or v[:-2] in VERBS))))

    @lru_cache(maxsize=4096)
    def nearest(word: str) -> str | None:
        word = word[:40]
        if len(word) < 3 or not word.isalpha():
            return None
        # scores below the threshold need not be exact: only a best at or above it is returned
        best = max(verbs, key=lambda v: (string_score(word, v, VERB_STRING_THRESHOLD), v))
        if len(word) >= 4 and string_score(word, best) >= VERB_STRING_THRESHOLD:
            return best  # a slip of a short word is too often another word ("die" is no "dice")
        if not embeddings.available():
            return None
        vectors = embeddings.embed((f"to {word}", *(f"to {v}" for v in verbs)))
        scores = vectors[1:] @ vectors[0]
        k = int(scores.argmax())
        return verbs[k] if float(scores[k]) >= VERB_EMBEDDING_THRESHOLD else None

    return nearest
