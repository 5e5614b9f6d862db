# Second development set (dev2): everyday household, office, outdoor and workshop instructions whose
# concepts are absent from knowledge.yaml (no context, cue or phrase covers them) and from the concepts
# listed in unseen.yaml. Written on 2026-12-15 before it was ever run against the reasoner; the
# expected targets are canonical vocabulary names, chosen by commonsense, not by what the reasoner
# returns. Used for development (read freely); never add these concepts (stapling, cutting planks,
# remote batteries, cooling a hot room, private listening, waking up, toasting, weighing flour,
# grating cheese, sharpening pencils, dry hands, drilling holes, soothing babies, splinters, sealing
# parcels, bundling cables, weighing yourself, wrinkled shirts, cutting metal, dehumidifying, pruning,
# dust allergies, coat hanging, dinner invitations, retirements, chilly visitors, barbecues, car
# washing) to the knowledge base.
#
# Fields: instruction; kind (implicit | hierarchical | social | multi_target | description | count);
# targets: canonical names or {name, attributes (must be kept), count (default 1)};
# room_hint (optional, scored separately from target-set accuracy).
instructions:
  # --- implicit needs
  - instruction: "These loose pages need to be stapled together before the meeting."
    kind: implicit
    targets: [stapler]
  - instruction: "The wooden plank is too long for the shelf, so I have to cut it shorter."
    kind: implicit
    targets: [saw]
  - instruction: "The TV remote stopped working; its batteries must be flat."
    kind: implicit
    targets: [batteries]
  - instruction: "It is stuffy and far too hot in the bedroom tonight; find something to cool me down."
    kind: implicit
    targets: [fan]
    room_hint: bedroom
  - instruction: "I want to listen to music without disturbing my roommate."
    kind: implicit
    targets: [headphones]
  - instruction: "I have to be up at six tomorrow morning; find something that will wake me."
    kind: implicit
    targets: [alarm clock]
  - instruction: "I'd like to toast a few slices of bread for breakfast."
    kind: implicit
    targets: [toaster]
  - instruction: "Weigh out two hundred grams of flour for the recipe."
    kind: implicit
    targets: [kitchen scale]
  - instruction: "The cheese has to be shredded finely for the pasta."
    kind: implicit
    targets: [grater]
  - instruction: "I want to sharpen my pencil before the drawing class."
    kind: implicit
    targets: [pencil sharpener]
  - instruction: "My hands are dry and cracked after a day of work."
    kind: implicit
    targets: [lotion]
  - instruction: "I need to drill a hole in the wall for a new shelf."
    kind: implicit
    targets: [power drill]
  - instruction: "The baby keeps crying and wants something to suck on."
    kind: implicit
    targets: [pacifier]
  - instruction: "There's a splinter stuck in my finger."
    kind: implicit
    targets: [tweezers]
  - instruction: "The parcel has to be sealed shut before the courier comes."
    kind: implicit
    targets: [packing tape]
  - instruction: "The drawer is full of loose cables; find something to bundle them together."
    kind: implicit
    targets: [zip ties]
  - instruction: "I want to check how much I weigh."
    kind: implicit
    targets: [bathroom scale]
  - instruction: "My shirt is badly wrinkled and I have a meeting in an hour."
    kind: implicit
    targets: [iron]
  # --- hierarchical: a place, then what to look for there
  - instruction: "Check the office for a hole punch and some sticky notes."
    kind: hierarchical
    targets: [hole punch, sticky notes]
    room_hint: office
  - instruction: "Look in the workshop for something to cut the metal pipe."
    kind: hierarchical
    targets: [hacksaw]
    room_hint: workshop
  - instruction: "Search the bathroom for the nail clippers."
    kind: hierarchical
    targets: [nail clippers]
    room_hint: bathroom
  - instruction: "Look in the basement for the dehumidifier."
    kind: hierarchical
    targets: [dehumidifier]
    room_hint: basement
  - instruction: "Go to the garden and check the shed for pruning shears."
    kind: hierarchical
    targets: [pruning shears]
    room_hint: garden
  # --- social situations
  - instruction: "Our guest is allergic to dust; find something to clean the air in the guest room."
    kind: social
    targets: [air purifier]
    room_hint: bedroom
  - instruction: "A visitor just arrived and needs somewhere to hang her coat."
    kind: social
    targets: [coat rack]
  - instruction: "The neighbours invited us over for dinner; find a box of chocolates to bring them."
    kind: social
    targets: [chocolate]
  - instruction: "It's Dad's retirement today; find a card for everyone to sign and some balloons."
    kind: social
    targets: [greeting card, balloon]
  - instruction: "The visitors look chilly on the sofa; find them something to snuggle under."
    kind: social
    targets: [blanket]
  # --- several targets
  - instruction: "Grab a screwdriver, the duct tape and a pair of scissors."
    kind: multi_target
    targets: [screwdriver, duct tape, scissors]
  - instruction: "Find the calculator, a highlighter and the hole punch on my desk."
    kind: multi_target
    targets: [calculator, highlighter, hole punch]
  - instruction: "Before the barbecue starts, find the tongs, the charcoal and a lighter."
    kind: multi_target
    targets: [tongs, charcoal, lighter]
  - instruction: "To wash the car, get a bucket, a sponge and the garden hose."
    kind: multi_target
    targets: [bucket, sponge, garden hose]
  # --- uncommon descriptions
  - instruction: "Go to the large green armchair by the window."
    kind: description
    targets: [{name: armchair, attributes: [large, green]}]
  - instruction: "Find the cracked white vase on the bookshelf."
    kind: description
    targets: [{name: vase, attributes: [cracked, white]}]
  - instruction: "There is a dusty old wooden workbench in the garage; go to it."
    kind: description
    targets: [{name: workbench, attributes: [dusty, old, wooden]}]
    room_hint: garage
  - instruction: "Look for the round black wall clock in the office."
    kind: description
    targets: [{name: wall clock, attributes: [round, black]}]
    room_hint: office
  - instruction: "Find the blue mug, not the red one."
    kind: description
    targets: [{name: mug, attributes: [blue]}]
  # --- counts
  - instruction: "Bring three pillows for the guests' beds."
    kind: count
    targets: [{name: pillow, count: 3}]
  - instruction: "Find four chairs for the dining table."
    kind: count
    targets: [{name: chair, count: 4}]
  - instruction: "Grab two screwdrivers and a hammer."
    kind: count
    targets: [{name: screwdriver, count: 2}, hammer]
  - instruction: "Get a couple of towels for the guests."
    kind: count
    targets: [{name: towel, count: 2}]
  - instruction: "I need a pair of scissors and five pencils."
    kind: count
    targets: [scissors, {name: pencil, count: 5}]
