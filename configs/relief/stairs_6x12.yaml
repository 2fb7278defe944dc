# Relief: 6 steps of 12 cm up (30 cm treads), a 2 m landing 0.72 m high and 6 steps down, 4 m wide, between walls
# 1.7 m high. The pair crosses abreast. Solvable: the full-map planner (kinematic, relief is no obstacle) reaches the
# goal collision-free in 5 of 5 trials (results/relief/planner/).
name: relief_stairs_6x12
class: relief
description: "6 steps of 12 cm up, a 2 m landing, 6 down, 4 m wide, between walls"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[5.8, 0.0], [11.5, 0.0]]
relief:
  - {type: stairs, x: 3.0, y: 0.0, width: 4.0, steps: 6, rise: 0.12, run: 0.3}
  - {type: landing, x: 5.8, y: 0.0, size_x: 2.0, size_y: 4.0, height: 0.72}
  - {type: stairs, x: 6.8, y: 0.0, width: 4.0, steps: 6, rise: -0.12, run: 0.3, from: 0.72}
obstacles:
  - {x: 5.8, y: 2.75, size_x: 5.6, size_y: 1.5, height: 1.7}
  - {x: 5.8, y: -2.75, size_x: 5.6, size_y: 1.5, height: 1.7}
