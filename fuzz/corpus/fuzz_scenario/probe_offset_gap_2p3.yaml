# A 2.3 m gap whose centre lies 1.5 m to the left of the start; the goal 4 m past it, so the system must move
# sideways before it enters.
name: probe_offset_gap_2p3
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[7.5, 1.5]]
obstacles:
  - {x: 3.5, y: 3.4, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.5, y: -0.4, size_x: 1.5, size_y: 1.5, height: 1.0}
