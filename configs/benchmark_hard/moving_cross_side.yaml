# Class: moving (configs/benchmark_hard).
# Tests: a 1.5 m box crossing the route from the left at 0.4 m/s, reaching it at x = 6 when a pair at 0.45 m/s
# would be there (t = 14.3 s); it moves on to y = -6 and stops; a 3 m corridor after the crossing.
# Solvable: the planner ignores motion, so by controllers in the simulation, 5 trials each: scripted
# controller success 5/5, collision-free 4/5, 43 s to goal; shipped policy ppo_centralized.pt success 5/5,
# collision-free 0/5, 27 s to goal.
# Check: nice -n 15 build/tandem eval --method scripted --scenario
# configs/benchmark_hard/moving_cross_side.yaml --trials 5, and the same with --method ppo --policy
# models/ppo_centralized.pt (seed 0).
name: hard_moving_cross_side
class: moving
description: "box crossing from the left at 0.4 m/s at x = 6, t = 14.3 s; goal (12, 0)"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[12.0, 0.0]]
obstacles:
  - {x: 9.5, y: 2.25, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 9.5, y: -2.25, size_x: 1.5, size_y: 1.5, height: 1.0}
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.0, x: 6.0, y: 5.733}
      - {t: 29.33, x: 6.0, y: -6.0}
