# Class: goal_wall (configs/probe_bay: held-out bays, written before any bay-trained policy was evaluated).
# Tests: a 3.4 m bay 7.5 m ahead and 3 m to the right, its mouth facing north: the pair turns to face it.
# Solvable: full-map planner baseline, kinematic execution, 1500 roadmap samples, 1 trial: success 1/1,
# collision-free 1/1, object path 10.16 m, robots 10.23 / 11.11 m.
# Check: build/tandem eval --method planner --map full --execution kinematic --samples 1500 --scenario
# configs/probe_bay/sideways_south.yaml --trials 1.
name: probe_bay_sideways_south
class: goal_wall
description: "a 3.4 m bay 7.5 m ahead and 3 m to the right, its mouth facing north: the pair turns to face it"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[7.500, -4.250]]
obstacles:
  - {x: 9.700, y: -4.000, size_x: 2.0, size_y: 1.0, height: 1.0, yaw_deg: -90.0}
  - {x: 5.300, y: -4.000, size_x: 2.0, size_y: 1.0, height: 1.0, yaw_deg: -90.0}
  - {x: 7.500, y: -5.500, size_x: 1.0, size_y: 5.4, height: 1.0, yaw_deg: -90.0}
