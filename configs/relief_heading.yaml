# Locomotion on relief, a fifth stage: legged_gym's heading commands and its distance game. The fourth stage
# (configs/relief_scan.yaml) stopped at curriculum level 6.6 of 9 and stood in front of 15 cm risers: its commands were
# redrawn every second in any direction, so a climb was rarely asked for long, and its game promoted on the mean
# tracking term, which a robot standing before a riser commanded 0.5 m/s still earns at 0.37 (between the demotion's
# 0.25 and the promotion's 0.5: its level holds and nothing pushes it up the stairs). Here half of the episodes walk
# one world heading out across their tile at 0.3-0.8 m/s, turning to face it; such an episode moves up a level when
# it reaches the tile's edge and down when it falls or walks out less than half of its commanded way (legged_gym's
# terrain curriculum). The other half keep random commands and the tracking game, so that the policy still follows
# the high level's commands in any direction. From the fourth stage:
#   tandem --config configs/relief_heading.yaml train --task locomotion --out runs/relief_heading \
#     --init models/ablation/locomotion_relief_scan.pt --iterations 800
# Measured (52.6 min; iteration 800 is models/ablation/locomotion_relief_heading.*, not shipped): 20 deg slope
# 0.094 m/s with 0 falls (stage 4: 0.177); 15 cm stairs up 1 fall in 52 runs at 0.12 m/s (3 / 52 at 0.06), down 1 /
# 142 (10 / 149); 12 cm stairs up at 0.34 m/s (0.16). The legged pair under models/ablation/ppo_relief_limits.pt:
# 45 % success on 6 x 12 cm with 40 falls per 1,000 s (docs/results.md, "Relief, a fifth round").
base: relief_scan.yaml

locomotion_task:
  relief:
    heading_command_prob: 0.5
    init_level_max: 6    # the fourth stage ended at level 6.6 of 9
