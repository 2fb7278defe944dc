name: hostile
duration_s: 1e-9
start: {x: 0, y: 0}
waypoints: [[5, 0]]
