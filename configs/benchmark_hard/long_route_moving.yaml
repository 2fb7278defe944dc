# Class: long_route (configs/benchmark_hard).
# Tests: a 29 m zig-zag through four waypoints with a 2.5 m gate, a box on the second leg's line, a 2.3 m gate
# on the last leg and a 1.5 m box that waits at (16, 5.7) and from t = 30 s crosses the third leg at (16, 0)
# at 0.4 m/s when a pair at 0.45 m/s would be there (t = 44 s), then stops at y = -7.
# Solvable: the planner ignores motion, so by controllers in the simulation, 5 trials each: scripted
# controller success 5/5, collision-free 3/5, 84 s to goal; shipped policy ppo_centralized.pt success 5/5,
# collision-free 4/5, 54 s to goal.
# Check: nice -n 15 build/tandem eval --method scripted --scenario
# configs/benchmark_hard/long_route_moving.yaml --trials 5, and the same with --method ppo --policy
# models/ppo_centralized.pt (seed 0).
name: hard_long_route_moving
class: long_route
description: "29 m zig-zag through 4 waypoints, two gates, a static and a moving box"
duration_s: 180
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[7.0, 2.0], [13.0, -2.0], [19.0, 2.0], [26.0, 0.0]]
obstacles:
  - {x: 2.992, y: 2.779, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: 15.95}
  - {x: 4.008, y: -0.779, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: 15.95}
  - {x: 10.0, y: 0.1, size_x: 1.2, size_y: 1.2, height: 1.0}
  - {x: 22.981, y: 2.683, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: -15.95}
  - {x: 22.019, y: -0.683, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: -15.95}
  - {x: 16.8, y: -3.6, size_x: 1.5, size_y: 1.5, height: 1.0}
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 30.0, x: 16.0, y: 5.68}
      - {t: 61.7, x: 16.0, y: -7.0}
