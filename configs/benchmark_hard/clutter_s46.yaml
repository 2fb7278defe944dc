# Class: clutter (configs/benchmark_hard).
# Tests: 12 % random clutter (training tops out at 10 %), goal 13 m ahead (+x) through one waypoint off the
# axis.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 13.1 m (route through the waypoints 13.5 m), 18 s at the 0.8 m/s bound; with
# the default 1500 samples: success 2/2. For reference, 5 trials each: scripted controller success 5/5,
# collision-free 5/5, 34 s to goal; shipped policy ppo_centralized.pt success 5/5, collision-free 4/5, 23 s to
# goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/clutter_s46.yaml --trials 2; eval --method scripted and --method ppo
# --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_clutter_s46
class: clutter
description: "12 % clutter, seed 46, goal 13 m along +x via (6.5, 1.5)"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[6.5, 1.5], [13.0, -0.5]]
random_obstacles: {density: 0.12, seed: 46, region: [2.0, -6.0, 15.0, 6.0], size: [1.0, 1.5], height: 1.0}
