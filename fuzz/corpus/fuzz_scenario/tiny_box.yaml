name: hostile
duration_s: 10
start: {x: 0, y: 0}
waypoints: [[5, 0]]
obstacles:
  - {x: 5, y: 5, size_x: 1e-300, size_y: 1, height: 1e-300}
