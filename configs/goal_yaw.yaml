# Goals by a wall, with the yaw the goal leaves room for. configs/goal_turn.yaml's policies reach no goal in a bay
# (0 % on the hard benchmark's bay and the validation's): the pair walks in single file, and a 3.2 m bay 2 m deep
# leaves no room inside to turn the bar abreast, so the turn must start before the mouth, where a 4 x 6 m map does
# not yet show which yaw the goal needs. This overlay observes it (observation.goal_yaw, docs/design.md "The goal
# yaw"): from the known map, the object yaw of most clearance at the next waypoint, modulo pi, as (a cos 2 dpsi,
# a sin 2 dpsi), a ramping to 1 within `radius` of the waypoint and 0 where more than `max_fit_fraction` of the yaws
# fit there (or none does); and charges the bar off that yaw there (w_goal_yaw) in place of w_abreast, which asked
# for the bar across the command whatever the goal. Measured: docs/results.md, "Goals by a wall".
#   tandem --config configs/goal_yaw.yaml --set seed=S train --out runs/NAME --init D --init-widen \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 200
# (D: the goal_turn seed of that number: models/ppo_goal_turn.pt for seed 3, models/seeds/ppo_goal_turn_sS.pt else).
# Seed 1 is models/ppo_goal_yaw.pt, picked on configs/validation_hard (27.1-27.4 min a seed, three side by side at
# one thread each). Evaluate with this file. The deploy pipeline refuses it: psi_fit reads a known map, not the
# onboard one.
base: goal_turn.yaml

observation:
  goal_yaw:
    enabled: true

rewards:
  w_abreast: 0.0
  w_goal_yaw: -2.0       # the bar across the asked yaw costs 0.1 a step (x dt 0.05); at -1 the policies never turned to it
