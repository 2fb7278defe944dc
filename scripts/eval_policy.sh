#!/usr/bin/env bash
# The evaluation behind docs/results.md for one trained high-level policy: under today's defaults (the
# paper's three scenarios, the generalization and probe scenarios), under the first low-level model's values
# (lag 0.3 s, limits 2.0 / 3.0, noise 0.03), and on the full-body legged robots with and without the command
# filter. 100 trials of 70 s each, seeds 0-99. Usage: scripts/eval_policy.sh CHECKPOINT OUT_DIR [METHOD]
set -euo pipefail
cd "$(dirname "$0")/.."
policy=$1 out=$2 method=${3:-ppo}
tandem=build/tandem
mkdir -p "$out"
"$tandem" report --method "$method" --policy "$policy" --trials 100 --no-planners --out "$out/defaults"
"$tandem" --set locomotion.lag_tau_lin=0.3 --set locomotion.lag_tau_ang=0.3 --set locomotion.acc_limit_lin=2.0 \
  --set locomotion.acc_limit_ang=3.0 --set locomotion.cmd_noise_lin=0.03 --set locomotion.cmd_noise_ang=0.03 \
  report --method "$method" --policy "$policy" --trials 100 --no-planners --no-generalization --out "$out/old_low_level"
"$tandem" --config configs/full_body.yaml report --method "$method" --policy "$policy" --trials 100 --no-planners \
  --no-generalization --out "$out/full_body"
# No outside filter: no lag, and rate limits far above anything a 20 Hz command of +-0.8 can ask for.
"$tandem" --config configs/full_body.yaml --set locomotion.command_filter_tau=0 \
  --set locomotion.command_filter_acc_lin=100 --set locomotion.command_filter_acc_ang=100 \
  report --method "$method" --policy "$policy" --trials 100 --no-planners --no-generalization \
  --out "$out/full_body_no_filter"
