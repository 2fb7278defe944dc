# Relief: a staircase of 2 x 5 steps of 12 cm with a 90 deg turn on its landing. Five steps up along +x (3 m wide),
# a 4 x 4 m landing at 0.6 m, five steps up along +y (4 m wide) to a top landing at 1.2 m where the goal is; walls
# 2.2 m high along every open edge. The pair crosses abreast and turns on the landing. Solvable: the full-map planner
# (kinematic, relief is no obstacle) reaches the goal collision-free in 5 of 5 trials (results/relief/planner/).
name: relief_staircase_turn
class: relief
description: "2 x 5 steps of 12 cm with a 90 deg left turn on a 4 x 4 m landing"
duration_s: 90
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[6.5, 0.5], [6.5, 5.8]]
relief:
  - {type: stairs, x: 3.0, y: 0.0, width: 3.0, steps: 5, rise: 0.12, run: 0.3}
  - {type: landing, x: 6.5, y: 0.5, size_x: 4.0, size_y: 4.0, height: 0.6}
  - {type: stairs, x: 6.5, y: 2.5, yaw_deg: 90, width: 4.0, steps: 5, rise: 0.12, run: 0.3, from: 0.6}
  - {type: landing, x: 6.5, y: 5.5, size_x: 4.0, size_y: 3.0, height: 1.2}
obstacles:
  - {x: 5.75, y: -2.25, size_x: 5.5, size_y: 1.5, height: 2.2}   # south of the flight and the landing
  - {x: 3.75, y: 2.25, size_x: 1.5, size_y: 1.5, height: 2.2}    # north of the first flight
  - {x: 9.25, y: 2.75, size_x: 1.5, size_y: 11.5, height: 2.2}   # east of the landing and the second flight
  - {x: 3.75, y: 5.5, size_x: 1.5, size_y: 4.5, height: 2.2}     # west of the second flight and the top
  - {x: 6.5, y: 7.75, size_x: 4.0, size_y: 1.5, height: 2.2}     # north of the top landing
