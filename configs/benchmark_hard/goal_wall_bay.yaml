# Class: goal_wall (configs/benchmark_hard).
# Tests: the goal 0.7 m from the back of a 3.2 m-wide, 2 m-deep bay between two boxes, 9.3 m ahead: in abreast, the
# pair has 0.35 m to each side.
# Solvable: full-map planner baseline, kinematic execution, 1500 roadmap samples, 1 trial: success 1/1,
# collision-free 1/1, object path 8.86 m, robots 8.80 / 9.45 m. For reference, 5 trials each: the scripted
# controller 0/5 (it stops short of the wall); models/ppo_dense.pt with the route 30 trials: see docs/results.md
# ("Goals by a wall").
# Check: build/tandem eval --method planner --map full --execution kinematic --samples 1500 --scenario
# configs/benchmark_hard/goal_wall_bay.yaml --trials 1; eval --method scripted --trials 5 (seed 0).
name: hard_goal_wall_bay
class: goal_wall
description: "goal 0.7 m from the back of a 3.2 m bay between two boxes"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[9.3, 0.0]]
obstacles:
  - {x: 10.5, y: 0.0, size_x: 1.0, size_y: 8.0, height: 1.0}
  - {x: 9.0, y: 2.1, size_x: 2.0, size_y: 1.0, height: 1.0}
  - {x: 9.0, y: -2.1, size_x: 2.0, size_y: 1.0, height: 1.0}
