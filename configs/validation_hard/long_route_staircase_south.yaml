# Class: long_route (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: 29 m from a start facing -y down a staircase of five waypoints (6 m legs alternating -y and -x, then 5 m):
# a 2.6 m-long corridor 2.8 m wide on the second leg, a 2.5 m gate turned 40 deg from square with 3 m wings on the
# third, a 1.2 m box on the fourth leg's line, a 2.4 m gate on the last.
# Geometry: start (0, 0) facing -90 deg; every box (moving ones at t = 0) 3.79 m or more from the start, every
# waypoint 1.80 m or more from every static box; route through the waypoints 29.0 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 28.5 m, 41 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 75 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 49 s to goal. The route planner's shortest route for the
# footprint: 30.8 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/long_route_staircase_south.yaml; eval --method planner --map
# full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/long_route_staircase_south.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_long_route_staircase_south
class: long_route
description: "29 m staircase from a start facing -y through 5 waypoints: a 2.8 m corridor, a turned gate, a box, a 2.4 m gate"
duration_s: 190
start: {x: 0.0, y: 0.0, yaw_deg: -90.0}
waypoints: [[0.0, -6.0], [-6.0, -6.0], [-6.0, -12.0], [-12.0, -12.0], [-12.0, -17.0]]
obstacles:
  - {x: -2.5, y: -4.1, size_x: 2.6, size_y: 1.0, height: 1.0}
  - {x: -2.5, y: -7.9, size_x: 2.6, size_y: 1.0, height: 1.0}
  - {x: -4.468, y: -10.286, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: -40.0}
  - {x: -2.744, y: -11.732, size_x: 3.0, size_y: 1.0, height: 1.0, yaw_deg: -40.0}
  - {x: -7.532, y: -7.714, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: -40.0}
  - {x: -9.256, y: -6.268, size_x: 3.0, size_y: 1.0, height: 1.0, yaw_deg: -40.0}
  - {x: -9.0, y: -12.25, size_x: 1.2, size_y: 1.2, height: 1.0}
  - {x: -10.2, y: -14.5, size_x: 1.2, size_y: 1.5, height: 1.0}
  - {x: -13.8, y: -14.5, size_x: 1.2, size_y: 1.5, height: 1.0}
