# Class: clutter (configs/benchmark_hard).
# Tests: 11 % random clutter toward -x (start facing -x), goal 12 m away through two waypoints that zig-zag.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 13.1 m (route through the waypoints 13.5 m), 19 s at the 0.8 m/s bound; with
# the default 1500 samples: success 2/2. For reference, 5 trials each: scripted controller success 5/5,
# collision-free 5/5, 29 s to goal; shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 25 s to
# goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/clutter_s34.yaml --trials 2; eval --method scripted and --method ppo
# --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_clutter_s34
class: clutter
description: "11 % clutter, seed 34, goal 12 m along -x via (-4, -1.5) and (-8, 1.5)"
duration_s: 85
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[-4.0, -1.5], [-8.0, 1.5], [-12.0, 0.0]]
random_obstacles: {density: 0.11, seed: 34, region: [-14.0, -6.0, -2.0, 6.0], size: [1.0, 1.5], height: 1.0}
