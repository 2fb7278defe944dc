# Class: goal_behind (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing 45 deg with a 3 m-wide block ahead; both waypoints behind and to the right (146 deg off the
# heading, 10.8 m), a 2.5 m gate square to the second leg.
# Geometry: start (0, 0) facing 45 deg; every box (moving ones at t = 0) 2.50 m or more from the start, every
# waypoint 2.32 m or more from every static box; route through the waypoints 10.8 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 10.4 m, 14 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 25 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 15 s to goal. The route planner's shortest route for the
# footprint: 10.9 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/goal_behind_diag_gate_ne.yaml; eval --method planner --map
# full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/goal_behind_diag_gate_ne.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_goal_behind_diag_gate_ne
class: goal_behind
description: "start facing 45 deg, a 3 m block 2.5 m ahead; goal behind-right on the diagonal via a 2.5 m gate"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: 45.0}
waypoints: [[-1.061, -5.303], [-2.121, -10.607]]
obstacles:
  - {x: 2.121, y: 2.121, size_x: 1.0, size_y: 3.0, height: 1.0, yaw_deg: 45.0}
  - {x: 0.223, y: -8.318, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: -101.31}
  - {x: -3.405, y: -7.592, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: -101.31}
