# Seen instructions: the paper's kinds of abstract instructions over concepts the knowledge base
# covers (phrasings vary; many are not the KB's own phrases).
# Fields: instruction; kind (implicit | hierarchical | social | multi_target | description | count);
# targets: canonical names or {name, attributes (must be kept), count (default 1)};
# room_hint (optional, scored separately from target-set accuracy).
instructions:
  # --- implicit semantics
  - instruction: "Today's weather report indicates rain. Help Rob find an umbrella, an appropriate jacket, and shoes."
    kind: implicit
    targets: [umbrella, rain jacket, rain boots]
  - instruction: "It's pouring outside, get Rob ready to go out."
    kind: implicit
    targets: [umbrella, rain jacket, rain boots]
  - instruction: "The forecast says it will rain all day; find him something to wear."
    kind: implicit
    targets: [rain jacket, rain boots]
  - instruction: "It is freezing and snowing outside. Find a coat and some gloves for Anna."
    kind: implicit
    targets: [winter coat, winter gloves]
  - instruction: "A blizzard is on its way; help me dress warmly."
    kind: implicit
    targets: [winter coat, scarf, winter gloves]
  - instruction: "The sun is blazing today, find my hat and glasses."
    kind: implicit
    targets: [sun hat, sunglasses]
  - instruction: "We are spending the day at the beach; find a towel and something for sunburn."
    kind: implicit
    targets: [beach towel, sunscreen]
  - instruction: "I need to measure the perimeter of a pipe."
    kind: implicit
    targets: [measuring tape]
  - instruction: "Find something to measure the circumference of the column."
    kind: implicit
    targets: [measuring tape]
  - instruction: "Someone cut their hand in the workshop and it is bleeding badly."
    kind: implicit
    targets: [first aid kit]
  - instruction: "There is smoke coming out of the kitchen, find something to put out the fire."
    kind: implicit
    targets: [fire extinguisher]
  - instruction: "The baby is hungry."
    kind: implicit
    targets: [baby bottle]
  - instruction: "My phone is about to die, find what I need to charge it."
    kind: implicit
    targets: [phone charger]
  - instruction: "The toilet is clogged again."
    kind: implicit
    targets: [plunger]
  - instruction: "The power went out and it's pitch dark in here."
    kind: implicit
    targets: [flashlight]
  - instruction: "I spilled orange juice all over the table."
    kind: implicit
    targets: [paper towels]
  - instruction: "I have a pounding headache."
    kind: implicit
    targets: [medicine]
  - instruction: "Rob has a fever and keeps sneezing; find what he needs."
    kind: implicit
    targets: [thermometer, tissues, medicine]
  - instruction: "It's time for my workout, find my shoes and a bottle."
    kind: implicit
    targets: [running shoes, water bottle]
  - instruction: "I want to draw a straight line on this poster."
    kind: implicit
    targets: [ruler, pencil]
  - instruction: "The car battery is dead and it won't start."
    kind: implicit
    targets: [jumper cables]
  - instruction: "The grass in the yard is far too long."
    kind: implicit
    targets: [lawn mower]
  # --- hierarchical search
  - instruction: "Check the garage for tools."
    kind: hierarchical
    targets: [hammer, wrench, screwdriver, measuring tape]
    room_hint: garage
  - instruction: "Go to the kitchen and find the frying pan and a spatula."
    kind: hierarchical
    targets: [frying pan, spatula]
    room_hint: kitchen
  - instruction: "Search the bathroom for a toothbrush and toothpaste."
    kind: hierarchical
    targets: [toothbrush, toothpaste]
    room_hint: bathroom
  - instruction: "Look in the bedroom for a pillow and a blanket."
    kind: hierarchical
    targets: [pillow, blanket]
    room_hint: bedroom
  - instruction: "Head to the office and find the printer."
    kind: hierarchical
    targets: [printer]
    room_hint: office
  - instruction: "I'd like to bake a cake; check the kitchen for what I need."
    kind: hierarchical
    targets: [mixing bowl, whisk, baking tray]
    room_hint: kitchen
  - instruction: "Go to the living room and find the remote control."
    kind: hierarchical
    targets: [remote control]
    room_hint: living room
  # --- abstract social concepts
  - instruction: "Rob is attending a black-tie party tonight; help him get dressed."
    kind: social
    targets: [suit, dress shoes, bow tie]
  - instruction: "There's a formal gala this evening. Find Rob a jacket, shoes and a tie."
    kind: social
    targets: [suit, dress shoes, bow tie]
  - instruction: "Anna has a job interview tomorrow morning; find her something to wear."
    kind: social
    targets: [suit, tie, dress shoes]
  - instruction: "It's Mia's birthday today, get the party ready."
    kind: social
    targets: [birthday cake, balloon]
  - instruction: "We're having a picnic in the park this afternoon."
    kind: social
    targets: [picnic basket, picnic blanket]
  - instruction: "We're going camping in the woods this weekend, gather the gear."
    kind: social
    targets: [tent, sleeping bag, flashlight]
  - instruction: "Grandpa is flying abroad on holiday tomorrow; find what he needs for the trip."
    kind: social
    targets: [suitcase, passport]
  # --- multiple targets
  - instruction: "Find an umbrella, a laptop and a backpack."
    kind: multi_target
    targets: [umbrella, laptop, backpack]
  - instruction: "Please locate the fire extinguisher, the first aid kit and a flashlight."
    kind: multi_target
    targets: [fire extinguisher, first aid kit, flashlight]
  - instruction: "Bring me my keys, my wallet and my phone."
    kind: multi_target
    targets: [keys, wallet, phone]
  - instruction: "Find the dog leash and the cat bowl, then look for the vacuum cleaner."
    kind: multi_target
    targets: [dog leash, pet bowl, vacuum cleaner]
  - instruction: "I'm leaving the house now, find the essentials."
    kind: multi_target
    targets: [keys, wallet, phone]
  # --- uncommon descriptions
  - instruction: "Find the tall white trash bin."
    kind: description
    targets: [{name: trash bin, attributes: [tall, white]}]
  - instruction: "There seems to be a man in white, find him."
    kind: description
    targets: [{name: man, attributes: [white]}]
  - instruction: "Look for a small blue plastic bucket near the shed."
    kind: description
    targets: [{name: bucket, attributes: [small, blue, plastic]}]
  - instruction: "Go to the big brown leather armchair."
    kind: description
    targets: [{name: armchair, attributes: [big, brown, leather]}]
  - instruction: "Find the red toolbox with the broken handle."
    kind: description
    targets: [{name: toolbox, attributes: [red]}]
  # --- counts
  - instruction: "Find three mugs for the guests."
    kind: count
    targets: [{name: mug, count: 3}]
  - instruction: "We need two chairs in the dining room."
    kind: count
    targets: [{name: chair, count: 2}]
    room_hint: dining room
  - instruction: "Locate a couple of towels and a bottle of shampoo in the bathroom."
    kind: count
    targets: [{name: towel, count: 2}, shampoo]
    room_hint: bathroom
