# Class: turned_gate (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -x in a closed pen: a 2.3 m gate 6.5 m ahead, 0.8 m to the left of the start line, turned 55
# deg from square (the gate line 35 deg from the approach), jambs and 4 m wings: the opening seen along the approach
# is 1.32 m, so the pair must swing round to cross the line square.
# Geometry: start (0, 0) facing 180 deg; every box (moving ones at t = 0) 2.50 m or more from the start, every
# waypoint 2.12 m or more from every static box; route through the waypoints 12.6 m; closed pen: a flood fill of a
# 0.45 m disc over the planner's region reaches the goal, and does not with the passage plugged.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 12.9 m, 21 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 45 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 21 s to goal. The route planner's shortest route for the
# footprint: 12.8 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/turned_gate_2p3_55_west.yaml; eval --method planner --map
# full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/turned_gate_2p3_55_west.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_turned_gate_2p3_55_west
class: turned_gate
description: "start facing -x; a 2.3 m gate turned 55 deg at (-6.5, -0.8), wings and a pen; goal (-12.5, -1.8)"
duration_s: 75
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[-12.5, -1.8]]
obstacles:
  - {x: -8.056, y: -1.89, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: -145.0}
  - {x: -10.309, y: -3.467, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: -145.0}
  - {x: -4.944, y: 0.29, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: -145.0}
  - {x: -2.691, y: 1.867, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: -145.0}
  - {x: -4.474, y: -4.614, size_x: 15.947, size_y: 1.0, height: 1.0}
  - {x: 0.974, y: 3.014, size_x: 5.053, size_y: 1.0, height: 1.0}
  - {x: 3.0, y: -0.8, size_x: 1.0, size_y: 8.629, height: 1.0}
