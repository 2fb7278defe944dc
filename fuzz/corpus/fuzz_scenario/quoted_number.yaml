name: hostile
duration_s: "10"
start: {x: 0, y: 0}
waypoints: [[5, 0]]
