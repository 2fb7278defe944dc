# Class: moving (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -y; two boxes moving at once: one crossing from the right at 0.45 m/s through the route 4.5 m
# along it when a 0.45 m/s pair would be there (t = 11 s), stopping 6 m to the left; one head-on along the route
# (0.3 m to its right) at 0.3 m/s from 3 m beyond the goal, meeting the pair about 9.4 m along (t = 21.9 s) and
# going on past the start to 3 m behind it.
# Geometry: start (0, 0) facing -90 deg; every box (moving ones at t = 0) 5.63 m or more from the start; route
# through the waypoints 13.0 m; moving box 1: 0.30 m/s, stops 3.0 m off the route (behind the start); moving box 2:
# 0.45 m/s, stops 6.2 m off the route.
# Solvable: the planner ignores motion, so by controllers in the simulation. Scripted controller, 5 trials: success
# 5/5, collision-free 2/5, 54 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 28 s to goal. The route planner's shortest route for the
# footprint: 13.0 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/moving_head_on_and_cross_south.yaml; eval --scenario
# configs/validation_hard/moving_head_on_and_cross_south.yaml with --method scripted --trials 5; --method ppo
# --policy models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_moving_head_on_and_cross_south
class: moving
description: "start facing -y, goal (-0.5, -13); a head-on box at 0.3 m/s and one crossing from the right at 0.45 m/s, both moving at once"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: -90.0}
waypoints: [[-0.5, -13.0]]
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.0, x: -0.3, y: -16.0}
      - {t: 63.333, x: -0.3, y: 3.0}
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.0, x: -4.95, y: -4.5}
      - {t: 24.333, x: 6.0, y: -4.5}
