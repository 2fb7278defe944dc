# Empty: the paper's obstacle-free benchmark (Sec. IV):
#   "Identical waypoint configuration as above [Boxes], but without obstacles."
#   "RL methods are evaluated over 100 trials of 70 s each."
# Choices the paper leaves open (ours), as in boxes.yaml:
#   * Frame: the object frame starts at (0, 0) with yaw 0; both robots face +x and the bar lies along y.
#   * Waypoints (3, 0) and (3 + 5.5 cos 45, 5.5 sin 45) = (6.89, 3.89), the 45 deg turn being to the left.
#   * The bar length is the config's L (2.0 m); no override.
name: empty
description: "nul\0 inside"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[3.0, 0.0], [6.89, 3.89]]
obstacles: []
