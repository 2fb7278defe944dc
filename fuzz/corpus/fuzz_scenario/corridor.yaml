# Corridor: the paper's narrow-passage benchmark (Sec. IV):
#   "Two obstacles are placed 3 m ahead, forming a 2 m-wide corridor. A single waypoint is positioned 7 m in
#    front of the initial configuration."
#   "RL methods are evaluated over 100 trials of 70 s each."
# Choices the paper leaves open (ours):
#   * Frame: the object frame starts at (0, 0) with yaw 0; both robots face +x and the bar lies along y.
#   * Boxes are 1.5 x 1.5 x 1.0 m (s_max x s_max x H_obs of the appendix table), axis-aligned.
#   * "3 m ahead" is the x of the box centres; the 2 m width is the inner gap, so the centres sit at
#     y = +-(1.0 + 0.75) = +-1.75.
#   * The waypoint is straight ahead on the corridor's axis: (7, 0).
#   * The bar length is the config's L (2.0 m), as wide as the corridor; no override.
name: corridor
description: "Paper benchmark Corridor: a 2.0 m-wide corridor, goal 7 m straight ahead"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[7.0, 0.0]]
obstacles:
  - {x: 3.0, y: 1.75, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.0, y: -1.75, size_x: 1.5, size_y: 1.5, height: 1.0}
