# Random: an example of random_obstacles (ours; not one of the paper's scenarios). It scatters boxes like
# the training curriculum (Sec. III-B: "randomly placed obstacles ... boxes of height H_obs, while width and
# length are in the range [s_min, s_max]"), here at density 0.05, half the paper's D_max = 0.1.
# Choices (ours):
#   * Frame: the object frame starts at (0, 0) with yaw 0; both robots face +x and the bar lies along y.
#   * Boxes over [4, 16] x [-6, 6] m, sides in [1.0, 1.5] m (s_min, s_max), 1.0 m high (H_obs), seed 3.
#     The loader keeps every box 1.5 m from the start and 0.75 m (d_s,wp) from every waypoint.
#   * Waypoints (10, 0) inside the clutter and the goal (18, 0) beyond it; 70 s as the benchmarks.
name: random
description: "Example of random obstacles: density 0.05 over a 12 x 12 m region, seed 3"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[10.0, 0.0], [18.0, 0.0]]
random_obstacles:
  density: 0.05
  seed: 3
  region: [4.0, -6.0, 16.0, 6.0]
  size: [1.0, 1.5]
  height: 1.0
