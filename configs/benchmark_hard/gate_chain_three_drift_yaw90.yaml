# Class: gate_chain (configs/benchmark_hard).
# Tests: three walls across +y, 4 m apart, start facing +y; openings of 2.4, 2.5, 2.4 m drifting 1 m right
# each time (x = 0.5, 1.5, 2.5); closed at the sides and behind the start.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 14.2 m (route through the waypoints 14.7 m), 20 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 5/5, collision-free 5/5, 32 s to goal;
# shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 22 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/gate_chain_three_drift_yaw90.yaml --trials 2; eval --method scripted
# and --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_gate_chain_three_drift_yaw90
class: gate_chain
description: "gates at y = 3.5, 7.5, 11.5, openings at x = 0.5, 1.5, 2.5; goal (2.5, 14.5)"
duration_s: 90
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[2.5, 14.5]]
obstacles:
  - {x: 4.35, y: 3.5, size_x: 5.3, size_y: 1.0, height: 1.0}
  - {x: -3.85, y: 3.5, size_x: 6.3, size_y: 1.0, height: 1.0}
  - {x: 4.875, y: 7.5, size_x: 4.25, size_y: 1.0, height: 1.0}
  - {x: -3.375, y: 7.5, size_x: 7.25, size_y: 1.0, height: 1.0}
  - {x: 5.35, y: 11.5, size_x: 3.3, size_y: 1.0, height: 1.0}
  - {x: -2.85, y: 11.5, size_x: 8.3, size_y: 1.0, height: 1.0}
  - {x: 7.5, y: 4.25, size_x: 1.0, size_y: 15.5, height: 1.0}
  - {x: -7.5, y: 4.25, size_x: 1.0, size_y: 15.5, height: 1.0}
  - {x: 0.0, y: -3.0, size_x: 16.0, size_y: 1.0, height: 1.0}
