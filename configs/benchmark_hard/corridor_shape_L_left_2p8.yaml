# Class: corridor_shape (configs/benchmark_hard).
# Tests: an L corridor 2.8 m wide: 7 m along +x, a 90 deg left bend, 8 m along +y; walls of long boxes.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 16.1 m (route through the waypoints 17.0 m), 23 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 5/5, collision-free 5/5, 37 s to goal;
# shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 25 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/corridor_shape_L_left_2p8.yaml --trials 2; eval --method scripted
# and --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_corridor_shape_L_left_2p8
class: corridor_shape
description: "2.8 m L corridor: +x to the bend (9, 0), then +y to the goal (9, 8)"
duration_s: 100
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[9.0, 0.0], [9.0, 8.0]]
obstacles:
  - {x: 6.7, y: -1.9, size_x: 9.4, size_y: 1.0, height: 1.0}
  - {x: 10.9, y: 3.8, size_x: 1.0, size_y: 12.4, height: 1.0}
  - {x: 4.8, y: 1.9, size_x: 5.6, size_y: 1.0, height: 1.0}
  - {x: 7.1, y: 5.7, size_x: 1.0, size_y: 8.6, height: 1.0}
