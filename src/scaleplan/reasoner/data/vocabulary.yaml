# Ordinary English words the offline reasoner knows: verbs, state words, numbers, order words, fillers.
# General household English, not taken from any benchmark's sentences. reasoner/lexicon.py loads and
# checks this file once and holds the mechanism (the Intent enum, number_word).
#
# YAML 1.1 reads a bare on/off/yes/no/true/false as a boolean: write "on", "off", ... in quotes. The
# loader refuses a boolean (or a number) where a word is expected, naming the entry.

# Single-word verbs (lemma and common inflections): intent -> words. An intent is a value of
# lexicon.Intent (put, chill, heat, ..., switch_on, switch_off, make, coffee). A word has one intent.
verbs:
  put: [put, puts, putting, place, places, placing, set, sets, setting, stash, stashes, store, stores, storing, move,
        moves, moving, keep, keeps, transfer, transfers, bring, brings, carry, carries, take, takes, taking, return,
        returns, position, lay, lays, arrange, organize, organise, stack, load, insert, deposit, hang, leave]
  chill: [chill, chills, chilling, cool, cools, refrigerate, refrigerates, freeze]
  heat: [heat, heats, heating, warm, warms, reheat, microwave, microwaves, nuke]
  toast: [toast, toasts, toasting]
  cook: [cook, cooks, cooking, fry, fries, frying, boil, boils, boiling, bake, roast, grill]
  slice: [slice, slices, slicing, cut, cuts, cutting, chop, chops, chopping, dice, dices, dicing, halve, carve, mince]
  wash: [wash, washes, washing, rinse, rinses, clean, cleans, cleaning, scrub, scrubs, wipe, wipes, cleanse, swill,
         swills, sluice]
  trash: [trash, discard, dispose, bin, toss, tosses, scrap, junk]
  open: [open, opens, opening, unlock, uncover]
  close: [close, closes, closing, shut, shuts, lock]
  break: [break, breaks, smash, smashes, shatter, shatters, crack, cracks, destroy]
  fill: [fill, fills, filling, refill, water]
  empty: [empty, empties, emptying, clear, clears, unload, declutter, tidy, tidies]
  switch_on: [ignite, ignites, activate, start]
  pick: [grab, grabs, hold, holds, get, fetch, retrieve, lift, collect, hand, pass, rescue]
  drop: [drop, drops, release]
  throw: [throw, throws, hurl]
  push: [push, pushes, shove]
  pull: [pull, pulls, tug, drag]
  make: [make, makes, ensure]
  switch_off: [deactivate, stop, kill, kills, snuff, douse, extinguish]

# Phrasal verbs: intent -> "verb particle". The particle may come right after the verb or after its
# object ("turn the light off").
phrasal_verbs:
  switch_on: [turn on, turns on, switch on, switches on, power on, flip on, put on, power up, fire up, boot up]
  switch_off: [turn off, turns off, switch off, switches off, power off, shut off, flip off, power down, shut down,
               blow out, put out]
  trash: [throw away, throws away, toss away, tosses away, chuck away, throw out, throws out, toss out, tosses out,
          chuck out, get rid]
  put: [put away]
  pick: [pick up, picks up, take out, fish out]
  wash: [wash up, clean up]
  slice: [cut up, chop up]
  heat: [warm up, heat up]
  fill: [fill up]
  break: [break open]
  drop: [put down, set down]
  close: [close up]
  open: [open up, pull back, draw back]
  empty: [tidy up, clear off, clear out, clear up]

# Verbs that are only ever hosts of a particle (never a verb on their own).
phrasal_only: [turn, turns, switch, switches, power, flip, pick, picks, chuck, fire, boot]

# Prepositions that introduce where an object goes.
destination_words: [in, into, inside, "on", onto, upon, to, at, under, beneath, underneath, beside, near, next, by,
                    within, atop, over]
# Prepositions that introduce where an object comes from (its source, not a goal).
source_words: [from, "off", out]

# Adjectives / participles naming a target state (with "make" and in verbless clauses): goal state ->
# words. A state is a value of scaleplan.task.GoalState; "ON" and "OFF" must be quoted as keys too.
state_words:
  "ON": ["on", lit, running, lighted]
  "OFF": ["off", unlit, dark]
  "OPENED": [open, opened]
  "CLOSED": [closed, shut]
  "CLEANED": [clean, cleaned, washed, rinsed, spotless, sparkling]
  "SLICED": [sliced, cut, chopped, diced]
  "COOKED": [cooked, fried, boiled, toasted]
  "HOT": [hot, warm, heated, boiling]
  "COLD": [cold, chilled, cool, frozen, chilly, icy]
  "BROKEN": [broken, smashed]
  "FILLED": [filled, full]
  "EMPTY": [empty, emptied, bare, cleared]

# Said of how something is ("my phone's switched off", "it's stone cold"), a state wants its opposite.
opposite_states:
  "ON": "OFF"
  "OFF": "ON"
  OPENED: CLOSED
  CLOSED: OPENED
  COLD: HOT
  HOT: COLD

# Words saying something is dirty, in a statement of how things are ("the mug's filthy").
dirt_words: [dirty, filthy, grubby, mucky, manky, grimy, stained, greasy, sticky, smeared, smeary, spattered,
             splattered, splashed, smudged, crusty, gross, disgusting, minging, grotty, covered, caked, encrusted]

# Counts written as words (digits are read by lexicon.number_word).
number_words:
  a: 1
  an: 1
  one: 1
  single: 1
  two: 2
  couple: 2
  pair: 2
  three: 3
  four: 4
  five: 5
  six: 6
  seven: 7
  eight: 8
  nine: 9
  ten: 10
  eleven: 11
  twelve: 12
  dozen: 12

# "all/every/each ..." -> every instance of the matched types.
all_words: [all, every, each, everything, entire, both]
# "any/some ..." of a category -> any matching instance will do.
any_words: [any, some, either, anything, something, a, an, one, another]
# Prepositions that place an object near another, not in/on it.
near_words: [next, beside, near, by, besides, alongside, close]
# What a container holds, as in "a mug of coffee": not objects of their own.
liquids: [coffee, tea, milk, juice, soup, water, liquid]

# Words that refer back to the last object(s).
pronouns: [it, them, they, this, that, these, those, its, one, ones, thing]

# Clause-leading words saying the clause must follow the previous one.
sequential_words: [then, after, afterwards, afterward, next, finally, lastly, later, subsequently, once, before, first,
                   firstly, second, secondly, third, thirdly, last, eventually]
# Words saying clauses may run at the same time.
parallel_words: [parallelly, simultaneously, meanwhile, concurrently, while, whilst, together, parallel, same, time]

# Words that carry no task content.
fillers: [the, a, an, please, kindly, can, could, would, you, robot, robots, i, we, me, us, my, our, your, want, need,
          like, to, go, and, also, too, as, well, just, now, quickly, carefully, some, of, is, are, be, been, being,
          should, must, will, shall, there, here, so, that, which, who, whose, let, lets, let's, do, does, done, sure,
          up, down, properly, nicely, gently, help, thing, things, item, items, object, objects, stuff, all, every,
          each, any, piece, pieces, slice, slices, bit, bits, then, first, after, next, finally, lastly, while, at,
          same, time, with, using, use, by, for, it's, its, room, kitchen, living, bedroom, bathroom, area, house, home,
          re, ve, ll, m, d, s, t, today, tonight, soon, already, still, really, right, afterwards,
          day, days, week, weeks, hour, hours, minute, minutes, morning, evening, afternoon, ago, yesterday,
          tomorrow, weekend, ages, rather, instead, was, were, am, year, years, month, months,
          lol, haha, listen, honestly, basically, literally, ca, wo, he, she, him, her, his, hers, mate]

# Words that open a request without being part of it ("yo, can you ...", "oh, and put ...").
interjections: [ty, thx, tysm, ta, yo, hey, hi, hello, hiya, oi, um, erm, uh, ah, oh, aw, ok, okay, right, so, well, alright]
# Adjectives that do not change the object type.
adjectives: [red, green, yellow, blue, white, black, brown, orange, purple, pink, grey, gray, silver, golden, big,
             small, large, little, tiny, huge, new, old, dirty, clean, fresh, ripe, raw, whole, entire, nearby, nearest,
             closest, left, right, other, second, used, unused, wooden, metal, glass, plastic, ceramic, remaining,
             extra, spare, cold, hot, warm]
