# Class: corridor_shape (probe; written after the elbow fine-tunes of configs/generality.yaml began, never trained
# or selected on). Walls of 1 m boxes along a centre line, mitred at the bends.
# Tests: a 2.6 m corridor with a 60 deg left bend (training elbows bend 90 deg).
# Solvable: scripted controller, 5 trials (seed 0): success 5/5, collision-free 5/5, 31 s to goal.
# Check: tandem eval --method scripted --scenario configs/probe_corridor/corridor_bend60_2p6.yaml --trials 5
name: probe_corridor_bend60_2p6
class: corridor_shape
description: "2.6 m corridor with a 60 deg left bend at (8, 0)"
duration_s: 100
start: {x: 0.00, y: 0.00, yaw_deg: 0.0}
waypoints: [[8.00, 0.00], [11.00, 5.20]]
obstacles:
  - {x: 4.625, y: 1.800, size_x: 5.249, size_y: 1.00, height: 1.0, yaw_deg: 0.00}
  - {x: 8.379, y: 4.256, size_x: 6.249, size_y: 1.00, height: 1.0, yaw_deg: 60.00}
  - {x: 5.875, y: -1.800, size_x: 7.751, size_y: 1.00, height: 1.0, yaw_deg: 0.00}
  - {x: 10.871, y: 1.373, size_x: 8.751, size_y: 1.00, height: 1.0, yaw_deg: 60.00}
