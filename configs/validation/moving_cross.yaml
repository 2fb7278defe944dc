# Validation scenario for checkpoint selection (not a benchmark, never reported as a result): a 1.2 m box crosses
# the straight route from the right at 0.4 m/s, reaching it 5 m ahead at about t = 11 s, then goes on 5 m.
name: validation_moving_cross
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[10.0, 0.0]]
moving_obstacles:
  - size_x: 1.2
    size_y: 1.2
    height: 1.0
    keyframes:
      - {t: 0.0, x: 5.0, y: -4.4}
      - {t: 11.0, x: 5.0, y: 0.0}
      - {t: 23.5, x: 5.0, y: 5.0}
