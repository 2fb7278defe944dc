# Goals by a wall, with the turn symmetry. configs/goal_wall.yaml's policies reach a goal before a wall from one
# heading of the object frame and not from the other (0 of 10 trials against 9-10 of 10, the same physical task up to
# the robots' headings): this overlay turns the task by pi, agents swapped, whenever the command lies behind the
# object frame (observation.turn, docs/design.md "Turn symmetry"), so the policy only ever sees its command ahead of
# or across the bar; and starts half the tight-goal episodes at the path's last waypoint at any yaw, 1-3 m from the
# goal (the pose the pair stalls in). Measured: docs/results.md, "Goals by a wall".
#   tandem --config configs/goal_turn.yaml --set seed=1 train --out runs/NAME --init models/ppo_dense.pt --init-widen \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 200
# Evaluate with this file: a policy trained in the turned frame must run in it (the observation's size is the same).
base: goal_wall.yaml

observation:
  turn:
    enabled: true

paths:
  tight_goal_start_prob: 0.5  # half the tight-goal episodes start 1-3 m from their goal, at any yaw
