# Class: corridor_shape (configs/validation_hard: selects which training seed/checkpoint ships; never trained on,
# never reported as a test).
# Tests: an S corridor 2.75 m wide on the 135 deg diagonal (walls turned 45 deg): 6.5 m, a left bend, only 3.5 m
# (centre to centre) to a right bend, 5.5 m on: two quarter turns of the bar in quick succession.
# Geometry: start (0, 0) facing 135 deg; every box (moving ones at t = 0) 2.59 m or more from the start, every
# waypoint 1.38 m or more from every static box; route through the waypoints 15.5 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 14.5 m, 22 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 38 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 0/5, collision-free 0/5. The route planner's shortest route for the footprint: 15.4 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/corridor_shape_S_short_2p75_diag135.yaml; eval --method
# planner --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/corridor_shape_S_short_2p75_diag135.yaml; --method scripted --trials 5; --method ppo
# --policy models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_corridor_shape_S_short_2p75_diag135
class: corridor_shape
description: "2.75 m S corridor facing 135 deg: left bend 6.5 m along, right bend 3.5 m later, goal 5.5 m on"
duration_s: 100
start: {x: 0.0, y: 0.0, yaw_deg: 135.0}
waypoints: [[-4.596, 4.596], [-7.071, 2.121], [-10.96, 6.01]]
obstacles:
  - {x: -3.916, y: 1.264, size_x: 2.925, size_y: 1.0, height: 1.0, yaw_deg: 135.0}
  - {x: -5.834, y: 0.707, size_x: 4.5, size_y: 1.0, height: 1.0, yaw_deg: -135.0}
  - {x: -10.209, y: 2.607, size_x: 9.875, size_y: 1.0, height: 1.0, yaw_deg: 135.0}
  - {x: -2.59, y: 5.241, size_x: 6.675, size_y: 1.0, height: 1.0, yaw_deg: 135.0}
  - {x: -5.834, y: 6.01, size_x: 4.5, size_y: 1.0, height: 1.0, yaw_deg: -135.0}
  - {x: -8.883, y: 6.585, size_x: 6.125, size_y: 1.0, height: 1.0, yaw_deg: 135.0}
