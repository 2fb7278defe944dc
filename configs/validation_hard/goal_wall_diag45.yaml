# Class: goal_wall (configs/validation_hard).
# Tests: start facing 45 deg, the goal 0.65 m before a wall square to the diagonal, a box on the way.
# Solvable: full-map planner baseline, kinematic execution, 1500 roadmap samples, 1 trial: success 1/1,
# collision-free 1/1, object path 9.07 m, robots 8.96 / 9.84 m. The scripted controller: 0/5.
# Check: build/tandem eval --method planner --map full --execution kinematic --samples 1500 --scenario
# configs/validation_hard/goal_wall_diag45.yaml --trials 1; eval --method scripted --trials 5 (seed 0).
name: val_hard_goal_wall_diag45
class: goal_wall
description: "start facing 45 deg, goal 0.65 m before a wall square to the diagonal, a box on the way"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 45.0}
waypoints: [[6.5, 6.5]]
obstacles:
  - {x: 7.3, y: 7.3, size_x: 1.0, size_y: 8.0, height: 1.0, yaw_deg: 45.0}
  - {x: 3.2, y: 2.0, size_x: 1.5, size_y: 1.5, height: 1.0}
