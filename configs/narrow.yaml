# Single file. The walk policy (configs/walk.yaml) passes the hard benchmark's single-file gaps 63 % of the time
# (the 1.7 m gap turned 90 deg: 10 %): it turns the bar into single file and then dithers in front of the gap until the
# clock runs out. Its curriculum never showed a gap below passages.gap_min (1.9 m, on the last level only; mean
# level 27.6 at the end of training, where the gap is 2.7 m). This overlay fine-tunes it on the same recipe with a
# share of the gates at 1.7-1.9 m from level 20 on, whatever the level's own gap:
#   tandem --config configs/narrow.yaml train --out runs/NAME --init models/ppo_walk.pt \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 100
# Evaluate with --config configs/generality.yaml (the same observation).
base: walk.yaml

terrain:
  passages:
    narrow_prob: 0.35    # about a third of the gates from level 20 on are narrower than the pair abreast
    narrow_first_level: 20
    narrow_gap: [1.7, 1.9]  # the hard benchmark's single-file class spans the same widths (held-out scenes too)
