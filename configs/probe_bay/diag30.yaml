# Class: goal_wall (configs/probe_bay: held-out bays, written before any bay-trained policy was evaluated).
# Tests: a 3.5 m bay, 2.2 m deep, its axis 30 deg off the start heading, the goal 0.7 m from its back.
# Solvable: full-map planner baseline, kinematic execution, 1500 roadmap samples, 1 trial: success 1/1,
# collision-free 1/1, object path 8.28 m, robots 8.41 / 8.63 m.
# Check: build/tandem eval --method planner --map full --execution kinematic --samples 1500 --scenario
# configs/probe_bay/diag30.yaml --trials 1.
name: probe_bay_diag30
class: goal_wall
description: "a 3.5 m bay, 2.2 m deep, its axis 30 deg off the start heading, the goal 0.7 m from its back"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[8.299, 2.750]]
obstacles:
  - {x: 6.828, y: 4.499, size_x: 2.2, size_y: 1.0, height: 1.0, yaw_deg: 30.0}
  - {x: 9.078, y: 0.601, size_x: 2.2, size_y: 1.0, height: 1.0, yaw_deg: 30.0}
  - {x: 9.338, y: 3.350, size_x: 1.0, size_y: 5.5, height: 1.0, yaw_deg: 30.0}
