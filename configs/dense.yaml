# Dense clutter. The single-file policy (configs/narrow.yaml) passes the hard benchmark's 12-15 % clutter 67-77 % of
# the time with the route, most failures time-outs: the pair dithers between boxes a bar's length apart. Its
# curriculum fills a level to D_l = D_max l / (N_C - 1), 15 % only on the last level, and its envs sit at mean level
# 26 (7.8 %). This overlay fine-tunes it on the same recipe with a share of the sub-terrains from level 20 on filled
# to 12-15 % whatever their level's occupancy:
#   tandem --config configs/dense.yaml train --out runs/NAME --init models/ppo_narrow.pt \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 100
# Evaluate with --config configs/generality.yaml (the same observation).
base: narrow.yaml

terrain:
  dense_prob: 0.35       # about a third of the sub-terrains from level 20 on
  dense_first_level: 20
  dense_D: [0.12, 0.15]  # the hard benchmark's clutter class spans 10-15 %
