# A diagnostic, in no set: the hard benchmark's bay (configs/benchmark_hard/goal_wall_bay.yaml), the goal 0.7 m
# from the back of a 3.2 m-wide, 2 m-deep bay, with the pair started abreast 2.5 m before the goal (1.2 m before
# the mouth): it need only keep the bar across and walk in.
name: bay_near
class: goal_wall
description: "goal 0.7 m from the back of a 3.2 m bay between two boxes"
duration_s: 60
start: {x: 6.8, y: 0.0, yaw_deg: 0.0}
waypoints: [[9.3, 0.0]]
obstacles:
  - {x: 10.5, y: 0.0, size_x: 1.0, size_y: 8.0, height: 1.0}
  - {x: 9.0, y: 2.1, size_x: 2.0, size_y: 1.0, height: 1.0}
  - {x: 9.0, y: -2.1, size_x: 2.0, size_y: 1.0, height: 1.0}
