# Class: long_route (probe; written on 2026-12-20 after the distillation runs of configs/generality_distill.yaml
# had started, never trained or selected on).
# Tests: a 27.6 m route from a start facing +y through four waypoints, (0, 7), (6, 9.5), (10, 4), (17, 2): a 1.2 m
# box on the first leg's line at (0.4, 4), a 2.5 m gate square to the third leg at its middle (8, 6.75), and on the
# last leg a 1.5 m box coming head-on: it waits 3 m beyond the goal, from t = 39.9 s moves along the leg at 0.4
# m/s, meets a pair at 0.45 m/s (3 s for the gate and turns) 3.5 m into the leg at t = 56.9 s, goes on 2 m and
# turns off to stop at (13.5, 8.5), 5.3 m off the route. The benchmark's long routes start facing +x and their
# moving box crosses.
# Solvable: the planner ignores motion, so by the scripted controller, 5 trials: success 5/5, collision-free 4/5,
# 83 s to goal.
# Check: tandem --config configs/generality.yaml eval --method scripted --scenario
# configs/probe_generality/long_route_hairpin_head_on.yaml --trials 5 (seed 0).
name: probe_gen_long_route_hairpin_head_on
class: long_route
description: "27.6 m, 4 waypoints, facing +y: a box on leg 1, a 2.5 m gate on leg 3, a head-on box on leg 4"
duration_s: 170
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[0.00, 7.00], [6.00, 9.50], [10.00, 4.00], [17.00, 2.00]]
obstacles:
  - {x: 0.400, y: 4.000, size_x: 1.200, size_y: 1.200, height: 1.0}
  - {x: 10.224, y: 8.367, size_x: 3.000, size_y: 1.000, height: 1.0, yaw_deg: 36.03}
  - {x: 5.776, y: 5.133, size_x: 3.000, size_y: 1.000, height: 1.0, yaw_deg: -143.97}
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 39.94, x: 19.885, y: 1.176}
      - {t: 56.89, x: 13.365, y: 3.038}
      - {t: 61.89, x: 11.442, y: 3.588}
      - {t: 75.20, x: 13.500, y: 8.500}
