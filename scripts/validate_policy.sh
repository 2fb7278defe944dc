#!/usr/bin/env bash
# Mean collision-free success (and success) of a policy over configs/validation/*.yaml, 30 trials each with
# seeds 2000+ (never the benchmark's seeds or scenarios): the rule that picks which seed's final checkpoint ships.
# Usage: scripts/validate_policy.sh CHECKPOINT [METHOD] [CONFIG]   (CONFIG: the config the policy observes under,
# e.g. configs/generality.yaml for a policy with the motion channel; default configs/paper.yaml). TANDEM names the
# binary (default build/tandem); VALIDATION another set (configs/validation_hard: 27 scenes of the hard benchmark's
# classes, the rule of configs/walk.yaml's seeds) and ROUTE the route above the policy (none, global, explored).
set -euo pipefail
cd "$(dirname "$0")/.."
policy=$1 method=${2:-ppo} config=${3:-configs/paper.yaml}
tandem=${TANDEM:-build/tandem} validation=${VALIDATION:-configs/validation} route=${ROUTE:-none}
cf=0 sr=0 n=0
for sc in "$validation"/*.yaml; do
  j=$("$tandem" --config "$config" eval --method "$method" --policy "$policy" --scenario "$sc" --trials 30 --seed 2000 \
    --route "$route" --json 2>/dev/null)
  cf=$(jq -n "$cf + $(jq .collision_free_success_rate <<<"$j")")
  sr=$(jq -n "$sr + $(jq .success_rate <<<"$j")")
  n=$((n + 1))
  printf '%-40s SR %5.3f  CF-SR %5.3f\n' "$sc" "$(jq .success_rate <<<"$j")" "$(jq .collision_free_success_rate <<<"$j")"
done
printf 'mean over %d scenarios of %s (route %s): SR %.4f  CF-SR %.4f  (%s)\n' "$n" "$validation" "$route" \
  "$(jq -n "$sr / $n")" "$(jq -n "$cf / $n")" "$policy"
