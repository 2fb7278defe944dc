# Validation scenario for checkpoint selection (not a benchmark, never reported as a result): two 2.3 m gaps
# in a row, the second offset 1 m to the left of the first. A dev-set member of the benchmark's family with
# its own geometry.
name: validation_two_gaps
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[10.0, 1.0]]
obstacles:
  - {x: 3.0, y: 1.9, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.0, y: -1.9, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 6.5, y: 2.9, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 6.5, y: -0.9, size_x: 1.5, size_y: 1.5, height: 1.0}
