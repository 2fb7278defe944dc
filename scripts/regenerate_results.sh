#!/usr/bin/env bash
# Regenerates the files under results/ (and docs/cli.md) from the shipped models and today's code, target by target.
# results/README.md lists every generated file with its target here or, for an archived snapshot of earlier
# defaults, the command and commit that made it.
#
# Usage: scripts/regenerate_results.sh [--dry-run] [--list] [TARGET ...|all]   (no target: headline)
#   --list     the targets, what each writes and how long it took here
#   --dry-run  print the commands instead of running them
# The durations are this project's machine (2 cores, nothing else running unless said); `all` is their sum.
set -euo pipefail
cd "$(dirname "$0")/.."
tandem=${TANDEM:-build/tandem}

# name|writes|minutes measured here ("?": not timed in one go)|command (bash, run from the repository root)
targets=(
  "cli|docs/cli.md|0.6|scripts/cli_docs.sh"
  "headline|results/report_ours/|1.0|$tandem report --policy models/ppo_centralized.pt --mappo models/mappo.pt --trials 100 --out results/report_ours"
  "benchmark_hard|results/benchmark_hard/{generality,ours}/|?|scripts/eval_hard.sh results/benchmark_hard"
  "seeds|results/seeds/s{1,2,3}/|?|for s in 1 2 3; do p=models/seeds/ppo_ours_s\$s.pt; [ \$s = 1 ] && p=models/ppo_centralized.pt; scripts/eval_policy.sh \$p results/seeds/s\$s && scripts/validate_policy.sh \$p ppo > results/seeds/s\$s/validation.txt; done"
  "deploy|results/deploy/*.json|?|scripts/eval_deploy.sh models/ppo_centralized.pt results/deploy"
  "sysid|results/sysid.json|0.1|$tandem sysid --json results/sysid.json"
  "bench|results/bench_{env,env_full_body,policy,planner,locomotion}.json|?|$tandem bench env --repeats 5 --json results/bench_env.json \
    && $tandem --config configs/full_body.yaml bench env --repeats 3 --memory-envs 256 --json results/bench_env_full_body.json \
    && $tandem bench policy --policy models/ppo_centralized.pt --json results/bench_policy.json \
    && $tandem bench planner --samples 1500 --repeats 11 --json results/bench_planner.json \
    && $tandem bench locomotion --figure docs/figures/locomotion_steps.svg --json results/bench_locomotion.json"
)

field() { cut -d'|' -f"$2" <<<"$1"; }

list() {
  printf '%-15s %-48s %s\n' target writes minutes
  for t in "${targets[@]}"; do printf '%-15s %-48s %s\n' "$(field "$t" 1)" "$(field "$t" 2)" "$(field "$t" 3)"; done
}

dry=false
names=()
for a in "$@"; do
  case $a in
    --list) list; exit 0 ;;
    --dry-run) dry=true ;;
    -h | --help) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "regenerate_results.sh: unknown flag '$a' (flags: --list, --dry-run)" >&2; exit 2 ;;
    *) names+=("$a") ;;
  esac
done
[[ ${#names[@]} -eq 0 ]] && names=(headline)
if [[ ${names[*]} == all ]]; then
  names=()
  for t in "${targets[@]}"; do names+=("$(field "$t" 1)"); done
fi

selected=()
for n in "${names[@]}"; do
  found=""
  for t in "${targets[@]}"; do [[ $(field "$t" 1) == "$n" ]] && found=$t; done
  if [[ -z $found ]]; then
    echo "regenerate_results.sh: unknown target '$n'; the targets:" >&2
    list >&2
    exit 2
  fi
  selected+=("$found")
done

[[ $dry == false && ! -x $tandem ]] && { echo "regenerate_results.sh: no $tandem: run 'make build' first" >&2; exit 2; }
total=0
untimed=0  # targets not timed here ("?")
for t in "${selected[@]}"; do
  m=$(field "$t" 3)
  if [[ $m == "?" ]]; then untimed=$((untimed + 1)); else total=$(awk -v a="$total" -v b="$m" 'BEGIN { print a + b }'); fi
done
summary="$total min"
[[ $untimed -gt 0 ]] && summary="$summary + $untimed target(s) not timed"
start=$(date +%s)
k=0
for t in "${selected[@]}"; do
  k=$((k + 1))
  name=$(field "$t" 1) minutes=$(field "$t" 3) cmd=$(field "$t" 4-)
  took=$([[ $minutes == "?" ]] && echo "not timed here" || echo "about $minutes min here")
  echo "[$k/${#selected[@]}] $name -> $(field "$t" 2) ($took; all selected: $summary)"
  if [[ $dry == true ]]; then
    echo "  $cmd"
    continue
  fi
  t0=$(date +%s)
  bash -c "$cmd"
  echo "[$k/${#selected[@]}] $name done in $(( $(date +%s) - t0 )) s (elapsed $(( $(date +%s) - start )) s)"
done
