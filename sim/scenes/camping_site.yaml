# Camping site — an outdoor campground in the spirit of the DARPA TIAMAT "Camping Site"
# environment (IsaacSim, low semantic complexity, big size). No outer walls: the bounds are
# the edge of the map. Trees are 0.5 m trunk boxes; tents, tables and cars are furniture boxes.
# The "rooms" are the campground's areas (ground truth for checks only).
#
#   y=60 +------------------------------------------------------------+
#        |  lakeside (canoe, dock)                                    |
#   y=50 |                        campsite_b                          |
#        |  campsite_a           (two tents)         campsite_c       |
#   y=30 |  (tent, fire ring)                        (tent)           |
#        |              picnic_area (tables, grill)                   |
#   y=14 +---------------------+                                      |
#        |  parking_lot  start |                ranger_station (cabin)|
#   y=0  +------------------------------------------------------------+
#       x=0                  x=20                                   x=60
name: camping_site
kind: outdoor
description: Campground with a parking lot, ranger cabin, picnic area, three campsites and a lakeside.
bounds: [0.0, 0.0, 60.0, 60.0]
start: [5.0, 3.0, 0.7854]            # parking lot, facing north-east

walls:
  # ranger cabin 8 x 6 m, log walls 0.2 m thick, door on the west side y 4.6-5.8
  - {segment: [42.0, 2.0, 50.0, 2.0], thickness: 0.2, height: 3.0}
  - {segment: [50.0, 2.0, 50.0, 8.0], thickness: 0.2, height: 3.0}
  - {segment: [50.0, 8.0, 42.0, 8.0], thickness: 0.2, height: 3.0}
  - {segment: [42.0, 8.0, 42.0, 5.8], thickness: 0.2, height: 3.0}
  - {segment: [42.0, 4.6, 42.0, 2.0], thickness: 0.2, height: 3.0}

rooms:
  - {name: parking_lot, box: [0.0, 0.0, 20.0, 14.0]}
  - {name: ranger_station, box: [42.0, 2.0, 50.0, 8.0]}
  - {name: picnic_area, box: [20.0, 14.0, 38.0, 30.0]}
  - {name: campsite_a, box: [4.0, 30.0, 20.0, 46.0]}
  - {name: campsite_b, box: [24.0, 36.0, 40.0, 52.0]}
  - {name: campsite_c, box: [44.0, 30.0, 58.0, 44.0]}
  - {name: lakeside, box: [4.0, 50.0, 30.0, 60.0]}

furniture:
  # parking lot
  - {label: car, box: [2.5, 8.0, 7.0, 9.8], height: 1.5, color: silver}
  - {label: car, box: [9.0, 8.0, 13.5, 9.8], height: 1.5, color: darkred}
  - {label: pickup truck, box: [15.0, 7.8, 19.8, 9.8], height: 1.9, color: navy}
  # ranger cabin
  - {label: desk, box: [47.5, 6.9, 49.8, 7.85], height: 0.75, color: saddlebrown}
  - {label: shelf, box: [42.2, 6.5, 43.2, 7.85], height: 1.2, color: sienna}
  - {label: cabinet, box: [48.5, 2.15, 49.8, 2.8], height: 1.0, color: olivedrab}
  # picnic area
  - {label: picnic table, box: [23.0, 18.0, 24.8, 19.5], height: 0.75, color: saddlebrown}
  - {label: picnic table, box: [29.0, 18.0, 30.8, 19.5], height: 0.75, color: saddlebrown}
  - {label: picnic table, box: [26.0, 24.0, 27.8, 25.5], height: 0.75, color: saddlebrown}
  - {label: charcoal grill, box: [35.0, 22.0, 36.0, 22.8], height: 1.0, color: black}
  # campsite A
  - {label: tent, box: [8.0, 40.0, 10.5, 42.5], height: 1.5, color: orange}
  - {label: fire ring, box: [12.0, 35.0, 13.2, 36.2], height: 0.35, color: dimgray}
  - {label: picnic table, box: [15.0, 38.0, 16.8, 39.5], height: 0.75, color: saddlebrown}
  # campsite B
  - {label: tent, box: [30.0, 46.0, 32.5, 48.5], height: 1.5, color: forestgreen}
  - {label: tent, box: [35.0, 44.0, 37.0, 46.0], height: 1.2, color: royalblue}
  - {label: fire ring, box: [31.0, 40.0, 32.2, 41.2], height: 0.35, color: dimgray}
  - {label: picnic table, box: [26.0, 41.0, 27.8, 42.5], height: 0.75, color: saddlebrown}
  # campsite C
  - {label: tent, box: [50.0, 38.0, 52.5, 40.5], height: 1.5, color: yellow}
  - {label: picnic table, box: [46.0, 33.0, 47.8, 34.5], height: 0.75, color: saddlebrown}
  - {label: folding chair, box: [54.0, 33.0, 54.6, 33.6], height: 0.8, color: navy}
  # lakeside
  - {label: canoe, box: [8.0, 52.0, 12.5, 53.0], height: 0.5, color: darkred}
  - {label: dock, box: [14.0, 56.0, 18.0, 60.0], height: 0.5, color: burlywood}
  - {label: bench, box: [20.0, 52.0, 22.0, 52.5], height: 0.45, color: peru}
  # trees: trunks, 0.5 m square, 10 m tall
  - {label: tree, box: [21.75, 4.75, 22.25, 5.25], height: 10.0, color: sienna}
  - {label: tree, box: [25.75, 7.75, 26.25, 8.25], height: 10.0, color: sienna}
  - {label: tree, box: [29.75, 3.75, 30.25, 4.25], height: 10.0, color: sienna}
  - {label: tree, box: [33.75, 8.75, 34.25, 9.25], height: 10.0, color: sienna}
  - {label: tree, box: [35.75, 2.75, 36.25, 3.25], height: 10.0, color: sienna}
  - {label: tree, box: [23.75, 11.75, 24.25, 12.25], height: 10.0, color: sienna}
  - {label: tree, box: [2.75, 17.75, 3.25, 18.25], height: 10.0, color: sienna}
  - {label: tree, box: [7.75, 21.75, 8.25, 22.25], height: 10.0, color: sienna}
  - {label: tree, box: [12.75, 16.75, 13.25, 17.25], height: 10.0, color: sienna}
  - {label: tree, box: [15.75, 25.75, 16.25, 26.25], height: 10.0, color: sienna}
  - {label: tree, box: [1.75, 26.75, 2.25, 27.25], height: 10.0, color: sienna}
  - {label: tree, box: [9.75, 27.75, 10.25, 28.25], height: 10.0, color: sienna}
  - {label: tree, box: [18.75, 32.75, 19.25, 33.25], height: 10.0, color: sienna}
  - {label: tree, box: [5.75, 34.75, 6.25, 35.25], height: 10.0, color: sienna}
  - {label: tree, box: [2.75, 42.75, 3.25, 43.25], height: 10.0, color: sienna}
  - {label: tree, box: [17.75, 46.75, 18.25, 47.25], height: 10.0, color: sienna}
  - {label: tree, box: [21.75, 35.75, 22.25, 36.25], height: 10.0, color: sienna}
  - {label: tree, box: [21.75, 45.75, 22.25, 46.25], height: 10.0, color: sienna}
  - {label: tree, box: [37.75, 32.75, 38.25, 33.25], height: 10.0, color: sienna}
  - {label: tree, box: [40.75, 19.75, 41.25, 20.25], height: 10.0, color: sienna}
  - {label: tree, box: [43.75, 14.75, 44.25, 15.25], height: 10.0, color: sienna}
  - {label: tree, box: [49.75, 21.75, 50.25, 22.25], height: 10.0, color: sienna}
  - {label: tree, box: [55.75, 17.75, 56.25, 18.25], height: 10.0, color: sienna}
  - {label: tree, box: [56.75, 25.75, 57.25, 26.25], height: 10.0, color: sienna}
  - {label: tree, box: [47.75, 26.75, 48.25, 27.25], height: 10.0, color: sienna}
  - {label: tree, box: [41.75, 47.75, 42.25, 48.25], height: 10.0, color: sienna}
  - {label: tree, box: [45.75, 54.75, 46.25, 55.25], height: 10.0, color: sienna}
  - {label: tree, box: [51.75, 49.75, 52.25, 50.25], height: 10.0, color: sienna}
  - {label: tree, box: [56.75, 55.75, 57.25, 56.25], height: 10.0, color: sienna}
  - {label: tree, box: [34.75, 55.75, 35.25, 56.25], height: 10.0, color: sienna}
  - {label: tree, box: [25.75, 29.75, 26.25, 30.25], height: 10.0, color: sienna}

objects:
  # parking lot
  - {label: toolbox, position: [17.5, 7.3], size: [0.5, 0.22, 0.24], color: red, attributes: [metal, portable, handle, tools]}
  - {label: duffel bag, position: [8.2, 9.0], size: [0.7, 0.35, 0.35], color: navy, attributes: [nylon, zip, straps, luggage]}
  - {label: bicycle, position: [11.0, 11.5], size: [1.7, 0.6, 1.0], color: teal, attributes: [metal frame, two wheels, pedals]}
  # ranger cabin
  - {label: first aid kit, position: [49.2, 2.5], size: [0.3, 0.2, 0.12], color: red, attributes: [first aid, medical, white cross, plastic case]}
  - {label: fire extinguisher, position: [42.4, 4.2], size: [0.18, 0.18, 0.55], color: red, attributes: [metal, pressurized, safety, hose]}
  - {label: hammer, position: [48.0, 7.4], size: [0.33, 0.12, 0.04], color: dimgray, attributes: [steel head, claw, wooden handle, tool]}
  - {label: radio, position: [49.0, 7.4], size: [0.2, 0.08, 0.15], color: black, attributes: [two-way, antenna, electronic]}
  - {label: trail map, position: [42.7, 7.2], size: [0.02, 0.4, 0.3], color: beige, attributes: [paper, folded, trails]}  # propped up on the shelf
  # picnic area
  - {label: red thermos, position: [23.5, 18.75], size: [0.09, 0.09, 0.28], color: red, attributes: [insulated, stainless steel, drink, screw lid]}
  - {label: umbrella, position: [31.2, 18.5], size: [0.08, 0.08, 0.9], color: black, attributes: [waterproof, folding, nylon canopy, curved handle]}
  - {label: water bottle, position: [26.5, 24.5], size: [0.07, 0.07, 0.24], color: dodgerblue, attributes: [plastic, reusable, drink]}
  - {label: frisbee, position: [33.0, 26.0], size: [0.27, 0.27, 0.03], color: orange, attributes: [plastic, round, flying disc, toy]}
  - {label: tall white trash bin, position: [36.5, 16.5], size: [0.45, 0.45, 0.9], color: white, attributes: [plastic, tall, lid, bear-proof]}
  # campsite A
  - {label: lantern, position: [15.5, 38.75], size: [0.15, 0.15, 0.3], color: darkgreen, attributes: [camping, light, handle, battery]}
  - {label: camp stove, position: [15.6, 39.25], size: [0.35, 0.25, 0.12], color: silver, attributes: [gas, burner, cooking, portable]}
  - {label: sleeping bag, position: [16.3, 38.75], size: [0.45, 0.25, 0.25], color: royalblue, attributes: [rolled, insulated, nylon, camping]}
  - {label: rain jacket, position: [6.6, 35.0], size: [0.3, 0.5, 0.8], z: 1.0, color: yellow, attributes: [waterproof, hooded, nylon, raincoat]}
  - {label: rain boots, position: [9.25, 39.5], size: [0.3, 0.12, 0.4], color: darkgreen, attributes: [rubber, waterproof, tall, wellington]}
  - {label: firewood bundle, position: [11.3, 35.6], size: [0.4, 0.3, 0.2], color: sienna, attributes: [wood, logs, tied]}
  # campsite B
  - {label: mallet, position: [33.0, 47.0], size: [0.3, 0.1, 0.08], color: black, attributes: [rubber head, tent stakes, wooden handle, tool]}
  - {label: trekking pole, position: [28.0, 42.0], size: [0.05, 0.05, 1.2], color: black, attributes: [aluminium, adjustable, hiking, grip]}
  - {label: backpack, position: [31.25, 45.5], size: [0.35, 0.25, 0.6], color: darkorange, attributes: [hiking, nylon, straps, frame]}
  - {label: camping mat, position: [36.0, 43.4], size: [0.6, 0.2, 0.2], color: teal, attributes: [rolled, foam, insulated, camping]}
  - {label: cooler, position: [28.5, 40.0], size: [0.6, 0.4, 0.4], color: blue, attributes: [insulated, plastic, handles, lid]}
  - {label: cooking pot, position: [31.6, 40.6], size: [0.25, 0.25, 0.18], color: gray, attributes: [metal, camping, lid, handle]}
  # campsite C
  - {label: leather jacket, position: [54.3, 33.3], size: [0.45, 0.3, 0.12], color: black, attributes: [leather, zip, biker, jacket]}
  - {label: hiking boots, position: [51.0, 37.5], size: [0.3, 0.12, 0.18], color: saddlebrown, attributes: [leather, laces, ankle-high, rugged sole]}
  # at the table's west edge: 0.5 m in, no camera (0.5-0.6 m high) saw it over the 0.75 m top
  - {label: flashlight, position: [46.1, 33.75], size: [0.2, 0.05, 0.05], color: black, attributes: [battery, light, metal, handheld]}
  - {label: short black trash bin, position: [44.8, 36.0], size: [0.3, 0.3, 0.4], color: black, attributes: [plastic, short, open top]}
  # lakeside
  - {label: fishing rod, position: [13.0, 54.0], size: [2.0, 0.05, 0.05], color: olive, attributes: [fibreglass, reel, line, long]}
  - {label: paddle, position: [10.0, 51.5], size: [1.4, 0.2, 0.05], color: burlywood, attributes: [wooden, canoe, blade]}
  - {label: life jacket, position: [19.0, 55.0], size: [0.5, 0.3, 0.6], color: orange, attributes: [buoyant, foam, straps, safety]}

# Pairs a far-away detector can confuse; each pair is split across areas.
lookalikes:
  - [rain jacket, leather jacket]
  - [rain boots, hiking boots]
  - [umbrella, trekking pole]
  - [hammer, mallet]
  - [fire extinguisher, red thermos]
  - [first aid kit, toolbox]
  - [tall white trash bin, short black trash bin]
  - [lantern, flashlight]
  - [sleeping bag, camping mat]
  - [backpack, duffel bag]
