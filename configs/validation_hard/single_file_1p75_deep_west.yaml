# Class: single_file (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -x in a closed pen: a 1.75 m gap through a 1.6 m-thick wall 3.7 m ahead (a short single-file
# slot, not a doorway), centred 0.6 m to the right of the start line, the goal 0.8 m to the left beyond it.
# Geometry: start (0, 0) facing 180 deg; every box (moving ones at t = 0) 2.50 m or more from the start, every
# waypoint 4.20 m or more from every static box; route through the waypoints 9.5 m; closed pen: a flood fill of a
# 0.45 m disc over the planner's region reaches the goal, and does not with the passage plugged.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 9.4 m, 15 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 31 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 1/5, collision-free 1/5, 64 s to goal. The route planner's shortest route for the
# footprint: 10.0 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/single_file_1p75_deep_west.yaml; eval --method planner --map
# full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/single_file_1p75_deep_west.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_single_file_1p75_deep_west
class: single_file
description: "start facing -x; a 1.75 m gap, 1.6 m deep, at x = -4.5 centred 0.6 m to the right (y = 0.6); goal (-9.5, -0.8)"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[-9.5, -0.8]]
obstacles:
  - {x: -4.5, y: 4.238, size_x: 1.6, size_y: 5.525, height: 1.0}
  - {x: -4.5, y: -3.637, size_x: 1.6, size_y: 6.725, height: 1.0}
  - {x: -0.1, y: -6.5, size_x: 7.2, size_y: 1.0, height: 1.0}
  - {x: -0.1, y: 6.5, size_x: 7.2, size_y: 1.0, height: 1.0}
  - {x: 3.0, y: 0.0, size_x: 1.0, size_y: 14.0, height: 1.0}
