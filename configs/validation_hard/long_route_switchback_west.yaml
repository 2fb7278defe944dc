# Class: long_route (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: 27.8 m from a start facing -x through four waypoints that switch back (-x, then +y, back +x, +y again): a
# 1.2 m box on the first leg's line, a 2.5 m gate square to the second leg, a 1.5 m box beside the third leg's line,
# a 2.4 m gate on the last.
# Geometry: start (0, 0) facing 180 deg; every box (moving ones at t = 0) 3.20 m or more from the start, every
# waypoint 2.20 m or more from every static box; route through the waypoints 27.8 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 28.2 m, 42 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 82 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 43 s to goal. The route planner's shortest route for the
# footprint: 30.2 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/long_route_switchback_west.yaml; eval --method planner --map
# full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/long_route_switchback_west.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_long_route_switchback_west
class: long_route
description: "27.8 m from a start facing -x through 4 waypoints: a box, a 2.5 m gate, a box, a 2.4 m gate"
duration_s: 170
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[-7.0, 0.0], [-8.0, 7.0], [-2.0, 10.0], [-2.0, 17.0]]
obstacles:
  - {x: -3.8, y: -0.3, size_x: 1.2, size_y: 1.2, height: 1.0}
  - {x: -9.331, y: 3.238, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: 98.13}
  - {x: -5.669, y: 3.762, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: 98.13}
  - {x: -5.1, y: 8.2, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: -3.8, y: 13.5, size_x: 1.2, size_y: 1.5, height: 1.0}
  - {x: -0.2, y: 13.5, size_x: 1.2, size_y: 1.5, height: 1.0}
