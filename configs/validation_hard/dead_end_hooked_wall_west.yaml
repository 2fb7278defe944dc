# Class: dead_end (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -x: an 11 m wall 7.5 m ahead across the line to the goal (wider than the height map); its end
# on the goal's side (6 m off the line) hooks back 4.5 m toward the start, making a corner pocket on the side the
# goal lies; the other end is 5 m off the line; no gap.
# Geometry: start (0, 0) facing 180 deg; every box (moving ones at t = 0) 6.52 m or more from the start, every
# waypoint 4.50 m or more from every static box; route through the waypoints 13.1 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 18.7 m, 28 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 0/5,
# collision-free 0/5. Reference policy models/ppo_generality.pt under the global route (--route global), 5 trials:
# success 5/5, collision-free 5/5, 27 s to goal. The route planner's shortest route for the footprint: 20.7 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/dead_end_hooked_wall_west.yaml; eval --method planner --map
# full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/dead_end_hooked_wall_west.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_dead_end_hooked_wall_west
class: dead_end
description: "start facing -x; an 11 m wall at x = -8 (y -6..5) whose -y end hooks back 4.5 m toward the start; goal (-13, -1.5)"
duration_s: 110
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[-13.0, -1.5]]
obstacles:
  - {x: -8.0, y: -0.5, size_x: 1.0, size_y: 11.0, height: 1.0}
  - {x: -6.0, y: -6.0, size_x: 5.0, size_y: 1.0, height: 1.0}
