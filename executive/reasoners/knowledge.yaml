# Commonsense knowledge base of the embedded reasoner.
#
# rooms: room types the reasoner can hint at and label (aliases are matched in instructions; the
#   description is embedded for label_room).
# contexts: needs, situations and activities, each mapping to the objects it calls for.
#   cues:      words that evoke the context outright (matched on singularised words, outside
#              object names: "fire" in "fire hydrant" is not a cue).
#   phrases:   paraphrases embedded with MiniLM; unseen phrasings are matched to these.
#   objects:   name (a canonical name from vocabulary.txt), is_a (the generic nouns it refines:
#              "shoes" + rain -> rain boots), attributes (what tells it from look-alikes), avoid
#              (look-alikes), wear (clothing-like), default (false: only reached by refinement).
#   room_hint: the room type to search first, if the context implies one.
#   categories: collective nouns the context expands ("tools" -> hammer, wrench, ...).
rooms:
  kitchen: {aliases: [kitchenette], description: "a kitchen with a stove, an oven, a refrigerator, a sink, a microwave, pots, pans, plates and cups"}
  living room: {aliases: [lounge, sitting room, family room, den], description: "a living room with a sofa, an armchair, a coffee table, a television, a rug and a lamp"}
  bedroom: {aliases: [master bedroom, guest room, guest bedroom], description: "a bedroom with a bed, pillows, a blanket, a wardrobe, a dresser and a nightstand"}
  bathroom: {aliases: [restroom, washroom, toilet room, powder room], description: "a bathroom with a toilet, a sink, a shower, a bathtub, towels, a toothbrush and shampoo"}
  garage: {aliases: [carport], description: "a garage with a car, a workbench, tools, a toolbox, a ladder, a bicycle and storage shelves"}
  office: {aliases: [study, home office, workspace], description: "an office with a desk, an office chair, a computer, a monitor, a printer, books and papers"}
  dining room: {aliases: [dining area], description: "a dining room with a dining table, chairs, plates, glasses, a tablecloth and a cabinet"}
  laundry room: {aliases: [utility room, laundry], description: "a laundry room with a washing machine, a dryer, a laundry basket, detergent and an ironing board"}
  basement: {aliases: [cellar], description: "a basement with a boiler, a water heater, storage boxes, shelves and old furniture"}
  attic: {aliases: [loft], description: "an attic with old boxes, trunks, suitcases, dusty furniture and stored decorations"}
  hallway: {aliases: [corridor, hall, entrance, entryway, foyer], description: "a hallway with a coat rack, a shoe rack, a door, a mirror and an umbrella stand"}
  closet: {aliases: [wardrobe room, walk-in closet], description: "a closet with clothes on hangers, coats, shoes, hats and boxes"}
  pantry: {aliases: [larder], description: "a pantry with shelves of food, cans, jars, cereal, flour and rice"}
  nursery: {aliases: [kids room, children's room, playroom], description: "a nursery with a crib, toys, a changing table, stuffed animals and a rocking chair"}
  gym: {aliases: [fitness room, home gym, workout room], description: "a gym with dumbbells, a treadmill, a yoga mat, an exercise bike and a bench"}
  workshop: {aliases: [shop, tool shed], description: "a workshop with a workbench, power tools, saws, clamps and wood"}
  garden: {aliases: [yard, backyard, front yard, lawn], description: "a garden with plants, flowers, a lawn, a hose, a watering can and a rake"}
  patio: {aliases: [porch, deck, terrace, veranda], description: "a patio with outdoor chairs, a table, a grill, plants and a parasol"}
  balcony: {aliases: [], description: "a balcony with a small table, chairs, potted plants and a railing"}
  storage room: {aliases: [storeroom, store room, storage], description: "a storage room with boxes, shelves, crates and spare furniture"}
  warehouse: {aliases: [depot, loading dock], description: "a warehouse with pallets, shelving racks, boxes, a forklift and a conveyor belt"}
  parking lot: {aliases: [car park, parking area, parking garage], description: "a parking lot with cars, parking spaces, lamp posts and traffic cones"}
  lobby: {aliases: [reception, reception area, waiting room], description: "a lobby with a reception desk, chairs, plants and an elevator"}
  classroom: {aliases: [lecture room, lecture hall], description: "a classroom with desks, chairs, a whiteboard, a projector and books"}
  conference room: {aliases: [meeting room, boardroom], description: "a conference room with a long table, chairs, a projector screen and a whiteboard"}

contexts:
  - name: rain
    cues: [rain, raining, rainy, drizzle, drizzling, downpour, rainstorm, wet weather]
    phrases:
      - "the weather report says it will rain today"
      - "it is raining outside"
      - "a rainy day is expected"
      - "heavy rain and wet weather forecast"
      - "getting ready to go out in the rain"
    objects:
      - {name: umbrella, is_a: [umbrella]}
      - {name: rain jacket, is_a: [jacket, coat, outerwear], attributes: [waterproof], avoid: [blazer, leather jacket, suit], wear: true}
      - {name: rain boots, is_a: [shoes, boots, footwear], attributes: [waterproof, rubber], avoid: [sneakers, sandals, slippers], wear: true}
      - {name: rain hat, is_a: [hat], attributes: [waterproof], wear: true, default: false}

  - name: cold weather
    cues: [snow, snowing, snowy, snowstorm, blizzard, freezing, frost, icy, winter]
    phrases:
      - "it is snowing outside"
      - "the forecast says freezing temperatures"
      - "it is very cold out today"
      - "a blizzard is coming"
      - "dressing warmly for the winter cold"
    objects:
      - {name: winter coat, is_a: [jacket, coat, outerwear], attributes: [warm, insulated], avoid: [rain jacket, blazer, windbreaker], wear: true}
      - {name: scarf, is_a: [scarf], attributes: [warm], wear: true}
      - {name: winter gloves, is_a: [gloves], attributes: [warm], avoid: [rubber gloves, gardening gloves], wear: true}
      - {name: snow boots, is_a: [shoes, boots, footwear], attributes: [warm, insulated], avoid: [sneakers, sandals], wear: true, default: false}
      - {name: beanie, is_a: [hat], attributes: [wool, warm], wear: true, default: false}

  - name: hot sunny weather
    cues: [sunny, heatwave, heat wave, sunshine, scorching]
    phrases:
      - "it is a hot sunny day"
      - "the sun is very strong today"
      - "a heatwave is forecast"
      - "going out in the bright summer sun"
    objects:
      - {name: sunglasses, is_a: [glasses, eyeglasses], wear: true}
      - {name: sun hat, is_a: [hat], attributes: [wide-brimmed], wear: true}
      - {name: sunscreen, is_a: [lotion, cream]}
      - {name: sandals, is_a: [shoes, footwear], wear: true, default: false}

  - name: beach
    cues: [beach, seaside, seashore]
    phrases:
      - "we are going to the beach"
      - "a day at the seaside"
      - "spending the afternoon on the sand by the sea"
      - "lying in the sun by the ocean"
    objects:
      - {name: swimsuit, is_a: [clothes, outfit], wear: true}
      - {name: beach towel, is_a: [towel], avoid: [hand towel, dish towel]}
      - {name: sunscreen, is_a: [lotion, cream]}
      - {name: flip flops, is_a: [shoes, footwear, sandals], wear: true, default: false}
      - {name: beach bag, is_a: [bag], default: false}

  - name: swimming pool
    cues: [swim, swimming, pool]
    phrases:
      - "going for a swim at the pool"
      - "swimming laps in the pool"
      - "a swimming lesson this afternoon"
    objects:
      - {name: swimsuit, is_a: [clothes, outfit], wear: true}
      - {name: swimming goggles, is_a: [goggles, glasses], wear: true}
      - {name: towel, is_a: [towel]}

  - name: black-tie event
    cues: [black-tie, black tie, gala, formal, tuxedo]
    phrases:
      - "attending a black-tie party tonight"
      - "a formal gala dinner"
      - "an elegant formal event where you must dress up"
      - "the dress code is black tie"
      - "going to a fancy ceremony"
    objects:
      - {name: suit, is_a: [jacket, coat, outfit, clothes], attributes: [formal, black], avoid: [hoodie, t-shirt, rain jacket], wear: true}
      - {name: dress shoes, is_a: [shoes, footwear], attributes: [formal, leather, polished], avoid: [sneakers, sandals, rain boots], wear: true}
      - {name: bow tie, is_a: [tie], attributes: [formal], wear: true}
      - {name: dress shirt, is_a: [shirt], attributes: [formal, white], wear: true, default: false}

  - name: job interview
    cues: [interview]
    phrases:
      - "going to a job interview"
      - "an important business meeting with clients"
      - "looking professional for work"
    objects:
      - {name: suit, is_a: [jacket, coat, outfit, clothes], attributes: [formal], avoid: [hoodie, t-shirt], wear: true}
      - {name: tie, is_a: [tie], attributes: [formal], wear: true}
      - {name: dress shoes, is_a: [shoes, footwear], attributes: [formal, leather], avoid: [sneakers], wear: true}

  - name: gardening
    cues: [gardening, weeding, weeds, planting]
    phrases:
      - "working in the garden"
      - "planting flowers and pulling weeds"
      - "the plants in the flower bed need care"
      - "repotting some seedlings"
    objects:
      - {name: gardening gloves, is_a: [gloves], avoid: [winter gloves, rubber gloves], wear: true}
      - {name: trowel, is_a: [shovel, spade, tool]}
      - {name: watering can, is_a: [can, watering]}
    room_hint: garden

  - name: lawn mowing
    cues: [mow, mowing, overgrown lawn]
    phrases:
      - "the grass is too long"
      - "it is time to mow the lawn"
      - "cutting the grass in the yard"
    objects:
      - {name: lawn mower, is_a: [mower, machine]}
    room_hint: garden

  - name: fallen leaves
    cues: [fallen leaves, autumn leaves, raking]
    phrases:
      - "the yard is covered in fallen leaves"
      - "leaves everywhere on the lawn in autumn"
      - "clearing the leaves off the grass"
    objects:
      - {name: rake, is_a: [tool]}
    room_hint: garden

  - name: cooking
    cues: [cook, cooking, fry, frying, omelette, stir-fry, saute]
    phrases:
      - "cooking dinner on the stove"
      - "frying some eggs for lunch"
      - "preparing a meal in the kitchen"
      - "chopping vegetables and frying them"
    objects:
      - {name: frying pan, is_a: [pan, pot]}
      - {name: spatula, is_a: [utensil]}
      - {name: cutting board, is_a: [board]}
      - {name: chef's knife, is_a: [knife], default: false}
      - {name: oven mitt, is_a: [gloves, mitt], default: false}
    room_hint: kitchen

  - name: baking
    cues: [bake, baking, cake batter, dough, muffins]
    phrases:
      - "baking a cake in the oven"
      - "making cookies from scratch"
      - "mixing dough for bread"
    objects:
      - {name: mixing bowl, is_a: [bowl]}
      - {name: whisk, is_a: [utensil]}
      - {name: baking tray, is_a: [tray, sheet, pan]}
      - {name: oven mitt, is_a: [gloves, mitt], default: false}
      - {name: rolling pin, is_a: [pin], default: false}
    room_hint: kitchen

  - name: morning coffee
    cues: [coffee, espresso, latte, cappuccino]
    phrases:
      - "I need my morning coffee"
      - "making a fresh cup of coffee"
      - "brewing coffee to wake up"
    objects:
      - {name: coffee maker, is_a: [machine]}
      - {name: mug, is_a: [cup, mug]}
    room_hint: kitchen

  - name: tea time
    cues: [tea, teatime]
    phrases:
      - "let's have a cup of tea"
      - "boiling water to brew some tea"
      - "afternoon tea"
    objects:
      - {name: kettle, is_a: [kettle]}
      - {name: teacup, is_a: [cup, mug]}
    room_hint: kitchen

  - name: garage tools
    cues: [tools, toolkit, hand tools, repair, repairs, fix, fixing]
    categories: [tools, tool, hand tools, toolkit]
    phrases:
      - "check the garage for tools"
      - "something in the house needs repairing"
      - "doing some repairs around the house"
      - "fixing a broken shelf"
    objects:
      - {name: hammer, is_a: [tool]}
      - {name: wrench, is_a: [tool, spanner]}
      - {name: screwdriver, is_a: [tool]}
      - {name: measuring tape, is_a: [tool, tape]}
    room_hint: garage

  - name: measuring round objects
    cues: [perimeter, circumference, girth]
    phrases:
      - "measure the perimeter of a pipe"
      - "measure the circumference of a round column"
      - "measure around the waist"
      - "how long is the curved edge"
    objects:
      - {name: measuring tape, is_a: [tool, tape, ruler], attributes: [flexible], avoid: [ruler, yardstick]}

  - name: drawing straight lines
    cues: [straight line]
    phrases:
      - "draw a straight line on the paper"
      - "rule a neat line across the page"
    objects:
      - {name: ruler, is_a: [tool], avoid: [measuring tape]}
      - {name: pencil, is_a: [pen]}

  - name: hanging a picture
    cues: [hang a picture, hang the painting, hang a frame]
    phrases:
      - "hang a picture on the wall"
      - "put up a painting in the living room"
      - "mount a photo frame on the wall"
    objects:
      - {name: hammer, is_a: [tool]}
      - {name: nails, is_a: [nail]}

  - name: loose bolt
    cues: [bolt, bolts, nut, loose nut]
    phrases:
      - "tighten a loose bolt"
      - "the nut on the bike wheel is loose"
      - "undo the bolts on the bracket"
    objects:
      - {name: wrench, is_a: [tool, spanner]}

  - name: first aid
    cues: [injury, injured, bleeding, wound, hurt, first aid, sprain, scraped]
    phrases:
      - "someone got hurt and is bleeding"
      - "he cut his finger badly"
      - "there has been an accident and a person is injured"
      - "treat a small wound"
    objects:
      - {name: first aid kit, is_a: [kit, medical supplies, bandage]}

  - name: fire
    cues: [fire, flames, burning, smoke]
    phrases:
      - "there is a fire in the kitchen"
      - "something is burning and there is smoke"
      - "flames are coming from the stove"
      - "put out the blaze"
    objects:
      - {name: fire extinguisher, is_a: [extinguisher], attributes: [red], avoid: [fire hydrant, trash bin]}

  - name: bedtime
    cues: [sleep, sleepy, bedtime, nap, tired, asleep]
    phrases:
      - "it is time to go to bed"
      - "I am tired and want to sleep"
      - "taking a nap on the couch"
      - "getting ready for bed at night"
    objects:
      - {name: pillow, is_a: [cushion]}
      - {name: blanket, is_a: [cover, duvet]}
      - {name: pajamas, is_a: [clothes, outfit], wear: true, default: false}
    room_hint: bedroom

  - name: workout
    cues: [workout, exercise, fitness, training, lift weights]
    phrases:
      - "time for a workout"
      - "doing some exercise at home"
      - "going to the gym to train"
      - "strength training session"
    objects:
      - {name: dumbbells, is_a: [weights]}
      - {name: yoga mat, is_a: [mat]}
      - {name: water bottle, is_a: [bottle]}
      - {name: running shoes, is_a: [shoes, footwear, sneakers], wear: true, default: false}

  - name: yoga
    cues: [yoga, meditate, meditation, stretching]
    phrases:
      - "doing yoga in the morning"
      - "a quiet meditation session"
      - "stretching on the floor"
    objects:
      - {name: yoga mat, is_a: [mat]}

  - name: running
    cues: [running, jog, jogging, marathon]
    phrases:
      - "going for a run in the park"
      - "a morning jog"
      - "training for a marathon"
    objects:
      - {name: running shoes, is_a: [shoes, footwear, sneakers], avoid: [dress shoes, slippers], wear: true}
      - {name: water bottle, is_a: [bottle]}

  - name: sweeping
    cues: [sweep, sweeping, crumbs, dusty floor]
    phrases:
      - "sweep the floor"
      - "there are crumbs all over the floor"
      - "the floor is dusty and dirty"
    objects:
      - {name: broom, is_a: [brush]}
      - {name: dustpan, is_a: [pan]}

  - name: mopping
    cues: [mop, mopping, sticky floor, muddy floor]
    phrases:
      - "mop the kitchen floor"
      - "the floor is sticky and muddy"
      - "wash the tiles"
    objects:
      - {name: mop, is_a: [mop]}
      - {name: bucket, is_a: [bucket]}

  - name: spill
    cues: [spill, spilled, spilt, leaked juice]
    phrases:
      - "I spilled my drink on the table"
      - "someone knocked over a glass of milk"
      - "wipe up the mess on the counter"
    objects:
      - {name: paper towels, is_a: [towel, paper]}

  - name: vacuuming
    cues: [vacuum, hoover, vacuuming]
    phrases:
      - "vacuum the carpet"
      - "there is pet hair all over the rug"
    objects:
      - {name: vacuum cleaner, is_a: [machine, cleaner]}

  - name: washing dishes
    cues: [dishes, washing up, dirty plates]
    phrases:
      - "wash the dirty dishes"
      - "the sink is full of dirty plates"
      - "do the washing up after dinner"
    objects:
      - {name: dish soap, is_a: [soap, detergent]}
      - {name: sponge, is_a: [sponge]}
    room_hint: kitchen

  - name: reading
    cues: [read, reading, novel, bookworm]
    phrases:
      - "I want to read for a while"
      - "curl up with a good novel"
      - "reading before bed"
    objects:
      - {name: book, is_a: [book]}
      - {name: reading glasses, is_a: [glasses, eyeglasses], wear: true}

  - name: homework
    cues: [homework, study, studying, exam, notes]
    phrases:
      - "doing homework after school"
      - "studying for an exam"
      - "taking notes in class"
    objects:
      - {name: notebook, is_a: [book]}
      - {name: pen, is_a: [pen, pencil]}

  - name: video call
    cues: [video call, zoom, conference call, online meeting, remote work]
    phrases:
      - "joining a video call with the team"
      - "working from home today"
      - "an online meeting in five minutes"
    objects:
      - {name: laptop, is_a: [computer]}
      - {name: headphones, is_a: [headset]}

  - name: presentation
    cues: [presentation, slides, slideshow, lecture]
    phrases:
      - "giving a presentation to the group"
      - "showing slides in the meeting room"
    objects:
      - {name: projector, is_a: [machine]}
      - {name: laptop, is_a: [computer]}

  - name: printing
    cues: [print, printing, printout, hard copy]
    phrases:
      - "print out the report"
      - "I need a paper copy of this document"
    objects:
      - {name: printer, is_a: [machine]}
      - {name: paper, is_a: [paper]}
    room_hint: office

  - name: birthday party
    cues: [birthday, party, celebration, celebrate]
    phrases:
      - "it is my friend's birthday today"
      - "throwing a birthday party for the kids"
      - "celebrate a birthday with friends"
    objects:
      - {name: birthday cake, is_a: [cake]}
      - {name: balloon, is_a: [decoration, decorations]}
      - {name: party hat, is_a: [hat], wear: true, default: false}

  - name: picnic
    cues: [picnic]
    phrases:
      - "having a picnic in the park"
      - "eating lunch outside on the grass"
    objects:
      - {name: picnic basket, is_a: [basket]}
      - {name: picnic blanket, is_a: [blanket]}

  - name: camping
    cues: [camping, camp, campsite, tent]
    phrases:
      - "going camping in the woods this weekend"
      - "spending the night outdoors at a campsite"
      - "sleeping under the stars in the forest"
    objects:
      - {name: tent, is_a: [shelter]}
      - {name: sleeping bag, is_a: [bag, blanket]}
      - {name: flashlight, is_a: [light, lamp]}
      - {name: lantern, is_a: [light, lamp], default: false}

  - name: power outage
    cues: [power outage, blackout, power cut, no electricity, lights went out]
    phrases:
      - "the power just went out"
      - "there is a blackout and it is dark"
      - "the electricity is off and I cannot see"
    objects:
      - {name: flashlight, is_a: [light, lamp, torch]}

  - name: sickness
    cues: [sick, flu, fever, cold symptoms, illness, ill, sneezing, cough]
    phrases:
      - "I feel sick with a fever"
      - "he caught the flu"
      - "she is coughing and sneezing"
      - "not feeling well today"
    objects:
      - {name: thermometer, is_a: [thermometer]}
      - {name: tissues, is_a: [tissue, paper]}
      - {name: medicine, is_a: [pills, medication]}

  - name: headache
    cues: [headache, migraine, pain, aches]
    phrases:
      - "I have a terrible headache"
      - "my head hurts"
      - "a pounding migraine"
    objects:
      - {name: medicine, is_a: [pills, medication]}

  - name: dog walk
    cues: [walk the dog, dog walk, walkies]
    phrases:
      - "time to take the dog for a walk"
      - "the puppy wants to go outside"
    objects:
      - {name: dog leash, is_a: [leash, lead]}

  - name: feeding pets
    cues: [feed the cat, feed the dog, hungry cat, hungry dog, pet food]
    phrases:
      - "the cat is hungry"
      - "it is time to feed the dog"
      - "the pets need their dinner"
    objects:
      - {name: pet food, is_a: [food]}
      - {name: pet bowl, is_a: [bowl]}

  - name: baby feeding
    cues: [baby hungry, feed the baby, bottle feed, formula]
    phrases:
      - "the baby is hungry"
      - "time to feed the infant"
    objects:
      - {name: baby bottle, is_a: [bottle]}

  - name: diaper change
    cues: [diaper, nappy, changing the baby]
    phrases:
      - "the baby needs changing"
      - "change the baby's diaper"
    objects:
      - {name: diaper, is_a: [nappy]}
      - {name: wet wipes, is_a: [wipes, tissues]}
    room_hint: nursery

  - name: brushing teeth
    cues: [brush teeth, brush my teeth, teeth, dentist, bad breath]
    phrases:
      - "brush your teeth before bed"
      - "clean my teeth"
    objects:
      - {name: toothbrush, is_a: [brush]}
      - {name: toothpaste, is_a: [paste]}
    room_hint: bathroom

  - name: shower
    cues: [bathe, wash hair, take a shower, have a bath]
    phrases:
      - "I am going to take a shower"
      - "running a hot bath"
      - "washing my hair"
    objects:
      - {name: towel, is_a: [towel]}
      - {name: shampoo, is_a: [soap]}
      - {name: soap, is_a: [soap]}
    room_hint: bathroom

  - name: shaving
    cues: [shave, shaving, beard, stubble]
    phrases:
      - "I need a shave"
      - "trim the stubble off my face"
    objects:
      - {name: razor, is_a: [razor]}
      - {name: shaving cream, is_a: [cream, foam]}
    room_hint: bathroom

  - name: hair styling
    cues: [wet hair, dry my hair, blow-dry, hairstyle, messy hair]
    phrases:
      - "my hair is still wet"
      - "style my hair before going out"
    objects:
      - {name: hair dryer, is_a: [dryer]}
      - {name: hairbrush, is_a: [brush, comb]}
    room_hint: bathroom

  - name: leaving home
    cues: [leaving the house, heading out, going out, leaving home]
    phrases:
      - "I am about to leave the house"
      - "heading out the door to work"
      - "don't forget the essentials before you go out"
    objects:
      - {name: keys, is_a: [key]}
      - {name: wallet, is_a: [purse]}
      - {name: phone, is_a: [phone]}
    room_hint: hallway

  - name: travel
    cues: [trip, flight, airport, vacation, holiday, travel, traveling]
    phrases:
      - "flying abroad on holiday tomorrow"
      - "packing for a long trip"
      - "catching a flight at the airport"
    objects:
      - {name: suitcase, is_a: [bag, luggage]}
      - {name: passport, is_a: [document, id]}

  - name: grocery shopping
    cues: [groceries, grocery, supermarket, shopping]
    phrases:
      - "going to the supermarket for groceries"
      - "we need to buy food at the store"
    objects:
      - {name: shopping bag, is_a: [bag]}
      - {name: wallet, is_a: [purse]}

  - name: bike ride
    cues: [bike ride, cycling, ride a bike, cycle]
    phrases:
      - "going for a bike ride"
      - "cycling to work today"
    objects:
      - {name: bicycle, is_a: [bike]}
      - {name: bike helmet, is_a: [helmet], wear: true}

  - name: hiking
    cues: [hike, hiking, trek, trekking, trail, mountain]
    phrases:
      - "going hiking in the mountains"
      - "a long trek on a rocky trail"
    objects:
      - {name: hiking boots, is_a: [shoes, boots, footwear], avoid: [sneakers, sandals], wear: true}
      - {name: backpack, is_a: [bag]}
      - {name: water bottle, is_a: [bottle]}

  - name: clogged toilet
    cues: [clogged, blocked toilet, overflowing toilet, clog]
    phrases:
      - "the toilet is clogged"
      - "the drain is blocked"
    objects:
      - {name: plunger, is_a: [tool]}
    room_hint: bathroom

  - name: taking out the trash
    cues: [trash, garbage, rubbish, take out the bins]
    phrases:
      - "take out the garbage"
      - "the trash can is overflowing"
    objects:
      - {name: trash bag, is_a: [bag]}

  - name: recycling
    cues: [recycle, recycling, recyclables]
    phrases:
      - "sort the empty bottles and cans for recycling"
      - "put the old newspapers in the recycling"
    objects:
      - {name: recycling bin, is_a: [bin]}

  - name: charging phone
    cues: [battery is low, low battery, phone is dead, recharge]
    phrases:
      - "my phone battery is almost dead"
      - "I need to charge my phone"
    objects:
      - {name: phone charger, is_a: [charger, cable]}

  - name: movie night
    cues: [movie, film, tv show, netflix, watch tv]
    phrases:
      - "let's watch a movie tonight"
      - "turn on the television"
      - "binge a tv series on the couch"
    objects:
      - {name: remote control, is_a: [remote, controller]}
    room_hint: living room

  - name: soccer
    cues: [soccer, football match, kick a ball]
    phrases:
      - "playing soccer with friends"
      - "a football match in the field"
    objects:
      - {name: football, is_a: [ball]}
      - {name: cleats, is_a: [shoes, footwear], wear: true, default: false}

  - name: emergency evacuation
    cues: [earthquake, evacuate, evacuation, emergency, flood, hurricane]
    phrases:
      - "there is an earthquake, we must evacuate"
      - "a hurricane is approaching and we need to leave"
      - "prepare for an emergency"
    objects:
      - {name: emergency kit, is_a: [kit]}
      - {name: flashlight, is_a: [light, torch]}

  - name: gift wrapping
    cues: [wrap a gift, wrap the present, wrapping presents, gift wrapping]
    phrases:
      - "wrap the present before the guests arrive"
      - "wrapping gifts for the holidays"
    objects:
      - {name: wrapping paper, is_a: [paper]}
      - {name: scissors, is_a: [tool]}
      - {name: tape, is_a: [tape]}

  - name: painting walls
    cues: [repaint, paint the wall, painting the fence, paint the room]
    phrases:
      - "paint the bedroom walls a new colour"
      - "give the fence a fresh coat of paint"
    objects:
      - {name: paintbrush, is_a: [brush]}
      - {name: paint can, is_a: [paint, can]}

  - name: snow clearing
    cues: [shovel snow, snow on the driveway, snowed in, icy windshield]
    phrases:
      - "the driveway is covered in snow"
      - "clear the snow from the path"
    objects:
      - {name: snow shovel, is_a: [shovel]}

  - name: car breakdown
    cues: [dead battery, car won't start, breakdown, flat battery]
    phrases:
      - "the car won't start"
      - "the car battery is dead"
    objects:
      - {name: jumper cables, is_a: [cable, cables]}
    room_hint: garage

  - name: mailing a letter
    cues: [mail, post a letter, send a letter, mailing]
    phrases:
      - "send a letter by post"
      - "mail this letter to my aunt"
    objects:
      - {name: envelope, is_a: [envelope]}
      - {name: stamp, is_a: [stamp]}

  - name: crafts
    cues: [craft, crafts, cut out, cutting paper, collage]
    phrases:
      - "cut shapes out of paper for a craft project"
      - "making a collage with the kids"
    objects:
      - {name: scissors, is_a: [tool]}
      - {name: glue, is_a: [adhesive]}
