# Categories of objects ("fruit", "utensils", "electronics", ...): ordinary English usage over AI2-THOR's
# types, not taken from any benchmark's sentences. Culinary usage: a tomato is a vegetable, not a fruit.
# reasoner/categories.py loads and checks this file once and intersects a category with the scene.
#
# category (singular):
#   names:   English phrases for it; the singular is enough (the noun index reduces plurals before
#            lookup). A phrase names one category
#   members: AI2-THOR types that belong (exact spelling); their pieces (AppleSliced) belong too
#   rule:    true/false facts of world/knowledge.py's ObjectType (the capability flags of
#            world/object_types.txt: pickupable, receptacle, breakable, heat_source, ...; and is_food):
#            a type belongs when it has every one of `all` and, if `any` is given, at least one of `any`
#   with_pieces: false to leave the members' pieces out (default true)
# A category has members, a rule, or both. YAML 1.1 reads a bare on/off/yes/no as a boolean: quote such words.

fruit:
  names: [fruit]
  members: [Apple]
vegetable:
  names: [vegetable, veggie, veg]
  members: [Lettuce, Potato, Tomato]
produce:
  names: [produce]
  members: [Apple, Lettuce, Potato, Tomato]
food:
  names: [food, grocery, ingredient, edible]
  rule: {all: [pickupable], any: [sliceable, cookable, is_food]}
cutlery:
  names: [cutlery, silverware, flatware, eating utensil]
  members: [Fork, Spoon, Knife, ButterKnife]
utensil:
  names: [utensil, kitchen utensil]
  members: [Fork, Spoon, Knife, ButterKnife, Spatula, Ladle]
dish:
  names: [dish, dishware, crockery, tableware, dinnerware]
  members: [Plate, Bowl, Cup, Mug]
dirty dish:
  names: [dirty dish]
  rule: {all: [dirtyable, pickupable]}
cookware:
  names: [cookware]
  members: [Pot, Pan, Kettle]
drinkware:
  names: [drinkware]
  members: [Cup, Mug]
electronic:
  names: [electronic, electronics, gadget, electronic device]
  members: [CellPhone, Laptop, Desktop, Television, RemoteControl, AlarmClock]
appliance:
  names: [appliance]
  members: [Fridge, Microwave, Toaster, CoffeeMachine, StoveBurner, Television, VacuumCleaner]
kitchen appliance:
  names: [kitchen appliance]
  members: [Fridge, Microwave, Toaster, CoffeeMachine, StoveBurner]
heating appliance:
  names: [heating appliance, heat source, heater]
  rule: {all: [heat_source]}
school supply:
  names: [school supply, school supplies, stationery, office supply, office supplies]
  members: [Pen, Pencil, Book]
writing instrument:
  names: [writing instrument, writing utensil, writing thing, something to write with, pen or pencil]
  members: [Pen, Pencil]
reading material:
  names: [reading material]
  members: [Book, Newspaper]
sports equipment:
  names: [sports equipment, sport equipment]
  members: [BaseballBat, BasketBall, TennisRacket, Dumbbell]
toy:
  names: [toy]
  members: [TeddyBear, BasketBall]
toiletry:
  names: [toiletry, toiletries]
  members: [SoapBar, SoapBottle, ToiletPaper, Towel, HandTowel, TissueBox]
cleaning supply:
  names: [cleaning supply, cleaning supplies, cleaning product]
  members: [DishSponge, SprayBottle, ScrubBrush, Cloth, Plunger, SoapBottle]
condiment:
  names: [condiment]
  members: [SaltShaker, PepperShaker]
recyclable:
  names: [recyclable, recycling]
  members: [Bottle, WineBottle, Newspaper, AluminumFoil]
trash:
  names: [litter, junk, waste]
  members: [AluminumFoil, Newspaper, PaperTowelRoll, Bottle, WineBottle]
decoration:
  names: [decoration, decor]
  members: [Statue, Vase, Painting, Poster, RoomDecor, TableTopDecor, Candle, HousePlant]
furniture:
  names: [furniture]
  members: [Sofa, ArmChair, Chair, Bed, Desk, DiningTable, CoffeeTable, SideTable, Dresser, Shelf, ShelvingUnit,
            TVStand, Ottoman, Stool, Footstool]
container:
  names: [container]
  rule: {all: [pickupable, receptacle]}
fragile:
  names: [fragile, breakable]
  rule: {all: [pickupable, breakable]}
light source:
  names: [light source]
  members: [DeskLamp, FloorLamp, LightSwitch, Candle]
valuable:
  names: [valuable, valuables]
  members: [CreditCard, Watch, KeyChain, CellPhone]
drink:
  names: [drink, beverage]
  members: [Bottle, WineBottle]
bottle:
  names: [bottle]
  members: [Bottle, WineBottle, SoapBottle, SprayBottle]
device:
  names: [device]
  rule: {all: [toggleable, breakable]}
seasoning:
  names: [spice, seasoning]
  members: [SaltShaker, PepperShaker]
