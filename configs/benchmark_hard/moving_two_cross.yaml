# Class: moving (configs/benchmark_hard).
# Tests: two 1.5 m boxes moving at once, crossing the route from opposite sides: from the left at 0.5 m/s at x
# = 5 (t = 12.1 s), from the right at 0.4 m/s at x = 7.5 (t = 17.7 s); both stop 6 m off the route.
# Solvable: the planner ignores motion, so by controllers in the simulation, 5 trials each: scripted
# controller success 5/5, collision-free 4/5, 51 s to goal; shipped policy ppo_centralized.pt success 5/5,
# collision-free 0/5, 41 s to goal.
# Check: nice -n 15 build/tandem eval --method scripted --scenario
# configs/benchmark_hard/moving_two_cross.yaml --trials 5, and the same with --method ppo --policy
# models/ppo_centralized.pt (seed 0).
name: hard_moving_two_cross
class: moving
description: "boxes crossing at x = 5 (left, 0.5 m/s) and x = 7.5 (right, 0.4 m/s); goal (13, 0)"
duration_s: 75
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[13.0, 0.0]]
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.0, x: 5.0, y: 6.056}
      - {t: 24.11, x: 5.0, y: -6.0}
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.0, x: 7.5, y: -7.067}
      - {t: 32.67, x: 7.5, y: 6.0}
