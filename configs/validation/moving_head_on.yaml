# Validation scenario for checkpoint selection (not a benchmark): two static boxes 5 m ahead bound a 3.7 m
# passage; behind it a box comes head-on along the route at 0.3 m/s, then steps aside to the right.
name: validation_moving_head_on
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[12.0, 0.5]]
obstacles:
  - {x: 5.0, y: 2.6, size_x: 1.2, size_y: 1.5, height: 1.0}
  - {x: 5.0, y: -2.6, size_x: 1.2, size_y: 1.5, height: 1.0}
moving_obstacles:
  - size_x: 1.0
    size_y: 1.0
    height: 1.0
    keyframes:
      - {t: 0.0, x: 13.0, y: 0.5}
      - {t: 15.0, x: 8.5, y: 0.5}
      - {t: 27.0, x: 8.5, y: -3.1}
