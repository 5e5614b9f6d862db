# Second blind held-out instruction set: written on 2026-12-14 by a helper that had not read the
# reasoner's code (embedded.py, instruction.py, symbolic.py, text.py), its eval results or anything
# under runs/. It read only knowledge.yaml, vocabulary.txt, the loader in reasoner_eval.py, the first
# 20 lines of unseen_blind.yaml, the first 10 lines of seen.yaml / unseen.yaml, and the paper's
# one-line definition of the instruction kinds. Their phrasing AND their concepts are absent from
# knowledge.yaml (no context's cue words are used), and none of the concepts of the unseen or first
# blind sets is reused. This set must NEVER be used to tune the reasoner, its thresholds, its prompts
# or the knowledge base: report its accuracy, do not optimise it, do not print its failures. Never add
# these concepts to the knowledge base (dry bedroom air from central heating, drink rings on
# furniture, checking whether a wall outlet is live, wood slivers in a finger, a desk that is not
# level, cutting a metal curtain rod, overlong fingernails, peeling carrots, handing files to an
# accountant, French-cuff shirts, funerals, retirement send-offs, bowling league champions,
# neighbourhood meet-and-greets, Independence Day flags, building-site safety gear, pancakes, washing
# the car, trout fishing, violin lessons, a suitcase in the attic, a vase in the dining room, a
# notebook left in the home office, an extension cord for the patio, a baby's teddy bear, wine glasses for
# six diners, extra pillows for the guest bed, batteries for a stopped clock, apples for a crumble,
# hangers for guests' jackets).
#
# Fields: instruction; kind (implicit | hierarchical | social | multi_target | description | count);
# targets: canonical names or {name, attributes (must be kept), count (default 1)};
# room_hint (optional, scored separately from target-set accuracy).
instructions:
  # --- implicit semantics
  - instruction: "The central heating makes the bedroom feel like a desert at night, and I wake up with a scratchy throat."
    kind: implicit
    targets: [humidifier]
    room_hint: bedroom
  - instruction: "My iced lemonade keeps leaving wet rings all over the wooden side table."
    kind: implicit
    targets: [coaster]
  - instruction: "Before I unscrew the cover plate of this wall outlet, is there something that can tell me whether it's still live?"
    kind: implicit
    targets: [multimeter]
  - instruction: "I've got a tiny sliver of wood stuck in my thumb and my fingers just can't grab it."
    kind: implicit
    targets: [tweezers]
  - instruction: "The kids' marbles all roll to one end of the new desk. I'd like to check properly whether it's sitting crooked."
    kind: implicit
    targets: [spirit level]

  # --- hierarchical search (a place, then a group of things, then the one that fits)
  - instruction: "Go to the workshop and look through the saws: which one will get through this aluminium curtain rod?"
    kind: hierarchical
    targets: [hacksaw]
    room_hint: workshop
  - instruction: "Check the bathroom cabinet among the grooming things. My fingernails have grown so long they catch on my sweater."
    kind: hierarchical
    targets: [nail clippers]
    room_hint: bathroom
  - instruction: "Rummage through the kitchen drawers for the gadget that takes the skin off carrots, would you?"
    kind: hierarchical
    targets: [peeler]
    room_hint: kitchen
  - instruction: "My accountant wants copies of the tax files on the computer. Search the box of computer accessories in the home office for something small he can carry away in his pocket."
    kind: hierarchical
    targets: [usb drive]
    room_hint: office
  - instruction: "There's a jewellery box in the bedroom. My shirt has French cuffs with no buttons, so find what closes them."
    kind: hierarchical
    targets: [cufflinks]
    room_hint: bedroom

  # --- abstract social concepts
  - instruction: "Uncle Pete's funeral is this afternoon. Please lay out what Dad should wear: the dark outfit, something to knot at his neck, and proper shoes."
    kind: social
    targets: [suit, tie, dress shoes]
  - instruction: "It's Maria's last day before she retires and the whole team wants to write her a few kind words. Bring what we'll all sign, and something to sign it with."
    kind: social
    targets: [greeting card, pen]
  - instruction: "Tonight the bowling league crowns its champion and she gets to lift it over her head on stage. Can you find it in the storage room?"
    kind: social
    targets: [trophy]
    room_hint: storage room
  - instruction: "Nobody at the neighbourhood meet-and-greet knows anyone yet. Bring what people write their first names on and stick to their shirts."
    kind: social
    targets: [name tag]
  - instruction: "It's Independence Day, and we always hang ours from the balcony so the whole street can see it."
    kind: social
    targets: [flag]
    room_hint: balcony

  # --- multiple targets in one instruction
  - instruction: "I'm due on the construction site at seven: hard hat, steel-toe boots and that reflective vest, please."
    kind: multi_target
    targets: [hard hat, work boots, safety vest]
  - instruction: "Pancakes for breakfast! The pan's already hot, so I just need the flour, the eggs and something to flip them with."
    kind: multi_target
    targets: [flour, eggs, spatula]
  - instruction: "Let's wash the car out on the driveway. Could you get a bucket, a sponge and the garden hose?"
    kind: multi_target
    targets: [bucket, sponge, garden hose]
  - instruction: "We head to the lake at dawn to catch trout. Where are my rod, the tackle box and the bait?"
    kind: multi_target
    targets: [fishing rod, tackle box, bait]
  - instruction: "Clara's violin lesson is right after school; she'll need her violin, her sheet music and the folding music stand."
    kind: multi_target
    targets: [violin, sheet music, music stand]

  # --- descriptions with attributes
  - instruction: "Could you bring down the big blue suitcase from the attic?"
    kind: description
    targets: [{name: suitcase, attributes: [big, blue]}]
    room_hint: attic
  - instruction: "Somewhere in the dining room there's a tall white vase. Fetch it, please."
    kind: description
    targets: [{name: vase, attributes: [tall, white]}]
    room_hint: dining room
  - instruction: "Have you seen my small black notebook? I think I left it in the home office."
    kind: description
    targets: [{name: notebook, attributes: [small, black]}]
    room_hint: office
  - instruction: "Is the long orange extension cord still in the garage? I need it out on the patio."
    kind: description
    targets: [{name: extension cord, attributes: [long, orange]}]
    room_hint: garage
  - instruction: "The baby won't settle without her small pink teddy bear, and it's somewhere in the nursery."
    kind: description
    targets: [{name: teddy bear, attributes: [small, pink]}]
    room_hint: nursery

  # --- counts
  - instruction: "We're six at dinner tonight, so put a wine glass at every place in the dining room."
    kind: count
    targets: [{name: wine glass, count: 6}]
    room_hint: dining room
  - instruction: "The bed in the guest room has only one pillow. Grab two more."
    kind: count
    targets: [{name: pillow, count: 2}]
    room_hint: bedroom
  - instruction: "Our clock has stopped ticking; find me a couple of batteries for it."
    kind: count
    targets: [{name: batteries, count: 2}]
  - instruction: "Do we have at least four apples? I'm making a crumble."
    kind: count
    targets: [{name: apple, count: 4}]
  - instruction: "Three guests just walked in with their jackets. Get a hanger for each of them."
    kind: count
    targets: [{name: clothes hanger, count: 3}]
