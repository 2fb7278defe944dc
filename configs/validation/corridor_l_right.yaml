# Validation scenario for checkpoint selection (not a benchmark, never reported as a result): an L corridor 2.7 m
# wide of long walls, 6 m along +x, a right bend, 6 m along -y.
name: validation_corridor_l_right
duration_s: 90
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[7.5, 0.0], [7.5, -6.5]]
obstacles:
  - {x: 4.5, y: 1.85, size_x: 9.0, size_y: 1.0, height: 1.0}
  - {x: 9.35, y: -2.5, size_x: 1.0, size_y: 9.7, height: 1.0}
  - {x: 3.4, y: -1.85, size_x: 4.8, size_y: 1.0, height: 1.0}
  - {x: 5.65, y: -5.0, size_x: 1.0, size_y: 5.3, height: 1.0}
