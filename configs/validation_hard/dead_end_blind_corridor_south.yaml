# Class: dead_end (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -y: the line to the goal enters a 3.0 m-wide corridor that looks like a passage through a 13.5
# m wall (its mouth 3.5 m ahead) but is closed 6.5 m in; the ways round are the wall's ends, 6.5 and 7 m off the
# line.
# Geometry: start (0, 0) facing -90 deg; every box (moving ones at t = 0) 4.03 m or more from the start, every
# waypoint 4.00 m or more from every static box; route through the waypoints 15.0 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 22.0 m, 32 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 0/5,
# collision-free 0/5. Reference policy models/ppo_generality.pt under the global route (--route global), 5 trials:
# success 5/5, collision-free 5/5, 31 s to goal. The route planner's shortest route for the footprint: 22.5 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/dead_end_blind_corridor_south.yaml; eval --method planner
# --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/dead_end_blind_corridor_south.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_dead_end_blind_corridor_south
class: dead_end
description: "start facing -y; a 3 m-wide, 6.5 m-deep blind corridor on the line, its mouth in a 13.5 m wall at y = -4; goal (0.5, -15)"
duration_s: 120
start: {x: 0.0, y: 0.0, yaw_deg: -90.0}
waypoints: [[0.5, -15.0]]
obstacles:
  - {x: 2.0, y: -7.25, size_x: 1.0, size_y: 6.5, height: 1.0}
  - {x: -2.0, y: -7.25, size_x: 1.0, size_y: 6.5, height: 1.0}
  - {x: 0.0, y: -10.5, size_x: 5.0, size_y: 1.0, height: 1.0}
  - {x: 4.5, y: -4.0, size_x: 5.0, size_y: 1.0, height: 1.0}
  - {x: -4.25, y: -4.0, size_x: 4.5, size_y: 1.0, height: 1.0}
