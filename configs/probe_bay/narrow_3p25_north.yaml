# Class: goal_wall (configs/probe_bay: held-out bays, written before any bay-trained policy was evaluated).
# Tests: a 3.25 m bay (the pair abreast keeps 0.37 m a side), 1.8 m deep, to the north while the pair starts facing east.
# Solvable: full-map planner baseline, kinematic execution, 1500 roadmap samples, 1 trial: success 1/1,
# collision-free 1/1, object path 7.80 m, robots 8.94 / 6.93 m.
# Check: build/tandem eval --method planner --map full --execution kinematic --samples 1500 --scenario
# configs/probe_bay/narrow_3p25_north.yaml --trials 1.
name: probe_bay_narrow_3p25_north
class: goal_wall
description: "a 3.25 m bay (the pair abreast keeps 0.37 m a side), 1.8 m deep, to the north while the pair starts facing east"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[1.500, 8.200]]
obstacles:
  - {x: -0.625, y: 7.900, size_x: 1.8, size_y: 1.0, height: 1.0, yaw_deg: 90.0}
  - {x: 3.625, y: 7.900, size_x: 1.8, size_y: 1.0, height: 1.0, yaw_deg: 90.0}
  - {x: 1.500, y: 9.300, size_x: 1.0, size_y: 5.2, height: 1.0, yaw_deg: 90.0}
