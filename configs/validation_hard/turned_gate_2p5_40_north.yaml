# Class: turned_gate (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing +y in a closed pen: a 2.5 m gate 5 m ahead whose line is turned 40 deg from square (jambs and
# 4 m wings on the line), the goal 1.5 m to the right beyond it: the opening seen along the approach is 1.92 m.
# Geometry: start (0, 0) facing 90 deg; every box (moving ones at t = 0) 2.50 m or more from the start, every
# waypoint 2.75 m or more from every static box; route through the waypoints 10.6 m; closed pen: a flood fill of a
# 0.45 m disc over the planner's region reaches the goal, and does not with the passage plugged.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 10.5 m, 17 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 29 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 4/5, 16 s to goal. The route planner's shortest route for the
# footprint: 10.9 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/turned_gate_2p5_40_north.yaml; eval --method planner --map
# full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/turned_gate_2p5_40_north.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_turned_gate_2p5_40_north
class: turned_gate
description: "start facing +y; a 2.5 m gate turned 40 deg at (0, 5), wings and a pen; goal (1.5, 10.5)"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[1.5, 10.5]]
obstacles:
  - {x: -1.532, y: 3.714, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: -140.0}
  - {x: -3.639, y: 1.947, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: -140.0}
  - {x: 1.532, y: 6.286, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: -140.0}
  - {x: 3.639, y: 8.053, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: -140.0}
  - {x: -5.171, y: -1.169, size_x: 1.0, size_y: 4.661, height: 1.0}
  - {x: 5.171, y: 3.169, size_x: 1.0, size_y: 13.339, height: 1.0}
  - {x: 0.0, y: -3.0, size_x: 11.342, size_y: 1.0, height: 1.0}
