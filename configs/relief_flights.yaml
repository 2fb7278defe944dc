# The high level over relief, a third stage. configs/relief_carry.yaml meant a relief patch in 60-70 % of the
# sub-terrains, but a patch had to keep clear of its sub-terrain's gate and the gates fill their sub-terrains:
# its curricula held 1-5 patches in 180 sub-terrains (`tandem --config configs/relief_carry.yaml terrain`). The
# pair learnt single steps and mounds there and not a flight whose sides are cliffs (a ramp or stairs between
# walls: 0 % in the reduced order, the pair circles the waypoint on the landing). Here half the sub-terrains from
# level 5 on hold a patch in place of their gate, most of them ridges, most ridges stair ridges (risers up, a
# platform, risers down), and each ridge has lanes along it, up, over the platform and down, as a gate has lanes
# through it (terrain.relief.replace_gate_prob, flight_prob):
#   tandem --config configs/relief_flights.yaml --set seed=S train --out runs/relief_flights_sS \
#     --init models/ppo_relief.pt --iterations 150                        # (seeds 1, 2: models/seeds/ppo_relief_sS.pt)
# Measured for seed 3, with and without level_scaled (150 and 200 iterations): both lost the steps and mounds and
# learnt no flight (results/relief/flights_heights/); not shipped. The cliffs view (observation.relief: cliffs, the
# default; this overlay's base reads heights) takes the flights with no relief training.
base: relief_carry.yaml

terrain:
  relief:
    replace_gate_prob: 0.5
    level_scaled: true   # rises, steps, slopes and heights from their ranges' lower ends at level 5 up
    mound_prob: 0.3
    flight_prob: 0.6
    steps: [3.0, 6.0]
