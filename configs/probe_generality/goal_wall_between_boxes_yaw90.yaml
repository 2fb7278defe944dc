# Class: goal_wall (configs/probe_generality).
# Tests: start facing +y, the goal 0.7 m short of two boxes side by side with a 0.5 m gap between them (the map
# shows a gap the bar cannot pass), a box on the way.
# Solvable: full-map planner baseline, kinematic execution, 1500 roadmap samples, 1 trial: success 1/1,
# collision-free 1/1, object path 8.53 m, robots 9.06 / 8.52 m. The scripted controller: 0/5.
# Check: build/tandem eval --method planner --map full --execution kinematic --samples 1500 --scenario
# configs/probe_generality/goal_wall_between_boxes_yaw90.yaml --trials 1; eval --method scripted --trials 5.
name: probe_gen_goal_wall_between_boxes_yaw90
class: goal_wall
description: "start facing +y, goal 0.7 m short of two boxes side by side with a 0.5 m gap between them"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[-0.5, 9.0]]
obstacles:
  - {x: -1.5, y: 10.45, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 0.5, y: 10.45, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 2.0, y: 5.0, size_x: 1.5, size_y: 1.5, height: 1.0}
