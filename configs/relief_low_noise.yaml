# Locomotion on relief, a second stage: configs/relief.yaml's fine-tune let its action noise grow from 0.40 to 0.65
# while its level stalled at 4.9 of 9 and its training episodes fell 40 % of the time (docs/results.md, "Relief").
# This stage holds the noise at the flat policy's 0.40 and lowers the entropy bonus, from the first stage's policy:
#   tandem --config configs/relief_low_noise.yaml train --task locomotion --out runs/relief_ln \
#     --init models/ablation/locomotion_relief_stage1.pt --iterations 1700
# -> models/locomotion_relief.* (run as 700, then --resume to 1,700; docs/results.md, "Relief, a second round").
# The levels are not in the checkpoint: they start anew, up to where the first stage stalled.
base: relief.yaml

locomotion_task:
  relief:
    init_level_max: 5
  ppo:
    entropy_coef: 0.001  # relief.yaml: 0.005
    max_log_std: -0.92   # std <= 0.40 (relief.yaml: 0.0, std <= 1)
