# Class: gate_chain (configs/benchmark_hard).
# Tests: three walls 3 m apart whose openings (2.6, 2.5, 2.6 m) zig-zag by 1.5 m: +0.75, -0.75, +0.75; closed
# at the sides and behind the start.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 13.5 m (route through the waypoints 13.5 m), 22 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 5/5, collision-free 5/5, 34 s to goal;
# shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 23 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/gate_chain_three_zigzag.yaml --trials 2; eval --method scripted and
# --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_gate_chain_three_zigzag
class: gate_chain
description: "gates at x = 3.5, 6.5, 9.5 with openings at y = 0.75, -0.75, 0.75, goal (13.5, 0)"
duration_s: 80
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[13.5, 0.0]]
obstacles:
  - {x: 3.5, y: 4.525, size_x: 1.0, size_y: 4.95, height: 1.0}
  - {x: 3.5, y: -3.775, size_x: 1.0, size_y: 6.45, height: 1.0}
  - {x: 6.5, y: 3.75, size_x: 1.0, size_y: 6.5, height: 1.0}
  - {x: 6.5, y: -4.5, size_x: 1.0, size_y: 5.0, height: 1.0}
  - {x: 9.5, y: 4.525, size_x: 1.0, size_y: 4.95, height: 1.0}
  - {x: 9.5, y: -3.775, size_x: 1.0, size_y: 6.45, height: 1.0}
  - {x: 3.25, y: 7.5, size_x: 13.5, size_y: 1.0, height: 1.0}
  - {x: 3.25, y: -7.5, size_x: 13.5, size_y: 1.0, height: 1.0}
  - {x: -3.0, y: 0.0, size_x: 1.0, size_y: 16.0, height: 1.0}
