# Class: gate_chain (probe; written on 2026-12-20 after the distillation runs of configs/generality_distill.yaml
# had started, never trained or selected on).
# Tests: three walls 3 m apart (x = 3.5, 6.5, 9.5; 2 m free between them) whose openings narrow, 2.8, 2.5, 2.3 m,
# and drift left by growing steps, y = 0.4, 1.4, 2.6 (+1.0 then +1.2 m); the last is narrower than the pair
# abreast; side walls and a back wall close the start's side (checked by a flood fill with the first and the last
# opening plugged); goal (13.5, 3).
# Solvable: scripted controller, 5 trials: success 5/5, collision-free 5/5, 33 s to goal; full-map planner
# baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2, collision-free 2/2, object path 14.0
# m.
# Check: tandem --config configs/generality.yaml eval --method scripted --scenario
# configs/probe_generality/gate_chain_three_narrowing_drift.yaml --trials 5 (seed 0); tandem --config
# configs/generality.yaml eval --method planner --map full --execution kinematic --samples 15000 --scenario
# configs/probe_generality/gate_chain_three_narrowing_drift.yaml --trials 2 (seed 0).
name: probe_gen_gate_chain_three_narrowing_drift
class: gate_chain
description: "walls at x = 3.5, 6.5, 9.5 with openings 2.8, 2.5, 2.3 m at y = 0.4, 1.4, 2.6; goal (13.5, 3)"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[13.50, 3.00]]
obstacles:
  - {x: 3.500, y: 4.650, size_x: 1.000, size_y: 5.700, height: 1.0}
  - {x: 3.500, y: -3.750, size_x: 1.000, size_y: 5.500, height: 1.0}
  - {x: 6.500, y: 5.075, size_x: 1.000, size_y: 4.850, height: 1.0}
  - {x: 6.500, y: -3.175, size_x: 1.000, size_y: 6.650, height: 1.0}
  - {x: 9.500, y: 5.625, size_x: 1.000, size_y: 3.750, height: 1.0}
  - {x: 9.500, y: -2.525, size_x: 1.000, size_y: 7.950, height: 1.0}
  - {x: 3.250, y: 8.000, size_x: 13.500, size_y: 1.000, height: 1.0}
  - {x: 3.250, y: -7.000, size_x: 13.500, size_y: 1.000, height: 1.0}
  - {x: -3.000, y: 0.500, size_x: 1.000, size_y: 16.000, height: 1.0}
