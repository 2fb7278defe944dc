# Class: gate_chain (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing 45 deg (up-right diagonal) in a closed pen (walls turned 45 deg): two walls 4 m apart, a 2.6 m
# opening 1.2 m to the left, then a 2.5 m opening 1.2 m to the right: a 2.4 m crossover between them.
# Geometry: start (0, 0) facing 45 deg; every box (moving ones at t = 0) 2.50 m or more from the start, every
# waypoint 3.54 m or more from every static box; route through the waypoints 12.0 m; closed pen: a flood fill of a
# 0.45 m disc over the planner's region reaches the goal, and does not with the passage plugged.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 12.2 m, 19 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 37 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 18 s to goal. The route planner's shortest route for the
# footprint: 12.6 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/gate_chain_two_crossover_diag45.yaml; eval --method planner
# --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/gate_chain_two_crossover_diag45.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_gate_chain_two_crossover_diag45
class: gate_chain
description: "start facing 45 deg; walls 4 and 8 m along the diagonal, openings 2.6 m 1.2 m left and 2.5 m 1.2 m right; goal 12 m along 45 deg"
duration_s: 75
start: {x: 0.0, y: 0.0, yaw_deg: 45.0}
waypoints: [[8.839, 8.132]]
obstacles:
  - {x: 5.162, y: 0.495, size_x: 1.0, size_y: 6.4, height: 1.0, yaw_deg: 45.0}
  - {x: -0.354, y: 6.01, size_x: 1.0, size_y: 4.0, height: 1.0, yaw_deg: 45.0}
  - {x: 8.821, y: 2.493, size_x: 1.0, size_y: 4.05, height: 1.0, yaw_deg: 45.0}
  - {x: 3.341, y: 7.973, size_x: 1.0, size_y: 6.45, height: 1.0, yaw_deg: 45.0}
  - {x: -3.359, y: 6.541, size_x: 11.5, size_y: 1.0, height: 1.0, yaw_deg: 45.0}
  - {x: 6.541, y: -3.359, size_x: 11.5, size_y: 1.0, height: 1.0, yaw_deg: 45.0}
  - {x: -2.121, y: -2.121, size_x: 1.0, size_y: 15.0, height: 1.0, yaw_deg: 45.0}
