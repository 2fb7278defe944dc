# Class: goal_behind (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -x with a box ahead and a 7.5 m wall 2.4 m to the left running back past the start; the goal
# 10.6 m behind and to the right (via a waypoint behind), a box on the line of the second leg.
# Geometry: start (0, 0) facing 180 deg; every box (moving ones at t = 0) 2.35 m or more from the start, every
# waypoint 1.71 m or more from every static box; route through the waypoints 10.6 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 11.8 m, 16 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 36 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 19 s to goal. The route planner's shortest route for the
# footprint: 11.2 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/goal_behind_wall_left_west.yaml; eval --method planner --map
# full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/goal_behind_wall_left_west.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_goal_behind_wall_left_west
class: goal_behind
description: "start facing -x, a box 3.1 m ahead and a 7.5 m wall along the left; goal (10, 3.5) behind-right via (5, 1.5)"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[5.0, 1.5], [10.0, 3.5]]
obstacles:
  - {x: -3.1, y: -0.2, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 2.25, y: -2.9, size_x: 7.5, size_y: 1.0, height: 1.0}
  - {x: 7.6, y: 2.3, size_x: 1.5, size_y: 1.5, height: 1.0}
