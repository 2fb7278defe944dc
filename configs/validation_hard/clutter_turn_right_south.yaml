# Class: clutter (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: 14 % random clutter in a field south of the start, the start facing +x and the route bending right into it:
# a waypoint 34 deg right of the heading, then a leg 77 deg right of it; goal 13.2 m away.
# Geometry: start (0, 0) facing 0 deg; every box (moving ones at t = 0) 3.04 m or more from the start, every
# waypoint 1.41 m or more from every static box; route through the waypoints 14.1 m; seed 302: the first seed from
# 301 whose draw (read back with tandem world --export, 14 boxes) keeps 2.25 m from the start and 1.25 m from every
# waypoint (301-301 failed).
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 14.6 m, 23 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 0/5,
# collision-free 0/5. Reference policy models/ppo_generality.pt under the global route (--route global), 5 trials:
# success 5/5, collision-free 5/5, 28 s to goal. The route planner's shortest route for the footprint: 18.8 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/clutter_turn_right_south.yaml; eval --method planner --map
# full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/clutter_turn_right_south.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_clutter_turn_right_south
class: clutter
description: "14 % clutter south of a start facing +x, goal (6.5, -11.5) via (4.5, -3)"
duration_s: 85
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[4.5, -3.0], [6.5, -11.5]]
random_obstacles: {density: 0.14, seed: 302, region: [-2.0, -14.0, 10.0, -2.0], size: [1.0, 1.5], height: 1.0}
