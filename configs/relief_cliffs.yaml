# The high level over relief with the cliffs view (observation.relief: cliffs, the default): the flat-ground policy
# already takes flights between cliffs for corridors in the reduced order, but its reduced-order bases take stairs
# sideways as easily as head-on, and the legged robots fall when driven up a flight sideways (docs/results.md,
# "Relief, a second round"). This overlay fine-tunes the dense-clutter policy with relief patches in place of half
# the gates from level 5 on (stair ridges, ramp ridges and mounds, heights growing with the level) and charges each
# base's squared sideways speed where the ground under it is not level (rewards.w_relief_sideways):
#   tandem --config configs/relief_cliffs.yaml train --out runs/relief_cliffs_s1 --init models/ppo_dense.pt \
#     --iterations 100
base: dense.yaml

terrain:
  relief:
    first_level: 5
    replace_gate_prob: 0.5
    mound_prob: 0.3
    flight_prob: 0.6
    level_scaled: true
    steps: [3.0, 6.0]

rewards:
  w_relief_sideways: -1.0

ppo:
  distill_coef: 0.0      # no teachers: theirs is the flat ground's answer, sideways on stairs included
