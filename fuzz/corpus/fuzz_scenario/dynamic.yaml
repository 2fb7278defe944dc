# Dynamic obstacle: the hardware experiment of Sec. V ("Dynamic obstacle", Fig. [fig:dyno]):
#   "two static boxes create a 2.5 m-wide corridor, while a third box, positioned 2.5 m further along, moves
#    from an initial (left) to a final (right) location. The system is commanded to traverse the corridor
#    and then proceed diagonally to the right." "The box is moved at a sufficiently low speed to allow
#    updates of the elevation maps, which occur at 5 Hz."
# Choices the paper leaves open (ours):
#   * Frame: the object frame starts at (0, 0) with yaw 0; both robots face +x and the bar lies along y.
#   * Boxes are 1.5 x 1.5 x 1.0 m (s_max x s_max x H_obs of the appendix table), axis-aligned; the static
#     pair is the Boxes benchmark's first row, centres (3, +-2.0).
#   * "2.5 m further" is measured face to face, as in boxes.yaml: the moving box's centre is at x = 7.0.
#   * Left/right are seen facing +x: the box goes from y = +3.0 at t = 0 to y = -1.0 at t = 30 s
#     (0.13 m/s, slow against the 5 Hz map updates), then stays there.
#   * The joystick commands become waypoints: the corridor's centre (3, 0), then 5.5 m at 45 deg to the
#     right, (3 + 5.5 cos 45, -5.5 sin 45) = (6.89, -3.89), as in the Boxes benchmark mirrored.
#   * 70 s, the simulation benchmarks' trial length; the bar length is the config's L (the 2 m hardware bar).
name: dynamic
description: "Hardware dynamic obstacle: 2.5 m corridor, then diagonally right past a box moving left-right"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[3.0, 0.0], [6.89, -3.89]]
obstacles:
  - {x: 3.0, y: 2.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.0, y: -2.0, size_x: 1.5, size_y: 1.5, height: 1.0}
moving_obstacles:
  - size_x: 1.5
    size_y: 1.5
    height: 1.0
    keyframes:
      - {t: 0.0, x: 7.0, y: 3.0}
      - {t: 30.0, x: 7.0, y: -1.0}
