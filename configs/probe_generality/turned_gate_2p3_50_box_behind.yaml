# Class: turned_gate (probe; written on 2026-12-20 after the distillation runs of configs/generality_distill.yaml
# had started, never trained or selected on).
# Tests: a 2.3 m gate at (4.5, 0) turned 50 deg from square (line at 140 deg; 1.5 x 1.0 m jambs, wings on the line,
# a pen around the start, so the gate is the only way; checked by a flood fill with the gate plugged): the opening
# seen along the approach is 1.48 m. A 1.2 m box (turned with the gate) stands 1.5 m behind the gate's back face,
# 1.2 m off the gate's centre toward its far (lower-right) jamb, on the straight line from the gate to the goal
# (11, 2): after the gate the pair must go round it.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 12.0 m, 20 s at the 0.8 m/s bound. For reference, scripted controller, 5 trials:
# success 0/5, collision-free 0/5 (it stalls in the gate against the box; without the box it passes 5/5).
# Check: tandem --config configs/generality.yaml eval --method scripted --scenario
# configs/probe_generality/turned_gate_2p3_50_box_behind.yaml --trials 5 (seed 0); tandem --config
# configs/generality.yaml eval --method planner --map full --execution kinematic --samples 15000 --scenario
# configs/probe_generality/turned_gate_2p3_50_box_behind.yaml --trials 2 (seed 0).
name: probe_gen_turned_gate_2p3_50_box_behind
class: turned_gate
description: "2.3 m gate turned 50 deg at (4.5, 0), a 1.2 m box 1.5 m behind it at (7.09, 1.22); goal (11, 2)"
duration_s: 75
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[11.00, 2.00]]
obstacles:
  - {x: 3.045, y: 1.221, size_x: 1.500, size_y: 1.000, height: 1.0, yaw_deg: 140.00}
  - {x: 5.955, y: -1.221, size_x: 1.500, size_y: 1.000, height: 1.0, yaw_deg: 140.00}
  - {x: -0.495, y: 4.191, size_x: 7.741, size_y: 1.000, height: 1.0, yaw_deg: 140.00}
  - {x: 8.349, y: -3.230, size_x: 4.750, size_y: 1.000, height: 1.0, yaw_deg: -40.00}
  - {x: -3.000, y: 0.000, size_x: 1.000, size_y: 13.800, height: 1.0}
  - {x: 3.650, y: -5.250, size_x: 14.300, size_y: 1.000, height: 1.0}
  - {x: 7.091, y: 1.220, size_x: 1.200, size_y: 1.200, height: 1.0, yaw_deg: 140.00}
