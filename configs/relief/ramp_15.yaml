# Relief (issue: the paper's future work): a 15 deg ramp up to a 3 m platform 0.5 m high and a 15 deg ramp down,
# 4 m wide, between walls 1.5 m high (the platform's edges are cliffs the walls keep the pair from). The pair crosses
# abreast (2.5 m wide across its bases). Solvable: the full-map planner (`tandem eval --method planner`, kinematic,
# relief is no obstacle) reaches the goal collision-free in 5 of 5 trials (results/relief/planner/).
name: relief_ramp_15
class: relief
description: "15 deg ramp to a 0.5 m platform and down, 4 m wide, between walls"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[6.4, 0.0], [12.5, 0.0]]
relief:
  - {type: ramp, x: 3.0, y: 0.0, length: 1.866, width: 4.0, from: 0.0, to: 0.5}
  - {type: landing, x: 6.366, y: 0.0, size_x: 3.0, size_y: 4.0, height: 0.5}
  - {type: ramp, x: 7.866, y: 0.0, length: 1.866, width: 4.0, from: 0.5, to: 0.0}
obstacles:
  - {x: 6.366, y: 2.75, size_x: 6.732, size_y: 1.5, height: 1.5}
  - {x: 6.366, y: -2.75, size_x: 6.732, size_y: 1.5, height: 1.5}
