# Class: corridor_shape (probe; written after the elbow fine-tunes of configs/generality.yaml began, never trained
# or selected on). Walls of 1 m boxes along a centre line, mitred at the bends.
# Tests: a U-turn corridor 3.0 m wide: two left bends 4.2 m apart, the goal 4.2 m beside the start behind a 1.2 m wall.
# Solvable: scripted controller, 5 trials (seed 0): success 5/5, collision-free 5/5, 40 s to goal.
# Check: tandem eval --method scripted --scenario configs/probe_corridor/corridor_U_3p0.yaml --trials 5
name: probe_corridor_U_3p0
class: corridor_shape
description: "3.0 m U corridor: out 8 m, a left U-turn over 4.2 m, back to (2, 4.2)"
duration_s: 120
start: {x: 0.00, y: 0.00, yaw_deg: 0.0}
waypoints: [[8.00, 0.00], [8.00, 4.20], [2.00, 4.20]]
obstacles:
  - {x: 4.250, y: 2.000, size_x: 4.500, size_y: 1.00, height: 1.0, yaw_deg: 0.00}
  - {x: 6.000, y: 2.100, size_x: 1.200, size_y: 1.00, height: 1.0, yaw_deg: 90.00}
  - {x: 3.750, y: 2.200, size_x: 5.500, size_y: 1.00, height: 1.0, yaw_deg: 180.00}
  - {x: 6.250, y: -2.000, size_x: 8.500, size_y: 1.00, height: 1.0, yaw_deg: 0.00}
  - {x: 10.000, y: 2.100, size_x: 9.200, size_y: 1.00, height: 1.0, yaw_deg: 90.00}
  - {x: 5.750, y: 6.200, size_x: 9.500, size_y: 1.00, height: 1.0, yaw_deg: 180.00}
