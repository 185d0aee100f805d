"""Statements of how things are, misspellings, and the constructions read by the frame builder since the
second corpus: each test is a sentence of ours, on a small scene written here (no data directory needed)."""

from __future__ import annotations

import pytest

from scaleplan.reasoner import interpret
from scaleplan.reasoner.complaints import holds_at_start
from scaleplan.reasoner.similarity import StringSimilarity
from scaleplan.reasoner.spelling import spelled
from scaleplan.task import GoalEntry, GoalState
from scaleplan.world.scene import Scene, SceneObject

P = frozenset({"pickupable"})
R = frozenset({"receptacle"})


def living_room() -> Scene:
    return Scene("test-living", "living_room", (
        SceneObject("Sofa|1", "Sofa", flags=R),
        SceneObject("CoffeeTable|1", "CoffeeTable", flags=R),
        SceneObject("DiningTable|1", "DiningTable", flags=R),
        SceneObject("Drawer|1", "Drawer", flags=R, openable=True),
        SceneObject("Safe|1", "Safe", flags=R, openable=True),
        SceneObject("Box|1", "Box", flags=P | R, openable=True, parent="CoffeeTable|1"),
        SceneObject("Laptop|1", "Laptop", flags=P, openable=True, is_open=True, parent="Sofa|1"),
        SceneObject("CellPhone|1", "CellPhone", flags=P, parent="DiningTable|1"),
        SceneObject("CreditCard|1", "CreditCard", flags=P, parent="DiningTable|1"),
        SceneObject("KeyChain|1", "KeyChain", flags=P, parent="CoffeeTable|1"),
        SceneObject("RemoteControl|1", "RemoteControl", flags=P, parent="Sofa|1"),
        SceneObject("Television|1", "Television"),
        SceneObject("LightSwitch|1", "LightSwitch", is_toggled=True),
        SceneObject("GarbageCan|1", "GarbageCan", flags=R),
    ))


def kitchen() -> Scene:
    return Scene("test-kitchen", "kitchen", (
        SceneObject("CounterTop|1", "CounterTop", flags=R),
        SceneObject("Sink|1", "Sink", flags=R),
        SceneObject("SinkBasin|1", "SinkBasin", flags=R, parent="Sink|1"),
        SceneObject("Faucet|1", "Faucet"),
        SceneObject("Cabinet|1", "Cabinet", flags=R, openable=True),
        SceneObject("Fridge|1", "Fridge", flags=R, openable=True),
        SceneObject("Mug|1", "Mug", flags=P | R, parent="SinkBasin|1"),
        SceneObject("Cup|1", "Cup", flags=P | R, parent="CounterTop|1"),
        SceneObject("Bottle|1", "Bottle", flags=P, parent="CounterTop|1"),
        SceneObject("GarbageCan|1", "GarbageCan", flags=R),
        SceneObject("LightSwitch|1", "LightSwitch", is_toggled=True),
        SceneObject("Egg|1", "Egg", flags=P, parent="CounterTop|1"),
        SceneObject("Pan|1", "Pan", flags=P | R, parent="CounterTop|1"),
        SceneObject("Bread|1", "Bread", flags=P, parent="CounterTop|1"),
        SceneObject("Knife|1", "Knife", flags=P, parent="CounterTop|1"),
        SceneObject("SoapBar|1", "SoapBar", flags=P, parent="CounterTop|1"),
    ))


def goals(text: str, scene: Scene) -> list[str]:
    return [str(g) for g in interpret(text, scene, similarity=StringSimilarity()).goals]


@pytest.mark.parametrize(("word", "right"), [("cabnet", "cabinet"), ("kettel", "kettle"), ("micowave", "microwave"),
                                             ("Frige", "Fridge"), ("stik", "stick")])
def test_misspelt_household_words_are_put_right(word: str, right: str) -> None:
    assert spelled(word) == right


@pytest.mark.parametrize("word", ["look", "book", "sink", "lamp", "mat", "zzzzzz", "x1"])
def test_real_words_and_nonsense_stay_as_written(word: str) -> None:
    assert spelled(word) == word


def test_a_misspelt_instruction_is_read_and_the_corrections_are_noted() -> None:
    reading = interpret("can sum1 wash teh mug then stik it in the cabnet", kitchen(), similarity=StringSimilarity())
    assert [str(g) for g in reading.goals] == ["Mug is CLEANED", "Cabinet contains Mug"]
    assert "'cabnet' read as 'cabinet' (spelling)" in reading.notes


def test_a_state_that_already_holds_is_read_as_its_opposite_wanted() -> None:
    # the laptop is open: a person saying so wants it shut
    assert goals("The laptop is open.", living_room()) == ["Laptop is CLOSED"]
    assert goals("My phone is switched off, and I'm waiting for a call.", living_room()) == ["CellPhone is ON"]
    assert goals("That laptop shouldn't be sitting there open.", living_room()) == ["Laptop is CLOSED"]


def test_a_place_that_already_holds_is_where_a_thing_is_not_where_it_goes() -> None:
    # the card is on the dining table: that sentence asks nothing; the drawer is where it should go
    text = "My credit card is just lying on the dining table. I want the credit card in the drawer."
    assert goals(text, living_room()) == ["Drawer contains CreditCard"]


def test_a_dirty_thing_said_to_be_so_is_to_be_cleaned() -> None:
    assert goals("The mug has been sat dirty in the sink all day.", kitchen()) == ["Mug is CLEANED"]


def test_holds_at_start_reads_states_and_nested_places() -> None:
    scene = living_room()
    assert holds_at_start(GoalEntry("Laptop", (), GoalState.OPENED), scene)
    assert not holds_at_start(GoalEntry("Laptop", (), GoalState.CLOSED), scene)
    assert holds_at_start(GoalEntry("CoffeeTable", ("KeyChain",)), scene)
    assert not holds_at_start(GoalEntry("Drawer", ("KeyChain",)), scene)


def test_lock_away_in_a_place_puts_it_there_and_closes_it() -> None:
    assert goals("Lock my phone away in the safe.", living_room()) == ["Safe is CLOSED contains CellPhone"]


def test_a_part_stands_for_its_whole() -> None:
    assert goals("Shut the lid on the laptop.", living_room()) == ["Laptop is CLOSED"]


def test_a_verbless_request_before_a_verb_is_its_own_request() -> None:
    assert goals("The keys into a drawer please, and close it after.", living_room()) == [
        "Drawer is CLOSED contains KeyChain"]


def test_a_phrasal_verb_keeps_its_meaning_before_a_place_that_picks_out_the_object() -> None:
    assert goals("Throw out the bottle on the counter.", kitchen()) == ["GarbageCan contains Bottle"]


def test_a_thing_wanted_somewhere_is_put_there() -> None:
    assert goals("They'll want the remote handy on the coffee table.", living_room()) == [
        "CoffeeTable contains RemoteControl"]


def test_kill_the_lights_switches_them_off() -> None:
    assert goals("kill the lights pls", living_room()) == ["LightSwitch is OFF"]


def test_the_speakers_own_state_is_no_request() -> None:
    reading = interpret("I'm chilled to the bone.", kitchen(), similarity=StringSimilarity())
    assert not any(g.state == GoalState.COLD for g in reading.goals)


def test_crack_into_puts_the_cracked_egg_there() -> None:
    assert goals("Crack the egg into the pan.", kitchen()) == ["Pan contains EggCracked"]


def test_when_it_is_done_is_the_end_of_the_step_before_not_objects() -> None:
    reading = interpret("Wash the mug. When it's done, put it in the cabinet.", kitchen(),
                        similarity=StringSimilarity())
    assert [str(g) for g in reading.goals] == ["Mug is CLEANED", "Cabinet contains Mug"]
    assert reading.clauses[1].after == (0,)


def test_a_list_before_but_belongs_to_the_request_before_it() -> None:
    text = "Put the mug, the cup and the bottle in the cabinet, but leave the soap on the counter."
    assert goals(text, kitchen())[0] == "Cabinet contains Mug, Cup, Bottle"


def test_an_unknown_verb_is_no_object() -> None:
    # "read" is one letter from "bread": as a verb it must not become the bread
    reading = interpret("I'll sit and read at the counter for a bit.", kitchen(), similarity=StringSimilarity())
    assert not any("Bread" in (g.name, *g.contains) for g in reading.goals)



def test_a_category_from_a_place_means_the_ones_there() -> None:
    scene = Scene("test-sink", "kitchen", (
        SceneObject("CounterTop|1", "CounterTop", flags=R),
        SceneObject("Sink|1", "Sink", flags=R),
        SceneObject("SinkBasin|1", "SinkBasin", flags=R),
        SceneObject("Fork|1", "Fork", flags=P, parent="SinkBasin|1"),
        SceneObject("Spoon|1", "Spoon", flags=P, parent="SinkBasin|1"),
        SceneObject("ButterKnife|1", "ButterKnife", flags=P, parent="CounterTop|1"),
        SceneObject("Drawer|1", "Drawer", flags=R, openable=True),
    ))
    assert goals("Put the cutlery from the sink in the drawer.", scene) == ["Drawer contains Fork, Spoon"]


@pytest.mark.parametrize("text", ["Can you make the room dark, please?", "I go to sleep now, good night!"])
def test_a_vague_verb_over_no_thing_is_read_as_a_wish(text: str) -> None:
    assert goals(text, living_room()) == ["LightSwitch is OFF"]


def test_a_request_for_a_thing_the_scene_lacks_stays_a_failed_request() -> None:
    reading = interpret("Put the apple in the dishwasher", kitchen(), similarity=StringSimilarity())
    assert not reading.goals and "dishwasher" in reading.ungrounded


def test_size_words_tell_the_lights_apart() -> None:
    scene = Scene("test-lamps", "living_room", (
        SceneObject("LightSwitch|1", "LightSwitch", is_toggled=True),
        SceneObject("DeskLamp|1", "DeskLamp"),
        SceneObject("FloorLamp|1", "FloorLamp"),
    ))
    assert goals("Turn off the big light and switch on the little lamp.", scene) == [
        "LightSwitch is OFF", "DeskLamp is ON"]
    assert goals("Switch on the standard lamp", scene) == ["FloorLamp is ON"]


def test_the_beyond_the_simulator_file_is_checked() -> None:
    from scaleplan.reasoner.beyond import load_beyond
    from scaleplan.reasoner.lexicon import VocabularyError

    with pytest.raises(VocabularyError, match="entries"):
        load_beyond("entries: []")
    with pytest.raises(VocabularyError, match="why"):
        load_beyond("entries:\n  - phrases: [wake me]\n")
    assert load_beyond("entries:\n  - {phrases: [wake me], why: no clock}\n")[0].why == "no clock"


def test_a_gapped_place_after_a_thing_that_goes_somewhere() -> None:
    assert goals("The mug goes in the sink and the egg in the fridge.", kitchen()) == [
        "SinkBasin contains Mug", "Fridge contains Egg"]


@pytest.mark.parametrize("text", ["Put the egg in the fridge and shut the door.",
                                  "Put the egg in the fridge with the door closed."])
def test_the_door_shut_after_a_placement_is_the_receptacles(text: str) -> None:
    assert goals(text, kitchen()) == ["Fridge is CLOSED contains Egg"]


def test_shutting_a_thing_on_a_surface_leaves_it_there() -> None:
    assert goals("First shut the laptop on the sofa, then close the box.", living_room()) == [
        "Laptop is CLOSED", "Box is CLOSED"]


def test_a_swill_is_a_rinse() -> None:
    assert goals("Give the mug a quick swill.", kitchen()) == ["Mug is CLEANED"]


def test_a_thing_is_never_asked_to_end_both_hot_and_cold() -> None:
    from scaleplan.world.library import load_scene

    read = goals("Make the mug cold in the fridge, then warm it up in the microwave.", load_scene("kitchen"))
    assert "Mug is HOT" in read and "Mug is COLD" not in read


@pytest.mark.parametrize("text", ["Get the coffee machine going.",
                                  "The mug is in the coffee machine, get the thing going!"])
def test_a_device_got_going_is_switched_on(text: str) -> None:
    from scaleplan.world.library import load_scene

    assert "CoffeeMachine is ON" in goals(text, load_scene("kitchen"))


def test_text_speak_and_chilly() -> None:
    assert goals("keep the egg nice n chilly in the fridge tmrw", kitchen()) == ["Fridge contains Egg", "Egg is COLD"]


def test_a_thing_said_to_be_away_from_where_the_speaker_sits_is_brought_there() -> None:
    scene = Scene("test-seats", "living_room", (
        SceneObject("Sofa|1", "Sofa", flags=R),
        SceneObject("ArmChair|1", "ArmChair", flags=R),
        SceneObject("RemoteControl|1", "RemoteControl", flags=P, parent="ArmChair|1"),
    ))
    assert goals("I'm already on the couch and the remote is way over on the armchair.", scene) == [
        "Sofa contains RemoteControl"]
    assert goals("The remote is on the armchair.", scene) == []  # where it is, and nobody said where they are


def test_a_thing_said_not_to_belong_where_it_is_goes_where_it_usually_goes() -> None:
    scene = Scene("test-knife", "kitchen", (
        SceneObject("CounterTop|1", "CounterTop", flags=R),
        SceneObject("Drawer|1", "Drawer", flags=R, openable=True),
        SceneObject("Knife|1", "Knife", flags=P, parent="CounterTop|1"),
        SceneObject("LightSwitch|1", "LightSwitch", is_toggled=True),
    ))
    assert goals("The knife shouldn't be on the counter.", scene) == ["Drawer contains Knife"]
    assert goals("That knife on the counter cannot be where it is.", scene) == ["Drawer contains Knife"]
    assert goals("The knife shouldn't be in the drawer.", scene) == []  # it is not there: nothing to change


def test_the_subjects_of_a_second_placing_verb_are_its_own() -> None:
    assert goals("The keys go in the drawer, and the remote and the card go on the coffee table.", living_room()) \
        == ["Drawer contains KeyChain", "CoffeeTable contains RemoteControl, CreditCard"]


def test_things_after_the_place_go_there_too() -> None:
    assert goals("Put the bread in the fridge, and the egg as well.", kitchen()) == ["Fridge contains Bread, Egg"]
    assert goals("Put the egg in the pan and the pan in the fridge.", kitchen()) == [
        "Pan contains Egg", "Fridge contains Pan"]


def test_into_says_where_a_thing_goes_never_where_it_is() -> None:
    assert goals("When you've put the keys from the coffee table into the drawer, turn off the light.",
                 living_room()) == ["Drawer contains KeyChain", "LightSwitch is OFF"]


def test_beside_it_is_where_the_thing_just_named_goes() -> None:
    assert goals("Move the laptop onto the coffee table and put the remote beside it.", living_room()) == [
        "CoffeeTable contains Laptop", "CoffeeTable contains RemoteControl"]


def test_a_polite_negative_question_is_a_request() -> None:
    assert goals("You wouldn't pass me the remote, would you?", living_room()) == ["RemoteControl is PICKED"]
    assert goals("Don't touch the remote.", living_room()) == []


def test_hang_it_on_the_holder_is_the_holder_made_for_it() -> None:
    scene = Scene("test-loo", "bathroom", (
        SceneObject("GarbageCan|1", "GarbageCan", flags=R),
        SceneObject("ToiletPaperHanger|1", "ToiletPaperHanger", flags=R),
        SceneObject("ToiletPaper|1", "ToiletPaper", flags=P, parent="GarbageCan|1"),
    ))
    assert goals("Take the toilet roll out of the bin and hang it on the holder.", scene) == [
        "ToiletPaperHanger contains ToiletPaper"]


def test_a_state_said_alongside_with_is_asked_for_too() -> None:
    scene = Scene("test-reading", "living_room", (
        SceneObject("Sofa|1", "Sofa", flags=R),
        SceneObject("FloorLamp|1", "FloorLamp"),
        SceneObject("Book|1", "Book", flags=P, openable=True),
    ))
    assert goals("Put the book on the sofa, with the big lamp on.", scene) == ["Sofa contains Book", "FloorLamp is ON"]


def test_wanted_running_is_on_and_rinsing_under_the_tap_is_washing() -> None:
    assert goals("I want the tap running.", kitchen()) == ["Faucet is ON"]
    assert goals("Rinse the mug under the tap.", kitchen()) == ["Mug is CLEANED"]


def test_no_water_running_is_the_tap_off() -> None:
    scene = Scene("test-tap", "kitchen", (SceneObject("Faucet|1", "Faucet", is_toggled=True),
                                          SceneObject("LightSwitch|1", "LightSwitch", is_toggled=True)))
    assert goals("Before bed: no water running, please.", scene) == ["Faucet is OFF"]
