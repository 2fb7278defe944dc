# Boxes: the paper's cluttered benchmark (Sec. IV, "We evaluate all methods on three experiments"):
#   "Two obstacles are placed 3 m ahead of the initial configuration, forming a 2.5 m-wide corridor. A third
#    obstacle, placed 2.5 m further, forms a second corridor. Two waypoints are defined: the first between
#    the initial pair of obstacles, and the second 5.5 m away at a 45 deg angle."
#   "RL methods are evaluated over 100 trials of 70 s each."
# Choices the paper leaves open (ours):
#   * Frame: the object frame starts at (0, 0) with yaw 0; both robots face +x and the bar lies along y.
#   * Boxes are 1.5 x 1.5 x 1.0 m (s_max x s_max x H_obs of the appendix table), axis-aligned.
#   * "3 m ahead" is the x of the first row's box centres; the 2.5 m corridor is the inner gap between them,
#     so the centres sit at y = +-(1.25 + 0.75) = +-2.0.
#   * "2.5 m further" is measured from the first row's far face (x = 3.75) to the third box's near face
#     (x = 6.25): centre x = 7.0. The paper states no y for it: we take y = 1.0,
#     so that this box and the (3, 2) box bound a diagonal corridor toward the second waypoint.
#   * The first waypoint is the corridor's centre (3, 0); "45 deg" is to the left (+y): the second waypoint is
#     (3 + 5.5 cos 45, 5.5 sin 45) = (6.89, 3.89).
#   * The bar length is the config's L (2.0 m); no override.
name: boxes
description: "Paper benchmark Boxes: 2.5 m corridor, then a diagonal corridor to a waypoint at 45 deg"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[3.0, 0.0], [6.89, 3.89]]
obstacles:
  - {x: 3.0, y: 2.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.0, y: -2.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 7.0, y: 1.0, size_x: 1.5, size_y: 1.5, height: 1.0}
