#!/usr/bin/env bash
# Hostile input, values, budgets and runs (docs/hostile_input.md): every case runs build/tandem (or $TANDEM) from the
# repository root with a time limit and checks its exit code, a part of its stderr and, where the verb was refused,
# that it left nothing behind. Prints PASS/FAIL per case and the totals; exits 1 when any case fails.
#   scripts/hostile/values.sh [-v]      (-v: print the stderr of failing cases)
set -u
cd "$(dirname "$0")/../.."
TANDEM=${TANDEM:-$PWD/build/tandem}
[ -x "$TANDEM" ] || { echo "no tandem binary at $TANDEM (build it, or set TANDEM)"; exit 2; }
VERBOSE=0
[ "${1:-}" = "-v" ] && VERBOSE=1
T=$(mktemp -d /tmp/tandem_hostile_values.XXXXXX)
trap 'rm -rf "$T"' EXIT
PAPER=$PWD/configs/paper.yaml
EMPTY=configs/scenarios/empty.yaml
BOXES=configs/scenarios/boxes.yaml
pass=0
fail=0
LIMIT=10

# run NAME RC 'STDERR PART' ARGS...: tandem ARGS must exit RC within $LIMIT s with PART in its stderr.
run() {
  local name=$1 want=$2 part=$3
  shift 3
  local start=$SECONDS
  timeout -k 2 "$LIMIT" "$TANDEM" "$@" >"$T/out" 2>"$T/err"
  local rc=$? took=$((SECONDS - start))
  if [ "$rc" = "$want" ] && { [ -z "$part" ] || grep -qF -- "$part" "$T/err"; }; then
    pass=$((pass + 1))
    printf 'PASS  %-34s exit %s, %ss\n' "$name" "$rc" "$took"
  else
    fail=$((fail + 1))
    printf 'FAIL  %-34s exit %s (want %s)%s, %ss\n' "$name" "$rc" "$want" \
      "$([ -n "$part" ] && ! grep -qF -- "$part" "$T/err" && echo ", stderr lacks '$part'")" "$took"
    [ "$VERBOSE" = 1 ] && sed 's/^/      /' "$T/err" | tail -5
  fi
}
# absent NAME PATH: a refused verb left nothing at PATH.
absent() {
  if [ -e "$2" ]; then
    fail=$((fail + 1))
    printf 'FAIL  %-34s left %s behind\n' "$1" "$2"
  else
    pass=$((pass + 1))
    printf 'PASS  %-34s nothing left at %s\n' "$1" "${2#$T/}"
  fi
}
# same NAME FILE TEXT: a refused verb left FILE as it found it.
same() {
  if [ "$(cat "$2" 2>/dev/null)" = "$3" ]; then
    pass=$((pass + 1))
    printf 'PASS  %-34s %s unchanged\n' "$1" "${2#$T/}"
  else
    fail=$((fail + 1))
    printf 'FAIL  %-34s %s changed\n' "$1" "$2"
  fi
}
overlay() { printf 'base: %s\n%b\n' "$PAPER" "$2" >"$T/$1.yaml"; }
scenario() { printf 'name: %s\nduration_s: 10\nstart: {x: 0, y: 0}\n%b\n' "$1" "$2" >"$T/$1.yaml"; }
free_kib=$(awk '/^MemAvailable:/ {print $2}' /proc/meminfo)

echo "== the issue's reproducers"
if [ "${free_kib:-0}" -lt 50000000 ]; then
  run repro_num_envs_65536 2 "num_envs = 65536 envs needs about" --set num_envs=65536 --set ppo.num_steps_per_env=4 \
    train --out "$T/mem" --iterations 1
  absent repro_num_envs_65536_left "$T/mem"
  run repro_bench_memory_envs 2 "--memory-envs 65536 needs" bench env --memory-envs 65536 --envs 2 --steps 2
fi
run repro_snapshot_every 2 "--snapshot-every 1e-12 draws" rollout --scenario $BOXES --snapshot-every 1e-12 --out "$T/snap"
absent repro_snapshot_every_left "$T/snap"
LIMIT=120 run repro_plan_1e6_samples 0 "" plan --scenario $BOXES --samples 1000000 --out "$T/plan"
overlay dup_l "system:\n  L: 2.5\n  L: 3.0"
run repro_overlay_duplicate_key 2 "dup_l.yaml:4: duplicate key 'system.L'" --config "$T/dup_l.yaml" check
overlay dup_sys "system:\n  L: 2.5\nsystem:\n  bar_mass: 3"
run repro_overlay_duplicate_map 2 "duplicate key 'system'" --config "$T/dup_sys.yaml" check
scenario tiny_side "waypoints: [[5, 0]]\nobstacles:\n  - {x: 5, y: 5, size_x: 1e-300, size_y: 1, height: 1}"
run repro_box_side_1e-300 2 "size_x must be in [0.05, 50], got 1e-300" world --scenario "$T/tiny_side.yaml" \
  --export "$T/tiny.xml"
absent repro_box_side_export_left "$T/tiny.xml"
scenario flat "waypoints: [[5, 0]]\nobstacles:\n  - {x: 5, y: 5, size_x: 1, size_y: 1, height: 1e-300}"
run repro_box_height_1e-300 2 "height must be in [0.05, 10]" check "$T/flat.yaml"
printf 'name: s\nduration_s: 1e-9\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n' >"$T/short.yaml"
run repro_duration_s_1e-9 2 "duration_s must be in [1, 1800], got 1e-9" check "$T/short.yaml"
run repro_eval_duration_1e-9 2 "--duration: must be in [1, 1800]" eval --method scripted --scenario $EMPTY \
  --duration 1e-9
/usr/bin/python3 - "$PWD/models/locomotion.mlp" "$T" <<'PY'
import hashlib, struct, sys
data = open(sys.argv[1], "rb").read()
payload = bytearray(data[:-79])
def save(name, p):
    p = bytes(p)
    open(f"{sys.argv[2]}/{name}", "wb").write(p + b"tandem-sha256:" + hashlib.sha256(p).hexdigest().encode() + b"\n")
lid = struct.unpack_from("<i", payload, 12)[0]
at = 16 + lid + 4                     # obs_mean's size
n = struct.unpack_from("<i", payload, at)[0]
clip = at + 4 + 4 * n + 4 + 4 * n     # past obs_mean and obs_denom
a = struct.unpack_from("<i", payload, clip + 4)[0]
high = clip + 4 + 4 + 4 * a + 4       # action_high's first entry
p = bytearray(payload); p[-4:] = struct.pack("<f", float("nan")); save("nan_weight.mlp", p)
p = bytearray(payload); struct.pack_into("<f", p, clip, float("nan")); save("nan_clip.mlp", p)
p = bytearray(payload); struct.pack_into("<f", p, high, float("inf")); save("inf_bound.mlp", p)
PY
run repro_mlp_nan_weight 2 "holds a non-finite value" bench locomotion --policy "$T/nan_weight.mlp"
run repro_mlp_nan_clip 2 "obs_clip must be a finite number > 0, got nan" bench locomotion --policy "$T/nan_clip.mlp"
run repro_mlp_inf_action_bound 2 "action_high holds a non-finite value" bench locomotion --policy "$T/inf_bound.mlp"
run repro_sweep_no_seeds 2 "--seeds is empty" sweep --seeds '' --out "$T/sw" -- train
overlay quoted_yes 'observation:\n  motion:\n    enabled: "yes"'
run repro_quoted_yes 2 "got the quoted string 'yes'" --config "$T/quoted_yes.yaml" check
mkdir -p "$T/run" && echo iteration >"$T/run/log.csv" && echo '{"method": "ppo"}' >"$T/run/meta.json"
run repro_train_existing_run_mappo 2 "already holds a run" train --out "$T/run" --method mappo --iterations 1
same repro_train_existing_meta "$T/run/meta.json" '{"method": "ppo"}'
LIMIT=30 run repro_train_init_missing 2 "no_such.pt" train --out "$T/init" --init "$T/no_such.pt" --iterations 1
absent repro_train_init_missing_left "$T/init"
LIMIT=30 run repro_train_init_wrong_method 2 "does not fit this policy" train --out "$T/init2" --init models/mappo.pt \
  --iterations 1
absent repro_train_init_wrong_method_left "$T/init2"
run repro_train_resume_new_dir 2 "--resume: no checkpoint" train --out "$T/resume" --resume --iterations 1
absent repro_train_resume_new_dir_left "$T/resume"
printf 'name: "\xe9\xff"\nduration_s: 2\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n' >"$T/badname.yaml"
run repro_rollout_bad_name 2 "badname.yaml:1: name" rollout --scenario "$T/badname.yaml" --out "$T/roll"
absent repro_rollout_bad_name_left "$T/roll"
run repro_sweep_seed_twice 2 "seed 1 is listed twice" sweep --seeds 1,1 --out "$T/sw11" -- train --iterations 1
absent repro_sweep_seed_twice_left "$T/sw11"
run repro_launch_nproc_1000 2 "--nproc 1000 is more ranks than" launch --nproc 1000 -- train --out "$T/launch"
absent repro_launch_nproc_1000_left "$T/launch"
run repro_set_empty_part 2 "--set system.=3: KEY must be dot-separated" --set system.=3 check
mkdir -p "$T/ppo_run" "$T/mappo_run"
echo x >"$T/ppo_run/latest.pt" && echo '{"method": "ppo"}' >"$T/ppo_run/meta.json"
echo x >"$T/mappo_run/latest.pt" && echo '{"method": "mappo"}' >"$T/mappo_run/meta.json"
run repro_report_runs_two_methods 2 "was trained with ppo" report --runs "$T/ppo_run" "$T/mappo_run" --out "$T/rr"
absent repro_report_runs_two_methods_left "$T/rr"

echo "== config values through --set"
run set_L_nan_word 2 "system.L must be a number, got 'nan'" --set system.L=nan check
run set_L_nan 2 "system.L must be a finite number" --set system.L=.nan check
run set_L_inf 2 "system.L must be a finite number" --set system.L=.inf check
run set_L_negative_zero 2 "system.L must be in [0.5, 10], got -0" --set system.L=-0 check
run set_L_at_lower_bound 2 "must exceed base_length (0.9)" --set system.L=0.5 check
run set_L_above_base_length 0 "" --set system.L=1.0 check
run set_L_below_bound 2 "system.L must be in [0.5, 10], got 0.49" --set system.L=0.49 check
run set_L_at_upper_bound 2 "sim.near_field_radius must cover the system" --set system.L=10 check
run set_L_huge 2 "got 1e308" --set system.L=1e308 check
run set_L_overflow 2 "system.L must be a number, got '1e999'" --set system.L=1e999 check
run set_L_hex 2 "write numbers in decimal" --set system.L=0x2 check
run set_L_list 2 "system.L must be a number, got a list" --set 'system.L=[1, 2]' check
run set_L_map 2 "system.L must be a number, got a mapping" --set 'system.L={a: 1}' check
run set_L_empty 2 "system.L must be a number" --set system.L= check
run set_L_quoted 2 "got the quoted string '2'" --set 'system.L="2"' check
run set_L_tagged 2 "tagged" --set 'system.L=!!str 2' check
run set_seed_int_max 0 "" --set seed=2147483647 check
run set_seed_int_max_plus_1 2 "seed must be in [0, 2147483647], got 2147483648" --set seed=2147483648 check
run set_seed_negative 2 "seed must be in [0, 2147483647], got -1" --set seed=-1 check
run set_seed_fraction 2 "seed must be an integer, got '1.5'" --set seed=1.5 check
run set_seed_exponent 2 "seed must be an integer, got '1e3'" --set seed=1e3 check
run set_seed_octal 2 "got '010'" --set seed=010 check
run set_seed_huge 2 "seed must be an integer" --set seed=99999999999999999999 check
run set_num_envs_0 2 "num_envs must be in [1, 65536], got 0" --set num_envs=0 check
run set_num_envs_1 0 "" --set num_envs=1 check
run set_num_envs_65537 2 "num_envs must be in [1, 65536]" --set num_envs=65537 check
run set_num_threads_0 2 "num_threads must be in [1, 256]" --set num_threads=0 check
run set_max_iterations_0 2 "train.max_iterations must be in" --set train.max_iterations=0 check
run set_h_res_tiny 2 "observation.h_res" --set observation.h_res=1e-300 check
run set_N_C_0 2 "terrain.N_C must be in" --set terrain.N_C=0 check
run set_dt_0 2 "sim.dt must be in" --set sim.dt=0 check
run set_episode_1e-9 2 "terminations.episode_length_s must be in [1, 3600], got 1e-9" \
  --set terminations.episode_length_s=1e-9 check
run set_loco_episode_0.5 2 "locomotion_task.episode_length_s must be in [1, 3600]" \
  --set locomotion_task.episode_length_s=0.5 check
run set_max_step_1e-9 2 "planner.max_step must be in [0.01, 10], got 1e-9" --set planner.max_step=1e-9 check
run set_max_duration_1e-9 2 "planner.max_duration_s must be in [1, 3600]" --set planner.max_duration_s=1e-9 check
run set_plan_timeout_huge 2 "planner.plan_timeout_s must be in (0, 60]" --set planner.plan_timeout_s=1e9 check
run set_learning_rate_negative 2 "ppo.learning_rate must be in" --set ppo.learning_rate=-1 check
run set_hidden_dims_empty 2 "ppo.actor_hidden_dims" --set 'ppo.actor_hidden_dims=[]' check
run set_hidden_dims_huge 2 "ppo.actor_hidden_dims" --set 'ppo.actor_hidden_dims=[100000]' check
run set_bool_yes 2 "must be true or false, got 'yes'" --set observation.motion.enabled=yes check
run set_bool_one 2 "must be true or false, got '1'" --set observation.motion.enabled=1 check
run set_section 2 "system is a section, not a value" --set system=3 check
run set_dot 2 "KEY must be dot-separated names" --set .=3 check
run set_no_key 2 "expected KEY=VALUE" --set =3 check
run set_no_equals 2 "expected KEY=VALUE" --set nokey check
run set_twice 2 "system.L is set twice" --set system.L=2 --set system.L=2 check
run set_deep_unknown 2 "unknown key 'a.b.c.d'" --set a.b.c.d=1 check
run set_bad_yaml 2 "value is not YAML" --set 'system.L=[' check
run set_space_in_key 2 "KEY must be dot-separated names" --set 'system. L=2' check
run set_list_index 2 "unknown key 'observation.HxW.0'" --set observation.HxW.0=3 check
run set_duplicate_in_value 2 "duplicate key" --set 'observation.HxW={a: 1, a: 2}' check

echo "== config files"
overlay list_for_map "system: [1, 2]"
run overlay_list_for_map 2 "system" --config "$T/list_for_map.yaml" check
overlay scalar_for_map "system: 3"
run overlay_scalar_for_map 2 "system" --config "$T/scalar_for_map.yaml" check
printf 'base: self.yaml\n' >"$T/self.yaml"
run overlay_base_itself 2 "cycle" --config "$T/self.yaml" check
python3 -c "
b='a: &a [1,1,1,1,1,1,1,1,1]\n'; p='a'
for c in 'bcdefghij':
    b += c + ': &' + c + ' [' + ', '.join(['*' + p] * 9) + ']\n'; p = c
open('$T/bomb.yaml', 'w').write('base: $PAPER\n' + b)
open('$T/bomb_scn.yaml', 'w').write('name: b\nduration_s: 10\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n' + b)
open('$T/deep.yaml', 'w').write('base: $PAPER\nsystem: ' + '[' * 5000 + ']' * 5000 + '\n')
open('$T/wide.yaml', 'w').write('base: $PAPER\nsystem:\n' + ''.join(f'  k{i}: 1\n' for i in range(100000)))
"
run overlay_alias_bomb 2 "aliases expanded (an alias bomb?)" --config "$T/bomb.yaml" check
run overlay_deep_nesting 2 "YAML syntax error" --config "$T/deep.yaml" check
run overlay_100000_unknown_keys 2 "overlay key 'system.k0' is not in its base" --config "$T/wide.yaml" check
printf 'base: %s\n? [a, b]\n: 1\n' "$PAPER" >"$T/complex_key.yaml"
run overlay_complex_key 2 "not a name" --config "$T/complex_key.yaml" check
overlay octal "seed: 010"
run overlay_octal_seed 2 "seed must be an integer, got '010'" --config "$T/octal.yaml" check
overlay hex "seed: 0x10"
run overlay_hex_seed 2 "got '0x10'" --config "$T/hex.yaml" check
overlay quoted_number 'num_envs: "512"'
run overlay_quoted_number 2 "num_envs must be an integer, got the quoted string '512'" --config "$T/quoted_number.yaml" check
overlay null_seed "seed: ~"
run overlay_null_seed 2 "seed must be an integer" --config "$T/null_seed.yaml" check
: >"$T/empty.yaml"
run config_empty_file 2 "the top level must be a mapping" --config "$T/empty.yaml" check
overlay alias_ok "system:\n  L: &l 2.5\n  bar_height: 0.85"
run overlay_legit_anchor 0 "" --config "$T/alias_ok.yaml" check

echo "== scenarios"
scenario short "waypoints: [[3, 0]]"
sed -i 's/duration_s: 10/duration_s: 0.99/' "$T/short.yaml"
run scenario_duration_0.99 2 "duration_s must be in [1, 1800], got 0.99" check "$T/short.yaml"
sed -i 's/duration_s: 0.99/duration_s: 1/' "$T/short.yaml"
run scenario_duration_1 0 "" check "$T/short.yaml"
sed -i 's/duration_s: 1$/duration_s: 1801/' "$T/short.yaml"
run scenario_duration_1801 2 "duration_s must be in [1, 1800]" check "$T/short.yaml"
scenario side_0049 "waypoints: [[5, 0]]\nobstacles:\n  - {x: 5, y: 5, size_x: 0.049, size_y: 1, height: 1}"
run scenario_side_0.049 2 "size_x must be in [0.05, 50]" check "$T/side_0049.yaml"
scenario side_005 "waypoints: [[5, 0]]\nobstacles:\n  - {x: 5, y: 5, size_x: 0.05, size_y: 0.05, height: 0.05}"
run scenario_side_0.05 0 "" check "$T/side_005.yaml"
scenario side_huge "waypoints: [[5, 0]]\nobstacles:\n  - {x: 50, y: 50, size_x: 1e9, size_y: 1, height: 1}"
run scenario_side_1e9 2 "size_x must be in [0.05, 50]" check "$T/side_huge.yaml"
scenario far "waypoints: [[1000000000, 0]]"
run scenario_waypoint_1e9_m 2 "waypoints[0][0] must be in [-100, 100]" check "$T/far.yaml"
scenario nan_wp "waypoints: [[.nan, 0]]"
run scenario_waypoint_nan 2 "waypoints[0][0] must be a finite number" check "$T/nan_wp.yaml"
scenario goal_in_box "waypoints: [[5, 0]]\nobstacles:\n  - {x: 5, y: 0, size_x: 1, size_y: 1, height: 1}"
run scenario_goal_inside_box 2 "waypoints[0] (5.00, 0.00) lies inside obstacles[0]" check "$T/goal_in_box.yaml"
scenario start_in_box "waypoints: [[5, 0]]\nobstacles:\n  - {x: 0, y: 0, size_x: 1, size_y: 1, height: 1}"
run scenario_start_inside_box 2 "overlaps the bar at the start pose" check "$T/start_in_box.yaml"
scenario bar_min "bar_length: 0.5\nwaypoints: [[5, 0]]"
run scenario_bar_length_0.5 2 "bar_length 0.5 m must exceed system.base_length (0.9 m" check "$T/bar_min.yaml"
scenario bar_ok "bar_length: 1.0\nwaypoints: [[5, 0]]"
run scenario_bar_length_1.0 0 "" check "$T/bar_ok.yaml"
run eval_bar_length_0.5 2 "bar_length 0.5 m must exceed system.base_length" eval --method scripted --scenario $EMPTY \
  --bar-length 0.5 --trials 1
scenario bar_low "bar_length: 0.49\nwaypoints: [[5, 0]]"
run scenario_bar_length_0.49 2 "bar_length must be in [0.5, 10]" check "$T/bar_low.yaml"
scenario bar_max "bar_length: 10\nwaypoints: [[5, 0]]"
run scenario_bar_length_10 2 "sim.near_field_radius" check "$T/bar_max.yaml"
scenario bar_tiny "bar_length: 1e-300\nwaypoints: [[5, 0]]"
run scenario_bar_length_1e-300 2 "bar_length must be in [0.5, 10]" check "$T/bar_tiny.yaml"
scenario yaw_huge "waypoints: [[5, 0]]\nobstacles:\n  - {x: 5, y: 5, size_x: 1, size_y: 1, height: 1, yaw_deg: 1e9}"
run scenario_yaw_1e9_deg 2 "yaw_deg must be in [-720, 720]" check "$T/yaw_huge.yaml"
scenario kf_back "waypoints: [[5, 0]]\nmoving_obstacles:\n  - size_x: 1\n    size_y: 1\n    height: 1\n    keyframes: [{t: 5, x: 5, y: 5}, {t: 5, x: 5, y: 4}]"
run scenario_keyframes_not_increasing 2 "must be strictly greater than the previous keyframe's t" check "$T/kf_back.yaml"
scenario kf_neg "waypoints: [[5, 0]]\nmoving_obstacles:\n  - size_x: 1\n    size_y: 1\n    height: 1\n    keyframes: [{t: -1, x: 5, y: 5}]"
run scenario_keyframe_negative_t 2 "keyframes[0].t must be in [0, 1800]" check "$T/kf_neg.yaml"
scenario dense "waypoints: [[5, 0]]\nrandom_obstacles: {density: 0.61, seed: 1, region: [2, -5, 10, 5], size: [1, 1], height: 1}"
run scenario_density_0.61 2 "random_obstacles.density must be in [0, 0.6]" check "$T/dense.yaml"
scenario inverted "waypoints: [[5, 0]]\nrandom_obstacles: {density: 0.1, seed: 1, region: [10, 5, 2, -5], size: [1, 1], height: 1}"
run scenario_region_inverted 2 "min_x < max_x" check "$T/inverted.yaml"
scenario obst_map "waypoints: [[5, 0]]\nobstacles: {x: 5, y: 5}"
run scenario_obstacles_map_not_list 2 "obstacles must be a list of mappings, got a mapping" check "$T/obst_map.yaml"
scenario no_wp "waypoints: []"
run scenario_waypoints_empty 2 "must list at least one waypoint" check "$T/no_wp.yaml"
scenario wp_map "waypoints: {a: 1}"
run scenario_waypoints_map 2 "waypoints must be a list" check "$T/wp_map.yaml"
python3 -c "print('name: many\nduration_s: 10\nstart: {x: 0, y: 0}\nwaypoints: [' + ', '.join('[3, 0]' for _ in range(1001)) + ']')" \
  >"$T/many_wp.yaml"
run scenario_1001_waypoints 2 "must have at most 1000 rows" check "$T/many_wp.yaml"
printf 'name: a\nname: b\nduration_s: 10\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n' >"$T/dup_name.yaml"
run scenario_duplicate_key 2 "dup_name.yaml:2: duplicate key 'name'" check "$T/dup_name.yaml"
run scenario_alias_bomb 2 "alias bomb" check "$T/bomb_scn.yaml"
scenario quoted_dur "waypoints: [[3, 0]]"
sed -i 's/duration_s: 10/duration_s: "10"/' "$T/quoted_dur.yaml"
run scenario_quoted_duration 2 "duration_s must be a number, got the quoted string '10'" check "$T/quoted_dur.yaml"

echo "== flags"
run eval_trials_0 2 "--trials: must be in [1, 100000]" eval --method scripted --scenario $EMPTY --trials 0
run eval_trials_100001 2 "--trials" eval --method scripted --scenario $EMPTY --trials 100001
if [ "${free_kib:-0}" -lt 100000000 ]; then
  run eval_trials_100000_memory 2 "100000 trials of 70 s" eval --method scripted --scenario $BOXES --trials 100000
fi
run eval_duration_0.99 2 "--duration: must be in [1, 1800]" eval --method scripted --scenario $EMPTY --duration 0.99
run eval_seed_int_max_plus_1 2 "--seed" eval --method scripted --scenario $EMPTY --seed 2147483648
run eval_seed_hex 2 "--seed: must be a decimal number, got '0x10'" eval --method scripted --scenario $EMPTY --seed 0x10
run eval_bar_length_0.49 2 "--bar-length: must be in [0.5, 10]" eval --method scripted --scenario $EMPTY --bar-length 0.49
run rollout_snapshot_0 2 "--snapshot-every" rollout --scenario $EMPTY --snapshot-every 0 --out "$T/r0"
run rollout_snapshot_negative 2 "--snapshot-every" rollout --scenario $EMPTY --snapshot-every -1 --out "$T/r0"
run rollout_snapshot_nan 2 "--snapshot-every: must be a finite number" rollout --scenario $EMPTY --snapshot-every nan \
  --out "$T/r0"
run rollout_snapshot_per_decision 2 "draws 2e+03 footprints" rollout --scenario $BOXES --duration 100 --snapshot-every 0.05 \
  --out "$T/r0"
absent rollout_refused_left "$T/r0"
run rollout_duration_huge 2 "--duration: must be in [1, 1800]" rollout --scenario $EMPTY --duration 1e9 --out "$T/r0"
run plan_samples_0 2 "--samples" plan --scenario $EMPTY --samples 0 --out "$T/p0"
run plan_samples_1000001 2 "--samples" plan --scenario $EMPTY --samples 1000001 --out "$T/p0"
LIMIT=30 run plan_1e6_samples_budget_0.2 0 "" --set planner.plan_timeout_s=0.2 plan --scenario $EMPTY --samples 1000000 \
  --out "$T/p1"
run bench_envs_0 2 "--envs" bench env --envs 0 --steps 1 --memory-envs 0
run train_iterations_0 2 "--iterations: must be in [1, 1000000]" train --out "$T/it0" --iterations 0
run train_iterations_huge 2 "--iterations" train --out "$T/it0" --iterations 1e9
absent train_iterations_left "$T/it0"
run sweep_trailing_comma 2 "'' is not a seed" sweep --seeds 1, --out "$T/sw" -- train
run sweep_leading_comma 2 "'' is not a seed" sweep --seeds ,1 --out "$T/sw" -- train
run sweep_negative_seed 2 "'-1' is not a seed" sweep --seeds -1 --out "$T/sw" -- train
run sweep_seed_int_max_plus_1 2 "'2147483648' is not a seed" sweep --seeds 2147483648 --out "$T/sw" -- train
run sweep_hex_seed 2 "'0x1' is not a seed" sweep --seeds 0x1 --out "$T/sw" -- train
run sweep_leading_zero 2 "'01' is not a seed" sweep --seeds 01 --out "$T/sw" -- train
run sweep_space 2 "' 1' is not a seed" sweep --seeds ' 1' --out "$T/sw" -- train
run sweep_set_seed 2 "--set seed=3 conflicts with --seeds" --set seed=3 sweep --seeds 1 --out "$T/sw" -- train
run sweep_parallel_0 2 "--parallel" sweep --seeds 1 --parallel 0 --out "$T/sw" -- train
mkdir -p "$T/swx/seed_2" && echo iteration >"$T/swx/seed_2/log.csv"
run sweep_later_seed_is_a_run 2 "seed_2 already holds a run" sweep --seeds 1,2 --out "$T/swx" -- train --iterations 1
absent sweep_later_seed_left "$T/swx/seed_1"
absent sweep_refused_left "$T/sw"
run launch_nproc_0 2 "--nproc" launch --nproc 0 -- train --out "$T/l0"
run launch_no_verb 2 "name the verb" launch --nproc 1
run report_runs_same_run_twice 2 "are the same run" report --runs "$T/ppo_run" "$T/ppo_run/" --out "$T/rr"
absent report_runs_refused_left "$T/rr"

echo
echo "values, budgets and runs: $pass passed, $fail failed, $((pass + fail)) checks"
[ "$fail" = 0 ]
