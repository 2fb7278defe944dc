# Class: moving (probe; written on 2026-12-20 after the distillation runs of configs/generality_distill.yaml had
# started, never trained or selected on).
# Tests: one 1.5 m box on a diagonal course 30 deg off the route, coming from behind-left of the start (-0.21,
# 3.58) at 0.5 m/s (0.43 m/s along x, about the pair's 0.45 m/s, so it closes in on the pair's left side from level
# or slightly behind); it reaches the route at x = 6 when a pair at 0.45 m/s would be there (t = 14.3 s), goes on
# forward-right and stops at (15.5, -5.5), beside the goal's far side; goal (13, 0). Earlier moving files cross
# square.
# Solvable: the planner ignores motion, so by the scripted controller, 5 trials: success 5/5, collision-free 5/5,
# 38 s to goal.
# Check: tandem --config configs/generality.yaml eval --method scripted --scenario
# configs/probe_generality/moving_diagonal_rear_left.yaml --trials 5 (seed 0).
name: probe_gen_moving_diagonal_rear_left
class: moving
description: "box from behind-left on a 30 deg diagonal at 0.5 m/s, crossing at x = 6 (t = 14.3 s); goal (13, 0)"
duration_s: 75
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[13.00, 0.00]]
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.00, x: -0.207, y: 3.583}
      - {t: 36.33, x: 15.526, y: -5.500}
