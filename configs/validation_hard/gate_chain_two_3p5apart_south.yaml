# Class: gate_chain (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -y in a closed pen: two walls 3.5 m apart, a 2.5 m opening 0.6 m to the right, then a 2.4 m
# opening 1.0 m to the left (1.6 m of strafe in a 2.5 m-deep strip between the walls).
# Geometry: start (0, 0) facing -90 deg; every box (moving ones at t = 0) 2.50 m or more from the start, every
# waypoint 3.59 m or more from every static box; route through the waypoints 11.5 m; closed pen: a flood fill of a
# 0.45 m disc over the planner's region reaches the goal, and does not with the passage plugged.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 11.7 m, 19 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 30 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 18 s to goal. The route planner's shortest route for the
# footprint: 11.6 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/gate_chain_two_3p5apart_south.yaml; eval --method planner
# --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/gate_chain_two_3p5apart_south.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_gate_chain_two_3p5apart_south
class: gate_chain
description: "start facing -y; walls at y = -4 and -7.5, a 2.5 m opening 0.6 m right then a 2.4 m opening 1.0 m left; goal (0.6, -11.5)"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: -90.0}
waypoints: [[0.6, -11.5]]
obstacles:
  - {x: -4.175, y: -4.0, size_x: 4.65, size_y: 1.0, height: 1.0}
  - {x: 3.575, y: -4.0, size_x: 5.85, size_y: 1.0, height: 1.0}
  - {x: -3.35, y: -7.5, size_x: 6.3, size_y: 1.0, height: 1.0}
  - {x: 4.35, y: -7.5, size_x: 4.3, size_y: 1.0, height: 1.0}
  - {x: 7.0, y: -2.0, size_x: 1.0, size_y: 11.0, height: 1.0}
  - {x: -7.0, y: -2.0, size_x: 1.0, size_y: 11.0, height: 1.0}
  - {x: 0.0, y: 3.0, size_x: 15.0, size_y: 1.0, height: 1.0}
