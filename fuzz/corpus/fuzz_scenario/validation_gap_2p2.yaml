# Validation scenario for checkpoint selection (not a benchmark, never reported as a result): a 2.2 m gap
# between two 1.5 m boxes 4 m ahead, the goal beyond it 1 m to the left. A dev-set member of the benchmark's
# family (narrow passages, turns) with its own geometry; the paper's Empty / Corridor / Boxes are never used
# to select.
name: validation_gap_2p2
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[9.0, 1.0]]
obstacles:
  - {x: 4.0, y: 1.85, size_x: 1.5, size_y: 1.5, height: 1.0}
  - {x: 4.0, y: -1.85, size_x: 1.5, size_y: 1.5, height: 1.0}
