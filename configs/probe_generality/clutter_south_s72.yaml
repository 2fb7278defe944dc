# Class: clutter (probe; written on 2026-12-20 after the distillation runs of configs/generality_distill.yaml had
# started, never trained or selected on).
# Tests: 14 % random clutter toward -y (start facing -y), goal 13 m away at (1.5, -13) via (-1.5, -6.5); the draw
# walls the goal's approach from the north, so the way is round the west of a cluster (shortest route 17.5 m on a
# 13.8 m waypoint route). Seed 72: the first seed from 71 on whose draw keeps every box 2.25 m from the start and
# 1.25 m from every waypoint (checked box for box with tandem world --export).
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 16.6 m, 25 s at the 0.8 m/s bound. For reference, scripted controller, 5 trials:
# success 0/5, collision-free 0/5 (it stalls against the cluster north of the goal).
# Check: tandem --config configs/generality.yaml eval --method scripted --scenario
# configs/probe_generality/clutter_south_s72.yaml --trials 5 (seed 0); tandem --config configs/generality.yaml eval
# --method planner --map full --execution kinematic --samples 15000 --scenario
# configs/probe_generality/clutter_south_s72.yaml --trials 2 (seed 0).
name: probe_gen_clutter_south_s72
class: clutter
description: "14 % clutter, seed 72, start facing -y, goal 13 m along -y via (-1.5, -6.5)"
duration_s: 85
start: {x: 0.0, y: 0.0, yaw_deg: -90.0}
waypoints: [[-1.50, -6.50], [1.50, -13.00]]
random_obstacles: {density: 0.14, seed: 72, region: [-6.0, -15.0, 6.0, -2.0], size: [1.0, 1.5], height: 1.0}
