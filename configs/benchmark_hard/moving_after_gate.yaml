# Class: moving (configs/benchmark_hard).
# Tests: a 2.5 m gate in a wall at x = 3.5, then a 1.5 m box crossing from the right at 0.5 m/s at x = 7.5
# when a pair at 0.45 m/s (1 s lost in the gate) would be there (t = 18.7 s); it stops at y = 6; goal 1.5 m
# left.
# Solvable: the planner ignores motion, so by controllers in the simulation, 5 trials each: scripted
# controller success 5/5, collision-free 4/5, 32 s to goal; shipped policy ppo_centralized.pt success 5/5,
# collision-free 5/5, 22 s to goal.
# Check: nice -n 15 build/tandem eval --method scripted --scenario
# configs/benchmark_hard/moving_after_gate.yaml --trials 5, and the same with --method ppo --policy
# models/ppo_centralized.pt (seed 0).
name: hard_moving_after_gate
class: moving
description: "2.5 m gate at x = 3.5, box crossing from the right at x = 7.5, t = 18.7 s; goal (12, 1.5)"
duration_s: 75
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[12.0, 1.5]]
obstacles:
  - {x: 3.5, y: 3.75, size_x: 1.0, size_y: 5.0, height: 1.0}
  - {x: 3.5, y: -3.75, size_x: 1.0, size_y: 5.0, height: 1.0}
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.0, x: 7.5, y: -9.333}
      - {t: 30.67, x: 7.5, y: 6.0}
