# Relief: four steps of 12 cm up, a 1.2 m landing and four steps down, 4 m wide, with two boxes 2.5 m apart on the
# landing: the pair's bases abreast span 2.5 m (L + a base's width), so it crosses in single file, one robot a step
# above the other. Solvable: the full-map planner (kinematic, relief is no obstacle) reaches the goal collision-free
# in 5 of 5 trials (results/relief/planner/).
name: relief_stairs_between_boxes
class: relief
description: "4 steps of 12 cm up and down between two boxes 2.5 m apart on the landing"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[5.3, 0.0], [10.5, 0.0]]
relief:
  - {type: stairs, x: 3.5, y: 0.0, width: 4.0, steps: 4, rise: 0.12, run: 0.3}
  - {type: landing, x: 5.3, y: 0.0, size_x: 1.2, size_y: 4.0, height: 0.48}
  - {type: stairs, x: 5.9, y: 0.0, width: 4.0, steps: 4, rise: -0.12, run: 0.3, from: 0.48}
obstacles:
  - {x: 5.3, y: 2.0, size_x: 1.5, size_y: 1.5, height: 1.5}
  - {x: 5.3, y: -2.0, size_x: 1.5, size_y: 1.5, height: 1.5}
