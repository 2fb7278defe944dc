# Class: goal_wall (configs/validation_hard).
# Tests: start facing -x, the goal 0.75 m from the back of a 3.4 m bay offset 1.5 m to the right.
# Solvable: full-map planner baseline, kinematic execution, 1500 roadmap samples, 1 trial: success 1/1,
# collision-free 1/1, object path 8.99 m, robots 8.43 / 9.79 m. The scripted controller: 0/5.
# Check: build/tandem eval --method planner --map full --execution kinematic --samples 1500 --scenario
# configs/validation_hard/goal_wall_bay_west.yaml --trials 1; eval --method scripted --trials 5 (seed 0).
name: val_hard_goal_wall_bay_west
class: goal_wall
description: "start facing -x, goal 0.75 m from the back of a 3.4 m bay, bay offset 1.5 m to the right"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[-9.25, 1.5]]
obstacles:
  - {x: -10.5, y: 1.5, size_x: 1.0, size_y: 7.0, height: 1.0}
  - {x: -9.0, y: 3.7, size_x: 2.0, size_y: 1.0, height: 1.0}
  - {x: -9.0, y: -0.7, size_x: 2.0, size_y: 1.0, height: 1.0}
