# TIAMAT indoor suite: the paper's Table 1 indoor columns (Apartment 1, Apartment 2), rebuilt on the
# project's scenes. Eight abstract tasks per scene, of the paper's kinds: implicit semantics
# ("it is raining" -> umbrella), hierarchical search ("check the garage for tools"), abstract social
# concepts ("black-tie party" -> suit, shoes, tie) and multi-target tasks across distant rooms.
# Instructions never list the answer; targets (hidden from the agent) are labels of the scene, each
# one a reasonable person would pick. Every look-alike of a target sits in another room.
# The robot drives at most 1 m/s; limits are simulated seconds.
name: tiamat-indoor
description: DARPA TIAMAT-style abstract navigation tasks in two apartments (SR and MTUR).
time_limit_s: 600
success_radius_m: 1.5
episodes:
  # ---------------------------------------------------------------- apartment_1 (start: entrance)
  - id: apt1-rain
    scene: apartment_1
    instruction: "The forecast says it will rain all afternoon. Help Rob find an umbrella, a jacket that suits the weather, and the right pair of shoes."
    targets: [umbrella, rain jacket, rain boots]   # implicit; look-alikes cane, leather jacket, sneakers elsewhere
    time_limit_s: 450
  - id: apt1-picture-frame
    scene: apartment_1
    instruction: "Check the garage for tools: I want to hang a picture frame, so I need something to knock a nail in and something to measure the wall with."
    targets: [hammer, measuring tape]   # hierarchical; the kitchen mallet and the study ruler are decoys
  - id: apt1-black-tie
    scene: apartment_1
    instruction: "I'm off to a black-tie gala tonight. Find me the suit, the shoes and the tie I should wear."
    targets: [suit, dress shoes, bow tie]   # social concept; bathrobe, slippers and scarf are decoys
  - id: apt1-cut-hand
    scene: apartment_1
    instruction: "I just sliced my finger while cooking and it won't stop bleeding. Find me something to patch it up."
    targets: [first aid kit]
    time_limit_s: 450
  - id: apt1-smoke
    scene: apartment_1
    instruction: "Smoke is coming out of the oven! Quickly, find something I can put a fire out with."
    targets: [fire extinguisher]   # the red thermos by the front door is the decoy
    time_limit_s: 450
  - id: apt1-grandpa-evening
    scene: apartment_1
    instruction: "Grandpa is settling in for the evening. Bring him the aid he walks with, something cosy for his feet, and the novel he was reading in the living room."
    targets: [walking cane, slippers, book]   # multi-target, bedroom and living room
  - id: apt1-toddler
    scene: apartment_1
    instruction: "The little one can't stop crying. Can you find her a soft toy to cuddle?"
    targets: [teddy bear]
    time_limit_s: 450
  - id: apt1-homework
    scene: apartment_1
    instruction: "My daughter has to draw straight lines for her geometry homework and then pack everything into her school bag. Find what she needs."
    targets: [ruler, backpack]   # multi-target, study and second bedroom
  # ---------------------------------------------------------------- apartment_2 (start: hall)
  - id: apt2-rain
    scene: apartment_2
    instruction: "It's going to pour all day. Get Maria ready to head out: an umbrella, a jacket that will keep her dry and some suitable footwear."
    targets: [umbrella, rain jacket, rain boots]   # mudroom, behind the garage or the laundry
  - id: apt2-garage-tools
    scene: apartment_2
    instruction: "Check the garage for tools. I need to bore a hole in the wall and then tighten a bolt."
    targets: [power drill, wrench]   # the kitchen pliers are the decoy
  - id: apt2-black-tie
    scene: apartment_2
    instruction: "We're invited to a black-tie dinner. Find the formal outfit, the tie and the shoes that go with it."
    targets: [suit, bow tie, dress shoes]
  - id: apt2-keys
    scene: apartment_2
    instruction: "I'm about to leave and lock up, but I can't remember where I put the thing I need to lock the front door."
    targets: [house keys]
    time_limit_s: 300
  - id: apt2-small-print
    scene: apartment_2
    instruction: "Grandma wants to read in bed tonight but she can't make out the small print. Find what will help her."
    targets: [reading glasses]
    time_limit_s: 450
  - id: apt2-after-shower
    scene: apartment_2
    instruction: "I'm about to have a shower. Find me something to dry off with and something to wrap myself in afterwards."
    targets: [towel, bathrobe]
    time_limit_s: 450
  - id: apt2-day-hike
    scene: apartment_2
    instruction: "We're going on a day hike tomorrow. Find a bag to carry our things in and something that keeps coffee hot for hours."
    targets: [backpack, red thermos]   # multi-target, guest bedroom and kitchen at opposite corners
  - id: apt2-sprained-ankle
    scene: apartment_2
    instruction: "Dad twisted his ankle on the stairs. Find the medical supplies, and something he can lean on while he walks."
    targets: [first aid kit, walking cane]   # multi-target, bathroom and living room
