# The high level over relief behind the relief governor (locomotion.governor, docs/design.md "Relief"): on a slope
# or stairs each base's command is clipped to an envelope the legged robots take, and with `coupled` both bases get
# the tighter of their two, since the bar makes the one on the floor push or drag the one on the steps. Untrained
# behind it, the legged pair under models/ablation/ppo_relief_limits.pt falls 0.6-6.3 times per 1,000 s on the
# three stair scenes governed together, against 10-34 governed apart (30 trials; docs/results.md, "Relief, a sixth
# round"). Here the reduced-order high level learns behind the same clip, on relief limits refit to the fifth
# locomotion stage:
#   tandem --config configs/relief_governor.yaml train --out runs/relief_governor \
#     --init models/ablation/ppo_relief_limits.pt --iterations 100   # 6.9 min, two threads
# Measured on the legged pair behind the same governor, 30 trials: fewer falls (0.6-3.2 per 1,000 s) and no more
# success than the policy it started from (87 % between the boxes, 23 % on the flight); not shipped. Run the pair with
# the governor in both worlds: SETS="... locomotion.governor.enabled=true ..." scripts/eval_relief.sh.
base: relief_limits.yaml

locomotion:
  relief:
    # `tandem --config configs/full_body_relief.yaml --set gait.swing_height=0.14 --set quadruped.height_scan.enabled=true
    # --set locomotion.policy=models/ablation/locomotion_relief_heading.mlp sysid --relief` (15 deg, 12 cm, pulled,
    # 300 s a walk; results/relief/governor/sysid_stage5.txt): the fifth locomotion stage climbs faster than the second
    slope_gain: [1.088, 0.835]
    slope_fall_per_m: [0.0, 0.0]
    stairs_gain: [0.623, 0.346, 1.048, 1.179]
    stairs_fall_per_m: [0.020, 0.007, 0.007, 0.0]
  governor:
    enabled: true
    coupled: true
    slope_command_max: [0.8, 0.4, 0.5]
    stairs_command_max: [0.3, 0.1, 0.2]
