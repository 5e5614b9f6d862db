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
      - {name: rain poncho, is_a: [poncho, cape], attributes: [waterproof], wear: true, default: false}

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
      - {name: hand warmers, is_a: [warmers], default: false}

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
      - {name: suit, is_a: [jacket, coat, outfit, clothes], attributes: [formal], avoid: [hoodie, t-shirt, rain jacket], wear: true}
      - {name: dress shoes, is_a: [shoes, footwear], attributes: [formal, leather, polished], avoid: [sneakers, sandals, rain boots], wear: true}
      - {name: bow tie, is_a: [tie], attributes: [formal], wear: true}
      - {name: dress shirt, is_a: [shirt], attributes: [formal], wear: true, default: false}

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
      - {name: teacup, is_a: [cup]}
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
    cues: [fire, flames, burning, smoke, alight, ablaze, on fire, caught fire, blaze]
    phrases:
      - "there is a fire in the kitchen"
      - "something is burning and there is smoke"
      - "flames are coming from the stove"
      - "put out the blaze"
    objects:
      - {name: fire extinguisher, is_a: [extinguisher], avoid: [fire hydrant, trash bin]}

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
    cues: [spill, spilled, spilt, leaked juice, threw up, thrown up, vomit, vomited, puked]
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
      - {name: camping stove, is_a: [stove, cooker], default: false}

  - name: power outage
    cues: [power outage, blackout, power cut, no electricity, lights went out, light went out, lights are out]
    phrases:
      - "the power just went out"
      - "there is a blackout and it is dark"
      - "the electricity is off and I cannot see"
    objects:
      - {name: flashlight, is_a: [light, lamp, torch]}

  - name: sickness
    cues: [sick, flu, fever, cold symptoms, illness, ill, sneezing, cough, sniffling, sniffles, bad cold, caught a cold, terrible cold, head cold]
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
    cues: [clogged, blocked toilet, overflowing toilet, clog, blocked sink, blocked drain, drain is blocked, sink is blocked, slow drain]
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
      - {name: paint roller, is_a: [roller], default: false}
      - {name: paint tray, is_a: [tray], default: false}
      - {name: drop cloth, is_a: [sheet, cover, dust sheet], default: false}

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

  - name: packed lunch
    cues: [lunch break, packed lunch]
    phrases:
      - "taking a packed lunch to work"
      - "eating lunch at work during the break"
      - "a drink and a sandwich to take along for lunch"
    objects:
      # Away from a kitchen, a hot drink is kept in its flask: that is what to look for.
      - {name: thermos, is_a: [flask, hot drink, warm drink]}
      - {name: lunch box, is_a: [box, container]}

  - name: campfire
    cues: [campfire, bonfire, fire pit, camp fire]
    phrases:
      - "light a campfire in the evening"
      - "sitting around the bonfire"
      - "build a fire in the fire pit"
    objects:
      - {name: firewood, is_a: [wood, logs, fuel]}

  - name: hot work
    cues: [welding, weld, welder, hot work]
    phrases:
      - "welding steel parts in the workshop"
      - "cutting metal with a torch that throws sparks"
      - "a welder is about to start work"
    objects:
      - {name: welding mask, is_a: [mask, helmet, face shield, visor], attributes: [dark visor], avoid: [hard hat, face shield]}
      - {name: fire extinguisher, is_a: [extinguisher], default: false}

  - name: industrial site
    cues: [construction site, building site, work site, worksite, job site, site tour, site visit, factory floor, hard hat area]
    phrases:
      - "walking around a construction site with heavy machinery"
      - "a safety tour of the factory floor"
      - "visiting an industrial plant where protective equipment is required"
    objects:
      - {name: hard hat, is_a: [helmet, hat, headgear], avoid: [bike helmet, helmet], wear: true}
      - {name: safety vest, is_a: [vest], wear: true}
      - {name: safety goggles, is_a: [goggles, glasses], avoid: [sunglasses], wear: true, default: false}
      - {name: work gloves, is_a: [gloves], avoid: [rubber gloves, winter gloves], wear: true, default: false}

  # ---------------------------------------------------------------------------------------------
  # Round 4 (issue 6): broader everyday knowledge, written domain by domain from commonsense
  # (household chores, cooking, cleaning, laundry, personal care, health, weather and seasons,
  # sleep, babies, pets, garden, DIY, office and school, hobbies, music, sports, outdoors, travel,
  # social occasions, emergencies, industrial sites, cars, electronics, mail).
  # --- household chores and cleaning
  - name: dusting
    cues: [dusting, dust the shelves, dusty shelves, dust the furniture]
    phrases:
      - "dust the shelves and the furniture"
      - "the bookcase is covered in a layer of dust"
      - "wipe the dust off the picture frames"
    objects:
      - {name: duster, is_a: [cloth, brush]}
      - {name: cleaning cloth, is_a: [cloth, rag], default: false}

  - name: window cleaning
    cues: [clean the windows, streaky windows, window cleaning, smudged windows, wash the windows]
    phrases:
      - "the windows are dirty and streaky"
      - "cleaning the glass of the windows and mirrors"
      - "wash the windows until they shine"
    objects:
      - {name: glass cleaner, is_a: [cleaner, spray]}
      - {name: squeegee, is_a: [wiper]}
      - {name: cleaning cloth, is_a: [cloth, rag], default: false}

  - name: bathroom cleaning
    cues: [clean the bathroom, scrub the bathroom, clean the toilet, limescale, mould, mold, mouldy, moldy, mildew]
    phrases:
      - "scrub the toilet and the bathtub"
      - "the bathroom needs a thorough clean"
      - "there is limescale and grime around the sink"
    objects:
      - {name: toilet brush, is_a: [brush]}
      - {name: cleaning spray, is_a: [cleaner, spray]}
      - {name: rubber gloves, is_a: [gloves], avoid: [winter gloves, gardening gloves], wear: true}
      - {name: bleach, is_a: [cleaner], default: false}
    room_hint: bathroom

  - name: wiping surfaces
    cues: [wipe the counter, wipe down the table, greasy counter, wipe the table, sticky table]
    phrases:
      - "wipe down the kitchen counters"
      - "the table is greasy after dinner"
      - "clean the worktop with a cloth"
    objects:
      - {name: cleaning spray, is_a: [cleaner, spray]}
      - {name: cleaning cloth, is_a: [cloth, rag]}

  - name: making the bed
    cues: [make the bed, change the sheets, change the bed, fresh sheets, bed linen, make up the bed, clean sheets]
    phrases:
      - "change the sheets on the bed"
      - "put fresh linen on the bed"
      - "make up the bed with clean bedding"
    objects:
      - {name: bed sheets, is_a: [sheets, linen, bedding]}
      - {name: pillowcase, is_a: [case, cover]}
      - {name: duvet, is_a: [cover, comforter, quilt], default: false}
    room_hint: bedroom

  - name: tidying toys
    cues: [toys everywhere, put the toys away, tidy up the toys, toys all over the floor]
    phrases:
      - "the children left their toys all over the floor"
      - "tidy the toys away before bed"
      - "the playroom is a mess of toys"
    objects:
      - {name: toy box, is_a: [box, chest]}
      - {name: storage box, is_a: [box, bin], default: false}
    room_hint: nursery

  - name: moving house
    cues: [moving house, move house, moving day, moving out, packing up the house]
    phrases:
      - "we are moving to a new house next week"
      - "packing up everything for the move"
      - "carrying boxes out to the moving van"
    objects:
      - {name: box, is_a: [boxes, carton, container]}
      - {name: hand truck, is_a: [trolley, dolly, cart]}
      - {name: bubble wrap, is_a: [wrap, padding], default: false}
      - {name: marker, is_a: [pen], default: false}

  - name: laundry
    cues: [dirty laundry, do the laundry, doing the laundry, wash the clothes, washing clothes, load of washing, laundry day, dirty clothes]
    phrases:
      - "do a load of laundry"
      - "the dirty clothes need washing"
      - "put the clothes in the washing machine"
    objects:
      - {name: laundry detergent, is_a: [detergent, soap, washing powder]}
      - {name: laundry basket, is_a: [basket, hamper]}
      - {name: fabric softener, is_a: [softener], default: false}
    room_hint: laundry room

  - name: drying laundry
    cues: [hang the washing, hang out the washing, hang out the laundry, washing line, dry the clothes, wet clothes]
    phrases:
      - "hang the wet clothes out to dry"
      - "the washing machine has finished and the clothes are damp"
      - "dry the laundry in the sun"
    objects:
      - {name: clothes pegs, is_a: [pegs, clips]}
      - {name: clothesline, is_a: [line, rope]}
      - {name: clothes airer, is_a: [rack, drying rack], default: false}

  - name: shoe care
    cues: [polish my shoes, polish the shoes, scuffed shoes, shine my shoes, shoes are scuffed]
    phrases:
      - "my leather shoes are scuffed and dull"
      - "give the shoes a shine before the event"
    objects:
      - {name: shoe polish, is_a: [polish, wax]}
      - {name: shoe brush, is_a: [brush]}

  - name: houseplants
    cues: [water the plants, houseplants, house plants, plants look dry, wilting, drooping plants]
    phrases:
      - "the plants on the windowsill look thirsty"
      - "water the indoor plants"
      - "the leaves of the houseplant are drooping"
    objects:
      - {name: watering can, is_a: [can]}
      - {name: spray bottle, is_a: [mister, sprayer], default: false}

  - name: composting
    cues: [compost, food scraps, vegetable peelings, kitchen scraps]
    phrases:
      - "throw away the vegetable peelings and food scraps"
      - "put the kitchen waste on the compost"
    objects:
      - {name: compost bin, is_a: [bin]}

  - name: lighting the fireplace
    cues: [fireplace, wood stove, kindling, light the fire, log fire, wood burner]
    phrases:
      - "light a cosy fire in the fireplace"
      - "the living room is cold, let's get the wood stove going"
      - "put another log on the fire"
    objects:
      - {name: firewood, is_a: [wood, logs, fuel]}
      - {name: matches, is_a: [match, lighter]}
    room_hint: living room

  # --- cooking and kitchen
  - name: boiling pasta
    cues: [spaghetti, boil water, boil some water, drain the pasta, cook the pasta, boil the pasta]
    phrases:
      - "boil a big pot of water for the spaghetti"
      - "cook some pasta for dinner"
      - "drain the noodles when they are done"
    objects:
      - {name: saucepan, is_a: [pot, pan]}
      - {name: colander, is_a: [strainer, sieve]}
      - {name: stock pot, is_a: [pot], default: false}
    room_hint: kitchen

  - name: salad
    cues: [salad, toss a salad, lettuce]
    phrases:
      - "make a fresh green salad"
      - "wash the lettuce and toss the salad"
    objects:
      - {name: salad spinner, is_a: [spinner]}
      - {name: serving bowl, is_a: [bowl]}
    room_hint: kitchen

  - name: roasting
    cues: [roast, roasting, roast chicken, sunday roast, turkey, thanksgiving]
    phrases:
      - "roast a chicken in the oven"
      - "preparing the turkey for the holiday dinner"
      - "a sunday roast with potatoes"
    objects:
      - {name: roasting pan, is_a: [pan, tray, dish]}
      - {name: meat thermometer, is_a: [thermometer]}
      - {name: oven mitt, is_a: [gloves, mitt], default: false}
    room_hint: kitchen

  - name: peeling
    cues: [peel, peeling, peel the potatoes, peel the carrots]
    phrases:
      - "peel the potatoes for dinner"
      - "take the skin off the carrots and apples"
    objects:
      - {name: peeler, is_a: [tool, utensil]}
    room_hint: kitchen

  - name: mashing
    cues: [mashed potatoes, mash, mash the potatoes, puree]
    phrases:
      - "make creamy mashed potatoes"
      - "mash the boiled potatoes smooth"
    objects:
      - {name: potato masher, is_a: [masher, utensil]}
    room_hint: kitchen

  - name: cooking rice
    cues: [cook rice, cook the rice, steam rice, steamed rice, sushi rice]
    phrases:
      - "make some rice to go with the curry"
      - "steam the rice for dinner"
    objects:
      - {name: rice cooker, is_a: [cooker, machine]}
    room_hint: kitchen

  - name: pizza
    cues: [pizza night, slice the pizza, homemade pizza, cut the pizza]
    phrases:
      - "cut the pizza into slices"
      - "we are making homemade pizza tonight"
    objects:
      - {name: pizza cutter, is_a: [cutter, wheel]}
      - {name: baking tray, is_a: [tray, sheet, pan], default: false}
    room_hint: kitchen

  - name: fresh juice
    cues: [squeeze oranges, freshly squeezed, fresh orange juice, squeeze the lemons, squeeze some oranges]
    phrases:
      - "make fresh juice from the oranges"
      - "squeeze the lemons for lemonade"
    objects:
      - {name: juicer, is_a: [squeezer, machine]}
    room_hint: kitchen

  - name: garlic
    cues: [crush garlic, crush the garlic, garlic cloves, mince the garlic]
    phrases:
      - "crush a few cloves of garlic for the sauce"
    objects:
      - {name: garlic press, is_a: [press, crusher]}
    room_hint: kitchen

  - name: grinding spices
    cues: [grind the spices, crush the spices, grind some spices, crush the seeds, grind pepper]
    phrases:
      - "grind whole spices into powder for the curry"
      - "crush the peppercorns and seeds"
    objects:
      - {name: mortar and pestle, is_a: [grinder, mortar]}
      - {name: pepper grinder, is_a: [grinder, mill], default: false}
    room_hint: kitchen

  - name: setting the table
    cues: [set the table, lay the table, setting the table, table setting, places at the table]
    phrases:
      - "set the table for dinner"
      - "put out plates and cutlery for the meal"
      - "lay the places at the dining table"
    objects:
      - {name: plate, is_a: [plates, dish, dishes]}
      - {name: cutlery, is_a: [silverware, utensils]}
      - {name: napkin, is_a: [napkins, serviette]}
      - {name: glass, is_a: [glasses, cup], default: false}
    room_hint: dining room

  - name: leftovers
    cues: [leftovers, left over, store the leftovers, save the rest]
    phrases:
      - "put the leftover food away for tomorrow"
      - "store what's left of dinner in the fridge"
    objects:
      - {name: food container, is_a: [container, box, tub]}
      - {name: plastic wrap, is_a: [wrap, film], default: false}
      - {name: aluminum foil, is_a: [foil, wrap], default: false}
    room_hint: kitchen

  - name: cocktails
    cues: [cocktail, cocktails, mojito, margarita, mixed drinks, martini]
    phrases:
      - "mix some cocktails for the guests"
      - "shake a margarita with ice"
    objects:
      - {name: cocktail shaker, is_a: [shaker]}
      - {name: ice bucket, is_a: [bucket], default: false}
      - {name: glass, is_a: [glasses, cup], default: false}

  - name: ice for drinks
    cues: [ice cubes, ice cube, need ice, make ice]
    phrases:
      - "we need ice for the drinks"
      - "freeze some water into ice cubes"
    objects:
      - {name: ice cube tray, is_a: [tray]}
      - {name: ice bucket, is_a: [bucket], default: false}
    room_hint: kitchen

  - name: sparkling toast
    cues: [champagne, bubbly, prosecco, sparkling wine, raise a glass]
    phrases:
      - "raise a glass of champagne to celebrate"
      - "pour the bubbly for a toast to the couple"
      - "drink a toast at midnight"
    objects:
      - {name: champagne, is_a: [bubbly, sparkling wine]}
      - {name: champagne flute, is_a: [glass, glasses, flute]}

  - name: breakfast cereal
    cues: [bowl of cereal, cornflakes, porridge, muesli, oatmeal, granola]
    phrases:
      - "have a bowl of cereal with milk"
      - "a quick breakfast of cornflakes"
    objects:
      - {name: cereal, is_a: [food]}
      - {name: bowl, is_a: [bowl]}
      - {name: milk, is_a: [milk]}
      - {name: spoon, is_a: [utensil], default: false}
    room_hint: kitchen

  - name: potluck
    cues: [potluck, bring a dish, casserole, lasagne, lasagna, bake a casserole]
    phrases:
      - "bring a dish to share at the potluck"
      - "bake a lasagna for everyone"
    objects:
      - {name: casserole dish, is_a: [dish, pan]}
      - {name: oven mitt, is_a: [gloves, mitt], default: false}
    room_hint: kitchen

  # --- personal care and hygiene
  - name: washing hands
    cues: [wash my hands, wash your hands, wash their hands, wash his hands, wash her hands, dirty hands, sticky hands, greasy hands]
    phrases:
      - "my hands are dirty and sticky"
      - "wash your hands before dinner"
      - "scrub the grease off my hands"
    objects:
      - {name: hand soap, is_a: [soap]}
      - {name: hand towel, is_a: [towel], avoid: [beach towel, bath towel]}
    room_hint: bathroom

  - name: makeup
    cues: [makeup, make-up, put on my makeup, mascara, eyeliner, foundation]
    phrases:
      - "put on some makeup before going out"
      - "do my make-up for the evening"
    objects:
      - {name: makeup bag, is_a: [bag, kit, case]}
      - {name: hand mirror, is_a: [mirror], default: false}
      - {name: lipstick, is_a: [makeup], default: false}

  - name: removing makeup
    cues: [remove my makeup, take off my makeup, makeup remover]
    phrases:
      - "take off my make-up before bed"
      - "clean the makeup off my face"
    objects:
      - {name: cotton pads, is_a: [pads, cotton]}
    room_hint: bathroom

  - name: nail care
    cues: [manicure, pedicure, paint my nails, painting my nails, chipped nail, long nails, broken nail, nails are too long]
    phrases:
      - "my fingernails are too long and rough"
      - "give myself a manicure"
      - "paint my nails for the party"
    objects:
      - {name: nail file, is_a: [file]}
      - {name: nail clippers, is_a: [clippers]}
      - {name: nail polish, is_a: [polish, varnish], default: false}
    room_hint: bathroom

  - name: contact lenses
    cues: [contact lenses, contact lens, contacts out, lenses out, take out my lenses]
    phrases:
      - "take out my contact lenses before sleeping"
      - "put my contacts in for the day"
    objects:
      - {name: contact lens case, is_a: [case]}
      - {name: eye drops, is_a: [drops], default: false}
    room_hint: bathroom

  - name: body odour
    cues: [body odour, body odor, smell of sweat, smell sweaty, i smell, stinky armpits]
    phrases:
      - "I sweated a lot and I smell"
      - "freshen up after working out"
    objects:
      - {name: deodorant, is_a: [spray, antiperspirant]}
    room_hint: bathroom

  - name: smelling nice
    cues: [smell nice, smell good, smell great, fragrance, cologne, scent]
    phrases:
      - "I want to smell good for the evening"
      - "put on a nice fragrance"
    objects:
      - {name: perfume, is_a: [fragrance, scent, cologne]}

  - name: haircut
    cues: [haircut, hair cut, trim my hair, cut my hair, trim his hair, buzz cut]
    phrases:
      - "my hair is getting too long and needs a trim"
      - "give him a haircut at home"
    objects:
      - {name: hair clippers, is_a: [clippers, trimmer]}
      - {name: comb, is_a: [brush]}
      - {name: scissors, is_a: [tool], default: false}

  - name: ear cleaning
    cues: [earwax, clean my ears, clean his ears, clean her ears, ears are blocked]
    phrases:
      - "clean the wax out of my ears"
    objects:
      - {name: cotton swabs, is_a: [swabs, buds]}
    room_hint: bathroom

  - name: chapped lips
    cues: [chapped lips, cracked lips, dry lips, sore lips]
    phrases:
      - "my lips are dry and chapped from the wind"
    objects:
      - {name: lip balm, is_a: [balm, chapstick]}

  - name: relaxing bath
    cues: [bubble bath, relaxing bath, soak in the tub, long bath, hot bath]
    phrases:
      - "run a long relaxing bath"
      - "soak in a hot tub of water after a hard day"
    objects:
      - {name: bath bomb, is_a: [bomb]}
      - {name: bath towel, is_a: [towel], avoid: [hand towel, dish towel]}
      - {name: rubber duck, is_a: [toy], default: false}
    room_hint: bathroom

  # --- health and first aid
  - name: burn
    cues: [burned my, burnt my, burned his, burned her, burnt his, burnt her, scald, scalded, scalding]
    phrases:
      - "I burned my hand on the hot stove"
      - "she scalded her arm with boiling water"
      - "cool a small burn on the skin"
    objects:
      # A burn is first aid; the ice pack is what "something cold for it" asks for.
      - {name: first aid kit, is_a: [kit, medical supplies]}
      - {name: ice pack, is_a: [cold pack, compress, ice], default: false}

  - name: swelling
    cues: [swollen, swelling, bruise, bruised, twisted my ankle, twisted ankle, bump on the head, sprained ankle]
    phrases:
      - "my ankle is swollen after I twisted it"
      - "a big bruise and a bump on his head"
      - "bring down the swelling on her knee"
    objects:
      - {name: ice pack, is_a: [cold pack, compress, ice]}
      - {name: bandage, is_a: [wrap, dressing], default: false}

  - name: blood pressure
    cues: [blood pressure, hypertension]
    phrases:
      - "check grandpa's blood pressure this morning"
    objects:
      - {name: blood pressure monitor, is_a: [monitor, cuff]}

  - name: asthma
    cues: [asthma, asthma attack, wheezing, short of breath, can't breathe, out of breath, breathless]
    phrases:
      - "he is wheezing and can't catch his breath"
      - "her asthma is acting up"
    objects:
      - {name: inhaler, is_a: [puffer, medicine]}

  - name: daily medication
    cues: [take my pills, daily pills, pills for the week, medication schedule, morning pills, forget my pills]
    phrases:
      - "sort my pills for each day of the week"
      - "it is time for grandma's morning medication"
    objects:
      - {name: pill organizer, is_a: [organizer, box, pill box]}
      - {name: pill bottle, is_a: [bottle, medicine], default: false}

  - name: sore eyes
    cues: [itchy eyes, dry eyes, red eyes, sore eyes, eyes are itchy, eye irritation]
    phrases:
      - "my eyes are dry and itchy from the screen"
    objects:
      - {name: eye drops, is_a: [drops, medicine]}

  - name: broken leg
    cues: [broken leg, broken ankle, broken foot, leg in a cast, on crutches, can't put weight on]
    phrases:
      - "she broke her leg and can't walk on it"
      - "his foot is in a cast after the accident"
    objects:
      - {name: crutches, is_a: [walking aid, aid, support]}
      - {name: wheelchair, is_a: [chair], default: false}

  - name: unsteady walking
    cues: [unsteady on his feet, unsteady on her feet, trouble walking, bad hip, bad knee, frail]
    phrases:
      - "grandma is frail and unsteady when she walks"
      - "he needs support to get around since his hip operation"
    objects:
      - {name: walking cane, is_a: [walking aid, aid, stick, support]}

  - name: collapse
    cues: [collapsed, cardiac arrest, heart attack, not breathing, unconscious, passed out, fainted]
    phrases:
      - "a man has collapsed and is not breathing"
      - "someone fainted in the hallway"
    objects:
      - {name: defibrillator, is_a: [aed, device]}
      - {name: first aid kit, is_a: [kit, medical supplies], default: false}

  - name: hearing
    cues: [hard of hearing, deaf, hearing loss]
    phrases:
      - "grandpa is hard of hearing and cannot follow the conversation"
    objects:
      - {name: hearing aid, is_a: [aid, device]}

  - name: taking a temperature
    cues: [take her temperature, take his temperature, take my temperature, check her temperature, check his temperature, feverish, feels hot to the touch, high temperature]
    phrases:
      - "my son feels hot and might have a fever"
      - "check whether she has a temperature"
    objects:
      - {name: thermometer, is_a: [thermometer]}

  - name: oxygen level
    cues: [oxygen level, oxygen saturation, check his pulse, check her pulse, heart rate]
    phrases:
      - "measure his pulse and oxygen"
    objects:
      - {name: pulse oximeter, is_a: [oximeter, monitor]}

  - name: hay fever
    cues: [hay fever, hayfever, pollen, allergy season, runny nose]
    phrases:
      - "the pollen count is high and I keep sneezing"
      - "my nose is running from hay fever"
    objects:
      - {name: tissues, is_a: [tissue, paper]}
      - {name: medicine, is_a: [pills, medication], default: false}

  # --- weather and seasons
  - name: storm
    cues: [thunderstorm, storm, lightning, thunder, stormy]
    phrases:
      - "a big thunderstorm is coming tonight"
      - "the storm might knock out the power"
    objects:
      - {name: flashlight, is_a: [light, lamp, torch]}
      - {name: radio, is_a: [radio], default: false}

  - name: strong wind
    cues: [gale, gusty, blustery, strong winds, gale force]
    phrases:
      - "gale force winds are forecast today"
      - "it is blowing a gale outside"
    objects:
      - {name: windbreaker, is_a: [jacket, coat, outerwear], attributes: [windproof], avoid: [blazer, suit], wear: true}

  - name: christmas
    cues: [christmas, xmas, christmas tree, advent, santa]
    phrases:
      - "getting the house ready for christmas"
      - "decorating the christmas tree"
      - "presents for christmas morning"
    objects:
      - {name: gift, is_a: [present, presents]}
      - {name: wreath, is_a: [decoration, decorations]}
      - {name: wrapping paper, is_a: [paper], default: false}
      - {name: fairy lights, is_a: [lights], default: false}

  - name: halloween
    cues: [halloween, trick or treat, trick-or-treat, trick-or-treating, dress up as a witch]
    phrases:
      - "the kids are going trick-or-treating tonight"
      - "dressing up for the halloween party"
    objects:
      - {name: costume, is_a: [outfit, clothes], wear: true}
      - {name: candy, is_a: [sweets, treats]}

  - name: easter
    cues: [easter, egg hunt, easter eggs]
    phrases:
      - "hide the eggs for the easter egg hunt"
    objects:
      - {name: basket, is_a: [basket]}
      - {name: chocolate, is_a: [sweets, treats]}

  - name: new year
    cues: [new year's eve, new years eve, new year's, countdown to midnight, ring in the new year]
    phrases:
      - "celebrating new year's eve at midnight"
    objects:
      - {name: champagne, is_a: [bubbly, sparkling wine]}
      - {name: champagne flute, is_a: [glass, glasses, flute]}
      - {name: confetti, is_a: [decoration], default: false}

  - name: valentine's day
    cues: [valentine, valentine's, valentines, valentine's day]
    phrases:
      - "a present for my sweetheart on valentine's day"
    objects:
      - {name: gift, is_a: [present]}
      - {name: chocolate, is_a: [sweets, treats]}
      - {name: flowers, is_a: [flower], default: false}

  # --- sleep
  - name: noise at night
    cues: [snoring, snores, snore, too noisy to sleep, keeps me awake, noisy neighbours, noisy neighbors, traffic noise]
    phrases:
      - "my partner's snoring keeps me awake"
      - "it is too loud to sleep with the traffic outside"
    objects:
      - {name: ear plugs, is_a: [plugs, earplugs]}

  - name: too bright to sleep
    cues: [too bright to sleep, light keeps me awake, light keeps him awake, light keeps her awake, sleep on the plane, sleep on the flight]
    phrases:
      - "the street light shines into the bedroom and I cannot sleep"
    objects:
      - {name: sleep mask, is_a: [mask]}
    room_hint: bedroom

  - name: afraid of the dark
    cues: [afraid of the dark, scared of the dark, nightmare, nightmares, bad dream, frightened at night]
    phrases:
      - "my daughter is scared of the dark at bedtime"
      - "the little boy had a nightmare and can't sleep"
    objects:
      - {name: night light, is_a: [light, lamp]}
      - {name: teddy bear, is_a: [toy, soft toy, stuffed animal]}
    room_hint: nursery

  - name: sleepover
    cues: [sleepover, slumber party, sleep over, pyjama party, pajama party]
    phrases:
      - "the kids' friends are sleeping over tonight"
      - "a sleepover with sleeping on the living room floor"
    objects:
      - {name: sleeping bag, is_a: [bag, bedding, bed]}
      - {name: pillow, is_a: [cushion], default: false}

  - name: overnight guests
    cues: [stay the night, staying the night, overnight guest, overnight guests, guests are staying, spare bed, spare room, guest bed]
    phrases:
      - "relatives are staying with us for the weekend"
      - "get the guest room ready for visitors who sleep here"
      - "a friend is coming to stay with us for a few nights"
    objects:
      - {name: bed sheets, is_a: [sheets, linen, bedding]}
      - {name: towel, is_a: [towel]}
      - {name: pillow, is_a: [cushion], default: false}
    room_hint: bedroom

  # --- babies and kids
  - name: teething
    cues: [teething, new tooth, sore gums, cutting a tooth]
    phrases:
      - "the baby's gums are sore from a new tooth coming in"
    objects:
      - {name: teether, is_a: [toy, ring]}
    room_hint: nursery

  - name: baby bath
    cues: [bath time, bathe the baby, baby's bath, baby bath, wash the baby]
    phrases:
      - "it is time to give the baby a bath"
    objects:
      - {name: towel, is_a: [towel]}
      - {name: washcloth, is_a: [cloth, flannel]}
      - {name: rubber duck, is_a: [toy], default: false}
    room_hint: bathroom

  - name: outing with the baby
    cues: [pram, pushchair, buggy, take the baby out, walk with the baby, baby out for a walk]
    phrases:
      - "take the baby out to the park"
      - "going into town with the baby"
    objects:
      - {name: stroller, is_a: [pram, pushchair, buggy]}
      - {name: diaper bag, is_a: [bag]}

  - name: baby in the car
    cues: [baby in the car, drive with the baby, driving with the baby, baby on the road trip]
    phrases:
      - "driving to grandma's with the baby in the back"
    objects:
      - {name: car seat, is_a: [seat]}

  - name: baby napping
    cues: [baby is napping, baby is asleep, listen for the baby, keep an ear on the baby, baby's nap]
    phrases:
      - "the baby is sleeping upstairs and I want to hear if she wakes"
    objects:
      - {name: baby monitor, is_a: [monitor]}
    room_hint: nursery

  - name: feeding a toddler
    cues: [feed the toddler, messy eater, spoon-feed, spoon feed, toddler's lunch, toddler's dinner]
    phrases:
      - "give the toddler his lunch at the table"
      - "the little one makes a mess when she eats"
    objects:
      - {name: high chair, is_a: [chair, seat]}
      - {name: bib, is_a: [bib]}
      - {name: baby food, is_a: [food], default: false}

  - name: keeping kids busy
    cues: [kids are bored, bored kids, children are bored, playtime, play with the kids, keep the kids busy, keep the children busy]
    phrases:
      - "the children are bored on a rainy afternoon"
      - "find something fun for the kids to do indoors"
    objects:
      - {name: board game, is_a: [game, games]}
      - {name: puzzle, is_a: [game, jigsaw]}
      - {name: toy, is_a: [toys], default: false}
    room_hint: nursery

  - name: colouring
    cues: [colouring, coloring, colouring book, coloring book, draw a picture, drawing pictures, crayons]
    phrases:
      - "the kids want to draw and colour pictures"
    objects:
      - {name: colored pencils, is_a: [pencils, crayons, colours]}
      - {name: paper, is_a: [paper]}

  - name: school morning
    cues: [school run, ready for school, off to school, school day, first day of school, back to school]
    phrases:
      - "getting the kids ready for school in the morning"
      - "my son's first day at school"
    objects:
      - {name: backpack, is_a: [bag, school bag]}
      - {name: lunch box, is_a: [box, container]}
      - {name: pencil case, is_a: [case], default: false}

  # --- pets
  - name: vet visit
    cues: [vet, vets, veterinarian, vet's, vet appointment, animal clinic]
    phrases:
      - "taking the cat to the vet for her vaccinations"
      - "the dog has a check-up at the animal doctor"
    objects:
      - {name: pet carrier, is_a: [carrier, cage, crate]}
      - {name: dog leash, is_a: [leash, lead], default: false}

  - name: pet grooming
    cues: [groom the dog, groom the cat, brush the dog, brush the cat, shedding, matted fur, moulting]
    phrases:
      - "the dog is shedding hair everywhere"
      - "the cat's fur is tangled and matted"
    objects:
      - {name: pet brush, is_a: [brush, comb]}

  - name: cat litter
    cues: [litter tray, clean the litter, cat's litter, litter needs changing, scoop the litter]
    phrases:
      - "the cat's toilet needs cleaning"
    objects:
      - {name: cat litter box, is_a: [box, tray, litter box]}

  - name: playing with the cat
    cues: [play with the cat, bored cat, cat wants to play]
    phrases:
      - "the kitten wants someone to play with"
    objects:
      - {name: cat toy, is_a: [toy]}
      - {name: cat tree, is_a: [tree, scratching post], default: false}

  - name: playing with the dog
    cues: [play fetch, play with the dog, throw a ball for the dog, dog wants to play]
    phrases:
      - "the puppy is full of energy and wants to play"
    objects:
      - {name: dog toy, is_a: [toy]}
      - {name: ball, is_a: [ball], default: false}

  - name: pet fish
    cues: [goldfish, feed the fish, fish tank, tropical fish]
    phrases:
      - "the goldfish need feeding"
    objects:
      - {name: pet food, is_a: [food, fish food]}
      - {name: aquarium, is_a: [tank], default: false}

  - name: pet bird
    cues: [parrot, budgie, canary, parakeet]
    phrases:
      - "the parrot needs a clean home and some seeds"
    objects:
      - {name: birdcage, is_a: [cage]}
      - {name: pet food, is_a: [food, bird seed], default: false}

  - name: dog bath
    cues: [bath the dog, bathe the dog, wash the dog, muddy dog, dog is muddy, dog stinks]
    phrases:
      - "the dog rolled in the mud and needs a wash"
    objects:
      - {name: towel, is_a: [towel]}
      - {name: shampoo, is_a: [soap]}

  # --- garden and yard
  - name: watering the garden
    cues: [water the garden, water the flowers, water the vegetables, water the flower beds, dry flower bed]
    phrases:
      - "the flower beds are dry and need watering"
      - "water the vegetable patch in the evening"
    objects:
      - {name: garden hose, is_a: [hose]}
      - {name: watering can, is_a: [can]}
      - {name: sprinkler, is_a: [sprinkler], default: false}
    room_hint: garden

  - name: digging
    cues: [dig, digging, dig a hole, plant a tree, plant the tree, dig up]
    phrases:
      - "dig a hole in the yard for the new tree"
      - "turn over the soil in the vegetable bed"
    objects:
      - {name: shovel, is_a: [spade, tool]}
      - {name: spade, is_a: [shovel, tool], default: false}
    room_hint: garden

  - name: feeding birds
    cues: [feed the birds, bird seed, birdseed, birds in the garden, garden birds]
    phrases:
      - "put out some food for the birds in winter"
    objects:
      - {name: bird feeder, is_a: [feeder]}
      - {name: seeds, is_a: [seed, bird seed], default: false}
    room_hint: garden

  - name: fertilising
    cues: [fertilise, fertilize, fertilising, fertilizing, plants are yellowing, feed the plants, plant food]
    phrases:
      - "the tomato plants look yellow and weak"
    objects:
      - {name: fertilizer, is_a: [plant food, feed]}
    room_hint: garden

  - name: sowing seeds
    cues: [sow, sowing, seedlings, vegetable patch, grow tomatoes, grow herbs, grow some herbs]
    phrases:
      - "start growing herbs and vegetables from seed"
      - "sow the seeds in small pots in spring"
    objects:
      - {name: seeds, is_a: [seed]}
      - {name: flower pot, is_a: [pot, planter]}
      - {name: potting soil, is_a: [soil, compost, earth]}
    room_hint: garden

  - name: moving heavy loads outside
    cues: [move the soil, haul the mulch, bags of soil, move the gravel, carry the compost, move the rocks]
    phrases:
      - "carry heavy loads of soil across the garden"
    objects:
      - {name: wheelbarrow, is_a: [barrow, cart]}
    room_hint: garden

  - name: relaxing outside
    cues: [sunbathe, sunbathing, lounge in the garden, relax on the patio, shade on the patio, too sunny on the deck]
    phrases:
      - "lie back and relax in the sun on the patio"
      - "we need some shade over the patio table"
    objects:
      - {name: deck chair, is_a: [chair, lounger, seat]}
      - {name: patio umbrella, is_a: [umbrella, parasol], default: false}
    room_hint: patio

  - name: patio cleaning
    cues: [pressure wash, power wash, grimy patio, moss on the patio, dirty decking, slippery decking]
    phrases:
      - "the paving stones are green with moss"
    objects:
      - {name: pressure washer, is_a: [washer, machine]}
    room_hint: patio

  # --- DIY, repairs and tools
  - name: flat-pack furniture
    cues: [flat-pack, flat pack, flatpack, assemble the, assembly instructions, ikea, put together the wardrobe, put together the bookcase]
    phrases:
      - "assemble the new flat-pack bookcase"
      - "put together furniture that came in a box"
    objects:
      - {name: allen key, is_a: [key, hex key, tool]}
      - {name: screwdriver, is_a: [tool]}

  - name: levelling
    cues: [crooked, lopsided, not level, is it level, perfectly level, not straight, hanging straight, wonky]
    phrases:
      - "check that the shelf is perfectly horizontal"
      - "the picture frame is hanging at an angle"
    objects:
      - {name: spirit level, is_a: [level, tool]}

  - name: loose screws
    cues: [loose screw, loose screws, tighten the screws, screws need tightening, wobbly chair, wobbly table, wobbly leg, hinge is loose]
    phrases:
      - "the chair wobbles because a screw is loose"
      - "tighten the screws on the cabinet door hinge"
    objects:
      - {name: screwdriver, is_a: [tool]}

  - name: wall mounting
    cues: [mount the tv, mount the television, wall mount, find the stud, studs in the wall, wall bracket]
    phrases:
      - "mount the television on the wall"
      - "find a solid spot in the wall to fix the bracket"
    objects:
      - {name: stud finder, is_a: [detector, tool]}
      - {name: spirit level, is_a: [level, tool], default: false}

  - name: electrical repair
    cues: [wiring, rewire, live wire, socket not working, electrical fault, faulty socket, exposed wire, exposed wires]
    phrases:
      - "the wall socket stopped working and needs checking"
      - "fix the wiring of the old lamp"
    objects:
      - {name: multimeter, is_a: [meter, tester, tool]}
      - {name: electrical tape, is_a: [tape, insulating tape]}
      - {name: wire stripper, is_a: [stripper, tool], default: false}

  - name: blown fuse
    cues: [blown fuse, fuse blew, fuse has blown, tripped breaker, circuit breaker, breaker tripped, trip switch]
    phrases:
      - "half the house lost power when the breaker tripped"
    objects:
      - {name: fuse box, is_a: [box, panel, breaker box]}
      - {name: flashlight, is_a: [light, lamp, torch], default: false}

  - name: leaking pipe
    cues: [leaky tap, dripping tap, leaking pipe, leaky pipe, leaky faucet, dripping faucet, burst pipe, pipe is leaking, tap is dripping]
    phrases:
      - "the kitchen tap keeps dripping"
      - "water is leaking from a pipe under the sink"
    objects:
      - {name: adjustable wrench, is_a: [wrench, spanner, tool]}
      - {name: bucket, is_a: [bucket], default: false}

  - name: gluing
    cues: [glue it back, glue back together, stick it back together, came unglued, snapped off, broken handle, broke the handle]
    phrases:
      - "the handle snapped off my favourite mug"
      - "stick the broken pieces back together"
    objects:
      - {name: glue, is_a: [adhesive]}
      - {name: glue gun, is_a: [gun, glue], default: false}

  - name: woodwork
    cues: [woodwork, woodworking, carpentry, joinery, sand down, sanding, rough edges, splintery wood, smooth the wood]
    phrases:
      - "sand the rough edges of the table smooth"
      - "a carpentry project in the workshop"
    objects:
      - {name: sander, is_a: [tool, machine]}
      - {name: chisel, is_a: [tool], default: false}
      - {name: clamp, is_a: [tool], default: false}
      - {name: dust mask, is_a: [mask], wear: true, default: false}
    room_hint: workshop

  - name: filling gaps
    cues: [caulk, gap around the bath, seal the bathtub, crack in the wall, fill the hole, fill the crack, reseal]
    phrases:
      - "seal the gap between the bathtub and the tiles"
      - "fill a crack in the plaster"
    objects:
      - {name: caulk gun, is_a: [gun, tool]}
      - {name: putty knife, is_a: [knife, scraper, tool]}

  - name: prying
    cues: [pry, prise, pry open, pull out the nails, crate lid, nailed shut]
    phrases:
      - "lever open a wooden crate that is nailed shut"
    objects:
      - {name: crowbar, is_a: [bar, tool]}

  - name: cutting wire
    cues: [cut the wire, strip the wire, strip the wires, snip the wire, wire is too long]
    phrases:
      - "snip and strip the ends of the electrical wires"
    objects:
      - {name: wire cutters, is_a: [cutters, tool]}
      - {name: wire stripper, is_a: [stripper, tool], default: false}

  - name: soldering
    cues: [solder, circuit board, loose wire on the board, electronics repair]
    phrases:
      - "join the wires on the circuit board"
    objects:
      - {name: soldering iron, is_a: [iron, tool]}

  - name: working at height
    cues: [on the roof, up on the roof, working at height, work at height, fall protection, clean the gutters]
    phrases:
      - "fix the tiles up on the roof safely"
    objects:
      - {name: safety harness, is_a: [harness], wear: true}
      - {name: hard hat, is_a: [helmet, hat, headgear], wear: true, default: false}

  - name: power too far
    cues: [cord won't reach, cable won't reach, socket is too far, no outlet nearby, plug won't reach, outlet is too far]
    phrases:
      - "the lamp's cable does not reach the wall socket"
    objects:
      - {name: extension cord, is_a: [cord, cable, lead]}

  - name: securing a load
    cues: [tie down, strap down, secure the load, roof rack, tie it to the car, strap it to]
    phrases:
      - "tie the luggage down onto the roof of the car"
    objects:
      - {name: bungee cord, is_a: [cord, strap]}
      - {name: rope, is_a: [rope, cord], default: false}

  - name: locking up
    cues: [lock the bike, lock up the bike, lock the shed, lock up the shed, lock the gate, secure the gate, locker]
    phrases:
      - "keep the bicycle from being stolen outside the shop"
    objects:
      - {name: padlock, is_a: [lock]}

  - name: measuring space
    cues: [how wide, will it fit through, dimensions of, measure the room, measure the window, measure the doorway]
    phrases:
      - "find out whether the sofa will fit through the door"
    objects:
      - {name: measuring tape, is_a: [tool, tape, ruler]}

  # --- office work, study and school
  - name: signing
    cues: [sign the form, sign the contract, sign the papers, sign the card, signature, sign for the parcel, sign for the delivery, sign for it]
    phrases:
      - "the courier needs a signature for the package"
      - "sign the documents before the meeting"
    objects:
      - {name: pen, is_a: [pen, pencil]}

  - name: filing paperwork
    cues: [paperwork, file the documents, filing the documents, file the invoices, organise the documents, organize the documents]
    phrases:
      - "sort the invoices and paperwork into order"
    objects:
      - {name: folder, is_a: [file]}
      - {name: binder, is_a: [folder, file], default: false}
      - {name: filing cabinet, is_a: [cabinet], default: false}
    room_hint: office

  - name: shredding documents
    cues: [shred, shred the documents, confidential, sensitive documents, old bank statements, destroy the documents]
    phrases:
      - "get rid of old documents with private information"
    objects:
      - {name: paper shredder, is_a: [shredder, machine]}
    room_hint: office

  - name: brainstorming
    cues: [brainstorm, brainstorming, whiteboard session, sketch out ideas, planning session, write on the whiteboard]
    phrases:
      - "the team wants to brainstorm ideas on the board"
    objects:
      - {name: whiteboard marker, is_a: [marker, pen]}
      - {name: sticky notes, is_a: [notes, post-its], default: false}
    room_hint: conference room

  - name: sums and budgets
    cues: [tax return, do the taxes, household budget, add up the receipts, receipts, do the accounts, sums, do the maths]
    phrases:
      - "add up all the bills for this month"
    objects:
      - {name: calculator, is_a: [device]}

  - name: scheduling
    cues: [plan my week, my schedule, keep track of appointments, deadlines, organise my week, organize my week]
    phrases:
      - "write down my appointments for the coming weeks"
    objects:
      - {name: planner, is_a: [diary, organizer, book]}
      - {name: wall calendar, is_a: [calendar], default: false}

  - name: backing up files
    cues: [back up, backup, copy the files, transfer the files, save the files, move the files]
    phrases:
      - "copy my photos and documents off the computer"
    objects:
      - {name: usb drive, is_a: [drive, stick, memory stick]}
      - {name: external hard drive, is_a: [drive, hard drive], default: false}

  - name: geometry
    cues: [geometry, draw a circle, measure the angle, measure the angles, angles of the triangle]
    phrases:
      - "the maths homework asks me to draw circles and measure angles"
    objects:
      - {name: compass, is_a: [tool]}
      - {name: protractor, is_a: [tool]}
      - {name: ruler, is_a: [tool], default: false}

  - name: bookmarking
    cues: [keep my place, lose my page, lost my page, mark the page, mark my page]
    phrases:
      - "I don't want to lose my place in the book"
    objects:
      - {name: bookmark, is_a: [marker]}

  - name: science class
    cues: [look at cells, bacteria, microscope slide, tiny organisms, pond water, onion cells]
    phrases:
      - "look at tiny living cells in the biology lesson"
    objects:
      - {name: microscope, is_a: [instrument]}
    room_hint: classroom

  - name: scanning
    cues: [scan the, scan a document, scan my, digital copy, digitise, digitize]
    phrases:
      - "make a digital copy of this paper form"
    objects:
      - {name: scanner, is_a: [machine]}
    room_hint: office

  - name: notice board
    cues: [put up a notice, pin up, pin it up, notice board, bulletin board, cork board, corkboard]
    phrases:
      - "put a poster up on the notice board"
    objects:
      - {name: pins, is_a: [pin, thumbtacks, push pins]}

  - name: teaching a lesson
    cues: [teach the class, teaching the class, give a lesson, chalkboard, write it on the board]
    phrases:
      - "the teacher wants to write the lesson on the board for the pupils"
    objects:
      - {name: chalk, is_a: [writing]}
      - {name: whiteboard marker, is_a: [marker, pen], default: false}
    room_hint: classroom

  - name: waiting visitors
    cues: [while he waits, while she waits, while they wait, while you wait, pass the time, kill time]
    phrases:
      - "give the visitor something to do in the waiting room"
    objects:
      - {name: magazine, is_a: [reading, book]}
      - {name: newspaper, is_a: [paper], default: false}
    room_hint: lobby

  - name: visitor sign-in
    cues: [visitor badge, visitor pass, sign in the visitors, guest badge, name badges]
    phrases:
      - "register the visitors when they arrive at the office"
    objects:
      - {name: name tag, is_a: [tag, badge, label]}
      - {name: lanyard, is_a: [strap, cord], default: false}
    room_hint: lobby

  - name: writing
    cues: [type up, typing, write an essay, write a report, write my essay, write my thesis, answer my emails]
    phrases:
      - "I have to type up a long report tonight"
    objects:
      - {name: laptop, is_a: [computer]}

  # --- hobbies and crafts
  - name: painting pictures
    cues: [watercolour, watercolor, watercolours, paint a picture, painting class, landscape painting, oil painting, paint a portrait, art class]
    phrases:
      - "I want to paint a landscape picture this afternoon"
      - "an art class with paints and brushes"
    objects:
      - {name: paintbrush, is_a: [brush]}
      - {name: canvas, is_a: [board]}
      - {name: paint palette, is_a: [palette], default: false}
      - {name: easel, is_a: [stand], default: false}
      - {name: watercolors, is_a: [paints], default: false}

  - name: pottery
    cues: [pottery, sculpt, sculpting, modelling clay, modeling clay, make a pot, ceramics]
    phrases:
      - "shape a little bowl out of clay"
    objects:
      - {name: clay, is_a: [material]}

  - name: sketching
    cues: [sketch, sketching, sketches, life drawing]
    phrases:
      - "do a quick pencil sketch of the view"
    objects:
      - {name: sketchbook, is_a: [book, pad, notebook]}
      - {name: pencil, is_a: [pen]}

  - name: game night
    cues: [game night, games night, board games, family games, card game, play cards, poker, monopoly, scrabble]
    phrases:
      - "a family games night around the table"
      - "play a round of cards with friends"
    objects:
      - {name: board game, is_a: [game, games]}
      - {name: playing cards, is_a: [cards, deck]}
      - {name: dice, is_a: [die], default: false}

  - name: jigsaw puzzles
    cues: [jigsaw puzzle, thousand pieces, puzzle pieces, do a puzzle]
    phrases:
      - "spend the evening doing a big jigsaw"
    objects:
      - {name: puzzle, is_a: [game, jigsaw]}

  - name: fishing
    cues: [fishing, go fishing, angling, catch some fish, fishing trip, cast a line, trout]
    phrases:
      - "going fishing at the lake this weekend"
      - "try to catch a trout in the river"
    objects:
      - {name: fishing rod, is_a: [rod, pole]}
      - {name: tackle box, is_a: [box]}
      - {name: bait, is_a: [worms, lure], default: false}
      - {name: fishing net, is_a: [net], default: false}

  # --- music and recording
  - name: guitar practice
    cues: [play the guitar, guitar practice, guitar lesson, strum, chords]
    phrases:
      - "practise some songs on the guitar"
    objects:
      - {name: guitar, is_a: [instrument]}
      - {name: sheet music, is_a: [music, score, notes], default: false}

  - name: piano practice
    cues: [piano lesson, practise the piano, practice the piano, play the piano, piano practice]
    phrases:
      - "my piano lesson is in an hour"
    objects:
      - {name: piano, is_a: [instrument, keyboard]}
      - {name: sheet music, is_a: [music, score, notes]}

  - name: rehearsal
    cues: [band practice, rehearsal, rehearse, orchestra, recital, choir practice, concert tonight]
    phrases:
      - "the orchestra rehearses tonight"
      - "practising for the school concert"
    objects:
      - {name: sheet music, is_a: [music, score, notes]}
      - {name: music stand, is_a: [stand]}

  - name: recording
    cues: [podcast, record my voice, voice-over, voiceover, karaoke, sing along, singing, record a song, audio recording]
    phrases:
      - "record an episode of my podcast"
      - "sing karaoke with friends"
    objects:
      - {name: microphone, is_a: [mic]}
      - {name: headphones, is_a: [headset], default: false}

  - name: vinyl records
    cues: [vinyl, put on a record, play a record, old records, record collection]
    phrases:
      - "listen to my old vinyl albums"
    objects:
      - {name: record player, is_a: [turntable, player]}
    room_hint: living room

  - name: music out loud
    cues: [dance party, music out loud, blast some music, play music for everyone, music at the party, tunes]
    phrases:
      - "play music loud enough for everyone at the party"
    objects:
      - {name: bluetooth speaker, is_a: [speaker, speakers]}

  # --- sports and exercise
  - name: basketball
    cues: [shoot hoops, shoot some hoops, pickup game, basketball game, basketball practice]
    phrases:
      - "play a game of basketball at the court"
    objects:
      - {name: basketball, is_a: [ball]}

  - name: baseball
    cues: [baseball practice, batting practice, little league, baseball game]
    phrases:
      - "my son has baseball practice after school"
    objects:
      - {name: baseball bat, is_a: [bat]}
      - {name: baseball glove, is_a: [glove, mitt]}
      - {name: baseball, is_a: [ball], default: false}

  - name: golf
    cues: [golf, driving range, tee off, putting green, round of golf, nine holes]
    phrases:
      - "play a round of golf on sunday"
    objects:
      - {name: golf club, is_a: [club, clubs]}
      - {name: golf ball, is_a: [ball, balls]}

  - name: boxing
    cues: [boxing, sparring, punch bag, kickboxing, boxing class]
    phrases:
      - "a boxing session at the gym"
    objects:
      - {name: boxing gloves, is_a: [gloves], wear: true}
      - {name: punching bag, is_a: [bag], default: false}
    room_hint: gym

  - name: muscle recovery
    cues: [sore muscles, stiff muscles, muscles ache, aching muscles, tight muscles, tight calves, aching legs, massage my legs, massage the muscles]
    phrases:
      - "my legs are stiff and sore after the long run"
      - "loosen up tight muscles after training"
    objects:
      - {name: foam roller, is_a: [roller]}
    room_hint: gym

  - name: cardio
    cues: [cardio, indoor run, burn calories, run indoors, indoor cycling, spinning class]
    phrases:
      - "get some cardio in without going outside"
    objects:
      - {name: treadmill, is_a: [machine]}
      - {name: exercise bike, is_a: [bike, machine], default: false}
    room_hint: gym

  - name: surfing
    cues: [surf, surfing, catch some waves, surf lesson]
    phrases:
      - "go surfing in the morning waves"
    objects:
      - {name: surfboard, is_a: [board]}
      - {name: wetsuit, is_a: [suit, outfit], wear: true}

  - name: snorkelling
    cues: [snorkel, snorkelling, snorkeling, coral reef, look at the fish underwater]
    phrases:
      - "swim over the reef and look at the fish underwater"
    objects:
      - {name: snorkel, is_a: [tube]}
      - {name: flippers, is_a: [fins], wear: true}
      - {name: swimming goggles, is_a: [goggles, glasses], wear: true, default: false}

  - name: skiing
    cues: [ski, skiing, ski trip, ski slopes, slopes, snowboarding, ski holiday]
    phrases:
      - "going skiing in the mountains next week"
      - "a day on the snowy slopes"
    objects:
      - {name: skis, is_a: [ski]}
      - {name: ski goggles, is_a: [goggles, glasses], wear: true}
      - {name: winter gloves, is_a: [gloves], attributes: [warm], wear: true, default: false}
      - {name: snowboard, is_a: [board], default: false}

  - name: ice skating
    cues: [ice skating, skating rink, ice rink, go skating]
    phrases:
      - "skating on the frozen pond"
    objects:
      - {name: ice skates, is_a: [skates]}

  - name: roller skating
    cues: [roller skating, roller disco, rollerblading, rollerblade]
    phrases:
      - "roller skating along the promenade"
    objects:
      - {name: roller skates, is_a: [skates]}

  - name: skateboarding
    cues: [skate park, skatepark, skateboarding, ollie]
    phrases:
      - "going to the skate park to do tricks"
    objects:
      - {name: skateboard, is_a: [board]}
      - {name: helmet, is_a: [helmet], wear: true, default: false}

  - name: sledding
    cues: [sledding, sledging, toboggan, tobogganing, sledge]
    phrases:
      - "slide down the snowy hill with the kids"
    objects:
      - {name: sled, is_a: [sledge, toboggan]}

  - name: step counting
    cues: [count my steps, track my steps, step count, track my run, track my workout]
    phrases:
      - "keep track of how far I walk each day"
    objects:
      - {name: fitness tracker, is_a: [tracker, band, watch]}

  - name: timing
    cues: [time the race, time my laps, lap time, lap times, sprint, time how long, race against the clock]
    phrases:
      - "measure how fast the kids run the hundred metres"
    objects:
      - {name: stopwatch, is_a: [timer, watch]}

  - name: refereeing
    cues: [referee, blow the whistle, start the race, umpire, coach the team]
    phrases:
      - "referee the children's football game"
    objects:
      - {name: whistle, is_a: [whistle]}

  - name: paddling
    cues: [kayaking, canoeing, canoe trip, kayak trip, paddle down the river, paddling]
    phrases:
      - "paddle a kayak down the river"
    objects:
      - {name: kayak, is_a: [boat]}
      - {name: paddle, is_a: [oar]}
      - {name: life jacket, is_a: [vest, jacket], wear: true}

  - name: climbing
    cues: [rock climbing, climbing wall, bouldering, abseil, abseiling, climb the cliff]
    phrases:
      - "going rock climbing on the cliffs"
    objects:
      - {name: climbing rope, is_a: [rope]}
      - {name: carabiner, is_a: [clip, hook]}
      - {name: helmet, is_a: [helmet], wear: true, default: false}

  # --- outdoor recreation, camping and travel
  - name: navigating outdoors
    cues: [orienteering, find our way, lost in the woods, off the trail, which way is north, navigate the forest]
    phrases:
      - "find the way through the forest without a path"
    objects:
      - {name: hiking compass, is_a: [compass]}
      - {name: map, is_a: [map]}

  - name: night walk
    cues: [walk in the dark, night hike, night walk, after dark outside, pitch dark outside]
    phrases:
      - "walking through the dark woods at night"
    objects:
      - {name: headlamp, is_a: [light, lamp, torch, head torch]}
      - {name: flashlight, is_a: [light, lamp, torch], default: false}

  - name: cold drinks outdoors
    cues: [keep the drinks cold, keep the drinks cool, cold drinks, ice cold drinks, chilled drinks]
    phrases:
      - "keep the beers and sodas cold for the afternoon outside"
    objects:
      - {name: cooler, is_a: [cool box, icebox, box]}
      - {name: cooler bag, is_a: [bag], default: false}

  - name: road trip
    cues: [road trip, long drive, long car journey, drive across the country]
    phrases:
      - "a long car journey to the coast tomorrow"
    objects:
      - {name: snacks, is_a: [food]}
      - {name: water bottle, is_a: [bottle]}
      - {name: phone charger, is_a: [charger, cable], default: false}

  - name: boarding a flight
    cues: [boarding, board the plane, check in online, gate closes, departure lounge, security check]
    phrases:
      - "the plane leaves in two hours and I need to get through security"
    objects:
      - {name: boarding pass, is_a: [ticket, pass]}
      - {name: passport, is_a: [document, id]}

  - name: travelling abroad
    cues: [abroad, overseas, foreign sockets, different plugs, international trip, trip abroad]
    phrases:
      - "flying to another country where the plugs are different"
    objects:
      - {name: travel adapter, is_a: [adapter, plug]}
      - {name: passport, is_a: [document, id], default: false}

  - name: weekend away
    cues: [weekend away, weekend trip, short break, overnight bag, night away, city break]
    phrases:
      - "pack a small bag for two nights at a hotel"
    objects:
      - {name: duffel bag, is_a: [bag, holdall, overnight bag]}
      - {name: toothbrush, is_a: [brush], default: false}

  - name: public transport
    cues: [catch the train, train journey, take the bus, catch the bus, take the train, tram, subway, metro]
    phrases:
      - "ride the train into the city"
    objects:
      - {name: ticket, is_a: [pass, ticket]}
      - {name: wallet, is_a: [purse], default: false}

  - name: driving somewhere
    cues: [take the car, drive to work, drive into town, drive to the shop, drive there, go by car, give me a lift]
    phrases:
      - "I will drive us to the station"
    objects:
      - {name: car keys, is_a: [keys, key]}

  # --- parties and social occasions
  - name: wedding
    cues: [wedding, bride, groom, newlyweds, best man, bridesmaid, bridesmaids, wedding guest]
    phrases:
      - "we are guests at a wedding on saturday"
      - "getting dressed for my sister's wedding"
      - "a toast to the bride and groom"
    objects:
      - {name: suit, is_a: [jacket, coat, outfit, clothes], attributes: [formal], avoid: [hoodie, t-shirt, rain jacket], wear: true}
      - {name: dress shoes, is_a: [shoes, footwear], attributes: [formal, leather], avoid: [sneakers, sandals, rain boots], wear: true}
      - {name: gift, is_a: [present], default: false}
      - {name: tie, is_a: [tie], attributes: [formal], wear: true, default: false}
      - {name: champagne, is_a: [bubbly, sparkling wine], default: false}
      - {name: champagne flute, is_a: [glass, glasses, flute], default: false}

  - name: funeral
    cues: [funeral, memorial service, mourning, mourners, burial, pay our respects, pay my respects, pay his respects, pay her respects, cremation]
    phrases:
      - "going to a funeral tomorrow and dressing respectfully"
      - "attending the memorial service for a relative who died"
      - "wear something dark and sober to show respect"
    objects:
      - {name: suit, is_a: [jacket, coat, outfit, clothes], attributes: [formal, sober], avoid: [hoodie, t-shirt, rain jacket, costume], wear: true}
      - {name: dress shoes, is_a: [shoes, footwear], attributes: [formal, polished], avoid: [sneakers, sandals, flip flops], wear: true, default: false}
      - {name: tie, is_a: [tie], attributes: [formal], avoid: [bow tie], wear: true, default: false}
      - {name: tissues, is_a: [tissue, paper], default: false}

  - name: comforting someone
    cues: [in tears, sobbing, heartbroken, upset and crying, broke down in tears, grieving, bereaved]
    phrases:
      - "my friend is upset and crying"
      - "comfort someone who has had bad news"
    objects:
      - {name: tissues, is_a: [tissue, paper, handkerchief]}

  - name: welcoming new neighbours
    cues: [housewarming, house-warming, new neighbours, new neighbors, new neighbour, new neighbor, just moved in, moved in next door, welcome them to the street]
    phrases:
      - "new people have moved into the house next door"
      - "welcome the family who just moved onto our street"
      - "a housewarming party at a friend's new flat"
    objects:
      - {name: gift, is_a: [present, welcome gift]}
      - {name: plant, is_a: [houseplant, potted plant], default: false}
      - {name: cookies, is_a: [biscuits, treats], default: false}

  - name: dinner party
    cues: [dinner party, hosting dinner, host a dinner, dinner guests, guests for dinner, having people over for dinner]
    phrases:
      - "we are hosting friends for dinner tonight"
      - "make the dining table look nice for our guests"
    objects:
      - {name: tablecloth, is_a: [cloth, cover]}
      - {name: napkin, is_a: [napkins, serviette]}
      - {name: wine glass, is_a: [glass, glasses], default: false}
    room_hint: dining room

  - name: refreshments for guests
    cues: [refreshments, thirsty guests, offer them a drink, offer him a drink, offer her a drink, something cold to drink]
    phrases:
      - "the visitors are thirsty after their journey"
      - "offer the guests something to drink"
    objects:
      - {name: glass, is_a: [glasses, cup]}
      - {name: water pitcher, is_a: [jug, pitcher, carafe]}
      - {name: juice, is_a: [juice], default: false}

  - name: baby shower
    cues: [baby shower, gender reveal, expecting a baby, new baby in the family]
    phrases:
      - "a party to celebrate the baby that is on the way"
    objects:
      - {name: gift, is_a: [present]}
      - {name: balloon, is_a: [decoration, decorations], default: false}

  - name: anniversary
    cues: [anniversary, wedding anniversary, years together, years married]
    phrases:
      - "it is our tenth wedding anniversary today"
    objects:
      - {name: gift, is_a: [present]}
      - {name: flowers, is_a: [flower], default: false}
      - {name: champagne, is_a: [bubbly, sparkling wine], default: false}

  - name: hospital visit
    cues: [in hospital, in the hospital, get well, get-well, visit a patient, hospital visit, recovering from surgery]
    phrases:
      - "visiting a friend who is recovering in hospital"
    objects:
      - {name: flowers, is_a: [flower]}
      - {name: magazine, is_a: [reading], default: false}

  - name: date
    cues: [first date, date night, going on a date, hot date, blind date]
    phrases:
      - "I have a date this evening and want to look and smell my best"
    objects:
      - {name: perfume, is_a: [fragrance, scent, cologne]}
      - {name: dress shoes, is_a: [shoes, footwear], wear: true, default: false}

  - name: prayer
    cues: [pray, praying, prayer time, time to pray, salah, namaz, daily prayers]
    phrases:
      - "it is time for the afternoon prayer"
    objects:
      - {name: prayer mat, is_a: [mat, rug]}

  - name: church service
    cues: [church, sunday service, chapel, synagogue, mosque, temple, worship]
    phrases:
      - "dress nicely for the sunday church service"
      - "going to the temple for a religious ceremony"
    objects:
      - {name: suit, is_a: [jacket, coat, outfit, clothes], attributes: [formal], avoid: [hoodie, t-shirt], wear: true}
      - {name: dress shoes, is_a: [shoes, footwear], attributes: [formal], avoid: [sneakers, flip flops], wear: true, default: false}

  - name: diwali
    cues: [diwali, festival of lights, lantern festival, hanukkah, chanukah]
    phrases:
      - "light up the house for the festival of lights"
    objects:
      - {name: lantern, is_a: [light, lamp]}
      - {name: gift, is_a: [present], default: false}
      - {name: fairy lights, is_a: [lights], default: false}

  - name: watching the game
    cues: [watch the match, watch the game, the big game, super bowl, cup final, world cup]
    phrases:
      - "friends are coming over to watch the football on tv"
    objects:
      - {name: snacks, is_a: [food, nibbles]}
      - {name: remote control, is_a: [remote, controller], default: false}
    room_hint: living room

  - name: costume party
    cues: [costume party, fancy dress, dress up as, themed party, masquerade]
    phrases:
      - "we need an outfit for the fancy dress party"
    objects:
      - {name: costume, is_a: [outfit, clothes, disguise], wear: true}

  # --- more social occasions (round 5): visiting, condolences, care, work milestones, ceremonies
  - name: visiting as a guest
    cues: [hostess gift, host gift, for the hosts, for our hosts]
    phrases:
      - "we are invited to someone's home and should bring a small present for the hosts"
      - "visiting friends for dinner and not wanting to turn up without anything"
      - "bringing a little something when going round to someone's house"
    objects:
      - {name: flowers, is_a: [flower]}
      - {name: wine bottle, is_a: [wine, bottle], default: false}
      - {name: chocolate, is_a: [chocolates, sweets], default: false}

  - name: condolences
    cues: [condolences, condolence, sympathies, passed away, lost his wife, lost her husband, lost their father, lost their mother]
    phrases:
      - "a friend's mother passed away and I want to express my sympathy"
      - "send a message of support to a family that is grieving"
      - "somebody close to her died and I want to show I care"
    objects:
      - {name: flowers, is_a: [flower]}

  - name: caring for an elderly relative
    cues: [elderly relative, elderly parent, elderly mother, elderly father, elderly grandmother, elderly grandfather]
    phrases:
      - "looking after an old relative who lives with us"
      - "make grandad comfortable in his armchair in the evening"
      - "an older person who gets chilly sitting still"
    objects:
      - {name: blanket, is_a: [blanket, throw]}
      - {name: slippers, is_a: [shoes, footwear], wear: true, default: false}
      - {name: reading glasses, is_a: [glasses, spectacles], default: false}
      - {name: cushion, is_a: [pillow, cushion], default: false}

  - name: new colleague
    cues: [new colleague, new starter, new hire, new employee, first day at work, first day at the office, onboarding]
    phrases:
      - "a new member of the team starts on monday and needs a desk set up"
      - "get a workspace ready for someone joining the company"
    objects:
      - {name: pen, is_a: [pen]}
      - {name: notebook, is_a: [notebook, pad]}
      - {name: name tag, is_a: [badge, tag], default: false}

  - name: leaving do
    cues: [leaving do, farewell party, retirement party, retiring, retirement, last day at work, last day at the office, going-away party, leaving party]
    phrases:
      - "a colleague is leaving the company and we are saying goodbye"
      - "celebrate a coworker who is retiring after many years"
    objects:
      - {name: gift, is_a: [present]}

  - name: engagement
    cues: [propose to her, propose to him, marriage proposal, pop the question, popping the question, getting engaged, got engaged, engagement party]
    phrases:
      - "I am going to ask my partner to marry me tonight"
      - "planning to propose at dinner"
    objects:
      - {name: ring, is_a: [ring, engagement ring]}
      - {name: flowers, is_a: [flower], default: false}
      - {name: champagne, is_a: [bubbly, sparkling wine], default: false}

  - name: christening
    cues: [christening, baptism, baptised, baptized, naming ceremony, bar mitzvah, bat mitzvah, first communion]
    phrases:
      - "the baby is being baptised at church on sunday"
      - "a religious ceremony for a child of the family"
    objects:
      - {name: gift, is_a: [present]}
      - {name: suit, is_a: [jacket, outfit, clothes], attributes: [formal], wear: true, default: false}

  - name: parents' day
    cues: [mother's day, mothers day, mothers' day, father's day, fathers day, fathers' day]
    phrases:
      - "it is a day to celebrate mum and show her we love her"
      - "doing something nice for dad on his special day"
    objects:
      - {name: gift, is_a: [present]}
      - {name: flowers, is_a: [flower], default: false}

  - name: making amends
    cues: [make it up to her, make it up to him, make it up to them, say sorry, apologise to, apologize to]
    phrases:
      - "I forgot our plans and want to say sorry to my partner"
      - "show someone I regret upsetting them"
    objects:
      - {name: flowers, is_a: [flower]}
      - {name: chocolate, is_a: [chocolates, sweets], default: false}

  # --- emergencies and safety
  - name: flooding
    cues: [rising water, flood barrier, water coming in, water is coming in, flood water, floodwater]
    phrases:
      - "the river is rising and water might come under the door"
    objects:
      - {name: sandbag, is_a: [bag, sandbags, barrier]}
      - {name: bucket, is_a: [bucket], default: false}

  - name: calling for help
    cues: [call for help, signal for help, attract attention, signal the rescuers, stranded, trapped]
    phrases:
      - "make noise so rescuers can find us"
    objects:
      - {name: whistle, is_a: [whistle]}
      - {name: flashlight, is_a: [light, lamp, torch], default: false}

  - name: search and rescue
    cues: [search and rescue, search party, rescue team, missing hiker, lost hiker, missing person, hiker is overdue, overdue on the trail, overdue on the trails, went missing on the trail, has not come back from the hike]
    phrases:
      - "a hiker went missing in the mountains and the rangers are organising a search"
      - "someone is lost somewhere on the trails and we have to coordinate the search teams"
    objects:
      - {name: radio, is_a: [radio, walkie-talkie]}
      - {name: map, is_a: [map]}
      - {name: flashlight, is_a: [light, lamp, torch], default: false}
      - {name: whistle, is_a: [whistle], default: false}

  - name: chemical handling
    cues: [chemical spill, hazardous, toxic fumes, fumes, chemicals, corrosive, solvent]
    phrases:
      - "handle the cleaning chemicals safely"
      - "an acid leaked from a container in the store"
    objects:
      - {name: rubber gloves, is_a: [gloves], avoid: [winter gloves, gardening gloves], wear: true}
      - {name: safety goggles, is_a: [goggles, glasses], avoid: [sunglasses], wear: true}
      - {name: face mask, is_a: [mask], wear: true, default: false}

  - name: loud noise
    cues: [loud machinery, noisy machines, jackhammer, too loud, deafening, very noisy, drilling noise]
    phrases:
      - "the machines in the workshop are deafening"
    objects:
      - {name: earmuffs, is_a: [ear protection, hearing protection, protectors], wear: true}
      - {name: ear plugs, is_a: [plugs, earplugs], default: false}

  - name: being seen at night
    cues: [cycle at night, be seen in the dark, visible at night, walk along the road at night, dark country road]
    phrases:
      - "make sure the cars can see you on the road after dark"
    objects:
      - {name: safety vest, is_a: [vest], wear: true}
      - {name: flashlight, is_a: [light, lamp, torch], default: false}

  - name: locked out
    cues: [locked out, lost my keys, spare key, can't get in, locked myself out]
    phrases:
      - "I can't get into the house without my key"
    objects:
      - {name: keys, is_a: [key]}

  # --- industrial sites and warehouses
  - name: heavy boxes
    cues: [heavy boxes, move the boxes, stack of boxes, carry the crates, move the crates, shift the boxes, heavy crates]
    phrases:
      - "move a stack of heavy boxes across the warehouse"
    objects:
      - {name: hand truck, is_a: [trolley, dolly, cart]}
      - {name: work gloves, is_a: [gloves], wear: true, default: false}
    room_hint: warehouse

  - name: stocktaking
    cues: [stocktake, stock take, inventory, count the stock, stock check]
    phrases:
      - "count everything on the shelves for the inventory"
    objects:
      - {name: clipboard, is_a: [board]}
      - {name: pen, is_a: [pen, pencil], default: false}
    room_hint: warehouse

  - name: cordoning off
    cues: [cordon off, block off the area, wet floor, keep people away, hazard area, mark off the area, closed off]
    phrases:
      - "keep people away from the slippery area"
    objects:
      - {name: traffic cone, is_a: [cone, cones, marker]}
      - {name: sign, is_a: [warning sign], default: false}

  - name: water shut-off
    cues: [shut off the water, turn off the water, main valve, water main, stopcock, shut-off valve]
    phrases:
      - "stop the water supply to the building"
    objects:
      - {name: valve, is_a: [tap, valve]}

  - name: machine stop
    cues: [emergency stop, shut down the machine, stop the machine, production line, conveyor stopped, machine stopped]
    phrases:
      - "the machine on the line must be switched off now"
    objects:
      - {name: control panel, is_a: [panel, controls, switch]}

  - name: concrete work
    cues: [pour concrete, mix concrete, mix the cement, lay bricks, bricklaying, build a wall]
    phrases:
      - "mix cement to build a low brick wall"
    objects:
      - {name: concrete mixer, is_a: [mixer, machine]}
      - {name: cement bag, is_a: [cement, bag]}
      - {name: trowel, is_a: [tool], default: false}

  - name: covering outdoors
    cues: [tarpaulin, cover the firewood, cover the woodpile, cover it from the rain, keep the rain off]
    phrases:
      - "put a cover over the logs so the rain doesn't soak them"
    objects:
      - {name: tarp, is_a: [cover, sheet, tarpaulin]}

  - name: refuelling
    cues: [out of fuel, refuel, refill the generator, petrol, gasoline, diesel, ran out of gas]
    phrases:
      - "the lawn mower and generator need more fuel"
    objects:
      - {name: fuel can, is_a: [can, jerrycan, gas can]}

  # --- cars and bikes
  - name: changing a wheel
    cues: [change the wheel, change a wheel, change the tyre, change the tire, spare wheel, puncture, punctured tyre, punctured tire]
    phrases:
      - "the car has a puncture and the wheel must be swapped"
      - "put the spare wheel on the car at the side of the road"
    objects:
      - {name: car jack, is_a: [jack, tool]}
      - {name: spare tire, is_a: [tire, tyre, wheel, spare]}

  - name: towing
    cues: [tow the car, tow it, stuck in the mud, towing, pull the car out]
    phrases:
      - "the car is stuck in the mud and must be pulled out"
    objects:
      - {name: tow rope, is_a: [rope]}

  - name: motorbike ride
    cues: [motorbike, motorcycle ride, ride the motorbike, biker, ride pillion]
    phrases:
      - "going for a ride on the motorcycle"
    objects:
      - {name: helmet, is_a: [helmet], avoid: [bike helmet, hard hat], wear: true}
      - {name: leather jacket, is_a: [jacket, coat], wear: true}

  # --- electronics and computers
  - name: internet trouble
    cues: [wi-fi, wifi, internet is down, no internet, internet keeps dropping, connection keeps dropping, internet connection, network is down]
    phrases:
      - "the internet stopped working at home"
      - "the wireless connection keeps cutting out"
    objects:
      - {name: router, is_a: [box, hub, wifi box]}
      - {name: modem, is_a: [box], default: false}
    room_hint: office

  - name: watching a dvd
    cues: [dvd, dvds, blu-ray, bluray]
    phrases:
      - "put a film disc in the player"
    objects:
      - {name: dvd player, is_a: [player]}
      - {name: remote control, is_a: [remote, controller], default: false}
    room_hint: living room

  - name: video games
    cues: [video games, video game, gaming, play games on the tv, play on the console, playstation, xbox, nintendo]
    phrases:
      - "the kids want to play video games"
    objects:
      - {name: game console, is_a: [console]}
      - {name: video game controller, is_a: [controller, gamepad]}
    room_hint: living room

  - name: e-books
    cues: [e-book, ebook, ebooks, kindle, read on the train]
    phrases:
      - "read a digital book on a screen"
    objects:
      - {name: e-reader, is_a: [reader, tablet]}

  - name: charging on the go
    cues: [phone will die, charge on the go, charge my phone on the train, no socket on the train, battery will run out]
    phrases:
      - "my phone will run out of charge while I am out all day"
    objects:
      - {name: power bank, is_a: [battery, charger]}

  - name: livestreaming
    cues: [livestream, live stream, livestreaming, go live, vlog, vlogging]
    phrases:
      - "broadcast a live video online"
    objects:
      - {name: webcam, is_a: [camera]}
      - {name: microphone, is_a: [mic]}

  # --- mail and parcels
  - name: opening a parcel
    cues: [open the package, open the parcel, open the box, unbox, unboxing, cut the tape on]
    phrases:
      - "slice through the tape on a cardboard delivery box"
    objects:
      - {name: utility knife, is_a: [knife, cutter, box cutter]}
      - {name: scissors, is_a: [tool], default: false}

  - name: postcards
    cues: [postcard, postcards, write home, greetings from]
    phrases:
      - "send a card home from the holiday"
    objects:
      - {name: postcard, is_a: [card]}
      - {name: stamp, is_a: [stamp]}
      - {name: pen, is_a: [pen, pencil], default: false}

# uses: what an object is for, in a few plain words (general commonsense, written for a broad part
#   of the vocabulary at once, not for any evaluation set). The reasoner embeds "NAME: USE" so a
#   purpose ("something to cut paper with") can be matched to the object that serves it.
uses:
  # clothing and footwear
  jacket: "outerwear worn over clothes"
  coat: "warm outerwear for going outside"
  rain jacket: "waterproof jacket that keeps you dry in the rain"
  winter coat: "warm insulated coat for freezing cold weather"
  windbreaker: "light jacket against the wind"
  leather jacket: "fashionable leather outerwear"
  blazer: "smart jacket for the office"
  suit: "formal outfit for business, weddings, funerals and other formal events"
  sweater: "warm knitted top"
  hoodie: "casual hooded top"
  t-shirt: "casual short-sleeved top"
  shirt: "top with buttons and a collar"
  dress: "one-piece garment for women"
  evening gown: "long formal dress for a gala"
  jeans: "casual denim trousers"
  trousers: "clothing for the legs"
  shorts: "short trousers for warm weather"
  pajamas: "clothes to sleep in"
  bathrobe: "soft robe to wrap yourself in after a bath or shower"
  swimsuit: "clothing to swim in"
  wetsuit: "rubber suit for surfing or diving in cold water"
  overalls: "protective work clothing"
  apron: "protects clothes while cooking"
  uniform: "standard clothing for work or school"
  costume: "clothes to dress up as a character"
  socks: "worn on the feet inside shoes"
  wool socks: "warm thick socks for cold feet"
  tie: "formal neckwear worn with a shirt"
  bow tie: "formal neckwear for a tuxedo"
  scarf: "keeps the neck warm in the cold"
  gloves: "keep the hands warm or protected"
  winter gloves: "warm gloves for cold hands"
  gardening gloves: "protect the hands while gardening"
  rubber gloves: "protect the hands while washing up and cleaning"
  work gloves: "protect the hands during heavy work"
  oven mitt: "hold hot pans from the oven"
  belt: "holds trousers up"
  hat: "worn on the head"
  sun hat: "shades the face from the sun"
  rain hat: "waterproof hat for the rain"
  beanie: "warm knitted hat for cold weather"
  baseball cap: "casual cap that shades the eyes"
  helmet: "protects the head from impacts"
  bike helmet: "protects the head while cycling"
  hard hat: "protects the head on a construction site"
  ski goggles: "protect the eyes while skiing"
  swimming goggles: "protect the eyes while swimming"
  safety goggles: "protect the eyes from flying debris and chemicals"
  earmuffs: "protect the ears from loud noise or cold"
  ear plugs: "block noise to sleep or protect hearing"
  face mask: "covers the mouth and nose against germs"
  dust mask: "protects the lungs from dust"
  shoes: "footwear for walking"
  rain boots: "waterproof rubber boots for rain and puddles"
  snow boots: "warm waterproof boots for snow"
  hiking boots: "sturdy boots for walking on trails"
  work boots: "protective boots for heavy work"
  boots: "sturdy footwear"
  dress shoes: "polished formal shoes worn with a suit"
  high heels: "elegant women's shoes"
  sneakers: "casual sports shoes"
  running shoes: "shoes for jogging and running"
  sandals: "open shoes for hot weather"
  flip flops: "light sandals for the beach or pool"
  slippers: "soft, warm and cosy shoes for the feet, worn indoors at home"
  ice skates: "skate on ice"
  roller skates: "skate on wheels"
  cleats: "shoes with studs for playing football"
  # accessories and personal items
  umbrella: "keeps you dry in the rain"
  sunglasses: "protect the eyes from bright sun"
  eyeglasses: "help you see clearly"
  reading glasses: "glasses that help your eyes focus on small print up close"
  watch: "tells the time on your wrist"
  wallet: "carries money and cards"
  purse: "small bag for money and personal things"
  handbag: "bag to carry personal things"
  backpack: "bag carried on the back to carry your things, books and school supplies"
  briefcase: "case to carry documents to work"
  suitcase: "luggage to pack clothes for a trip"
  duffel bag: "large bag to carry sports gear or clothes"
  tote bag: "open bag to carry shopping"
  shopping bag: "carry groceries home"
  keys: "lock and unlock doors"
  car keys: "start and unlock the car"
  passport: "identity document for travelling abroad"
  id card: "proves who you are"
  credit card: "pay for things"
  ticket: "lets you enter or travel"
  phone: "call people and send messages"
  phone charger: "charge the phone battery"
  power bank: "portable battery to charge devices"
  earbuds: "listen to music privately"
  headphones: "listen to music or calls"
  necklace: "jewellery worn around the neck"
  ring: "jewellery worn on a finger"
  handkerchief: "wipe your nose or face"
  badge: "shows identity or membership"
  # toiletries and grooming
  toothbrush: "brush your teeth"
  toothpaste: "clean teeth with a toothbrush"
  dental floss: "clean between the teeth"
  soap: "wash your hands and body"
  shampoo: "wash your hair"
  conditioner: "make hair soft after washing"
  towel: "dry yourself off after washing"
  bath towel: "dry your body after a bath or shower"
  hand towel: "dry your hands"
  beach towel: "lie on at the beach and dry off after swimming"
  washcloth: "wash your face and body"
  sponge: "scrub and soak up water"
  razor: "shave hair"
  shaving cream: "lather for shaving"
  deodorant: "stop body odour"
  perfume: "fragrance to make you smell nice"
  lotion: "moisturise dry skin"
  sunscreen: "protect the skin from sunburn"
  lip balm: "soothe dry lips"
  hairbrush: "brush and untangle hair"
  comb: "comb hair neatly"
  hair dryer: "dry wet hair with hot air"
  nail clippers: "trim fingernails"
  tweezers: "pluck hairs and remove splinters"
  cotton swabs: "clean ears and apply ointment"
  mirror: "see your reflection"
  toilet paper: "wipe after using the toilet"
  tissues: "blow your nose or wipe away tears"
  wet wipes: "wipe hands and faces clean"
  hand sanitizer: "disinfect your hands"
  bathroom scale: "weigh yourself"
  plunger: "unblock a clogged toilet or drain"
  # medical and safety
  first aid kit: "treat cuts, burns and small injuries"
  bandage: "cover and wrap a wound"
  gauze: "dress a bleeding wound"
  antiseptic: "clean a wound to prevent infection"
  thermometer: "measure body temperature for a fever"
  medicine: "treat illness and pain"
  cough syrup: "soothe a cough"
  ice pack: "cool a bruise or swelling"
  heating pad: "warm sore muscles"
  crutches: "support walking with an injured leg"
  wheelchair: "move around when you cannot walk"
  walking cane: "walking aid: a stick to lean on for support while walking"
  inhaler: "relieve asthma and help you breathe"
  eye drops: "soothe dry eyes"
  face shield: "protect the face from splashes and sparks"
  fire extinguisher: "spray to put out a fire or flames"
  fire blanket: "smother a small fire"
  smoke detector: "warn of smoke and fire"
  emergency kit: "supplies for an emergency"
  whistle: "make a loud signal"
  flashlight: "handheld light to see in the dark"
  headlamp: "light worn on the head to see in the dark"
  lantern: "portable light for camping"
  firewood: "logs of dry wood to burn in a campfire, a stove or a fireplace"
  candle: "gives soft light and a cosy mood"
  matches: "light a fire or a candle"
  lighter: "light a flame"
  batteries: "power small devices"
  life jacket: "keeps you afloat and safe if the boat tips over or capsizes, or you fall into the water"
  safety vest: "bright reflective high-visibility vest that makes the wearer visible to drivers and traffic"
  # kitchen
  refrigerator: "keep food cold and fresh"
  freezer: "keep food frozen"
  stove: "cook food in pots and pans"
  oven: "bake and roast food"
  microwave: "heat up food quickly"
  toaster: "toast slices of bread"
  kettle: "boil water for tea"
  coffee maker: "brew coffee"
  blender: "blend fruit into smoothies and purée food"
  food processor: "chop and mix food"
  mixer: "whisk batter and dough"
  juicer: "squeeze juice from fruit"
  rice cooker: "cook rice automatically"
  dishwasher: "wash dirty dishes"
  sink: "wash hands and dishes with running water"
  frying pan: "fry eggs and food"
  saucepan: "boil and heat food on the stove"
  stock pot: "cook soup and stock"
  baking tray: "bake cookies in the oven"
  mixing bowl: "large bowl to mix ingredients in"
  bowl: "hold soup or cereal"
  plate: "serve and eat food from"
  cup: "drink from"
  mug: "drink hot coffee or tea from"
  glass: "drink water or juice from"
  wine glass: "drink wine from"
  water bottle: "carry water to drink"
  thermos: "insulated flask that keeps drinks hot or cold for hours"
  teapot: "brew and pour tea"
  jug: "pour water or milk"
  fork: "eat food"
  knife: "cut food"
  spoon: "eat soup and stir"
  chopsticks: "eat food in east asian style"
  chef's knife: "chop vegetables and meat"
  bread knife: "slice bread"
  cutting board: "board to chop food on"
  spatula: "flip food in a pan"
  wooden spoon: "stir food while cooking"
  whisk: "beat eggs and cream"
  ladle: "serve soup into bowls"
  tongs: "grab hot food"
  rolling pin: "roll out dough"
  grater: "grate cheese"
  peeler: "peel the skin off vegetables and fruit"
  colander: "drain pasta"
  can opener: "open tin cans"
  bottle opener: "open bottles of beer"
  corkscrew: "pull the cork out of a wine bottle"
  measuring cup: "measure ingredients for baking"
  kitchen scale: "weigh ingredients"
  timer: "count down the cooking time"
  napkin: "wipe your mouth while eating"
  tablecloth: "cover the dining table"
  tray: "carry food and drinks"
  lunch box: "carry a packed lunch"
  food container: "store leftover food"
  aluminum foil: "wrap food"
  paper towels: "wipe up spills"
  dish soap: "wash dishes"
  dish towel: "dry dishes"
  trash bag: "line the bin and throw away rubbish"
  trash bin: "throw away rubbish"
  recycling bin: "collect recycling"
  # furniture
  chair: "sit on"
  armchair: "sit comfortably and relax"
  office chair: "sit at a desk"
  folding chair: "extra seat that folds away"
  rocking chair: "rock gently while sitting"
  stool: "simple seat without a back"
  step stool: "stand on to reach high shelves"
  bench: "long seat for several people"
  sofa: "sit and relax in the living room"
  recliner: "lean back and relax"
  table: "put things on and eat at"
  dining table: "eat meals at"
  coffee table: "low table in front of the sofa"
  desk: "work and study at"
  bed: "sleep in"
  crib: "baby sleeps in it"
  mattress: "sleep on"
  pillow: "rest your head while sleeping"
  cushion: "soft support on a sofa"
  blanket: "keep warm in bed or on the sofa"
  duvet: "warm bed cover"
  sleeping bag: "sleep in outdoors while camping"
  wardrobe: "hang and store clothes"
  dresser: "store folded clothes"
  cabinet: "store things behind doors"
  bookshelf: "hold books"
  shelf: "put things on"
  shoe rack: "store shoes"
  coat rack: "hang coats"
  drawer: "store small things"
  storage box: "store and keep things"
  hammock: "swing and relax outdoors"
  high chair: "seat for a baby to eat"
  # decor and household
  lamp: "light up a room"
  desk lamp: "light for reading and working at a desk"
  light bulb: "fits a lamp to give light"
  night light: "dim light that comforts a child who is afraid of the dark"
  curtains: "cover the window and block light"
  rug: "covers the floor"
  clock: "tells the time"
  alarm clock: "wakes you up in the morning"
  picture frame: "display a photo on the wall"
  painting: "decorate the wall"
  vase: "hold flowers"
  plant: "decorate a room with greenery"
  flowers: "a pretty gift for someone, or to brighten up a room"
  bouquet: "bunch of flowers to give as a gift"
  fireplace: "burn wood to heat the room"
  heater: "warm up a cold room"
  fan: "cool you down on a hot day"
  air conditioner: "cool the air in hot weather"
  humidifier: "add moisture to dry air"
  photo album: "keep printed photos"
  # cleaning and laundry
  broom: "sweep the floor"
  dustpan: "collect swept dirt"
  mop: "clean a wet floor and mop up a spill"
  bucket: "carry water"
  vacuum cleaner: "clean dust from carpets and floors"
  duster: "remove dust from shelves and furniture"
  scrub brush: "scrub dirty surfaces"
  cleaning cloth: "wipe surfaces clean"
  spray bottle: "spray water or cleaner"
  bleach: "disinfect and whiten"
  glass cleaner: "clean windows and mirrors"
  laundry basket: "carry dirty clothes"
  laundry detergent: "wash clothes"
  washing machine: "wash dirty clothes"
  tumble dryer: "dry washed clothes"
  clothes hanger: "hang up a shirt or dress"
  clothes pegs: "pin washing on the line"
  iron: "press wrinkles out of clothes"
  ironing board: "iron clothes on"
  lint roller: "remove lint and hair from clothes"
  sewing kit: "small kit for mending clothes"
  needle: "sew with thread"
  thread: "sew a button back on"
  sewing machine: "sew fabric quickly"
  yarn: "knit or crochet with"
  knitting needles: "knit yarn into a scarf or sweater"
  # tools and hardware
  toolbox: "keep tools together"
  hammer: "drive nails into wood and walls"
  mallet: "pound pegs and chisels without damage"
  screwdriver: "turn screws in and out"
  wrench: "tighten and loosen nuts and bolts"
  adjustable wrench: "grip nuts of different sizes"
  pipe wrench: "grip and turn pipes"
  allen key: "turn hex screws in flat-pack furniture"
  pliers: "grip and bend wire"
  wire cutters: "cut wire"
  measuring tape: "measure lengths and distances, even around round things"
  ruler: "draw straight lines and measure short lengths on paper"
  yardstick: "long stick to measure a yard"
  spirit level: "check that a shelf is level"
  saw: "cut wood"
  hacksaw: "cut metal"
  chainsaw: "cut down trees and logs"
  power drill: "drill or bore holes in walls and wood, and drive screws"
  drill bits: "spare cutting tips fitted into a power drill"
  sander: "smooth wood"
  chisel: "carve wood"
  utility knife: "cut cardboard and open boxes"
  scissors: "cut paper and string"
  crowbar: "pry things open"
  axe: "chop firewood"
  clamp: "hold pieces together while glue dries"
  workbench: "work on projects"
  nails: "fasten wood together with a hammer"
  screws: "fasten things with a screwdriver"
  bolts: "fasten metal parts with nuts"
  duct tape: "patch and tape things quickly"
  tape: "stick things together"
  glue: "stick things together"
  glue gun: "glue crafts with hot glue"
  soldering iron: "join electronic wires"
  multimeter: "measure voltage and current"
  extension cord: "reach a far power outlet"
  rope: "tie and pull things"
  zip ties: "bundle cables"
  padlock: "lock a gate, locker or shed"
  ladder: "climb up or stand on to reach high places such as the ceiling"
  wheelbarrow: "carry soil and heavy loads in the garden"
  hand truck: "move heavy boxes"
  paintbrush: "paint walls and pictures"
  paint roller: "paint a wall quickly"
  generator: "produce electricity during a power cut"
  air compressor: "inflate tyres and power air tools"
  welding mask: "protects the face and eyes from welding sparks"
  tool belt: "carry tools while working"
  safety harness: "stops a fall when working at height"
  # garden and outdoor
  garden hose: "water the garden"
  watering can: "water plants"
  sprinkler: "water the lawn"
  rake: "gather leaves"
  leaf blower: "blow leaves away"
  lawn mower: "cut the grass"
  hedge trimmer: "trim hedges"
  pruning shears: "cut branches and prune plants"
  shovel: "dig holes and move dirt"
  trowel: "dig small holes for planting"
  flower pot: "grow a plant in"
  seeds: "plant to grow flowers or vegetables"
  fertilizer: "feed plants"
  bird feeder: "feed wild birds"
  grill: "barbecue food outdoors"
  charcoal: "fuel a barbecue"
  patio umbrella: "shade over a patio table"
  picnic basket: "carry food for a picnic"
  picnic blanket: "sit on the grass for a picnic"
  cooler: "keep drinks cold outdoors"
  tent: "sleep outdoors while camping"
  camping stove: "cook food outdoors while camping"
  camp chair: "folding seat for camping"
  snow shovel: "clear snow from paths"
  ice scraper: "scrape ice off the car windscreen"
  sled: "slide down snowy hills"
  # vehicles and transport
  car: "drive to places"
  bicycle: "ride around"
  skateboard: "ride and do tricks"
  spare tire: "replace a flat tyre"
  bicycle pump: "inflate a flat bicycle tyre"
  car jack: "lift the car to change a wheel"
  jumper cables: "start a car with a dead battery"
  traffic cone: "mark off a road hazard or an area to keep vehicles and people out"
  boat: "travel on water"
  kayak: "paddle on a river"
  canoe: "paddle across a lake"
  paddle: "move a canoe or kayak through the water"
  oar: "row a boat"
  forklift: "lift heavy pallets in a warehouse"
  pallet: "stack goods for a forklift"
  pallet jack: "hand truck that lifts and moves pallets around a warehouse"
  shopping cart: "carry groceries in a shop"
  stroller: "push a baby around"
  car seat: "keep a child safe in the car"
  # office and school
  laptop: "portable computer to work on"
  computer: "work, browse and write"
  monitor: "computer screen"
  keyboard: "type on a computer"
  printer: "print documents"
  projector: "show slides or a film on a wall or screen"
  whiteboard: "write and draw during a meeting"
  marker: "write on a whiteboard"
  pen: "write with ink"
  pencil: "write and sketch"
  eraser: "rub out pencil marks"
  notebook: "write notes in"
  notepad: "jot down notes"
  sticky notes: "leave short reminders"
  paper: "write and print on"
  envelope: "mail a letter"
  stamp: "post a letter"
  greeting card: "send wishes for a birthday or celebration"
  folder: "keep papers together"
  stapler: "staple papers together"
  calculator: "do arithmetic"
  book: "a story or a novel to read"
  textbook: "study a school subject"
  dictionary: "look up words"
  magazine: "light reading with articles and photos to pass the time"
  newspaper: "read the news"
  map: "shows the trails and routes of an area; find the way and plan a route"
  diary: "write private thoughts"
  pencil case: "carry pens and pencils"
  protractor: "measure angles"
  compass: "draw circles"
  usb drive: "store and carry files"
  router: "box that provides the wifi internet at home"
  microphone: "record or amplify the voice"
  speaker: "play music out loud"
  tablet: "watch videos and read on a touch screen"
  e-reader: "read digital books"
  television: "watch shows and films"
  remote control: "change the tv channel"
  game console: "play video games"
  camera: "take photos"
  tripod: "hold a camera steady"
  binoculars: "see birds and things far away"
  telescope: "look at the moon and stars"
  microscope: "see tiny things"
  magnifying glass: "make small print look bigger"
  walkie-talkie: "talk by radio over a short distance"
  radio: "two-way radio to call people far away, a team or rescuers, and talk to them; also plays broadcasts"
  safe: "lock away valuables"
  # sports and leisure
  ball: "throw, kick and play"
  football: "kick in a football game"
  basketball: "ball for shooting hoops"
  baseball bat: "hit a baseball"
  tennis racket: "hit a tennis ball"
  tennis ball: "play tennis"
  golf club: "hit a golf ball"
  frisbee: "flying disc to throw and catch with friends"
  kite: "fly in the wind"
  jump rope: "skip for exercise"
  yoga mat: "do yoga and stretching on"
  dumbbells: "lift weights to build muscle"
  exercise bike: "cycle indoors for exercise"
  treadmill: "run or walk indoors for exercise"
  punching bag: "practise boxing punches"
  stopwatch: "time a race or a game"
  surfboard: "ride ocean waves"
  snorkel: "breathe while swimming face down"
  fishing rod: "catch fish from a lake, river or the sea"
  tackle box: "store fishing hooks and lures"
  fishing net: "scoop up a caught fish"
  hiking poles: "support your steps on a hike"
  guitar: "play music by strumming its strings"
  piano: "play music on keys"
  chessboard: "play chess on"
  board game: "play a game with family"
  playing cards: "play card games"
  puzzle: "fit pieces together for fun"
  toy: "plaything for children"
  teddy bear: "soft stuffed toy for a child to cuddle"
  doll: "toy for pretend play"
  building blocks: "toy bricks to build with"
  balloon: "inflatable party decoration"
  gift: "a wrapped present to give someone on a special occasion or as a welcome"
  wrapping paper: "wrap a present"
  easel: "hold a canvas while painting"
  sketchbook: "draw sketches in"
  # pets and baby
  dog leash: "walk the dog"
  pet bowl: "feed a pet"
  pet carrier: "carry a pet to the vet"
  cat litter box: "tray of litter the cat uses as a toilet"
  aquarium: "glass tank to keep pet fish"
  baby bottle: "feed a baby milk"
  pacifier: "soothe a crying baby"
  diaper: "keep a baby dry"
  baby monitor: "listen to a sleeping baby"
  rattle: "toy that soothes and amuses a baby"
  # industrial and outdoor structures
  pipe: "carry water, gas or oil"
  valve: "controls the flow of water, gas or steam in a pipe: opens it or shuts it off"
  gas cylinder: "store pressurised gas"
  fuel can: "carry petrol to refuel an engine"
  fuse box: "switch the electricity circuits"
  water heater: "heat water for the house"
  pump: "move water or fluid"
  scaffolding: "work high on a building"
  tarp: "cover things from the rain"
  sandbag: "hold back flood water"
  vending machine: "buy snacks and drinks"
  water cooler: "get a cup of cold drinking water"
  bicycle rack: "park bicycles"
  # containers and household goods
  box: "pack and store things"
  package: "a parcel delivered by post or courier"
  basket: "carry and hold things"
  jar: "store food"
  bottle: "hold a drink"
  bag: "carry things"
  mousetrap: "catch a mouse"
  fly swatter: "kill flies"
  insect spray: "kill insects"
  mosquito net: "keep mosquitoes away while sleeping"
  air freshener: "make a room smell nice"
  bubble wrap: "protect fragile things when packing"
  packing tape: "seal boxes"
  string: "tie things up"
  bathtub: "take a bath"
  shower: "wash your body under running water"
  toilet: "go to the bathroom"
  ice bucket: "keep ice cold for drinks"
  pizza cutter: "slice pizza"
  garlic press: "crush garlic"
  nutcracker: "crack nuts"
  funnel: "pour liquid into a narrow opening"
  paper plates: "disposable plates for a party"
  drinking straw: "sip a drink"
  pill organizer: "sort daily pills"
  sling: "support an injured arm"
  splint: "keep a broken bone still"
  stretcher: "carry an injured person"
  defibrillator: "restart a stopped heart"
  hearing aid: "help you hear"
  umbrella stand: "hold wet umbrellas by the door"
  key holder: "hang keys by the door"
  coffee cup: "drink coffee from"
  # the rest of the vocabulary (every name that had no use yet), from each object's general function
  denim jacket: "casual jacket made of denim"
  vest: "sleeveless garment worn over a shirt"
  cardigan: "knitted top that buttons up the front"
  sweatshirt: "warm casual top for lounging or sport"
  dress shirt: "formal shirt worn with a tie or suit"
  polo shirt: "casual collared short-sleeved shirt"
  blouse: "light shirt for women"
  tank top: "sleeveless top for hot weather or the gym"
  skirt: "garment that hangs from the waist"
  leggings: "tight stretchy trousers for exercise or comfort"
  sweatpants: "comfortable trousers for lounging or jogging"
  underwear: "worn under clothes next to the skin"
  shawl: "cloth worn around the shoulders for warmth"
  suspenders: "straps over the shoulders that hold trousers up"
  cowboy hat: "wide-brimmed hat worn by ranchers"
  top hat: "tall formal hat"
  hairband: "holds hair back from the face"
  hair tie: "tie hair into a ponytail"
  loafers: "smart slip-on shoes"
  ballet flats: "light flat shoes for women"
  contact lens case: "store contact lenses overnight"
  beach bag: "carry towels and sunscreen to the beach"
  fanny pack: "small bag worn around the waist"
  keychain: "holds keys together on a ring"
  boarding pass: "ticket to board a plane"
  smartwatch: "tells the time and tracks messages and fitness on the wrist"
  bracelet: "jewelry worn around the wrist"
  earrings: "jewelry worn on the ears"
  jewelry box: "store rings, necklaces and earrings"
  cufflinks: "fasten the cuffs of a formal shirt"
  lanyard: "cord worn around the neck to hold a badge or keys"
  name tag: "shows a person's name at an event or at work"
  mouthwash: "rinse the mouth and freshen breath"
  hand soap: "wash your hands"
  body wash: "soap to wash your body in the shower"
  loofah: "scrub the skin in the shower"
  electric razor: "shave without water or foam"
  aftershave: "soothe the skin after shaving"
  hair straightener: "straighten hair with heat"
  curling iron: "curl hair with heat"
  hair clippers: "cut hair short, give someone a haircut"
  nail file: "smooth and shape fingernails"
  cotton balls: "apply or remove makeup and clean small wounds"
  makeup bag: "carry cosmetics and makeup"
  lipstick: "colour the lips"
  hand mirror: "look at your face up close"
  shower curtain: "keep water inside the shower"
  bath mat: "stand on with wet feet after a bath"
  toilet brush: "scrub the inside of the toilet"
  medical tape: "hold a bandage or dressing in place"
  pill bottle: "holds prescription pills"
  blood pressure monitor: "measure blood pressure"
  fire alarm: "sounds a warning when there is a fire"
  carbon monoxide detector: "warns of poisonous gas in the home"
  toaster oven: "toast, bake and reheat small portions of food"
  slow cooker: "cook stews slowly over many hours"
  pressure cooker: "cook food fast under steam pressure"
  air fryer: "fry food crispy with hot air"
  wok: "stir-fry food over high heat"
  cake tin: "bake a cake in the oven"
  muffin tin: "bake muffins and cupcakes"
  loaf pan: "bake bread or a loaf cake"
  casserole dish: "bake and serve casseroles"
  roasting pan: "roast meat and vegetables in the oven"
  teacup: "drink tea from"
  saucer: "small plate under a cup"
  champagne flute: "drink champagne from"
  beer mug: "drink beer from"
  carafe: "serve water or wine at the table"
  teaspoon: "stir tea and measure small amounts"
  tablespoon: "serve food and measure ingredients"
  cutlery: "knives, forks and spoons to eat with"
  paring knife: "peel and trim fruit and vegetables"
  cleaver: "chop meat and bones"
  sieve: "strain liquid or sift flour"
  measuring spoons: "measure small amounts of ingredients"
  oven thermometer: "check the temperature inside the oven"
  salt shaker: "sprinkle salt on food"
  pepper grinder: "grind pepper onto food"
  spice rack: "holds jars of spices"
  oil bottle: "pour cooking oil"
  sugar bowl: "holds sugar for tea and coffee"
  placemat: "protect the table under a plate"
  coaster: "protect the table under a drink"
  plastic wrap: "cover food to keep it fresh"
  dish rack: "let washed dishes dry"
  compost bin: "turn food scraps into compost"
  bread: "food for sandwiches and toast"
  milk: "drink or pour into coffee and cereal"
  eggs: "food to fry, boil or bake with"
  cheese: "food for sandwiches and cooking"
  butter: "spread on bread or cook with"
  flour: "ingredient for baking bread and cakes"
  sugar: "sweeten food and drinks"
  coffee: "hot drink that wakes you up"
  tea: "hot drink brewed from leaves"
  water: "drink to stay hydrated"
  juice: "fruit drink"
  soda: "fizzy sweet drink"
  wine bottle: "holds wine"
  beer: "alcoholic drink"
  champagne: "sparkling wine to celebrate with"
  cereal: "breakfast food eaten with milk"
  rice: "staple food to cook and eat"
  pasta: "food to boil and eat with sauce"
  soup: "hot liquid food eaten from a bowl"
  apple: "fruit to eat"
  banana: "fruit to eat"
  orange: "citrus fruit to eat or juice"
  lemon: "sour fruit for flavouring food and drinks"
  grapes: "fruit to eat"
  strawberries: "berries to eat"
  fruit bowl: "holds fruit on the table"
  vegetables: "food to cook and eat"
  tomato: "vegetable for salads and sauces"
  potato: "vegetable to boil, bake or fry"
  onion: "vegetable for flavouring cooking"
  carrot: "vegetable to eat raw or cooked"
  cookies: "sweet baked snack"
  cake: "sweet baked dessert for celebrations"
  birthday cake: "cake with candles for a birthday"
  cupcakes: "small cakes for a party"
  chocolate: "sweet treat, also a small gift"
  candy: "sweets for children"
  popcorn: "snack for watching a movie"
  snacks: "small food to eat between meals"
  sandwich: "quick meal to eat"
  pizza: "meal to eat"
  ice cream: "frozen dessert"
  honey: "sweeten tea or spread on toast"
  jam: "spread on bread or toast"
  ketchup: "sauce for fries and burgers"
  baby food: "soft food to feed a baby"
  pet food: "food to feed a pet"
  bar stool: "tall seat at a counter or bar"
  loveseat: "small sofa for two people"
  ottoman: "rest your feet on or sit on"
  bean bag: "soft seat to lounge on"
  side table: "small table next to a sofa"
  bedside table: "small table next to a bed"
  standing desk: "desk to work at while standing"
  double bed: "bed for two people to sleep in"
  bunk bed: "two beds stacked for children to sleep in"
  bed sheets: "cover the mattress of a bed"
  filing cabinet: "store paper documents in folders"
  hat stand: "hang hats and coats by the door"
  tv stand: "holds the television"
  display cabinet: "show off ornaments behind glass"
  sideboard: "store dishes in the dining room"
  kitchen island: "prepare food in the middle of the kitchen"
  counter: "work surface to prepare food"
  cupboard: "store dishes, food or things behind doors"
  toy box: "store children's toys"
  chest: "large box to store blankets or things"
  crate: "box to carry or store goods"
  changing table: "change a baby's diaper"
  playpen: "keep a toddler safe while playing"
  room divider: "split a room into separate areas"
  floor lamp: "tall lamp that lights a room"
  ceiling light: "lights the room from above"
  chandelier: "decorative hanging light"
  blinds: "block light from a window"
  doormat: "wipe your shoes before going in"
  wall clock: "tells the time on the wall"
  poster: "decorate a wall"
  flower vase: "holds cut flowers in water"
  cactus: "houseplant that needs little water"
  candle holder: "holds a candle safely"
  radiator: "heats a room"
  ceiling fan: "cools a room by moving air"
  dehumidifier: "remove damp from the air"
  air purifier: "clean dust and pollen from the air"
  thermostat: "set the heating temperature"
  doorbell: "ring to let people know a visitor is at the door"
  door: "enter and leave a room"
  window: "let light and air into a room"
  stairs: "walk between floors"
  elevator: "ride between floors"
  wreath: "decorate a door for the holidays"
  calendar: "keep track of dates and appointments"
  globe: "show the countries of the world"
  hourglass: "measure a short time with sand"
  piggy bank: "save coins"
  scrapbook: "keep photos and memories"
  sculpture: "decorative art object"
  robot vacuum: "clean the floor by itself"
  cleaning spray: "spray and wipe dirty or greasy surfaces"
  squeegee: "wipe water off windows"
  fabric softener: "make washed clothes soft"
  clothesline: "hang washed clothes outside to dry"
  clothes airer: "dry laundry indoors"
  pins: "hold fabric together while sewing"
  crochet hook: "crochet yarn into fabric"
  fabric: "cloth for sewing clothes"
  button: "fastens clothes"
  zipper: "fastens clothes and bags"
  shoe polish: "make leather shoes shine"
  shoe brush: "brush dirt off shoes"
  phillips screwdriver: "turn cross-head screws"
  flathead screwdriver: "turn slotted screws"
  socket wrench: "tighten and loosen nuts and bolts"
  wire stripper: "strip the insulation off electrical wires"
  square: "mark and check right angles"
  electric screwdriver: "drive screws quickly"
  jigsaw: "cut curves in wood"
  circular saw: "cut straight lines through boards"
  file: "smooth rough metal or wood"
  vise: "hold a workpiece firmly while you work"
  washers: "spread the load of a bolt or screw"
  hooks: "hang things on a wall"
  masking tape: "mask edges while painting"
  electrical tape: "insulate electrical wires"
  cable: "connect devices or carry power"
  bungee cord: "strap down a load"
  chain: "secure or pull heavy things"
  paint can: "holds paint"
  paint tray: "load a roller with paint"
  drop cloth: "protect the floor while painting"
  caulk gun: "seal gaps around baths and windows"
  putty knife: "spread filler or scrape off old paint"
  stud finder: "find the beams behind a wall"
  work light: "light up a work area"
  pressure washer: "blast dirt off patios, cars and walls with water"
  spade: "dig holes in the garden"
  hoe: "remove weeds from the soil"
  pitchfork: "lift hay or straw"
  garden fork: "loosen and turn over soil"
  potting soil: "grow plants in pots"
  garden gnome: "garden decoration"
  birdhouse: "gives birds a place to nest"
  bird bath: "gives birds water to drink and bathe in"
  deck chair: "relax outside in the sun"
  picnic table: "table with benches to eat outdoors"
  mailbox: "receive letters and mail"
  fence: "marks the edge of a garden"
  gate: "enter a garden or yard"
  shed: "store garden tools"
  fountain: "decorative water feature"
  swing: "children swing back and forth on it"
  slide: "children slide down it"
  sandbox: "children play in the sand"
  trampoline: "bounce and jump on"
  skis: "ski down snowy slopes"
  snowboard: "ride down snowy slopes"
  truck: "carry heavy loads by road"
  van: "carry goods or groups of people"
  bus: "carry many passengers"
  motorcycle: "ride fast on two wheels"
  scooter: "ride around town on two wheels"
  tricycle: "three-wheeled bike for small children"
  kick scooter: "children ride it by pushing with one foot"
  wheel: "lets a vehicle roll"
  tire: "rubber ring on a wheel"
  tow rope: "tow a broken-down car"
  parking meter: "pay for parking"
  fire hydrant: "firefighters get water from it"
  street lamp: "lights the street at night"
  stop sign: "tells drivers to stop"
  traffic light: "tells traffic when to stop and go"
  tractor: "pull farm machinery"
  golf cart: "drive around a golf course"
  mouse: "point and click on a computer"
  mouse pad: "surface for a computer mouse"
  scanner: "copy paper documents into a computer"
  projector screen: "show a projected picture"
  whiteboard marker: "write on a whiteboard"
  highlighter: "mark important text"
  blackboard: "write on with chalk in class"
  chalk: "write on a blackboard"
  colored pencils: "colour in drawings and pictures"
  pencil sharpener: "sharpen pencils"
  letter: "written message sent by mail"
  postcard: "send a short message by mail"
  binder: "keep loose papers in rings"
  clipboard: "hold papers while writing standing up"
  staples: "refill a stapler"
  paper clips: "clip papers together"
  hole punch: "punch holes in paper for a binder"
  tape dispenser: "tear off pieces of sticky tape"
  desk organizer: "keep pens and supplies tidy on a desk"
  atlas: "book of maps"
  planner: "plan your days and appointments"
  bookmark: "mark your page in a book"
  external hard drive: "back up and store computer files"
  modem: "connect the home to the internet"
  webcam: "video calls on a computer"
  bluetooth speaker: "play music wirelessly"
  video game controller: "play video games"
  dvd player: "watch movies on disc"
  camcorder: "record videos"
  security camera: "watch and record who comes and goes"
  record player: "play vinyl records"
  cd player: "play music CDs"
  paper shredder: "shred confidential documents"
  cash register: "take payments in a shop"
  trophy: "award for winning"
  medal: "award for an achievement"
  flag: "symbol of a country or team"
  banner: "display a message at an event"
  sign: "shows information or directions"
  volleyball: "ball to play volleyball"
  american football: "ball to play american football"
  baseball: "ball to play baseball"
  baseball glove: "catch a baseball"
  badminton racket: "hit the shuttlecock in badminton"
  shuttlecock: "hit back and forth in badminton"
  table tennis paddle: "hit the ball in table tennis"
  golf ball: "ball to play golf"
  hockey stick: "hit the puck or ball in hockey"
  kettlebell: "weight for strength workouts"
  barbell: "lift heavy weights"
  resistance bands: "stretch for strength exercises"
  rowing machine: "indoor rowing workout"
  boxing gloves: "protect the hands while boxing"
  foam roller: "massage sore muscles after exercise"
  fitness tracker: "count steps and track workouts"
  swim cap: "keep hair dry while swimming"
  bodyboard: "ride waves at the beach"
  flippers: "swim faster underwater"
  beach ball: "inflatable ball to play with at the beach"
  bait: "lure fish onto a hook"
  climbing rope: "climb and belay safely"
  carabiner: "clip ropes and gear together"
  hiking compass: "find directions in the wild"
  acoustic guitar: "play music by strumming strings"
  electric guitar: "play loud music through an amplifier"
  violin: "play classical music with a bow"
  drum: "beat out a rhythm"
  flute: "play music by blowing"
  trumpet: "play loud brass music"
  saxophone: "play jazz music"
  ukulele: "small guitar to strum"
  harmonica: "small instrument to play by blowing"
  sheet music: "notes to play music from"
  music stand: "holds sheet music while playing"
  chess pieces: "the pieces to play chess with"
  dice: "roll for board games"
  action figure: "toy figure of a hero"
  toy car: "small car for children to play with"
  party hat: "fun hat to wear at a party"
  confetti: "throw to celebrate"
  streamers: "decorate a room for a party"
  gift bag: "wrap a present quickly"
  ribbon: "tie around a present"
  pi ata: "party game filled with sweets that children break open"
  canvas: "paint a picture on"
  paint palette: "mix paint colours while painting"
  watercolors: "paint pictures with water-based colours"
  clay: "model and sculpt shapes"
  craft scissors: "cut decorative edges in paper crafts"
  dog: "pet to walk and play with"
  cat: "pet to stroke and feed"
  bird: "animal that flies and sings"
  fish: "pet that swims in a tank"
  hamster: "small pet in a cage"
  rabbit: "pet with long ears"
  horse: "animal to ride"
  cow: "farm animal that gives milk"
  dog collar: "attach a leash and a name tag to a dog"
  dog bed: "where a dog sleeps"
  cat tree: "cats climb and scratch on it"
  water bowl: "gives a pet water to drink"
  dog toy: "dog chews and plays with it"
  cat toy: "cat chases and plays with it"
  birdcage: "a cage to keep a pet bird in"
  pet brush: "groom a pet's fur"
  poop bags: "clean up after a dog"
  diaper bag: "carry diapers and baby things"
  baby carrier: "carry a baby on your body"
  bib: "keeps a baby's clothes clean while eating"
  teether: "soothes a teething baby"
  person: "a human being"
  man: "an adult male person"
  woman: "an adult female person"
  child: "a young person"
  boy: "a young male child"
  girl: "a young female child"
  baby: "a very young child"
  old man: "an elderly man"
  old woman: "an elderly woman"
  security guard: "protects a building and its people"
  worker: "person who does the work on a site"
  doctor: "treats sick and injured people"
  nurse: "cares for patients"
  police officer: "keeps order and enforces the law"
  firefighter: "puts out fires and rescues people"
  chef: "cooks meals in a kitchen"
  waiter: "serves food and drinks at tables"
  delivery person: "delivers parcels and food"
  mannequin: "displays clothes in a shop"
  barrel: "store liquids or goods"
  oil drum: "store oil or fuel"
  propane tank: "fuel for a gas grill or heater"
  pallet rack: "store pallets of goods high up"
  shelving unit: "store things on shelves"
  conveyor belt: "move goods along a production line"
  control panel: "operate a machine"
  electrical box: "houses electrical wiring and switches"
  boiler: "heats water for the building"
  tank: "holds water, fuel or gas"
  cooling tower: "cools water from a plant"
  crane: "lift heavy loads high"
  concrete mixer: "mix concrete on a building site"
  cement bag: "make concrete or mortar"
  brick: "build walls"
  bricks: "build walls"
  plank: "board of wood for building"
  steel beam: "supports a building's structure"
  manhole cover: "covers an opening to the sewer"
  drain: "carry water away"
  container: "hold or ship goods"
  dumpster: "throw away large amounts of rubbish"
  antenna: "receive radio or television signals"
  solar panel: "make electricity from sunlight"
  satellite dish: "receive satellite television"
  wind turbine: "make electricity from the wind"
  streetlight pole: "holds a street light"
  signpost: "points the way to places"
  billboard: "show large advertisements"
  atm: "withdraw cash"
  payphone: "make a phone call in public"
  bus stop: "wait for the bus"
  railing: "hold on to on stairs or a balcony"
  pillar: "supports a roof or ceiling"
  plastic bag: "carry shopping"
  paper bag: "carry groceries or a packed lunch"
  wicker basket: "carry or store things"
  glass jar: "store food or preserves"
  plastic bottle: "holds water or drinks"
  can: "holds food or drink"
  spray can: "spray paint or other liquids"
  sack: "carry large amounts of loose goods"
  pouch: "small bag for small things"
  case: "protect and carry something"
  lunch bag: "carry a packed lunch"
  cooler bag: "keep food and drinks cold on a trip"
  storage bin: "store things with a lid"
  laundry bag: "collect dirty laundry"
  ant trap: "kill ants"
  rat trap: "catch a rat"
  incense: "burn for a pleasant smell"
  essential oil diffuser: "fill a room with a pleasant scent"
  sewing basket: "keep sewing things together"
  shoe box: "store shoes or small things"
  tissue paper: "wrap gifts and fragile things"
  pillowcase: "cover a pillow"
  ice cube tray: "freeze water into ice cubes"
  hot tub: "relax in warm bubbling water"
  bidet: "wash yourself after the toilet"
  sink faucet: "run water into the sink"
  kitchen cabinet: "store dishes and food in the kitchen"
  spice jar: "holds a spice"
  cookie jar: "keep cookies fresh"
  bread box: "keep bread fresh"
  cake stand: "display and serve a cake"
  cocktail shaker: "mix cocktails"
  wine rack: "store bottles of wine"
  beer cooler: "keep beer cold"
  punch bowl: "serve punch at a party"
  serving bowl: "serve salad or side dishes at the table"
  gravy boat: "pour gravy at the table"
  butter dish: "keep butter on the table"
  egg carton: "hold eggs safely"
  potato masher: "mash potatoes"
  meat thermometer: "check that meat is cooked through"
  mortar and pestle: "grind spices by hand"
  salad spinner: "dry washed salad leaves"
  baster: "spoon juices over roasting meat"
  egg timer: "time boiling eggs"
  dustbin lid: "covers a rubbish bin"
  napkin holder: "holds paper napkins on the table"
  plastic cups: "disposable cups for a party"
  thermometer gun: "measure temperature without touching"
  pulse oximeter: "measure oxygen in the blood from a fingertip"
  oxygen tank: "supply oxygen for breathing"
  dentures: "false teeth"
  cotton pads: "remove makeup or apply toner"
  nail polish: "paint the nails"
  hair gel: "style and hold hair"
  hair spray: "keep a hairstyle in place"
  bath bomb: "fizzes and scents bath water"
  rubber duck: "bath toy for children"
  shower cap: "keep hair dry in the shower"
  towel rack: "hang towels to dry"
  toilet seat: "sit on the toilet"
  laundry sink: "wash clothes by hand"
  storage shelf: "store boxes and things"
  coat hook: "hang a coat on the wall"
  letter tray: "sort incoming papers on a desk"
  wall calendar: "see the month's dates and appointments on the wall"
  desk fan: "cool yourself at a desk"
  office desk: "work at in an office"
  conference table: "hold meetings around"
  water pitcher: "pour water at the table"
  coffee beans: "grind to brew coffee"
  tea bags: "brew a cup of tea"
  sugar cubes: "sweeten tea or coffee"
  sleep mask: "cover your eyes to sleep when the room is bright"
  travel adapter: "plug your chargers into the different sockets abroad"
  rain poncho: "light waterproof cape to keep dry in the rain"
  hand warmers: "small heat packs that keep your hands warm in winter"
  fairy lights: "strings of small lights to decorate a room or a tree"
  prayer mat: "mat to kneel on for prayers"
