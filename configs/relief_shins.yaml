# Locomotion on relief, a sixth stage: keep the shanks, thighs and torso off the relief. The fifth stage
# (configs/relief_heading.yaml) climbs 15 cm stairs, but the legged pair it carries loses every collision-free trial on
# stairs to a shank or thigh against a riser or a nosing: 20-32 % of the pair's decisions on a flight have one
# (docs/results.md, "Relief, a fifth round"). Its collision term, legged_gym's -1 per touching body and step, costs
# a robot on a flight about 0.1 of the 0.67 per second it earns tracking, so stubbing a toe on each riser pays. Here
# it costs five times as much, from the fifth stage:
#   tandem --config configs/relief_shins.yaml train --task locomotion --out runs/relief_shins \
#     --init models/ablation/locomotion_relief_heading.pt --iterations 600
# Measured (49.5 min; not shipped, results/relief/governor/stage6_shins/): the term did not fall (0.074 touching
# bodies a step against stage 5's 0.078); alone it tracks flat ground and the 20 deg slope better (0.040, 0.079 m/s)
# and falls 5 times in 141 runs down 15 cm stairs; the pair behind the coupled governor falls more on two stair
# scenes (docs/results.md, "Relief, a sixth round").
base: relief_heading.yaml

locomotion_task:
  rewards:
    collision: -5.0
