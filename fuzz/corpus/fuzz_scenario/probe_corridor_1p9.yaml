# The Corridor layout with a 1.9 m gap: 0.1 m narrower than the paper's narrowest, the bar is 2.0 m long.
name: probe_corridor_1p9
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[7.0, 0.0]]
obstacles:
  - {x: 3.0, y: 1.7, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.0, y: -1.7, size_x: 1.5, size_y: 1.5, height: 1.0}
