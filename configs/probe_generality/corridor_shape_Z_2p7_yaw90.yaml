# Class: corridor_shape (probe; written on 2026-12-20 after the distillation runs of
# configs/generality_distill.yaml had started, never trained or selected on).
# Tests: a Z corridor 2.7 m wide, start facing +y: a short first leg (walls from y = 2, a left bend at (0, 5.5)), a
# long middle leg of 7.5 m along -x, a right bend at (-7.5, 5.5), 6 m along +y to the goal (-7.5, 11.5); walls of 1
# m boxes along the centre line, mitred at the bends, open only at the two ends (the benchmark's S runs along +x
# with legs of 7, 6 and 6 m).
# Solvable: scripted controller, 5 trials: success 5/5, collision-free 5/5, 47 s to goal; full-map planner
# baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2, collision-free 2/2, object path 18.1
# m.
# Check: tandem --config configs/generality.yaml eval --method scripted --scenario
# configs/probe_generality/corridor_shape_Z_2p7_yaw90.yaml --trials 5 (seed 0); tandem --config
# configs/generality.yaml eval --method planner --map full --execution kinematic --samples 15000 --scenario
# configs/probe_generality/corridor_shape_Z_2p7_yaw90.yaml --trials 2 (seed 0).
name: probe_gen_corridor_shape_Z_2p7_yaw90
class: corridor_shape
description: "2.7 m Z corridor facing +y: left bend at (0, 5.5), right bend at (-7.5, 5.5), goal (-7.5, 11.5)"
duration_s: 110
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[0.00, 5.50], [-7.50, 5.50], [-7.50, 11.50]]
obstacles:
  - {x: -1.850, y: 3.075, size_x: 2.150, size_y: 1.000, height: 1.0, yaw_deg: 90.00}
  - {x: -5.600, y: 3.650, size_x: 8.500, size_y: 1.000, height: 1.0, yaw_deg: 180.00}
  - {x: -9.350, y: 8.325, size_x: 10.350, size_y: 1.000, height: 1.0, yaw_deg: 90.00}
  - {x: 1.850, y: 4.925, size_x: 5.850, size_y: 1.000, height: 1.0, yaw_deg: 90.00}
  - {x: -1.900, y: 7.350, size_x: 8.500, size_y: 1.000, height: 1.0, yaw_deg: 180.00}
  - {x: -5.650, y: 10.175, size_x: 6.650, size_y: 1.000, height: 1.0, yaw_deg: 90.00}
