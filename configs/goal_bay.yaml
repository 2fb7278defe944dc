# Goals in a bay. configs/goal_yaw.yaml's policies are told the yaw a bay's goal needs and still walk into every
# bay in single file (0 % on the hard benchmark's bay and the validation's): no training episode ends in a bay, so
# single file through a gap between boxes, learnt over the whole curriculum, never fails there. This overlay puts
# bays in the curriculum (terrain.passages.bay_*: a quarter of the sub-terrains from level 20 on hold three walls
# round a goal that fits the pair abreast and not in single file, in place of their gate), walks a bay's lane in
# a share of the episodes on those levels (paths.bay_path_prob), half of them started abreast near the goal (a
# reverse curriculum: Florensa et al., 2017), charges the bar off the asked yaw twice as much, shrinks the bases'
# safety radius there (w_3 charged abreast in a bay more than single file at its mouth), and leaves the teachers
# off wherever the goal yaw is asked for: they never saw it, and they pass gaps in single file. Measured: docs/results.md, "Goals by a wall".
#   tandem --config configs/goal_bay.yaml --set seed=S train --out runs/NAME --init D \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 200
# (D: the goal_yaw seed of that number: models/ppo_goal_yaw.pt for seed 1, models/seeds/ppo_goal_yaw_sS.pt else).
# Evaluate with this file or configs/goal_yaw.yaml (the observation is the same). The deploy pipeline refuses it,
# as it does goal_yaw.yaml.
base: goal_yaw.yaml

terrain:
  passages:
    bay_prob: 0.5        # half the passage sub-terrains from level 20 on (elbows aside): two bays a level on average
    bay_first_level: 20

paths:
  bay_path_prob: 0.3     # from level 20 on, 30 % of the episodes end in a bay of their level or one within two levels
  bay_start_prob: 0.5    # half of those start abreast 1-4 m before the goal: with bays alone (every start 3-7 m before
                         # the mouth) no seed ever kept the bar across into one (0 of 10 on the benchmark's bay)

rewards:
  w_goal_yaw: -4.0       # the bar across the asked yaw costs 0.2 a step (goal_yaw.yaml's -2 with bays alone: 0 of 10)
  goal_yaw_safety_shrink: 0.3  # d_s_base 0.3 m where the yaw is asked in full: abreast in a 3.2 m bay each base centre is
                               # 0.6 m from a side wall, and w_3 charged 0.75 a step there against 0.2 for single file

train:
  teacher_goal_yaw_off: true  # no teacher label where the goal yaw is asked for: the rewards alone teach it
