# How the shipped generality policy is fine-tuned from the shipped policy of configs/ours.yaml: the generality recipe
# (configs/generality.yaml) plus four settings of the fine-tune itself, nothing else. The first fine-tune ran
# without them and lost the narrow passages (docs/results.md): it restarted the curriculum on levels 0-40, where the
# gaps are 2.3 m and wider, and its exploration noise grew from std 0.39 to 0.69 under the entropy bonus, so the
# skills that need precise commands decayed. With the first three settings below it still lost them within 50
# iterations (docs/results.md); the suspect is the critic, trained on ours.yaml's rewards, moving the actor before it
# knows the new ones, so the fourth trains the critic alone first. Evaluate with --config configs/generality.yaml.
base: generality.yaml

curriculum:
  init_max_level: 49     # envs start on every level, narrowest gaps included: the policy already solves them

ppo:
  entropy_coef: 0.0      # no entropy bonus: the policy starts trained, its noise must not grow (first fine-tune: 0.39 -> 0.69)
  max_log_std: -0.9      # std <= 0.41 m/s, about the starting policy's 0.39
  critic_warmup_iterations: 20  # the critic learns the new rewards (capped distance term, moving boxes) first
