# Class: clutter (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: 11 % random clutter down-left (start facing -135 deg), goal 14.1 m away through two waypoints that zig-zag
# (16.7 m of route).
# Geometry: start (0, 0) facing -135 deg; every box (moving ones at t = 0) 4.18 m or more from the start, every
# waypoint 1.50 m or more from every static box; route through the waypoints 16.7 m; seed 212: the first seed from
# 201 whose draw (read back with tandem world --export, 8 boxes) keeps 2.25 m from the start and 1.25 m from every
# waypoint (201-211 failed).
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 16.2 m, 22 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 5/5,
# collision-free 5/5, 40 s to goal. Reference policy models/ppo_generality.pt under the global route (--route
# global), 5 trials: success 5/5, collision-free 5/5, 23 s to goal. The route planner's shortest route for the
# footprint: 17.0 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/clutter_diag_m135_zigzag.yaml; eval --method planner --map
# full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/clutter_diag_m135_zigzag.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_clutter_diag_m135_zigzag
class: clutter
description: "11 % clutter, start facing -135 deg, goal (-10, -10) via (-3, -5.5) and (-8, -5)"
duration_s: 90
start: {x: 0.0, y: 0.0, yaw_deg: -135.0}
waypoints: [[-3.0, -5.5], [-8.0, -5.0], [-10.0, -10.0]]
random_obstacles: {density: 0.11, seed: 212, region: [-12.5, -12.5, -1.5, -1.5], size: [1.0, 1.5], height: 1.0}
