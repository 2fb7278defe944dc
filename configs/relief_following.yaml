# Locomotion on relief, a seventh stage: the trajectory generator follows the relief. Up to the fifth stage
# (configs/relief_heading.yaml) the TG's feet walk a flat floor and the policy's joint residuals alone find every
# tread. One robot alone touches the relief with a shank, thigh or torso in 8 % of its policy steps up 12 cm stairs
# and 26 % down them (`bench locomotion --relief`, "leg contact"), and the legged pair on the flight in 34-41 % of
# its decisions, mostly a front shank lying on a nosing (docs/results.md, "Relief, a seventh round"). Here each TG
# foot aims at the ground under its landing point relative to the ground under the hips, and a swing clears the
# highest ground on its path (gait.terrain_following, docs/design.md "Relief"), read from the relief as the height
# scan reads it. The policy's residuals were learnt over the flat TG, so it is fine-tuned from the fifth stage:
#   tandem --config configs/relief_following.yaml train --task locomotion --out runs/relief_following \
#     --init models/ablation/locomotion_relief_heading.pt --iterations 500
# Measured (27.4 min alone on 2 threads; not shipped, results/relief/following/stage7/): the curriculum climbed from
# level 2.9 to 5.0 (the sixth stage from the same start: 6.7 by iteration 200). Alone it falls 39 times in 43 runs up
# 12 cm stairs (stage 5: 0) and stands at the top of 12 cm stairs down (0.04 m/s); the legged pair touches the relief
# in more of its decisions (47-55 % against 35-36 %) and succeeds less (docs/results.md, "Relief, a seventh round").
base: relief_heading.yaml

gait:
  terrain_following: true
