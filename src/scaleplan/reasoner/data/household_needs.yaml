# Household common sense: what people in a home want, as AI2-THOR end states.
#
# Read and validated by scaleplan.reasoner.commonsense (docs/household-knowledge.md explains the format).
# Everything here is general knowledge of homes and of AI2-THOR's object types; no benchmark sentence was
# read to write it.
#
# roles:       a name for a group of object types, in order of preference ("first" picks the first one present).
#              `types` lists them; `flags` (all must hold, AI2-THOR's words) adds every type with those
#              capabilities; `except` removes types.
# places:      location tests over a scene object's direct receptacle: `in` (its parent's type is in the role)
#              or `not_in`. `narrow_by_text: true` narrows `in` to the receptacle types the text names
#              ("the desk is a mess" -> Desk), via `surface_words`.
# where things belong (`into: home`) is not here: data/homes.yaml holds it for the whole reasoner.
# surface_words: words that name a surface, for `narrow_by_text`.
# masks:       object names that contain cue words, blanked out before cues are matched.
# command_verbs, command_fillers: a clause opening with such a verb (after fillers) is an instruction.
# needs:       the entries (`context: true`: a setting such as guests, read only when no other entry gives goals).
#              Each has `description`, `cues` (`strong`: a phrase that says the need by itself;
#              `weak`: a word that hints at it and needs the sentence's meaning to agree), `examples` (phrasings
#              whose sentence embeddings the text is compared with) and `goals`, goal templates:
#   role:            what the goal is about (required)
#   state:           a GoalState (SLICED COOKED CLEANED ON OFF OPENED CLOSED BROKEN HOT COLD FILLED EMPTY PICKED)
#   holds:           a role: the object must contain the first type of that role it can take
#   into:            a role (or `home`): the objects go into the first receptacle type of that role that takes them;
#                    with `state`, the state is the receptacle's, where it can take it ("shut in the safe")
#                    (`home`: the first of the thing's usual homes in data/homes.yaml present that takes it)
#   pick:            all (default: every type of the role present) | first (the first present whose goal is reachable)
#   when:            alternatives, tried in order until one selects an instance: a state test (on off open closed
#                    dirty filled) or a place. With a plain type list states are unknown: a test passes when the
#                    goal would be free if it already held (on, off, open, closed, filled, a not_in place); dirty and
#                    `in` places fail (they cannot be known).
#   count:           for `into`: each (default, every selected instance) or a number
#   if_present / unless_present: roles; the template applies only if some / none of their types is present
#   named:           prefer | only: narrow the role to the types the text names ("the egg is going off": the egg);
#                    `only` gives nothing when it names none
#   into_named:      prefer | only: the same for the receptacles of `into` ("read in bed": the book to the bed)
#   unless_named:    roles: the template does not apply when the text names one of their types
#   why:             the reason, written into the reading's notes

roles:
  room_light: {types: [LightSwitch]}
  lamp: {types: [FloorLamp, DeskLamp]}
  any_light: {types: [LightSwitch, DeskLamp, FloorLamp]}
  reading_light: {types: [DeskLamp, FloorLamp, LightSwitch]}
  candle: {types: [Candle]}
  television: {types: [Television]}
  computer: {types: [Laptop, Desktop]}
  laptop: {types: [Laptop]}
  screen: {types: [Television, Laptop, Desktop]}
  film_screen: {types: [Television, Laptop]}
  window_cover: {types: [Blinds]}
  shower_screen: {types: [ShowerCurtain, ShowerDoor]}
  shower_head: {types: [ShowerHead]}
  faucet: {types: [Faucet]}
  water_source: {types: [Faucet, ShowerHead]}
  bathtub: {types: [BathtubBasin, Bathtub]}
  reading_material: {types: [Book, Newspaper]}
  hot_drink_vessel: {types: [Mug, Cup]}
  drinking_vessel: {types: [Cup, Mug]}
  coffee_maker: {types: [CoffeeMachine]}
  fridge: {types: [Fridge]}
  bottled_drink: {types: [WineBottle, Bottle]}
  wine: {types: [WineBottle]}
  sharp: {types: [Knife, ButterKnife]}
  knife_storage: {types: [Drawer, Cabinet]}
  stove: {types: [StoveKnob]}
  kitchen_appliance: {types: [StoveKnob, Microwave, Toaster, CoffeeMachine]}
  dishes: {types: [Plate, Bowl, Cup, Mug]}
  dishware: {types: [Plate, Bowl, Cup, Mug, Pan, Pot]}
  dish_storage: {types: [Cabinet, Shelf, ShelvingUnit]}
  cutlery: {types: [Fork, Spoon, ButterKnife, Knife, Spatula, Ladle]}
  cutlery_storage: {types: [Drawer, Cabinet]}
  perishable_food:
    types: [Apple, AppleSliced, Bread, BreadSliced, Egg, EggCracked, Lettuce, LettuceSliced, Potato, PotatoSliced,
            Tomato, TomatoSliced]
  food_storage: {types: [Fridge]}
  condiment: {types: [SaltShaker, PepperShaker]}
  pantry: {types: [Cabinet, Shelf, Drawer]}
  toast: {types: [BreadSliced]}
  breakfast_food: {types: [BreadSliced, EggCracked, Apple]}
  kettle: {types: [Kettle]}
  cooking_pot: {types: [Pot]}
  reheatable: {types: [Mug, Cup, Pot, Pan, Bowl, Plate, Potato, PotatoSliced, BreadSliced, EggCracked]}
  towel: {types: [Towel, HandTowel]}
  reading_place: {types: [Bed, Sofa, ArmChair, DiningTable, Desk, CoffeeTable, SideTable]}
  work_place: {types: [Sofa, Bed, ArmChair, DiningTable, Desk, CoffeeTable]}
  hot_food: {types: [Potato, EggCracked, PotatoSliced, BreadSliced]}
  serving_dish: {types: [Plate, Bowl]}
  snack_food: {types: [Apple]}
  salad_part: {types: [LettuceSliced, TomatoSliced]}
  salad_bowl: {types: [Bowl, Plate]}
  sandwich_part: {types: [BreadSliced, LettuceSliced, TomatoSliced]}
  plate: {types: [Plate]}
  bed: {types: [Bed]}
  mirror: {types: [Mirror]}
  laundry: {types: [Cloth]}
  hamper: {types: [LaundryHamper]}
  garbage_can: {types: [GarbageCan]}
  houseplant: {types: [HousePlant]}
  pet_bowl: {types: [Bowl]}
  tissues: {types: [TissueBox]}
  bedside: {types: [SideTable, Dresser, Desk]}
  valuables: {types: [Watch, CellPhone, CreditCard, KeyChain]}
  safe: {types: [Safe]}
  table_setting: {types: [Plate]}
  table: {types: [DiningTable, CoffeeTable]}
  counter: {types: [CounterTop]}
  romantic_setting: {types: [Plate]}
  toilet_paper: {types: [ToiletPaper]}
  writing_tool: {types: [Pen, Pencil]}
  wipe: {types: [PaperTowelRoll, Cloth, DishSponge]}
  exercise_gear: {types: [Dumbbell, BasketBall, TennisRacket, BaseballBat]}
  cushion: {types: [Pillow]}
  seat: {types: [ArmChair, Sofa, Bed, Chair, Stool]}
  portable: {flags: [pickupable]}
  # what a small child can hurt themselves with or break, when it is left within reach
  child_hazard: {types: [SprayBottle, SoapBottle, Dumbbell, BaseballBat, Pen, Pencil, Bowl, Plate,
                         Cup, Mug, Vase, Statue, Candle, WineBottle, Bottle, CellPhone, RemoteControl, KeyChain]}
  out_of_reach: {types: [Drawer, Cabinet, Shelf, ShelvingUnit]}
  candle_place: {types: [CounterTop, SideTable, DiningTable, CoffeeTable, Shelf, Dresser]}
  toilet_paper_holder: {types: [ToiletPaperHanger]}
  hand_towel: {types: [HandTowel]}
  hand_towel_holder: {types: [HandTowelHolder]}
  remote: {types: [RemoteControl]}
  computer_place: {types: [Desk, CoffeeTable, SideTable, Dresser, DiningTable, TVStand, Bed, Sofa, ArmChair]}
  stationery: {types: [Pen, Pencil]}
  stationery_place: {types: [Drawer]}
  # things that lie about and can be put away. Not: what lives on the floor in a home (boxes, boots, sports kit),
  # what belongs on a surface anyway (a remote, a phone, an alarm clock, decorations, tissues, soap)
  loose_item:
    flags: [pickupable]
    except: [Box, Boots, BasketBall, BaseballBat, Dumbbell, TennisRacket, Plunger, ScrubBrush, GarbageBag, Pillow,
             WateringCan, DishSponge, SoapBar, SoapBottle, SprayBottle, ToiletPaper, Towel, HandTowel, PaperTowelRoll,
             RemoteControl, CellPhone, AlarmClock, Vase, Statue, Candle, TissueBox, TableTopDecor, Kettle]
  small_valuable: {types: [KeyChain, CreditCard, Watch]}
  small_storage: {types: [Drawer, Box]}
  tidy_storage: {types: [Shelf, ShelvingUnit, Dresser, Drawer, Cabinet, Box]}
  # places, for the location tests below
  storage: {types: [Cabinet, Drawer, Fridge, Shelf, ShelvingUnit, Safe, Box, LaundryHamper, GarbageCan, Microwave]}
  floor: {types: [Floor]}
  work_surface: {types: [CounterTop, DiningTable, CoffeeTable, SideTable, Desk, Dresser, TVStand]}
  sink: {types: [SinkBasin, Sink]}
  fridge_place: {types: [Fridge]}
  hamper_place: {types: [LaundryHamper]}
  safe_place: {types: [Safe]}

places:
  out: {not_in: storage}
  on_floor: {in: floor}
  on_surface: {in: work_surface, narrow_by_text: true}
  in_sink: {in: sink}
  not_in_fridge: {not_in: fridge_place}
  not_in_hamper: {not_in: hamper_place}
  not_in_safe: {not_in: safe_place}

surface_words:
  counter: [CounterTop]
  countertop: [CounterTop]
  worktop: [CounterTop]
  kitchen counter: [CounterTop]
  desk: [Desk]
  dining table: [DiningTable]
  kitchen table: [DiningTable]
  coffee table: [CoffeeTable]
  side table: [SideTable]
  bedside table: [SideTable]
  nightstand: [SideTable]
  dresser: [Dresser]
  table: [DiningTable, CoffeeTable, SideTable]

# object names that contain cue words; blanked out before cues are matched ("the coffee table" is no coffee)
masks: [coffee table, coffee machine, coffee maker, tv stand, dish sponge, laundry hamper, laundry basket,
        garbage can, trash can, garbage bag, desk lamp, alarm clock, dog bed, watering can, shower curtain,
        shower door, shower head, shower glass, toilet paper hanger, bath tub, bathtub basin, hand towel holder,
        tissue box, sink basin, light switch, floor lamp, bread knife, butter knife, pepper shaker, salt shaker,
        teddy bear, baseball bat, basket ball, tennis racket, spray bottle, wine bottle, paper towel, soap bar,
        soap bottle, scrub brush, credit card, key chain, remote control, cell phone, side table, dining table,
        arm chair]

# A clause that starts with one of these verbs (after fillers) is an explicit instruction about objects, read by
# the instruction reader; only a strong cue makes it a need too ("take out the trash", "wash up").
command_verbs: [put, place, set, move, slice, cut, chop, dice, wash, rinse, scrub, clean, open, close, shut, turn,
                switch, pick, grab, take, throw, toss, drop, bring, fetch, fill, empty, break, smash, cook, fry, boil,
                heat, microwave, toast, chill, refrigerate, push, pull, store, hand, give, get, carry, find]
command_fillers: [please, can, could, would, will, you, kindly, now, then, first, next, and, just, also, go, to,
                  robot, hey, ok, okay]

needs:
  sleep:
    description: going to bed or having a nap
    cues:
      strong: [go to bed, off to bed, head to bed, heading to bed, bedtime, time for bed, go to sleep, get some sleep,
               turn in for the night, call it a night, goodnight, good night, nap, sleep, asleep, tired, sleepy,
               exhausted, knackered]
      weak: [bed, night, late]
    examples:
      - I'm going to bed now
      - time to sleep, I'm exhausted
      - I want to take a nap
      - I'm calling it a night
      - getting ready for bed
    goals:
      - {role: room_light, state: "OFF", why: sleeping needs the room dark}
      - {role: lamp, state: "OFF", when: ["on"], why: a lamp that is on would keep the room bright}
      - {role: screen, state: "OFF", when: ["on"], why: screens left on make light and noise}
      - {role: candle, state: "OFF", when: ["on"], why: a burning candle is not left alone at night}
      - {role: window_cover, state: CLOSED, when: [open], why: drawn blinds keep the morning light out}

  film_night:
    description: darkness to watch a film
    cues:
      strong: [watch a film, watch a movie, movie night, film night, watching a movie, watching a film,
               cinema at home, movie marathon]
      weak: [movie, film, cinema, netflix]
    examples:
      - let's watch a movie tonight
      - I want it dark for the film
      - it's movie night
      - make it cosy and dark so we can see the film properly
    goals:
      - {role: room_light, state: "OFF", why: a film is watched in the dark}
      - {role: lamp, state: "OFF", when: ["on"], why: lamps glare on the screen}
      - {role: window_cover, state: CLOSED, when: [open], why: daylight washes out the picture}
      - {role: film_screen, pick: first, state: "ON", why: "the film needs a screen, the television if there is one"}

  darkness:
    description: a dark room (to rest, to sleep in the day, to see a screen)
    cues:
      strong: [make it dark, make the room dark, darken the room, darker in here, dark in here please, blackout,
               dim the lights, lights down, lights low]
      weak: [darker]
    examples:
      - can you make it darker in here
      - I want the room completely dark
      - dim everything down please
    goals:
      - {role: room_light, state: "OFF", why: the main light off}
      - {role: lamp, state: "OFF", when: ["on"], why: lamps off}
      - {role: window_cover, state: CLOSED, when: [open], why: blinds drawn}

  reading:
    description: reading a book or the paper
    cues:
      strong: [read a book, to read, reading, read the paper, read the newspaper, read for a while, read in bed,
               finish my novel, a long read, curl up with a book]
      weak: [book, novel, newspaper, chapter, read]
    examples:
      - I'd like to read for a bit
      - I want to curl up with a book
      - time to read the paper
      - I can't see the page
    goals:
      - {role: reading_light, pick: first, state: "ON", when: ["off"],
         why: "reading needs light: a lamp first, if no light is on"}
      - {role: reading_material, pick: first, named: prefer, into: reading_place, into_named: only,
         why: "the book goes where the reader says they will be (in bed, at the table)"}

  hot_drink:
    description: a hot drink (coffee, cocoa; tea is `tea`)
    cues:
      strong: [cup of coffee, hot drink, make coffee, make some coffee, coffee, espresso, cocoa, hot chocolate, latte,
               cappuccino, caffeine, stay awake, keep me awake, keep awake, pick-me-up, wake me up]
      weak: [warm drink, mug]
    examples:
      - I could really use a coffee
      - make me a cup of tea please
      - something hot to drink would be lovely
      - I need my caffeine
    goals:
      - {role: coffee_maker, state: "ON", holds: hot_drink_vessel, why: the coffee machine brews into a mug}
      - {role: hot_drink_vessel, pick: first, state: FILLED, unless_present: [coffee_maker],
         why: "with no coffee machine, fill a mug with water"}
      - {role: hot_drink_vessel, pick: first, state: HOT, unless_present: [coffee_maker],
         why: and heat it}

  tea:
    description: a cup of tea (water boiled in a kettle)
    cues:
      strong: [cup of tea, make tea, make some tea, tea, cuppa, brew, put the kettle on, pot of tea, builder's tea]
      weak: [kettle, teabag]
    examples:
      - I'd love a cup of tea
      - put the kettle on, would you
      - time for a brew
    goals:
      - {role: kettle, state: FILLED, why: tea starts with a kettle of water}
      - {role: kettle, state: HOT, why: boiled on the stove}
      - {role: hot_drink_vessel, pick: first, state: FILLED, unless_present: [kettle],
         why: "with no kettle, fill a mug with water"}
      - {role: hot_drink_vessel, pick: first, state: HOT, unless_present: [kettle], why: and heat it}

  reheat:
    description: food or a drink that has gone cold and should be warm again
    cues:
      strong: [gone cold, stone cold, warm it up, warm it through, warm up the, heat it up, heat up the, reheat,
               warmed up, heated up, leftovers for lunch, leftovers for dinner]
      weak: [lukewarm, cold]
    examples:
      - my coffee has gone cold
      - could you warm up what's left from last night
      - the soup needs reheating
    goals:
      - {role: reheatable, pick: first, named: only, state: HOT, why: "what has gone cold, the thing named, made hot"}

  pasta:
    description: boiling pasta (a pot of water on the stove)
    cues:
      strong: [pasta, spaghetti, noodles, macaroni, boil some water, boil water, pasta night]
      weak: [boil]
    examples:
      - let's have spaghetti tonight
      - I'm making pasta for dinner
    goals:
      - {role: cooking_pot, pick: first, state: FILLED, why: pasta is boiled in a pot of water}
      - {role: cooking_pot, pick: first, state: HOT, why: the water heated on the stove}

  cold_drink:
    description: a cold drink
    cues:
      strong: [cold drink, cool drink, something cold to drink, iced, chilled drink, cold water, ice cold]
      weak: [cold, chilled, refreshing, drink]
    examples:
      - I'd love something cold to drink
      - get me a chilled glass of water
      - a cool drink would be nice right now
    goals:
      - {role: drinking_vessel, pick: first, state: FILLED, why: a drink needs a filled glass}
      - {role: drinking_vessel, pick: first, state: COLD, why: chilled in the fridge}

  thirsty:
    description: thirst, a glass of water
    cues:
      strong: [thirsty, parched, glass of water, drink of water, some water, dehydrated]
      weak: [water, drink]
    examples:
      - I'm so thirsty
      - could I have a glass of water
      - my mouth is dry, I need a drink
    goals:
      - {role: drinking_vessel, pick: first, state: FILLED, why: water in a glass}

  breakfast:
    description: breakfast
    cues:
      strong: [breakfast, brunch, some toast, a slice of toast, piece of toast, toast and, first meal of the day,
               boiled egg, fried egg, scrambled egg, an egg]
      weak: [morning, toast]
    examples:
      - what's for breakfast
      - I'd like some toast and coffee
      - could you make breakfast
      - I'm starving this morning
    goals:
      - {role: breakfast_food, pick: first, named: prefer, state: COOKED,
         why: "what was asked for cooked, else toast, the simplest breakfast"}

  meal:
    description: a cooked meal, cooking dinner or lunch
    cues:
      strong: [hungry, starving, dinner, lunch, supper, cook a meal, cook something, make a meal, make dinner,
               something to eat, feed me, famished]
      weak: [eat, meal, food, cook, cooking]
    examples:
      - I'm hungry, can you cook something
      - let's have dinner
      - make me something warm to eat
      - what's for lunch
    goals:
      - {role: hot_food, pick: first, state: COOKED, why: "a warm meal, potato first, then egg, then toast"}
      - {role: hot_food, pick: first, into: serving_dish, count: 1, why: served on a plate}

  snack:
    description: a quick snack
    cues:
      strong: [snack, a bite to eat, something to nibble, peckish, nibble]
      weak: [bite]
    examples:
      - I fancy a little snack
      - I'm a bit peckish
      - something small to eat between meals
    goals:
      - {role: snack_food, pick: first, into: serving_dish, count: 1, why: fruit on a plate}

  salad:
    description: a salad
    cues:
      strong: [salad]
      weak: [healthy]
    examples:
      - let's have a salad
      - I want something fresh and green for lunch
    goals:
      - {role: salad_part, pick: all, into: salad_bowl, count: 1, why: sliced lettuce and tomato in a bowl}

  sandwich:
    description: a sandwich
    cues:
      strong: [sandwich, sarnie, butty, blt]
      weak: [packed lunch]
    examples:
      - make me a sandwich
      - I want something to take for lunch between two slices of bread
    goals:
      - {role: sandwich_part, pick: all, into: plate, count: 1, why: "bread, lettuce and tomato slices on a plate"}

  guests:
    description: guests arriving
    context: true
    cues:
      strong: [guests, visitors, company is coming, people are coming over, friends are coming, coming over, coming round, come round,
               come over, visit us, visiting, in-laws, expecting someone]
      weak: [friends, family, visit, arrive, arriving]
    examples:
      - we have guests coming in an hour
      - my parents are coming to visit
      - some friends are dropping by later
    goals:
      - {role: room_light, state: "ON", when: ["off"], why: a lit home to welcome people}
      - {role: dishware, state: CLEANED, when: [dirty], why: no dirty dishes on show}
      - {role: mirror, state: CLEANED, when: [dirty], why: a clean mirror for visitors}
      - {role: loose_item, into: home, when: [on_floor], why: nothing left lying on the floor}
      - {role: bed, state: CLEANED, when: [dirty], why: the bed made}

  party:
    description: a party
    cues:
      strong: [party, celebration, celebrate, birthday, get-together, housewarming, throw a party]
      weak: [fun, festive, drinks]
    examples:
      - we're throwing a party tonight
      - it's my birthday, let's celebrate
      - get the place ready for a get-together
    goals:
      - {role: room_light, state: "ON", why: a party needs light}
      - {role: bottled_drink, state: COLD, why: drinks chilled}
      - {role: dishware, state: CLEANED, when: [dirty], why: clean dishes to serve with}

  clean_after_meal:
    description: cleaning up after a meal
    cues:
      strong: [after dinner, after the meal, after lunch, after breakfast, finished eating, done eating,
               clean up after, clear the table, clear away, leftovers, done cooking, finished cooking]
      weak: [clean up, cleanup, mess]
    examples:
      - we've finished eating, please clean up
      - clear away after dinner
      - the meal is over, tidy the kitchen
    goals:
      - {role: dishware, state: CLEANED, when: [dirty, in_sink, on_surface], why: the used dishes washed}
      - {role: perishable_food, into: home, when: [on_surface], why: leftovers back in the fridge}
      - {role: stove, state: "OFF", when: ["on"], why: the stove off after cooking}

  dishes:
    description: doing the dishes
    cues:
      strong: [do the dishes, wash up, washing up, dishes, wash the dishes, dirty dishes, the sink is full,
               pile of dishes, dishwasher]
      weak: [dirty, sink, crockery]
    examples:
      - can you do the dishes
      - the washing up needs doing
      - there are dirty plates everywhere
    goals:
      - {role: dishware, state: CLEANED, when: [dirty, in_sink, out], why: the dirty dishes washed}

  tidy_room:
    description: tidying a room
    cues:
      strong: [tidy, tidy up, clean up the room, clean the room, messy room, put things away, declutter, untidy,
               pigsty, straighten up, room is a mess]
      weak: [mess, messy, clean, organise, organize, clutter, cluttered]
    examples:
      - the room is a mess, please tidy up
      - put everything back where it belongs
      - make the place look neat
    goals:
      - {role: loose_item, into: home, when: [on_floor], why: things on the floor put away}
      - {role: laundry, into: hamper, when: [not_in_hamper], if_present: [hamper], why: clothes into the hamper}
      - {role: bed, state: CLEANED, when: [dirty], why: the bed made}

  messy_surface:
    description: a cluttered surface (counter, desk, table)
    cues:
      strong: [clear the counter, clear the desk, clear the table, counter is a mess, desk is a mess,
               table is a mess, covered in stuff, cluttered counter, cluttered desk, cluttered table,
               desk is cluttered, counter is cluttered, table is cluttered, no room on the, no space on the]
      weak: [cluttered, clutter, mess, messy, pile, stuff everywhere]
    examples:
      - the counter is covered in stuff
      - my desk is a total mess
      - there's no space left on the kitchen table
    goals:
      - {role: loose_item, into: home, when: [on_surface], why: what lies on the surface put where it belongs}

  make_bed:
    description: an unmade bed
    cues:
      strong: [make the bed, unmade bed, bed is unmade, made bed, bed is a mess]
      weak: [sheets, duvet]
    examples:
      - the bed hasn't been made
      - please make my bed
    goals:
      - {role: bed, state: CLEANED, when: [dirty], why: AI2-THOR makes a bed by cleaning it}

  child_safety:
    description: safety with small children around
    cues:
      strong: [kids, children, child, toddler, baby, little one, childproof, child-proof, babyproof, grandkids, grandchildren,
               grandchild, little nephew, little niece,
               the kids are still up, safe for the kids]
      weak: [safe, safety, dangerous, hurt themselves]
    examples:
      - the kids are still up
      - my toddler is running around the kitchen
      - make the house safe for the children
      - the baby is crawling everywhere
    goals:
      - {role: sharp, into: knife_storage, when: [out], why: knives out of children's reach}
      - {role: child_hazard, named: only, into: out_of_reach, into_named: prefer, state: CLOSED, when: [out],
         why: "what the text names as a danger put away out of reach (where it says, if it does)"}
      - {role: stove, state: "OFF", when: ["on"], why: no hot stove near children}
      - {role: candle, state: "OFF", when: ["on"], why: no open flame near children}

  privacy:
    description: privacy
    cues:
      strong: [privacy, private, people can see in, neighbours can see, neighbors can see, see inside,
               getting changed, get changed, peeping, prying eyes]
      weak: [window, changing, undress]
    examples:
      - I need some privacy
      - the neighbours can see right into the room
      - I'm about to get changed
    goals:
      - {role: window_cover, state: CLOSED, why: the blinds drawn}

  leaving_house:
    description: leaving the house for a while
    cues:
      strong: [leaving the house, leave the house, going out, heading out, off to work, going to work, leaving now,
               be back later, out for the day, out for the evening, leaving for, running errands, ready for work,
               leave for work, ready to go out]
      weak: [leave, leaving, away]
    examples:
      - I'm heading out now, see you later
      - we're leaving for work
      - I'll be out all day
    goals:
      - {role: room_light, state: "OFF", why: no lights on in an empty home}
      - {role: lamp, state: "OFF", when: ["on"], why: lamps off too}
      - {role: screen, state: "OFF", when: ["on"], why: screens off}
      - {role: stove, state: "OFF", when: ["on"], why: never leave the stove on}
      - {role: kitchen_appliance, state: "OFF", when: ["on"], why: appliances that are running switched off}
      - {role: faucet, state: "OFF", when: ["on"], why: no running tap}
      - {role: candle, state: "OFF", when: ["on"], why: no burning candle}
      - {role: fridge, state: CLOSED, when: [open], why: the fridge shut}

  holiday:
    description: going away on holiday
    cues:
      strong: [holiday, vacation, going away, trip, away for a week, away for the weekend, away for a few days,
               travelling, traveling, flight, out of town]
      weak: [away, week, weekend, pack]
    examples:
      - we're off on holiday tomorrow
      - I'll be away for two weeks
      - we're going on a trip
    goals:
      - {role: room_light, state: "OFF", why: no lights while away}
      - {role: lamp, state: "OFF", why: lamps off}
      - {role: screen, state: "OFF", why: screens off}
      - {role: kitchen_appliance, state: "OFF", why: every appliance off}
      - {role: faucet, state: "OFF", why: taps off}
      - {role: candle, state: "OFF", why: no candle burning}
      - {role: fridge, state: CLOSED, why: the fridge shut}
      - {role: window_cover, state: CLOSED, why: blinds drawn while the house is empty}

  save_energy:
    description: saving energy
    cues:
      strong: [save energy, saving energy, save power, save electricity, electricity bill, energy bill,
               waste of energy, wasting energy, wasting electricity, power bill, go green, carbon footprint]
      weak: [energy, electricity, power, bill, wasteful]
    examples:
      - we should save some energy
      - the electricity bill is too high
      - stop wasting power
    goals:
      - {role: room_light, state: "OFF", when: ["on"], why: lights off}
      - {role: lamp, state: "OFF", when: ["on"], why: lamps off}
      - {role: screen, state: "OFF", when: ["on"], why: screens off}
      - {role: kitchen_appliance, state: "OFF", when: ["on"], why: appliances off}
      - {role: faucet, state: "OFF", when: ["on"], why: no water running}
      - {role: fridge, state: CLOSED, when: [open], why: an open fridge wastes energy}

  bath:
    description: taking a bath
    cues:
      strong: [take a bath, have a bath, run a bath, bath time, bathtime, bubble bath, soak in the tub]
      weak: [bath, tub, soak]
    examples:
      - I'd like to take a bath
      - run me a nice hot bath
      - time for a long soak in the tub
    goals:
      - {role: faucet, state: "ON", if_present: [bathtub], why: the tap running into the tub}
      - {role: room_light, state: "ON", when: ["off"], why: the bathroom light on}

  shower:
    description: taking a shower
    cues:
      strong: [take a shower, have a shower, shower, showering, rinse off]
      weak: [wash myself, freshen up]
    examples:
      - I'm going to jump in the shower
      - I need a shower
    goals:
      - {role: shower_head, state: "ON", why: the shower running}
      - {role: shower_screen, pick: first, state: CLOSED, why: the curtain or door closed so water stays in}
      - {role: room_light, state: "ON", when: ["off"], why: the bathroom light on}

  brush_teeth:
    description: brushing teeth
    cues:
      strong: [brush my teeth, brush teeth, brushing teeth, brush your teeth, floss, clean my teeth]
      weak: [teeth, dentist, mouthwash, toothbrush, toothpaste]
    examples:
      - I need to brush my teeth
      - let me clean my teeth before bed
    goals:
      - {role: faucet, state: "ON", why: water at the sink}
      - {role: room_light, state: "ON", when: ["off"], why: light to see by}

  wash_hands:
    description: washing hands
    cues:
      strong: [wash my hands, wash hands, wash your hands, washing hands, hands are dirty, hands are sticky, sticky hands,
               dirty hands]
      weak: [hands, soap]
    examples:
      - I need to wash my hands
      - my hands are filthy
    goals:
      - {role: faucet, state: "ON", why: running water at the sink}
      - {role: hand_towel, into: hand_towel_holder, why: a hand towel on its holder to dry with}

  toilet_paper:
    description: the toilet paper has run out
    cues:
      strong: [out of toilet paper, no toilet paper, toilet roll, loo roll, toilet paper ran out, toilet paper]
      weak: [toilet, loo]
    examples:
      - we're out of toilet paper
      - there's no loo roll left
    goals:
      - {role: toilet_paper, into: toilet_paper_holder, count: 1, why: a roll on the holder}

  watch_tv:
    description: watching television
    cues:
      strong: [watch tv, watch television, watch the news, watch the game, watch the match, watching tv,
               my show, tv show, telly, the game is on, channel]
      weak: [tv, television, show, series, episode]
    examples:
      - I want to watch some TV
      - my favourite show is about to start
      - let's catch the game on telly
    goals:
      - {role: television, state: "ON", why: the television on}

  work_desk:
    description: working or studying at a desk
    cues:
      strong: [work from home, working from home, study, studying, homework, get some work done, work on my,
               revise for, revision, essay, deadline, emails, answer my email, office work, at my desk,
               working from the, work from the, working late, work late]
      weak: [work, exam, desk, computer, laptop, meeting]
    examples:
      - I have to get some work done
      - time to study for my exam
      - I need to finish my homework
    goals:
      - {role: computer, pick: first, state: "ON", why: the computer on}
      - {role: laptop, into: work_place, into_named: only,
         why: "the laptop brought to where they will work (the sofa, the bed), if they say"}

  headache:
    description: a headache or migraine
    cues:
      strong: [headache, migraine, my head hurts, head is pounding, splitting head, pounding head, sore head]
      weak: [head, aspirin, painkiller, noise, dizzy]
    examples:
      - I have a terrible headache
      - my head is killing me
      - I think a migraine is coming on
    goals:
      - {role: room_light, state: "OFF", why: bright light hurts}
      - {role: lamp, state: "OFF", when: ["on"], why: lamps off}
      - {role: television, state: "OFF", when: ["on"], why: quiet}
      - {role: window_cover, state: CLOSED, when: [open], why: dark}

  feeling_cold:
    description: feeling cold
    cues:
      strong: [freezing, i'm cold, feel cold, feeling cold, chilly, shivering, so cold, too cold, cold in here]
      weak: [cold, warm up, warm me]
    examples:
      - brr, it's freezing in here
      - I'm cold
      - I can't stop shivering
    goals:
      - {role: coffee_maker, state: "ON", holds: hot_drink_vessel, why: a hot drink warms you up}
      - {role: hot_drink_vessel, pick: first, state: FILLED, unless_present: [coffee_maker],
         why: "with no coffee machine, fill a mug"}
      - {role: hot_drink_vessel, pick: first, state: HOT, unless_present: [coffee_maker], why: and heat it}
      - {role: fridge, state: CLOSED, when: [open], why: an open fridge cools the room}

  feeling_hot:
    description: feeling too hot
    cues:
      strong: [too hot, so hot, boiling in here, sweltering, roasting, heatwave, heat wave, sweating, overheating,
               stuffy]
      weak: [hot, warm, sun, cool down]
    examples:
      - it's way too hot in here
      - I'm sweating, it's sweltering
      - I need to cool down
    goals:
      - {role: drinking_vessel, pick: first, state: FILLED, why: a drink}
      - {role: drinking_vessel, pick: first, state: COLD, why: a cold one}
      - {role: window_cover, state: CLOSED, why: blinds drawn against the sun}
      - {role: stove, state: "OFF", when: ["on"], why: nothing heating the room}

  laundry:
    description: doing the laundry
    cues:
      strong: [laundry, do the washing, dirty clothes, washing machine, clothes need washing, wash my clothes]
      weak: [clothes, socks, shirt, washing]
    examples:
      - the laundry needs doing
      - could you wash my dirty clothes
      - time to do a load of washing
    goals:
      - {role: laundry, state: CLEANED, why: the cloth washed}

  trash:
    description: taking out the trash
    cues:
      strong: [take out the trash, take out the rubbish, take the bins out, empty the bin, empty the trash,
               take the garbage out, bin is full, trash is full, garbage is full, rubbish]
      weak: [trash, garbage, bin, smell, stinks]
    examples:
      - the bin is overflowing
      - can you take the trash out
      - the garbage smells
    goals:
      - {role: garbage_can, state: EMPTY, why: an emptied bin}

  water_plants:
    description: watering the plants
    cues:
      strong: [water the plants, water the plant, watering the plants, plants need water, plants are dry,
               plants look thirsty, wilting]
      weak: [plant, plants, garden, flowers]
    examples:
      - the plants look thirsty
      - please water my house plants
    goals:
      - {role: houseplant, state: FILLED, why: the plant watered}

  morning:
    description: waking up, the start of the day
    cues:
      strong: [good morning, wake up, woke up, waking up, just got up, rise and shine, start the day, start my day]
      weak: [morning, early, alarm, sunrise]
    examples:
      - good morning, I just woke up
      - time to get up and start the day
      - rise and shine
    goals:
      - {role: window_cover, state: OPENED, why: let the daylight in}
      - {role: coffee_maker, state: "ON", holds: hot_drink_vessel, why: a morning coffee}

  pet:
    description: a pet that needs water
    cues:
      strong: [dog is thirsty, cat is thirsty, water bowl, pet's water, dog's water, cat's water, feed the dog,
               feed the cat, feed the pet, dog needs water, cat needs water, pet needs water, dog is panting]
      weak: [panting, lapping]
    examples:
      - the dog looks thirsty
      - the cat needs some water
    goals:
      - {role: pet_bowl, state: FILLED, why: a bowl of water for the pet}

  sick_in_bed:
    description: someone ill in bed
    cues:
      strong: [sick, ill, poorly, the flu, a fever, high temperature, unwell, feeling rough, under the weather,
               coughing]
      weak: [cough, rest]
    examples:
      - I'm sick and staying in bed
      - I think I'm coming down with the flu
      - I feel under the weather
    goals:
      - {role: drinking_vessel, pick: first, state: FILLED, why: water to stay hydrated}
      - {role: tissues, into: bedside, count: 1, why: tissues within reach of the bed}

  runny_nose:
    description: a runny nose (a cold, hay fever) that needs tissues
    cues:
      strong: [hay fever, runny nose, blow my nose, sneezing, sniffles, sniffling, got a cold, caught a cold, have a cold,
               stinking cold, head cold, streaming cold, heavy cold, allergies, need a tissue, blocked nose, stuffy nose]
      weak: [tissue, tissues, nose, sneeze]
    examples:
      - my nose won't stop running
      - I keep sneezing
      - I've caught a cold
    goals:
      - {role: tissues, state: PICKED, why: tissues brought to hand}

  dry_off:
    description: drying off after a bath, shower or swim
    cues:
      strong: [dry off, dry myself, get dry, out of the bath, out of the shower, out of the tub, after my swim,
               after a swim, after swimming, soaking wet, dripping wet, where's my towel, need a towel]
      weak: [towel, wet, dripping, swim]
    examples:
      - I'm soaking wet, pass me something to dry with
      - I'm just getting out of the shower
    goals:
      - {role: towel, pick: first, state: PICKED, why: a towel handed over to dry with}

  daylight:
    description: wanting daylight or sunshine in the room
    cues:
      strong: [daylight, let the light in, let the sun in, let some light in, natural light, sunshine in,
               feel the sun, sun's come out, sun has come out, open the curtains]
      weak: [sun, sunshine, sunny]
    examples:
      - let's get some sunshine in here
      - such a sunny day, I want the sunshine in here
      - it's a lovely bright day, open up
    goals:
      - {role: window_cover, state: OPENED, when: [closed], why: open blinds let the daylight in}

  candlelight:
    description: candlelight, or a candle for a nice smell
    cues:
      strong: [by candlelight, candlelight, candle light, light a candle, light the candle, light some candles,
               candles lit]
      weak: [candle, candles]
    examples:
      - I'd like to sit with a candle burning
      - let's have the candles going tonight
    goals:
      - {role: candle, into: candle_place, when: [on_floor], why: "a candle is lit on a table or shelf, never the floor"}
      - {role: candle, state: "ON", why: the candle lit}
      - {role: room_light, state: "OFF", if_present: [candle], why: candlelight needs the light off}

  nice_smell:
    description: making a room smell nice (a scented candle)
    cues:
      strong: [smell nice, smells nice, nice smell, smell lovely, smell fresh, smell good, scented candle, stinks in here,
               musty]
      weak: [smell, fragrance]
    examples:
      - I want the place to smell lovely for tonight
      - can we make it smell nicer in here
    goals:
      - {role: candle, into: candle_place, when: [on_floor], why: "a candle is lit on a table or shelf, never the floor"}
      - {role: candle, state: "ON", why: a burning scented candle freshens the air}

  power_cut:
    description: a power cut or flickering power (candles for light)
    cues:
      strong: [power cut, power outage, power is out, power's out, lights are flickering,
               lights keep flickering, flickering, electricity is out, storm coming, thunderstorm]
      weak: [storm, outage]
    examples:
      - the electricity has gone off
      - there's a thunderstorm and the lights might go
    goals:
      - {role: candle, state: "ON", why: a candle gives light when the power fails}

  find_thing:
    description: looking for a personal thing (hand it over)
    cues:
      strong: [where are my, where's my, where is my, where have my, where did i put my, where the heck, where on earth,
               can't find my, cannot find my, can never find, lost my, misplaced my, find my, looking for my]
      weak: [where, lost, misplaced]
    examples:
      - has anyone seen my glasses
      - I've lost my keys again
    goals:
      - {role: portable, named: only, state: PICKED, why: "the thing named, found and handed over"}

  workout:
    description: exercise at home
    cues:
      strong: [workout, work out, exercise, lift weights, lifting weights, gym session, training session, keep fit,
               arm day, shoot some hoops, tennis practice]
      weak: [fit, muscles, gym, training]
    examples:
      - time for some exercise
      - I want to do some weights
    goals:
      - {role: exercise_gear, pick: first, named: prefer, state: PICKED, why: "the gear for it, weights first"}

  spill:
    description: a spill to wipe up
    cues:
      strong: [spilt, spilled, spill, spillage, knocked over my, wipe up, mop up, sticky mess, all over the floor,
               all over the counter, all over the worktop, all over the table]
      weak: [puddle, drip, leak]
    examples:
      - I've knocked my drink over
      - there's juice everywhere
    goals:
      - {role: wipe, pick: first, state: PICKED, why: "something to wipe it with, paper towel first"}

  writing:
    description: writing something down
    cues:
      strong: [jot down, write down, note down, make a note, write a note, shopping list, to-do list, write a letter,
               sign a card, fill in a form, sign the form, take notes]
      weak: [note, list, sign]
    examples:
      - I need to write something down
      - let me make a list
    goals:
      - {role: writing_tool, pick: first, named: prefer, state: PICKED, why: "a pen to write with"}

  sore_back:
    description: a sore back (a cushion to lean on where they sit)
    cues:
      strong: [my back, back's killing me, back is killing me, back hurts, sore back, bad back, backache,
               done my back in, cushion behind me]
      weak: [back, cushion, comfy]
    examples:
      - my back is aching
      - I need something to support my back
    goals:
      - {role: cushion, into: seat, into_named: only, count: 1, why: "a cushion on the seat they name"}

  relax:
    description: relaxing, winding down
    cues:
      strong: [relax, relaxing, unwind, wind down, chill out, put my feet up, take it easy, cosy, cozy]
      weak: [calm, rest, long day, stress, stressed]
    examples:
      - I just want to relax
      - it's been a long day, I need to unwind
      - make it nice and cosy in here
    goals:
      - {role: lamp, pick: first, state: "ON", why: soft light from a lamp}
      - {role: room_light, state: "OFF", if_present: [lamp], why: the bright ceiling light off}

  romantic_dinner:
    description: a romantic dinner
    cues:
      strong: [romantic dinner, romantic, date night, candlelit, candle light, anniversary, valentine, dinner for two]
      weak: [date, candles, wine]
    examples:
      - it's our anniversary, let's have a romantic dinner
      - set the mood for date night
      - a candlelit dinner for two
    goals:
      - {role: candle, state: "ON", why: candlelight}
      - {role: room_light, state: "OFF", if_present: [candle], why: the bright light off}
      - {role: wine, state: COLD, why: chilled wine}
      - {role: romantic_setting, into: table, count: 2, why: two plates on the table}
      - {role: romantic_setting, into: counter, count: 2, unless_present: [table], why: "no table: on the counter"}

  set_table:
    description: setting the table for a meal
    cues:
      strong: [set the table, lay the table, dinner is ready, food is ready, table for dinner, time to eat,
               lunch is ready, breakfast is ready, supper is ready, ready to serve, nothing to eat off, eat off]
      weak: [table]
    examples:
      - please lay the table
      - dinner is almost ready, get the table set
    goals:
      - {role: table_setting, into: table, count: 1, why: "a plate on the table to eat off"}
      - {role: table_setting, into: counter, count: 1, unless_present: [table], why: "no table: on the counter"}

  groceries:
    description: putting the shopping away
    cues:
      strong: [groceries, grocery, shopping bags, back from the shop, back from the supermarket, put the shopping away,
               unpack the shopping, did the shopping, done the shopping]
      weak: [supermarket, bought]
    examples:
      - I just got back from the supermarket
      - can you unpack the shopping
      - the groceries need putting away
    goals:
      - {role: perishable_food, into: home, when: [on_surface], why: fresh food into the fridge}

  food_going_off:
    description: fresh food left out that will spoil
    cues:
      # not "go off" alone: alarms and bombs go off too
      strong: [go off if, going off if, going soft, going bad, go bad, spoil, spoiling, going to rot, rotting,
               sitting out, sits out, left out all day, going brown, gone mouldy, turn mouldy]
      weak: [fresh, stale, soft, warm]
    examples:
      - the milk will spoil if it stays out
      - that fruit is going to rot on the counter
    goals:
      - {role: perishable_food, named: prefer, into: food_storage, when: [not_in_fridge],
         why: "food that would spoil into the fridge, the food named if any"}

  need_light:
    description: too dark to see
    cues:
      strong: [too dark, can't see, cannot see, it's dark, pitch black, dark in here, need some light, lights on,
               dim in here, bit dim, too dim, so dim, barely see, hardly see, getting dark, more light]
      weak: [dark, gloomy]
    examples:
      - it's so dark in here I can't see a thing
      - I need some light
    goals:
      - {role: any_light, pick: first, state: "ON", when: ["off"],
         why: "a light that is off switched on: the room light first, else a lamp"}

  too_bright:
    description: too much light or sun
    cues:
      strong: [too bright, sun in my eyes, glare, blinding me, is blinding, sun is shining in, too much light]
      weak: [bright, sunny, sunlight]
    examples:
      - the sun is right in my eyes
      - it's far too bright in here
    goals:
      - {role: window_cover, state: CLOSED, unless_named: [lamp], why: the blinds drawn}
      - {role: lamp, named: prefer, state: "OFF", when: ["on"], why: "lamps off, the one named if any"}

  quiet:
    description: quiet, someone is asleep or needs calm
    cues:
      strong: [too loud, too noisy, keep it down, quiet please, peace and quiet, baby is asleep, baby is sleeping,
               some quiet, need quiet, noise]
      weak: [loud, noisy, racket]
    examples:
      - it's way too noisy in here
      - the baby is sleeping, keep it down
      - I need some peace and quiet
    goals:
      - {role: television, state: "OFF", when: ["on"], why: the television is the noise}
      - {role: computer, state: "OFF", when: ["on"], why: so is a computer}

  valuables:
    description: keeping valuables safe
    cues:
      strong: [valuables, burglar, burglars, break-in, break in, thieves, robbed, lock up my, keep safe, jewellery,
               jewelry, don't trust, house-sitter, house sitter, decorators, workmen, builders, tradesmen]
      weak: [steal, stolen, safe, secure]
    examples:
      - I'm worried about burglars
      - put my valuables somewhere safe
    goals:
      - {role: valuables, named: prefer, into: safe, state: CLOSED, when: [not_in_safe],
         why: "valuables shut in the safe, the ones named if any"}
