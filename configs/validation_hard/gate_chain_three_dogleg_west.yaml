# Class: gate_chain (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing -x in a closed pen: three walls 3 m then 4 m apart, openings 2.6, 2.4 and 2.5 m; the middle
# one 1.4 m to the right of the other two (a dog-leg out and back), the narrowest in the middle.
# Geometry: start (0, 0) facing 180 deg; every box (moving ones at t = 0) 2.50 m or more from the start, every
# waypoint 3.15 m or more from every static box; route through the waypoints 14.0 m; closed pen: a flood fill of a
# 0.45 m disc over the planner's region reaches the goal, and does not with the passage plugged.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 15.0 m, 24 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 39 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 4/5, 23 s to goal. The route planner's shortest route for the
# footprint: 14.2 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/gate_chain_three_dogleg_west.yaml; eval --method planner
# --map full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/gate_chain_three_dogleg_west.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_gate_chain_three_dogleg_west
class: gate_chain
description: "start facing -x; walls at x = -3.5, -6.5, -10.5, openings 2.6, 2.4, 2.5 m at y = 0, 1.4, 0; goal (-14, -0.3)"
duration_s: 85
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[-14.0, -0.3]]
obstacles:
  - {x: -3.5, y: 4.15, size_x: 1.0, size_y: 5.7, height: 1.0}
  - {x: -3.5, y: -4.15, size_x: 1.0, size_y: 5.7, height: 1.0}
  - {x: -6.5, y: 4.8, size_x: 1.0, size_y: 4.4, height: 1.0}
  - {x: -6.5, y: -3.4, size_x: 1.0, size_y: 7.2, height: 1.0}
  - {x: -10.5, y: 4.125, size_x: 1.0, size_y: 5.75, height: 1.0}
  - {x: -10.5, y: -4.125, size_x: 1.0, size_y: 5.75, height: 1.0}
  - {x: -3.5, y: -7.5, size_x: 14.0, size_y: 1.0, height: 1.0}
  - {x: -3.5, y: 7.5, size_x: 14.0, size_y: 1.0, height: 1.0}
  - {x: 3.0, y: 0.0, size_x: 1.0, size_y: 16.0, height: 1.0}
