# Class: dead_end (configs/benchmark_hard).
# Tests: start facing +y: a 2.0 m-wide, 2.5 m-deep U pocket (narrower than the pair abreast) on the line, a 15
# m wall across +y at y = 10 whose near way round is its +x end (5 m off the line; the -x end is 10 m off and
# the pocket's side closes the strip behind the pocket on that side), goal 14 m along +y.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 18.5 m (route through the waypoints 14.0 m), 29 s at the 0.8 m/s bound; with
# the default 1500 samples: success 2/2. For reference, 5 trials each: scripted controller success 0/5,
# collision-free 0/5; shipped policy ppo_centralized.pt success 0/5, collision-free 0/5.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/dead_end_pocket_yaw90.yaml --trials 2; eval --method scripted and
# --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_dead_end_pocket_yaw90
class: dead_end
description: "start facing +y, pocket at y = 3.5-7, wall at y = 10 open at its +x end; goal (0, 14)"
duration_s: 120
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[0.0, 14.0]]
obstacles:
  - {x: 0.0, y: 6.5, size_x: 4.0, size_y: 1.0, height: 1.0}
  - {x: 1.5, y: 5.25, size_x: 1.0, size_y: 3.5, height: 1.0}
  - {x: -1.5, y: 6.5, size_x: 1.0, size_y: 6.0, height: 1.0}
  - {x: -2.5, y: 10.0, size_x: 15.0, size_y: 1.0, height: 1.0}
