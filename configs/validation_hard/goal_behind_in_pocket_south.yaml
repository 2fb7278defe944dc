# Class: goal_behind (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -y inside a pocket (a wall 2.5 m ahead, walls 2.75 m to both sides, open behind): turn round
# in a 5.5 m-wide bay, leave it by its open end and go 12.5 m the other way, past a box on the second leg's line.
# Geometry: start (0, 0) facing -90 deg; every box (moving ones at t = 0) 2.50 m or more from the start, every
# waypoint 2.35 m or more from every static box; route through the waypoints 12.9 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 13.6 m, 20 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 38 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 22 s to goal. The route planner's shortest route for the
# footprint: 13.6 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/goal_behind_in_pocket_south.yaml; eval --method planner
# --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/goal_behind_in_pocket_south.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_goal_behind_in_pocket_south
class: goal_behind
description: "start facing -y inside a 5.5 m-wide pocket closed ahead and at both sides; goal 12.5 m behind (+y), a box on the way"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: -90.0}
waypoints: [[-1.0, 5.5], [1.0, 12.5]]
obstacles:
  - {x: 0.0, y: -3.0, size_x: 7.5, size_y: 1.0, height: 1.0}
  - {x: 3.25, y: -0.5, size_x: 1.0, size_y: 6.0, height: 1.0}
  - {x: -3.25, y: -0.5, size_x: 1.0, size_y: 6.0, height: 1.0}
  - {x: -0.1, y: 8.6, size_x: 1.5, size_y: 1.5, height: 1.0}
