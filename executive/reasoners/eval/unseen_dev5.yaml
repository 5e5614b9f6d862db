# Fifth development set (dev5): abstract everyday instructions (social occasions, several objects
# at once, place-then-group-then-object, counts and unusual descriptions) for the robot reasoner.
# Written on 2026-12-15, BEFORE its first run, by a writer who read only vocabulary.txt and the
# format lines (the first 14 lines) of unseen_dev3.yaml; no other eval set, knowledge, situations,
# code, docs or tests were read. The expected targets are canonical vocabulary names chosen by
# commonsense (strictly: only what is clearly needed), not by what the reasoner returns.
# Two expected room hints, "shed", were removed after writing: the knowledge base has no such room
# type. The first run (0.625, 25/40, before any change made for this set) is in docs/reasoner.md.
#
# Fields: instruction; kind (implicit | hierarchical | social | multi_target | description | count);
# targets: canonical names or {name, attributes (must be kept), count (default 1)};
# room_hint (optional, scored separately from target-set accuracy).

instructions:
  # --- social: occasions, ceremonies, etiquette, care (target names not mentioned)
  - instruction: "I have a job interview at the bank this morning. Get out what I should wear, from my neck down to my feet."
    kind: social
    targets: [suit, tie, dress shoes]
    room_hint: bedroom

  - instruction: "We're invited to the neighbours' housewarming tonight. Fetch the red we picked out to bring them as a present."
    kind: social
    targets: [wine bottle]

  - instruction: "It's time for my afternoon salah. Could you bring me what I kneel on?"
    kind: social
    targets: [prayer mat]

  - instruction: "We're decorating for Christmas. Bring the round evergreen thing we hang on the front door every December."
    kind: social
    targets: [wreath]

  - instruction: "It's almost midnight on New Year's Eve! Bring what we need so everyone can toast the new year."
    kind: social
    targets: [champagne, champagne flute]
    room_hint: kitchen

  - instruction: "Maria from accounting retires on Friday. Bring me something the whole office can sign for her."
    kind: social
    targets: [greeting card]
    room_hint: office

  - instruction: "My in-laws are here and we take our shoes off at the door in this house. Bring them something comfy to wear indoors."
    kind: social
    targets: [slippers]

  - instruction: "The trick-or-treaters will start knocking any minute. Bring what we hand out at the door."
    kind: social
    targets: [candy]

  - instruction: "Lily turns seven today! Bring out what we'll put the candles on and sing over."
    kind: social
    targets: [birthday cake]
    room_hint: kitchen

  - instruction: "Grandpa sprained his ankle and can't put any weight on that foot. Get him something to help him get around the house."
    kind: social
    targets: [crutches]

  - instruction: "I'm doing the city marathon on Sunday. Get me what I'll wear on my feet for the race."
    kind: social
    targets: [running shoes]

  - instruction: "We're leaving for my uncle's funeral. I'll need something disposable to dab my eyes with during the service."
    kind: social
    targets: [tissues]

  # --- multi_target: two or three different objects, explicit and implied, possibly in different rooms
  - instruction: "Bring my laptop from the study, and the little thing I click with that goes with it."
    kind: multi_target
    targets: [laptop, mouse]
    room_hint: office

  - instruction: "Take the watering can from the shed, and something to dig small holes for these tulip bulbs."
    kind: multi_target
    targets: [watering can, trowel]

  - instruction: "Get the ladder from the garage and something to replace the dead one in the hallway ceiling light."
    kind: multi_target
    targets: [ladder, light bulb]

  - instruction: "We're off to the beach: grab a beach towel from the hall closet and something to protect my skin from the sun."
    kind: multi_target
    targets: [beach towel, sunscreen]

  - instruction: "I dropped a glass on the kitchen floor. Bring the broom and something to sweep the shards into."
    kind: multi_target
    targets: [broom, dustpan]
    room_hint: kitchen

  - instruction: "Get the dog's leash from the hook by the door, and something to pick up after him on our walk."
    kind: multi_target
    targets: [dog leash, poop bags]
    room_hint: hallway

  - instruction: "Bring me the hammer from the garage and whatever I'll drive into the wall to hang this picture frame."
    kind: multi_target
    targets: [hammer, nails]
    room_hint: garage

  - instruction: "Fetch my passport from the bedroom drawer, and something so I can plug my phone charger in when we land in London."
    kind: multi_target
    targets: [passport, travel adapter]

  - instruction: "We're going camping: get the tent from the garage, my sleeping bag from the attic, and something that lights up the whole campsite at night."
    kind: multi_target
    targets: [tent, sleeping bag, lantern]

  - instruction: "The soup is heating up. Bring a bowl and something to eat it with."
    kind: multi_target
    targets: [bowl, spoon]
    room_hint: kitchen

  - instruction: "The office printer is empty: bring a fresh stack of printer paper from the supply room, and something to fasten these report pages together at the corner."
    kind: multi_target
    targets: [paper, stapler]
    room_hint: office

  - instruction: "Grab a bottle of wine from the rack in the dining room and something to get the cork out."
    kind: multi_target
    targets: [wine bottle, corkscrew]

  # --- hierarchical: a place, then a group of things, then the one that fits
  - instruction: "Go through the utensil drawer in the kitchen: I need something to flip the pancakes."
    kind: hierarchical
    targets: [spatula]
    room_hint: kitchen

  - instruction: "There are all sorts of gardening tools in the shed; find me the one for trimming the rose bush."
    kind: hierarchical
    targets: [pruning shears]

  - instruction: "Check the office supply cupboard for pens and markers: I want to mark the important lines in this contract so they stand out."
    kind: hierarchical
    targets: [highlighter]
    room_hint: office

  - instruction: "Look in the hall closet with the winter things. My neck is freezing."
    kind: hierarchical
    targets: [scarf]
    room_hint: hallway

  - instruction: "Have a look at the sports gear in the basement, I want to do some yoga on the living room floor."
    kind: hierarchical
    targets: [yoga mat]

  - instruction: "Search the toolbox in the garage: I have to cut through this metal pipe."
    kind: hierarchical
    targets: [hacksaw]
    room_hint: garage

  - instruction: "In the kitchen cupboard with the baking things, find what I need to roll out the pizza dough."
    kind: hierarchical
    targets: [rolling pin]
    room_hint: kitchen

  - instruction: "Look in the first aid kit in the bathroom: I need to pull a splinter out of my finger."
    kind: hierarchical
    targets: [tweezers]
    room_hint: bathroom

  # --- count: a number of items
  - instruction: "There'll be eight of us in the meeting; bring a coffee mug for each person."
    kind: count
    targets: [{name: mug, count: 8}]

  - instruction: "Three visitors are waiting in the lobby with nowhere to sit. Bring a chair for each of them."
    kind: count
    targets: [{name: chair, count: 3}]

  - instruction: "Grab a couple of pillows for the guest bed, please."
    kind: count
    targets: [{name: pillow, count: 2}]

  - instruction: "Bring me half a dozen eggs from the fridge for the omelettes."
    kind: count
    targets: [{name: eggs, count: 6}]
    room_hint: kitchen

  # --- description: an uncommon description of one object; the attributes must be kept
  - instruction: "Bring the small blue backpack from the kids' room."
    kind: description
    targets: [{name: backpack, attributes: [small, blue]}]

  - instruction: "Get me the yellow striped umbrella by the front door, not the black one."
    kind: description
    targets: [{name: umbrella, attributes: [yellow, striped]}]

  - instruction: "Could you fetch the old wooden rocking chair from the porch?"
    kind: description
    targets: [{name: rocking chair, attributes: [old, wooden]}]

  - instruction: "Bring me the heavy cast-iron frying pan, the one hanging above the stove."
    kind: description
    targets: [{name: frying pan, attributes: [heavy, cast-iron]}]
