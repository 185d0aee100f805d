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
  cold_drink_vessel: {types: [Cup, Mug, Bottle]}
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
  bottle: {types: [Bottle]}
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
  box: {types: [Box]}
  timepiece: {types: [Watch]}
  newspaper: {types: [Newspaper]}
  dirtyable: {flags: [dirtyable]}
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
               exhausted, knackered, a lie in, lie-in tomorrow, snooze, kip, doze, forty winks, shut-eye, sleep days,
               sleep during the day]
      weak: [bed, night, late]
    examples:
      - I'm going to bed now
      - time to sleep, I'm exhausted
      - I want to take a nap
      - I'm calling it a night
      - getting ready for bed
      - I can barely keep my eyes open
      - I'm shattered, I'm heading upstairs
      - I'm done for the day, lights out
      - I need to be up at five tomorrow
      - I keep yawning, I should crash
      - I'm about to hit the sack
      - I could do with forty winks
      - my eyelids are drooping
      - I'm turning in, see you in the morning
      - I'm going to lie down for a while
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
      - we've got popcorn and a new release to stream
      - I want a proper cinema feel in the lounge
      - let's put something on and get the popcorn
      - we're having a horror flick marathon tonight
      - the blu-ray just arrived, let's see it tonight
      - I'm dying to see that new thriller
      - the picture is washed out, I want it like a cinema
      - time to settle in for a double feature
      - let's stream something good and cuddle up
    goals:
      - {role: room_light, state: "OFF", why: a film is watched in the dark}
      - {role: lamp, state: "OFF", when: ["on"], why: lamps glare on the screen}
      - {role: window_cover, state: CLOSED, when: [open], why: daylight washes out the picture}
      - {role: film_screen, pick: first, state: "ON", why: "the film needs a screen, the television if there is one"}

  darkness:
    description: a dark room (to rest, to sleep in the day, to see a screen)
    cues:
      strong: [make it dark, make the room dark, darken the room, darker in here, dark in here please, blackout,
               dim the lights, lights down, lights low, properly dark, pitch black, pitch dark, room dark,
               completely dark, dark in here for]
      weak: [darker]
    examples:
      - can you make it darker in here
      - I want the room completely dark
      - dim everything down please
      - it's too light in here for me
      - I want this room like a cave
      - I'd like no light at all in here
      - can we cut out all the light
      - I'd like to rest with no light at all
      - I want to doze this afternoon with no light
      - I'd like the room as black as possible
      - knock the lighting right down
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
      - I've got a few chapters left of my thriller
      - I fancy getting lost in a good story
      - I want to finish this paperback tonight
      - I'm going to flick through the morning paper
      - I've just picked up a new crime novel
      - I want to catch up on my book club pick
      - I'm squinting at these pages
      - the print is too small to make out in this light
      - a quiet hour with a story sounds perfect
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
      - I need a jolt to get going
      - I'm dying for a flat white with an extra shot
      - a warm mug of something would hit the spot
      - I haven't had my morning java yet
      - a double shot would sort me out
      - I could murder a mocha
      - fancy a cup of joe
      - I need something strong and black
      - my mug is empty and I need a refill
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
      - I fancy a nice Darjeeling
      - fancy a spot of Earl Grey with a biscuit
      - shall we have a pot of Assam
      - a mug of Yorkshire would be lovely
      - a nice mug of chamomile before bed
      - milk and two sugars, please
      - we haven't had elevenses yet
      - a peppermint infusion would be nice
      - is there any Earl Grey left in the caddy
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
      - my plate of food is lukewarm now
      - this pizza from last night needs zapping
      - my mug isn't hot any more
      - the food has cooled down too much
      - can you nuke last night's curry
      - the chips aren't warm any more
      - my porridge has gone all cold
      - this stew could do with another few minutes of heat
      - I let my soup sit too long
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
      - I'm in the mood for a big plate of penne
      - let's do carbonara tonight
      - I fancy some lasagne sheets boiled up
      - how about a bowl of fusilli
      - I'll make mac and cheese tonight
      - we're having spag bol tonight
      - I want some tagliatelle with pesto
      - I need a big pot of salted water on
      - I fancy a bowl of ramen
    goals:
      - {role: cooking_pot, pick: first, state: FILLED, why: pasta is boiled in a pot of water}
      - {role: cooking_pot, pick: first, state: HOT, why: the water heated on the stove}

  cold_drink:
    description: a cold drink
    cues:
      strong: [cold drink, cool drink, something cold to drink, iced, chilled drink, cold water, ice cold, cold glass,
               glass of cold, chilled glass, cold one, cold cup of]
      weak: [cold, chilled, refreshing, drink]
    examples:
      - I'd love something cold to drink
      - get me a chilled glass of water
      - a cool drink would be nice right now
      - I'd love a frosty lemonade
      - I need something from the fridge to drink
      - a glass of something chilled please
      - I want a cold soda
      - I want my juice properly chilled
      - a refreshing glass of ice water would be perfect
      - nothing beats a cold beer right now
      - I'm craving a frosty glass of cola
      - can I get a drink with ice in it
    goals:
      - {role: drinking_vessel, pick: first, state: FILLED, unless_named: [bottle], why: a drink needs a filled glass}
      - {role: drinking_vessel, pick: first, state: COLD, unless_named: [bottle], why: chilled in the fridge}
      - {role: bottle, pick: first, named: only, state: FILLED, why: "the bottle named, filled"}
      - {role: bottle, pick: first, named: only, into: food_storage, why: and put in the fridge to chill}

  thirsty:
    description: thirst, a glass of water
    cues:
      strong: [thirsty, parched, glass of water, drink of water, some water, dehydrated]
      weak: [water, drink]
    examples:
      - I'm so thirsty
      - could I have a glass of water
      - my mouth is dry, I need a drink
      - my throat is so dry
      - I'm absolutely gasping for water
      - I haven't had anything to drink all day
      - I'm spitting feathers over here
      - could I get some H2O
      - I need to hydrate
      - my lips are cracking, I need to drink
      - my throat feels like sandpaper
      - I'm dying of thirst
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
      - I haven't eaten a thing since I got up
      - I'd like eggs on toast
      - a fry-up would be lovely this morning
      - I want a bowl of cereal
      - what are we eating this morning
      - I skipped my morning meal
      - I want a proper full English
      - I'd love a bacon roll first thing
      - my stomach is rumbling and it's only eight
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
      - my stomach is growling
      - I haven't eaten all day
      - what are we having tonight
      - I could eat a horse
      - let's get something hot on the table
      - I need a proper meal
      - is there anything hot to eat tonight
      - I'm absolutely ravenous right now
      - I fancy a home-cooked meal tonight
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
      - I just want something to munch on
      - something light to tide me over
      - a little something to keep me going
      - a piece of fruit would do me
      - I could go for a nibble
      - just a small nibble to keep me going
      - I want something to graze on
      - I want something small, not a full meal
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
      - I want something light with lettuce and tomato
      - I'm trying to eat more greens
      - a bowl of leafy greens sounds good
      - I fancy something crunchy and fresh
      - I'm on a diet, something light with veg
      - a plate of crisp leaves would be nice
      - I want raw veggies in a bowl
      - something with tomatoes and lettuce please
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
      - I want a ham and cheese on rye
      - a chicken mayo on brown would be great
      - I fancy a toastie
      - bacon with lettuce and tomato in bread please
      - I'd like a cheese and pickle sarnie
      - I fancy a filled roll
      - a club with lettuce and tomato would be nice
      - I'd love a sub with everything on it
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
      - my sister and her husband arrive at six
      - the neighbours are popping in for a drink
      - we're hosting some people tonight
      - people will be here any minute
      - my mother-in-law is on her way
      - my mates are stopping by after work
      - we've got folks staying the weekend
      - the relatives descend on us tomorrow
      - my boss is coming to ours tonight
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
      - we're having a bash on Saturday
      - the whole gang is coming for drinks tonight
      - we're seeing in the New Year here
      - we're having a big do tonight
      - tonight's the big shindig
      - we're hosting a barbecue bash
      - it's a surprise do for my husband
      - I'm having loads of people round to dance
      - let's get the drinks cold for tonight's bash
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
      - now that we've eaten the kitchen needs sorting
      - time to clear up now we're full
      - the plates from our meal are still on the table
      - everyone has eaten now
      - the dirty plates from our meal need sorting
      - we've polished off the meal
      - the kitchen needs sorting now we're full
      - the table is covered in empty plates from the meal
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
      - the sink is piled high with plates
      - there's a stack of pans to scrub
      - we've run out of clean mugs
      - all the bowls are dirty
      - there's not a clean plate in the house
      - the pots from last night are still soaking
      - someone needs to tackle the crockery
      - the cups are all grubby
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
      - this place looks like a bomb hit it
      - there's stuff strewn across the floor
      - I can't find anything in this chaos
      - the bedroom is a tip
      - it looks like a tornado went through here
      - there are things strewn everywhere
      - I wish this room were neater
      - the lounge is a disaster
      - I keep tripping over things on the floor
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
      - I can't work, the desk is buried
      - the worktop is full of junk
      - there's clutter covering the counter
      - the kitchen table is buried under junk
      - the dining table is piled with things
      - I've got nowhere to put my plate down
      - there's no room to chop anything on the counter
      - the nightstand is overflowing with stuff
    goals:
      - {role: loose_item, into: home, when: [on_surface], why: what lies on the surface put where it belongs}

  make_bed:
    description: an unmade bed
    cues:
      strong: [make the bed, unmade bed, bed is unmade, made bed, bed is a mess, rumpled, crumpled, bed made,
               made up bed, straighten the bed, do the bed, bed's a mess, bed looks a mess]
      weak: [sheets, duvet, bedding, covers]
    examples:
      - the bed hasn't been made
      - please make my bed
      - the covers are all over the place
      - the duvet is in a heap
      - the sheets are all rumpled
      - the bed looks like someone slept in it
      - the pillows are scattered everywhere
      - I never tidied my bed this morning
      - straighten my sheets please
      - the bedding is a tangle
    goals:
      - {role: bed, state: CLEANED, when: [dirty], why: AI2-THOR makes a bed by cleaning it}

  child_safety:
    description: safety with small children around
    cues:
      strong: [kids, children, child, toddler, baby, little one, childproof, child-proof, babyproof, grandkids, grandchildren,
               grandchild, little nephew, little niece, grandson, granddaughter, toddling, crawling, nipper, tot,
               little boy, little girl, little lad, youngster, youngsters,
               the kids are still up, safe for the kids]
      weak: [safe, safety, dangerous, hurt themselves]
    examples:
      - the kids are still up
      - my toddler is running around the kitchen
      - make the house safe for the children
      - the baby is crawling everywhere
      - my little boy is starting to walk
      - the twins are getting into everything
      - my granddaughter is staying over
      - the nipper is into all the cupboards
      - I'm babysitting my niece tonight
      - the youngsters are playing in the kitchen
      - my son is only two and grabs everything
      - there's a tot running about
      - my four-year-old is in the kitchen with me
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
      - I don't want anyone looking in
      - anyone walking past can see me
      - the people across the street can see everything
      - I'm about to undress
      - I feel exposed with the window like this
      - I'd rather nobody saw in
      - I want to get dressed without being seen
      - I feel like I'm on display
      - the house opposite looks right in
    goals:
      - {role: window_cover, state: CLOSED, why: the blinds drawn}

  leaving_house:
    description: leaving the house for a while
    cues:
      strong: [leaving the house, leave the house, going out, heading out, off to work, going to work, leaving now,
               be back later, out for the day, out for the evening, leaving for, running errands, ready for work,
               leave for work, ready to go out, off out, last one out, last out of, last to leave, empty kitchen,
               empty room, nobody in here]
      weak: [leave, leaving, away]
    examples:
      - I'm heading out now, see you later
      - we're leaving for work
      - I'll be out all day
      - I'm popping to the shops
      - I'm off out, back in a bit
      - I've got my coat on, ready to go
      - I'm nipping out for an hour
      - I'm out the door in five minutes
      - I'm dashing out the door
      - I have to catch the bus
      - I'm off to my mum's for the afternoon
      - nobody will be home this afternoon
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
      - we fly out first thing tomorrow
      - we're off to Spain for a fortnight
      - the suitcases are packed
      - we'll be gone for ten days
      - we leave for the beach on Monday
      - I'm spending a month abroad
      - the house will be empty all week
      - we're heading to the airport
      - our cruise leaves on Saturday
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
      - we need to cut our bills
      - all these things are on with no one using them
      - the meter is spinning like mad
      - why is every light blazing
      - I want to be more eco-friendly
      - let's not run things we're not using
      - our utility costs are through the roof
      - I want to lower our consumption
      - it's a waste leaving all this on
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
      strong: [take a bath, have a bath, run a bath, bath time, bathtime, bubble bath, soak in the tub, long soak,
               a soak, hot soak]
      weak: [bath, tub, soak]
    examples:
      - I'd like to take a bath
      - run me a nice hot bath
      - time for a long soak in the tub
      - I want a long soak
      - I'd love to sink into some hot water
      - I fancy a soak with some bubbles
      - my muscles ache, I want a good soak
      - I want to lie back in hot bubbly water
      - I'm going to lie in the tub for a while
      - a hot soak would be bliss
      - I want to soak my aching feet in the tub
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
      - I need to freshen up
      - I'm all sweaty after my run
      - I'm going to hop in for a quick rinse
      - I feel grimy and need a wash
      - I need to wash my hair
      - I'm heading for a quick wash before work
      - I really need to get clean
      - I need a rinse before work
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
      - my breath is really bad
      - I've got something stuck in my teeth
      - I want to scrub my teeth
      - my mouth feels gross
      - I just ate garlic, I need fresh breath
      - time to do my teeth
      - I want minty fresh breath
      - my gums need attention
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
      - my fingers are all greasy
      - I've just been in the garden, my hands are mucky
      - I've been handling raw chicken
      - my palms are covered in paint
      - I need to get this dirt off my hands
      - I've got flour all over my fingers
      - I just changed a nappy
      - I've just come out of the bathroom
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
      - the roll in the bathroom is empty
      - there's nothing on the holder
      - we've used the last roll
      - there's no bog roll
      - the holder in the loo is bare
      - someone used the last sheet
      - I need a fresh roll in the bathroom
      - we're all out of TP
    goals:
      - {role: toilet_paper, into: toilet_paper_holder, count: 1, why: a roll on the holder}

  watch_tv:
    description: watching television
    cues:
      strong: [watch tv, watch television, watch the news, watch the game, watch the match, watching tv,
               my show, tv show, telly, the game is on, channel, the footy, the football, the rugby, the cricket,
               the big game, the final, a film on the tv]
      weak: [tv, television, show, series, episode]
    examples:
      - I want to watch some TV
      - my favourite show is about to start
      - let's catch the game on telly
      - my programme is on in five minutes
      - the match kicks off soon
      - I want to catch the evening news
      - let's see what's on the box
      - I want to binge my series
      - the final is on tonight
      - I want to flick through the channels
      - Corrie is on at eight
      - I want to catch up on my shows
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
      - I've got a report due tomorrow
      - I need to knuckle down
      - my boss wants this by five
      - I need to log on for a call
      - I'm cramming for finals
      - I have a presentation to prepare
      - I've got a ton of admin to get through
      - I need to catch up on my inbox
      - I have coursework due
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
      - my temples are throbbing
      - the light is making my head throb
      - there's a pounding behind my eyes
      - I feel one of my heads coming on
      - my skull feels like it's splitting
      - I've got a thumping head
      - my head won't stop pounding
      - I need a dark room for my head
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
      - my fingers are numb
      - it's nippy in here
      - I'm frozen to the bone
      - I can't feel my toes
      - it's bitter in this room
      - I've got goosebumps all over
      - I'm chilled right through
      - there's a draught and I'm perishing
      - I need warming up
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
      - I'm melting in here
      - it's like an oven in here
      - I'm dripping with sweat
      - this room is baking
      - I'm burning up in this heat
      - the air in here is so close
      - it's scorching in this room today
      - I'm overheated and sticky
      - I'm so warm I can't think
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
      - I've got nothing clean to wear
      - the hamper is overflowing
      - my work shirts all need a wash
      - there's a pile of dirty socks
      - my gym kit is filthy
      - I'm out of clean underwear
      - the towels need washing
      - I need to get a load on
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
      - the bin is stinking the kitchen out
      - there's no room left in the bin
      - the rubbish is piling up
      - it's bin day tomorrow
      - the garbage is about to overflow
      - the kitchen waste needs to go out
      - I can't fit any more in the trash
      - the kitchen bin is crammed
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
      - the ferns are drooping
      - my basil is looking sad
      - the soil in the pots is bone dry
      - the leaves are going crispy
      - nobody has watered the greenery in days
      - the orchid looks dried out
      - my succulents need a drink
      - the houseplants are flopping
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
      - I'm up, time to face the day
      - the alarm just went off
      - I've just rolled out of bed
      - it's seven, time to get moving
      - another day, let's get going
      - I'm awake at last
      - I need to get up now
      - I've only just opened my eyes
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
      - the puppy's bowl is empty
      - the dog keeps licking his dish
      - the kitten has nothing to drink
      - Rover's bowl is bone dry
      - the dog's tongue is hanging out after his walk
      - the cat's been meowing at her empty dish
      - our pup needs a drink
      - the rabbit's water has run out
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
      - I'm laid up with a bug
      - I feel too awful to get out of bed
      - my daughter is off school with a temperature
      - I've been throwing up all night
      - I'm bedridden with flu
      - I ache all over and feel feverish
      - my husband is poorly in bed
      - I've got a chest infection
      - I'm not well enough to get up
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
      - my nose is streaming
      - I can't stop sniffing
      - the pollen is getting to me
      - I'm all bunged up
      - my nose is dripping
      - I keep having to blow
      - I need a hanky
      - my nose is raw from blowing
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
      - I'm dripping all over the bathroom floor
      - I've just come in from the pool
      - I've just finished in the bath
      - I'm drenched from the rain
      - I'm wet through to the skin
      - I've just washed my hair and it's dripping
      - I'm sopping after my swim
      - I need something to wrap up in after the bath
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
      - the room is dreary when it's lovely outside
      - I want to see the sky
      - it's a beautiful day, I want it bright in here
      - it's such a shame to keep the sun out
      - I want the morning sun to come in
      - the blinds are making it dreary
      - I want some brightness from outside
      - I want to let the lovely weather in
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
      - I want a soft flame glowing
      - some warm flame light would be lovely
      - I want that glow of a wick burning
      - let's have a flame going tonight
      - I want the room lit by candles
      - a tealight would be nice
      - I love the glow of a real flame
      - let's get a wick lit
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
      - it smells like cooking in here
      - the room smells a bit off
      - I want the flat to smell fresh
      - there's a funny odour in here
      - the place smells like wet dog
      - can we freshen the air
      - I'd like the lounge to smell of vanilla
      - this room needs a nice scent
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
      - all the lights just went out
      - the whole street's gone dark
      - we've lost all the electricity
      - the fuse has blown
      - nothing works, the mains is down
      - there's no electric in the house
      - everything just went off at once
      - the lights keep cutting out
      - the storm knocked the electric out
    goals:
      - {role: candle, state: "ON", why: a candle gives light when the power fails}

  find_thing:
    description: looking for a personal thing (hand it over)
    cues:
      strong: [where are my, where's my, where is my, where have my, where did i put my, where the heck, where on earth,
               can't find my, cannot find my, can never find, lost my, misplaced my, find my, looking for my,
               can't leave without my, cannot leave without my, won't leave without my, not without my,
               bring me my, fetch my, hand me my]
      weak: [where, lost, misplaced]
    examples:
      - has anyone seen my glasses
      - I've lost my keys again
      - my phone has vanished
      - I've no idea where I left my wallet
      - I've mislaid my specs
      - has anyone got my keys
      - I need my watch but it's gone
      - I had my bank card a minute ago
      - I've been hunting for my keys for ages
      - my remote has gone missing again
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
      - I need to get my steps in
      - I want to do some reps
      - time to burn some calories
      - I'm doing a home fitness session
      - I want to tone up a bit
      - let's pump some iron
      - I need to get my heart rate up
      - I want to shoot a few baskets
      - I want to practise my swing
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
      - I've knocked a full glass over
      - there's milk dripping off the table
      - the gravy's gone everywhere
      - my wine went flying
      - I've made a wet mess on the floor
      - there's a sticky patch on the floor
      - the juice is all down the cupboard
      - someone tipped their drink over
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
      - I need to scribble a phone number
      - I have to sign a cheque
      - I want to leave a message for my flatmate
      - I must fill out this form
      - I need something to write with
      - let me scrawl this down before I forget
      - I want to write a greetings card
      - I need to take down an address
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
      - my lower back is sore from sitting
      - I've pulled something in my spine
      - this chair is killing my lumbar
      - I've got lumbago from this chair
      - I need more support behind me
      - I've twinged something in my lower spine
      - sitting here is hurting my lower spine
      - my spine aches on this sofa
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
      - I just want to kick back
      - I need some me time
      - I want to chill on the sofa
      - I've had a stressful week
      - let's make it snug in here
      - I want soft lighting for the evening
      - I'm frazzled and need to switch off
      - I want to loaf around tonight
      - time to veg out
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
      - I'm cooking for my girlfriend tonight
      - my wife and I are having a special meal
      - I want to impress my date
      - it's our tenth wedding anniversary
      - I'm planning a surprise meal for my partner
      - just the two of us tonight
      - I want an intimate meal for two
      - I'm popping the question tonight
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
      - we're about to sit down to eat
      - the food is on its way to the table
      - everyone's coming to the table
      - the roast is nearly done
      - we need places laid for the meal
      - we'll be eating in five minutes
      - we need plates out before we eat
      - the family is sitting down to eat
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
      - I've just done the big shop
      - the bags from the store are on the floor
      - I've just come back from the market
      - the food delivery has arrived
      - there's shopping all over the kitchen
      - I picked up a few bits at the shops
      - the online order just came
      - the weekly shop needs sorting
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
      - the bread will go stale out here
      - those tomatoes won't last on the side
      - the eggs have been out all morning
      - that lettuce is going limp on the counter
      - the apples are getting bruised and soft
      - the fish will turn if it's left on the side
      - this food won't keep out of the fridge
      - the potatoes are sprouting
    goals:
      - {role: perishable_food, named: prefer, into: food_storage, when: [not_in_fridge],
         why: "food that would spoil into the fridge, the food named if any"}

  pests:
    description: ants, flies or mice in the kitchen, drawn by food left out
    cues:
      strong: [ants, ant trail, line of ants, flies, fruit flies, mice, mouse droppings, cockroach, cockroaches,
               roaches, bugs everywhere, pests, vermin, wasps]
      weak: [bugs, insects, crawling]
    examples:
      - there are ants all over the counter
      - the fruit flies are back around the bowl
      - I think we've got mice again
      - bugs keep getting at the food on the side
      - something has been nibbling the bread
      - insects are swarming round the worktop
    goals:
      - {role: perishable_food, named: prefer, into: food_storage, when: [not_in_fridge],
         why: "food left out draws pests: into the fridge, the food named if any"}

  hot_water_bottle:
    description: filling a hot-water bottle (water boiled in a kettle)
    cues:
      strong: [hot-water bottle, hot water bottle, hottie, water bottle for bed]
      weak: [bed warmer]
    examples:
      - could you fill my hot-water bottle before bed
      - I need a hottie for my feet tonight
      - my hot water bottle has gone cold
    goals:
      - {role: kettle, state: FILLED, why: a hot-water bottle is filled from a boiled kettle}
      - {role: kettle, state: HOT, why: boiled on the stove}
      - {role: cooking_pot, pick: first, state: FILLED, unless_present: [kettle], why: "with no kettle, a pot of water"}
      - {role: cooking_pot, pick: first, state: HOT, unless_present: [kettle], why: heated on the stove}

  need_light:
    description: too dark to see
    cues:
      strong: [too dark, can't see, cannot see, it's dark, pitch black, dark in here, need some light, lights on,
               dim in here, bit dim, too dim, so dim, barely see, hardly see, getting dark, more light]
      weak: [dark, gloomy]
    examples:
      - it's so dark in here I can't see a thing
      - I need some light
      - I can barely make anything out
      - it's like a cave in here
      - I can't see what I'm doing
      - I keep bumping into things
      - I can hardly make my way around in here
      - the room has gone all murky
      - I need to see where I'm going
      - now the sun's down I can't see much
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
      - the sun is dazzling me
      - the sun is making the screen unreadable
      - the light is hurting my eyes
      - I'm squinting in here
      - the afternoon sun is blazing in
      - the desk lamp is far too harsh
      - it's harsh and glaring in here
      - there's a horrible reflection on the screen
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
      - I can't hear myself think
      - the television is blaring
      - I'm trying to concentrate
      - that racket is driving me mad
      - keep the volume right down
      - I'm on an important phone call
      - can we have some silence
      - the newborn has only just dropped off
      - it's deafening in here
    goals:
      - {role: television, state: "OFF", when: ["on"], why: the television is the noise}
      - {role: computer, state: "OFF", when: ["on"], why: so is a computer}

  valuables:
    description: keeping valuables safe
    cues:
      strong: [valuables, burglar, burglars, break-in, break in, thieves, robbed, lock up my, keep safe, jewellery,
               jewelry, don't trust, house-sitter, house sitter, decorators, workmen, builders, tradesmen,
               gets into everything, get into everything, can't get at, can't get into, get his hands on,
               get her hands on, light-fingered, pockets anything, anywhere near my, hands off my]
      weak: [steal, stolen, safe, secure]
    examples:
      - I'm worried about burglars
      - put my valuables somewhere safe
      - there's been a spate of break-ins nearby
      - a stranger will be in the house today
      - I don't want my rings left lying around
      - I'd hate for my watch to go missing
      - we've got a cleaner coming in
      - my grandmother's necklace is precious
      - there are workers in the house all week
      - I want my passport locked away
      - I don't want anything valuable on show
    goals:
      - {role: valuables, named: prefer, into: safe, state: CLOSED, when: [not_in_safe],
         why: "valuables shut in the safe, the ones named if any"}

  somewhere_to_sit:
    description: a seat to sit or lie on that has things on it
    cues:
      strong: [somewhere to sit, room to sit, curl up in, curl up on, sit on the sofa, sit on the settee, sit on the
               couch, sit in the armchair, buried under, make room on, space on the sofa, nowhere to sit]
      weak: [sit, seat, settle, lie down on, stretch out]
    examples:
      - I want to sit down but the sofa is covered in stuff
      - there's no room on the couch for me
      - I'd like to curl up in the armchair
      - the chair has things piled on it and I need to sit
      - my guests will want to sit on the sofa
      - I want to stretch out on the settee
      - clear me a space to sit
      - the armchair is full of junk and I want to read in it
    goals:
      - {role: seat, named: only, state: EMPTY, why: "the seat named, with nothing on it to sit on"}

  posting_something:
    description: sending a thing by post
    cues:
      strong: [posting it, post it, posting this, mail it, mailing it, send it back, sending it back, parcel, ship it,
               post office, posting back, send it to]
      weak: [post, send, mail, return]
    examples:
      - I need to post this back to my sister
      - can you get this ready to mail
      - I'm sending my brother's watch back to him
      - it has to go in the post tomorrow
      - I'm returning this to the shop by post
      - this needs packing up to send
      - wrap it up, I'm posting it
    goals:
      - {role: portable, named: only, into: box, state: CLOSED, why: "the thing named packed in a box and closed"}

  something_dirty:
    description: something said to be dirty
    cues:
      strong: [filthy, grimy, grubby, mucky, manky, smeared, smeary, smudged, spattered, splattered, streaky,
               fingerprints, toothpaste on the mirror, covered in toothpaste, crusty, caked, needs a clean,
               needs cleaning, needs a wash, could do with a wipe, could do with a clean]
      weak: [dirty, stained, greasy, sticky, gross, messy]
    examples:
      - the mirror is covered in splashes
      - the mug has got tea stains all over it
      - someone has left fingerprints all over the mirror
      - that plate is disgusting
      - the pan is caked in grease
      - the bowl could do with a wash
      - there's dried food stuck to the pot
      - the cloth is filthy
    goals:
      - {role: dirtyable, named: only, state: CLEANED, why: "the thing named, cleaned"}

  going_for_a_run:
    description: going out for a run or a jog (a watch to time it)
    cues:
      strong: [for a jog, go for a run, going for a run, off for a run, going jogging, go jogging, out running,
               time my run, my 5k, my 10k, couch to 5k, park run, parkrun]
      weak: [jog, run, running, jogging, lap, laps]
    examples:
      - I'm heading out for a run
      - time for my morning jog
      - I want to see how fast I can do my lap of the park
      - I'm training for a half marathon, going out now
      - I'm off for a quick run round the block
      - I want to beat my best time today
    goals:
      - {role: timepiece, state: PICKED, why: "a watch to time the run"}

  done_with_something:
    description: something finished with, that is rubbish now
    cues:
      strong: [finished with the paper, done with the paper, finished with yesterday's, old newspaper,
               yesterday's paper, yesterday's newspaper, last week's paper, finished reading the paper, read the paper already]
      weak: [finished with, done with, old, yesterday's]
    examples:
      - I've read today's paper, I don't need it any more
      - that newspaper is from last week
      - I'm done with the paper, it can go
      - nobody wants yesterday's news lying about
      - the old paper is just clutter now
    goals:
      - {role: newspaper, into: garbage_can, why: "an old newspaper is rubbish: it goes in the bin"}
