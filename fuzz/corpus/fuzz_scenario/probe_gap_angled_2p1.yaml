# A 2.1 m gap whose gate line is turned 30 deg from the approach; the goal straight ahead, 8 m away.
name: probe_gap_angled_2p1
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[8.0, 0.0]]
obstacles:
  - {x: 2.60, y: 1.559, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: 120.0}
  - {x: 4.40, y: -1.559, size_x: 1.5, size_y: 1.0, height: 1.0, yaw_deg: 120.0}
