# Class: turned_gate (configs/benchmark_hard).
# Tests: a 2.6 m gate turned 60 deg from square to an approach along -30 deg (start facing -30 deg), wings and
# a pen: the gate line lies 30 deg from the approach, the opening seen along it is 1.3 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 10.0 m (route through the waypoints 10.0 m), 16 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 5/5, collision-free 5/5, 26 s to goal;
# shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 15 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/turned_gate_2p6_60.yaml --trials 2; eval --method scripted and
# --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_turned_gate_2p6_60
class: turned_gate
description: "2.6 m gate turned 60 deg, 5.5 m along a -30 deg approach, goal 10 m along it"
duration_s: 75
start: {x: 0.0, y: 0.0, yaw_deg: -30.0}
waypoints: [[8.66, -5.0]]
obstacles:
  - {x: 3.738, y: -0.975, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: 120.0}
  - {x: 2.413, y: 1.32, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: 120.0}
  - {x: 5.788, y: -4.525, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: 120.0}
  - {x: 7.113, y: -6.82, size_x: 4.0, size_y: 1.0, height: 1.0, yaw_deg: 120.0}
  - {x: 2.606, y: -8.552, size_x: 12.213, size_y: 1.0, height: 1.0}
  - {x: -0.743, y: 3.052, size_x: 5.513, size_y: 1.0, height: 1.0}
  - {x: -3.0, y: -2.75, size_x: 1.0, size_y: 12.605, height: 1.0}
