# Validation scenario for checkpoint selection (not a benchmark): random 14 % clutter (training goes to 15 % in
# configs/generality.yaml), seed 17, a goal to the upper left.
name: validation_clutter_14
duration_s: 90
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[6.0, 3.0], [11.0, 6.0]]
random_obstacles: {density: 0.14, seed: 17, region: [1.5, -4.0, 14.0, 10.0], size: [1.0, 1.5], height: 1.0}
