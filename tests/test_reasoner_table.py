"""The offline reasoner over a table of household instructions written for this project.

Each row: built-in scene, instruction, expected goal entries, expected terminal actions.
Goal shorthand: ``Y<X,Z`` = Y contains X and Z; ``X=STATE``; ``Y<X=ON`` both; ``#k`` = num_contains k.
Rows use string similarity only, so results do not depend on the optional embedding extra.
"""

from __future__ import annotations

from functools import cache

import pytest

from scaleplan.reasoner import Interpretation, Ordering, interpret
from scaleplan.reasoner.similarity import StringSimilarity
from scaleplan.task import GoalEntry, GoalState, TerminalAction
from scaleplan.world.library import load_scene
from scaleplan.world.scene import Scene


@cache
def scene(name: str) -> Scene:
    return load_scene(name)


def goal(text: str) -> GoalEntry:
    num = None
    if "#" in text:
        text, _, k = text.partition("#")
        num = int(k)
    state = None
    if "=" in text:
        text, _, value = text.partition("=")
        state = GoalState(value)
    name, _, contains = text.partition("<")
    return GoalEntry(name, tuple(c for c in contains.split(",") if c), state, num)


def read(scene_name: str, instruction: str) -> Interpretation:
    return interpret(instruction, scene(scene_name), similarity=StringSimilarity())


K, L, B, W = "kitchen", "living_room", "bedroom", "bathroom"

# (scene, instruction, goals, terminal actions)
TABLE: list[tuple[str, str, list[str], list[str]]] = [
    # placement, synonyms, compounds, plurals
    (K, "Put the apple in the fridge", ["Fridge<Apple"], ["PutObject(Apple, Fridge)"]),
    (K, "place the tomato inside the refrigerator", ["Fridge<Tomato"], ["PutObject(Tomato, Fridge)"]),
    (K, "Please put the knife, the fork and the spoon in the drawer.", ["Drawer<Knife,Fork,Spoon"],
     ["PutObject(Knife, Drawer)", "PutObject(Fork, Drawer)", "PutObject(Spoon, Drawer)"]),
    (K, "Put the sponge in the sink", ["SinkBasin<DishSponge"], ["PutObject(DishSponge, SinkBasin)"]),
    (K, "Put the dishsponge on the countertop", ["CounterTop<DishSponge"], ["PutObject(DishSponge, CounterTop)"]),
    (K, "put the dish sponge on the counter top", ["CounterTop<DishSponge"], ["PutObject(DishSponge, CounterTop)"]),
    (K, "Store the breadloaf in the cabinet", ["Cabinet<Bread"], ["PutObject(Bread, Cabinet)"]),
    (K, "move the bread loaf into the cupboard", ["Cabinet<Bread"], ["PutObject(Bread, Cabinet)"]),
    (K, "Put the apple on the kitchen counter", ["CounterTop<Apple"], ["PutObject(Apple, CounterTop)"]),
    (K, "Put the pot on the stove", ["StoveBurner<Pot"], ["PutObject(Pot, StoveBurner)"]),
    (K, "PUT THE APPLE IN THE FRIDGE", ["Fridge<Apple"], ["PutObject(Apple, Fridge)"]),
    (K, "Put both the apple and the tomato into the bowl", ["Bowl<Apple,Tomato"],
     ["PutObject(Apple, Bowl)", "PutObject(Tomato, Bowl)"]),
    (K, "Put the bread in the toaster", ["Toaster<BreadSliced"], ["PutObject(BreadSliced, Toaster)"]),
    (L, "Put the phone, the keys and the credit card in the box", ["Box<CellPhone,KeyChain,CreditCard"],
     ["PutObject(CellPhone, Box)", "PutObject(KeyChain, Box)", "PutObject(CreditCard, Box)"]),
    (L, "Switch on the television, then put the remote on the couch", ["Television=ON", "Sofa<RemoteControl"],
     ["SwitchOn(Television)", "PutObject(RemoteControl, Sofa)"]),
    (L, "Put the pillow on the armchair", ["ArmChair<Pillow"], ["PutObject(Pillow, ArmChair)"]),
    (L, "Put the statue on the shelf and the watch in the box", ["Shelf<Statue", "Box<Watch"],
     ["PutObject(Statue, Shelf)", "PutObject(Watch, Box)"]),
    (B, "Put the teddy bear on the bed", ["Bed<TeddyBear"], ["PutObject(TeddyBear, Bed)"]),
    (B, "Put the mug on the nightstand", ["SideTable<Mug"], ["PutObject(Mug, SideTable)"]),
    (B, "keep the alarm clock on the desk", ["Desk<AlarmClock"], ["PutObject(AlarmClock, Desk)"]),
    (B, "Put the baseball bat and the basketball in the laundry basket", ["LaundryHamper<BaseballBat,BasketBall"],
     ["PutObject(BaseballBat, LaundryHamper)", "PutObject(BasketBall, LaundryHamper)"]),
    (W, "Put the toilet paper on the toilet paper holder", ["ToiletPaperHanger<ToiletPaper"],
     ["PutObject(ToiletPaper, ToiletPaperHanger)"]),
    (W, "Hang the towel on the towel rack", ["TowelHolder<Towel"], ["PutObject(Towel, TowelHolder)"]),
    (W, "Put the soap in the bathtub", ["BathtubBasin<SoapBar"], ["PutObject(SoapBar, BathtubBasin)"]),
    (W, "Put the spray bottle and the scrub brush in the cabinet", ["Cabinet<SprayBottle,ScrubBrush"],
     ["PutObject(SprayBottle, Cabinet)", "PutObject(ScrubBrush, Cabinet)"]),
    # chill, heat, toast, cook
    (K, "Refrigerate the tomato.", ["Fridge<Tomato"], ["PutObject(Tomato, Fridge)"]),
    (K, "chill the lettuce", ["Fridge<Lettuce"], ["PutObject(Lettuce, Fridge)"]),
    (K, "Make the apple cold", ["Fridge<Apple", "Apple=COLD"], ["PutObject(Apple, Fridge)"]),
    (K, "Put the egg in the fridge so it gets cold", ["Fridge<Egg", "Egg=COLD"], ["PutObject(Egg, Fridge)"]),
    (K, "heat the potato", ["Microwave<Potato", "Potato=HOT"], ["PutObject(Potato, Microwave)",
                                                                 "SwitchOn(Microwave)"]),
    (K, "Microwave the mug of coffee", ["Microwave<Mug", "Mug=HOT"], ["PutObject(Mug, Microwave)",
                                                                       "SwitchOn(Microwave)"]),
    (K, "Heat the pan on the stove", ["Pan=HOT"], ["PutObject(Pan, StoveBurner)", "SwitchOn(StoveKnob)"]),
    (K, "toast the bread", ["Toaster<BreadSliced", "BreadSliced=COOKED"],
     ["PutObject(BreadSliced, Toaster)", "SwitchOn(Toaster)"]),
    (K, "Fry the potato", ["Potato=COOKED"],
     ["PutObject(Potato, Pan)", "PutObject(Pan, StoveBurner)", "SwitchOn(StoveKnob)"]),
    (K, "cook an egg", ["EggCracked=COOKED"], ["PutObject(EggCracked, Microwave)", "SwitchOn(Microwave)"]),
    (K, "Boil an egg", ["Pot=FILLED", "EggCracked=COOKED"],
     ["PutObject(Pot, SinkBasin)", "SwitchOn(Faucet)", "PutObject(EggCracked, Pot)", "PutObject(Pot, StoveBurner)",
      "SwitchOn(StoveKnob)"]),
    (K, "Boil some water in the pot", ["Pot=FILLED", "Pot=HOT"],
     ["PutObject(Pot, SinkBasin)", "SwitchOn(Faucet)", "PutObject(Pot, StoveBurner)", "SwitchOn(StoveKnob)"]),
    (K, "Slice the potato and cook it", ["Potato=SLICED", "PotatoSliced=COOKED"],
     ["SliceObject(Potato)", "PutObject(PotatoSliced, Microwave)", "SwitchOn(Microwave)"]),
    (K, "make coffee", ["CoffeeMachine<Mug=ON"], ["PutObject(Mug, CoffeeMachine)", "SwitchOn(CoffeeMachine)"]),
    # slicing and pieces
    (K, "slice the tomato", ["Tomato=SLICED"], ["SliceObject(Tomato)"]),
    (K, "Chop the lettuce and put the pieces in the bowl", ["Lettuce=SLICED", "Bowl<LettuceSliced"],
     ["SliceObject(Lettuce)", "PutObject(LettuceSliced, Bowl)"]),
    (K, "Cut the tomato into slices and place them on the plate", ["Tomato=SLICED", "Plate<TomatoSliced"],
     ["SliceObject(Tomato)", "PutObject(TomatoSliced, Plate)"]),
    (K, "Put a tomato slice on the plate", ["Plate<TomatoSliced"], ["PutObject(TomatoSliced, Plate)"]),
    (K, "put some sliced bread on the plate", ["Plate<BreadSliced"], ["PutObject(BreadSliced, Plate)"]),
    (K, "dice the potatoes", ["Potato=SLICED"], ["SliceObject(Potato)"]),
    # washing
    (K, "Rinse the bowl and the mug", ["Bowl=CLEANED", "Mug=CLEANED"], ["CleanObject(Bowl)", "CleanObject(Mug)"]),
    (K, "wash the plate and put it in the cabinet", ["Plate=CLEANED", "Cabinet<Plate"],
     ["CleanObject(Plate)", "PutObject(Plate, Cabinet)"]),
    (K, "Wash the dishes", ["Bowl=CLEANED", "Mug=CLEANED", "Plate=CLEANED"],
     ["CleanObject(Bowl)", "CleanObject(Mug)", "CleanObject(Plate)"]),
    (W, "Clean the mirror", ["Mirror=CLEANED"], ["CleanObject(Mirror)"]),
    # trash
    (K, "throw away the apple", ["GarbageCan<Apple"], ["PutObject(Apple, GarbageCan)"]),
    (K, "Toss the apple in the trash", ["GarbageCan<Apple"], ["PutObject(Apple, GarbageCan)"]),
    (K, "Get rid of the bottle", ["GarbageCan<Bottle"], ["PutObject(Bottle, GarbageCan)"]),
    (K, "Throw the bottle away", ["GarbageCan<Bottle"], ["PutObject(Bottle, GarbageCan)"]),
    (K, "discard the egg", ["GarbageCan<Egg"], ["PutObject(Egg, GarbageCan)"]),
    (L, "Throw the newspaper in the trash can", ["GarbageCan<Newspaper"], ["PutObject(Newspaper, GarbageCan)"]),
    (W, "dispose of the plunger", ["GarbageCan<Plunger"], ["PutObject(Plunger, GarbageCan)"]),
    # switches, lights, devices
    (K, "turn off the light", ["LightSwitch=OFF"], ["SwitchOff(LightSwitch)"]),
    (K, "turn the lights off", ["LightSwitch=OFF"], ["SwitchOff(LightSwitch)"]),
    (K, "I want the lights off", ["LightSwitch=OFF"], ["SwitchOff(LightSwitch)"]),
    (K, "Turn on the faucet", ["Faucet=ON"], ["SwitchOn(Faucet)"]),
    (K, "turn on the stove", ["StoveKnob=ON"], ["SwitchOn(StoveKnob)"]),
    (K, "Put the mug in the coffee machine and turn it on", ["CoffeeMachine<Mug", "CoffeeMachine=ON"],
     ["PutObject(Mug, CoffeeMachine)", "SwitchOn(CoffeeMachine)"]),
    (L, "Turn off the TV and the floor lamp", ["Television=OFF", "FloorLamp=OFF"],
     ["SwitchOff(Television)", "SwitchOff(FloorLamp)"]),
    (L, "Power off the laptop and close it", ["Laptop=OFF", "Laptop=CLOSED"],
     ["SwitchOff(Laptop)", "CloseObject(Laptop)"]),
    (W, "Turn on the tap", ["Faucet=ON"], ["SwitchOn(Faucet)"]),
    (B, "switch the desk lamp on", ["DeskLamp=ON"], ["SwitchOn(DeskLamp)"]),
    # open, close, break, fill, empty, pick up
    (K, "Open the microwave and put the potato inside", ["Microwave<Potato=OPENED"],
     ["OpenObject(Microwave)", "PutObject(Potato, Microwave)"]),
    (K, "Close the fridge door", ["Fridge=CLOSED"], ["CloseObject(Fridge)"]),
    (K, "shut the drawer", ["Drawer=CLOSED"], ["CloseObject(Drawer)"]),
    (K, "Leave the microwave open", ["Microwave=OPENED"], ["OpenObject(Microwave)"]),
    (K, "The fridge should be closed", ["Fridge=CLOSED"], ["CloseObject(Fridge)"]),
    (B, "Open the blinds", ["Blinds=OPENED"], ["OpenObject(Blinds)"]),
    (K, "Smash the egg", ["Egg=BROKEN"], ["BreakObject(Egg)"]),
    (L, "shatter the vase", ["Vase=BROKEN"], ["BreakObject(Vase)"]),
    (K, "Fill the pot with water then put it on the stove", ["Pot=FILLED", "StoveBurner<Pot"],
     ["PutObject(Pot, SinkBasin)", "SwitchOn(Faucet)", "PutObject(Pot, StoveBurner)"]),
    (K, "fill the mug", ["Mug=FILLED"], ["PutObject(Mug, SinkBasin)", "SwitchOn(Faucet)"]),
    (K, "Empty the sink", ["SinkBasin=EMPTY"], []),
    (K, "Pick up the salt shaker", ["SaltShaker=PICKED"], ["PickupObject(SaltShaker)"]),
    (K, "grab the knife", ["Knife=PICKED"], ["PickupObject(Knife)"]),
    (K, "Pick up the apple and the tomato and put them in the fridge", ["Fridge<Apple,Tomato"],
     ["PutObject(Apple, Fridge)", "PutObject(Tomato, Fridge)"]),
    (K, "Take the apple out of the fridge and put it on the counter", ["CounterTop<Apple"],
     ["PutObject(Apple, CounterTop)"]),
    (K, "Open the cabinet, take out the bowl, and put it on the counter", ["Cabinet=OPENED", "CounterTop<Bowl"],
     ["OpenObject(Cabinet)", "PutObject(Bowl, CounterTop)"]),
    (K, "Grab the pepper and place it next to the salt", ["CounterTop<PepperShaker"],
     ["PutObject(PepperShaker, CounterTop)"]),
    # categories and quantifiers
    (K, "Put all the cutlery in the drawer", ["Drawer<Fork,Knife,Spoon"],
     ["PutObject(Fork, Drawer)", "PutObject(Knife, Drawer)", "PutObject(Spoon, Drawer)"]),
    (K, "put all the vegetables in the fridge", ["Fridge<Lettuce,Potato,Tomato"],
     ["PutObject(Lettuce, Fridge)", "PutObject(Potato, Fridge)", "PutObject(Tomato, Fridge)"]),
    (K, "put any two vegetables in the fridge", ["Fridge<Lettuce,Potato,Tomato#2"],
     ["PutObject(Lettuce, Fridge)", "PutObject(Potato, Fridge)"]),
    (K, "put a fruit in the bowl", ["Bowl<Apple"], ["PutObject(Apple, Bowl)"]),
    (K, "put a vegetable in the microwave", ["Microwave<Lettuce,Potato,Tomato#1"],
     ["PutObject(Lettuce, Microwave)"]),
    (L, "Put the valuables in the drawer", ["Drawer<CellPhone,CreditCard,KeyChain,Watch"],
     ["PutObject(CellPhone, Drawer)", "PutObject(CreditCard, Drawer)", "PutObject(KeyChain, Drawer)",
      "PutObject(Watch, Drawer)"]),
    (B, "Put the school supplies on the desk", ["Desk<Book,Pen,Pencil"],
     ["PutObject(Book, Desk)", "PutObject(Pen, Desk)", "PutObject(Pencil, Desk)"]),
    (B, "put the writing utensils in a drawer", ["Drawer<Pen,Pencil"],
     ["PutObject(Pen, Drawer)", "PutObject(Pencil, Drawer)"]),
    (B, "Put the sports equipment on the floor", ["Floor<BaseballBat,BasketBall"],
     ["PutObject(BaseballBat, Floor)", "PutObject(BasketBall, Floor)"]),
    (W, "put two toilet paper rolls on the counter", ["CounterTop<ToiletPaper,ToiletPaper"],
     ["PutObject(ToiletPaper, CounterTop)", "PutObject(ToiletPaper, CounterTop)"]),
    (W, "Put every toilet paper in the cabinet", ["Cabinet<ToiletPaper,ToiletPaper"],
     ["PutObject(ToiletPaper, Cabinet)", "PutObject(ToiletPaper, Cabinet)"]),
    (K, "turn off both stove burners", ["StoveKnob=OFF"], ["SwitchOff(StoveKnob)"]),
    # order words, pronouns, ellipsis
    (K, "First slice the apple. After that, put it in the fridge. Finally, switch off the lights.",
     ["Apple=SLICED", "Fridge<AppleSliced", "LightSwitch=OFF"],
     ["SliceObject(Apple)", "PutObject(AppleSliced, Fridge)", "SwitchOff(LightSwitch)"]),
    # opened, then closed: only the last state asked of the fridge is a goal
    (K, "first open the fridge, then put the egg in it and close it", ["Fridge<Egg=CLOSED"],
     ["OpenObject(Fridge)", "PutObject(Egg, Fridge)", "CloseObject(Fridge)"]),
    (K, "Put the apple in the fridge. Do the same with the tomato", ["Fridge<Apple", "Fridge<Tomato"],
     ["PutObject(Apple, Fridge)", "PutObject(Tomato, Fridge)"]),
    (K, "Microwave the potato and then throw it in the garbage", ["Potato=HOT", "GarbageCan<Potato"],
     ["PutObject(Potato, Microwave)", "SwitchOn(Microwave)", "PutObject(Potato, GarbageCan)"]),
    (K, "wash all dishes, then put them in the cabinet",
     ["Bowl=CLEANED", "Mug=CLEANED", "Plate=CLEANED", "Cabinet<Bowl,Mug,Plate"],
     ["CleanObject(Bowl)", "CleanObject(Mug)", "CleanObject(Plate)", "PutObject(Bowl, Cabinet)",
      "PutObject(Mug, Cabinet)", "PutObject(Plate, Cabinet)"]),
    (K, "Robot 1 should wash the plate while robot 2 slices the bread", ["Plate=CLEANED", "Bread=SLICED"],
     ["CleanObject(Plate)", "SliceObject(Bread)"]),
    (K, "put the plate on the counter after washing it", ["CounterTop<Plate", "Plate=CLEANED"],
     ["PutObject(Plate, CounterTop)", "CleanObject(Plate)"]),
    # misspellings (string similarity)
    (K, "put the tomatoe in the frige", ["Fridge<Tomato"], ["PutObject(Tomato, Fridge)"]),
    (B, "Put the labtop on the bed", ["Bed<Laptop"], ["PutObject(Laptop, Bed)"]),
    (B, "put the pensil in the drawer", ["Drawer<Pencil"], ["PutObject(Pencil, Drawer)"]),
    (K, "slice the tomato simultaneously with washing the bowl", ["Tomato=SLICED", "Bowl=CLEANED"],
     ["SliceObject(Tomato)", "CleanObject(Bowl)"]),
    (K, "put the apple in the fridge put the egg in the microwave", ["Fridge<Apple", "Microwave<Egg"],
     ["PutObject(Apple, Fridge)", "PutObject(Egg, Microwave)"]),
    (K, "Put all food items in the fridge except the bread", ["Fridge<Apple,Egg,Lettuce,Potato,Tomato"],
     ["PutObject(Apple, Fridge)", "PutObject(Egg, Fridge)", "PutObject(Lettuce, Fridge)",
      "PutObject(Potato, Fridge)", "PutObject(Tomato, Fridge)"]),
    (K, "Bring me an apple", ["Apple=PICKED"], ["PickupObject(Apple)"]),
    (L, "Put the remote control next to the laptop on the sofa", ["Sofa<RemoteControl"],
     ["PutObject(RemoteControl, Sofa)"]),
    (B, "put the cd and the pen in the drawer, then turn off the light, and finally put the mug on the desk",
     ["Drawer<CD,Pen", "LightSwitch=OFF", "Desk<Mug"],
     ["PutObject(CD, Drawer)", "PutObject(Pen, Drawer)", "SwitchOff(LightSwitch)", "PutObject(Mug, Desk)"]),
    (K, "put a plate of sliced lettuce into the microwave", ["Plate<LettuceSliced", "Microwave<Plate"],
     ["PutObject(LettuceSliced, Plate)", "PutObject(Plate, Microwave)"]),
    (K, "put a bowl of apples in the fridge", ["Bowl<Apple", "Fridge<Bowl"],
     ["PutObject(Apple, Bowl)", "PutObject(Bowl, Fridge)"]),
    (W, "put the plunger in the cabinet and turn off the light", ["Cabinet<Plunger", "LightSwitch=OFF"],
     ["PutObject(Plunger, Cabinet)", "SwitchOff(LightSwitch)"]),
    (K, "Don't open the fridge, but put the egg in the microwave", ["Microwave<Egg"],
     ["PutObject(Egg, Microwave)"]),
    (K, "Could you please chill a tomato and heat up the potato?", ["Fridge<Tomato", "Microwave<Potato",
                                                                     "Potato=HOT"],
     ["PutObject(Tomato, Fridge)", "PutObject(Potato, Microwave)", "SwitchOn(Microwave)"]),
    (K, "Place the bread slices in the toaster and switch it on", ["Toaster<BreadSliced", "Toaster=ON"],
     ["PutObject(BreadSliced, Toaster)", "SwitchOn(Toaster)"]),
    (K, "Get the egg out of the fridge and crack it", ["Egg=BROKEN"], ["BreakObject(Egg)"]),
    (K, "Wash the pan, then set it on the burner", ["Pan=CLEANED", "StoveBurner<Pan"],
     ["CleanObject(Pan)", "PutObject(Pan, StoveBurner)"]),
    (K, "Move every utensil to the drawer and close it", ["Drawer<Fork,Knife,Spoon=CLOSED"],
     ["PutObject(Fork, Drawer)", "PutObject(Knife, Drawer)", "PutObject(Spoon, Drawer)", "CloseObject(Drawer)"]),
    (K, "Cook the potato slices in the pan", ["PotatoSliced=COOKED"],
     ["PutObject(PotatoSliced, Pan)", "PutObject(Pan, StoveBurner)", "SwitchOn(StoveKnob)"]),
    (K, "Put the salt and pepper shakers in the cabinet", ["Cabinet<SaltShaker,PepperShaker"],
     ["PutObject(SaltShaker, Cabinet)", "PutObject(PepperShaker, Cabinet)"]),
    (K, "Rinse off the apple and place it on the plate", ["Apple=CLEANED", "Plate<Apple"],
     ["CleanObject(Apple)", "PutObject(Apple, Plate)"]),
    (K, "Turn off the coffee maker", ["CoffeeMachine=OFF"], ["SwitchOff(CoffeeMachine)"]),
    (K, "Clear the counter", ["CounterTop=EMPTY"],  # each thing on it goes where it belongs (data/homes.yaml)
     ["PutObject(Pot, StoveBurner)", "PutObject(Knife, Drawer)", "PutObject(Bread, Cabinet)",
      "PutObject(Lettuce, Fridge)",
      "PutObject(Tomato, Fridge)", "PutObject(Potato, Fridge)", "PutObject(Apple, Fridge)", "PutObject(Mug, Cabinet)",
      "PutObject(Bowl, Cabinet)", "PutObject(SaltShaker, Cabinet)", "PutObject(PepperShaker, Cabinet)"]),
    (L, "Lay the newspaper on the coffee table and turn on the TV", ["CoffeeTable<Newspaper", "Television=ON"],
     ["PutObject(Newspaper, CoffeeTable)", "SwitchOn(Television)"]),
    (L, "Open the laptop and turn it on", ["Laptop=OPENED", "Laptop=ON"], ["OpenObject(Laptop)", "SwitchOn(Laptop)"]),
    (B, "Put the pillow on the bed and the teddy on the chair", ["Bed<Pillow", "Chair<TeddyBear"],
     ["PutObject(Pillow, Bed)", "PutObject(TeddyBear, Chair)"]),
    (B, "Turn off all the lights", ["LightSwitch=OFF"], ["SwitchOff(LightSwitch)"]),
    (W, "Hang the hand towel on its holder", ["HandTowelHolder<HandTowel"],
     ["PutObject(HandTowel, HandTowelHolder)"]),
    (W, "Put the toilet paper rolls in the cabinet", ["Cabinet<ToiletPaper,ToiletPaper"],
     ["PutObject(ToiletPaper, Cabinet)", "PutObject(ToiletPaper, Cabinet)"]),
    (W, "Place the soap bottle on the countertop and throw the cloth away", ["CounterTop<SoapBottle",
                                                                             "GarbageCan<Cloth"],
     ["PutObject(SoapBottle, CounterTop)", "PutObject(Cloth, GarbageCan)"]),
    (W, "Clean the toilet with the scrub brush", ["Toilet=CLEANED"], ["CleanObject(Toilet)"]),
    (K, "Put the knife in the sink, wash it and put it back in the drawer", ["Knife=CLEANED", "Drawer<Knife"],
     ["CleanObject(Knife)", "PutObject(Knife, Drawer)"]),
    (K, "Heat the bread in the toaster", ["Toaster<BreadSliced", "BreadSliced=COOKED"],
     ["PutObject(BreadSliced, Toaster)", "SwitchOn(Toaster)"]),
    (K, "Put the tomato in the bowl and the bowl in the fridge", ["Bowl<Tomato", "Fridge<Bowl"],
     ["PutObject(Tomato, Bowl)", "PutObject(Bowl, Fridge)"]),
    (K, "Put the fork to the left of the plate", ["Cabinet<Fork"], ["PutObject(Fork, Cabinet)"]),
    (W, "Put the soap bar in the sink and hang the towel", ["SinkBasin<SoapBar", "TowelHolder<Towel"],
     ["PutObject(SoapBar, SinkBasin)", "PutObject(Towel, TowelHolder)"]),
    # goal-less skills
    (K, "Drop the mug", [], ["DropHandObject(Mug)"]),
    (K, "Push the drawer", [], ["PushObject(Drawer)"]),
    (B, "throw the basketball", [], ["ThrowObject(BasketBall)"]),
]


@pytest.mark.parametrize(("scene_name", "instruction", "goals", "actions"), TABLE,
                         ids=[f"{row[0]}:{row[1][:40]}" for row in TABLE])
def test_table(scene_name: str, instruction: str, goals: list[str], actions: list[str]) -> None:
    result = read(scene_name, instruction)
    assert result.goals == tuple(goal(g) for g in goals), result.notes
    assert result.terminal_actions == tuple(TerminalAction.parse(a) for a in actions), result.notes
    assert result.ungrounded == (), result.ungrounded


def test_table_is_big_and_varied() -> None:
    assert len(TABLE) >= 60
    assert {row[0] for row in TABLE} == {K, L, B, W}


@pytest.mark.parametrize(
    ("instruction", "order", "after"),
    [
        ("Put the apple in the fridge and switch off the light", Ordering.UNORDERED, [(), ()]),
        ("slice the bread, then toast a slice", Ordering.SEQUENTIAL, [(), (0,)]),
        ("First slice the apple. After that, put it in the fridge. Finally, switch off the lights.",
         Ordering.SEQUENTIAL, [(), (0,), (1,)]),
        ("Put the bread in the fridge and at the same time turn off the light", Ordering.PARALLEL, [(), ()]),
        ("Parallelly slice the tomato and the lettuce", Ordering.PARALLEL, [()]),
        ("microwave the cup while slicing the lettuce", Ordering.PARALLEL, [(), ()]),
        ("put the plate on the counter after washing it", Ordering.SEQUENTIAL, [(1,), ()]),
        ("wash the plate and put it in the cabinet", Ordering.UNORDERED, [(), (0,)]),
        ("First wash the mug, then put it in the coffee machine and turn it on", Ordering.SEQUENTIAL,
         [(), (0,), (1,)]),
        ("open the fridge and put the egg in it", Ordering.UNORDERED, [(), (0,)]),
        ("Put the apple in the fridge and the egg in the fridge", Ordering.UNORDERED, [(), ()]),
        ("Throw the tomato in the bin, and switch off the light afterwards", Ordering.SEQUENTIAL, [(), (0,)]),
        ("slice the tomato simultaneously with washing the bowl", Ordering.PARALLEL, [(), ()]),
        ("put the apple in the fridge put the egg in the microwave", Ordering.UNORDERED, [(), ()]),
    ],
)
def test_order(instruction: str, order: Ordering, after: list[tuple[int, ...]]) -> None:
    result = read(K, instruction)
    assert result.order == order
    assert [c.after for c in result.clauses] == after


@pytest.mark.parametrize(
    ("scene_name", "instruction", "goals", "ungrounded"),
    [
        (K, "Put the banana in the fridge", [], ["banana"]),
        (K, "Put the apple in the dishwasher", [], ["dishwasher"]),
        (K, "Put the apple in the fridge and polish the zorblax", ["Fridge<Apple"], ["zorblax"]),
        (K, "asdfgh", [], ["asdfgh"]),
        (W, "Turn on the shower", [], ["shower"]),
        (B, "Turn off the alarm clock", [], ["switch_off AlarmClock (AlarmClock is not toggleable)"]),
        (L, "Slice the remote", [], ["slice RemoteControl (RemoteControl is not sliceable)"]),
    ],
)
def test_ungrounded_words_are_named(scene_name: str, instruction: str, goals: list[str],
                                    ungrounded: list[str]) -> None:
    result = read(scene_name, instruction)
    assert result.goals == tuple(goal(g) for g in goals)
    for phrase in ungrounded:
        assert any(phrase in u for u in result.ungrounded), result.ungrounded


@pytest.mark.parametrize("text", ["", "   ", "!!!???", "the the the and and then", "123 456", "it them", "\x00\n\t"])
def test_junk_gives_an_empty_reading(text: str) -> None:
    result = read(K, text)
    assert not result.grounded
    assert result.goals == () and result.terminal_actions == ()
    assert result.notes


def test_very_long_instruction_is_read() -> None:
    text = " and then ".join(["put the apple in the fridge", "turn off the light"] * 300)
    result = read(K, text)
    assert result.goals == (goal("Fridge<Apple"), goal("LightSwitch=OFF"))
    assert result.order == Ordering.SEQUENTIAL


def test_plain_type_list_works_without_counts() -> None:
    types = ("Apple", "Fridge", "LightSwitch", "Tomato", "Lettuce", "Potato")
    result = interpret("put two apples and all the vegetables in the fridge", types, similarity=StringSimilarity())
    assert result.goals == (goal("Fridge<Apple,Apple,Lettuce,Potato,Tomato"),)


def test_repeated_types_are_counts() -> None:
    result = interpret("put all apples in the fridge", ["Apple", "Apple", "Apple", "Fridge"],
                       similarity=StringSimilarity())
    assert result.goals == (goal("Fridge<Apple,Apple,Apple"),)
    capped = interpret("put five apples in the fridge", ["Apple", "Apple", "Fridge"], similarity=StringSimilarity())
    assert capped.goals == (goal("Fridge<Apple,Apple"),)
    assert any("asked for 5" in n for n in capped.notes)


def test_lamp_falls_back_to_light_switch_without_lamps() -> None:
    assert read(K, "turn off the lamp").goals == (goal("LightSwitch=OFF"),)
    assert read(L, "turn off the lamp").goals == (goal("DeskLamp=OFF"),)
