# tandem's generality recipe: ours (configs/ours.yaml, itself the paper's plus its rows of the ablation table) and
# what the hard benchmark (configs/benchmark_hard/) asks of a local policy, nothing else. Evaluate a policy trained
# here with --config configs/generality.yaml: it observes the motion channel, which paper.yaml leaves out.
base: ours.yaml

observation:
  motion:
    enabled: true        # dz = z(t) - z(t - 1 s): a moving box shows where it goes (paper: one height-map snapshot)

terrain:
  D_max: 0.15            # clutter up to 15 % at the last level (paper: 10 %)
  passages:
    chain_prob: 0.5      # half the gates from level 20 on have a second, offset gate behind them

curriculum:
  moving_boxes:
    prob: 0.5            # half the episodes from level 10 on hold 1-2 boxes crossing or meeting the path at 0.1-0.6 m/s
    free_courses: true   # a box's course keeps course_clearance beside it clear of static boxes: none drives through
                         # a gate or a wall (the first recipe's did, and the pair learnt that gates are where it is hit)
    course_clearance: 0.5  # 1.0 m keeps a box in 35 % of episodes, 0.5 m in 60 % (narrowest gates fewest)
    approach_max: 4.0    # a box waits at most 4 m before the meeting point (a cart leaving a doorway): short courses fit

sim:
  box_slots: 10          # two slots for the moving boxes beside the eight of ours

rewards:
  distance_penalty_cap: 5.0  # a box inside a body's safety radius costs at most 5 per body and step (d_min ~0.44 m
                             # from a base centre, already contact): a moving box that reaches a standing pair must not
                             # cost 400 a step, which drowned every other term (mean return -2600 in a first run)
