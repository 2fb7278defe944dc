# Class: clutter (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: 13 % random clutter up-right (start facing 45 deg), goal 12.8 m away via a waypoint off the diagonal.
# Geometry: start (0, 0) facing 45 deg; every box (moving ones at t = 0) 3.93 m or more from the start, every
# waypoint 1.65 m or more from every static box; route through the waypoints 13.4 m; seed 101: the first seed from
# 101 whose draw (read back with tandem world --export, 10 boxes) keeps 2.25 m from the start and 1.25 m from every
# waypoint.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 16.9 m, 26 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 0/5,
# collision-free 0/5. Reference policy models/ppo_generality.pt under the global route (--route global), 5 trials:
# success 2/5, collision-free 2/5, 57 s to goal. The route planner's shortest route for the footprint: 21.4 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/clutter_diag45.yaml; eval --method planner --map full
# --execution kinematic --samples 15000 --trials 2 --scenario configs/validation_hard/clutter_diag45.yaml; --method
# scripted --trials 5; --method ppo --policy models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_clutter_diag45
class: clutter
description: "13 % clutter, start facing 45 deg, goal (9.5, 8.5) via (3, 5.5)"
duration_s: 85
start: {x: 0.0, y: 0.0, yaw_deg: 45.0}
waypoints: [[3.0, 5.5], [9.5, 8.5]]
random_obstacles: {density: 0.13, seed: 101, region: [1.5, 1.5, 12.5, 12.5], size: [1.0, 1.5], height: 1.0}
