# The config runs/mappo_ours read: configs/ours.yaml with the run's --set values (seed=1, num_threads=1,
# ppo.num_threads=1), as an overlay of the paper config; train --method mappo turns on value normalization.
base: ../configs/paper.yaml

terrain:
  layout: passages       # gates of facing boxes, 3.5 m down to 1.9 m, with lanes through them (paper: random_boxes)

rewards:
  w_action_rate_sq: -0.1 # squared action rate: bang-bang (|da| 1.6 per entry) costs ~3x the tracking reward (paper: none)
  w_action_l2: -0.02     # |a|^2: keeps commands off the +-0.8 bounds (paper: none)
  d_min_obj: bar         # the object's distance term along the bar, not at its centre (paper: centre)

locomotion:
  randomization:
    enabled: true        # per-episode lag, rate limits, noise and 0-100 ms latency of the low level (paper: fixed)

ppo:
  num_threads: 1
  symmetry_augmentation: true  # every mini-batch with its mirror image (paper: none)
seed: 1
num_threads: 1
