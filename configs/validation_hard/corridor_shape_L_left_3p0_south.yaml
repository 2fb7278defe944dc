# Class: corridor_shape (configs/validation_hard: selects which training seed/checkpoint ships; never trained on,
# never reported as a test).
# Tests: an L corridor 3.0 m wide (the widest of the class), start facing -y: 8.5 m along -y, a 90 deg left bend,
# 7.5 m along +x.
# Geometry: start (0, 0) facing -90 deg; every box (moving ones at t = 0) 2.66 m or more from the start, every
# waypoint 1.50 m or more from every static box; route through the waypoints 16.0 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 15.1 m, 20 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 38 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 3/5, collision-free 3/5, 29 s to goal. The route planner's shortest route for the
# footprint: 16.0 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/corridor_shape_L_left_3p0_south.yaml; eval --method planner
# --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/corridor_shape_L_left_3p0_south.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_corridor_shape_L_left_3p0_south
class: corridor_shape
description: "3.0 m L corridor facing -y: to the bend (0, -8.5), left (+x) to the goal (7.5, -8.5)"
duration_s: 100
start: {x: 0.0, y: 0.0, yaw_deg: -90.0}
waypoints: [[0.0, -8.5], [7.5, -8.5]]
obstacles:
  - {x: 2.0, y: -4.6, size_x: 1.0, size_y: 4.8, height: 1.0}
  - {x: 5.5, y: -6.5, size_x: 8.0, size_y: 1.0, height: 1.0}
  - {x: -2.0, y: -6.6, size_x: 1.0, size_y: 8.8, height: 1.0}
  - {x: 3.5, y: -10.5, size_x: 12.0, size_y: 1.0, height: 1.0}
