# Boxes mirrored about the x-axis (ours, not in the paper): the same corridor, then the diagonal corridor and
# the goal to the right (-45 deg) instead of the left. A generalization check of left/right symmetry: the
# policy's inputs and the system are symmetric under this reflection (agent 1 and agent 2 swap sides), so a
# policy that does Boxes should do this too.
name: boxes_mirror
description: "Boxes mirrored about x: the second waypoint at -45 deg"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[3.0, 0.0], [6.89, -3.89]]
obstacles:
  - {x: 3.0, y: 2.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 3.0, y: -2.0, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 7.0, y: -1.0, size_x: 1.5, size_y: 1.5, height: 1.0}
