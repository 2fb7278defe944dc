# Class: corridor_shape (configs/benchmark_hard).
# Tests: an L corridor 2.5 m wide (the pair's width abreast), start facing +y: 8 m along +y, a right bend, 7.5
# m along +x.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 14.4 m (route through the waypoints 15.5 m), 21 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 2/5, collision-free 2/5, 37 s to goal;
# shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 34 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/corridor_shape_L_right_2p5_yaw90.yaml --trials 2; eval --method
# scripted and --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_corridor_shape_L_right_2p5_yaw90
class: corridor_shape
description: "2.5 m L corridor: +y to the bend (0, 8), then +x to the goal (7.5, 8)"
duration_s: 100
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[0.0, 8.0], [7.5, 8.0]]
obstacles:
  - {x: -1.75, y: 6.125, size_x: 1.0, size_y: 8.25, height: 1.0}
  - {x: 3.875, y: 9.75, size_x: 12.25, size_y: 1.0, height: 1.0}
  - {x: 1.75, y: 4.375, size_x: 1.0, size_y: 4.75, height: 1.0}
  - {x: 5.625, y: 6.25, size_x: 8.75, size_y: 1.0, height: 1.0}
