# Blind held-out instructions: written on 2026-12-14 by a helper that had not read the reasoner or
# its eval results (it read only knowledge.yaml, vocabulary.txt, the scoring docstring, the loader
# and the first 10 lines of seen.yaml / unseen.yaml). Their phrasing AND their concepts are absent
# from knowledge.yaml. This set must NEVER be used to tune the reasoner, its thresholds, its prompts
# or the knowledge base: report its accuracy, do not optimise it. Never add these concepts to the
# knowledge base (walnuts, weekly pill boxes, chapped lips, tired eyes, cardiac arrest, blood oxygen,
# vinyl records, saving coins, false teeth, sleeping newborns, resealing a bathtub, showing countries
# on a model of the Earth, games nights, visiting toddlers, teething, race judging, martinis,
# marriage proposals, trick-or-treating, shoes-off houses, New Year's toasts, Christmas doors, hole
# punching, keeping hair dry in the shower, cats clawing furniture, garden birds bathing).
#
# Fields: instruction; kind (implicit | hierarchical | social | multi_target | description | count);
# targets: canonical names or {name, attributes (must be kept), count (default 1)};
# room_hint (optional, scored separately from target-set accuracy).
instructions:
  # --- implicit semantics
  - instruction: "Auntie dropped off a load of walnuts still in their shells. What do we use to get at the insides?"
    kind: implicit
    targets: [nutcracker]
  - instruction: "Grandpa can never remember whether he's already taken today's dose. Bring him the thing with a little lid for each day of the week."
    kind: implicit
    targets: [pill organizer]
  - instruction: "My lips are cracked and stinging after a whole windy afternoon outside. Got anything for that?"
    kind: implicit
    targets: [lip balm]
  - instruction: "I've been staring at spreadsheets since eight this morning and my eyes are red and scratchy."
    kind: implicit
    targets: [eye drops]
  - instruction: "A man just collapsed and he has no pulse! Bring the machine that can shock his heart back into rhythm, fast."
    kind: implicit
    targets: [defibrillator]
  - instruction: "The clinic wants Mum's blood oxygen saturation checked twice a day. Can you fetch what we need for that?"
    kind: implicit
    targets: [pulse oximeter]
  - instruction: "Grandma dug out her old vinyl LPs and is dying to hear them again this evening."
    kind: implicit
    targets: [record player]
  - instruction: "Leo wants to start putting his pocket-money coins aside so he can buy a model train one day."
    kind: implicit
    targets: [piggy bank]
  - instruction: "Grandad popped his false gnashers in a glass to soak last night, and now he can't chew his breakfast without them."
    kind: implicit
    targets: [dentures]
  - instruction: "The newborn has finally dozed off upstairs. I want to know the second she stirs while I'm downstairs."
    kind: implicit
    targets: [baby monitor]
  - instruction: "I've dug the old mouldy silicone out from around the tub; now I need to squeeze a fresh bead along the edge."
    kind: implicit
    targets: [caulk gun]
  - instruction: "Could you show the kids where Peru is compared with Japan on a spinning model of the Earth?"
    kind: implicit
    targets: [globe]

  # --- multiple targets
  - instruction: "Tonight is games night: Yahtzee first, then a few hands of poker."
    kind: multi_target
    targets: [dice, playing cards]
  - instruction: "Our friends' one-year-old is staying with us this weekend. We need somewhere to put her down at night that she can't roll out of and a seat that lets her join us at the table for meals."
    kind: multi_target
    targets: [crib, high chair]
  - instruction: "The little one is getting her first tooth: she's gnawing on everything and drooling all down her front."
    kind: multi_target
    targets: [teether, bib]
  - instruction: "I'm judging the three-legged race at the school sports day. I need something to blow to start each heat and something to see how many seconds the winner took."
    kind: multi_target
    targets: [whistle, stopwatch]
  - instruction: "Martinis for eight tonight! Find what the bartender shakes them in, and something to keep the cubes from melting on the bar."
    kind: multi_target
    targets: [cocktail shaker, ice bucket]

  # --- abstract social concepts
  - instruction: "Tom is going down on one knee tonight to ask Anna to marry him, and he can't do it empty-handed."
    kind: social
    targets: [ring]
  - instruction: "My son is going trick-or-treating as a pirate tonight and has nothing to wear for it."
    kind: social
    targets: [costume]
  - instruction: "In our house everyone leaves their street footwear at the entrance. Bring our visitors something comfy to shuffle around the house in."
    kind: social
    targets: [slippers]
  - instruction: "It's ten minutes to midnight on New Year's Eve. Get everything ready for the traditional toast."
    kind: social
    targets: [champagne, champagne flute]
  - instruction: "Decorate the front door the way people traditionally do for Christmas."
    kind: social
    targets: [wreath]

  # --- uncommon descriptions
  - instruction: "Go to the dented copper kettle."
    kind: description
    targets: [{name: kettle, attributes: [dented, copper]}]
  - instruction: "Somewhere on this floor there's a lopsided orange armchair. Go and wait beside it."
    kind: description
    targets: [{name: armchair, attributes: [lopsided, orange]}]
  - instruction: "Could you find the striped purple bean bag?"
    kind: description
    targets: [{name: bean bag, attributes: [striped, purple]}]
  - instruction: "Head over to the skinny yellow filing cabinet."
    kind: description
    targets: [{name: filing cabinet, attributes: [skinny, yellow]}]

  # --- hierarchical search
  - instruction: "Go into the home office and find the gadget that makes the two holes down the edge of these pages so I can file them."
    kind: hierarchical
    targets: [hole punch]
    room_hint: office
  - instruction: "Look in the bathroom for the thing I pull over my curls so they stay out of the water."
    kind: hierarchical
    targets: [shower cap]
    room_hint: bathroom
  - instruction: "Check the living room for the thing our cat is meant to claw instead of the sofa."
    kind: hierarchical
    targets: [cat tree]
    room_hint: living room
  - instruction: "Have a look around the garden for the shallow stone basin the sparrows splash about in."
    kind: hierarchical
    targets: [bird bath]
    room_hint: garden
