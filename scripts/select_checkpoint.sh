#!/usr/bin/env bash
# Checkpoint selection on the validation scenarios (configs/validation/), never on the paper's benchmark:
# every checkpoint model_N.pt of a run with N >= FROM is evaluated on each validation scenario (TRIALS trials,
# seeds from SEED, disjoint from the benchmark's 0..99), and the one with the highest mean success wins (ties:
# the later iteration). Only every STEP-th iteration is tried. Writes RUN/selection.csv and copies the winner
# to RUN/selected.pt.
#   scripts/select_checkpoint.sh RUN [FROM=1000] [TRIALS=30] [SEED=2000] [METHOD=ppo] [STEP=50]
set -euo pipefail
run=${1:?usage: scripts/select_checkpoint.sh RUN [FROM] [TRIALS] [SEED] [METHOD] [STEP]}
from=${2:-1000}
trials=${3:-30}
seed=${4:-2000}
method=${5:-ppo}
step=${6:-50}
tandem=${TANDEM:-build/tandem}
scenarios=(configs/validation/*.yaml)
checkpoints=$(ls "$run"/model_*.pt | sed -E 's/.*model_([0-9]+)\.pt/\1/' | sort -n | awk -v f="$from" -v s="$step" '$1 >= f && $1 % s == 0')
n=$(echo "$checkpoints" | wc -w)
tmp=$(mktemp -d)
header="iteration,mean_success"
for s in "${scenarios[@]}"; do header="$header,$(basename "$s" .yaml)"; done
echo "$header" > "$run/selection.csv"
best=-1 best_it=0 k=0 t0=$(date +%s)
for it in $checkpoints; do
  k=$((k + 1))
  row="$it" sum=0
  for s in "${scenarios[@]}"; do
    "$tandem" eval --method "$method" --policy "$run/model_$it.pt" --scenario "$s" --trials "$trials" \
      --seed "$seed" --json "$tmp/r.json" > /dev/null 2>&1
    sr=$(python3 -c "import json,sys; print(round(100 * json.load(open(sys.argv[1]))['success_rate'], 1))" "$tmp/r.json")
    row="$row,$sr"
    sum=$(python3 -c "print($sum + $sr)")
  done
  mean=$(python3 -c "print(round($sum / ${#scenarios[@]}, 2))")
  echo "$it,$mean${row#"$it"}" >> "$run/selection.csv"
  if python3 -c "import sys; sys.exit(0 if $mean >= $best else 1)"; then best=$mean best_it=$it; fi
  el=$(( $(date +%s) - t0 ))
  printf 'checkpoint %5d (%d/%d): validation success %6.2f %% | best %d (%.2f %%) | ETA %d s\n' \
    "$it" "$k" "$n" "$mean" "$best_it" "$best" $(( el * (n - k) / k ))
done
cp "$run/model_$best_it.pt" "$run/selected.pt"
echo "selected model_$best_it.pt (mean validation success $best %) -> $run/selected.pt; table in $run/selection.csv"
rm -rf "$tmp"
