# Diagnostic of the turn symmetry (docs/results.md, "Goals by a wall"): the object starts 0.74 m short of a goal
# 0.6 m before an 8 m wall, single file (the bar along the approach, the front base 0.34 m from the wall).
name: probe_turn_wall_yaw90
class: goal_wall
description: "diagnostic: 0.74 m short of a goal before a wall, object yaw 90 deg"
duration_s: 20
start: {x: 8.66, y: 0.0, yaw_deg: 90}
waypoints: [[9.4, 0.0]]
obstacles:
  - {x: 10.5, y: 0.0, size_x: 1.0, size_y: 8.0, height: 1.0}
