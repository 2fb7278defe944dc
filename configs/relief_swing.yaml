# Locomotion on relief, a third stage: higher swings. The second stage (models/locomotion_relief.*) stalled at 12 cm
# stairs: `tandem sysid --relief` measured it at 0.064 m/s up 12 cm stairs commanded 0.5 (0.14x its flat speed).
# The foot-trajectory generator's swing apex was the flat policy's 8 cm; the same policy with a 14 cm apex, untrained,
# climbs those stairs at 0.233 m/s (`tandem --config configs/full_body_relief.yaml --set gait.swing_height=0.14
# bench locomotion --relief --stair-rise 0.12`). This stage trains the policy under that apex, from the second stage:
#   tandem --config configs/relief_swing.yaml train --task locomotion --out runs/relief_swing \
#     --init models/locomotion_relief.pt --iterations 1000      # -> models/ablation/locomotion_relief_swing.*
# Measured (60.2 min): level 6.4-6.7 of 9 throughout; 12 cm stairs up at 0.230 m/s (the untrained apex 0.233),
# 15 cm up 11 falls in 59 runs, flat stride RMS 0.098 (stage 2: 0.079). Not shipped (docs/results.md, "Relief, a
# third round").
base: relief_low_noise.yaml

gait:
  swing_height: 0.14     # apex of the swing-height curve, m (flat: 0.08)

locomotion_task:
  relief:
    init_level_max: 6    # the second stage ended at level 6.3 of 9
