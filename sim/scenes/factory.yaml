# Factory — an outdoor industrial yard in the spirit of the DARPA TIAMAT "Factory" environment
# (IsaacSim): sheds, shipping containers, a pipe rack, a tank farm and a loading dock. Tasks from
# the paper's Fig. 7 (measure a pipe's perimeter -> measuring tape; three targets scattered
# across regions) fit here. No outer walls; sheds and the office trailer have walls and doors.
#
#   y=48 +----------------------------------------------------------------------+
#        |        workshop shed                      maintenance shed           |
#   y=30 |  gate  (door south + east)   pipe_rack_area              loading_dock|
#        | start                                                                |
#   y=18 |                 container_yard                  tank_farm            |
#        |    office_trailer                                                    |
#   y=0  +----------------------------------------------------------------------+
#       x=0                                                                   x=72
name: factory
kind: outdoor
description: Industrial yard with a workshop, a maintenance shed, an office trailer, containers, a pipe rack, tanks and a loading dock.
bounds: [0.0, 0.0, 72.0, 48.0]
start: [3.0, 24.0, 0.0]              # at the gate, facing east (+x)

walls:
  # office trailer 12 x 6 m, door on the north side x 14.0-15.2
  - {segment: [10.0, 4.0, 22.0, 4.0], thickness: 0.2, height: 3.0}
  - {segment: [22.0, 4.0, 22.0, 10.0], thickness: 0.2, height: 3.0}
  - {segment: [22.0, 10.0, 15.2, 10.0], thickness: 0.2, height: 3.0}
  - {segment: [14.0, 10.0, 10.0, 10.0], thickness: 0.2, height: 3.0}
  - {segment: [10.0, 10.0, 10.0, 4.0], thickness: 0.2, height: 3.0}
  # workshop shed 16 x 14 m: roll-up door south x 16-19, side door east y 36.0-37.5
  - {segment: [10.0, 30.0, 16.0, 30.0], thickness: 0.2, height: 5.0}
  - {segment: [19.0, 30.0, 26.0, 30.0], thickness: 0.2, height: 5.0}
  - {segment: [26.0, 30.0, 26.0, 36.0], thickness: 0.2, height: 5.0}
  - {segment: [26.0, 37.5, 26.0, 44.0], thickness: 0.2, height: 5.0}
  - {segment: [26.0, 44.0, 10.0, 44.0], thickness: 0.2, height: 5.0}
  - {segment: [10.0, 44.0, 10.0, 30.0], thickness: 0.2, height: 5.0}
  # maintenance shed 12 x 10 m, door south x 54-56
  - {segment: [50.0, 34.0, 54.0, 34.0], thickness: 0.2, height: 4.0}
  - {segment: [56.0, 34.0, 62.0, 34.0], thickness: 0.2, height: 4.0}
  - {segment: [62.0, 34.0, 62.0, 44.0], thickness: 0.2, height: 4.0}
  - {segment: [62.0, 44.0, 50.0, 44.0], thickness: 0.2, height: 4.0}
  - {segment: [50.0, 44.0, 50.0, 34.0], thickness: 0.2, height: 4.0}

rooms:
  - {name: gate, box: [0.0, 18.0, 8.0, 30.0]}
  - {name: office_trailer, box: [10.0, 4.0, 22.0, 10.0]}
  - {name: workshop, box: [10.0, 30.0, 26.0, 44.0]}
  - {name: maintenance_shed, box: [50.0, 34.0, 62.0, 44.0]}
  - {name: container_yard, box: [28.0, 3.0, 53.0, 17.0]}
  - {name: pipe_rack_area, box: [29.0, 20.0, 49.0, 29.0]}
  - {name: tank_farm, box: [54.0, 4.0, 70.0, 20.0]}
  - {name: loading_dock, box: [62.0, 22.0, 72.0, 34.0]}

furniture:
  # office trailer
  - {label: desk, box: [19.5, 8.9, 21.8, 9.8], height: 0.75, color: tan}
  - {label: lockers, box: [10.2, 4.2, 11.0, 6.5], height: 1.9, color: gray}
  - {label: table, box: [15.0, 5.5, 17.0, 6.5], height: 0.75, color: lightgray}
  - {label: cabinet, box: [18.0, 4.2, 19.2, 4.8], height: 1.0, color: white}
  # workshop. The benches are low assembly benches (0.5 m): the robot's cameras are 0.5-0.6 m
  # above the floor and could never see a flat tool lying on a 0.9 m bench top
  # (tests/sim/test_tasks.py checks that every suite target can be seen).
  - {label: workbench, box: [10.2, 42.8, 16.0, 43.8], height: 0.5, color: saddlebrown}
  - {label: workbench, box: [17.0, 42.8, 22.0, 43.8], height: 0.5, color: saddlebrown}
  - {label: tool cabinet, box: [24.8, 40.0, 25.8, 43.8], height: 1.2, color: firebrick}
  - {label: lathe, box: [12.0, 34.0, 14.5, 35.2], height: 1.4, color: darkslategray}
  - {label: drill press, box: [20.0, 33.0, 20.8, 33.8], height: 1.7, color: darkgreen}
  - {label: coat hooks, box: [10.15, 36.0, 10.3, 37.2], height: 1.7, color: dimgray}
  # maintenance shed
  - {label: storage shelf, box: [50.2, 43.2, 55.0, 43.8], height: 0.5, color: gray}
  - {label: workbench, box: [56.5, 42.8, 61.7, 43.8], height: 0.5, color: saddlebrown}
  - {label: welding machine, box: [60.0, 40.0, 61.7, 41.2], height: 1.0, color: royalblue}
  - {label: coat hooks, box: [50.15, 37.0, 50.3, 38.5], height: 1.7, color: dimgray}
  # container yard: 20 ft and 40 ft shipping containers
  - {label: shipping container, box: [30.0, 5.0, 36.1, 7.4], height: 2.6, color: steelblue}
  - {label: shipping container, box: [30.0, 9.0, 36.1, 11.4], height: 2.6, color: firebrick}
  - {label: shipping container, box: [30.0, 13.0, 36.1, 15.4], height: 2.6, color: darkgreen}
  - {label: shipping container, box: [39.0, 5.0, 51.2, 7.4], height: 2.6, color: darkorange}
  - {label: shipping container, box: [39.0, 9.0, 45.1, 11.4], height: 2.6, color: steelblue}
  - {label: shipping container, box: [39.0, 13.0, 45.1, 15.4], height: 2.6, color: gray}
  - {label: pallet, box: [47.0, 12.0, 48.2, 13.2], height: 0.15, color: burlywood}
  - {label: forklift, box: [24.0, 14.0, 26.5, 15.2], height: 2.1, color: gold}
  # pipe rack area
  - {label: pipe rack, box: [30.0, 24.5, 48.0, 25.5], height: 3.0, color: gray}
  - {label: pipe stack, box: [32.0, 21.0, 38.0, 22.0], height: 0.6, color: silver}
  # tank farm
  - {label: storage tank, box: [56.0, 6.0, 59.0, 9.0], height: 5.0, color: white}
  - {label: storage tank, box: [62.0, 6.0, 65.0, 9.0], height: 5.0, color: white}
  - {label: storage tank, box: [56.0, 13.0, 59.0, 16.0], height: 5.0, color: lightgray}
  - {label: storage tank, box: [62.0, 13.0, 65.0, 16.0], height: 5.0, color: lightgray}
  - {label: oil drum, box: [68.0, 17.0, 68.6, 17.6], height: 0.9, color: blue}
  # loading dock
  - {label: dock platform, box: [67.0, 22.0, 72.0, 34.0], height: 1.2, color: gray}
  - {label: semi trailer, box: [58.0, 25.0, 60.5, 33.0], height: 4.0, color: white}

objects:
  # office trailer
  - {label: hard hat, position: [15.5, 6.0], size: [0.3, 0.25, 0.15], color: yellow, attributes: [plastic, safety, helmet, brim]}
  - {label: red thermos, position: [16.5, 6.0], size: [0.09, 0.09, 0.28], color: red, attributes: [insulated, stainless steel, drink, screw lid]}
  - {label: clipboard, position: [16.0, 5.8], size: [0.23, 0.32, 0.02], color: saddlebrown, attributes: [paper, clip, checklist]}
  - {label: ruler, position: [20.0, 9.35], size: [0.3, 0.04, 0.01], color: silver, attributes: [metal, straight, 30 cm, engraved scale]}
  - {label: sunglasses, position: [20.6, 9.35], size: [0.14, 0.05, 0.04], color: black, attributes: [tinted lenses, folding, plastic frame]}
  - {label: laptop, position: [21.2, 9.35], size: [0.34, 0.24, 0.02], color: black, attributes: [computer, electronic, rugged]}
  - {label: first aid kit, position: [18.6, 4.5], size: [0.3, 0.2, 0.12], color: green, attributes: [first aid, medical, white cross, wall box]}
  - {label: tall white trash bin, position: [16.0, 10.6], size: [0.45, 0.45, 0.9], color: white, attributes: [plastic, tall, lid, wheeled]}
  # workshop
  - {label: hammer, position: [11.0, 43.3], size: [0.33, 0.12, 0.04], color: dimgray, attributes: [steel head, claw, wooden handle, tool]}
  - {label: wrench, position: [12.0, 43.3], size: [0.3, 0.06, 0.015], color: silver, attributes: [adjustable, steel, chrome, tool]}
  - {label: measuring tape, position: [13.0, 43.3], size: [0.08, 0.04, 0.08], color: yellow, attributes: [retractable, metal tape, 8 m, tool]}
  - {label: screwdriver, position: [14.0, 43.3], size: [0.22, 0.03, 0.03], color: orange, attributes: [flathead, steel, plastic handle, tool]}
  - {label: safety goggles, position: [18.0, 43.3], size: [0.16, 0.08, 0.06], color: lightgray, attributes: [clear plastic, eye protection, safety]}
  - {label: work gloves, position: [19.5, 43.3], size: [0.25, 0.12, 0.04], color: tan, attributes: [leather, protective, pair]}
  - {label: rain jacket, position: [10.5, 36.6], size: [0.3, 0.5, 0.8], z: 0.9, color: yellow, attributes: [waterproof, hooded, nylon, raincoat]}
  - {label: ladder, position: [28.5, 38.0], size: [2.5, 0.45, 0.1], color: silver, attributes: [aluminium, folding, rungs]}
  # maintenance shed
  - {label: mallet, position: [51.0, 43.5], size: [0.3, 0.1, 0.08], color: black, attributes: [rubber head, wooden handle, tool]}
  - {label: pliers, position: [57.5, 43.3], size: [0.2, 0.06, 0.02], color: red, attributes: [steel, gripping, red handles, tool]}
  - {label: safety vest, position: [50.5, 37.75], size: [0.3, 0.5, 0.7], z: 0.9, color: orange, attributes: [high-visibility, reflective stripes, polyester]}
  - {label: welding helmet, position: [60.85, 40.6], size: [0.3, 0.25, 0.3], color: black, attributes: [protective, dark visor, welding]}
  - {label: cable spool, position: [52.0, 36.0], size: [0.8, 0.8, 0.6], color: burlywood, attributes: [wooden drum, electrical cable, heavy]}
  # container yard
  - {label: toolbox, position: [37.5, 8.2], size: [0.5, 0.22, 0.24], color: red, attributes: [metal, portable, handle, tools]}
  - {label: fire extinguisher, position: [46.0, 10.0], size: [0.18, 0.18, 0.55], color: red, attributes: [metal, pressurized, safety, hose]}
  - {label: wheelbarrow, position: [8.5, 14.0], size: [1.5, 0.7, 0.7], color: green, attributes: [metal tray, one wheel, handles]}
  # pipe rack area
  - {label: pipe, position: [35.0, 21.5], size: [3.0, 0.3, 0.3], color: silver, attributes: [steel, cylindrical, hollow, 30 cm diameter]}
  - {label: pipe, position: [42.0, 27.0], size: [3.0, 0.3, 0.3], color: gray, attributes: [steel, cylindrical, hollow, 30 cm diameter]}
  - {label: valve, position: [44.0, 22.3], size: [0.3, 0.3, 0.3], color: red, attributes: [metal, hand wheel, flanged]}
  # tank farm
  - {label: yellow bucket, position: [60.5, 11.0], size: [0.3, 0.3, 0.35], color: yellow, attributes: [plastic, handle, round]}
  - {label: gas can, position: [67.0, 8.0], size: [0.35, 0.2, 0.3], color: red, attributes: [plastic, fuel, spout, handle]}
  - {label: hose reel, position: [66.5, 15.0], size: [0.6, 0.4, 0.6], color: green, attributes: [rubber hose, coiled, wheeled]}
  # loading dock
  - {label: short black trash bin, position: [64.0, 23.0], size: [0.3, 0.3, 0.4], color: black, attributes: [plastic, short, open top]}
  - {label: traffic cone, position: [63.5, 29.0], size: [0.35, 0.35, 0.7], color: orangered, attributes: [plastic, reflective band, safety]}
  - {label: traffic cone, position: [63.5, 31.5], size: [0.35, 0.35, 0.7], color: orangered, attributes: [plastic, reflective band, safety]}
  - {label: pallet jack, position: [65.0, 27.0], size: [1.5, 0.55, 1.2], color: firebrick, attributes: [hydraulic, steel forks, manual]}

# Pairs a far-away detector can confuse; each pair is split across regions.
lookalikes:
  - [hammer, mallet]
  - [wrench, pliers]
  - [measuring tape, ruler]
  - [fire extinguisher, red thermos]
  - [first aid kit, toolbox]
  - [tall white trash bin, short black trash bin]
  - [hard hat, yellow bucket]
  - [rain jacket, safety vest]
  - [safety goggles, sunglasses]
