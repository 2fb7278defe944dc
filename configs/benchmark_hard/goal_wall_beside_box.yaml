# Class: goal_wall (configs/benchmark_hard).
# Tests: the goal 0.6 m beside the long side of a 3 x 1.5 m box, reached along it, a second box on the way.
# Solvable: full-map planner baseline, kinematic execution, 1500 roadmap samples, 1 trial: success 1/1,
# collision-free 1/1, object path 8.57 m, robots 7.56 / 9.90 m. For reference, 5 trials each: the scripted
# controller 0/5 (it stops short of the wall); models/ppo_dense.pt with the route 30 trials: see docs/results.md
# ("Goals by a wall").
# Check: build/tandem eval --method planner --map full --execution kinematic --samples 1500 --scenario
# configs/benchmark_hard/goal_wall_beside_box.yaml --trials 1; eval --method scripted --trials 5 (seed 0).
name: hard_goal_wall_beside_box
class: goal_wall
description: "goal 0.6 m beside a box's side, reached along it"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[9.0, 0.0]]
obstacles:
  - {x: 9.5, y: 1.35, size_x: 3.0, size_y: 1.5, height: 1.0}
  - {x: 4.0, y: -2.5, size_x: 1.5, size_y: 1.5, height: 1.0}
