# Requests people make of a helper at home that AI2-THOR cannot express: no robot in this simulator can do
# them, whatever the plan. Read by scaleplan.reasoner.beyond; general knowledge of AI2-THOR 5.0's object
# types and actions, not taken from any benchmark. A clause that asked for nothing the reader could ground
# and says one of these phrases is reported as beyond the simulator (with `why`), not as "not understood".
#
# phrases: lower-case words, matched on word stems in order ("wake me" matches "waking me").
# why:     the reason, in a user's words; it follows "not something these robots can do in AI2-THOR: ".

entries:
  - phrases: [wake me, wake us, wake him, wake her, set an alarm, set the alarm, set my alarm, alarm for, remind me,
              reminder, timer, o'clock]
    why: robots cannot keep time in the simulator (an AlarmClock there is an object, not a working clock), so they
      cannot set alarms, remind or wake anyone
  - phrases: [charge, charging, charger, plug in, plug it in, battery, batteries]
    why: batteries and charging are not modelled; a phone or laptop can only be switched on or off
  - phrases: [order a, order some, call my, ring my, phone my, text my, email, book a, buy, shopping, pay the]
    why: robots here act only on the objects in the room; they cannot phone, message, order or buy anything
  - phrases: [play music, play some music, put some music, the music, volume, radio, podcast]
    why: there is no sound in the simulator; a television can only be switched on or off
  - phrases: [heating, thermostat, air conditioning, aircon, radiator, the fan]
    why: the floor plans have no heating, fan or air conditioning to set
  - phrases: [vacuum, hoover, mop the floor, sweep the floor, sweep up, dust the, dusting]
    why: floors and dust are not modelled; only objects that can get dirty (dishes, mirrors, cloths) can be cleaned
  - phrases: [front door, answer the door, the doorbell, lock the door, lock up]
    why: the floor plans are single rooms with no front door to answer or lock
  - phrases: [walk the dog, feed the baby, change the baby, bath the baby, the laundry machine, washing machine,
              tumble dryer, iron my, ironing, fold the]
    why: people, pets, clothes and laundry machines are not objects robots can act on in AI2-THOR
