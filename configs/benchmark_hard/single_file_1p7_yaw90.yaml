# Class: single_file (configs/benchmark_hard).
# Tests: the narrowest gap, 1.7 m, in a wall across +y (the start in a closed pen), the start facing +y (bar
# along x, abreast to the gap): a quarter turn of the bar before a gap only 0.8 m wider than a robot is long.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 9.7 m (route through the waypoints 10.0 m), 16 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 5/5, collision-free 5/5, 23 s to goal;
# shipped policy ppo_centralized.pt success 5/5, collision-free 4/5, 18 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/single_file_1p7_yaw90.yaml --trials 2; eval --method scripted and
# --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_single_file_1p7_yaw90
class: single_file
description: "1.7 m gap in a wall 5 m along +y, start facing +y, goal (0.5, 10)"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[0.5, 10.0]]
obstacles:
  - {x: 2.1, y: 5.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 4.75, y: 5.0, size_x: 4.0, size_y: 1.0, height: 1.0}
  - {x: -1.1, y: 5.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: -3.75, y: 5.0, size_x: 4.0, size_y: 1.0, height: 1.0}
  - {x: 7.25, y: 1.0, size_x: 1.0, size_y: 9.0, height: 1.0}
  - {x: -6.25, y: 1.0, size_x: 1.0, size_y: 9.0, height: 1.0}
  - {x: 0.5, y: -3.0, size_x: 14.5, size_y: 1.0, height: 1.0}
