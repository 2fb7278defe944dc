# The high level over relief on a reduced order that knows what relief does to the legged robots (issue 25, item 3):
# locomotion.relief slows each base on slopes and stairs and trips it at the rates `tandem sysid --relief` fitted to
# the full-body robot walking head-on and sideways under the bar's pulls, so the high level learns the relief's cost
# without the full body. Relief patches as configs/relief_cliffs.yaml (half the gates from level 5 on, most of them
# stair ridges), no sideways penalty, no teachers:
#   tandem --config configs/relief_limits.yaml train --out runs/relief_limits_s1 --init models/ppo_dense.pt \
#     --iterations 100                      # -> models/ablation/ppo_relief_limits.pt (9.8 min, one thread)
# On the legged pair with a 14 cm swing apex and the third locomotion stage it halves the falls of
# models/ppo_dense.pt on every stair scene and reaches 35-65 % success on two of three, none collision-free (docs/results.md, "Relief, a third round").
base: dense.yaml

terrain:
  relief:
    first_level: 5
    replace_gate_prob: 0.5
    mound_prob: 0.3
    flight_prob: 0.6
    level_scaled: true
    steps: [3.0, 6.0]

locomotion:
  relief:
    enabled: true
    # `tandem --config configs/full_body_relief.yaml --set gait.swing_height=0.14 sysid --relief` (15 deg, 12 cm,
    # pulled, 300 s a walk; results/relief/limits/sysid_stage2_swing014_pulled.txt)
    slope_gain: [0.755, 0.778]
    slope_fall_per_m: [0.0, 0.0]
    stairs_gain: [0.368, 0.353, 1.262, 1.302]
    stairs_fall_per_m: [0.007, 0.013, 0.0, 0.007]

ppo:
  distill_coef: 0.0      # no teachers: theirs is the flat ground's answer
