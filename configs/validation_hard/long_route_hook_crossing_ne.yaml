# Class: long_route (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: 27.2 m from a start facing 45 deg through four waypoints that hook round to the left and back: a 2.4 m gate
# on the first leg, a 1.2 m box on the second leg's line, a 1.5 m box that waits 4.5 m right of the third leg and
# crosses it at 0.35 m/s where a 0.45 m/s pair (3 s for the gate and turns) would be (t = 43.3 s), stopping 4.7 m
# off the route, and a 2.3 m gate on the last leg.
# Geometry: start (0, 0) facing 45 deg; every box (moving ones at t = 0) 3.94 m or more from the start, every
# waypoint 2.57 m or more from every static box; route through the waypoints 27.2 m; moving box 1: 0.35 m/s, stops
# 4.7 m off the route.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials (it ignores the moving
# box: geometry only): success 2/2, collision-free 2/2, object path 26.6 m, 41 s at the 0.8 m/s bound. Scripted
# controller, 5 trials: success 5/5, collision-free 5/5, 78 s to goal. Reference policy models/ppo_generality.pt
# under the global route (--route global), 5 trials: success 5/5, collision-free 4/5, 42 s to goal. The route
# planner's shortest route for the footprint: 28.0 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/long_route_hook_crossing_ne.yaml; eval --method planner
# --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/long_route_hook_crossing_ne.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_long_route_hook_crossing_ne
class: long_route
description: "27.2 m hook from a start facing 45 deg through 4 waypoints: a 2.4 m gate, a box, a slow crossing box, a 2.3 m gate"
duration_s: 170
start: {x: 0.0, y: 0.0, yaw_deg: 45.0}
waypoints: [[5.657, 5.657], [7.778, 12.021], [3.536, 16.263], [-2.475, 13.789]]
obstacles:
  - {x: 1.909, y: 4.455, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: 45.0}
  - {x: 4.455, y: 1.909, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: 45.0}
  - {x: 7.0, y: 8.697, size_x: 1.2, size_y: 1.2, height: 1.0, yaw_deg: 45.0}
  - {x: 1.197, y: 13.408, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: -157.62}
  - {x: -0.136, y: 16.644, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: -157.62}
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 30.494, x: 8.839, y: 17.324}
      - {t: 57.637, x: 2.121, y: 10.607}
