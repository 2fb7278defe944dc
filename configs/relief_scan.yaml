# Locomotion on relief, a fourth stage: the policy sees the ground. The blind stages stalled on stairs: the third
# (configs/relief_swing.yaml, a 14 cm swing apex) stayed at curriculum level 6.4-6.7 of 9 for 1,000 iterations and
# fell 11 times in 59 runs up 15 cm stairs (docs/results.md, "Relief, a third round"). A blind robot learns a stair
# only by stubbing its toe on it. legged_gym's rough-terrain ANYmal reads a grid of heights around its base; this
# stage gives the policy quadruped.height_scan (9 x 5 points, 0.15 m apart, from behind the hind hips to a stride
# past the front ones) and trains it from the third stage, the scan's inputs widened in at zero weight so that it
# starts as the blind policy:
#   tandem --config configs/relief_scan.yaml train --task locomotion --out runs/relief_scan \
#     --init models/ablation/locomotion_relief_swing.pt --init-widen --iterations 1000
# Run the pair with it under the same config (the policy's layout names its scan: a blind config refuses it).
# Measured (42.1 min): level 6.6 of 9 at the end, as stage 3; flat stride RMS 0.042 (stage 3: 0.098); 15 cm stairs up
# 3 falls in 52 runs (11 / 59) at 0.06 m/s (0.12), down 10 / 149 (0 / 202); the pair under models/ppo_dense.pt falls
# 30-40 % less on every stair scene. Not shipped: models/ablation/locomotion_relief_scan.* (docs/results.md, "Relief,
# a fourth round").
base: relief_swing.yaml

quadruped:
  height_scan:
    enabled: true
