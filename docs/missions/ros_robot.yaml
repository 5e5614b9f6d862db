# A mission for the robot behind the ROS 2 node: vlnav mission docs/missions/ros_robot.yaml starts
# the node with these parameters (see docs/ros.md), sends the instruction and waits for the end.
# Method, reasoner, perception and topics are node parameters here; keep-out zones, per-target
# budgets and ground truth are simulator-only for now.
name: rain-on-the-robot
instruction: "Today's weather report indicates rain. Help Rob find an umbrella, an appropriate jacket, and shoes."
world:
  ros:
    use_sim_time: false
    params:                     # inline node parameters, or a parameter file path
      robot:
        odometry_topic: /state_estimation
        scan_source: cloud
        cloud_topic: /registered_scan
        command: way_point
time_budget_s: 900              # replaces the node's mission.time_limit_s
report: topic                   # /vlnav/report
