# Class: gate_chain (configs/benchmark_hard).
# Tests: two walls only 2.5 m apart (1.5 m free between them), openings 2.5 m and 2.4 m wide, the second 1.2 m
# to the left of the first: pass, strafe 1.2 m in a strip 0.6 m deeper than the pair, pass again; side walls
# and a back wall close the start's side, so the gates are the only way.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 10.5 m (route through the waypoints 11.0 m), 16 s at the 0.8 m/s bound; with
# the default 1500 samples: success 0/2 (each trial stuck: 10 roadmaps in a row without a path, reported as
# time_out). For reference, 5 trials each: scripted controller success 5/5, collision-free 5/5, 25 s to goal;
# shipped policy ppo_centralized.pt success 5/5, collision-free 5/5, 19 s to goal.
# Check: nice -n 15 build/tandem eval --method planner --map full --execution kinematic --samples 15000 (and
# 1500) --scenario configs/benchmark_hard/gate_chain_two_2p5apart.yaml --trials 2; eval --method scripted and
# --method ppo --policy models/ppo_centralized.pt --trials 5 (seed 0).
name: hard_gate_chain_two_2p5apart
class: gate_chain
description: "gates at x = 4 (y 0, 2.5 m) and x = 6.5 (y 1.2, 2.4 m), goal (11, 0.5)"
duration_s: 70
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[11.0, 0.5]]
obstacles:
  - {x: 4.0, y: 4.125, size_x: 1.0, size_y: 5.75, height: 1.0}
  - {x: 4.0, y: -4.125, size_x: 1.0, size_y: 5.75, height: 1.0}
  - {x: 6.5, y: 4.7, size_x: 1.0, size_y: 4.6, height: 1.0}
  - {x: 6.5, y: -3.5, size_x: 1.0, size_y: 7.0, height: 1.0}
  - {x: 1.75, y: 7.5, size_x: 10.5, size_y: 1.0, height: 1.0}
  - {x: 1.75, y: -7.5, size_x: 10.5, size_y: 1.0, height: 1.0}
  - {x: -3.0, y: 0.0, size_x: 1.0, size_y: 16.0, height: 1.0}
