# Class: dead_end (configs/benchmark_hard).
# Tests: a U pocket 3.4 m wide and 2.5 m deep open toward the start, on the straight line to the goal; behind
# it an 11 m wall (x = 10) whose only near way round is its +y end (3.5 m off the line); the -y end is closed
# by the pocket's side running on to the wall and a stub back toward the start.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 17.7 m (route through the waypoints 14.0 m), 27 s at the 0.8 m/s bound; with
# the default 1500 samples: success 2/2. For reference, 5 trials each: scripted controller success 0/5,
# collision-free 0/5; shipped policy ppo_centralized.pt success 0/5, collision-free 0/5.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/dead_end_pocket_left_exit.yaml --trials 2; eval --method scripted
# and --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_dead_end_pocket_left_exit
class: dead_end
description: "U pocket at x = 3.5-7, 11 m wall at x = 10 open at its +y end; goal (14, 0)"
duration_s: 100
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[14.0, 0.0]]
obstacles:
  - {x: 6.5, y: 0.0, size_x: 1.0, size_y: 5.4, height: 1.0}
  - {x: 5.25, y: 2.2, size_x: 3.5, size_y: 1.0, height: 1.0}
  - {x: 7.0, y: -2.2, size_x: 7.0, size_y: 1.0, height: 1.0}
  - {x: 10.0, y: -2.0, size_x: 1.0, size_y: 11.0, height: 1.0}
  - {x: 7.75, y: -8.0, size_x: 5.5, size_y: 1.0, height: 1.0}
