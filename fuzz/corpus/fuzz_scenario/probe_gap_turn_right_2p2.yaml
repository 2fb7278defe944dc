# A 2.2 m gap 3.5 m ahead, then a turn to the right past a box; the Boxes layout's turn, mirrored and narrower.
name: probe_gap_turn_right_2p2
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[3.5, 0.0], [7.5, -4.0]]
obstacles:
  - {x: 3.5, y: 1.85, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.5, y: -1.85, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 7.0, y: -0.6, size_x: 1.5, size_y: 1.5, height: 1.0}
