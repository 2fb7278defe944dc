# Locomotion on relief (the paper's future work: slopes, stairs, staircases with turns). The flat-ground policy
# (models/locomotion.pt) is fine-tuned blind on legged_gym's terrain curriculum of relief tiles (terrain/relief.h):
# flat, rough blocks, slope bowls, pits of stairs up and mounds of stairs down, each env a level up after an episode
# that tracks without a fall and a level down after a fall:
#   tandem --config configs/relief.yaml train --task locomotion --out runs/relief --init models/locomotion.pt
# Blind (the observation of models/locomotion.pt, 60 entries): the high level's height map already sees the relief,
# and a fine-tune keeps the flat policy's layout, so the full-body world runs either policy unchanged.
base: paper.yaml

locomotion_task:
  max_iterations: 2000
  relief:
    enabled: true
  rewards:
    orientation: -0.5    # a slope tilts the base with the ground (flat: -2)
    base_height: -2.0    # the height above the mean ground under the hips jumps by a step at every edge (flat: -10)
