# Goals by a wall. The command is a unit direction (paper III-D), so a goal 0.6 m before a wall and one beyond it
# look alike, and every training goal kept paths.d_s_wp (0.75 m) from the boxes: the dense-clutter policy
# (configs/dense.yaml) stops 1.35 m short of a wall with the goal before it, and reaches 18.7 % of the hard
# benchmark's goal_wall goals collision-free with the route (docs/results.md, "Goals by a wall"). This overlay adds
# d_wp, the way left to the next waypoint (saturated at 2 m), to the observation; ends 30 % of the training paths
# with a goal 0.3-0.75 m from an obstacle where the system fits (half of them before it, half beside it); leaves
# the last 1.5 m before the goal to the rewards (the teachers never saw such goals); pays 2 once on reaching the goal
# (the paper's rewards pay nothing for ending there); and, within 2 m of it, charges the bar lying along the
# command rather than across it. Measured: docs/results.md, "Goals by a wall".
#   tandem --config configs/goal_wall.yaml train --out runs/NAME --init models/ppo_dense.pt --init-widen \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 100
# Evaluate with this file (its observation has d_wp; the training-only keys change nothing in eval).
base: dense.yaml

rewards:
  w_goal: 40.0           # 2 once, on reaching the goal (x dt 0.05): the paper's rewards pay nothing for ending there
  w_abreast: -0.5        # within 2 m of the goal, the bar across the command: single file there costs 0.06 a step

observation:
  waypoint_distance:
    enabled: true

paths:
  tight_goal_prob: 0.3   # a third of the episodes end by an obstacle; the rest as before
  tight_goal_ahead_prob: 0.5  # half of those before it (a goal before a wall), half beside it

train:
  teacher_goal_radius: 1.5  # the teachers stop before walls: near the goal the rewards alone teach
