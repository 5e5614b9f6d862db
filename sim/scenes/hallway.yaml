# Hallway — a 64 m institutional corridor with rooms off both sides, in the spirit of the paper's
# real-world "Hallway" environment (medium semantic complexity, big size). Long runs between
# rooms are where the curiosity terms (eqs 5-7) keep the robot from oscillating.
#
#   y=12 +---------+-----------+--------+----------+--------+---------+---------+
#        |office_201|classroom_202|office_203|workshop_204|office_205|kitchen_206|mail_room_207|
#   y=7.5+--door---+-door--door-+--door--+---door---+--door--+--door---+--door---+
#        | start ->                         corridor                               |
#   y=4.5+--open--+--door--+--door--+--door--+--door--+--door--+---open---+--door--+
#        | lobby  |office_101|lab_102|restroom_103|storage_104|office_105|lounge_106|janitor_107|
#   y=0  +--------+--------+--------+--------+--------+--------+----------+--------+
#       x=0      x=8     x=16     x=24     x=30     x=38     x=46       x=56     x=64
name: hallway
kind: indoor
description: A 64 m corridor with seven rooms on the north side and eight on the south side.
bounds: [0.0, 0.0, 64.0, 12.0]
start: [2.0, 6.0, 0.0]               # west end of the corridor, facing east (+x)

walls:
  # y = 4.5: corridor | south rooms. Lobby open 1-7, lounge open 49-53, doors 1.2 m wide
  - [0.0, 4.5, 1.0, 4.5]
  - [7.0, 4.5, 11.4, 4.5]
  - [12.6, 4.5, 19.4, 4.5]
  - [20.6, 4.5, 26.4, 4.5]
  - [27.6, 4.5, 33.4, 4.5]
  - [34.6, 4.5, 41.4, 4.5]
  - [42.6, 4.5, 49.0, 4.5]
  - [53.0, 4.5, 59.4, 4.5]
  - [60.6, 4.5, 64.0, 4.5]
  # south room dividers
  - [8.0, 0.0, 8.0, 4.5]
  - [16.0, 0.0, 16.0, 4.5]
  - [24.0, 0.0, 24.0, 4.5]
  - [30.0, 0.0, 30.0, 4.5]
  - [38.0, 0.0, 38.0, 4.5]
  - [46.0, 0.0, 46.0, 4.5]
  - [56.0, 0.0, 56.0, 4.5]
  # y = 7.5: corridor | north rooms. Classroom has two doors, the workshop a 2 m door
  - [0.0, 7.5, 4.4, 7.5]
  - [5.6, 7.5, 12.0, 7.5]
  - [13.2, 7.5, 19.0, 7.5]
  - [20.2, 7.5, 25.4, 7.5]
  - [26.6, 7.5, 34.0, 7.5]
  - [36.0, 7.5, 43.4, 7.5]
  - [44.6, 7.5, 51.4, 7.5]
  - [52.6, 7.5, 59.4, 7.5]
  - [60.6, 7.5, 64.0, 7.5]
  # north room dividers
  - [10.0, 7.5, 10.0, 12.0]
  - [22.0, 7.5, 22.0, 12.0]
  - [30.0, 7.5, 30.0, 12.0]
  - [40.0, 7.5, 40.0, 12.0]
  - [48.0, 7.5, 48.0, 12.0]
  - [56.0, 7.5, 56.0, 12.0]

rooms:
  - {name: corridor, box: [0.0, 4.5, 64.0, 7.5]}
  - {name: lobby, box: [0.0, 0.0, 8.0, 4.5]}
  - {name: office_101, box: [8.0, 0.0, 16.0, 4.5]}
  - {name: lab_102, box: [16.0, 0.0, 24.0, 4.5]}
  - {name: restroom_103, box: [24.0, 0.0, 30.0, 4.5]}
  - {name: storage_104, box: [30.0, 0.0, 38.0, 4.5]}
  - {name: office_105, box: [38.0, 0.0, 46.0, 4.5]}
  - {name: lounge_106, box: [46.0, 0.0, 56.0, 4.5]}
  - {name: janitor_107, box: [56.0, 0.0, 64.0, 4.5]}
  - {name: office_201, box: [0.0, 7.5, 10.0, 12.0]}
  - {name: classroom_202, box: [10.0, 7.5, 22.0, 12.0]}
  - {name: office_203, box: [22.0, 7.5, 30.0, 12.0]}
  - {name: workshop_204, box: [30.0, 7.5, 40.0, 12.0]}
  - {name: office_205, box: [40.0, 7.5, 48.0, 12.0]}
  - {name: kitchen_206, box: [48.0, 7.5, 56.0, 12.0]}
  - {name: mail_room_207, box: [56.0, 7.5, 64.0, 12.0]}

furniture:
  # corridor
  - {label: coat hooks, box: [0.1, 5.2, 0.25, 6.8], height: 1.7, color: saddlebrown}
  - {label: bench, box: [14.0, 7.0, 16.0, 7.4], height: 0.45, color: peru}
  - {label: water fountain, box: [28.0, 4.6, 28.5, 4.9], height: 1.0, color: silver}
  - {label: bench, box: [45.0, 4.6, 47.0, 5.0], height: 0.45, color: peru}
  # lobby
  - {label: reception counter, box: [2.0, 0.15, 6.0, 0.8], height: 1.1, color: white}
  - {label: bench, box: [0.15, 1.5, 0.6, 3.5], height: 0.45, color: peru}
  # office 101
  - {label: desk, box: [8.3, 0.2, 10.5, 1.0], height: 0.75, color: saddlebrown}
  - {label: guest chair, box: [14.8, 0.3, 15.6, 1.1], height: 0.9, color: dimgray}
  - {label: bookshelf, box: [15.4, 2.0, 15.85, 4.0], height: 2.0, color: sienna}
  # lab 102
  - {label: lab bench, box: [16.3, 0.2, 23.7, 1.0], height: 0.5, color: whitesmoke}  # low (0.5 m): the cameras are 0.6 m up and cannot see what lies flat on a 0.9 m top
  - {label: lab island, box: [17.5, 2.2, 22.5, 3.0], height: 0.9, color: whitesmoke}
  # restroom 103
  - {label: sink counter, box: [24.2, 0.2, 25.5, 1.4], height: 0.85, color: white}
  - {label: toilet, box: [28.8, 0.2, 29.85, 0.8], height: 0.75, color: white}
  # storage 104
  - {label: storage shelf, box: [30.2, 0.2, 37.8, 0.8], height: 1.2, color: gray}
  - {label: cardboard boxes, box: [36.5, 2.0, 37.8, 3.5], height: 1.0, color: burlywood}
  # office 105
  - {label: desk, box: [43.5, 0.2, 45.8, 1.0], height: 0.75, color: saddlebrown}
  - {label: armchair, box: [38.3, 0.3, 39.1, 1.1], height: 0.9, color: darkolivegreen}
  # lounge 106
  - {label: sofa, box: [47.0, 0.15, 50.0, 1.0], height: 0.85, color: slategray}
  - {label: sofa, box: [52.0, 0.15, 55.0, 1.0], height: 0.85, color: slategray}
  - {label: coffee table, box: [50.5, 1.8, 51.5, 2.6], height: 0.45, color: saddlebrown}
  - {label: vending machine, box: [55.0, 3.0, 55.85, 4.2], height: 1.9, color: firebrick}
  - {label: wall cabinet, box: [46.2, 3.5, 46.8, 4.2], height: 1.0, color: white}
  # janitor 107
  - {label: utility sink, box: [56.2, 0.2, 57.2, 1.0], height: 0.9, color: lightgray}
  - {label: supply shelf, box: [62.0, 0.2, 63.8, 0.8], height: 1.2, color: gray}
  # office 201
  - {label: desk, box: [0.3, 11.0, 3.0, 11.8], height: 0.75, color: saddlebrown}
  - {label: filing cabinet, box: [8.8, 11.2, 9.8, 11.85], height: 1.3, color: gray}
  # classroom 202
  - {label: student desk, box: [11.5, 9.0, 13.0, 9.6], height: 0.75, color: tan}
  - {label: student desk, box: [14.5, 9.0, 16.0, 9.6], height: 0.75, color: tan}
  - {label: student desk, box: [17.5, 9.0, 19.0, 9.6], height: 0.75, color: tan}
  - {label: student desk, box: [11.5, 10.6, 13.0, 11.2], height: 0.75, color: tan}
  - {label: student desk, box: [14.5, 10.6, 16.0, 11.2], height: 0.75, color: tan}
  - {label: student desk, box: [17.5, 10.6, 19.0, 11.2], height: 0.75, color: tan}
  - {label: teacher desk, box: [20.5, 10.3, 21.7, 11.5], height: 0.75, color: saddlebrown}
  - {label: whiteboard, box: [21.8, 8.5, 21.9, 11.5], height: 2.0, color: white}
  # office 203
  - {label: desk, box: [26.5, 11.0, 29.7, 11.8], height: 0.75, color: saddlebrown}
  - {label: bookcase, box: [22.2, 9.0, 22.65, 11.5], height: 2.0, color: sienna}
  # workshop 204
  - {label: workbench, box: [30.3, 11.0, 35.0, 11.8], height: 0.9, color: saddlebrown}
  - {label: workbench, box: [36.0, 11.0, 39.7, 11.8], height: 0.9, color: saddlebrown}
  - {label: drill press, box: [30.2, 8.0, 31.0, 8.8], height: 1.6, color: darkgreen}
  - {label: tool cabinet, box: [39.2, 8.0, 39.85, 10.0], height: 1.2, color: firebrick}
  # office 205
  - {label: desk, box: [44.5, 11.0, 47.7, 11.8], height: 0.75, color: saddlebrown}
  - {label: sofa, box: [40.2, 8.0, 41.0, 10.5], height: 0.85, color: rosybrown}
  # kitchen 206
  - {label: kitchen counter, box: [48.2, 11.2, 55.8, 11.85], height: 0.9, color: lightgray}
  - {label: refrigerator, box: [48.2, 8.0, 48.9, 8.8], height: 1.8, color: silver}
  - {label: dining table, box: [52.5, 9.0, 54.5, 10.0], height: 0.75, color: burlywood}
  # mail room 207
  - {label: sorting table, box: [57.0, 9.5, 59.0, 10.5], height: 0.9, color: tan}
  - {label: mailbox shelves, box: [62.5, 8.0, 63.85, 11.8], height: 1.5, color: tan}

objects:
  # corridor and lobby: rain gear at the west entrance
  - {label: rain jacket, position: [0.45, 6.0], size: [0.3, 0.5, 0.8], z: 0.9, color: yellow, attributes: [waterproof, hooded, nylon, raincoat]}
  - {label: umbrella, position: [7.7, 0.4], size: [0.08, 0.08, 0.9], color: black, attributes: [waterproof, folding, nylon canopy, curved handle]}
  - {label: rain boots, position: [0.375, 2.0], size: [0.12, 0.3, 0.4], color: yellow, attributes: [rubber, waterproof, tall, knee-high]}
  - {label: brochure, position: [4.0, 0.5], size: [0.21, 0.1, 0.01], color: lightblue, attributes: [paper, glossy, folded]}
  - {label: fire extinguisher, position: [32.0, 7.3], size: [0.18, 0.18, 0.55], color: red, attributes: [metal, pressurized, safety, hose]}
  - {label: potted plant, position: [22.5, 7.2], size: [0.4, 0.4, 1.0], color: forestgreen, attributes: [leafy, ceramic pot, indoor plant]}
  # office 101
  - {label: leather jacket, position: [15.2, 0.7], size: [0.5, 0.35, 0.12], color: black, attributes: [leather, zip, biker, jacket]}
  - {label: laptop, position: [9.4, 0.6], size: [0.34, 0.24, 0.02], color: silver, attributes: [computer, electronic, aluminium]}
  # lab 102
  - {label: microscope, position: [17.0, 0.6], size: [0.2, 0.3, 0.4], color: white, attributes: [optical, lenses, laboratory]}
  - {label: soldering iron, position: [19.0, 0.6], size: [0.2, 0.05, 0.05], color: blue, attributes: [electric, hot tip, electronics]}
  - {label: safety goggles, position: [21.0, 0.6], size: [0.16, 0.08, 0.06], color: lightgray, attributes: [clear plastic, eye protection, safety]}
  - {label: oscilloscope, position: [23.0, 0.6], size: [0.35, 0.3, 0.2], color: gray, attributes: [electronic, screen, knobs, laboratory]}
  - {label: beaker, position: [20.0, 2.6], size: [0.08, 0.08, 0.12], color: lightcyan, attributes: [glass, laboratory, graduated]}
  # restroom 103
  - {label: paper towel roll, position: [24.85, 0.8], size: [0.12, 0.12, 0.25], color: white, attributes: [paper, roll, absorbent]}
  # storage 104
  - {label: mallet, position: [31.0, 0.5], size: [0.3, 0.1, 0.08], color: black, attributes: [rubber head, wooden handle, tool]}
  - {label: paint can, position: [32.5, 0.5], size: [0.18, 0.18, 0.2], color: white, attributes: [metal, lid, paint]}
  # office 105
  - {label: walking cane, position: [39.3, 0.3], size: [0.05, 0.05, 0.9], color: black, attributes: [wooden, curved handle, walking aid, rubber tip]}
  - {label: monitor, position: [44.6, 0.5], size: [0.55, 0.18, 0.4], color: black, attributes: [screen, electronic, flat]}
  # lounge 106
  - {label: sneakers, position: [48.5, 3.9], size: [0.3, 0.12, 0.12], color: white, attributes: [canvas, laces, sporty, rubber sole]}
  - {label: first aid kit, position: [46.5, 3.85], size: [0.2, 0.3, 0.12], color: red, attributes: [first aid, medical, white cross, plastic case]}
  - {label: magazine, position: [51.0, 2.2], size: [0.28, 0.21, 0.01], color: orange, attributes: [paper, glossy, reading]}
  # janitor 107
  - {label: pliers, position: [62.5, 0.5], size: [0.2, 0.06, 0.02], color: red, attributes: [steel, gripping, red handles, tool]}
  - {label: mop, position: [57.8, 0.3], size: [0.3, 0.1, 1.3], color: lightgray, attributes: [cotton head, long handle, cleaning]}
  - {label: spray bottle, position: [56.7, 0.6], size: [0.08, 0.08, 0.25], color: cyan, attributes: [plastic, trigger, cleaning]}
  - {label: broom, position: [58.5, 0.3], size: [0.3, 0.08, 1.3], color: goldenrod, attributes: [bristles, long handle, cleaning]}
  # office 201
  - {label: laptop bag, position: [3.4, 11.6], size: [0.4, 0.12, 0.3], color: black, attributes: [nylon, shoulder strap, padded, zip]}
  - {label: desk phone, position: [1.2, 11.4], size: [0.2, 0.18, 0.08], color: black, attributes: [telephone, buttons, corded]}
  # classroom 202
  - {label: ruler, position: [12.2, 9.3], size: [0.3, 0.04, 0.01], color: silver, attributes: [metal, straight, 30 cm, engraved scale]}
  - {label: backpack, position: [10.4, 11.6], size: [0.3, 0.2, 0.45], color: navy, attributes: [nylon, zip, school, straps]}
  - {label: projector, position: [21.1, 10.9], size: [0.3, 0.25, 0.1], color: white, attributes: [electronic, lens, presentation]}
  - {label: whiteboard eraser, position: [20.8, 10.5], size: [0.13, 0.05, 0.04], color: black, attributes: [felt, dry-erase, rectangular]}
  - {label: textbook, position: [15.2, 10.9], size: [0.28, 0.21, 0.04], color: darkred, attributes: [paper, hardcover, school]}
  # office 203
  - {label: short black trash bin, position: [26.0, 11.6], size: [0.3, 0.3, 0.4], color: black, attributes: [plastic, short, office, open top]}
  - {label: monitor, position: [28.0, 11.5], size: [0.55, 0.18, 0.4], color: black, attributes: [screen, electronic, flat]}
  # workshop 204: tools on the benches
  - {label: hammer, position: [31.0, 11.4], size: [0.33, 0.12, 0.04], color: dimgray, attributes: [steel head, claw, wooden handle, tool]}
  - {label: wrench, position: [32.0, 11.4], size: [0.25, 0.05, 0.015], color: silver, attributes: [adjustable, steel, chrome, tool]}
  - {label: measuring tape, position: [33.0, 11.4], size: [0.08, 0.04, 0.08], color: yellow, attributes: [retractable, metal tape, 5 m, tool]}
  - {label: screwdriver, position: [34.0, 11.4], size: [0.22, 0.03, 0.03], color: orange, attributes: [flathead, steel, plastic handle, tool]}
  - {label: toolbox, position: [35.5, 11.6], size: [0.5, 0.22, 0.24], color: red, attributes: [metal, portable, handle, tools]}
  - {label: hard hat, position: [37.0, 11.4], size: [0.3, 0.25, 0.15], color: yellow, attributes: [plastic, safety, helmet]}
  - {label: work gloves, position: [38.0, 11.4], size: [0.25, 0.12, 0.04], color: tan, attributes: [leather, protective, pair]}
  # office 205
  - {label: potted plant, position: [47.6, 8.0], size: [0.4, 0.4, 1.0], color: forestgreen, attributes: [leafy, ceramic pot, indoor plant]}
  - {label: tablet, position: [45.5, 11.4], size: [0.25, 0.17, 0.01], color: black, attributes: [touchscreen, electronic, thin]}
  # kitchen 206
  - {label: red thermos, position: [53.0, 9.5], size: [0.09, 0.09, 0.28], color: red, attributes: [insulated, stainless steel, drink, screw lid]}
  - {label: tall white trash bin, position: [55.5, 8.0], size: [0.4, 0.4, 0.8], color: white, attributes: [plastic, tall, pedal, lid]}
  - {label: microwave, position: [50.0, 11.5], size: [0.5, 0.35, 0.3], color: silver, attributes: [electric, kitchen, door]}
  - {label: coffee mug, position: [51.5, 11.5], size: [0.09, 0.09, 0.1], color: white, attributes: [ceramic, handle, drink]}
  # mail room 207
  - {label: package, position: [57.5, 10.0], size: [0.4, 0.3, 0.25], color: burlywood, attributes: [cardboard, taped, parcel]}
  - {label: envelope, position: [58.5, 10.0], size: [0.23, 0.11, 0.005], color: white, attributes: [paper, letter, sealed]}

# Pairs a far-away detector can confuse; each pair is split across rooms.
lookalikes:
  - [umbrella, walking cane]
  - [rain jacket, leather jacket]
  - [rain boots, sneakers]
  - [fire extinguisher, red thermos]
  - [tall white trash bin, short black trash bin]
  - [first aid kit, toolbox]
  - [hammer, mallet]
  - [wrench, pliers]
  - [measuring tape, ruler]
  - [backpack, laptop bag]
