# The legged pair on relief behind the relief governor (locomotion.governor, docs/design.md "Relief"): the world of
# configs/full_body_relief.yaml with the fifth locomotion stage (its 14 cm swing apex and height scan) and, on slopes
# and stairs, each base's command clipped to an envelope, both bases to the tighter of their two (coupled), and a
# base on stairs turned head-on up or down (align_gain). With the relief-limits high level and no retraining:
#   tandem --config configs/full_body_governor.yaml eval --method ppo --policy models/ablation/ppo_relief_limits.pt \
#     --scenario configs/relief/stairs_6x12.yaml --trials 30
# Measured, 30 trials, collision-free / falls per 1,000 s / success: ramp 100 / 0 / 100, 6 x 12 cm 0 / 2.1 / 70,
# staircase 0 / 6.0 / 0, stairs between boxes 0 / 3.7 / 83 (docs/results.md, "Relief, a sixth round"). Without the
# governor the same pair falls 29-40 times per 1,000 s on the stairs.
base: full_body_relief.yaml

gait:
  swing_height: 0.14

quadruped:
  height_scan:
    enabled: true

locomotion:
  policy: models/ablation/locomotion_relief_heading.mlp
  governor:
    enabled: true
    coupled: true
    align_gain: 1.0
    slope_command_max: [0.8, 0.4, 0.5]
    stairs_command_max: [0.3, 0.1, 0.2]
