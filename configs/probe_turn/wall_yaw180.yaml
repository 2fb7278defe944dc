# Diagnostic of the turn symmetry (docs/results.md, "Goals by a wall"): the object starts 0.74 m short of a goal
# 0.6 m before an 8 m wall, abreast, the object frame's x-axis away from the wall: the yaw-0 task turned by pi, up to the robots' headings.
name: probe_turn_wall_yaw180
class: goal_wall
description: "diagnostic: 0.74 m short of a goal before a wall, object yaw 180 deg"
duration_s: 20
start: {x: 8.66, y: 0.0, yaw_deg: 180}
waypoints: [[9.4, 0.0]]
obstacles:
  - {x: 10.5, y: 0.0, size_x: 1.0, size_y: 8.0, height: 1.0}
