#!/usr/bin/env bash
# One seed of the generality recipe after its teachers, in one run: the distillation of the two teachers
# (configs/generality_distill.yaml, 200 iterations from the generality seed), the walk fine-tune (configs/walk.yaml,
# 150), the single-file fine-tune (configs/narrow.yaml, 100) and the dense-clutter fine-tune (configs/dense.yaml,
# 100), each from the last one's final checkpoint, with the timings of each stage. The teachers
# (models/ppo_centralized.pt, models/ppo_generality.pt) and the generality seed it starts from are inputs, trained
# before (docs/training.md).
# Usage: scripts/train_recipe.sh SEED OUT [INIT]   (INIT: the generality seed; default models/ppo_generality.pt)
# TANDEM names the binary (default build/tandem). Each stage uses the configs' 2 threads: run it alone.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 2 ]; then
  echo "usage: scripts/train_recipe.sh SEED OUT [INIT]" >&2
  exit 2
fi
seed=$1 out=$2 init=${3:-models/ppo_generality.pt}
tandem=${TANDEM:-build/tandem}
teachers=(--teacher models/ppo_centralized.pt --teacher-moving models/ppo_generality.pt)
t0=$(date +%s)
stage() {  # NAME CONFIG ITERATIONS INIT
  local s=$(date +%s)
  "$tandem" --config "$2" --set seed="$seed" train --out "$out/$1" --init "$4" "${teachers[@]}" --iterations "$3"
  echo "recipe: $1 ($2, $3 iterations) took $(($(date +%s) - s)) s, $(($(date +%s) - t0)) s in all"
}
stage distill configs/generality_distill.yaml 200 "$init"
stage walk configs/walk.yaml 150 "$out/distill/model_200.pt"
stage narrow configs/narrow.yaml 100 "$out/walk/model_150.pt"
stage dense configs/dense.yaml 100 "$out/narrow/model_100.pt"
echo "recipe: seed $seed done in $(($(date +%s) - t0)) s: $out/dense/model_100.pt"
