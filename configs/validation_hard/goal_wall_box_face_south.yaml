# Class: goal_wall (configs/validation_hard).
# Tests: start facing -y, a 3 m gate, then the goal 0.6 m before the face of a 3 x 1.5 m box.
# Solvable: full-map planner baseline, kinematic execution, 1500 roadmap samples, 1 trial: success 1/1,
# collision-free 1/1, object path 9.03 m, robots 9.68 / 9.17 m. The scripted controller: 0/5.
# Check: build/tandem eval --method planner --map full --execution kinematic --samples 1500 --scenario
# configs/validation_hard/goal_wall_box_face_south.yaml --trials 1; eval --method scripted --trials 5 (seed 0).
name: val_hard_goal_wall_box_face_south
class: goal_wall
description: "start facing -y, goal 0.6 m before the face of a 3 x 1.5 m box, through a 3 m gate"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: -90.0}
waypoints: [[0.5, -4.0], [0.8, -9.4]]
obstacles:
  - {x: -2.5, y: -4.0, size_x: 3.0, size_y: 1.0, height: 1.0}
  - {x: 3.5, y: -4.0, size_x: 3.0, size_y: 1.0, height: 1.0}
  - {x: 0.8, y: -10.75, size_x: 3.0, size_y: 1.5, height: 1.0}
