# Class: turned_gate (configs/benchmark_hard).
# Tests: a 2.2 m gate turned 45 deg the other way (line at 45 deg), wings and a pen, goal 1.5 m to the left
# beyond it: the opening seen along the approach is 1.56 m, so the pair must pass square to the gate line.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 10.5 m (route through the waypoints 10.6 m), 16 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 5/5, collision-free 5/5, 28 s to goal;
# shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 18 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/turned_gate_2p2_45.yaml --trials 2; eval --method scripted and
# --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_turned_gate_2p2_45
class: turned_gate
description: "2.2 m gate turned -45 deg at (5, 0.5), goal (10.5, 1.5)"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[10.5, 1.5]]
obstacles:
  - {x: 6.308, y: 1.808, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: 45.0}
  - {x: 8.182, y: 3.682, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: 45.0}
  - {x: 3.692, y: -0.808, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: 45.0}
  - {x: 1.818, y: -2.682, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: 45.0}
  - {x: -1.248, y: -4.096, size_x: 4.504, size_y: 1.0, height: 1.0}
  - {x: 3.348, y: 5.096, size_x: 13.696, size_y: 1.0, height: 1.0}
  - {x: -3.0, y: 0.5, size_x: 1.0, size_y: 10.192, height: 1.0}
