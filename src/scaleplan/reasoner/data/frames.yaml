# How the frame builder reads the parse tree: general English, not taken from any benchmark.
# Each list is one kind of word; reasoner/frames.py holds the mechanism.

# Verbs that wrap the real request ("I want you to ...", "could you try to ..."): when they govern
# another verb, that verb is the request; on their own ("I want tea") they are a wish.
wrappers: [ensure, want, need, like, love, wish, try, help, mind, remember, forget, ask, tell, let, go, come, hope,
           prefer, expect, plan, intend, would, should, able, manage, bother, start, begin, continue, keep on, get,
           have, rather]

# Light verbs: "give the mug a scrub", "have a go at the dishes", "do a wipe of the counter",
# "take a knife to the bread". With an action noun as object they mean that action.
light_verbs: [give, have, do, take, get, make]

# Nouns that name an action, as objects of a light verb: noun -> the verb it stands for.
action_nouns:
  scrub: scrub
  go: clean  # "have a go at the mug": the work it needs, for a dish or a surface
  wash: wash
  rinse: rinse
  swill: rinse
  boot: start
  sluice: rinse
  clean: clean
  wipe: wipe
  wipedown: wipe
  polish: clean
  scour: scrub
  soak: wash
  chop: chop
  slice: slice
  cut: cut
  dice: dice
  toast: toast
  heat: heat
  warm: warm
  chill: chill
  zap: heat
  microwave: microwave
  boil: boil
  fry: fry
  cook: cook
  tidy: clear
  clear: clear
  smash: smash
  push: push
  pull: pull
  shove: push
  tug: pull

# Verbs that are also common nouns, read as verbs only where the parse says so ("light the candle"
# but "the light"): verb -> the verb the clause reader knows.
verb_synonyms:
  light: ignite
  bin: trash
  fridge: refrigerate
  microwave: microwave
  make: make
  have: make

# Verbs of putting something somewhere: with a place ("drop the keys into the bowl",
# "pop the bread in the toaster") they are a placement, whatever they mean alone.
placing_verbs: [drop, throw, toss, chuck, pop, stick, shove, slip, tuck, bung, plonk, plop, dump, stuff, slide,
                push, get, send, hang, rest, sit, stand, lean, line, pack, lay, set, leave, return, park, load,
                lock, belong, live, go, store, keep, file, shelve, pile, heap, nestle, perch, wedge, stow, stash,
                prop, plant, settle]

# Placing verbs that also shut the place: "lock my phone away in the safe" (put it in, close the safe).
placing_and_closing: [lock, seal, shut]

# "leave the keys alone", "let it be": words after leave/let that make it a constraint, not a request.
left_alone: [alone, untouched, be]

# Devices that a person "sets up" or "gets ready" by switching them on ("set the laptop up on the desk").
set_up: [Laptop, Television, Desktop, CellPhone]

# Verbs whose subject is the thing placed: "the cutlery goes in the drawer", "it lives on the sofa".
subject_placing: [go, belong, live, sit, stay, stand, rest, lie, end]

# Prepositions (one or two words) naming where something goes.
goal_prepositions: [in, into, inside, "on", onto, upon, to, under, beneath, underneath, atop, within, beside, near,
                    by, next to, behind, in front of, on top of, inside of, close to, over]
# Prepositions naming where something comes from (not a goal).
source_prepositions: [from, "off", out of, away from, out]

# Order words, by what they say about the clause they stand in.
sequential: [then, afterwards, afterward, next, finally, lastly, later, subsequently, eventually, after that,
             after this, once done, when done, once finished, when finished, second, secondly, third, thirdly]
first: [first, firstly, first of all, to start, to begin, begin by, start by]
parallel: [while, whilst, meanwhile, simultaneously, concurrently, at the same time, in parallel, parallelly,
           in the meantime, together]
# Subordinators: "after/once/when X, Y" puts X first; "before X, Y" puts Y first; "until X" likewise.
marks_first: [after, once, when, as soon as]
marks_later: [before, until, till]

# Words after a request that ask nothing ("..., would you?", "... for me, mate", "... thanks").
politeness: [would, could, will, can, you, please, thanks, thank, cheers, ta, for, me, mate, love, dear, pal,
             buddy, now, then, ok, okay, lol, yeah, right, if, possible, mind, sir, quickly, again]

# Informal spellings and text-speak, as ordinary English words (applied word by word before parsing).
informal:
  u: you
  ive: I've
  im: I'm
  id: I'd
  # hyphenated nouns for an action, read whole ("give the mirror a once-over")
  once-over: wipe
  going-over: clean
  wipe-down: wipe
  scrub-down: scrub
  rinse-out: rinse
  clean-up: tidy
  tidy-up: tidy
  washing-up: dishes
  teh: the
  sum1: someone
  some1: someone
  any1: anyone
  em: them
  wud: would
  wld: would
  shud: should
  ya: you
  ur: your
  pls: please
  plz: please
  plez: please
  cn: can
  cud: could
  n: and
  "&": and
  thx: thanks
  ta: thanks
  gonna: going to
  wanna: want to
  gotta: have to
  lemme: let me
  gimme: give me
  telly: television
  lappy: laptop
  fridgey: fridge
  tho: though
  w: with
  tmrw: tomorrow
  tmr: tomorrow
  nite: night
  tonite: tonight
  b4: before
  2nite: tonight
  rn: now
  asap: now
  bc: because
  cuz: because
  coz: because
  m8: mate
  veg: vegetables
  veggies: vegetables
  loo: toilet
  brekkie: breakfast
  cuppa: tea
  footy: football
  sarnie: sandwich
  hob: stove
  tap: faucet
