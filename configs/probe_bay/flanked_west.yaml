# Class: goal_wall (configs/probe_bay: held-out bays, written before any bay-trained policy was evaluated).
# Tests: a 3.6 m bay 2.4 m deep to the west, two boxes flanking the approach 4-5 m out.
# Solvable: full-map planner baseline, kinematic execution, 1500 roadmap samples, 1 trial: success 1/1,
# collision-free 1/1, object path 9.14 m, robots 9.27 / 9.01 m.
# Check: build/tandem eval --method planner --map full --execution kinematic --samples 1500 --scenario
# configs/probe_bay/flanked_west.yaml --trials 1.
name: probe_bay_flanked_west
class: goal_wall
description: "a 3.6 m bay 2.4 m deep to the west, two boxes flanking the approach 4-5 m out"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[-9.600, 0.500]]
obstacles:
  - {x: -9.200, y: -1.800, size_x: 2.4, size_y: 1.0, height: 1.0, yaw_deg: 180.0}
  - {x: -9.200, y: 2.800, size_x: 2.4, size_y: 1.0, height: 1.0, yaw_deg: 180.0}
  - {x: -10.900, y: 0.500, size_x: 1.0, size_y: 5.6, height: 1.0, yaw_deg: 180.0}
  - {x: -4.000, y: 2.600, size_x: 1.2, size_y: 1.2, height: 1.0, yaw_deg: 0.0}
  - {x: -5.000, y: -2.200, size_x: 1.4, size_y: 1.0, height: 1.0, yaw_deg: 0.0}
