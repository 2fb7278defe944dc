#!/usr/bin/env bash
# Writes docs/cli.md from the command line's own help: `tandem --help`, then `tandem VERB --help` for every verb
# and `tandem VERB SUBVERB --help` for every sub-verb, as `tandem --help` lists them (nothing is hard-coded but
# the short notes below). CTest's `cli_docs` (tests/app/cli_docs.cmake) fails when the flags of docs/cli.md and
# of the CLI drift apart; run this script after changing a flag.
#
#   scripts/cli_docs.sh [TANDEM [OUT]]     (defaults: build/tandem, docs/cli.md; run from anywhere)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

TANDEM=${1:-build/tandem}
OUT=${2:-docs/cli.md}
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-PASSIVE}  # tandem would restart itself to set it
if [[ ! -x "$TANDEM" ]]; then
  echo "cli_docs.sh: $TANDEM is not an executable (build it: cmake --build build --target tandem)" >&2
  exit 2
fi

# The help of `tandem ARGS...`, with the binary's path in the usage line written as plain `tandem`.
help_of() {
  "$TANDEM" "$@" --help | sed -E 's#^Usage: [^ ]*tandem( |$)#Usage: tandem\1#'
}

# The names listed under "Subcommands:" in a help text on stdin.
subcommands_of() {
  awk '/^Subcommands:/ { f = 1; next } f && /^$/ { f = 0 } f && /^  [a-z]/ { print $1 }'
}

# What the help does not say: outputs, seeding, where the verb is described (prose only; the flags are in the
# help text below it). Keyed by the verb path. The backticks are Markdown, not command substitution.
# shellcheck disable=SC2016
note_of() {
  case "$1" in
    "")
      cat <<'EOF'
`--config` names the config file (an overlay such as `configs/ours.yaml` or `configs/full_body.yaml` is
resolved against its `base:`, see [design.md](design.md#config-files-and-overlays)); `--set KEY=VALUE`
overrides one value after all files are read (dotted key, YAML value; repeatable), e.g.
`--set ppo.symmetry_augmentation=true`. Both go before the verb.
EOF
      ;;
    check)
      echo 'Loads the config and each scenario strictly; a scenario with a box on the start pose of a robot or of the bar, or a waypoint inside a static box, is refused. Prints `FILE: ok` per file. `--keys` prints every config key instead, with its kind, range and meaning, from the lists in the section headers (one declaration per key, docs/design.md).'
      ;;
    world)
      echo 'Writes the MJCF of the world (`build_world_mjcf`): with a scenario, its boxes and a keyframe `start`, ready for MuJoCo'"'"'s own viewer (`mujoco-simulate FILE.xml`, Debian package `mujoco-simulate`).'
      ;;
    terrain)
      echo 'Builds the curriculum terrain and the path library and writes `terrain.png` and `terrain.svg`; with `--json` also `terrain.json`: occupancy per level, path statistics and, for `terrain.layout: passages`, the passage counts and `narrow_gap_fraction_upper` (the share of paths over the upper half of the levels that cross a gap of at most 2.5 m).'
      ;;
    rollout)
      echo 'One recorded episode. Writes `trajectory.csv` (one row per high-level step: `t`, object and base poses `x, y, yaw`, the action, the reward, `d_min` of base1/base2/object, contact forces on base1/base2/bar, the bar-joint force, the next waypoint index), `trajectory.json` (metrics, per-term reward sums, samples), `rollout.png` and `rollout.svg`, and for `tandem render --replay DIR` `replay.json` (the full MuJoCo qpos, object pose and next waypoint at the control rate, the boxes, moving boxes per step and waypoints) with `world.xml`, the world they belong to.'
      ;;
    render)
      echo 'A video by MuJoCo'"'"'s own renderer (offscreen, EGL surfaceless: Mesa llvmpipe on the CPU where there is no GPU) encoded by `ffmpeg` (libx264, else MPEG-4): `--scenario` runs a rollout (as `tandem rollout`, `--seconds` its duration) and renders it, `--replay DIR` renders one that `tandem rollout` recorded. Both fidelities; the boxes, the waypoints (green, grey once passed), the object frame'"'"'s axes and a camera tracking the object (`render:` in configs/paper.yaml). Prints a progress line with the ETA and the time per frame; `--json` writes frames, size, codec, bytes, `ms_per_frame` and the wall times. Missing EGL or ffmpeg, a bad size, rate or extension: exit 2.'
      ;;
    train)
      echo 'PPO (or the MAPPO baseline) on the curriculum; `--task locomotion` trains the full-body robot'"'"'s locomotion policy instead (and also writes the frozen `.mlp`). One progress line per iteration, the same appended to `RUN/log.csv`, checkpoints `model_N.pt` and `latest.pt` (with the curriculum levels) every `train.save_interval` iterations and at the end, a clean stop with a checkpoint on Ctrl-C, and `RUN/config.yaml`, the resolved config (overlays and `--set` applied). An existing run in `--out` is refused unless `--resume` continues its curve or `--force` replaces it; `--init CKPT` fine-tunes from a checkpoint. See [design.md](design.md#learning).'
      ;;
    plot)
      echo 'Draws `learning_curves.png` and `.svg` of a run from its `log.csv`; of a shipped log `models/NAME.log.csv`, `NAME.learning_curves.png` and `.svg` (`tandem plot models --out DIR`: every shipped log).'
      ;;
    eval)
      echo 'Seeded trials with the deterministic policy: trial k draws its start jitter (+-0.1 m, +-5 deg) and its sensor and low-level noise from seed + k. Prints success rate, collision-free rate, path lengths over successes, time to goal and decisions per second; `--json` writes them. With `--method planner` the JSON adds `frequency_hz` (plans per second of wall-clock, one core) and `plans`.'
      ;;
    plan)
      echo 'One planner trial: `plan.png` and `plan.svg` (the first roadmap, the first plan, the executed trajectory) and `plan.json`.'
      ;;
    sysid)
      echo 'Records the full-body robot'"'"'s step responses, averages each over one stride and fits the reduced-order model'"'"'s lag, rate limits and noise (see [design.md](design.md#system-identification)).'
      ;;
    report)
      echo 'Evaluates on Empty, Corridor and Boxes the paper'"'"'s columns in its order (MAPPO when `--mappo` is given, planner local 100, local 1500, the policy, planner full 1500; RL methods 100 trials of 70 s, planners 10 without a time limit) and, for the policy, the generalization scenarios (corridors of 3.0/2.5/2.0 m, the moving box, bar lengths 1.5/2.5 m, mirrored Boxes). Writes `report.md`, `report.csv`, `report.json` and `boxes_trajectories.png/.svg`, with the paper'"'"'s numbers (`configs/paper_results.yaml`) beside ours.'
      ;;
    bench)
      echo 'Benchmarks; each sub-verb prints its figures and, with `--json`, writes them. `build/tandem_benchmarks` (Google Benchmark) times the pieces of the hot path: bare `mj_step`, one env step, the height map, a distance query.'
      ;;
    "bench env")
      echo 'High-level env throughput on one and two worker threads next to bare `mj_step` on the same worlds, and peak memory; with `--config configs/full_body.yaml` the full-body world.'
      ;;
    "bench policy")
      echo 'One decision (observation + policy, batch 1) next to a raw libtorch forward of the same network.'
      ;;
    "bench planner")
      echo 'One local re-plan before the first corridor of Boxes next to a bare OMPL PRM of the same size on the same region.'
      ;;
    "bench locomotion")
      echo 'The frozen locomotion policy on one robot: steady-state tracking of 17 held commands, falls under random commands, step responses, cost next to bare `mj_step`.'
      ;;
  esac
}

# Anchor of a heading "tandem bench env" as GitHub writes it.
anchor_of() { echo "$1" | tr ' ' '-'; }

top_help=$(help_of)
verbs=$(subcommands_of <<<"$top_help")

paths=("")
for v in $verbs; do
  paths+=("$v")
  for s in $(help_of "$v" | subcommands_of); do paths+=("$v $s"); done
done

tmp=$(mktemp)
trap 'rm -f "$tmp"' EXIT
{
  cat <<'EOF'
# The `tandem` command line

Generated by `scripts/cli_docs.sh` from `build/tandem --help` and `build/tandem VERB [SUBVERB] --help`; do not
edit the help blocks by hand (CTest's `cli_docs` fails when a flag here and a flag of the CLI disagree). Each
section gives every flag of one verb with its type and default (`=VALUE`), and a note on what the verb writes.

`tandem [--config FILE] [--set KEY=VALUE]... VERB ...`: `--config` defaults to `configs/paper.yaml`; every verb
runs on the full-body world with `--config configs/full_body.yaml`. Exit codes: 0 success; 2 bad user input (a
malformed config or scenario, a missing or corrupt file, an unknown flag, a value out of range), with a message
such as `tandem: error: bad.yaml:31: paths.R_wp must be > 0, got -1` on stderr. `--json [FILE]` writes a verb's
results as JSON to FILE, or to stdout when FILE is omitted or `-` (the human-readable lines then go to stderr).

EOF
  line="Verbs:"
  for p in "${paths[@]}"; do
    [[ -z "$p" ]] && continue
    line+=" [\`$p\`](#$(anchor_of "tandem $p")),"
  done
  echo "${line%,}."
  for p in "${paths[@]}"; do
    # shellcheck disable=SC2086  # the verb path splits into its words on purpose
    text=$(help_of $p)
    echo
    echo "## tandem${p:+ $p}"
    echo
    note=$(note_of "$p")
    if [[ -n "$note" ]]; then
      echo "$note"
      echo
    fi
    echo '```text'
    echo "$text"
    echo '```'
  done
} >"$tmp"
mkdir -p "$(dirname "$OUT")"
cp "$tmp" "$OUT"
echo "wrote $OUT (${#paths[@]} sections)"
