# The hardware's dynamic scenario mirrored: the box moves right to left while the system turns left after the
# 2.5 m corridor.
name: probe_dynamic_from_right
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[3.0, 0.0], [6.89, 3.89]]
obstacles:
  - {x: 3.0, y: 2.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.0, y: -2.0, size_x: 1.5, size_y: 1.5, height: 1.0}
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.0, x: 7.0, y: -3.0}
      - {t: 30.0, x: 7.0, y: 1.0}
