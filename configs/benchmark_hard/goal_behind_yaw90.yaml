# Class: goal_behind (configs/benchmark_hard).
# Tests: start facing +y with a box 2.25 m in front, the waypoints behind (-y): turn around between two boxes,
# then a 2.5 m gate centred 1.2 m to the right, goal 11 m behind.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 11.2 m (route through the waypoints 11.2 m), 17 s at the 0.8 m/s bound; with
# the default 1500 samples: success 2/2. For reference, 5 trials each: scripted controller success 5/5,
# collision-free 5/5, 24 s to goal; shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 18 s to
# goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/goal_behind_yaw90.yaml --trials 2; eval --method scripted and
# --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_goal_behind_yaw90
class: goal_behind
description: "start facing +y, goal (2, -11) behind via (0.5, -4.5) and a gate at y = -7.5"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[0.5, -4.5], [2.0, -11.0]]
obstacles:
  - {x: 0.0, y: 3.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 2.8, y: -3.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: -2.0, y: -4.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: -0.8, y: -7.5, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.2, y: -7.5, size_x: 1.5, size_y: 1.5, height: 1.0}
