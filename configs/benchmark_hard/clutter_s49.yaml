# Class: clutter (configs/benchmark_hard).
# Tests: 15 % random clutter (the densest), goal 12.7 m away on the -45 deg diagonal, start facing the
# diagonal.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 14.7 m (route through the waypoints 12.7 m), 25 s at the 0.8 m/s bound; with
# the default 1500 samples: success 2/2. For reference, 5 trials each: scripted controller success 0/5,
# collision-free 0/5; shipped policy ppo_centralized.pt success 5/5, collision-free 2/5, 34 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/clutter_s49.yaml --trials 2; eval --method scripted and --method ppo
# --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_clutter_s49
class: clutter
description: "15 % clutter, seed 49, goal (9, -9) on the diagonal via (4.5, -4)"
duration_s: 85
start: {x: 0.0, y: 0.0, yaw_deg: -45.0}
waypoints: [[4.5, -4.0], [9.0, -9.0]]
random_obstacles: {density: 0.15, seed: 49, region: [2.0, -11.0, 11.0, 2.0], size: [1.0, 1.5], height: 1.0}
