# Narrow gates reached at an angle. The dense-clutter policy (configs/dense.yaml) passes every single-file scene of
# the validation set but one, a 1.7 m gap in a pen's corner that the pair must reach along the wall, at about 45 deg
# to the gap's normal (0-3 % for every seed since the walk recipe). Every training lane comes within 20 deg of its
# gate's normal. This overlay lets the narrow gates' lanes come within 50 deg, and fine-tunes each dense seed:
#   tandem --config configs/oblique.yaml train --out runs/NAME --init models/ppo_dense.pt \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 100
# Evaluate with --config configs/generality.yaml (the same observation). Measured (docs/results.md): the corner gap
# stays at 0 % for every seed and the hard benchmark falls to 93.0 +- 3.9 % (dense: 96.2 +- 1.1); not shipped.
base: dense.yaml

terrain:
  passages:
    narrow_approach_angle_deg: 50.0  # the wider gates keep approach_angle_deg's 20
