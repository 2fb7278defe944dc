# Class: turned_gate (configs/benchmark_hard).
# Tests: a 2.4 m gate 4.5 m ahead whose line is turned 30 deg from square to the approach (line at 120 deg);
# wing boxes on the line and a pen around the start leave the gate the only way: the opening seen along the
# approach is 2.1 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 9.5 m (route through the waypoints 10.0 m), 15 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 5/5, collision-free 5/5, 22 s to goal;
# shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 18 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/turned_gate_2p4_30.yaml --trials 2; eval --method scripted and
# --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_turned_gate_2p4_30
class: turned_gate
description: "2.4 m gate turned 30 deg, 4.5 m ahead, goal 10 m straight ahead"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[10.0, 0.0]]
obstacles:
  - {x: 3.525, y: 1.689, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: 120.0}
  - {x: 2.2, y: 3.984, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: 120.0}
  - {x: 5.475, y: -1.689, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: 120.0}
  - {x: 6.8, y: -3.984, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: 120.0}
  - {x: 2.45, y: -5.716, size_x: 11.9, size_y: 1.0, height: 1.0}
  - {x: -0.85, y: 5.716, size_x: 5.3, size_y: 1.0, height: 1.0}
  - {x: -3.0, y: 0.0, size_x: 1.0, size_y: 12.432, height: 1.0}
