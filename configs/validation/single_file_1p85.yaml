# Validation scenario for checkpoint selection (not a benchmark): a 1.85 m gap, narrower than the pair abreast, in
# a 14 m wall 5 m ahead, y in [-0.5, 1.35]; the goal beyond it.
name: validation_single_file_1p85
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[10.0, 0.5]]
obstacles:
  - {x: 5.0, y: 4.675, size_x: 1.0, size_y: 6.65, height: 1.0}
  - {x: 5.0, y: -3.75, size_x: 1.0, size_y: 6.5, height: 1.0}
