# Class: moving (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -x; a 1.5 m box starting 3.2 m behind the start, 0.7 m to the left of the route, overtaking
# along it at 0.6 m/s (faster than a 0.45 m/s pair, which it reaches from behind from about 4 m along the route at t
# = 10 s); it runs on 6 m past the goal and stops: step aside or keep ahead of it (the 0.8 m/s action bound outruns
# it).
# Geometry: start (0, 0) facing 180 deg; every box (moving ones at t = 0) 2.45 m or more from the start; route
# through the waypoints 13.0 m; moving box 1: 0.60 m/s, stops 6.0 m off the route.
# Solvable: the planner ignores motion, so by controllers in the simulation. Scripted controller, 5 trials: success
# 5/5, collision-free 3/5, 33 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 17 s to goal. The route planner's shortest route for the
# footprint: 13.0 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/moving_from_behind_west.yaml; eval --scenario
# configs/validation_hard/moving_from_behind_west.yaml with --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_moving_from_behind_west
class: moving
description: "start facing -x, goal (-13, 0); a box from behind at 0.6 m/s along the route, 0.7 m to its left"
duration_s: 75
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[-13.0, 0.0]]
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.0, x: 3.2, y: -0.7}
      - {t: 37.0, x: -19.0, y: -0.7}
