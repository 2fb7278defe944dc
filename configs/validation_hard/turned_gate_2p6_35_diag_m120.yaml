# Class: turned_gate (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -120 deg (down-left) in a closed pen: a 2.6 m gate 5.5 m ahead, 0.6 m to the right of the
# start line, turned 35 deg from square, jambs and 4 m wings, the goal 0.5 m to the left beyond it: opening 2.13 m
# seen along the approach.
# Geometry: start (0, 0) facing -120 deg; every box (moving ones at t = 0) 2.50 m or more from the start, every
# waypoint 4.64 m or more from every static box; route through the waypoints 11.0 m; closed pen: a flood fill of a
# 0.45 m disc over the planner's region reaches the goal, and does not with the passage plugged.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 10.8 m, 16 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 28 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 17 s to goal. The route planner's shortest route for the
# footprint: 11.7 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/turned_gate_2p6_35_diag_m120.yaml; eval --method planner
# --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/turned_gate_2p6_35_diag_m120.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_turned_gate_2p6_35_diag_m120
class: turned_gate
description: "start facing -120 deg; a 2.6 m gate turned 35 deg, 5.5 m ahead and 0.6 m right, wings and a pen; goal 11 m along -120 deg"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: -120.0}
waypoints: [[-5.067, -9.776]]
obstacles:
  - {x: -1.227, y: -4.284, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: 5.0}
  - {x: 1.512, y: -4.045, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: 5.0}
  - {x: -5.312, y: -4.642, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: 5.0}
  - {x: -8.051, y: -4.881, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: 5.0}
  - {x: 4.654, y: -1.879, size_x: 5.6, size_y: 1.0, height: 1.0, yaw_deg: -120.0}
  - {x: -6.944, y: 0.314, size_x: 13.4, size_y: 1.0, height: 1.0, yaw_deg: -120.0}
  - {x: 0.98, y: 2.898, size_x: 1.0, size_y: 12.14, height: 1.0, yaw_deg: -120.0}
