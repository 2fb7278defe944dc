# Class: single_file (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing 135 deg (up-left diagonal) in a closed pen: the narrowest gap, 1.7 m, in the pen's left corner
# (between the end of the wall 5 m ahead and the side wall, which runs on 2.5 m past it), centred 3.15 m to the left
# of the start line: cross to the corner, turn into single file beside a wall, pass, turn back to the goal.
# Geometry: start (0, 0) facing 135 deg; every box (moving ones at t = 0) 2.50 m or more from the start, every
# waypoint 3.20 m or more from every static box; route through the waypoints 10.1 m; closed pen: a flood fill of a
# 0.45 m disc over the planner's region reaches the goal, and does not with the passage plugged.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 10.9 m, 18 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 4/5,
# collision-free 4/5, 54 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 0/5, collision-free 0/5. The route planner's shortest route for the footprint: 11.5 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/single_file_1p7_corner_diag135.yaml; eval --method planner
# --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/single_file_1p7_corner_diag135.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_single_file_1p7_corner_diag135
class: single_file
description: "start facing 135 deg; a 1.7 m gap in the pen's corner, 3.15 m to the left of the start line, 5 m ahead; goal 10 m along 135 deg, 1.5 m left"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 135.0}
waypoints: [[-8.132, 6.01]]
obstacles:
  - {x: -2.227, y: 4.844, size_x: 1.0, size_y: 8.3, height: 1.0, yaw_deg: 135.0}
  - {x: -4.773, y: -1.591, size_x: 11.5, size_y: 1.0, height: 1.0, yaw_deg: 135.0}
  - {x: 3.889, y: 4.596, size_x: 8.0, size_y: 1.0, height: 1.0, yaw_deg: 135.0}
  - {x: 2.652, y: -1.591, size_x: 1.0, size_y: 11.5, height: 1.0, yaw_deg: 135.0}
