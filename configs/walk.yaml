# The robots walk the way the object does. The distilled policy (configs/generality_distill.yaml) walks each robot
# 1.60x the object's path on Empty: it turns the bar 90 deg into single file at the start (each robot ~1.6 m on an
# arc), turns it again at the 45 deg waypoint, and swings it +-10 deg at ~0.5 Hz all the way (its commands alternate
# +-0.7 m/s across the bar every second). This overlay fine-tunes it with PPO under one more penalty, agent_walk: the
# bases' mean speed above the object's (src/env/rewards.h), zero for a pair that turns abreast, the whole speed for
# one that turns in place. Alone, that fine-tune forgot the corridors (the hard benchmark's L and S corridors fell
# from 98-100 % to 12-32 %: docs/results.md), so the distillation's teachers stay, but only near obstacles: within
# train.teacher_obstacle_radius of a box their labels keep the passages, in the open the rewards alone teach the walk.
#   tandem --config configs/walk.yaml train --out runs/NAME --init models/seeds/ppo_distilled_s1.pt \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 150
# (models/ppo_walk.pt: seed 1 from the distilled seed 1; the runs passed --set train.teacher_obstacle_radius=1.5,
# which the file now holds).
# Evaluate with --config configs/generality.yaml (the same observation).
base: generality_distill.yaml

rewards:
  w_walk: -2.0           # 1 m walked beyond the object costs 2, twice the tracking reward of 2 s (w_1 0.5 x dt)
  w_2: 0.0               # no reward for the bar along the command: with it the two terms pull apart (the pair must
                         # turn into single file to earn w_2 and pays w_walk to do so); a run that kept w_2 fell from
                         # 0.87 to 0.75 training success and stalled in front of the paper's Corridor (docs/results.md)

ppo:
  distill_only: false    # PPO on the rewards, plus distill_coef (1.0, from the base) on the labelled transitions
  schedule: fixed        # the adaptive schedule sat at its floor 1e-5 here (KL 0.02 at 1e-5, as paper.yaml's note says)
  learning_rate: 2.0e-4  # the paper recipe's 3e-4, lowered for a fine-tune

train:
  teacher_near_obstacles_only: true  # the teachers label a transition only near an obstacle (or a moving box)
  teacher_obstacle_radius: 1.5       # a body within 1.5 m of a box. At 2.5 m (the paper's Corridor is that near from
                                     # its start) the labels covered most states and the walk stayed 1.46x / 1.23x on
                                     # Empty / Boxes; at 1.5 m 1.13x / 1.20x with the corridors kept (docs/results.md)
