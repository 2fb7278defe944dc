# The bases turn with the bar. The single-file policy (configs/narrow.yaml) commands both bases' yaw rates at the
# 0.8 rad/s bound in 39-46 % of its steps on Empty: the bases turn 0.6-0.7 rad/s where the bar turns 0.28. Its
# yaw-rate penalty w_9 cannot bring them back: the commands are in tanh saturation, where no advantage moves the
# actor's mean (ten times w_9 changed the turn rate by less than 6 %: docs/results.md). This overlay adds the bound
# loss on the actor's pre-tanh outputs (ppo.bound_loss_coef) and the ten-times w_9, and fine-tunes each narrow seed:
#   tandem --config configs/turn.yaml train --out runs/NAME --init models/ppo_narrow.pt \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 100
# Evaluate with --config configs/generality.yaml (the same observation). Measured (docs/results.md): no yaw command
# above 0.78 any more, but the bases still turn 0.56-0.66 rad/s (6-8 % less); an experiment, not a shipped recipe.
base: narrow.yaml

rewards:
  w_9: -1.0              # base_angular_velocity ten times the paper's -0.1: 0.8 rad/s on both bases costs 0.064 per
                         # step, 2.6x the tracking reward's most (w_1 0.5 x dt)

ppo:
  bound_loss_coef: 1.0   # an output at |y| = 3 (tanh 0.995) costs 1 per entry, ten times the distillation loss
  bound_loss_limit: 2.0  # tanh(2) = 0.96: commands up to 0.77 of the 0.8 bound cost nothing
