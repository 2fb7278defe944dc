# Relief probe (not a floor scenario of the issue): configs/relief/staircase_turn.yaml mirrored about the start's
# heading, the turn on the landing to the right. Solvable: the full-map planner (kinematic, relief no obstacle)
# reaches the goal collision-free in 3 of 5 trials (results/relief/planner/).
name: relief_probe_staircase_turn_right
class: relief_probe
description: "2 x 5 steps of 12 cm with a 90 deg right turn on a 4 x 4 m landing (the floor scene mirrored)"
duration_s: 90
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[6.5, -0.5], [6.5, -5.8]]
relief:
  - {type: stairs, x: 3.0, y: 0.0, width: 3.0, steps: 5, rise: 0.12, run: 0.3}
  - {type: landing, x: 6.5, y: -0.5, size_x: 4.0, size_y: 4.0, height: 0.6}
  - {type: stairs, x: 6.5, y: -2.5, yaw_deg: -90, width: 4.0, steps: 5, rise: 0.12, run: 0.3, from: 0.6}
  - {type: landing, x: 6.5, y: -5.5, size_x: 4.0, size_y: 3.0, height: 1.2}
obstacles:
  - {x: 5.75, y: 2.25, size_x: 5.5, size_y: 1.5, height: 2.2}    # north of the flight and the landing
  - {x: 3.75, y: -2.25, size_x: 1.5, size_y: 1.5, height: 2.2}   # south of the first flight
  - {x: 9.25, y: -2.75, size_x: 1.5, size_y: 11.5, height: 2.2}  # east of the landing and the second flight
  - {x: 3.75, y: -5.5, size_x: 1.5, size_y: 4.5, height: 2.2}    # west of the second flight and the top
  - {x: 6.5, y: -7.75, size_x: 4.0, size_y: 1.5, height: 2.2}    # south of the top landing
