# Class: single_file (probe; written on 2026-12-20 after the distillation runs of configs/generality_distill.yaml
# had started, never trained or selected on).
# Tests: a 1.8 m gap (narrower than the 2 m bar) in a 1 m-thick wall turned 20 deg from square to the approach
# (line at 110 deg through the gap centre (4.5, 0.3)), so the opening seen along the approach is 1.69 m; back and
# side walls close a pen around the start (the gap is the only way, checked by a flood fill with the gap plugged);
# goal (10, -0.5). The benchmark's single-file gaps are square to the approach.
# Solvable: scripted controller, 5 trials: success 5/5, collision-free 5/5, 27 s to goal; full-map planner
# baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2, collision-free 2/2, object path 9.8
# m.
# Check: tandem --config configs/generality.yaml eval --method scripted --scenario
# configs/probe_generality/single_file_1p8_turn20.yaml --trials 5 (seed 0); tandem --config configs/generality.yaml
# eval --method planner --map full --execution kinematic --samples 15000 --scenario
# configs/probe_generality/single_file_1p8_turn20.yaml --trials 2 (seed 0).
name: probe_gen_single_file_1p8_turn20
class: single_file
description: "1.8 m gap in a wall turned 20 deg, gap centre (4.5, 0.3), goal (10, -0.5)"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[10.00, -0.50]]
obstacles:
  - {x: 3.127, y: 4.073, size_x: 6.230, size_y: 1.000, height: 1.0, yaw_deg: 110.00}
  - {x: 5.982, y: -3.773, size_x: 6.868, size_y: 1.000, height: 1.0, yaw_deg: -70.00}
  - {x: -3.000, y: 0.000, size_x: 1.000, size_y: 14.000, height: 1.0}
  - {x: 0.000, y: 6.500, size_x: 7.000, size_y: 1.000, height: 1.0}
  - {x: 2.350, y: -6.500, size_x: 11.700, size_y: 1.000, height: 1.0}
