# Validation scenario for checkpoint selection (not a benchmark, never reported as a result): a 2.4 m gap
# centred 0.5 m to the left, then a turn of about 37 deg to the right past a third box that blocks the straight
# continuation. A dev-set member of the benchmark's family with its own geometry.
name: validation_gap_2p4_turn
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[3.5, 0.5], [7.5, -2.5]]
obstacles:
  - {x: 3.5, y: 2.45, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.5, y: -1.45, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 7.5, y: 0.5, size_x: 1.5, size_y: 1.5, height: 1.0}
