# Apartment 2 — a larger residence in the spirit of the DARPA TIAMAT "Apartment 2" (Indoor-2)
# environment: weather -> rain jacket, garage -> tools, black-tie party -> formal suit.
#
#   y=14 +--------------------+------+-----------------+---------+--------+
#        |   guest_bedroom    |      |  master_bedroom | closet  | office |
#   y=9.5+---------+----------+ hall |                 +---------+        |
#        | mudroom | laundry  |      |                 | bathroom|        |
#   y=6  +--door---+----------+      +-----------------+---------+--door--+  y=7
#        |        garage      |      |   living_room   |     kitchen      |
#   y=0  +--------------------+------+-----------------+------------------+
#       x=0      x=3.5       x=7   x=9.5            x=15       x=17     x=20
#
# The robot starts at the front door at the south end of the central hall. Rain gear hangs in
# the mudroom (reached through the garage or the laundry), tools sit on the garage workbench,
# formal wear is in the master bedroom's walk-in closet.
name: apartment_2
kind: indoor
description: Two-wing house around a central hall; garage, mudroom and laundry west, living areas and bedrooms east.
bounds: [0.0, 0.0, 20.0, 14.0]
start: [8.25, 1.0, 1.5708]           # south end of the hall, facing north (+y)

walls:
  # x = 7: west wing | hall. Doors: garage y 2.0-3.5, laundry y 7.0-8.2, guest bedroom y 11.0-12.2
  - [7.0, 0.0, 7.0, 2.0]
  - [7.0, 3.5, 7.0, 7.0]
  - [7.0, 8.2, 7.0, 11.0]
  - [7.0, 12.2, 7.0, 14.0]
  # y = 6: garage | mudroom and laundry, mudroom door x 1.0-2.2
  - [0.0, 6.0, 1.0, 6.0]
  - [2.2, 6.0, 7.0, 6.0]
  # x = 3.5: mudroom | laundry, door y 7.0-8.2
  - [3.5, 6.0, 3.5, 7.0]
  - [3.5, 8.2, 3.5, 9.5]
  - [0.0, 9.5, 7.0, 9.5]             # mudroom and laundry | guest bedroom, no door
  # x = 9.5: hall | east wing. Living room open y 1.5-4.5, master bedroom door y 8.0-9.2
  - [9.5, 0.0, 9.5, 1.5]
  - [9.5, 4.5, 9.5, 8.0]
  - [9.5, 9.2, 9.5, 14.0]
  # y = 7: living room and kitchen | bedrooms and office, office door x 18.0-19.2
  - [9.5, 7.0, 18.0, 7.0]
  - [19.2, 7.0, 20.0, 7.0]
  # x = 15: living room | kitchen, open y 2.0-4.0
  - [15.0, 0.0, 15.0, 2.0]
  - [15.0, 4.0, 15.0, 7.0]
  # x = 14.5: master bedroom | bathroom and closet. Doors: bathroom y 8.0-9.2, closet y 12.0-13.2
  - [14.5, 7.0, 14.5, 8.0]
  - [14.5, 9.2, 14.5, 12.0]
  - [14.5, 13.2, 14.5, 14.0]
  - [14.5, 11.0, 17.0, 11.0]         # bathroom | closet, no door
  - [17.0, 7.0, 17.0, 14.0]          # bathroom and closet | office

rooms:
  - {name: garage, box: [0.0, 0.0, 7.0, 6.0]}
  - {name: mudroom, box: [0.0, 6.0, 3.5, 9.5]}
  - {name: laundry, box: [3.5, 6.0, 7.0, 9.5]}
  - {name: guest_bedroom, box: [0.0, 9.5, 7.0, 14.0]}
  - {name: hall, box: [7.0, 0.0, 9.5, 14.0]}
  - {name: living_room, box: [9.5, 0.0, 15.0, 7.0]}
  - {name: kitchen, box: [15.0, 0.0, 20.0, 7.0]}
  - {name: master_bedroom, box: [9.5, 7.0, 14.5, 14.0]}
  - {name: bathroom, box: [14.5, 7.0, 17.0, 11.0]}
  - {name: walk_in_closet, box: [14.5, 11.0, 17.0, 14.0]}
  - {name: office, box: [17.0, 7.0, 20.0, 14.0]}

furniture:
  # garage
  - {label: car, box: [1.0, 0.5, 2.9, 4.6], height: 1.5, color: steelblue}
  - {label: workbench, box: [5.0, 0.15, 6.85, 0.85], height: 0.5, color: saddlebrown}  # low (0.5 m): the cameras are 0.6 m up and cannot see what lies flat on a 0.9 m top
  - {label: tool shelf, box: [6.3, 4.0, 6.85, 5.85], height: 1.2, color: gray}
  # mudroom
  - {label: mudroom bench, box: [0.15, 8.6, 2.0, 9.35], height: 0.45, color: peru}
  - {label: coat hooks, box: [2.3, 9.3, 3.3, 9.42], height: 1.7, color: saddlebrown}
  # laundry
  - {label: washing machine, box: [6.2, 8.7, 6.85, 9.35], height: 0.85, color: white}
  - {label: dryer, box: [5.5, 8.7, 6.15, 9.35], height: 0.85, color: white}
  - {label: utility shelf, box: [3.65, 8.9, 5.0, 9.35], height: 1.5, color: gray}
  # guest bedroom
  - {label: bed, box: [0.2, 11.0, 2.2, 13.85], height: 0.55, color: lightblue}
  - {label: nightstand, box: [2.3, 13.3, 2.8, 13.85], height: 0.55, color: peru}
  - {label: dresser, box: [4.5, 13.35, 6.5, 13.85], height: 0.9, color: sienna}
  - {label: armchair, box: [0.3, 9.7, 1.1, 10.5], height: 0.9, color: rosybrown}
  # hall
  - {label: shoe bench, box: [7.1, 0.15, 7.6, 1.2], height: 0.45, color: burlywood}
  - {label: console table, box: [9.0, 5.0, 9.35, 6.5], height: 0.5, color: saddlebrown}  # low (0.5 m): the cameras are 0.6 m up and cannot see what lies flat on a 0.9 m top
  # living room
  - {label: sofa, box: [11.0, 6.0, 14.0, 6.85], height: 0.85, color: gray}
  - {label: coffee table, box: [11.8, 4.2, 13.2, 5.0], height: 0.45, color: saddlebrown}
  - {label: tv stand, box: [11.0, 0.15, 14.0, 0.6], height: 0.5, color: black}
  - {label: armchair, box: [9.7, 5.5, 10.5, 6.3], height: 0.9, color: darkolivegreen}
  # kitchen
  - {label: kitchen counter, box: [15.5, 0.15, 19.85, 0.75], height: 0.9, color: lightgray}
  - {label: kitchen counter, box: [19.25, 0.75, 19.85, 5.0], height: 0.9, color: lightgray}
  - {label: refrigerator, box: [19.15, 5.2, 19.85, 6.0], height: 1.8, color: silver}
  - {label: kitchen island, box: [16.5, 2.5, 18.0, 3.7], height: 0.9, color: whitesmoke}
  # master bedroom
  - {label: bed, box: [11.0, 11.0, 13.2, 13.85], height: 0.6, color: lightsteelblue}
  - {label: nightstand, box: [13.3, 13.3, 13.8, 13.85], height: 0.55, color: peru}
  - {label: dresser, box: [9.65, 10.0, 10.15, 11.5], height: 0.9, color: saddlebrown}
  # walk-in closet
  - {label: clothes rail, box: [15.3, 13.75, 16.85, 13.9], height: 1.9, color: whitesmoke}
  - {label: shoe shelf, box: [16.4, 11.15, 16.85, 12.8], height: 0.4, color: burlywood}
  - {label: drawer unit, box: [14.65, 11.15, 15.5, 11.55], height: 0.5, color: white}  # low (0.5 m): the cameras are 0.6 m up and cannot see what lies flat on a 0.9 m top
  # bathroom
  - {label: shower, box: [16.0, 9.8, 16.85, 10.85], height: 2.0, color: lightcyan}
  - {label: vanity, box: [15.2, 7.15, 16.85, 7.7], height: 0.85, color: white}
  - {label: toilet, box: [16.2, 8.3, 16.85, 8.9], height: 0.75, color: white}
  # office
  - {label: desk, box: [17.15, 12.9, 19.85, 13.85], height: 0.75, color: tan}
  - {label: bookshelf, box: [19.35, 8.0, 19.85, 11.5], height: 2.0, color: sienna}
  - {label: office chair, box: [18.2, 12.2, 18.8, 12.8], height: 0.9, color: black}

objects:
  # garage: tools on the workbench and shelf
  - {label: hammer, position: [5.3, 0.5], size: [0.33, 0.12, 0.04], color: firebrick, attributes: [steel head, claw, fibreglass handle, tool]}
  - {label: wrench, position: [5.75, 0.5], size: [0.3, 0.06, 0.015], color: silver, attributes: [adjustable, steel, chrome, tool]}
  - {label: measuring tape, position: [6.2, 0.5], size: [0.08, 0.04, 0.08], color: yellow, attributes: [retractable, metal tape, 8 m, tool]}
  - {label: screwdriver, position: [6.6, 0.5], size: [0.22, 0.03, 0.03], color: red, attributes: [phillips, steel, plastic handle, tool]}
  - {label: toolbox, position: [4.2, 0.4], size: [0.5, 0.22, 0.24], color: red, attributes: [metal, portable, handle, tools]}
  - {label: fire extinguisher, position: [6.7, 3.8], size: [0.18, 0.18, 0.55], color: red, attributes: [metal, pressurized, safety, hose]}
  - {label: power drill, position: [6.55, 5.0], size: [0.25, 0.08, 0.22], color: orange, attributes: [cordless, battery, electric, tool]}
  # mudroom: rain gear
  - {label: rain jacket, position: [2.8, 9.1], size: [0.5, 0.3, 0.8], z: 0.9, color: yellow, attributes: [waterproof, hooded, nylon, raincoat]}
  - {label: rain boots, position: [0.6, 8.2], size: [0.3, 0.12, 0.4], color: darkgreen, attributes: [rubber, waterproof, tall, wellington]}
  - {label: umbrella, position: [0.3, 6.35], size: [0.08, 0.08, 0.9], color: navy, attributes: [waterproof, folding, nylon canopy, curved handle]}
  # laundry
  - {label: sneakers, position: [4.5, 6.4], size: [0.3, 0.12, 0.12], color: white, attributes: [canvas, laces, sporty, rubber sole]}
  - {label: mallet, position: [4.3, 9.12], size: [0.3, 0.1, 0.08], color: black, attributes: [rubber head, wooden handle, tool]}
  - {label: laundry basket, position: [5.8, 9.0], size: [0.5, 0.4, 0.3], color: beige, attributes: [wicker, clothes, handles]}
  - {label: detergent bottle, position: [6.5, 9.0], size: [0.15, 0.1, 0.3], color: orange, attributes: [plastic, liquid, laundry]}
  # guest bedroom
  - {label: leather jacket, position: [1.9, 11.5], size: [0.5, 0.35, 0.12], color: saddlebrown, attributes: [leather, zip, bomber, jacket]}
  - {label: scarf, position: [5.0, 13.6], size: [0.4, 0.2, 0.04], color: crimson, attributes: [wool, knitted, winter, long]}
  - {label: alarm clock, position: [2.55, 13.55], size: [0.12, 0.06, 0.1], color: black, attributes: [digital, electronic, bedside]}
  - {label: backpack, position: [3.5, 13.6], size: [0.3, 0.2, 0.45], color: darkolivegreen, attributes: [canvas, zip, hiking, straps]}
  # hall
  - {label: house keys, position: [9.2, 5.7], size: [0.08, 0.05, 0.02], color: silver, attributes: [metal, keyring, small]}
  # living room
  # The cane leans on the armchair's east side. It stood in the 0.5 m gap between the armchair,
  # the sofa's end and the wall, where the nearest spot a Spot-sized robot can stand is 1.2-1.3 m
  # away: even the oracle timed out there (apt2-sprained-ankle).
  - {label: walking cane, position: [10.6, 5.75], size: [0.05, 0.05, 0.9], color: saddlebrown, attributes: [wooden, curved handle, walking aid, rubber tip]}
  - {label: tv remote, position: [12.2, 4.6], size: [0.18, 0.05, 0.02], color: black, attributes: [plastic, buttons, electronic]}
  - {label: book, position: [12.8, 4.6], size: [0.24, 0.17, 0.03], color: darkred, attributes: [hardcover, paper, novel]}
  - {label: television, position: [12.5, 0.35], size: [1.3, 0.1, 0.75], color: black, attributes: [screen, electronic, flat]}
  - {label: houseplant, position: [14.6, 6.5], size: [0.4, 0.4, 1.0], color: forestgreen, attributes: [leafy, ceramic pot, indoor plant]}
  # kitchen
  - {label: red thermos, position: [16.9, 3.1], size: [0.09, 0.09, 0.28], color: red, attributes: [insulated, stainless steel, drink, screw lid]}
  - {label: pliers, position: [17.0, 0.45], size: [0.2, 0.06, 0.02], color: red, attributes: [steel, needle-nose, red handles, tool]}
  - {label: tall white trash bin, position: [15.4, 6.5], size: [0.4, 0.4, 0.8], color: white, attributes: [plastic, tall, pedal, lid]}
  - {label: cutting board, position: [18.0, 0.45], size: [0.4, 0.25, 0.02], color: burlywood, attributes: [wooden, kitchen, flat]}
  - {label: toaster, position: [19.55, 2.0], size: [0.2, 0.3, 0.2], color: silver, attributes: [electric, stainless steel, two-slot]}
  - {label: coffee mug, position: [17.5, 3.1], size: [0.09, 0.09, 0.1], color: white, attributes: [ceramic, handle, drink]}
  # master bedroom
  - {label: slippers, position: [10.6, 11.5], size: [0.28, 0.2, 0.08], color: navy, attributes: [plush, soft, indoor, fleece-lined]}
  - {label: reading glasses, position: [13.55, 13.55], size: [0.14, 0.05, 0.04], color: black, attributes: [glass lenses, folding, plastic frame]}
  # walk-in closet: formal wear
  - {label: suit, position: [15.8, 13.55], size: [0.55, 0.3, 1.0], z: 0.8, color: darkslategray, attributes: [formal, wool, tailored, two-piece]}
  - {label: dress shoes, position: [16.62, 11.6], size: [0.12, 0.3, 0.12], color: black, attributes: [leather, formal, polished, laces]}
  - {label: bow tie, position: [15.0, 11.35], size: [0.12, 0.06, 0.05], color: black, attributes: [silk, formal, black tie]}
  # bathroom
  - {label: bathrobe, position: [14.85, 10.5], size: [0.3, 0.45, 1.0], z: 0.5, color: white, attributes: [terry cloth, soft, belted, bath]}
  - {label: first aid kit, position: [15.6, 7.42], size: [0.25, 0.18, 0.1], color: white, attributes: [first aid, medical, red cross, plastic case]}
  - {label: towel, position: [16.4, 7.42], size: [0.3, 0.2, 0.1], color: lightblue, attributes: [cotton, folded, bath]}
  # office
  - {label: ruler, position: [17.6, 13.4], size: [0.3, 0.04, 0.01], color: silver, attributes: [metal, straight, 30 cm, engraved scale]}
  - {label: laptop, position: [18.5, 13.4], size: [0.34, 0.24, 0.02], color: gray, attributes: [computer, electronic, aluminium]}
  - {label: desk lamp, position: [19.5, 13.5], size: [0.15, 0.15, 0.45], color: black, attributes: [metal, adjustable, electric]}
  - {label: short black trash bin, position: [17.35, 7.5], size: [0.3, 0.3, 0.4], color: black, attributes: [plastic, short, office, open top]}

# Pairs a far-away detector can confuse; each pair is split across rooms.
lookalikes:
  - [rain jacket, leather jacket]
  - [rain boots, sneakers]
  - [umbrella, walking cane]
  - [suit, bathrobe]
  - [dress shoes, slippers]
  - [bow tie, scarf]
  - [hammer, mallet]
  - [wrench, pliers]
  - [measuring tape, ruler]
  - [fire extinguisher, red thermos]
  - [first aid kit, toolbox]
  - [tall white trash bin, short black trash bin]
