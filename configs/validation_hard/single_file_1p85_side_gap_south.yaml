# Class: single_file (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -y in a closed pen, the gap's wall alongside (3.5 m to the left, parallel to the start
# heading): a 1.85 m gap 3 m along it, goal 5 m beyond; the bar already lies along the way through, so the pair may
# sidestep or turn, but cannot pass abreast.
# Geometry: start (0, 0) facing -90 deg; every box (moving ones at t = 0) 2.50 m or more from the start, every
# waypoint 4.59 m or more from every static box; route through the waypoints 9.0 m; closed pen: a flood fill of a
# 0.45 m disc over the planner's region reaches the goal, and does not with the passage plugged.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 9.4 m, 16 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 32 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 3/5, collision-free 3/5, 31 s to goal. The route planner's shortest route for the
# footprint: 10.0 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/single_file_1p85_side_gap_south.yaml; eval --method planner
# --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/single_file_1p85_side_gap_south.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_single_file_1p85_side_gap_south
class: single_file
description: "start facing -y; a 1.85 m gap in a wall at x = 3.5 running along y, the gap at y = -3; goal (8.5, -3)"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: -90.0}
waypoints: [[8.5, -3.0]]
obstacles:
  - {x: 3.5, y: 1.213, size_x: 1.0, size_y: 6.575, height: 1.0}
  - {x: 3.5, y: -6.713, size_x: 1.0, size_y: 5.575, height: 1.0}
  - {x: 0.25, y: 4.0, size_x: 7.5, size_y: 1.0, height: 1.0}
  - {x: 0.25, y: -9.0, size_x: 7.5, size_y: 1.0, height: 1.0}
  - {x: -3.0, y: -2.5, size_x: 1.0, size_y: 14.0, height: 1.0}
