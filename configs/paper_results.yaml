# The paper's results table, transcribed exactly: Table I (label tab:avg_lengths_success_fullwidth), "Success rate
# (SR), execution frequency (f), and average path lengths for succesful trials of agent1, agent2, and the object
# (mean +- std, in m) across experiments. The optimization-based planner is evaluated with local map knowledge for
# different n_samples and with full map knowledge using n_samples = 1500."
# "RL methods are evaluated over 100 trials of 70 s each, while the optimization-based baseline is evaluated over
# 10 trials with unconstrained duration."
#
# Layout: scenario -> method -> cell. success_rate is the printed SR as a fraction; frequency is the text as printed
# ($10^{-2}$ Hz written 1e-2 Hz; "--" where the paper gives none); L_agent1, L_agent2, L_obj are the path lengths
# of agent 1, agent 2 and the object over successful trials, mean and std in metres.
# Methods (the table's columns, left to right):
#   mappo               MAPPO (decentralized RL baseline)
#   planner_local_100   Opt.-based Local, n_samples 100
#   planner_local_1500  Opt.-based Local, n_samples 1500
#   ours                Ours (centralized PPO; tandem's "ppo")
#   planner_full_1500   Opt.-based Full, n_samples 1500
# Read by tandem report (src/report/report.h, load_paper_results): every key of a cell is required; unknown
# scenarios, methods and keys are errors.

empty:
  mappo:
    success_rate: 1.00
    frequency: "20 Hz"
    L_agent1: {mean: 9.09, std: 0.11}
    L_agent2: {mean: 9.04, std: 0.08}
    L_obj: {mean: 9.02, std: 0.06}
  planner_local_100:
    success_rate: 1.00
    frequency: "1e-2 Hz"
    L_agent1: {mean: 10.10, std: 1.05}
    L_agent2: {mean: 9.67, std: 0.76}
    L_obj: {mean: 8.75, std: 0.26}
  planner_local_1500:
    success_rate: 1.00
    frequency: "1e-3 Hz"
    L_agent1: {mean: 9.64, std: 0.74}
    L_agent2: {mean: 9.82, std: 0.81}
    L_obj: {mean: 8.98, std: 0.39}
  ours:
    success_rate: 1.00
    frequency: "20 Hz"
    L_agent1: {mean: 8.00, std: 0.14}
    L_agent2: {mean: 8.48, std: 0.14}
    L_obj: {mean: 8.15, std: 0.05}
  planner_full_1500:
    success_rate: 1.00
    frequency: "--"
    L_agent1: {mean: 8.65, std: 0.01}
    L_agent2: {mean: 8.65, std: 0.01}
    L_obj: {mean: 8.65, std: 0.01}

corridor:
  mappo:
    success_rate: 0.81
    frequency: "20 Hz"
    L_agent1: {mean: 7.49, std: 0.60}
    L_agent2: {mean: 8.04, std: 0.62}
    L_obj: {mean: 7.07, std: 0.50}
  planner_local_100:
    success_rate: 0.30
    frequency: "1e-2 Hz"
    L_agent1: {mean: 9.17, std: 2.08}
    L_agent2: {mean: 9.31, std: 1.24}
    L_obj: {mean: 7.43, std: 0.65}
  planner_local_1500:
    success_rate: 0.90
    frequency: "1e-3 Hz"
    L_agent1: {mean: 8.50, std: 0.93}
    L_agent2: {mean: 8.21, std: 0.96}
    L_obj: {mean: 7.26, std: 0.21}
  ours:
    success_rate: 0.99
    frequency: "20 Hz"
    L_agent1: {mean: 8.77, std: 0.30}
    L_agent2: {mean: 8.80, std: 0.50}
    L_obj: {mean: 7.95, std: 0.21}
  planner_full_1500:
    success_rate: 1.00
    frequency: "--"
    L_agent1: {mean: 9.06, std: 0.89}
    L_agent2: {mean: 9.38, std: 0.92}
    L_obj: {mean: 7.63, std: 0.29}

boxes:
  mappo:
    success_rate: 0.16
    frequency: "20 Hz"
    L_agent1: {mean: 15.42, std: 3.18}
    L_agent2: {mean: 16.62, std: 2.53}
    L_obj: {mean: 14.06, std: 2.67}
  planner_local_100:
    success_rate: 0.30
    frequency: "1e-2 Hz"
    L_agent1: {mean: 10.89, std: 1.03}
    L_agent2: {mean: 12.27, std: 1.79}
    L_obj: {mean: 10.48, std: 1.26}
  planner_local_1500:
    success_rate: 0.80
    frequency: "1e-3 Hz"
    L_agent1: {mean: 11.27, std: 1.61}
    L_agent2: {mean: 12.01, std: 1.82}
    L_obj: {mean: 9.62, std: 1.20}
  ours:
    success_rate: 0.99
    frequency: "20 Hz"
    L_agent1: {mean: 10.42, std: 1.87}
    L_agent2: {mean: 8.82, std: 1.69}
    L_obj: {mean: 8.78, std: 1.54}
  planner_full_1500:
    success_rate: 1.00
    frequency: "--"
    L_agent1: {mean: 12.20, std: 1.97}
    L_agent2: {mean: 12.47, std: 1.39}
    L_obj: {mean: 11.03, std: 1.37}
