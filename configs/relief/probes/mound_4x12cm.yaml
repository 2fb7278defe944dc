# Relief probe: a mound of four 12 cm steps on all four sides (30 cm treads, a 2.6 m square top 0.48 m high) on the
# straight route: no edge of it is a cliff. Solvable: the full-map planner (kinematic, relief is no obstacle)
# reaches the goal collision-free in 5 of 5 trials (results/relief/planner/).
name: relief_probe_mound_4x12cm
class: relief_probe
description: "a mound of four 12 cm steps on every side, on the route"
duration_s: 40
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[10.0, 0.0]]
relief:
  - {type: landing, x: 5.0, y: 0.0, size_x: 4.4, size_y: 4.4, height: 0.12}
  - {type: landing, x: 5.0, y: 0.0, size_x: 3.8, size_y: 3.8, height: 0.24}
  - {type: landing, x: 5.0, y: 0.0, size_x: 3.2, size_y: 3.2, height: 0.36}
  - {type: landing, x: 5.0, y: 0.0, size_x: 2.6, size_y: 2.6, height: 0.48}
