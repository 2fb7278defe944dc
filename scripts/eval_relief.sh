#!/usr/bin/env bash
# The relief scenarios (configs/relief/*.yaml) as docs/results.md reports them: per scenario, the legged pair
# (configs/full_body_relief.yaml: full-body robots, the locomotion policy LOCOMOTION) under the high-level policy
# POLICY, and beside it the reduced-order prediction (REDUCED, default configs/generality.yaml: the planar bases,
# which do not climb; relief reaches them through the height map, and with REDUCED=configs/relief_limits.yaml also
# through its sysid-fitted slowdowns and falls). SR, collision-free SR, falls per 1,000 s, time to goal, for both;
# for the legged pair also the obstacle-free SR (a leg or torso on the relief allowed) and the share of decisions
# with such a ground contact;
# one JSON per cell in OUT, the table on stdout. TRIALS trials per cell (default 30), seeds 0 on.
# Usage: scripts/eval_relief.sh POLICY [LOCOMOTION] [OUT] [TRIALS]
#   (defaults models/locomotion_relief.mlp, results/relief, 30). TANDEM names the binary (default build/tandem);
#   SETS holds space-separated config overrides for both worlds (e.g. SETS="observation.relief=none": the
#   ablation whose height map holds the boxes alone).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ $# -lt 1 ]; then
  echo "usage: scripts/eval_relief.sh POLICY [LOCOMOTION] [OUT] [TRIALS]" >&2
  exit 2
fi
policy=$1 locomotion=${2:-models/locomotion_relief.mlp} out=${3:-results/relief} trials=${4:-30}
tandem=${TANDEM:-build/tandem}
reduced=${REDUCED:-configs/generality.yaml}
sets=()
for kv in ${SETS:-}; do sets+=(--set "$kv"); done
mkdir -p "$out"
printf '| scenario | SR full body | CF-SR full body | obstacle-free | ground contact | falls / 1,000 s | time to goal [s] | SR reduced order | CF-SR reduced order | falls / 1,000 s | time to goal [s] |\n'
printf '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n'
for sc in configs/relief/*.yaml; do
  name=$(basename "$sc" .yaml)
  "$tandem" --config configs/full_body_relief.yaml --set locomotion.policy="$locomotion" "${sets[@]}" eval --method ppo \
    --policy "$policy" --scenario "$sc" --trials "$trials" --json "$out/${name}_full_body.json" 2>/dev/null >/dev/null
  "$tandem" --config "$reduced" "${sets[@]}" eval --method ppo --policy "$policy" --scenario "$sc" \
    --trials "$trials" --json "$out/${name}_reduced_order.json" 2>/dev/null >/dev/null
  f="$out/${name}_full_body.json" r="$out/${name}_reduced_order.json"
  falls() { jq 'if .simulated_s > 0 then 1000 * .falls / .simulated_s else 0 end' "$1"; }
  to_goal() { jq -r 'if .time_to_goal_s.n > 0 then "\(.time_to_goal_s.mean * 10 | round / 10)" else "-" end' "$1"; }
  printf '| %s | %.0f %% | %.0f %% | %.0f %% | %.1f %% | %.2f | %s | %.0f %% | %.0f %% | %.2f | %s |\n' "$name" \
    "$(jq '100 * .success_rate' "$f")" "$(jq '100 * .collision_free_success_rate' "$f")" \
    "$(jq '100 * .obstacle_free_success_rate' "$f")" "$(jq '100 * .ground_contact_fraction' "$f")" "$(falls "$f")" \
    "$(to_goal "$f")" "$(jq '100 * .success_rate' "$r")" "$(jq '100 * .collision_free_success_rate' "$r")" \
    "$(falls "$r")" "$(to_goal "$r")"
done
