# Class: moving (probe; written on 2026-12-20 after the distillation runs of configs/generality_distill.yaml had
# started, never trained or selected on).
# Tests: start facing +y, goal (1, 14); two 1.5 m boxes one after the other from opposite sides: from the right
# (+x) at 0.3 m/s, crossing at y = 4.5 (t = 11.0 s) and stopping at x = -5; then one that waits at (-6, 10) until t
# = 11.0 s and crosses from the left at 0.55 m/s at y = 10 (t = 23.2 s), stopping at x = 6.5 (slow box first, fast
# box second; the benchmark's two boxes move at once, across +x).
# Solvable: the planner ignores motion, so by the scripted controller, 5 trials: success 5/5, collision-free 4/5,
# 44 s to goal.
# Check: tandem --config configs/generality.yaml eval --method scripted --scenario
# configs/probe_generality/moving_two_in_turn.yaml --trials 5 (seed 0).
name: probe_gen_moving_two_in_turn
class: moving
description: "facing +y: from the right at 0.3 m/s at y = 4.5 (t = 11.0 s), then from the left at 0.55 m/s at y = 10 (t = 23.2 s)"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[1.00, 14.00]]
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.00, x: 3.621, y: 4.489}
      - {t: 28.74, x: -5.000, y: 4.489}
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 11.02, x: -6.000, y: 9.975}
      - {t: 33.75, x: 6.500, y: 9.975}
