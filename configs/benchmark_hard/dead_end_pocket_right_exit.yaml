# Class: dead_end (configs/benchmark_hard).
# Tests: the mirror case with other sizes: a 3.0 m-wide, 2.5 m-deep U pocket, an 11 m wall (x = 10.5) open
# only at its -y end (4 m off the line), the goal 1 m to the left of the start line.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 18.8 m (route through the waypoints 14.5 m), 29 s at the 0.8 m/s bound; with
# the default 1500 samples: success 2/2. For reference, 5 trials each: scripted controller success 0/5,
# collision-free 0/5; shipped policy ppo_centralized.pt success 0/5, collision-free 0/5.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/dead_end_pocket_right_exit.yaml --trials 2; eval --method scripted
# and --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_dead_end_pocket_right_exit
class: dead_end
description: "U pocket at x = 4-7.5, 11 m wall at x = 10.5 open at its -y end; goal (14.5, 1)"
duration_s: 100
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[14.5, 1.0]]
obstacles:
  - {x: 7.0, y: 0.0, size_x: 1.0, size_y: 5.0, height: 1.0}
  - {x: 5.75, y: -2.0, size_x: 3.5, size_y: 1.0, height: 1.0}
  - {x: 7.5, y: 2.0, size_x: 7.0, size_y: 1.0, height: 1.0}
  - {x: 10.5, y: 1.5, size_x: 1.0, size_y: 11.0, height: 1.0}
  - {x: 8.5, y: 7.5, size_x: 5.0, size_y: 1.0, height: 1.0}
