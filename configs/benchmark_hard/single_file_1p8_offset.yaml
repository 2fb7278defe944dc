# Class: single_file (configs/benchmark_hard).
# Tests: a 1.8 m gap, 1.0 m deep, in a wall 4.5 m ahead (the start in a closed pen), centred 1.2 m to the left
# of the start line, the goal 1 m to the right beyond it: turn into single file, side-step into the gap, turn
# back.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 10.2 m (route through the waypoints 10.0 m), 15 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 0/5, collision-free 0/5; shipped policy
# ppo_centralized.pt success 5/5, collision-free 1/5, 31 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/single_file_1p8_offset.yaml --trials 2; eval --method scripted and
# --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_single_file_1p8_offset
class: single_file
description: "1.8 m gap offset 1.2 m left, 4.5 m ahead, goal (10, -1)"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[10.0, -1.0]]
obstacles:
  - {x: 4.5, y: 2.85, size_x: 1.0, size_y: 1.5, height: 1.0}
  - {x: 4.5, y: 5.5, size_x: 1.0, size_y: 4.0, height: 1.0}
  - {x: 4.5, y: -0.45, size_x: 1.0, size_y: 1.5, height: 1.0}
  - {x: 4.5, y: -3.1, size_x: 1.0, size_y: 4.0, height: 1.0}
  - {x: 0.75, y: 8.0, size_x: 8.5, size_y: 1.0, height: 1.0}
  - {x: 0.75, y: -5.6, size_x: 8.5, size_y: 1.0, height: 1.0}
  - {x: -3.0, y: 1.2, size_x: 1.0, size_y: 14.6, height: 1.0}
