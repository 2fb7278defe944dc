# Class: dead_end (configs/validation_hard: selects which training seed/checkpoint ships; never trained on, never
# reported as a test).
# Tests: start facing 60 deg: a symmetric V funnel opening toward the start, two 7 m arms at +-35 deg to the line
# meeting 9 m ahead, 8 m across the mouth (wider than the height map); the way round is outside either arm, back
# past its end 3.3 m ahead of the start.
# Geometry: start (0, 0) facing 60 deg; every box (moving ones at t = 0) 4.68 m or more from the start, every
# waypoint 4.30 m or more from every static box; route through the waypoints 14.0 m.
# Solvable: full-map planner baseline, kinematic execution, 15000 roadmap samples, 2 trials: success 2/2,
# collision-free 2/2, object path 17.3 m, 27 s at the 0.8 m/s bound. Scripted controller, 5 trials: success 0/5,
# collision-free 0/5. Reference policy models/ppo_generality.pt under the global route (--route global), 5 trials:
# success 5/5, collision-free 5/5, 26 s to goal. The route planner's shortest route for the footprint: 18.0 m.
# Check (seed 0, 2026-12-20, the machine busy with two training runs): nice -n 15 build/tandem --config
# configs/generality.yaml check configs/validation_hard/dead_end_v_funnel_diag60.yaml; eval --method planner --map
# full --execution kinematic --samples 15000 --trials 2 --scenario
# configs/validation_hard/dead_end_v_funnel_diag60.yaml; --method scripted --trials 5; --method ppo --policy
# models/ppo_generality.pt --route global --trials 5 (all --json).
name: val_hard_dead_end_v_funnel_diag60
class: dead_end
description: "start facing 60 deg; a V funnel of two 7 m arms, apex 9 m ahead on the line, 8 m across its mouth; goal 14 m along 60 deg"
duration_s: 110
start: {x: 0.0, y: 0.0, yaw_deg: 60.0}
waypoints: [[7.0, 12.124]]
obstacles:
  - {x: 1.554, y: 6.421, size_x: 7.5, size_y: 1.0, height: 1.0, yaw_deg: 25.0}
  - {x: 4.783, y: 4.557, size_x: 7.5, size_y: 1.0, height: 1.0, yaw_deg: 95.0}
