# The flat mini-curriculum of examples/python/ppo_torch.py (docs/python.md): the paper's config with no boxes,
# few short paths and short episodes, so that a small PPO on 2 cores learns to carry the bar to the goal in minutes.
base: paper.yaml

terrain:
  N_C: 6                 # levels (paper: 50); with D_max 0 they differ only in where the paths run
  D_max: 0.0             # flat: no boxes at any level (paper: 0.1)
  rows: 2                # sub-terrains per level (paper: 4)
  passages:
    first_level: 5       # must name a level of the 6; the layout is random_boxes, so passages stay unused

paths:
  n_p: 400               # free points (paper: 2000)
  N_P: 300               # paths kept (paper: 1500)
  l_min: 2.0             # shortest path (paper: 5 m)
  l_max: 4.0             # longest path (paper: 12 m)

terminations:
  episode_length_s: 15.0 # (paper recipe: 40 s); 4 m at 0.5 m/s takes 8 s

curriculum:
  init_max_level: 2      # start on levels 0..2 (paper: 0..4)
