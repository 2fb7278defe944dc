# Relief probe (not a floor scenario of the issue): one 12 cm step up onto a 4 x 8 m landing and down again, across
# the straight route, nothing else. A step below terrain.relief.max_step is no obstacle: the height map shows it,
# the distance field does not. Solvable: the full-map planner (kinematic, relief is no obstacle) reaches the goal
# collision-free in 5 of 5 trials (results/relief/planner/).
name: relief_probe_step_12cm
class: relief_probe
description: "one 12 cm step onto a 4 x 8 m landing and down, across the route"
duration_s: 40
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[10.0, 0.0]]
relief:
  - {type: landing, x: 5.0, y: 0.0, size_x: 4.0, size_y: 8.0, height: 0.12}
