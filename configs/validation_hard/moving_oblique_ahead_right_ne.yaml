# Class: moving (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing 45 deg; a 1.5 m box at 0.6 m/s (the class's fastest) coming from ahead and to the right on a
# course 60 deg off head-on (120 deg from the route's direction: it closes on the pair as it crosses), through the
# route 7 m along it when a 0.45 m/s pair would be there (t = 16.6 s), on to 5.5 m left of the route, where it
# stops.
# Geometry: start (0, 0) facing 45 deg; every box (moving ones at t = 0) 13.89 m or more from the start; route
# through the waypoints 12.5 m; moving box 1: 0.60 m/s, stops 5.5 m off the route.
# Solvable: the planner ignores motion, so by controllers in the simulation. Scripted controller, 5 trials: success
# 5/5, collision-free 1/5, 45 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 16 s to goal. The route planner's shortest route for the
# footprint: 12.5 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/moving_oblique_ahead_right_ne.yaml; eval --scenario
# configs/validation_hard/moving_oblique_ahead_right_ne.yaml with --method scripted --trials 5; --method ppo
# --policy models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_moving_oblique_ahead_right_ne
class: moving
description: "start facing 45 deg, goal 12.5 m along it; a box from ahead-right on a course 60 deg off the route at 0.6 m/s, crossing 7 m along (t = 16.6 s)"
duration_s: 75
start: {x: 0.0, y: 0.0, yaw_deg: 45.0}
waypoints: [[8.839, 8.839]]
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.0, x: 14.545, y: 2.379}
      - {t: 27.14, x: -1.185, y: 6.593}
