# One policy from two: the shipped policy of configs/ours.yaml (every passage, corridor and gate: 89.8 % collision-free
# on the hard benchmark with the route, but 38 % on moving boxes) and the generality policy (moving boxes 98 %, but
# every fine-tune of it lost the narrow passages and corners: docs/results.md). Fine-tuning could not keep both
# skills, so this recipe distils them (DAgger, Ross et al. 2011; policy distillation, Rusu et al. 2016): the student
# (started from the generality policy, its motion channel included) acts on the generality curriculum, and each of
# its transitions is labelled by the teacher of its state, the moving-box teacher within
# train.teacher_moving_radius of a moving box, the shipped one everywhere else:
#   tandem --config configs/generality_distill.yaml train --out runs/NAME --init models/ppo_generality.pt \
#     --teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt --iterations 200
# The student has the generality observation; evaluate it with --config configs/generality.yaml.
base: generality.yaml

terrain:
  passages:
    elbow_prob: 0.25     # a quarter of the passage sub-terrains are L corridors: the shipped teacher passes corners,
                         # and its labels there are what the student needs (without them, checkpoint 50 passed the
                         # L corridor probe 30 %, with them 100 %: docs/results.md)

curriculum:
  init_max_level: 49     # envs start on every level: the teachers solve them all, the student must see them all

ppo:
  distill_coef: 1.0      # the teachers' action loss (in half ranges squared, per transition)
  distill_only: true     # DAgger: no surrogate, no entropy; the critic still learns the generality rewards
  entropy_coef: 0.0
  schedule: fixed        # a regression: no KL to adapt to (the generality checkpoint stored the adaptive 7.6e-5)
  learning_rate: 5.0e-4
  max_log_std: -1.2      # the student explores with std <= 0.30 m/s around its own action (generality: 0.39)
