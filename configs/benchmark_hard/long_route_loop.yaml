# Class: long_route (configs/benchmark_hard).
# Tests: a 34 m loop through five waypoints (+x, then up and back to -x): a 2.5 m gate on each of the first
# three legs (square to the leg), a box on the fourth leg's line, a 2.4 m gate on the last.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 33.9 m (route through the waypoints 34.1 m), 49 s at the 0.8 m/s bound; with
# the default 1500 samples: success 2/2. For reference, 5 trials each: scripted controller success 5/5,
# collision-free 5/5, 83 s to goal; shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 58 s to
# goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/long_route_loop.yaml --trials 2; eval --method scripted and --method
# ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_long_route_loop
class: long_route
description: "34 m loop through 5 waypoints with four gates and a blocking box"
duration_s: 200
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[7.0, 0.0], [11.0, 5.0], [7.0, 10.0], [0.0, 9.0], [-4.0, 3.0]]
obstacles:
  - {x: 3.5, y: 1.85, size_x: 1.5, size_y: 1.2, height: 1.0}
  - {x: 3.5, y: -1.85, size_x: 1.5, size_y: 1.2, height: 1.0}
  - {x: 7.555, y: 3.656, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: 51.34}
  - {x: 10.445, y: 1.344, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: 51.34}
  - {x: 7.516, y: 6.313, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: 128.66}
  - {x: 10.484, y: 8.687, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: 128.66}
  - {x: 3.5, y: 9.5, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: -0.502, y: 5.002, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: -123.69}
  - {x: -3.498, y: 6.998, size_x: 1.5, size_y: 1.2, height: 1.0, yaw_deg: -123.69}
