# Class: dead_end (probe; written on 2026-12-20 after the distillation runs of configs/generality_distill.yaml had
# started, never trained or selected on).
# Tests: a V-shaped cul-de-sac of two boxes, apex (8, 0) on the line to the goal (16, 0), open toward the start: a
# short left arm to (5.5, 2.5) and a long right arm from (4.2, -3.8) that runs on through the apex to a 13 m wall
# at x = 11.5 (y -3..10). The left looks open but its way round is past the wall's +y end, 10 m off the line; the
# way round is on the right, hidden behind the long arm: below it and past the wall's -y end, 3 m off the line
# (about 20 m against 28 m for the left).
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 19.5 m (round the right; straight line 16 m), 30 s at the 0.8 m/s bound. For
# reference, scripted controller, 5 trials: success 0/5, collision-free 0/5 (it ends in the pocket).
# Check: tandem --config configs/generality.yaml eval --method scripted --scenario
# configs/probe_generality/dead_end_v_pocket_hidden_right.yaml --trials 5 (seed 0); tandem --config
# configs/generality.yaml eval --method planner --map full --execution kinematic --samples 15000 --scenario
# configs/probe_generality/dead_end_v_pocket_hidden_right.yaml --trials 2 (seed 0).
name: probe_gen_dead_end_v_pocket_hidden_right
class: dead_end
description: "V pocket, apex (8, 0); its long right arm runs on to a wall at x = 11.5 open at its -y end; goal (16, 0)"
duration_s: 110
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[16.00, 0.00]]
obstacles:
  - {x: 6.927, y: 1.073, size_x: 4.036, size_y: 1.000, height: 1.0, yaw_deg: 135.00}
  - {x: 7.850, y: -0.150, size_x: 10.324, size_y: 1.000, height: 1.0, yaw_deg: 45.00}
  - {x: 11.500, y: 3.500, size_x: 1.000, size_y: 13.000, height: 1.0}
