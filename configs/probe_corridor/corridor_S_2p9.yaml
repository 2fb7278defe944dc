# Class: corridor_shape (probe; written after the elbow fine-tunes of configs/generality.yaml began, never trained
# or selected on). Walls of 1 m boxes along a centre line, mitred at the bends.
# Tests: an S corridor 2.9 m wide, right bend then left bend 5 m apart (the benchmark S bends left first).
# Solvable: scripted controller, 5 trials (seed 0): success 5/5, collision-free 5/5, 37 s to goal.
# Check: tandem eval --method scripted --scenario configs/probe_corridor/corridor_S_2p9.yaml --trials 5
name: probe_corridor_S_2p9
class: corridor_shape
description: "2.9 m S corridor: right bend at (7, 0), left bend at (7, -5), goal (12, -5)"
duration_s: 110
start: {x: 0.00, y: 0.00, yaw_deg: 0.0}
waypoints: [[7.00, 0.00], [7.00, -5.00], [12.00, -5.00]]
obstacles:
  - {x: 5.725, y: 1.950, size_x: 7.450, size_y: 1.00, height: 1.0, yaw_deg: -0.00}
  - {x: 8.950, y: -0.550, size_x: 6.000, size_y: 1.00, height: 1.0, yaw_deg: -90.00}
  - {x: 10.725, y: -3.050, size_x: 4.550, size_y: 1.00, height: 1.0, yaw_deg: 0.00}
  - {x: 3.775, y: -1.950, size_x: 3.550, size_y: 1.00, height: 1.0, yaw_deg: 0.00}
  - {x: 5.050, y: -4.450, size_x: 6.000, size_y: 1.00, height: 1.0, yaw_deg: -90.00}
  - {x: 8.775, y: -6.950, size_x: 8.450, size_y: 1.00, height: 1.0, yaw_deg: -0.00}
