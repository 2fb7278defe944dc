# The high level over relief. The height map reads ramps and stairs as it reads boxes (relative to the ground under
# the object), so the policies trained on flat ground take a 12 cm step for the face of a box and stall before it.
# This overlay fine-tunes the dense-clutter policy (configs/dense.yaml) on the same recipe with a relief patch in a
# third of the sub-terrains from level 5 on: a mound of stairs on all four sides or a ramp ridge, whose cliffs
# (edges above terrain.relief.max_step) are obstacles of the distance field like the boxes:
#   tandem --config configs/relief_carry.yaml train --out runs/NAME --init models/ppo_dense.pt \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 100
# The reduced-order bases do not climb (relief reaches them through the height map only); evaluate on the legged
# robots with configs/full_body_relief.yaml.
base: dense.yaml

terrain:
  relief:
    prob: 0.6
    first_level: 5
