#!/usr/bin/env bash
# The deployment table of docs/results.md (the deploy pipeline): a policy on Empty / Corridor / Boxes through the env's own
# observation, and through the deploy pipeline with privileged and onboard perception at 0 / 50 / 100 / 200 ms,
# each with latency compensation on and off; 100 trials of 70 s per cell (seeds 0-99). Writes OUT_DIR/*.json and
# prints the Markdown table (scripts/deploy_table.py). Usage: scripts/eval_deploy.sh POLICY.pt OUT_DIR [TRIALS]
set -euo pipefail
cd "$(dirname "$0")/.."
policy=$1 out=$2 trials=${3:-100}
tandem=build/tandem
mkdir -p "$out"
for s in empty corridor boxes; do
  sc=configs/scenarios/$s.yaml
  "$tandem" eval --policy "$policy" --scenario "$sc" --trials "$trials" --json "$out/${s}_env.json" >/dev/null
  for comp in true false; do
    tag=$([[ $comp == true ]] && echo comp || echo nocomp)
    set_comp=(--set "deploy.latency_compensation=$comp")
    "$tandem" "${set_comp[@]}" eval --policy "$policy" --scenario "$sc" --trials "$trials" --perception privileged \
      --latency-ms 100 --json "$out/${s}_privileged_100_$tag.json" >/dev/null
    for l in 0 50 100 200; do
      "$tandem" "${set_comp[@]}" eval --policy "$policy" --scenario "$sc" --trials "$trials" --perception onboard \
        --latency-ms "$l" --json "$out/${s}_onboard_${l}_$tag.json" >/dev/null
      echo "$(date +%T) $s onboard $l ms, compensation $comp" >&2
    done
  done
done
/usr/bin/env python3 scripts/deploy_table.py "$out"
