# Apartment 1 — a residential flat in the spirit of the DARPA TIAMAT "Apartment 1" environment.
#
#   y=13 +-----------------+---------+---------------+----------------+
#        | master_bedroom  | closet  |   bedroom_2   |     study      |
#        |                 +---------+               |                |
#        |                 | bathroom|               |                |
#   y=7.5+----- door ------+-- door -+---- door -----+----- door -----+
#        |                         hallway                            |
#   y=5.5+-- door --+-- open --+------------ door ---+--- door -------+
#        |  garage  | entrance |     living_room     |    kitchen     |
#   y=0  +----------+----------+---------------------+----------------+
#       x=0        x=5        x=8                  x=13.5            x=18
#
# The robot starts in the entrance. Rain gear waits by the front door, tools in the garage,
# formal wear in the walk-in closet; each look-alike sits in a different room.
name: apartment_1
kind: indoor
description: Single-storey flat - garage, entrance, living room, kitchen, hallway, master bedroom with walk-in closet, bathroom, second bedroom, study.
bounds: [0.0, 0.0, 18.0, 13.0]
start: [6.5, 1.8, 1.5708]            # entrance, facing the hallway (+y)

walls:
  # y = 5.5: south rooms | hallway. Doors: garage 1.5-2.7, entrance 5.5-7.0, living 12.0-13.2, kitchen 15.0-16.2
  - [0.0, 5.5, 1.5, 5.5]
  - [2.7, 5.5, 5.5, 5.5]
  - [7.0, 5.5, 12.0, 5.5]
  - [13.2, 5.5, 15.0, 5.5]
  - [16.2, 5.5, 18.0, 5.5]
  # x = 5: garage | entrance, door y 3.0-4.2
  - [5.0, 0.0, 5.0, 3.0]
  - [5.0, 4.2, 5.0, 5.5]
  # x = 8: entrance | living room, open y 1.0-3.0
  - [8.0, 0.0, 8.0, 1.0]
  - [8.0, 3.0, 8.0, 5.5]
  # x = 13.5: living room | kitchen, open y 1.5-3.5
  - [13.5, 0.0, 13.5, 1.5]
  - [13.5, 3.5, 13.5, 5.5]
  # y = 7.5: hallway | north rooms. Doors: master 3.5-4.7, bathroom 6.4-7.6, bedroom_2 10.0-11.2, study 14.5-15.7
  - [0.0, 7.5, 3.5, 7.5]
  - [4.7, 7.5, 6.4, 7.5]
  - [7.6, 7.5, 10.0, 7.5]
  - [11.2, 7.5, 14.5, 7.5]
  - [15.7, 7.5, 18.0, 7.5]
  # x = 5.5: master bedroom | bathroom and closet, closet door y 11.2-12.4
  - [5.5, 7.5, 5.5, 11.2]
  - [5.5, 12.4, 5.5, 13.0]
  - [5.5, 10.5, 8.5, 10.5]           # bathroom | closet, no door
  - [8.5, 7.5, 8.5, 13.0]            # bathroom and closet | bedroom_2
  - [13.0, 7.5, 13.0, 13.0]          # bedroom_2 | study

rooms:
  - {name: garage, box: [0.0, 0.0, 5.0, 5.5]}
  - {name: entrance, box: [5.0, 0.0, 8.0, 5.5]}
  - {name: living_room, box: [8.0, 0.0, 13.5, 5.5]}
  - {name: kitchen, box: [13.5, 0.0, 18.0, 5.5]}
  - {name: hallway, box: [0.0, 5.5, 18.0, 7.5]}
  - {name: master_bedroom, box: [0.0, 7.5, 5.5, 13.0]}
  - {name: bathroom, box: [5.5, 7.5, 8.5, 10.5]}
  - {name: walk_in_closet, box: [5.5, 10.5, 8.5, 13.0]}
  - {name: bedroom_2, box: [8.5, 7.5, 13.0, 13.0]}
  - {name: study, box: [13.0, 7.5, 18.0, 13.0]}

furniture:
  # garage
  - {label: workbench, box: [0.2, 0.15, 3.0, 0.85], height: 0.5, color: saddlebrown}  # low (0.5 m): the cameras are 0.6 m up and cannot see what lies flat on a 0.9 m top
  - {label: tool cabinet, box: [0.15, 1.5, 0.65, 4.0], height: 1.2, color: firebrick}
  - {label: storage shelf, box: [4.3, 0.2, 4.85, 2.6], height: 1.8, color: gray}
  - {label: lawn mower, box: [2.5, 2.5, 3.3, 3.2], height: 0.9, color: green}
  # entrance
  - {label: shoe rack, box: [5.1, 0.2, 5.5, 1.6], height: 0.5, color: burlywood}
  - {label: bench, box: [6.2, 0.1, 7.7, 0.5], height: 0.45, color: peru}
  - {label: coat hooks, box: [7.75, 4.3, 7.9, 5.2], height: 1.7, color: saddlebrown}
  # living room
  - {label: sofa, box: [9.0, 0.15, 12.0, 1.05], height: 0.85, color: slategray}
  - {label: coffee table, box: [9.8, 1.8, 11.2, 2.6], height: 0.45, color: saddlebrown}
  - {label: tv stand, box: [8.6, 4.85, 11.4, 5.35], height: 0.5, color: black}
  - {label: armchair, box: [12.5, 0.2, 13.3, 1.0], height: 0.9, color: darkolivegreen}
  - {label: bookshelf, box: [8.1, 3.2, 8.5, 4.6], height: 1.8, color: sienna}
  # kitchen
  - {label: kitchen counter, box: [14.0, 0.1, 17.9, 0.7], height: 0.9, color: lightgray}
  - {label: kitchen counter, box: [17.3, 0.7, 17.9, 3.8], height: 0.9, color: lightgray}
  - {label: refrigerator, box: [17.2, 4.0, 17.9, 4.8], height: 1.8, color: silver}
  - {label: dining table, box: [14.8, 2.2, 16.3, 3.4], height: 0.75, color: burlywood}
  # master bedroom
  - {label: bed, box: [0.2, 10.0, 2.4, 12.85], height: 0.6, color: lightsteelblue}
  - {label: nightstand, box: [2.5, 12.3, 3.0, 12.85], height: 0.55, color: peru}
  - {label: dresser, box: [3.2, 12.35, 4.8, 12.85], height: 0.9, color: saddlebrown}
  - {label: armchair, box: [0.3, 7.8, 1.1, 8.6], height: 0.9, color: darkolivegreen}
  # walk-in closet
  - {label: clothes rail, box: [5.7, 12.75, 8.35, 12.9], height: 1.9, color: whitesmoke}
  - {label: shoe shelf, box: [7.85, 10.7, 8.35, 11.9], height: 0.4, color: burlywood}
  - {label: drawer unit, box: [5.7, 10.65, 6.6, 11.05], height: 0.5, color: white}  # low (0.5 m): the cameras are 0.6 m up and cannot see what lies flat on a 0.9 m top
  # bathroom
  - {label: bathtub, box: [5.65, 9.7, 8.35, 10.4], height: 0.6, color: white}
  - {label: toilet, box: [5.65, 7.65, 6.25, 8.35], height: 0.75, color: white}
  - {label: vanity, box: [7.8, 7.65, 8.4, 8.8], height: 0.85, color: white}
  # bedroom 2
  - {label: bed, box: [11.0, 10.6, 12.85, 12.85], height: 0.55, color: lavender}
  - {label: desk, box: [8.65, 12.25, 10.2, 12.85], height: 0.75, color: tan}
  - {label: wardrobe, box: [8.65, 8.0, 9.25, 9.8], height: 2.0, color: white}
  # study
  - {label: desk, box: [15.3, 12.1, 17.85, 12.85], height: 0.75, color: saddlebrown}
  - {label: bookshelf, box: [17.35, 8.0, 17.85, 10.8], height: 2.0, color: sienna}
  - {label: office chair, box: [16.2, 11.3, 16.8, 11.9], height: 0.9, color: black}

objects:
  # entrance: rain gear by the front door
  - {label: umbrella, position: [5.3, 2.15], size: [0.08, 0.08, 0.9], color: black, attributes: [waterproof, folding, nylon canopy, curved handle]}
  - {label: rain boots, position: [5.3, 0.6], size: [0.3, 0.12, 0.4], color: yellow, attributes: [rubber, waterproof, tall, knee-high]}
  - {label: rain jacket, position: [7.55, 4.75], size: [0.3, 0.5, 0.8], z: 0.9, color: gold, attributes: [waterproof, hooded, nylon, raincoat]}
  - {label: scarf, position: [6.6, 0.3], size: [0.4, 0.2, 0.04], color: maroon, attributes: [wool, knitted, winter, long]}
  - {label: red thermos, position: [7.3, 0.3], size: [0.09, 0.09, 0.28], color: red, attributes: [insulated, stainless steel, drink, screw lid]}
  # garage: tools on the workbench
  - {label: hammer, position: [0.7, 0.5], size: [0.33, 0.12, 0.04], color: dimgray, attributes: [steel head, claw, wooden handle, tool]}
  - {label: screwdriver, position: [1.3, 0.5], size: [0.22, 0.03, 0.03], color: orange, attributes: [flathead, steel, plastic handle, tool]}
  - {label: wrench, position: [1.9, 0.5], size: [0.25, 0.05, 0.015], color: silver, attributes: [adjustable, steel, chrome, tool]}
  - {label: measuring tape, position: [2.6, 0.5], size: [0.08, 0.04, 0.08], color: yellow, attributes: [retractable, metal tape, 5 m, tool]}
  - {label: toolbox, position: [3.8, 0.5], size: [0.5, 0.22, 0.24], color: red, attributes: [metal, portable, handle, tools]}
  - {label: extension cord, position: [0.4, 2.5], size: [0.25, 0.25, 0.1], color: orange, attributes: [electrical, coiled, cable]}
  # living room
  - {label: tv remote, position: [10.2, 2.2], size: [0.18, 0.05, 0.02], color: black, attributes: [plastic, buttons, electronic]}
  - {label: book, position: [10.8, 2.2], size: [0.24, 0.17, 0.03], color: navy, attributes: [hardcover, paper, novel]}
  - {label: television, position: [10.0, 5.1], size: [1.2, 0.1, 0.7], color: black, attributes: [screen, electronic, flat]}
  - {label: potted plant, position: [8.35, 0.3], size: [0.35, 0.35, 0.8], color: forestgreen, attributes: [leafy, ceramic pot, indoor plant]}
  # kitchen
  - {label: mallet, position: [14.6, 0.4], size: [0.26, 0.07, 0.06], color: silver, attributes: [kitchen, meat tenderizer, aluminium, textured head]}
  - {label: coffee mug, position: [16.5, 0.4], size: [0.09, 0.09, 0.1], color: white, attributes: [ceramic, handle, drink]}
  - {label: kettle, position: [17.6, 1.5], size: [0.2, 0.2, 0.25], color: silver, attributes: [electric, stainless steel, spout]}
  - {label: fire extinguisher, position: [13.8, 5.0], size: [0.18, 0.18, 0.55], color: red, attributes: [metal, pressurized, safety, hose]}
  - {label: tall white trash bin, position: [16.9, 5.0], size: [0.4, 0.4, 0.8], color: white, attributes: [plastic, tall, pedal, lid]}
  - {label: fruit bowl, position: [15.5, 2.8], size: [0.3, 0.3, 0.12], color: orange, attributes: [ceramic, fruit, round]}
  # master bedroom
  - {label: leather jacket, position: [0.7, 8.2], size: [0.5, 0.35, 0.12], color: black, attributes: [leather, zip, biker, jacket]}
  - {label: slippers, position: [2.7, 10.4], size: [0.28, 0.2, 0.08], color: saddlebrown, attributes: [plush, soft, indoor, fleece-lined]}
  - {label: walking cane, position: [5.25, 9.0], size: [0.05, 0.05, 0.9], color: black, attributes: [wooden, curved handle, walking aid, rubber tip]}
  - {label: alarm clock, position: [2.75, 12.6], size: [0.12, 0.06, 0.1], color: white, attributes: [digital, electronic, bedside]}
  # walk-in closet: formal wear
  - {label: suit, position: [6.5, 12.55], size: [0.55, 0.3, 1.0], z: 0.8, color: black, attributes: [formal, wool, tailored, black tie]}
  - {label: dress shirt, position: [7.5, 12.55], size: [0.5, 0.3, 0.8], z: 1.0, color: white, attributes: [cotton, formal, collared, long sleeves]}
  - {label: dress shoes, position: [8.1, 11.0], size: [0.3, 0.12, 0.12], color: black, attributes: [leather, formal, polished, laces]}
  - {label: bow tie, position: [6.15, 10.85], size: [0.12, 0.06, 0.05], color: black, attributes: [silk, formal, black tie]}
  # bathroom
  - {label: bathrobe, position: [5.8, 9.0], size: [0.3, 0.45, 1.0], z: 0.5, color: white, attributes: [terry cloth, soft, belted, bath]}
  - {label: first aid kit, position: [8.1, 8.2], size: [0.25, 0.18, 0.1], color: red, attributes: [first aid, medical, white cross, plastic case]}
  # bedroom 2
  - {label: sneakers, position: [10.3, 9.2], size: [0.3, 0.12, 0.12], color: white, attributes: [canvas, laces, sporty, rubber sole]}
  - {label: backpack, position: [10.6, 12.5], size: [0.3, 0.2, 0.45], color: royalblue, attributes: [nylon, zip, school, straps]}
  - {label: teddy bear, position: [11.3, 11.2], size: [0.25, 0.2, 0.3], color: tan, attributes: [plush, toy, soft]}
  # study
  - {label: ruler, position: [15.6, 12.45], size: [0.04, 0.01, 0.3], color: silver, attributes: [metal, straight, 30 cm, engraved scale]}  # standing in a pen cup
  - {label: laptop, position: [16.6, 12.5], size: [0.34, 0.24, 0.02], color: silver, attributes: [computer, electronic, aluminium]}
  - {label: pliers, position: [16.05, 12.45], size: [0.2, 0.06, 0.02], color: red, attributes: [steel, gripping, red handles, tool]}
  - {label: short black trash bin, position: [14.8, 12.5], size: [0.3, 0.3, 0.4], color: black, attributes: [plastic, short, office, open top]}

# Pairs a far-away detector can confuse; each pair is split across rooms.
lookalikes:
  - [rain boots, sneakers]
  - [rain jacket, leather jacket]
  - [umbrella, walking cane]
  - [suit, bathrobe]
  - [measuring tape, ruler]
  - [dress shoes, slippers]
  - [bow tie, scarf]
  - [hammer, mallet]
  - [wrench, pliers]
  - [tall white trash bin, short black trash bin]
  - [fire extinguisher, red thermos]
  - [first aid kit, toolbox]
