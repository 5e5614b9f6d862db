# Real-world suite: the paper's Table 2 (Hallway, Office) rebuilt in simulation. The paper's
# real-world tasks name uncommon, human-described instances ("tall white trash bin"); here each
# target is described by its colour, size, material or place so that a look-alike (another bin,
# another laptop, a red extinguisher next to a red thermos) must be ruled out. Several targets name
# one object id among same-labelled objects. Reported as SR and SPL.
# The robot drives at most 1 m/s; limits are simulated seconds.
name: real-world
description: Uncommon human-described targets in a long hallway and an open-plan office (SR and SPL).
time_limit_s: 600
success_radius_m: 1.5
episodes:
  # ---------------------------------------------------------------- hallway (start: west end)
  - id: hall-tall-white-bin
    scene: hallway
    instruction: "Somewhere off this corridor there is a tall white trash bin with a pedal. Find it."
    targets: [tall white trash bin]   # kitchen 206, ~50 m east; a short black bin is in office 203
  - id: hall-short-black-bin
    scene: hallway
    instruction: "Look for a short black waste bin with an open top; it should be in one of the offices."
    targets: [short black trash bin]
  - id: hall-red-thermos
    scene: hallway
    instruction: "Someone left a red insulated flask in one of the rooms on the north side. Please find it."
    targets: [red thermos]   # the red fire extinguisher in the corridor is the decoy
  - id: hall-eye-protection
    scene: hallway
    instruction: "Find the clear plastic eye protection that belongs in the lab."
    targets: [safety goggles]
  - id: hall-mop
    scene: hallway
    instruction: "There's a spill in the lounge. Find the mop with the long handle in the janitor's closet at the far end."
    targets: [mop]
    time_limit_s: 900
  - id: hall-parcel
    scene: hallway
    instruction: "A cardboard parcel arrived for me; it is waiting in the mail room at the far end of the corridor."
    targets: [package]
    time_limit_s: 900
  # ---------------------------------------------------------------- office (start: reception)
  - id: office-tall-white-bin
    scene: office
    instruction: "Find the tall white trash bin; I think it stands near where people make coffee."
    targets: [tall white trash bin]   # kitchenette; the short black bin sits in a cubicle
  - id: office-black-laptop
    scene: office
    instruction: "My thin black laptop is in one of the manager offices across the corridor. Please find it."
    targets: [laptop_3]   # three laptops in the scene; only this one is black and in a manager office
  - id: office-green-first-aid
    scene: office
    instruction: "Someone cut a finger. Look for the green first aid box mounted on the wall."
    targets: [first aid kit]   # kitchenette; the red toolbox in the storage room is the decoy
  - id: office-metal-bottle
    scene: office
    instruction: "Find the silver metal water bottle somebody left in the conference room."
    targets: [water_bottle_2]   # the blue plastic bottle in the open office is the decoy
  - id: office-earmuffs
    scene: office
    instruction: "I need the orange hearing protectors from the storage room before I run the drill."
    targets: [earmuffs]   # the black headphones in the cubicles are the decoy
  - id: office-walking-cane
    scene: office
    instruction: "Where is the wooden walking cane with the curved handle? It belongs to the manager in the corner office."
    targets: [walking cane]
