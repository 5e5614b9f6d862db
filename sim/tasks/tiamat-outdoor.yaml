# TIAMAT outdoor suite: the paper's Table 1 outdoor columns (Camping Site, Factory) on the
# project's scenes. Eight abstract tasks per scene: implicit semantics ("measure the perimeter of a
# pipe" -> measuring tape, the paper's Fig. 7), hierarchical search (a named area first), social
# concepts and multi-target tasks whose targets lie in different, distant areas of a large map.
# Instructions never list the answer; targets (hidden from the agent) are labels of the scene.
# The robot drives at most 1 m/s; limits are simulated seconds.
name: tiamat-outdoor
description: DARPA TIAMAT-style abstract navigation tasks at a campground and an industrial yard (SR and MTUR).
time_limit_s: 900
success_radius_m: 1.5
episodes:
  # ---------------------------------------------------------------- camping_site (start: parking lot)
  - id: camp-rain
    scene: camping_site
    instruction: "Dark clouds are rolling in over the lake. Find me a jacket and boots that will keep me dry."
    targets: [rain jacket, rain boots]   # campsite A; the leather jacket and hiking boots are decoys
  - id: camp-tent-pegs
    scene: camping_site
    instruction: "The ground at the campsites is hard and the tent pegs won't go in. Find something to pound them with over there."
    targets: [mallet]   # campsite B; the ranger's hammer is the decoy
  - id: camp-canoe
    scene: camping_site
    instruction: "Check down by the lake: we want to take the canoe out. Find what we need to move it through the water and to stay safe if we tip over."
    targets: [paddle, life jacket]   # hierarchical: the lakeside at the far north
    time_limit_s: 1200
  - id: camp-burned-hand
    scene: camping_site
    instruction: "A camper burned her hand on the stove. The rangers should have medical supplies somewhere; find them."
    targets: [first aid kit]   # ranger station, far east
  - id: camp-dinner
    scene: camping_site
    instruction: "We're cooking dinner at the first campsite tonight. Find the thing to cook on and some wood for the campfire."
    targets: [camp stove, firewood bundle]
  - id: camp-catch
    scene: camping_site
    instruction: "The kids want to play catch at the picnic area. Find them something to throw to each other."
    targets: [frisbee]
  - id: camp-dawn-fishing
    scene: camping_site
    instruction: "I'm going fishing before sunrise. Find my rod down at the lake, and the handheld light I left at the campsite on the east side."
    targets: [fishing rod, flashlight]   # multi-target: lakeside (north-west) and campsite C (east)
    time_limit_s: 1200
  - id: camp-overdue-hiker
    scene: camping_site
    instruction: "A hiker is overdue on the trails. Get me what we need to call the other rangers and to see which routes she might have taken."
    targets: [radio, trail map]   # ranger station
  # ---------------------------------------------------------------- factory (start: gate)
  - id: factory-pipe
    scene: factory
    instruction: "I need to measure the perimeter of a pipe."
    targets: [measuring tape]   # the paper's example; the trailer's ruler is the decoy
  - id: factory-hot-work
    scene: factory
    instruction: "Someone is about to start hot work in the maintenance shed. Find the gear that protects his face from the sparks, and something that makes him easy for drivers to see."
    targets: [welding helmet, safety vest]
  - id: factory-inspector
    scene: factory
    instruction: "A new inspector arrives for a site tour. She needs a helmet, protection for her eyes and gloves for handling parts; they are spread around the yard."
    targets: [hard hat, safety goggles, work gloves]   # multi-target: office trailer (south) and workshop (north)
    time_limit_s: 1200
  - id: factory-generator
    scene: factory
    instruction: "The generator has run out of fuel. Find what we keep the petrol in."
    targets: [gas can]   # tank farm, far east
  - id: factory-leak
    scene: factory
    instruction: "Something in the pipe rack area is dripping. Find the part that controls the flow, then a tool from the workshop to tighten it."
    targets: [valve, wrench]   # multi-target: pipe rack (centre) and workshop (north-west); shed pliers are a decoy
    time_limit_s: 1200
  - id: factory-sparks
    scene: factory
    instruction: "Sparks from a grinder set some cardboard alight near the shipping containers! Find something to put it out."
    targets: [fire extinguisher]   # the red thermos and the red gas can are decoys
  - id: factory-lunch
    scene: factory
    instruction: "It's the lunch break. Find my hot drink in the office trailer, and the hand protection I left on the workshop bench."
    targets: [red thermos, work gloves]   # multi-target: trailer (south) and workshop (north)
    time_limit_s: 1200
  - id: factory-truck
    scene: factory
    instruction: "A truck is backing into the loading dock. Find something to mark off the area, and the tool we use to move the pallets."
    targets: [traffic cone, pallet jack]   # either cone counts
    time_limit_s: 1200
