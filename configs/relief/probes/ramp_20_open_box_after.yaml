# Relief probe (not a floor scenario of the issue): a 20 deg ramp up to a 0.6 m platform and down, 3 m wide, no
# walls (its long sides are cliffs), approached at 25 deg off its axis, and a box past its far foot that the route
# must bend around. Solvable: the full-map planner (kinematic, relief no obstacle) reaches the goal collision-free
# in 5 of 5 trials (results/relief/planner/).
name: relief_probe_ramp_20_open_box_after
class: relief_probe
description: "20 deg ramp to a 0.6 m platform, 3 m wide, open sides, approached at an angle, a box after it"
duration_s: 60
start: {x: 0.0, y: -1.5, yaw_deg: 25.0}
waypoints: [[5.65, 0.0], [12.5, 1.5]]
relief:
  - {type: ramp, x: 3.0, y: 0.0, length: 1.648, width: 3.0, from: 0.0, to: 0.6}
  - {type: landing, x: 5.648, y: 0.0, size_x: 2.0, size_y: 3.0, height: 0.6}
  - {type: ramp, x: 6.648, y: 0.0, length: 1.648, width: 3.0, from: 0.6, to: 0.0}
obstacles:
  - {x: 10.0, y: 0.0, size_x: 1.0, size_y: 1.5, height: 1.0}
