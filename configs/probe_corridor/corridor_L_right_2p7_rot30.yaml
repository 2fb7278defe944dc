# Class: corridor_shape (probe; written after the elbow fine-tunes of configs/generality.yaml began, never trained
# or selected on). Walls of 1 m boxes along a centre line, mitred at the bends.
# Tests: an L corridor 2.7 m wide, the whole scene turned 30 deg: 9 m ahead, a 90 deg right bend, 7.5 m to the goal.
# Solvable: scripted controller, 5 trials (seed 0): success 5/5, collision-free 5/5, 37 s to goal.
# Check: tandem eval --method scripted --scenario configs/probe_corridor/corridor_L_right_2p7_rot30.yaml --trials 5
name: probe_corridor_L_right_2p7_rot30
class: corridor_shape
description: "2.7 m L corridor turned 30 deg: a right bend 9 m out, 7.5 m on"
duration_s: 100
start: {x: 0.00, y: 0.00, yaw_deg: 30.0}
waypoints: [[7.79, 4.50], [11.54, -2.00]]
obstacles:
  - {x: 4.856, y: 4.940, size_x: 9.350, size_y: 1.00, height: 1.0, yaw_deg: 30.00}
  - {x: 11.059, y: 2.545, size_x: 11.350, size_y: 1.00, height: 1.0, yaw_deg: -60.00}
  - {x: 5.104, y: 0.810, size_x: 5.650, size_y: 1.00, height: 1.0, yaw_deg: 30.00}
  - {x: 8.780, y: -0.907, size_x: 7.650, size_y: 1.00, height: 1.0, yaw_deg: -60.00}
