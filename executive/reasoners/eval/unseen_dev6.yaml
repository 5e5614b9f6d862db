# Sixth development set (dev6): abstract everyday instructions (needs and problems, place-then-group-
# then-object, social occasions, several objects at once, unusual descriptions and counts) at home,
# in an office, a workshop, a factory yard or a campsite, for the robot reasoner.
# Written on 2026-12-25, BEFORE its first run, by a writer who read only vocabulary.txt, the format
# lines (the first 14 lines) of unseen_dev5.yaml and the concept list (the first 17 lines) of
# unseen_blind2.yaml, whose concepts are avoided here; no other eval set, knowledge, situations,
# code, docs, tests or git history were read. The expected targets are canonical vocabulary names
# chosen by commonsense (strictly: only what is clearly needed), not by what the reasoner returns.
#
# Fields: instruction; kind (implicit | hierarchical | social | multi_target | description | count);
# targets: canonical names or {name, attributes (must be kept), count (default 1)};
# room_hint (optional, scored separately from target-set accuracy).

instructions:
  # --- implicit
  - instruction: "These tent pegs just won't go into the hard ground and I've been bashing them with a rock for ten minutes. Is there anything better in the car?"
    kind: implicit
    targets: [mallet]
  - instruction: "The little one keeps gnawing on her fists and dribbling everywhere, I reckon new teeth are on the way. Have we got anything she can chew on safely?"
    kind: implicit
    targets: [teether]
  - instruction: "There are droppings behind the pantry shelves again. Set something up to catch the little blighter, would you?"
    kind: implicit
    targets: [mousetrap]
  - instruction: "I've got a bit of spinach wedged between my back teeth and it's driving me mad."
    kind: implicit
    targets: [dental floss]
  - instruction: "I'm padding around barefoot on these freezing tiles. Bring me something I can just slip my feet into, not socks, and not my outdoor shoes either."
    kind: implicit
    targets: [slippers]
  - instruction: "The two halves of this drawer front keep sliding apart before the glue sets. I need something to squeeze them tight together overnight."
    kind: implicit
    targets: [clamp]
  - instruction: "Just one pallet of bricks needs shifting to the other end of the yard; no point firing up the forklift for that, but it's far too heavy to drag. What can I roll it on?"
    kind: implicit
    targets: [pallet jack]

  # --- hierarchical
  - instruction: "In the kitchen, in the drawer with all the baking gear, grab the wooden thing I roll over the dough to make the pie crust thin."
    kind: hierarchical
    targets: [rolling pin]
    room_hint: kitchen
  - instruction: "Out in the garden, with the cutting and pruning kit, find the powered one I use to level off the top of the privet."
    kind: hierarchical
    targets: [hedge trimmer]
    room_hint: garden
  - instruction: "Bathroom cabinet, the shelf with my shaving things: the stuff I lather on my chin beforehand. Not the razor, I've got that."
    kind: hierarchical
    targets: [shaving cream]
    room_hint: bathroom
  - instruction: "In the office supply cupboard, among the desk bits and bobs, there's the gadget that makes two holes in the pages so they fit in the ring binder. Could you bring it over?"
    kind: hierarchical
    targets: [hole punch]
    room_hint: office
  - instruction: "Workshop, electronics shelf: the pen-shaped tool that heats up, so I can join these wires to the circuit board."
    kind: hierarchical
    targets: [soldering iron]
    room_hint: workshop
  - instruction: "At the pitch, in the plastic crate where we keep the cooking kit, there should be the little gas burner we boil the water for tea on. Dig it out please."
    kind: hierarchical
    targets: [camping stove]
  - instruction: "In the laundry room, in the basket with the sewing odds and ends, find me the pointy thing I thread to stitch this button back on."
    kind: hierarchical
    targets: [needle]
    room_hint: laundry room

  # --- social
  - instruction: "My colleagues from Osaka are coming round for dinner tonight and I'd like them to be able to eat the way they would back home. What should go by their bowls?"
    kind: social
    targets: [chopsticks]
  - instruction: "We're visiting the mosque this afternoon and I'll need to cover my hair before we go in."
    kind: social
    targets: [scarf]
  - instruction: "Grandad's turning ninety and we're about to carry the cake out. What's missing on top before we sing?"
    kind: social
    targets: [candle]
  - instruction: "The vicar's popping round for tea. Could you get out the proper china to drink from, not the chunky mugs?"
    kind: social
    targets: [teacup]
  - instruction: "It's almost midnight on New Year's Eve and the flutes are already on the table. Fetch the fizz from the fridge so we can toast at twelve."
    kind: social
    targets: [champagne]
  - instruction: "A new guy starts in our office on Monday and everyone likes to sign a little welcome note for the new starter. Find something we can all write in."
    kind: social
    targets: [greeting card]
    room_hint: office
  - instruction: "The dinner guests will sit down in a minute; put something folded next to each plate in the dining room so they can wipe their lips and fingers politely."
    kind: social
    targets: [napkin]
    room_hint: dining room

  # --- multi_target
  - instruction: "I'm going to touch up the chips on the hallway skirting boards. Fetch the tin of white from the garage and something small to dab it on with."
    kind: multi_target
    targets: [paint can, paintbrush]
  - instruction: "We're taking Biscuit for a long walk over the fields, so I need what keeps him by my side on the road and what I clean up after him with."
    kind: multi_target
    targets: [dog leash, poop bags]
  - instruction: "I fancy a soft-boiled egg. Can you get me one from the fridge, something to boil it in, and the little gadget that tells me when four minutes are up?"
    kind: multi_target
    targets: [eggs, saucepan, egg timer]
  - instruction: "These invoices have to go in the post today, so I need something to put them in and something to stick in the corner so the postie takes them."
    kind: multi_target
    targets: [envelope, stamp]
  - instruction: "Once it's dark at the campsite we'll want to read in the tent, so something to hang from the roof for light, and something to keep the midges off us."
    kind: multi_target
    targets: [lantern, insect spray]
  - instruction: "Off to the lido! My costume from the bedroom drawer and the goggles that keep the chlorine out of my eyes, please. I'll use the towels they hand out there."
    kind: multi_target
    targets: [swimsuit, swimming goggles]
  - instruction: "The delivery van's got a flat out in the yard. Bring me what lifts the corner off the ground and the wheel we keep for exactly this."
    kind: multi_target
    targets: [car jack, spare tire]

  # --- description
  - instruction: "Grab the squat red cylinder on the wall by the back door in the hallway, the one with the little hose and the pin you pull out."
    kind: description
    targets: [{name: fire extinguisher, attributes: [red]}]
    room_hint: hallway
  - instruction: "Pass me the round wooden board with the handle, the one we slice the cheese on at the table, not the plastic ones we use for raw meat."
    kind: description
    targets: [{name: cutting board, attributes: [round, wooden]}]
  - instruction: "Where are my green rubber knee-high things for the mud? I'm off to feed the chickens."
    kind: description
    targets: [{name: rain boots, attributes: [green]}]
  - instruction: "That fluffy pink stick I flick along the top of the bookshelves, where did it go?"
    kind: description
    targets: [{name: duster, attributes: [pink]}]
  - instruction: "Can you bring the black leather case with the combination lock, the hard one I carry to client meetings, not my rucksack?"
    kind: description
    targets: [{name: briefcase, attributes: [black, leather]}]
  - instruction: "The tiny silver thing on a cord that I blow into to call the dog back across the field. It's on the hook somewhere."
    kind: description
    targets: [{name: whistle, attributes: [silver]}]

  # --- count
  - instruction: "There are five of us at the barbecue and nobody wants to do the washing-up, so each of us gets one of the disposable ones to eat off."
    kind: count
    targets: [{name: paper plates, count: 5}]
  - instruction: "The three kids each need something to sit on round the campfire; the folding ones from the boot, not the cooler."
    kind: count
    targets: [{name: camp chair, count: 3}]
  - instruction: "Lay the dining table for eight. It's just the broth tonight, so only what each person will eat it with; no knives or forks needed."
    kind: count
    targets: [{name: spoon, count: 8}]
    room_hint: dining room
  - instruction: "My sister and her twins are crashing on the living room floor tonight, so they'll each need something zip-up to sleep in."
    kind: count
    targets: [{name: sleeping bag, count: 3}]
    room_hint: living room
  - instruction: "Me and Tom are cycling to work today. Find us both our lids so we don't crack our heads."
    kind: count
    targets: [{name: bike helmet, count: 2}]
  - instruction: "Seven kids are coming to the party and every one of them will want one to bat around; blow them up, please."
    kind: count
    targets: [{name: balloon, count: 7}]
