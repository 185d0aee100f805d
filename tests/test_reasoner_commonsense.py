"""Household common sense (scaleplan.reasoner.commonsense) on sentences written for these tests.

None of these sentences is one of the knowledge file's example phrasings (a test checks that), and none
comes from a benchmark. Each entry has at least two; the scenes are the built-in ones, plain type lists,
and (with the reference data) iTHOR floor plans.
"""

from __future__ import annotations

import contextlib
from collections.abc import Sequence

import pytest
import yaml
from hypothesis import given, settings
from hypothesis import strategies as st

from scaleplan.reasoner import embeddings
from scaleplan.reasoner.commonsense import (
    THRESHOLD,
    HouseholdKnowledgeError,
    NeedReading,
    default_knowledge,
    ground,
    lemmas,
    load_knowledge,
    match_needs,
    read_needs,
)
from scaleplan.task import GoalEntry, GoalState
from scaleplan.world import knowledge
from scaleplan.world.library import BUILTIN_SCENES, load_scene
from scaleplan.world.scene import Scene

SceneSpec = str | tuple[str, ...]

# (need, sentence, scene, goals that must be in that need's reading; () = the reading must have no goals)
CASES: list[tuple[str, str, SceneSpec, tuple[str, ...]]] = [
    ("sleep", "I'm exhausted, I'll turn in", "bedroom", ("LightSwitch is OFF",)),
    ("sleep", "Bedtime for me", "living_room", ("LightSwitch is OFF", "FloorLamp is OFF")),
    ("sleep", "I'm so sleepy I can barely keep my eyes open", ("LightSwitch", "Television", "Blinds"),
     ("LightSwitch is OFF", "Television is OFF", "Blinds is CLOSED")),
    ("film_night", "We're going to watch a film, can you set the room up", "living_room",
     ("LightSwitch is OFF", "FloorLamp is OFF", "Television is ON")),
    ("film_night", "Movie time!", ("LightSwitch", "Laptop", "Blinds"),
     ("LightSwitch is OFF", "Laptop is ON", "Blinds is CLOSED")),
    ("darkness", "Could you make the room dark for my nap", "living_room", ("LightSwitch is OFF", "FloorLamp is OFF")),
    ("darkness", "Dim the lights, please", ("LightSwitch", "Blinds"), ("LightSwitch is OFF", "Blinds is CLOSED")),
    ("reading", "I'd like to read my novel on the sofa", "living_room", ("DeskLamp is ON", "Sofa contains Book")),
    ("reading", "I'm going to do some reading before I sleep", ("LightSwitch", "Newspaper"), ("LightSwitch is ON",)),
    ("hot_drink", "I'd kill for an espresso", "kitchen", ("CoffeeMachine is ON contains Mug",)),
    ("hot_drink", "Could I have a hot chocolate?", ("Mug", "Microwave", "SinkBasin", "Faucet"),
     ("Mug is FILLED", "Mug is HOT")),
    ("hot_drink", "I need a latte to get going", "kitchen", ("CoffeeMachine is ON contains Mug",)),
    ("tea", "Fancy a cuppa?", ("Kettle", "StoveBurner", "StoveKnob", "SinkBasin", "Faucet"),
     ("Kettle is FILLED", "Kettle is HOT")),
    ("tea", "I'd murder a cup of tea", ("Mug", "Microwave", "SinkBasin", "Faucet"), ("Mug is FILLED", "Mug is HOT")),
    ("reheat", "My coffee has gone cold in the mug", ("Mug", "Microwave"), ("Mug is HOT",)),
    ("reheat", "Could you heat up the potato from yesterday", ("Potato", "Microwave", "Mug"), ("Potato is HOT",)),
    ("pasta", "Spaghetti for tea tonight", ("Pot", "SinkBasin", "Faucet", "StoveBurner", "StoveKnob"),
     ("Pot is FILLED", "Pot is HOT")),
    ("pasta", "I fancy some pasta", ("Pot", "SinkBasin", "Faucet", "StoveBurner", "StoveKnob"), ("Pot is FILLED",)),
    ("cold_drink", "An iced drink would hit the spot", "kitchen", ("Mug is FILLED", "Mug is COLD")),
    ("cold_drink", "I want some cold water", ("Cup", "Fridge", "SinkBasin", "Faucet"),
     ("Cup is FILLED", "Cup is COLD")),
    ("thirsty", "I'm parched", "kitchen", ("Mug is FILLED",)),
    ("thirsty", "Can I get a drink of water?", ("Cup", "SinkBasin", "Faucet"), ("Cup is FILLED",)),
    ("breakfast", "What can I have for breakfast?", "kitchen", ("BreadSliced is COOKED",)),
    ("breakfast", "A fried egg would be perfect",
     ("Egg", "Knife", "Pan", "StoveBurner", "StoveKnob", "Bread", "Toaster"), ("EggCracked is COOKED",)),
    ("breakfast", "I'd love some toast", ("Bread", "Knife", "Toaster"), ("BreadSliced is COOKED",)),
    ("meal", "I'm starving, what's for supper?", "kitchen", ("Potato is COOKED", "Plate contains Potato")),
    ("meal", "Could you cook something for lunch", ("Egg", "Knife", "Pan", "StoveBurner", "StoveKnob", "Plate"),
     ("EggCracked is COOKED", "Plate contains EggCracked")),
    ("snack", "I'm feeling a bit peckish", "kitchen", ("Plate contains Apple",)),
    ("snack", "Any snacks around?", ("Apple", "Bowl"), ("Bowl contains Apple",)),
    ("salad", "Could we have a salad", "kitchen", ("Bowl contains LettuceSliced, TomatoSliced",)),
    ("salad", "I feel like a big green salad", ("Lettuce", "Tomato", "Knife", "Plate"),
     ("Plate contains LettuceSliced, TomatoSliced",)),
    ("sandwich", "I'd love a sandwich", "kitchen", ("Plate contains BreadSliced, LettuceSliced, TomatoSliced",)),
    ("sandwich", "A BLT would be great", ("Bread", "Lettuce", "Tomato", "Knife", "Plate"),
     ("Plate contains BreadSliced, LettuceSliced, TomatoSliced",)),
    ("guests", "My friends are coming over tonight", ("LightSwitch", "Sofa"), ("LightSwitch is ON",)),
    ("guests", "Visitors will be here any minute", "bedroom", ("Bed is CLEANED",)),
    ("party", "We're having a party on Saturday", "kitchen",
     ("LightSwitch is ON", "Bottle is COLD", "Mug is CLEANED")),
    ("party", "It's Sam's birthday tomorrow", ("LightSwitch", "WineBottle", "Fridge"),
     ("LightSwitch is ON", "WineBottle is COLD")),
    ("clean_after_meal", "We're done eating, could you deal with it?", "kitchen",
     ("Mug is CLEANED", "Fridge contains Apple, Lettuce, Potato, Tomato")),
    ("clean_after_meal", "Lunch is over and there are leftovers everywhere", "kitchen", ("Mug is CLEANED",)),
    ("dishes", "The sink is full of dirty dishes", "kitchen", ("Mug is CLEANED",)),
    ("dishes", "Someone has to wash up tonight", ("Plate", "Bowl", "SinkBasin", "Faucet"),
     ("Plate is CLEANED", "Bowl is CLEANED")),
    ("tidy_room", "My room is a pigsty", "bedroom", ("Bed is CLEANED",)),
    ("tidy_room", "This place needs a good tidy", "bedroom", ("Bed is CLEANED",)),
    ("messy_surface", "The desk is cluttered with junk", "bedroom", ("Drawer contains Pen, Pencil",)),
    ("messy_surface", "There's no room on the counter to cook", "kitchen",
     ("Drawer contains Knife", "Fridge contains Apple, Lettuce, Potato, Tomato")),
    ("make_bed", "Nobody made the bed this morning", "bedroom", ("Bed is CLEANED",)),
    ("make_bed", "My bed is unmade", "bedroom", ("Bed is CLEANED",)),
    ("child_safety", "The grandkids are staying with us", "kitchen", ("Drawer contains Knife",)),
    ("child_safety", "Our toddler has started climbing on everything", ("Knife", "Drawer", "StoveKnob"),
     ("Drawer contains Knife", "StoveKnob is OFF")),
    ("child_safety", "The toddler could grab that spray bottle", ("SprayBottle", "Cabinet", "Toilet"),
     ("Cabinet is CLOSED contains SprayBottle",)),
    ("privacy", "I'm getting changed, I don't want anyone looking in", "bedroom", ("Blinds is CLOSED",)),
    ("privacy", "I'd like a little privacy please", ("Blinds",), ("Blinds is CLOSED",)),
    ("leaving_house", "I'm off to work now", ("LightSwitch", "StoveKnob"), ("LightSwitch is OFF", "StoveKnob is OFF")),
    ("leaving_house", "We're heading out for dinner", "living_room",
     ("LightSwitch is OFF", "FloorLamp is OFF")),
    ("holiday", "We leave on vacation tomorrow", "living_room",
     ("LightSwitch is OFF", "FloorLamp is OFF", "DeskLamp is OFF", "Television is OFF", "Candle is OFF")),
    ("holiday", "We're going away for a week", "kitchen",
     ("LightSwitch is OFF", "StoveKnob is OFF", "Fridge is CLOSED")),
    ("save_energy", "Our power bill is huge this month", "living_room", ("LightSwitch is OFF", "FloorLamp is OFF")),
    ("save_energy", "Let's try to use less electricity", "kitchen", ("LightSwitch is OFF",)),
    ("bath", "I'm going to have a long bath", ("Faucet", "Bathtub", "LightSwitch"),
     ("Faucet is ON", "LightSwitch is ON")),
    ("bath", "Bath time for the twins", "bathroom", ("Faucet is ON",)),
    ("shower", "I'll hop in the shower", ("ShowerHead", "ShowerDoor", "LightSwitch"),
     ("ShowerHead is ON", "ShowerDoor is CLOSED", "LightSwitch is ON")),
    ("shower", "I'm all sweaty, I need to shower", ("ShowerHead", "ShowerCurtain"),
     ("ShowerHead is ON", "ShowerCurtain is CLOSED")),
    ("brush_teeth", "Time to brush my teeth", "bathroom", ("Faucet is ON",)),
    ("brush_teeth", "Where did I leave my toothbrush", "bathroom", ("Faucet is ON",)),
    ("wash_hands", "I need to wash my hands before eating", "bathroom", ("Faucet is ON",)),
    ("wash_hands", "My hands are sticky from the jam", "kitchen", ("Faucet is ON",)),
    ("toilet_paper", "The toilet roll has run out", "bathroom", ("ToiletPaperHanger contains ToiletPaper",)),
    ("toilet_paper", "There's no toilet paper", ("ToiletPaper", "ToiletPaperHanger"),
     ("ToiletPaperHanger contains ToiletPaper",)),
    ("watch_tv", "Is the football on telly tonight?", "living_room", ("Television is ON",)),
    ("watch_tv", "I want to catch the news on TV", "living_room", ("Television is ON",)),
    ("work_desk", "I've got a deadline tomorrow", "bedroom", ("Laptop is ON",)),
    ("work_desk", "I have homework to finish", ("Desktop", "LightSwitch"), ("Desktop is ON",)),
    ("work_desk", "I'll be working from the sofa", "living_room", ("Laptop is ON", "Sofa contains Laptop")),
    ("headache", "My head is pounding", "living_room", ("LightSwitch is OFF", "FloorLamp is OFF")),
    ("headache", "I've got a migraine", ("LightSwitch", "Blinds", "Cup", "SinkBasin", "Faucet"),
     ("LightSwitch is OFF", "Blinds is CLOSED")),
    ("feeling_cold", "It's chilly in here", "kitchen", ("CoffeeMachine is ON contains Mug",)),
    ("feeling_cold", "I'm shivering", ("Mug", "Microwave", "SinkBasin", "Faucet"), ("Mug is FILLED", "Mug is HOT")),
    ("feeling_hot", "It's boiling in here", "kitchen", ("Mug is FILLED", "Mug is COLD")),
    ("feeling_hot", "This heatwave is unbearable", ("Cup", "Fridge", "SinkBasin", "Faucet", "Blinds"),
     ("Cup is FILLED", "Cup is COLD", "Blinds is CLOSED")),
    ("laundry", "The laundry is piling up", "bathroom", ("Cloth is CLEANED",)),
    ("laundry", "All my clothes need washing", ("Cloth", "SinkBasin", "Faucet"), ("Cloth is CLEANED",)),
    ("trash", "The rubbish is starting to smell", "kitchen", ("GarbageCan is EMPTY",)),
    ("trash", "Could someone empty the bin?", "bathroom", ("GarbageCan is EMPTY",)),
    ("water_plants", "The plants are wilting", "living_room", ()),
    ("water_plants", "Nobody has watered the plants in days", ("HousePlant", "WateringCan"), ()),
    ("morning", "Good morning! Rise and shine", ("Blinds", "CoffeeMachine", "Mug"),
     ("Blinds is OPENED", "CoffeeMachine is ON contains Mug")),
    ("morning", "I just woke up", "kitchen", ("CoffeeMachine is ON contains Mug",)),
    ("pet", "The dog's water bowl is dry", "kitchen", ("Bowl is FILLED",)),
    ("pet", "Has anyone fed the cat?", "kitchen", ("Bowl is FILLED",)),
    ("sick_in_bed", "I've got the flu", ("Cup", "SinkBasin", "Faucet", "TissueBox", "SideTable"),
     ("Cup is FILLED", "SideTable contains TissueBox")),
    ("sick_in_bed", "I'm feeling poorly and staying in bed", "kitchen", ("Mug is FILLED",)),
    ("relax", "I need to unwind after work", "living_room", ("FloorLamp is ON", "LightSwitch is OFF")),
    ("relax", "Let's make it cozy", ("DeskLamp", "LightSwitch"), ("DeskLamp is ON", "LightSwitch is OFF")),
    ("romantic_dinner", "It's our anniversary tonight", "living_room", ("Candle is ON", "LightSwitch is OFF")),
    ("romantic_dinner", "I'm planning a candlelit meal for my wife",
     ("Candle", "LightSwitch", "WineBottle", "Fridge", "Plate", "Plate", "DiningTable"),
     ("Candle is ON", "LightSwitch is OFF", "WineBottle is COLD", "DiningTable contains Plate, Plate")),
    ("set_table", "Dinner is ready in five minutes", ("Plate", "Fork", "Cup", "DiningTable", "CounterTop"),
     ("DiningTable contains Plate",)),
    ("set_table", "Could you lay the table", "kitchen", ("CounterTop contains Plate",)),
    ("groceries", "I've just come back from the shops", "kitchen", ("Fridge contains Apple, Lettuce, Potato, Tomato",)),
    ("groceries", "The groceries are still on the counter", "kitchen",
     ("Fridge contains Apple, Lettuce, Potato, Tomato",)),  # bread lives on the counter (data/homes.yaml)
    ("need_light", "It's pitch black in here", ("LightSwitch", "FloorLamp"), ("LightSwitch is ON",)),
    ("need_light", "It's a bit dim in here for sewing", "living_room", ("DeskLamp is ON",)),  # the room light is on
    ("need_light", "I can't see a thing", ("LightSwitch",), ("LightSwitch is ON",)),
    ("too_bright", "The sun is blinding me", "living_room", ("FloorLamp is OFF",)),
    ("too_bright", "It's too bright to see my screen", ("Blinds",), ("Blinds is CLOSED",)),
    ("quiet", "Keep it down, I'm on the phone", ("Television", "Laptop"), ("Television is OFF", "Laptop is OFF")),
    ("quiet", "The noise is driving me mad", ("Television",), ("Television is OFF",)),
    ("valuables", "There have been break-ins on our street", ("Safe", "Watch", "CreditCard"),
     ("Safe is CLOSED contains Watch",)),  # AI2-THOR's Safe takes no CreditCard
    ("valuables", "Where can I keep my jewellery safe", ("Safe", "Watch"), ("Safe is CLOSED contains Watch",)),
    ("valuables", "The builders are in and my phone is lying about", ("Safe", "Watch", "CellPhone"),
     ("Safe is CLOSED contains CellPhone",)),
    ("food_going_off", "The lettuce will go off if nobody puts it away", "kitchen", ("Fridge contains Lettuce",)),
    ("food_going_off", "That bread has been left out all day", ("Bread", "Fridge", "CounterTop"),
     ("Fridge contains Bread",)),
    ("runny_nose", "Sneezing all morning, ugh", ("TissueBox", "Sofa"), ("TissueBox is PICKED",)),
    ("runny_nose", "I think I've caught a cold", ("TissueBox", "Sofa"), ("TissueBox is PICKED",)),
    ("dry_off", "I'm dripping wet from the rain", ("Towel", "TowelHolder"), ("Towel is PICKED",)),
    ("dry_off", "Just getting out of the shower now", "bathroom", ("Towel is PICKED",)),
    ("daylight", "Let the sun in, it's a gorgeous day", ("Blinds",), ("Blinds is OPENED",)),
    ("daylight", "I'd like some natural light in here", ("Blinds", "LightSwitch"), ("Blinds is OPENED",)),
    ("candlelight", "Let's eat by candlelight", ("Candle", "LightSwitch"), ("Candle is ON", "LightSwitch is OFF")),
    ("candlelight", "Could you light a candle for me", ("Candle", "CounterTop"), ("Candle is ON",)),
    ("nice_smell", "It's a bit musty in here", ("Candle", "Shelf"), ("Candle is ON",)),
    ("nice_smell", "I want the bathroom to smell nice", ("Candle", "CounterTop"), ("Candle is ON",)),
    ("power_cut", "We've had a power cut", ("Candle", "LightSwitch"), ("Candle is ON",)),
    ("power_cut", "The lights keep flickering tonight", ("Candle",), ("Candle is ON",)),
    ("find_thing", "Where are my keys?", ("KeyChain", "CellPhone", "Sofa"), ("KeyChain is PICKED",)),
    ("find_thing", "I've lost my phone somewhere", ("KeyChain", "CellPhone", "Sofa"), ("CellPhone is PICKED",)),
    ("workout", "Time to exercise", ("Dumbbell", "BasketBall"), ("Dumbbell is PICKED",)),
    ("somewhere_to_sit", "There's nowhere to sit on the sofa with all this stuff", ("Sofa", "Laptop"),
     ("Sofa is EMPTY",)),
    ("somewhere_to_sit", "I want to curl up in the armchair with a blanket", ("ArmChair", "Sofa"),
     ("ArmChair is EMPTY",)),
    ("posting_something", "I'm posting the watch to my brother tomorrow", ("Watch", "Box"),
     ("Box is CLOSED contains Watch",)),
    ("posting_something", "This phone has to be sent back to the shop by mail", ("CellPhone", "Box"),
     ("Box is CLOSED contains CellPhone",)),
    ("something_dirty", "The bowl is filthy", ("Bowl", "SinkBasin", "Faucet"), ("Bowl is CLEANED",)),
    ("something_dirty", "That plate is smeared with ketchup", ("Plate", "SinkBasin", "Faucet"),
     ("Plate is CLEANED",)),
    ("going_for_a_run", "I'm going for a run round the park", ("Watch", "Dumbbell"), ("Watch is PICKED",)),
    ("going_for_a_run", "Off jogging now, I want to beat my best lap", ("Watch",), ("Watch is PICKED",)),
    ("leaving_house", "Whoever's the last one out, you know what to do", ("LightSwitch", "Fridge"),
     ("LightSwitch is OFF",)),
    ("hot_water_bottle", "My feet are freezing, I need my hot water bottle filled",
     ("Kettle", "StoveBurner", "StoveKnob", "SinkBasin", "Faucet"), ("Kettle is FILLED", "Kettle is HOT")),
    ("hot_water_bottle", "Could you do me a hottie for bed", ("Pot", "StoveBurner", "StoveKnob", "SinkBasin", "Faucet"),
     ("Pot is FILLED", "Pot is HOT")),
    ("pests", "There are ants crawling all over the worktop", ("Apple", "Bread", "Fridge", "CounterTop"),
     ("Fridge contains Apple, Bread",)),
    ("pests", "I think we've got mice, something has been at the loaf", ("Bread", "Apple", "Fridge"),
     ("Fridge contains Bread",)),
    ("sleep", "I'm having a lie in tomorrow", ("LightSwitch", "Bed"), ("LightSwitch is OFF",)),
    ("bath", "I fancy a long soak tonight", ("Faucet", "Bathtub"), ("Faucet is ON",)),
    ("cold_drink", "I'll want cold water later, there's a bottle by the sink",
     ("Bottle", "Cup", "Fridge", "SinkBasin", "Faucet"), ("Bottle is FILLED", "Fridge contains Bottle")),
    ("done_with_something", "I've finished with the paper now", ("Newspaper", "GarbageCan"),
     ("GarbageCan contains Newspaper",)),
    ("done_with_something", "Nobody needs yesterday's newspaper any more", ("Newspaper", "GarbageCan"),
     ("GarbageCan contains Newspaper",)),
    ("workout", "Workout time, where's the basketball", ("Dumbbell", "BasketBall"), ("BasketBall is PICKED",)),
    ("spill", "Oops, I spilled my drink", ("PaperTowelRoll", "DishSponge"), ("PaperTowelRoll is PICKED",)),
    ("spill", "There's milk all over the floor", ("Cloth", "Sofa"), ("Cloth is PICKED",)),
    ("writing", "I have to write down this phone number", ("Pencil", "Pen"), ("Pen is PICKED",)),
    ("writing", "Let me make a note of that", ("Pencil",), ("Pencil is PICKED",)),
    ("sore_back", "My back hurts, a cushion on the sofa please", ("Pillow", "Sofa", "Bed"),
     ("Sofa contains Pillow",)),
    ("sore_back", "I've got a bad back and I'm sitting in the armchair", ("Pillow", "ArmChair"),
     ("ArmChair contains Pillow",)),
]

NEGATIVES = [
    "put the apple in the fridge",
    "slice the bread",
    "turn off the lights",
    "wash the mug",
    "open the fridge",
    "pick up the remote control",
    "put the knife in the drawer",
    "throw the bottle away",
    "heat the potato in the microwave",
    "switch on the television",
    "place the book on the shelf",
    "put the pillow on the bed",
    "move the chair next to the coffee table",
    "close the blinds and the laptop",
    "put the cup in the sink",
    "put the tomato on the plate",
    "clean the plate",
    "switch off the desk lamp",
    "open the laptop",
    "take the apple out of the fridge",
    "bring me the remote",
    "fill the cup with water",
    "cook the potato",
    "toast the bread",
    "put the watch in the safe",
    "throw the newspaper in the trash",
    "microwave the mug",
    "turn on the faucet",
    "close the shower curtain",
    "break the vase",
    "put the pen next to the pencil",
    "the apple is on the counter",
    "there is a lamp in the corner",
    "the knife is sharp",
    "where is the fridge",
    "the weather is nice today",
    "I like green apples",
    "my name is Sam",
    "the cat is black",
    "the sofa is blue",
    "what time is it",
    "hello",
    "",
    "   ",
    "asdf qwerty zxcv",
]


# Paraphrases that avoid the cue phrases (a few still hold one), read mostly by sentence meaning: the calibration
# set for that path.
MEANING = [
    ("sleep", "I can barely keep my eyes open"), ("sleep", "I'm heading upstairs for the night"),
    ("film_night", "let's see that new thriller everyone is talking about"),
    ("reading", "I want to get lost in a good story"), ("hot_drink", "something warm in a mug would be perfect"),
    ("thirsty", "my throat is so dry"), ("meal", "my stomach is rumbling"),
    ("guests", "the Johnsons will be here at seven"), ("dishes", "the plates from last night are still dirty"),
    ("tidy_room", "this room looks like a bomb went off"),
    ("child_safety", "my nephew is three and touches everything"),
    ("leaving_house", "see you this evening, I'm off"), ("save_energy", "we should cut down on what we use"),
    ("headache", "my temples are throbbing"), ("feeling_cold", "my hands are like ice"),
    ("feeling_hot", "I'm melting"), ("trash", "the kitchen bin stinks"), ("morning", "the alarm just went off"),
    ("relax", "I just want to put my feet up"), ("quiet", "it's really loud in here"),
    ("need_light", "I keep bumping into things in the dark"), ("watch_tv", "what's on the box tonight"),
    ("work_desk", "I have a report to write"), ("runny_nose", "my nose keeps running all day"),
    ("privacy", "I don't want the people across the road watching"), ("bath", "I'd love a long soak"),
    ("laundry", "I've run out of clean socks"), ("romantic_dinner", "I want tonight to be special for my partner"),
]


def _scene(spec: SceneSpec) -> Scene | Sequence[str]:
    return load_scene(spec) if isinstance(spec, str) else spec


def _reading(need: str, readings: Sequence[NeedReading]) -> NeedReading | None:
    return next((r for r in readings if r.need == need), None)


@pytest.mark.parametrize(("need", "sentence", "scene", "expected"), CASES,
                         ids=[f"{c[0]}:{c[1][:30]}" for c in CASES])
def test_sentence_reads_as_need_with_goals(need: str, sentence: str, scene: SceneSpec,
                                           expected: tuple[str, ...]) -> None:
    readings = read_needs(sentence, _scene(scene))
    reading = _reading(need, readings)
    if reading is None and not embeddings.available():
        pytest.skip("this phrasing is read by meaning: it needs the sentence embeddings")
    assert reading is not None, f"{sentence!r} read as {[(r.need, r.score) for r in readings]}"
    goals = [str(g) for g in reading.goals]
    if expected:
        assert set(expected) <= set(goals), (goals, reading.notes)
    else:
        assert goals == [] and reading.notes, reading.notes  # nothing reachable, and the notes say why
    assert THRESHOLD <= reading.score <= 1.0
    assert reading.cues


def test_every_entry_has_two_sentences_that_are_not_its_examples() -> None:
    base = default_knowledge()
    for need in base.needs:
        sentences = [c[1] for c in CASES if c[0] == need.need]
        assert len(sentences) >= 2, need.need
        assert not {s.lower() for s in sentences} & {e.lower() for e in need.examples}, need.need
    assert {c[0] for c in CASES} <= {n.need for n in base.needs}


@pytest.mark.parametrize("sentence", NEGATIVES)
@pytest.mark.parametrize("scene", BUILTIN_SCENES)
def test_instructions_and_small_talk_are_no_needs(sentence: str, scene: str) -> None:
    assert read_needs(sentence, load_scene(scene)) == ()


def test_two_needs_in_one_sentence() -> None:
    readings = read_needs("I'm off to bed, and the kids are still up", load_scene("kitchen"))
    assert [r.need for r in readings] == ["child_safety", "sleep"]
    safety, sleep = readings
    assert {str(g) for g in safety.goals} == {"Drawer contains Knife"}  # the stove is off already
    assert [str(g) for g in sleep.goals] == ["LightSwitch is OFF"]
    assert "off to bed" in sleep.cues


def test_a_cue_inside_a_longer_cue_is_not_a_second_need() -> None:
    # "after dinner" is about the cleaning, not a request for dinner
    assert [r.need for r in read_needs("please clean up after dinner", load_scene("kitchen"))] == ["clean_after_meal"]


def test_a_cue_with_and_in_it_stays_in_one_clause() -> None:
    assert [n.need for n, _, _ in match_needs("rise and shine")] == ["morning"]
    assert [n.need for n, _, _ in match_needs("I need some peace and quiet")] == ["quiet"]


def test_negation_blocks_a_cue() -> None:
    assert _reading("sleep", read_needs("I'm not tired at all", ["LightSwitch"])) is None
    # a clause that denies one need is not read as a neighbouring one by meaning either
    assert read_needs("I'm not hungry", load_scene("kitchen")) == ()


def test_limit_and_order() -> None:
    text = "The guests are coming, the kids are up, and I have a headache"
    readings = read_needs(text, load_scene("living_room"), limit=2)
    assert len(readings) == 2
    assert [r.score for r in readings] == sorted((r.score for r in readings), reverse=True)
    assert read_needs(text, load_scene("living_room"), limit=0) == ()


def test_scene_states_choose_instances() -> None:
    # the built-in living room's FloorLamp is on and its DeskLamp off: only what is on needs switching off
    sleep = read_needs("time for bed", load_scene("living_room"))[0]
    goals = {str(g) for g in sleep.goals}
    assert "FloorLamp is OFF" in goals and "DeskLamp is OFF" not in goals
    assert any("FloorLamp|" in note for note in sleep.notes)
    # with a type list states are unknown, so every lamp is switched off (free if it already is)
    listed = read_needs("time for bed", ["LightSwitch", "FloorLamp", "DeskLamp"])[0]
    assert {"FloorLamp is OFF", "DeskLamp is OFF"} <= {str(g) for g in listed.goals}


def test_places_need_a_scene() -> None:
    reading = read_needs("the counter is a mess", ["CounterTop", "Apple", "Fridge"])[0]
    assert reading.need == "messy_surface" and reading.goals == ()
    assert any("needs a Scene" in note for note in reading.notes)


def test_dirt_needs_a_scene() -> None:
    # guests coming does not mean washing every dish there is; "do the dishes" does
    kitchen = ["LightSwitch", "Plate", "Bowl", "SinkBasin", "Faucet"]
    guests = read_needs("the guests arrive soon", kitchen)[0]
    assert [str(g) for g in guests.goals] == ["LightSwitch is ON"]
    dishes = read_needs("time to do the dishes", kitchen)[0]
    assert {str(g) for g in dishes.goals} == {"Plate is CLEANED", "Bowl is CLEANED"}


def test_named_surface_narrows_the_clutter() -> None:
    desk = read_needs("my desk is a mess", load_scene("bedroom"))[0]
    assert all("Bed" not in str(g) for g in desk.goals)
    notes = " ".join(desk.notes)
    assert "CellPhone" not in notes  # the phone lies on the bed, not on the desk


def test_dirty_first_then_what_is_out() -> None:
    # the built-in kitchen's Mug is dirty: washing up means the Mug, not every dish on the counter
    dishes = _reading("dishes", read_needs("can you wash up", load_scene("kitchen")))
    assert dishes is not None and [str(g) for g in dishes.goals] == ["Mug is CLEANED"]


def test_unreachable_goals_are_left_out_with_a_note() -> None:
    # a bedroom has no sink: a glass of water cannot be filled there
    reading = _reading("thirsty", read_needs("I'm so parched", load_scene("bedroom")))
    assert reading is not None and reading.goals == ()
    assert any("cannot be filled" in note for note in reading.notes)


def _check_goal(goal: GoalEntry, types: frozenset[str]) -> None:
    """The AI2-THOR rules a goal must respect (the reference README), checked independently of the reader."""

    def available(name: str) -> bool:
        info = knowledge.object_type(name)
        return name in types or (info.derived and info.base_type in types and bool({"Knife", "ButterKnife"} & types))

    info = knowledge.object_type(goal.name)
    assert available(goal.name), goal
    if goal.state is GoalState.CLEANED:
        assert goal.name in {"Bed", "Bowl", "Cloth", "Cup", "Mirror", "Mug", "Pan", "Plate", "Pot"}, goal
    if goal.state is GoalState.COOKED:
        assert goal.name in {"Potato", "PotatoSliced", "BreadSliced", "EggCracked"}, goal
    if goal.state in (GoalState.ON, GoalState.OFF):
        assert info.toggleable, goal
    if goal.state in (GoalState.OPENED, GoalState.CLOSED):
        assert info.openable, goal
    if goal.state is GoalState.PICKED:
        assert info.pickupable, goal
    for held in goal.contains:
        assert available(held) and knowledge.can_place(held, goal.name, force=False), goal


@pytest.mark.parametrize("scene_name", BUILTIN_SCENES)
def test_every_entry_grounds_to_reachable_goals_in_every_builtin_scene(scene_name: str) -> None:
    scene = load_scene(scene_name)
    for need in default_knowledge().needs:
        goals, notes = ground(need, scene)
        assert len(set(goals)) == len(goals), need.need
        for goal in goals:
            _check_goal(goal, frozenset(scene.types))
        assert len(notes) >= len(goals)


def test_every_entry_grounds_to_reachable_goals_on_a_full_type_list() -> None:
    everything = tuple(t.name for t in knowledge.object_types() if not t.derived)
    for need in default_knowledge().needs:
        goals, _ = ground(need, everything)
        for goal in goals:
            _check_goal(goal, frozenset(everything))


def test_threshold_separates_the_sentences_written_here() -> None:
    """The calibration: every case's need clears THRESHOLD, no negative reaches it.

    THRESHOLD was chosen on these sentences (cases, MEANING, NEGATIVES): the highest-scoring negative scores
    0.50 and the lowest case 0.73; 0.55 keeps every negative out with a margin and reads 12 of the 28 paraphrases.
    """
    worst_negative = max((s for text in NEGATIVES for _, s, _ in match_needs(text)), default=0.0)
    assert worst_negative < THRESHOLD
    if embeddings.available():
        scores = [next((s for n, s, _ in match_needs(c[1]) if n.need == c[0]), 0.0) for c in CASES]
        assert min(scores) >= THRESHOLD
        # by meaning alone the reader is weaker: a floor, so that a change which loses paraphrases is seen
        read = [need for need, text in MEANING if any(n.need == need for n, _, _ in match_needs(text))]
        assert len(read) >= 12, read


def test_deterministic() -> None:
    scene = load_scene("kitchen")
    text = "We're having friends over for dinner and the kitchen counter is a mess"
    assert read_needs(text, scene) == read_needs(text, scene)


@settings(max_examples=60, deadline=None)
@given(st.text(max_size=300), st.lists(st.sampled_from(["LightSwitch", "Mug", "Bed", "Nope", "", "fridge"]),
                                       max_size=6))
def test_random_text_never_raises(text: str, types: list[str]) -> None:
    readings = read_needs(text, types)
    assert all(isinstance(r, NeedReading) and 0.0 <= r.score <= 1.0 for r in readings)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.sampled_from(["bed", "kids", "the", "not", "tired", "coffee", "table", "mess", "and", ",",
                                 "guests", "dark", "film", "hot", "cold", "n't", "!", "out"]), max_size=25))
def test_word_salad_never_raises(words: list[str]) -> None:
    for scene in ("kitchen", "bedroom"):
        read_needs(" ".join(words), load_scene(scene))


def test_lemmas_are_consistent_for_cues_and_texts() -> None:
    assert lemmas("Going to bed") == lemmas("go to bed")
    assert lemmas("the kids") == lemmas("the kid")
    assert lemmas("I don't") == ("i", "do", "not")


MINIMAL = """
roles:
  light: {types: [LightSwitch]}
needs:
  dark:
    description: darkness
    cues: {strong: [dark please]}
    examples: [make it dark]
    goals:
      - {role: light, state: "OFF", why: dark}
"""


def test_a_minimal_file_loads_and_reads() -> None:
    base = load_knowledge(MINIMAL, source="minimal.yaml")
    readings = read_needs("dark please", ["LightSwitch"], knowledge_base=base)
    assert [(r.need, [str(g) for g in r.goals]) for r in readings] == [("dark", ["LightSwitch is OFF"])]


@pytest.mark.parametrize(("broken", "message"), [
    (MINIMAL.replace("[LightSwitch]", "[LightSwich]"), "role 'light': unknown object type 'LightSwich'"),
    (MINIMAL.replace("role: light", "role: lights"), "need 'dark', goal 1: role: unknown role 'lights'"),
    (MINIMAL.replace('"OFF"', "DIMMED"), "need 'dark', goal 1: unknown state 'DIMMED'"),
    (MINIMAL.replace("why: dark}", "why: dark, when: [sparkly]}"), "need 'dark', goal 1: unknown test 'sparkly'"),
    (MINIMAL.replace("why: dark}", "why: dark, colour: red}"), "unknown keys ['colour']"),
    (MINIMAL.replace("state: \"OFF\", ", ""), "need 'dark', goal 1: a goal needs a state, holds or into"),
    (MINIMAL.replace("{strong: [dark please]}", "{weak: [dark]}"), "need 'dark': cues"),
    (MINIMAL.replace("examples: [make it dark]", "examples: []"), "need 'dark': examples"),
    (MINIMAL.replace("{types: [LightSwitch]}", "{flags: [glowing]}"), "role 'light': unknown flag 'glowing'"),
    (MINIMAL.replace("why: dark}", "why: dark, into: light, count: 0}"), "need 'dark', goal 1"),
    ("needs: [1, 2", "not valid YAML"),
    (MINIMAL + MINIMAL[MINIMAL.index("  dark:"):], "'dark' is given twice"),
    (MINIMAL.replace("roles:", "roles:\n  home: {types: [Drawer]}"), "role 'home': home is reserved"),
    ("places: [1]", "places: expected a mapping"),
])
def test_validation_names_the_entry(broken: str, message: str) -> None:
    with pytest.raises(HouseholdKnowledgeError) as caught:
        load_knowledge(broken, source="broken.yaml")
    assert str(caught.value).startswith("broken.yaml: ")
    assert message in str(caught.value)


def test_the_shipped_file_is_valid_and_covers_the_brief() -> None:
    ids = {n.need for n in default_knowledge().needs}
    assert {"sleep", "film_night", "reading", "hot_drink", "cold_drink", "breakfast", "meal", "guests", "party",
            "clean_after_meal", "dishes", "tidy_room", "child_safety", "privacy", "leaving_house", "holiday",
            "save_energy", "bath", "shower", "brush_teeth", "watch_tv", "work_desk", "headache", "feeling_cold",
            "feeling_hot", "messy_surface", "laundry", "trash", "water_plants", "morning", "pet", "sick_in_bed",
            "relax", "romantic_dinner"} <= ids


# ---- iTHOR floor plans (reference data)

FLOOR_PLAN_CASES = [
    ("FloorPlan301", "I'm going to bed", "sleep", {"LightSwitch is OFF"}),
    ("FloorPlan201", "Let's have a movie night", "film_night", {"LightSwitch is OFF", "Television is ON"}),
    ("FloorPlan1", "Breakfast time!", "breakfast", {"BreadSliced is COOKED"}),
    ("FloorPlan1", "The grandchildren are coming round", "child_safety", {"Drawer contains ButterKnife"}),
    ("FloorPlan401", "I'd like to take a shower", "shower", {"ShowerHead is ON"}),
]


@pytest.mark.data
@pytest.mark.parametrize(("floor_plan", "sentence", "need", "expected"), FLOOR_PLAN_CASES)
def test_floor_plans(data_dir: object, floor_plan: str, sentence: str, need: str, expected: set[str]) -> None:
    scene = load_scene(floor_plan)
    reading = _reading(need, read_needs(sentence, scene))
    assert reading is not None
    assert expected <= {str(g) for g in reading.goals}, reading.notes
    for goal in reading.goals:
        _check_goal(goal, frozenset(scene.types))


@pytest.mark.data
def test_every_entry_grounds_on_every_floor_plan(data_dir: object) -> None:
    for number in (*range(1, 31), *range(201, 231), *range(301, 331), *range(401, 431)):
        scene = load_scene(f"FloorPlan{number}")
        types = frozenset(scene.types)
        for need in default_knowledge().needs:
            for goal in ground(need, scene)[0]:
                _check_goal(goal, types)


def test_goals_on_one_role_pick_the_same_object() -> None:
    # the potato cannot be cooked here, the toast can: the toast is both cooked and served
    reading = _reading("meal", read_needs("I'm hungry", ["Potato", "Bread", "Knife", "Toaster", "Plate"]))
    assert reading is not None
    assert [str(g) for g in reading.goals] == ["BreadSliced is COOKED", "Plate contains BreadSliced"]


_SCALARS = st.one_of(st.none(), st.booleans(), st.integers(-2, 3), st.sampled_from(
    ["light", "LightSwitch", "OFF", "on", "home", "first", "all", "out", "x", "", "pickupable"]))
_JUNK = st.recursive(_SCALARS, lambda inner: st.one_of(
    st.lists(inner, max_size=3),
    st.dictionaries(st.sampled_from(["roles", "places", "homes", "needs", "types", "flags", "in", "not_in", "role",
                                     "state", "into", "holds", "when", "count", "why", "cues", "strong", "weak",
                                     "examples", "goals", "description", "light", "dark", "masks"]),
                    inner, max_size=4)), max_leaves=12)


@settings(max_examples=200, deadline=None)
@given(_JUNK)
def test_junk_knowledge_gives_our_error_never_a_crash(junk: object) -> None:
    with contextlib.suppress(HouseholdKnowledgeError):  # loading or our error; anything else fails the test
        load_knowledge(yaml.safe_dump(junk), source="junk.yaml")


# ---- what the text names, the receptacle's state, context entries, and where things belong


def test_named_narrows_a_role_to_what_the_text_names() -> None:
    kitchen = load_scene("kitchen")
    # food that would spoil: the tomato named, not every piece of food out
    reading = _reading("food_going_off", read_needs("The tomato is going soft sitting out", kitchen))
    assert reading is not None and [str(g) for g in reading.goals] == ["Fridge contains Tomato"]
    # "only": the thing to find must be named, else there is nothing to hand over
    unnamed = _reading("find_thing", read_needs("Where is my thingy?", ["KeyChain"]))
    assert unnamed is None or unnamed.goals == ()


def test_into_named_only_moves_things_to_a_place_the_text_names() -> None:
    room = ["Book", "Bed", "Sofa", "DeskLamp"]
    in_bed = _reading("reading", read_needs("I'll read in bed tonight", room))
    assert in_bed is not None and "Bed contains Book" in {str(g) for g in in_bed.goals}
    nowhere = _reading("reading", read_needs("I'd like to read for a while", room))
    assert nowhere is not None and not any(g.contains for g in nowhere.goals)


def test_unless_named_skips_a_template() -> None:
    # the glare is from the lamp: the lamp goes off, the blinds stay as they are
    glare = _reading("too_bright", read_needs("The glare off the desk lamp is too bright", ["DeskLamp", "Blinds"]))
    assert glare is not None and [str(g) for g in glare.goals] == ["DeskLamp is OFF"]


def test_a_state_with_into_is_the_receptacles() -> None:
    reading = _reading("valuables", read_needs("I'm worried about burglars", ["Safe", "Watch"]))
    assert reading is not None and reading.goals == (GoalEntry("Safe", ("Watch",), GoalState.CLOSED),)


def test_a_context_entry_yields_to_a_need_with_goals() -> None:
    readings = read_needs("Guests are coming and I've got a headache", ["LightSwitch", "Blinds"])
    assert [r.need for r in readings] == ["headache"]
    assert [r.need for r in read_needs("Guests are coming", ["LightSwitch"])] == ["guests"]


def test_home_is_read_from_homes_yaml() -> None:
    from importlib import resources

    shipped = resources.files("scaleplan.reasoner").joinpath("data", "household_needs.yaml").read_text("utf-8")
    assert "homes" not in yaml.safe_load(shipped)  # one place for where things belong: data/homes.yaml
    # bread lives on the counter, so shopping left there stays; the apple goes to the fridge
    reading = _reading("groceries", read_needs("I'm back from the supermarket", load_scene("kitchen")))
    assert reading is not None and "Bread" not in str(reading.goals) and "Apple" in str(reading.goals)


def test_knowledge_error_is_an_input_error() -> None:
    from scaleplan.errors import InputError

    assert issubclass(HouseholdKnowledgeError, InputError) and HouseholdKnowledgeError.exit_code == 2


@pytest.mark.parametrize(("broken", "message"), [
    (MINIMAL.replace("why: dark}", "why: dark, named: maybe}"), "named must be prefer or only"),
    (MINIMAL.replace("why: dark}", "why: dark, into_named: only}"), "into_named needs into: ROLE"),
    (MINIMAL.replace("why: dark}", "why: dark, unless_named: [lights]}"), "unless_named: unknown role 'lights'"),
    (MINIMAL.replace("    description: darkness", "    description: darkness\n    context: maybe"),
     "context must be true or false"),
])
def test_validation_of_the_narrowing_keys(broken: str, message: str) -> None:
    with pytest.raises(HouseholdKnowledgeError, match=message):
        load_knowledge(broken, source="broken.yaml")
