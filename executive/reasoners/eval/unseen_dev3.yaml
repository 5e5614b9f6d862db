# Third development set (dev3): everyday instructions across the domains of issue 6's round 4
# (pets, first aid, babies, DIY, plumbing, insects, outings, personal care, kitchen gadgets, music
# and recording, networking, cars, travel, fishing, painting, weddings, funerals, neighbours, guests,
# dates, sleepovers, warehouses, offices). Written on 2026-12-14, BEFORE it was first run and
# before the knowledge base was broadened, by the helper who then broadened it; the expected
# targets are canonical vocabulary names chosen by commonsense, not by what the reasoner returns.
# Its first run (the reasoner of round 3) is recorded in docs/reasoner.md ("Round 4"). A
# development set like unseen and dev2: read freely. Its concepts overlap the domains the round-4
# knowledge was written for (the contexts were written domain by domain, not from these
# failures), so it overstates generalisation; the blind sets are the honest numbers.
#
# Fields: instruction; kind (implicit | hierarchical | social | multi_target | description | count);
# targets: canonical names or {name, attributes (must be kept), count (default 1)};
# room_hint (optional, scored separately from target-set accuracy).
instructions:
  # --- implicit needs
  - instruction: "Our cat has an appointment at the vet this afternoon."
    kind: implicit
    targets: [pet carrier]
  - instruction: "I burned my finger on the hot pan; find something cold for it."
    kind: implicit
    targets: [ice pack]
  - instruction: "The baby is teething and chews on everything she can grab."
    kind: implicit
    targets: [teether]
  - instruction: "The shelf I put up looks crooked; I want to check that it is straight."
    kind: implicit
    targets: [spirit level]
  - instruction: "The bathroom sink drains very slowly, it's blocked with hair."
    kind: implicit
    targets: [plunger]
  - instruction: "The mosquitoes are biting everyone out on the porch."
    kind: implicit
    targets: [insect spray]
  - instruction: "The screws on this flat-pack wardrobe need tightening."
    kind: implicit
    targets: [screwdriver]
  - instruction: "I'd like to take some hot soup with me on the ski trip."
    kind: implicit
    targets: [thermos]
  - instruction: "I'm about to take my contact lenses out for the night."
    kind: implicit
    targets: [contact lens case]
  - instruction: "There's a wasp buzzing around the kitchen window."
    kind: implicit
    targets: [fly swatter]
  - instruction: "I want to record a podcast episode this afternoon."
    kind: implicit
    targets: [microphone]
  - instruction: "My legs are tight and sore after running; find something to massage the muscles."
    kind: implicit
    targets: [foam roller]
  - instruction: "The wi-fi keeps dropping, so I need to restart the box that provides it."
    kind: implicit
    targets: [router]
  # --- hierarchical: a place, then what to look for there
  - instruction: "Check the nursery for the baby monitor."
    kind: hierarchical
    targets: [baby monitor]
    room_hint: nursery
  - instruction: "Look in the garage for the jumper cables and the tow rope."
    kind: hierarchical
    targets: [jumper cables, tow rope]
    room_hint: garage
  - instruction: "Search the laundry room for the fabric softener."
    kind: hierarchical
    targets: [fabric softener]
    room_hint: laundry room
  - instruction: "In the warehouse, find the hand truck."
    kind: hierarchical
    targets: [hand truck]
    room_hint: warehouse
  - instruction: "Go to the classroom and find some chalk for the blackboard."
    kind: hierarchical
    targets: [chalk]
    room_hint: classroom
  - instruction: "Check the kitchen for something to crack the walnuts with."
    kind: hierarchical
    targets: [nutcracker]
    room_hint: kitchen
  # --- social situations
  - instruction: "Tomorrow is my uncle's funeral; find me something respectful to wear."
    kind: social
    targets: [suit]
  - instruction: "New neighbours just moved in next door; find something to welcome them with."
    kind: social
    targets: [gift]
  - instruction: "Everyone wants to toast the newlyweds at midnight; find the bubbly and something to pour it into."
    kind: social
    targets: [champagne, champagne flute]
  - instruction: "The in-laws are staying over tonight; find fresh linen to make up the guest bed."
    kind: social
    targets: [bed sheets]
  - instruction: "A friend just lost her job and is crying at the kitchen table."
    kind: social
    targets: [tissues]
  - instruction: "I have a first date tonight and I want to smell nice."
    kind: social
    targets: [perfume]
  - instruction: "A client is waiting in the lobby; find him something to read while he waits."
    kind: social
    targets: [magazine]
    room_hint: lobby
  - instruction: "The kids' friends are coming for a sleepover and they'll sleep on the floor."
    kind: social
    targets: [sleeping bag]
  # --- several targets
  - instruction: "We got a flat tyre on the motorway; help me change the wheel."
    kind: multi_target
    targets: [car jack, spare tire]
  - instruction: "Pack for the fishing trip: the rod, the tackle box and some bait."
    kind: multi_target
    targets: [fishing rod, tackle box, bait]
  - instruction: "Get the paint roller, the paint tray and the drop cloth before we start."
    kind: multi_target
    targets: [paint roller, paint tray, drop cloth]
  - instruction: "I need my passport, the boarding pass and my phone charger for the flight."
    kind: multi_target
    targets: [passport, boarding pass, phone charger]
  - instruction: "Grab the dog leash, some poop bags and a dog toy."
    kind: multi_target
    targets: [dog leash, poop bags, dog toy]
  - instruction: "Set up the laptop, the webcam and a microphone for the interview stream."
    kind: multi_target
    targets: [laptop, webcam, microphone]
  - instruction: "Fetch the hammer, a box of nails and the spirit level."
    kind: multi_target
    targets: [hammer, nails, spirit level]
  # --- uncommon descriptions
  - instruction: "Find the small silver key on the kitchen counter."
    kind: description
    targets: [{name: keys, attributes: [small, silver]}]
  - instruction: "Go to the tall metal filing cabinet in the corner of the office."
    kind: description
    targets: [{name: filing cabinet, attributes: [tall, metal]}]
    room_hint: office
  - instruction: "Find the striped wool scarf hanging in the hallway."
    kind: description
    targets: [{name: scarf, attributes: [striped, wool]}]
    room_hint: hallway
  - instruction: "Look for the broken plastic laundry basket."
    kind: description
    targets: [{name: laundry basket, attributes: [broken, plastic]}]
  - instruction: "Bring me the heavy cast-iron frying pan."
    kind: description
    targets: [{name: frying pan, attributes: [heavy, cast-iron]}]
  - instruction: "Find the old leather briefcase with the brass clasps."
    kind: description
    targets: [{name: briefcase, attributes: [old, leather]}]
  # --- counts
  - instruction: "Find six wine glasses for the guests."
    kind: count
    targets: [{name: wine glass, count: 6}]
  - instruction: "Bring two sleeping bags for the tent."
    kind: count
    targets: [{name: sleeping bag, count: 2}]
  - instruction: "Grab a dozen eggs and two lemons."
    kind: count
    targets: [{name: eggs, count: 12}, {name: lemon, count: 2}]
  - instruction: "Get three traffic cones for the loading dock."
    kind: count
    targets: [{name: traffic cone, count: 3}]
  - instruction: "We need a pair of work gloves and four hard hats for the visitors."
    kind: count
    targets: [work gloves, {name: hard hat, count: 4}]
  - instruction: "Set out five plates and five forks for dinner."
    kind: count
    targets: [{name: plate, count: 5}, {name: fork, count: 5}]
