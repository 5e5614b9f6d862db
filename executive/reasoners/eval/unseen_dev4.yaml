# Fourth development set (dev4): abstract everyday instructions, weighted towards social
# occasions (hosting, etiquette, ceremonies, caring for someone, gifts) and implicit needs, over
# household, office and outdoor situations. Written on 2026-12-14 (round 5 of issue 6) from the
# writer's own judgement, BEFORE the writer read the knowledge base or the reasoner code in detail
# and before it was first run; the expected targets are canonical vocabulary names chosen by
# commonsense, not by what the reasoner returns. Its first run is recorded in docs/reasoner.md
# ("Round 5"). A development set like dev2 and dev3: read freely and used for development, so it
# overstates generalisation once tuned on; the blind sets are the honest numbers.
#
# Fields: instruction; kind (implicit | hierarchical | social | multi_target | description | count);
# targets: canonical names or {name, attributes (must be kept), count (default 1)};
# room_hint (optional, scored separately from target-set accuracy).
instructions:
  # --- social occasions
  - instruction: "Grandma is staying with us this week and she always feels the cold at night."
    kind: social
    targets: [blanket]
  - instruction: "The children want to throw a tea party for their dolls this afternoon."
    kind: social
    targets: [teapot, teacup]
  - instruction: "We've been invited to the neighbours' pool party on Sunday."
    kind: social
    targets: [swimsuit, towel]
  - instruction: "Mum's birthday cake is ready, we just have to light it up before we sing."
    kind: social
    targets: [candle, lighter]
  - instruction: "The lads are coming round to watch the match; put out something to nibble on."
    kind: social
    targets: [snacks, bowl]
  - instruction: "A new colleague starts tomorrow and her desk has nothing to write with."
    kind: social
    targets: [pen, notebook]
  - instruction: "I'm meeting my girlfriend's parents for the first time and don't want to arrive empty-handed."
    kind: social
    targets: [flowers]
  - instruction: "Our hosts cooked a wonderful meal and I'd like to write them a thank-you note."
    kind: social
    targets: [greeting card, pen]
  - instruction: "The kids want to leave a snack out for Santa on Christmas Eve."
    kind: social
    targets: [cookies, milk]
  - instruction: "My elderly neighbour hurt her hip and needs something to lean on when she walks."
    kind: social
    targets: [walking cane]
  - instruction: "I have a job interview at the bank tomorrow and want to look professional."
    kind: social
    targets: [suit, tie]
  - instruction: "It's our anniversary; make the dinner table feel romantic."
    kind: social
    targets: [candle]
  - instruction: "The visitors from head office look thirsty after their long drive."
    kind: social
    targets: [water bottle]
  - instruction: "My nephew turns seven today and his present still isn't wrapped."
    kind: social
    targets: [wrapping paper]
  - instruction: "My best friend's dog died yesterday; I want to send her a few kind words."
    kind: social
    targets: [greeting card]
  # --- implicit needs
  - instruction: "My phone is nearly dead and I have a four-hour train ride ahead."
    kind: implicit
    targets: [phone charger]
  - instruction: "The power just went out and the hallway is pitch black."
    kind: implicit
    targets: [flashlight]
  - instruction: "The houseplants on the windowsill look dry and droopy."
    kind: implicit
    targets: [watering can]
  - instruction: "I've got a splinter stuck in my thumb."
    kind: implicit
    targets: [tweezers]
  - instruction: "This report has to be fastened together before the meeting."
    kind: implicit
    targets: [stapler]
  - instruction: "My shirt is all creased and I have to leave in ten minutes."
    kind: implicit
    targets: [iron]
  - instruction: "The sun is blazing at the beach and my shoulders are going red."
    kind: implicit
    targets: [sunscreen]
  - instruction: "I want to hang this picture but there's nothing to knock the nail in with."
    kind: implicit
    targets: [hammer]
  - instruction: "The garden path is buried under fallen autumn leaves."
    kind: implicit
    targets: [rake]
  - instruction: "It's started pouring and I have to walk to the bus stop."
    kind: implicit
    targets: [umbrella]
  - instruction: "The toddler's nose keeps running."
    kind: implicit
    targets: [tissues]
  - instruction: "I can barely make out the tiny print on this medicine label."
    kind: implicit
    targets: [magnifying glass]
  # --- hierarchical
  - instruction: "Look in the garage for the bicycle pump."
    kind: hierarchical
    targets: [bicycle pump]
    room_hint: garage
  - instruction: "Go to the bathroom and fetch the hair dryer from there."
    kind: hierarchical
    targets: [hair dryer]
    room_hint: bathroom
  - instruction: "Search the office for the stapler."
    kind: hierarchical
    targets: [stapler]
    room_hint: office
  # --- several targets
  - instruction: "Bring the tent, a sleeping bag and the lantern for the campsite."
    kind: multi_target
    targets: [tent, sleeping bag, lantern]
  - instruction: "Get me the laptop, the headphones and a mouse."
    kind: multi_target
    targets: [laptop, headphones, mouse]
  - instruction: "Put the shampoo, a towel and the rubber duck by the bathtub."
    kind: multi_target
    targets: [shampoo, towel, rubber duck]
  # --- uncommon descriptions
  - instruction: "Find the small red toolbox under the workbench."
    kind: description
    targets: [{name: toolbox, attributes: [small, red]}]
  - instruction: "Bring me the blue ceramic mug with the chipped handle."
    kind: description
    targets: [{name: mug, attributes: [blue, ceramic]}]
  - instruction: "Look for the round wooden cutting board."
    kind: description
    targets: [{name: cutting board, attributes: [round, wooden]}]
  # --- counts
  - instruction: "Fetch four chairs for the meeting."
    kind: count
    targets: [{name: chair, count: 4}]
  - instruction: "Bring three towels to the guest bathroom."
    kind: count
    targets: [{name: towel, count: 3}]
  - instruction: "We need two umbrellas and a raincoat."
    kind: count
    targets: [{name: umbrella, count: 2}, rain jacket]
