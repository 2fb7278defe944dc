# Class: goal_behind (configs/benchmark_hard).
# Tests: the first waypoint and the goal behind the start (start facing +x, goal 11 m along -x); a box ahead,
# two boxes flanking the turn and a 2.5 m gate on the way back.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 10.8 m (route through the waypoints 11.0 m), 16 s at the 0.8 m/s bound; with
# the default 1500 samples: success 2/2. For reference, 5 trials each: scripted controller success 5/5,
# collision-free 5/5, 24 s to goal; shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 18 s to
# goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/goal_behind_gate.yaml --trials 2; eval --method scripted and
# --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_goal_behind_gate
class: goal_behind
description: "turn around, pass between two boxes, then a 2.5 m gate at x = -7.5, goal (-11, 0)"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[-4.0, 0.5], [-11.0, 0.0]]
obstacles:
  - {x: 3.0, y: 0.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: -3.0, y: 2.6, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: -3.0, y: -2.6, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: -7.5, y: 2.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: -7.5, y: -2.0, size_x: 1.5, size_y: 1.5, height: 1.0}
