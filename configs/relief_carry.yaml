# The high level over relief. The height map reads ramps and stairs as it reads boxes (relative to the ground under
# the object), so the policies trained on flat ground take a 12 cm step for the face of a box and go around it or
# stall. This overlay fine-tunes the dense-clutter policy (configs/dense.yaml) with relief patches from level 5 on:
# mounds of stairs on all four sides or ramp ridges, whose cliffs (edges above terrain.relief.max_step) are
# obstacles of the distance field like the boxes. Meant for 60 % of the sub-terrains; a patch keeps clear of its
# sub-terrain's gate, and the gates span theirs, so `tandem terrain` counts 1-5 patches in 180 (seeds 1-3; the
# next stage, configs/relief_flights.yaml, puts patches in place of gates). No teachers: theirs is the flat
# ground's answer (the first try, with them, learnt nothing on relief). Two stages (models/ppo_relief.pt, seed 3):
#   tandem --config configs/relief_carry.yaml --set seed=S train --out runs/relief_carry2_sS \
#     --init models/seeds/ppo_dense_sS.pt --iterations 100                                   # (seed 1: ppo_dense.pt)
#   tandem --config configs/relief_carry.yaml --set seed=S --set terrain.relief.prob=0.7 \
#     --set "terrain.relief.steps=[3.0, 6.0]" train --out runs/relief_carry3_sS \
#     --init runs/relief_carry2_sS/model_100.pt --iterations 150
# It crosses single steps and stepped mounds, not yet a flight whose sides are cliffs (docs/results.md, "Relief").
# The reduced-order bases do not climb (relief reaches them through the height map only); evaluate on the legged
# robots with configs/full_body_relief.yaml.
base: dense.yaml

observation:
  relief: heights        # these stages read relief as heights relative to the ground under the object

terrain:
  relief:
    prob: 0.6
    first_level: 5

ppo:
  distill_coef: 0.0      # no teachers (dense.yaml's recipe distils from two flat-ground teachers)
