# Class: single_file (configs/benchmark_hard).
# Tests: a 1.9 m gap (narrower than the 2 m bar and the 2.5 m-wide pair) in a 12.7 m wall 4 m ahead; side and
# back walls close a pen around the start, so the gap is the only way: the pair must turn the bar along the
# direction of travel and pass one robot behind the other.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 8.6 m (route through the waypoints 9.0 m), 13 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 5/5, collision-free 5/5, 20 s to goal;
# shipped policy ppo_centralized.pt success 5/5, collision-free 4/5, 15 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/single_file_1p9.yaml --trials 2; eval --method scripted and --method
# ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_single_file_1p9
class: single_file
description: "1.9 m gap in a wall 4 m ahead, goal 9 m straight ahead"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[9.0, 0.0]]
obstacles:
  - {x: 4.0, y: 1.7, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 4.0, y: 4.35, size_x: 1.0, size_y: 4.0, height: 1.0}
  - {x: 4.0, y: -1.7, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 4.0, y: -4.35, size_x: 1.0, size_y: 4.0, height: 1.0}
  - {x: 0.5, y: 6.85, size_x: 8.0, size_y: 1.0, height: 1.0}
  - {x: 0.5, y: -6.85, size_x: 8.0, size_y: 1.0, height: 1.0}
  - {x: -3.0, y: 0.0, size_x: 1.0, size_y: 14.7, height: 1.0}
