# Class: corridor_shape (configs/benchmark_hard).
# Tests: an S corridor 2.6 m wide: +x, a left bend, 6 m along +y, a right bend, +x again; waypoints at both
# bends.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 17.7 m (route through the waypoints 19.0 m), 26 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 5/5, collision-free 5/5, 43 s to goal;
# shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 41 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/corridor_shape_S_2p6.yaml --trials 2; eval --method scripted and
# --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_corridor_shape_S_2p6
class: corridor_shape
description: "2.6 m S corridor: bends at (7, 0) and (7, 6), goal (13, 6)"
duration_s: 110
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[7.0, 0.0], [7.0, 6.0], [13.0, 6.0]]
obstacles:
  - {x: 5.65, y: -1.8, size_x: 7.3, size_y: 1.0, height: 1.0}
  - {x: 8.8, y: 1.2, size_x: 1.0, size_y: 7.0, height: 1.0}
  - {x: 11.65, y: 4.2, size_x: 6.7, size_y: 1.0, height: 1.0}
  - {x: 3.85, y: 1.8, size_x: 3.7, size_y: 1.0, height: 1.0}
  - {x: 5.2, y: 4.8, size_x: 1.0, size_y: 7.0, height: 1.0}
  - {x: 9.85, y: 7.8, size_x: 10.3, size_y: 1.0, height: 1.0}
