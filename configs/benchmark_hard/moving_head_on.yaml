# Class: moving (configs/benchmark_hard).
# Tests: a 1.5 m box coming head-on along the route at 0.35 m/s from beyond the goal: it meets a pair at 0.45
# m/s near x = 7 at t = 16.6 s, so the pair must step aside; it goes on past the start to x = -3 and stops.
# Solvable: the planner ignores motion, so by controllers in the simulation, 5 trials each: scripted
# controller success 5/5, collision-free 5/5, 38 s to goal; shipped policy ppo_centralized.pt success 5/5,
# collision-free 3/5, 45 s to goal.
# Check: nice -n 15 build/tandem eval --method scripted --scenario configs/benchmark_hard/moving_head_on.yaml
# --trials 5, and the same with --method ppo --policy models/ppo_centralized.pt (seed 0).
name: hard_moving_head_on
class: moving
description: "box head-on along the route at 0.35 m/s from x = 14 to x = -3; goal (12, 0)"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[12.0, 0.0]]
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.0, x: 14.0, y: 0.0}
      - {t: 48.57, x: -3.0, y: 0.0}
