# Goals by a wall, with the turn symmetry. configs/goal_wall.yaml's policies reach a goal before a wall from one
# heading of the object frame and not from the other (18 of 20 trials against 0 of 20 in configs/probe_turn/, the
# same physical task up to the robots' headings): this overlay turns the task by pi, agents swapped, whenever the
# command lies behind the object frame (observation.turn, docs/design.md "Turn symmetry"), so the policy only ever
# sees its command ahead of or across the bar; and starts half the tight-goal episodes at the path's last waypoint at
# any yaw, 1-3 m from the goal (the pose the pair stalls in). Measured: docs/results.md, "Goals by a wall".
#   tandem --config configs/goal_turn.yaml --set seed=S train --out runs/NAME --init D --init-widen \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 200
# (D: models/ppo_dense.pt for seed 1, models/seeds/ppo_dense_sS.pt else; 18.9 min a seed, three side by side at one
# thread each). Seed 3 is models/ppo_goal_turn.pt, picked on configs/validation_hard.
# Evaluate with this file: a policy trained in the turned frame must run in it (the observation's size is the same).
base: goal_wall.yaml

observation:
  turn:
    enabled: true
    hysteresis: 0.6      # the frame turns only for a command more than 127 deg off the x-axis: near a goal in clutter
                         # the command swings, and at 0.3 the frame flipped back and forth (clutter_s32 84 % against 98)

paths:
  tight_goal_start_prob: 0.5  # half the tight-goal episodes start 1-3 m from their goal, at any yaw
