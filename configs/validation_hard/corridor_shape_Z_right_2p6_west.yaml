# Class: corridor_shape (configs/validation_hard: selects which training seed/checkpoint ships; never trained on,
# never reported as a test).
# Tests: a Z corridor 2.6 m wide turning right first, start facing -x: 7 m along -x, a right bend, 5.5 m along +y, a
# left bend, 5.5 m along -x; waypoints at both bends.
# Geometry: start (0, 0) facing 180 deg; every box (moving ones at t = 0) 2.56 m or more from the start, every
# waypoint 1.30 m or more from every static box; route through the waypoints 18.0 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 1/2, object path 17.3 m, 30 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 45 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 0/5, collision-free 0/5. The route planner's shortest route for the footprint: 17.9 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/corridor_shape_Z_right_2p6_west.yaml; eval --method planner
# --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/corridor_shape_Z_right_2p6_west.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_corridor_shape_Z_right_2p6_west
class: corridor_shape
description: "2.6 m Z corridor facing -x: right bend at (-7, 0), 5.5 m along +y, left bend at (-7, 5.5), goal (-12.5, 5.5)"
duration_s: 110
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[-7.0, 0.0], [-7.0, 5.5], [-12.5, 5.5]]
obstacles:
  - {x: -5.75, y: -1.8, size_x: 7.1, size_y: 1.0, height: 1.0}
  - {x: -8.8, y: 0.95, size_x: 1.0, size_y: 6.5, height: 1.0}
  - {x: -11.4, y: 3.7, size_x: 6.2, size_y: 1.0, height: 1.0}
  - {x: -3.95, y: 1.8, size_x: 3.5, size_y: 1.0, height: 1.0}
  - {x: -5.2, y: 4.55, size_x: 1.0, size_y: 6.5, height: 1.0}
  - {x: -9.6, y: 7.3, size_x: 9.8, size_y: 1.0, height: 1.0}
