# Class: goal_wall (configs/benchmark_hard).
# Tests: the goal 0.6 m before an 8 m wall across the route, 9.4 m straight ahead: the object must end within R_wp
# of it, 1.1 m from the wall or nearer.
# Solvable: full-map planner baseline, kinematic execution, 1500 roadmap samples, 1 trial: success 1/1,
# collision-free 1/1, object path 8.89 m, robots 8.79 / 9.00 m. For reference, 5 trials each: the scripted
# controller 0/5 (it stops short of the wall); models/ppo_dense.pt with the route 30 trials: see docs/results.md
# ("Goals by a wall").
# Check: build/tandem eval --method planner --map full --execution kinematic --samples 1500 --scenario
# configs/benchmark_hard/goal_wall_wall_ahead.yaml --trials 1; eval --method scripted --trials 5 (seed 0).
name: hard_goal_wall_wall_ahead
class: goal_wall
description: "goal 0.6 m in front of a wall across the route"
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[9.4, 0.0]]
obstacles:
  - {x: 10.5, y: 0.0, size_x: 1.0, size_y: 8.0, height: 1.0}
