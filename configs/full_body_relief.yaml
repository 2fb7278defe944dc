# The legged pair on relief (configs/relief/): the full-body world of configs/full_body.yaml with the observation of
# configs/generality.yaml (the motion channel) and the locomotion policy fine-tuned on relief tiles
# (configs/relief.yaml, models/locomotion_relief.mlp). The height map reads the relief's cliffs as obstacles and
# walkable relief as floor (observation.relief: cliffs, the default), so the flat-ground high level drives it:
#   tandem --config configs/full_body_relief.yaml eval --method ppo --policy models/ppo_dense.pt \
#     --scenario configs/relief/staircase_turn.yaml --trials 30
base: full_body.yaml

observation:
  motion:
    enabled: true

locomotion:
  policy: models/locomotion_relief.mlp
