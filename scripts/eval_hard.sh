#!/usr/bin/env bash
# The hard benchmark (configs/benchmark_hard/, 27 scenarios in 9 classes) as docs/results.md reports it:
#   OUT/generality: the shipped generality policy alone and under the global route, MAPPO (paper observation) and the
#                   full-map planner (kinematic, 1,500 samples, 10 trials);
#   OUT/ours:       the policy of configs/ours.yaml (no motion channel) alone and under the route;
#   OUT/distilled:  the shipped distilled policy (configs/generality_distill.yaml) alone and under the route;
#   OUT/walk:       the walk fine-tune of it (configs/walk.yaml, models/ppo_walk.pt) alone and under the route;
#   OUT/narrow:     the single-file fine-tune of the walk seeds (configs/narrow.yaml, models/ppo_narrow.pt, seed 3)
#                   alone and under the route;
#   OUT/dense:      the dense-clutter fine-tune of the single-file seeds (configs/dense.yaml, models/ppo_dense.pt,
#                   seed 1) alone and under the route;
#   OUT/mappo_distilled: MAPPO distilled from the same teachers (models/mappo_distilled.pt) alone and under the route.
# 50 trials per RL cell, seeds 0-49. Usage: scripts/eval_hard.sh [OUT] (default results/benchmark_hard)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results/benchmark_hard}
build/tandem --config configs/generality.yaml report --benchmark configs/benchmark_hard --policy models/ppo_generality.pt \
  --label ours_generality --route --mappo models/mappo.pt --mappo-config configs/paper.yaml --trials 50 \
  --planner-trials 10 --out "$out/generality"
build/tandem report --benchmark configs/benchmark_hard --policy models/ppo_centralized.pt --label ours_paper_obs --route \
  --no-planners --trials 50 --out "$out/ours"
build/tandem --config configs/generality.yaml report --benchmark configs/benchmark_hard --policy models/ppo_distilled.pt \
  --label distilled --route --no-planners --trials 50 --out "$out/distilled"
build/tandem --config configs/generality.yaml report --benchmark configs/benchmark_hard --policy models/ppo_walk.pt \
  --label walk_s1 --route --no-planners --trials 50 --out "$out/walk"
build/tandem --config configs/generality.yaml report --benchmark configs/benchmark_hard --policy models/ppo_narrow.pt \
  --label narrow_s3 --route --no-planners --trials 50 --out "$out/narrow"
build/tandem --config configs/generality.yaml report --benchmark configs/benchmark_hard --policy models/ppo_dense.pt \
  --label dense_s1 --route --no-planners --trials 50 --out "$out/dense"
build/tandem --config configs/generality.yaml report --benchmark configs/benchmark_hard --method mappo \
  --policy models/mappo_distilled.pt --label mappo_distilled --route --no-planners --trials 50 --out "$out/mappo_distilled"
