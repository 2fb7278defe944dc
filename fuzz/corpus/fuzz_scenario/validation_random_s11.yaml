# Validation scenario for checkpoint selection (not a benchmark): random 10 % clutter like the hardest
# curriculum level, seed 11, a two-leg path. The paper's Empty / Corridor / Boxes are never used to select.
name: validation_s11
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[7.0, 0.0], [12.0, 4.0]]
random_obstacles: {density: 0.1, seed: 11, region: [1.5, -5.0, 14.0, 8.0], size: [1.0, 1.5], height: 1.0}
