# Corridor 2.0 m: one of the hardware corridors (Sec. V, "Corridors"):
#   "We further evaluate the policy by commanding the system to traverse corridors of decreasing width:
#    3.0 m, 2.5 m, and 2.0 m, the latter corresponding to the minimum width successfully crossed in
#    simulation. The corridor is defined by the two boxes in the first row of Fig. [fig:boxes_wp]a, with the
#    system commanded to move straight forward."
# Choices the paper leaves open (ours):
#   * Frame: the object frame starts at (0, 0) with yaw 0; both robots face +x and the bar lies along y.
#   * Boxes are 1.5 x 1.5 x 1.0 m (s_max x s_max x H_obs of the appendix table), axis-aligned, with centres
#     3 m ahead as in the Boxes benchmark's first row; the width is the inner gap, so the centres sit at
#     y = +-(2.0 / 2 + 0.75) = +-1.75.
#   * "Straight forward" (joystick on hardware) becomes one waypoint at (7, 0), as in the Corridor benchmark.
#   * 70 s, the simulation benchmarks' trial length; the bar length is the config's L (the 2 m hardware bar).
name: corridor_2p0
description: "Hardware corridor, 2.0 m inner gap, goal 7 m straight ahead"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[7.0, 0.0]]
obstacles:
  - {x: 3.0, y: 1.75, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.0, y: -1.75, size_x: 1.5, size_y: 1.5, height: 1.0}
