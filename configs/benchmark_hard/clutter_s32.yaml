# Class: clutter (configs/benchmark_hard).
# Tests: 13 % random clutter, goal 12 m along +y (start facing +y), one waypoint.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 12.4 m (route through the waypoints 12.7 m), 17 s at the 0.8 m/s bound; with
# the default 1500 samples: success 2/2. For reference, 5 trials each: scripted controller success 4/5,
# collision-free 4/5, 35 s to goal; shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 28 s to
# goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/clutter_s32.yaml --trials 2; eval --method scripted and --method ppo
# --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_clutter_s32
class: clutter
description: "13 % clutter, seed 32, goal 12 m along +y via (-1.5, 6)"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[-1.5, 6.0], [1.0, 12.0]]
random_obstacles: {density: 0.13, seed: 32, region: [-6.0, 2.0, 6.0, 14.5], size: [1.0, 1.5], height: 1.0}
