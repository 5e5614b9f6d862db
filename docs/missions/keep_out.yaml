# The rain mission with areas the robot must not enter and a time budget per target.
#   vlnav mission docs/missions/keep_out.yaml
name: apt1-rain-keep-out
instruction: "Today's weather report indicates rain. Help Rob find an umbrella, an appropriate jacket, and shoes."
world:
  sim: {scene: apartment_1, robot: spot, seed: 0}
time_budget_s: 600
target_budgets_s:               # seconds from the start; a target not reported by then is given up
  umbrella: 240
  rain jacket: 300
  rain boots: 300
keep_out:                       # map frame, metres; the planner never plans into these
  - name: garage                # the whole garage (its door is at x 1.5-2.7 on y = 5.5)
    box: [0.0, 0.0, 5.0, 5.5]
  - name: wet floor             # a triangle of freshly mopped living-room floor
    polygon: [[9.0, 2.8], [12.0, 2.8], [10.5, 4.6]]
report:
  kind: file                    # one JSON line per report (and per given-up target)
  path: runs/apt1-rain-keep-out-reports.jsonl   # relative to the working directory
viz: none
targets: [umbrella, rain jacket, rain boots]
