# Class: clutter (probe; written on 2026-12-20 after the distillation runs of configs/generality_distill.yaml had
# started, never trained or selected on).
# Tests: 12 % random clutter up-left (start facing 135 deg, the region x -12.5..1.5, y 2..12), goal (-9.5, 9) via
# (-3.5, 6), 13.9 m. Seed 83: the first seed tried; its draw keeps every box 2.25 m from the start and 1.25 m from
# every waypoint (checked box for box with tandem world --export).
# Solvable: scripted controller, 5 trials: success 5/5, collision-free 5/5, 33 s to goal; full-map planner
# baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2, collision-free 2/2, object path 13.4
# m.
# Check: tandem --config configs/generality.yaml eval --method scripted --scenario
# configs/probe_generality/clutter_northwest_s83.yaml --trials 5 (seed 0); tandem --config configs/generality.yaml
# eval --method planner --map full --execution kinematic --samples 15000 --scenario
# configs/probe_generality/clutter_northwest_s83.yaml --trials 2 (seed 0).
name: probe_gen_clutter_northwest_s83
class: clutter
description: "12 % clutter, seed 83, start facing 135 deg, goal (-9.5, 9) via (-3.5, 6)"
duration_s: 85
start: {x: 0.0, y: 0.0, yaw_deg: 135.0}
waypoints: [[-3.50, 6.00], [-9.50, 9.00]]
random_obstacles: {density: 0.12, seed: 83, region: [-12.5, 2.0, 1.5, 12.0], size: [1.0, 1.5], height: 1.0}
