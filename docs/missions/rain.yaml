# The rain demo (make demo) as an operator mission file: vlnav mission docs/missions/rain.yaml
name: apt1-rain
instruction: "Today's weather report indicates rain. Help Rob find an umbrella, an appropriate jacket, and shoes."
world:
  sim:
    scene: apartment_1          # a built-in scene, or a scene file path relative to this file
    robot: spot
    seed: 0
method: vlnav
reasoner: embedded              # offline; see openai.yaml for a model server
time_budget_s: 600              # mission deadline, simulated seconds
report: log                     # each report is a line on the vlnav.reports logger
viz: terminal                   # live tree view + recording.rrd in the run folder
targets: [umbrella, rain jacket, rain boots]   # ground truth, for scoring only
