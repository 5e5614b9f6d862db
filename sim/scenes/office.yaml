# Office — a cluttered open-plan office floor in the spirit of the paper's real-world "Office"
# environment (high semantic complexity, mid size).
#
#   y=20 +--------+--------+---------------+--------+--------+
#        | mgr_1  | mgr_2  |  conference   |restroom| supply |
#   y=14 +--door--+--door--+-----door------+--door--+--door--+
#        |                      corridor                     |
#   y=12 +--door--+--open---------open------+--------+-door---+
#        | meeting|   open_office: cubicle row along the    | storage|
#        |  room  |   south wall, a back-to-back cubicle     |        |
#   y=6  +--door--+   cluster in the middle, printer and     +--------+
#        |reception   lounge to the north                    | kitchen|
#   y=0  +--------+------------------------------------------+--------+
#       x=0      x=6                                       x=19      x=25
#
# Cubicle partitions are low walls (1.3 m, 6 cm thick). The robot starts in the reception.
name: office
kind: indoor
description: Open-plan office with cubicles, meeting and conference rooms, manager offices, kitchenette, storage and supply rooms.
bounds: [0.0, 0.0, 25.0, 20.0]
start: [3.0, 1.5, 0.0]               # reception, facing the open office (+x)

walls:
  # x = 6: reception and meeting room | open office. Reception open y 1.0-3.5, meeting door y 9.0-10.2
  - [6.0, 0.0, 6.0, 1.0]
  - [6.0, 3.5, 6.0, 9.0]
  - [6.0, 10.2, 6.0, 12.0]
  # y = 6: reception | meeting room, door x 4.0-5.2
  - [0.0, 6.0, 4.0, 6.0]
  - [5.2, 6.0, 6.0, 6.0]
  # y = 12: south half | corridor. Meeting door x 2.0-3.2, open office 8-10 and 15-17, storage 22.0-23.2
  - [0.0, 12.0, 2.0, 12.0]
  - [3.2, 12.0, 8.0, 12.0]
  - [10.0, 12.0, 15.0, 12.0]
  - [17.0, 12.0, 22.0, 12.0]
  - [23.2, 12.0, 25.0, 12.0]
  # x = 19: open office | kitchenette (open y 2.0-4.0) and storage (door y 8.0-9.2)
  - [19.0, 0.0, 19.0, 2.0]
  - [19.0, 4.0, 19.0, 8.0]
  - [19.0, 9.2, 19.0, 12.0]
  - [19.0, 6.0, 25.0, 6.0]           # kitchenette | storage, no door
  # y = 14: corridor | north rooms. Doors: mgr_1 2.0-3.2, mgr_2 7.0-8.2, conference 12-14, restroom 19.0-20.2, supply 23.0-24.2
  - [0.0, 14.0, 2.0, 14.0]
  - [3.2, 14.0, 7.0, 14.0]
  - [8.2, 14.0, 12.0, 14.0]
  - [14.0, 14.0, 19.0, 14.0]
  - [20.2, 14.0, 23.0, 14.0]
  - [24.2, 14.0, 25.0, 14.0]
  - [5.0, 14.0, 5.0, 20.0]
  - [10.0, 14.0, 10.0, 20.0]
  - [18.0, 14.0, 18.0, 20.0]
  - [21.5, 14.0, 21.5, 20.0]
  # cubicle row A along the south wall: five 2 m cubicles open to the north
  - {segment: [7.5, 0.0, 7.5, 2.0], thickness: 0.06, height: 1.3}
  - {segment: [9.5, 0.0, 9.5, 2.0], thickness: 0.06, height: 1.3}
  - {segment: [11.5, 0.0, 11.5, 2.0], thickness: 0.06, height: 1.3}
  - {segment: [13.5, 0.0, 13.5, 2.0], thickness: 0.06, height: 1.3}
  - {segment: [15.5, 0.0, 15.5, 2.0], thickness: 0.06, height: 1.3}
  - {segment: [17.5, 0.0, 17.5, 2.0], thickness: 0.06, height: 1.3}
  # cubicle cluster B/C: a spine at y = 6.5, B cubicles open south (y 4.5), C cubicles open north (y 8.5)
  - {segment: [7.5, 6.5, 17.5, 6.5], thickness: 0.06, height: 1.3}
  - {segment: [7.5, 4.5, 7.5, 8.5], thickness: 0.06, height: 1.3}
  - {segment: [9.5, 4.5, 9.5, 8.5], thickness: 0.06, height: 1.3}
  - {segment: [11.5, 4.5, 11.5, 8.5], thickness: 0.06, height: 1.3}
  - {segment: [13.5, 4.5, 13.5, 8.5], thickness: 0.06, height: 1.3}
  - {segment: [15.5, 4.5, 15.5, 8.5], thickness: 0.06, height: 1.3}
  - {segment: [17.5, 4.5, 17.5, 8.5], thickness: 0.06, height: 1.3}

rooms:
  - {name: reception, box: [0.0, 0.0, 6.0, 6.0]}
  - {name: meeting_room, box: [0.0, 6.0, 6.0, 12.0]}
  - {name: open_office, box: [6.0, 0.0, 19.0, 12.0]}
  - {name: kitchenette, box: [19.0, 0.0, 25.0, 6.0]}
  - {name: storage_room, box: [19.0, 6.0, 25.0, 12.0]}
  - {name: corridor, box: [0.0, 12.0, 25.0, 14.0]}
  - {name: manager_office_1, box: [0.0, 14.0, 5.0, 20.0]}
  - {name: manager_office_2, box: [5.0, 14.0, 10.0, 20.0]}
  - {name: conference_room, box: [10.0, 14.0, 18.0, 20.0]}
  - {name: restroom, box: [18.0, 14.0, 21.5, 20.0]}
  - {name: supply_room, box: [21.5, 14.0, 25.0, 20.0]}

furniture:
  # reception
  - {label: reception desk, box: [1.0, 3.5, 4.0, 4.3], height: 1.1, color: white}
  - {label: waiting sofa, box: [0.15, 0.2, 0.95, 2.5], height: 0.8, color: teal}
  - {label: coat hooks, box: [5.75, 4.2, 5.9, 5.2], height: 1.7, color: saddlebrown}
  # meeting room
  - {label: meeting table, box: [1.5, 7.8, 4.5, 10.2], height: 0.75, color: burlywood}
  - {label: whiteboard, box: [0.1, 7.5, 0.2, 10.5], height: 2.0, color: white}
  # open office: desks in the cubicles (row A, cluster B facing south, cluster C facing north)
  - {label: desk, box: [7.7, 0.15, 9.3, 0.85], height: 0.75, color: lightgray}
  - {label: desk, box: [9.7, 0.15, 11.3, 0.85], height: 0.75, color: lightgray}
  - {label: desk, box: [11.7, 0.15, 13.3, 0.85], height: 0.75, color: lightgray}
  - {label: desk, box: [13.7, 0.15, 15.3, 0.85], height: 0.75, color: lightgray}
  - {label: desk, box: [15.7, 0.15, 17.3, 0.85], height: 0.75, color: lightgray}
  - {label: desk, box: [7.7, 5.75, 9.3, 6.45], height: 0.75, color: lightgray}
  - {label: desk, box: [9.7, 5.75, 11.3, 6.45], height: 0.75, color: lightgray}
  - {label: desk, box: [11.7, 5.75, 13.3, 6.45], height: 0.75, color: lightgray}
  - {label: desk, box: [13.7, 5.75, 15.3, 6.45], height: 0.75, color: lightgray}
  - {label: desk, box: [15.7, 5.75, 17.3, 6.45], height: 0.75, color: lightgray}
  - {label: desk, box: [7.7, 6.55, 9.3, 7.25], height: 0.75, color: lightgray}
  - {label: desk, box: [9.7, 6.55, 11.3, 7.25], height: 0.75, color: lightgray}
  - {label: desk, box: [11.7, 6.55, 13.3, 7.25], height: 0.75, color: lightgray}
  - {label: desk, box: [13.7, 6.55, 15.3, 7.25], height: 0.75, color: lightgray}
  - {label: desk, box: [15.7, 6.55, 17.3, 7.25], height: 0.75, color: lightgray}
  - {label: office chair, box: [8.8, 1.1, 9.3, 1.6], height: 0.9, color: black}
  - {label: office chair, box: [12.8, 1.1, 13.3, 1.6], height: 0.9, color: black}
  - {label: office chair, box: [10.8, 4.9, 11.3, 5.4], height: 0.9, color: black}
  - {label: office chair, box: [14.8, 7.6, 15.3, 8.1], height: 0.9, color: black}
  - {label: printer, box: [11.5, 11.2, 12.7, 11.85], height: 1.0, color: lightgray}
  - {label: lounge sofa, box: [13.2, 11.1, 14.7, 11.85], height: 0.8, color: darkorange}
  - {label: filing cabinet, box: [6.2, 8.8, 6.8, 9.6], height: 1.3, color: gray}
  # kitchenette
  - {label: kitchen counter, box: [21.0, 0.15, 24.85, 0.75], height: 0.9, color: lightgray}
  - {label: refrigerator, box: [24.15, 1.0, 24.85, 1.8], height: 1.8, color: silver}
  - {label: kitchen table, box: [21.5, 3.0, 23.0, 4.2], height: 0.75, color: burlywood}
  - {label: water cooler, box: [19.2, 5.3, 19.6, 5.8], height: 1.2, color: lightblue}
  # storage room
  - {label: workbench, box: [20.0, 6.15, 23.5, 6.85], height: 0.9, color: saddlebrown}
  - {label: storage shelf, box: [24.4, 6.2, 24.85, 11.0], height: 1.2, color: gray}
  - {label: server rack, box: [19.2, 10.0, 19.9, 11.8], height: 2.0, color: black}
  # manager office 1
  - {label: desk, box: [1.0, 18.2, 4.0, 19.0], height: 0.75, color: saddlebrown}
  - {label: bookshelf, box: [4.4, 15.0, 4.85, 18.0], height: 2.0, color: sienna}
  - {label: armchair, box: [0.2, 14.3, 0.9, 15.0], height: 0.9, color: darkred}
  # manager office 2
  - {label: desk, box: [6.0, 18.2, 9.0, 19.0], height: 0.75, color: saddlebrown}
  - {label: guest chair, box: [5.2, 15.0, 5.9, 15.7], height: 0.9, color: dimgray}
  - {label: filing cabinet, box: [9.3, 14.3, 9.85, 15.2], height: 1.3, color: gray}
  # conference room
  - {label: conference table, box: [11.5, 15.8, 16.5, 18.2], height: 0.75, color: saddlebrown}
  - {label: wall screen, box: [17.8, 15.5, 17.9, 18.5], height: 1.8, color: black}
  - {label: credenza, box: [10.2, 19.3, 12.5, 19.85], height: 0.8, color: sienna}
  # restroom
  - {label: sink counter, box: [20.5, 14.2, 21.35, 15.5], height: 0.85, color: white}
  - {label: toilet, box: [18.2, 19.2, 18.8, 19.85], height: 0.75, color: white}
  - {label: toilet, box: [19.5, 19.2, 20.1, 19.85], height: 0.75, color: white}
  # supply room
  - {label: supply shelf, box: [21.65, 15.0, 22.1, 19.85], height: 1.2, color: gray}
  - {label: supply shelf, box: [24.4, 15.0, 24.85, 19.0], height: 1.2, color: gray}
  - {label: copier, box: [22.8, 19.0, 24.2, 19.85], height: 1.2, color: lightgray}

objects:
  # reception: visitors' rain gear
  - {label: umbrella, position: [0.3, 5.6], size: [0.08, 0.08, 0.9], color: black, attributes: [waterproof, folding, nylon canopy, curved handle]}
  - {label: rain jacket, position: [5.5, 4.7], size: [0.3, 0.5, 0.8], z: 0.9, color: royalblue, attributes: [waterproof, hooded, nylon, raincoat]}
  - {label: guest book, position: [2.5, 4.0], size: [0.3, 0.22, 0.04], color: darkred, attributes: [paper, bound, sign-in]}
  - {label: potted plant, position: [5.6, 0.4], size: [0.35, 0.35, 0.8], color: forestgreen, attributes: [leafy, ceramic pot, indoor plant]}
  # meeting room
  - {label: projector remote, position: [2.0, 8.1], size: [0.15, 0.05, 0.02], color: black, attributes: [plastic, buttons, electronic]}
  - {label: whiteboard marker, position: [4.2, 9.9], size: [0.13, 0.02, 0.02], color: blue, attributes: [plastic, dry-erase, pen]}
  - {label: notepad, position: [1.8, 9.9], size: [0.21, 0.15, 0.01], color: yellow, attributes: [paper, lined, spiral]}
  # open office, cubicle row A
  - {label: ruler, position: [8.0, 0.6], size: [0.3, 0.04, 0.01], color: silver, attributes: [metal, straight, 30 cm, engraved scale]}
  - {label: monitor, position: [8.6, 0.35], size: [0.55, 0.18, 0.4], color: black, attributes: [screen, electronic, flat]}
  - {label: red thermos, position: [10.0, 0.5], size: [0.09, 0.09, 0.28], color: red, attributes: [insulated, stainless steel, drink, screw lid]}
  - {label: stapler, position: [10.8, 0.5], size: [0.16, 0.05, 0.06], color: black, attributes: [metal, office, staples]}
  - {label: headphones, position: [12.0, 0.5], size: [0.18, 0.08, 0.2], color: black, attributes: [over-ear, padded, electronic, music]}
  - {label: pen holder, position: [13.0, 0.5], size: [0.08, 0.08, 0.1], color: black, attributes: [mesh, metal, pens, cylinder]}
  - {label: laptop, position: [14.5, 0.5], size: [0.34, 0.24, 0.22], color: silver, attributes: [computer, electronic, aluminium]}  # open (screen up)
  - {label: short black trash bin, position: [13.9, 1.6], size: [0.3, 0.3, 0.4], color: black, attributes: [plastic, short, office, open top]}
  - {label: desk phone, position: [16.5, 0.5], size: [0.2, 0.18, 0.08], color: black, attributes: [telephone, buttons, corded]}
  - {label: backpack, position: [17.0, 1.5], size: [0.3, 0.2, 0.45], color: navy, attributes: [nylon, zip, straps, laptop sleeve]}
  # open office, cluster B (south-facing) and C (north-facing)
  - {label: water bottle, position: [8.2, 6.1], size: [0.07, 0.07, 0.24], color: dodgerblue, attributes: [plastic, reusable, drink]}
  - {label: notebook, position: [10.5, 6.1], size: [0.21, 0.15, 0.02], color: darkgreen, attributes: [paper, hardcover, lined]}
  - {label: monitor, position: [12.5, 6.2], size: [0.55, 0.18, 0.4], color: black, attributes: [screen, electronic, flat]}
  - {label: succulent, position: [14.5, 6.1], size: [0.12, 0.12, 0.2], color: olivedrab, attributes: [plant, small, pot]}
  - {label: desk lamp, position: [16.5, 6.1], size: [0.15, 0.15, 0.45], color: white, attributes: [metal, adjustable, electric]}
  - {label: keyboard, position: [8.5, 6.9], size: [0.44, 0.14, 0.03], color: black, attributes: [computer, keys, wireless]}
  - {label: laptop, position: [12.5, 6.9], size: [0.34, 0.24, 0.22], color: gray, attributes: [computer, electronic, aluminium]}  # open (screen up)
  - {label: monitor, position: [14.5, 6.8], size: [0.55, 0.18, 0.4], color: black, attributes: [screen, electronic, flat]}
  - {label: tape dispenser, position: [16.5, 6.9], size: [0.15, 0.06, 0.08], color: black, attributes: [plastic, office, sticky tape]}
  # open office, north: printer and lounge
  - {label: printer paper, position: [12.1, 11.5], size: [0.3, 0.21, 0.05], color: white, attributes: [paper, ream, a4]}
  - {label: potted plant, position: [6.4, 11.6], size: [0.4, 0.4, 1.0], color: green, attributes: [leafy, ceramic pot, indoor plant]}
  - {label: magazine, position: [14.0, 11.5], size: [0.28, 0.21, 0.01], color: orange, attributes: [paper, glossy, reading]}
  # kitchenette
  - {label: coffee mug, position: [21.5, 0.45], size: [0.09, 0.09, 0.1], color: white, attributes: [ceramic, handle, drink]}
  - {label: coffee maker, position: [22.3, 0.45], size: [0.25, 0.3, 0.4], color: black, attributes: [electric, espresso, machine]}
  - {label: first aid kit, position: [23.5, 0.45], size: [0.3, 0.2, 0.12], color: green, attributes: [first aid, medical, white cross, wall box]}
  - {label: microwave, position: [24.3, 0.45], size: [0.5, 0.35, 0.3], color: silver, attributes: [electric, kitchen, door]}
  - {label: tall white trash bin, position: [24.6, 5.6], size: [0.4, 0.4, 0.8], color: white, attributes: [plastic, tall, pedal, lid]}
  # storage room: maintenance tools
  - {label: measuring tape, position: [20.4, 6.5], size: [0.08, 0.04, 0.08], color: yellow, attributes: [retractable, metal tape, 5 m, tool]}
  - {label: wrench, position: [21.0, 6.5], size: [0.25, 0.05, 0.015], color: silver, attributes: [adjustable, steel, chrome, tool]}
  - {label: hammer, position: [21.7, 6.5], size: [0.33, 0.12, 0.04], color: dimgray, attributes: [steel head, claw, wooden handle, tool]}
  - {label: earmuffs, position: [22.8, 6.5], size: [0.2, 0.15, 0.12], color: orange, attributes: [hearing protection, padded, safety]}
  - {label: toolbox, position: [23.9, 6.5], size: [0.5, 0.22, 0.24], color: red, attributes: [metal, portable, handle, tools]}
  - {label: extension cord, position: [24.62, 9.0], size: [0.25, 0.25, 0.1], color: orange, attributes: [electrical, coiled, cable]}
  # corridor
  - {label: fire extinguisher, position: [11.0, 13.8], size: [0.18, 0.18, 0.55], color: red, attributes: [metal, pressurized, safety, hose]}
  # manager office 1
  # beside the desk's end: wedged at (4.2, 18.8) against the desk and walls it showed 18 px at best
  - {label: walking cane, position: [4.2, 18.3], size: [0.05, 0.05, 0.9], color: black, attributes: [wooden, curved handle, walking aid, rubber tip]}
  - {label: laptop, position: [2.5, 18.6], size: [0.34, 0.24, 0.22], color: black, attributes: [computer, electronic, thin]}  # open (screen up)
  - {label: desk phone, position: [3.6, 18.6], size: [0.2, 0.18, 0.08], color: black, attributes: [telephone, buttons, corded]}
  - {label: potted plant, position: [0.4, 19.5], size: [0.35, 0.35, 0.8], color: forestgreen, attributes: [leafy, ceramic pot, indoor plant]}
  # manager office 2
  - {label: leather jacket, position: [5.55, 15.35], size: [0.5, 0.35, 0.12], color: black, attributes: [leather, zip, biker, jacket]}
  - {label: monitor, position: [7.5, 18.8], size: [0.55, 0.18, 0.4], color: black, attributes: [screen, electronic, flat]}
  - {label: notebook, position: [6.5, 18.6], size: [0.21, 0.15, 0.02], color: navy, attributes: [paper, hardcover, lined]}
  # conference room
  - {label: laptop bag, position: [16.9, 19.4], size: [0.4, 0.12, 0.3], color: black, attributes: [nylon, shoulder strap, padded, zip]}
  - {label: projector, position: [14.0, 16.0], size: [0.3, 0.25, 0.1], color: white, attributes: [electronic, lens, presentation]}
  - {label: water bottle, position: [12.0, 18.0], size: [0.07, 0.07, 0.24], color: silver, attributes: [metal, reusable, drink]}
  # restroom
  - {label: soap dispenser, position: [20.9, 14.8], size: [0.1, 0.1, 0.2], color: white, attributes: [plastic, pump, liquid soap]}
  # supply room
  - {label: hole punch, position: [23.1, 19.4], size: [0.25, 0.12, 0.08], color: silver, attributes: [metal, office, two-hole]}
  - {label: pliers, position: [24.62, 17.0], size: [0.06, 0.2, 0.02], color: red, attributes: [steel, gripping, red handles, tool]}
  - {label: printer paper box, position: [21.88, 16.5], size: [0.4, 0.3, 0.25], color: white, attributes: [cardboard, paper, boxed]}

# Pairs a far-away detector can confuse; each pair is split across rooms.
lookalikes:
  - [umbrella, walking cane]
  - [rain jacket, leather jacket]
  - [measuring tape, ruler]
  - [wrench, pliers]
  - [fire extinguisher, red thermos]
  - [first aid kit, toolbox]
  - [tall white trash bin, short black trash bin]
  - [backpack, laptop bag]
  - [coffee mug, pen holder]
  - [stapler, hole punch]
  - [headphones, earmuffs]
