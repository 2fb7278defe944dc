# Relief probe: configs/relief/stairs_6x12.yaml without its walls (6 steps of 12 cm up, a 2 m landing 0.72 m high,
# 6 down, 4 m wide): the flight's sides are cliffs, free floor beside them. Solvable: the full-map planner
# (kinematic, relief is no obstacle) reaches the goal collision-free in 5 of 5 trials (results/relief/planner/).
name: relief_probe_stairs_open_6x12cm
class: relief_probe
description: "6 steps of 12 cm up, a 2 m landing, 6 down, 4 m wide, no walls"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[5.8, 0.0], [11.5, 0.0]]
relief:
  - {type: stairs, x: 3.0, y: 0.0, width: 4.0, steps: 6, rise: 0.12, run: 0.3}
  - {type: landing, x: 5.8, y: 0.0, size_x: 2.0, size_y: 4.0, height: 0.72}
  - {type: stairs, x: 6.8, y: 0.0, width: 4.0, steps: 6, rise: -0.12, run: 0.3, from: 0.72}
