#!/usr/bin/env bash
# Hostile input, files, paths and text (docs/hostile_input.md): every case runs build/tandem (or $TANDEM) from the
# repository root with a time limit and checks its exit code, a part of its stderr and, where the verb was refused,
# that it left nothing behind; a few cases run the Python module (build/python). Prints PASS/FAIL per case and the
# totals; exits 1 when any case fails.
#   scripts/hostile/files.sh [-v]      (-v: print the stderr of failing cases)
set -u
cd "$(dirname "$0")/../.."
ROOT=$PWD
TANDEM=${TANDEM:-$PWD/build/tandem}
[ -x "$TANDEM" ] || { echo "no tandem binary at $TANDEM (build it, or set TANDEM)"; exit 2; }
PYTHON=${PYTHON:-/usr/bin/python3}
PYPATH=${PYPATH:-$PWD/build/python}
VERBOSE=0
[ "${1:-}" = "-v" ] && VERBOSE=1
T=$(mktemp -d /tmp/tandem_hostile_files.XXXXXX)
trap 'chmod -R u+rwx "$T" 2>/dev/null; rm -rf "$T"' EXIT
PAPER=$PWD/configs/paper.yaml
EMPTY=configs/scenarios/empty.yaml
BOXES=configs/scenarios/boxes.yaml
TINY=tests/train/tiny_distributed.yaml
pass=0
fail=0
LIMIT=10

# report NAME OK DETAIL: counts one case.
report() {
  if [ "$2" = 1 ]; then
    pass=$((pass + 1))
    printf 'PASS  %-36s %s\n' "$1" "$3"
  else
    fail=$((fail + 1))
    printf 'FAIL  %-36s %s\n' "$1" "$3"
    [ "$VERBOSE" = 1 ] && sed 's/^/      /' "$T/err" | tail -5
  fi
}
# run NAME RC 'STDERR PART' ARGS...: tandem ARGS must exit RC within $LIMIT s with PART in its stderr (stdin: $IN,
# /dev/null by default).
run() {
  local name=$1 want=$2 part=$3
  shift 3
  local start=$SECONDS
  timeout -k 2 "$LIMIT" "$TANDEM" "$@" <"${IN:-/dev/null}" >"$T/out" 2>"$T/err"
  local rc=$? took=$((SECONDS - start))
  if [ "$rc" = "$want" ] && { [ -z "$part" ] || grep -qF -- "$part" "$T/err"; }; then
    report "$name" 1 "exit $rc, ${took}s"
  else
    report "$name" 0 "exit $rc (want $want)$([ -n "$part" ] && ! grep -qF -- "$part" "$T/err" &&
      echo ", stderr lacks '$part'"), ${took}s"
  fi
}
# absent NAME PATH: a refused verb left nothing at PATH.
absent() {
  if [ -e "$2" ] || [ -L "$2" ]; then report "$1" 0 "left $2 behind"; else report "$1" 1 "nothing left at ${2#$T/}"; fi
}
# py NAME 'EXCEPTION PART' CODE: the Python statement CODE must raise an exception whose text holds PART, within
# $LIMIT s, and the interpreter must survive it.
py() {
  local name=$1 part=$2 code=$3 start=$SECONDS
  timeout -k 2 "$LIMIT" env PYTHONPATH="$PYPATH" OMP_WAIT_POLICY=PASSIVE "$PYTHON" -c "
import sys, tandem
try:
    $code
except Exception as e:
    print(type(e).__name__ + ': ' + str(e), file=sys.stderr)
    sys.exit(0 if '''$part''' in str(e) else 3)
sys.exit(4)" >"$T/out" 2>"$T/err"
  local rc=$? took=$((SECONDS - start))
  report "$name" "$([ $rc = 0 ] && echo 1 || echo 0)" "python exit $rc ($(tail -1 "$T/err" | cut -c1-60)), ${took}s"
}
# with_name FILE NAME: a copy of the Empty scenario whose name: is the YAML scalar NAME (a sed replacement).
with_name() { sed "s|^name: .*|name: $2|" "$EMPTY" >"$1"; }
LONG=$(printf 'n%.0s' $(seq 300))

mkdir -p "$T/dir.yaml" "$T/sub" "$T/runs"
ln -s loop.yaml "$T/loop.yaml"
ln -s loop.pt "$T/loop.pt"
ln -s loop.mlp "$T/loop.mlp"
ln -s loop "$T/loop"
ln -s gone.yaml "$T/dangling.yaml"
ln -s /dev/zero "$T/zero.yaml"
ln -s /dev/zero "$T/zero.mlp"
ln -s /dev/zero "$T/zero.pt"
ln -s /dev/urandom "$T/urandom.mlp"
ln -s "$ROOT/configs" "$T/configs_link.yaml"
mkfifo "$T/fifo.yaml" "$T/fifo.pt" "$T/fifo.mlp" "$T/fifo.csv"
ln -s fifo.yaml "$T/to_fifo.yaml"
: >"$T/empty.yaml"
: >"$T/empty.pt"
: >"$T/empty.mlp"

echo "== the issue's reproducers"
run repro_loop_config 2 "'$T/loop.yaml': is a symbolic link loop" --config "$T/loop.yaml" check
run repro_loop_policy 2 "cannot read checkpoint '$T/loop.pt': is a symbolic link loop" eval --policy "$T/loop.pt" \
  --scenario $EMPTY --trials 1
run repro_loop_check_scenario 2 "'$T/loop.yaml': is a symbolic link loop" check "$T/loop.yaml"
run repro_loop_report_runs 2 "report --runs '$T/loop': is a symbolic link loop" report --runs "$T/loop"
run repro_loop_bench_policy 2 "'$T/loop.mlp': is a symbolic link loop" bench locomotion --policy "$T/loop.mlp"
run repro_long_config 2 "the name is too long" --config "$T/$LONG.yaml" check
run repro_long_policy 2 "the name is too long" eval --policy "$T/$LONG.pt" --scenario $EMPTY --trials 1
run repro_long_check_scenario 2 "the name is too long" check "$T/$LONG.yaml"
run repro_long_report_runs 2 "the name is too long" report --runs "$T/$LONG"
run repro_long_bench_policy 2 "the name is too long" bench locomotion --policy "$T/$LONG.mlp"
run repro_long_out 2 "File name too long" rollout --scenario $EMPTY --duration 1 --out "$T/$LONG"
absent repro_long_out_left "$T/$LONG"
with_name "$T/latin1.yaml" $'"ab\xe9\xff"'
run repro_eval_json_latin1_name 2 "name must be UTF-8 text, got byte 0xE9" eval --method scripted \
  --scenario "$T/latin1.yaml" --trials 1 --duration 1 --json
run repro_train_out_ff 2 "is not UTF-8 text" train --out "$T/"$'\xff' --iterations 1
absent repro_train_out_ff_left "$T/"$'\xff'
run repro_render_json_out_ff 2 "is not UTF-8 text" render --scenario $EMPTY --seconds 1 --out "$T/"$'\xff'.mp4 --json
absent repro_render_json_out_ff_left "$T/"$'\xff'.mp4
mkdir -p "$T/run/log.csv" && echo keep >"$T/run/log.csv/keep.txt"
LIMIT=60 run repro_force_log_csv_directory 2 "$T/run/log.csv" --config $TINY train --out "$T/run" --force \
  --iterations 1
report repro_force_log_csv_kept "$([ -f "$T/run/log.csv/keep.txt" ] && echo 1 || echo 0)" "log.csv/keep.txt kept"
LIMIT=60 run setup_replay 0 "" rollout --scenario $BOXES --duration 1 --out "$T/rep"
mkdir -p "$T/cut" && cp "$T/rep/replay.json" "$T/cut/" && head -c 400 "$T/rep/world.xml" >"$T/cut/world.xml"
run repro_replay_unterminated_xml 2 "'$T/cut/world.xml' does not compile as MuJoCo XML" render --replay "$T/cut" \
  --out "$T/cut/v.mp4"
absent repro_replay_unterminated_left "$T/cut/v.mp4"
printf 'base: /dev/zero\n' >"$T/base_zero.yaml"
run repro_base_dev_zero 2 "base: cannot read '/dev/zero': is a character device" --config "$T/base_zero.yaml" check
truncate -s 50M "$T/huge.yaml"
printf 'base: huge.yaml\n' >"$T/base_huge.yaml"
run repro_base_50mb 2 "is 52428800 bytes, more than the 4 MiB allowed" --config "$T/base_huge.yaml" check
run repro_mlp_dev_zero 2 "'$T/zero.mlp': is a character device" bench locomotion --policy "$T/zero.mlp"
run repro_fifo_config 2 "'$T/fifo.yaml': is a FIFO" --config "$T/fifo.yaml" check
run repro_fifo_scenario 2 "'$T/fifo.yaml': is a FIFO" check "$T/fifo.yaml"
run repro_fifo_mlp 2 "'$T/fifo.mlp': is a FIFO" bench locomotion --policy "$T/fifo.mlp"
mkdir -p "$T/fiforep" && mkfifo "$T/fiforep/replay.json"
run repro_fifo_replay_json 2 "'$T/fiforep/replay.json': is a FIFO" render --replay "$T/fiforep" --out "$T/v.mp4"
mkdir -p "$T/fifolog" && mkfifo "$T/fifolog/log.csv"
run repro_fifo_log_csv 2 "$T/fifolog" plot "$T/fifolog"
py repro_python_load_policy_fifo "fifo.pt': is a FIFO" "tandem.load_policy('$T/fifo.pt')"
py repro_python_vec_env_scenario_fifo "fifo.yaml': is a FIFO" "tandem.VecEnv(scenario='$T/fifo.yaml')"
py repro_python_failed_vec_env_repr "not constructed" "
    e = tandem.VecEnv.__new__(tandem.VecEnv)
    assert repr(e) == 'tandem.VecEnv(not constructed)', repr(e)
    e.num_envs"

echo "== special files: devices, /proc, stdin, sockets"
run config_dev_null 2 "'/dev/null': is a character device" --config /dev/null check
run config_dev_urandom 2 "'/dev/urandom': is a character device" --config /dev/urandom check
run config_dev_zero_link 2 "'$T/zero.yaml': is a character device" --config "$T/zero.yaml" check
IN=$PAPER run config_dev_stdin_file 0 "" --config /dev/stdin check
printf 'a: 1\n' >"$T/a.yaml"
start=$SECONDS
cat "$T/a.yaml" | timeout -k 2 $LIMIT "$TANDEM" --config /dev/stdin check >"$T/out" 2>"$T/err"
rc=$?
report config_dev_stdin_pipe "$([ $rc = 2 ] && grep -qF "is a FIFO" "$T/err" && echo 1 || echo 0)" \
  "exit $rc, $((SECONDS - start))s"
run config_proc_self_status 2 "/proc/self/status:" --config /proc/self/status check
run config_proc_self_mem 2 "cannot read '/proc/self/mem'" --config /proc/self/mem check
run scenario_proc_kmsg 2 "/proc/kmsg" check /proc/kmsg
run scenario_proc_self_environ 2 "/proc/self/environ" check /proc/self/environ
run policy_proc_self_status 2 "/proc/self/status" eval --policy /proc/self/status --scenario $EMPTY --trials 1
"$PYTHON" -c "import socket; s = socket.socket(socket.AF_UNIX); s.bind('$T/sock.yaml')"
run config_socket 2 "'$T/sock.yaml': is a socket" --config "$T/sock.yaml" check
run mlp_dev_urandom_link 2 "'$T/urandom.mlp': is a character device" bench locomotion --policy "$T/urandom.mlp"
run checkpoint_dev_zero_link 2 "'$T/zero.pt': is a character device" eval --policy "$T/zero.pt" --scenario $EMPTY \
  --trials 1

echo "== files that are not files: directories, links, FIFOs behind links"
run config_directory 2 "'$ROOT/configs': is a directory" --config "$ROOT/configs" check
run config_directory_named_yaml 2 "'$T/dir.yaml': is a directory" --config "$T/dir.yaml" check
run config_link_to_directory 2 "'$T/configs_link.yaml': is a directory" --config "$T/configs_link.yaml" check
run config_dangling_link 2 "is a dangling symbolic link (to 'gone.yaml'" --config "$T/dangling.yaml" check
run config_link_to_fifo 2 "'$T/to_fifo.yaml': is a FIFO" --config "$T/to_fifo.yaml" check
ln -s "$PAPER" "$T/l0.yaml"
for i in 1 2 3 4 5; do ln -s "l$((i - 1)).yaml" "$T/l$i.yaml"; done
run config_link_chain_5 0 "" --config "$T/l5.yaml" check
for i in $(seq 6 45); do ln -s "l$((i - 1)).yaml" "$T/l$i.yaml"; done
run config_link_chain_45 2 "'$T/l45.yaml': is a symbolic link loop" --config "$T/l45.yaml" check
run config_through_a_file 2 "Not a directory" --config "$PAPER/x.yaml" check
run config_empty_path 2 "an empty path" --config '' check
run config_empty_file 2 "empty.yaml:1: the top level must be a mapping" --config "$T/empty.yaml" check
run config_double_slash 0 "" --config "$ROOT//configs//paper.yaml" check
run config_dot_dot 0 "" --config "$ROOT/configs/../configs/./paper.yaml" check
run config_path_max 2 "the name is too long" --config "$T/$(printf 'd/%.0s' $(seq 2100))x.yaml" check
run config_missing 2 "cannot read '$T/no_such.yaml': No such file or directory" --config "$T/no_such.yaml" check
run checkpoint_directory 2 "cannot read checkpoint '$T/dir.yaml': is a directory" eval --policy "$T/dir.yaml" \
  --scenario $EMPTY --trials 1
run checkpoint_fifo 2 "cannot read checkpoint '$T/fifo.pt': is a FIFO" eval --policy "$T/fifo.pt" --scenario $EMPTY \
  --trials 1
run checkpoint_empty 2 "$T/empty.pt" eval --policy "$T/empty.pt" --scenario $EMPTY --trials 1
run mlp_empty 2 "$T/empty.mlp" bench locomotion --policy "$T/empty.mlp"
run mlp_directory 2 "'$T/dir.yaml': is a directory" bench locomotion --policy "$T/dir.yaml"
truncate -s 100M "$T/huge.mlp"
run mlp_100mb_sparse 2 "is 104857600 bytes, more than the 64 MiB allowed for a frozen policy" bench locomotion \
  --policy "$T/huge.mlp"
truncate -s 2G "$T/huge.pt"
run checkpoint_2gb_sparse 2 "more than the 1024 MiB allowed for a checkpoint" eval --policy "$T/huge.pt" \
  --scenario $EMPTY --trials 1
mkdir -p "$T/cwd/configs" && ln -s paper.yaml "$T/cwd/configs/paper.yaml"
start=$SECONDS
(cd "$T/cwd" && timeout -k 2 $LIMIT "$TANDEM" --config configs/paper.yaml check >"$T/out" 2>"$T/err")
rc=$?
report cwd_loop_shadows_tree_config "$([ $rc = 2 ] && grep -qF "symbolic link loop" "$T/err" && echo 1 || echo 0)" \
  "exit $rc (the user's loop, not the tree's file), $((SECONDS - start))s"
cp "$PAPER" "$T/no_perm.yaml" && chmod 000 "$T/no_perm.yaml"
if [ "$(id -u)" = 0 ]; then  # root reads a mode-000 file: legal, and read
  run config_chmod_000_as_root 0 "" --config "$T/no_perm.yaml" check
else
  run config_chmod_000 2 "Permission denied" --config "$T/no_perm.yaml" check
fi

echo "== base: chains and size limits"
printf 'base: fifo.yaml\n' >"$T/base_fifo.yaml"
run base_fifo 2 "base_fifo.yaml:1: base: cannot read '$T/fifo.yaml': is a FIFO" --config "$T/base_fifo.yaml" check
printf 'base: loop.yaml\n' >"$T/base_loop.yaml"
run base_link_loop 2 "base: cannot read '$T/loop.yaml': is a symbolic link loop" --config "$T/base_loop.yaml" check
printf 'base: dir.yaml\n' >"$T/base_dir.yaml"
run base_directory 2 "base: cannot read '$T/dir.yaml': is a directory" --config "$T/base_dir.yaml" check
printf 'base: base_self.yaml\n' >"$T/base_self.yaml"
run base_self 2 "nested \`base:\` overlays" --config "$T/base_self.yaml" check
printf 'base: %s.yaml\n' "$LONG" >"$T/base_long.yaml"
run base_long_name 2 "the name is too long" --config "$T/base_long.yaml" check
printf 'base: /proc/self/status\n' >"$T/base_proc.yaml"
run base_proc_file 2 "/proc/self/status:" --config "$T/base_proc.yaml" check
{ cat "$PAPER"; head -c $((4 * 1024 * 1024 - $(wc -c <"$PAPER") - 1)) /dev/zero | tr '\0' '#'; echo; } >"$T/at_limit.yaml"
run config_exactly_4mib 0 "" --config "$T/at_limit.yaml" check
{ cat "$T/at_limit.yaml"; echo '#'; } >"$T/over_limit.yaml"
run config_4mib_plus_2 2 "is 4194306 bytes, more than the 4 MiB allowed" --config "$T/over_limit.yaml" check

echo "== text: BOM, CRLF, UTF-16, NUL, control characters, UTF-8 that is not"
{ printf '\xef\xbb\xbf'; cat "$PAPER"; } >"$T/bom.yaml"
run config_utf8_bom 0 "" --config "$T/bom.yaml" check
sed 's/$/\r/' "$PAPER" >"$T/crlf.yaml"
run config_crlf 0 "" --config "$T/crlf.yaml" check
sed 's/$/\r/' "$EMPTY" >"$T/crlf_scenario.yaml"
run scenario_crlf 0 "" check "$T/crlf_scenario.yaml"
"$PYTHON" -c "open('$T/utf16.yaml', 'wb').write(open('$PAPER', encoding='utf-8').read().encode('utf-16'))"
run config_utf16_with_bom 0 "" --config "$T/utf16.yaml" check
"$PYTHON" -c "
s = open('$PAPER', 'rb').read().replace(b'\nseed: ', b'\n\x00seed: ', 1)
open('$T/nul_config.yaml', 'wb').write(s)"
run config_raw_nul_byte 2 "a NUL byte at column 1 (YAML text holds none" --config "$T/nul_config.yaml" check
with_name "$T/nul_escape.yaml" '"nul\\0inside"'
run scenario_name_nul_escape 2 "name must not hold control characters, got U+0000" check "$T/nul_escape.yaml"
with_name "$T/bell.yaml" '"bell\\a"'
run scenario_name_bell 2 "got U+0007" check "$T/bell.yaml"
"$PYTHON" -c "
s = open('$ROOT/$EMPTY', 'rb').read().replace(b'\nname: empty', b'\nname: raw\x00nul', 1)
open('$T/nul_raw.yaml', 'wb').write(s)"
run scenario_name_raw_nul 2 "nul_raw.yaml:8: a NUL byte" check "$T/nul_raw.yaml"
with_name "$T/overlong.yaml" $'"over\xc0\xaflong"'
run scenario_name_overlong_utf8 2 "got byte 0xC0 at offset 4" check "$T/overlong.yaml"
with_name "$T/surrogate.yaml" $'"sur\xed\xa0\x80"'
run scenario_name_encoded_surrogate 2 "got byte 0xED at offset 3" check "$T/surrogate.yaml"
with_name "$T/above.yaml" $'"big\xf4\x90\x80\x80"'
run scenario_name_above_u10ffff 2 "got byte 0xF4 at offset 3" check "$T/above.yaml"
with_name "$T/truncated.yaml" $'"cut\xe2\x82"'
run scenario_name_truncated_sequence 2 "got byte 0xE2 at offset 3" check "$T/truncated.yaml"
with_name "$T/emoji.yaml" $'"carry \xf0\x9f\x93\xa6 \xc3\xa9t\xc3\xa9"'
run scenario_name_valid_utf8 0 "" check "$T/emoji.yaml"
sed $'s/^seed: /# caf\xe9 in a comment\\\nseed: /' "$PAPER" >"$T/latin1_comment.yaml"
run config_latin1_comment 0 "" --config "$T/latin1_comment.yaml" check
sed $'s/^seed: /s\xe9ed: 1\\\nseed: /' "$PAPER" >"$T/latin1_key.yaml"
run config_latin1_key 2 "unknown key 's\\xE9ed'" --config "$T/latin1_key.yaml" check
sed $'s|^  policy: .*|  policy: "models/\xff.mlp"|' "$PAPER" >"$T/latin1_policy.yaml"
run config_latin1_string 2 "locomotion.policy must be UTF-8 text, got byte 0xFF" --config "$T/latin1_policy.yaml" check
run set_latin1_value 2 "is not UTF-8 text" --set $'locomotion.policy=\xff' check
run scenario_path_latin1 2 "is not UTF-8 text" check "$T/"$'\xe9.yaml'
cp "$PAPER" "$T/new"$'\n'"line.yaml"
run config_name_with_newline 0 "" --config "$T/new"$'\n'"line.yaml" check
cp "$PAPER" "$T/sp ace 'q\" \$x.yaml"
run config_name_with_quotes 0 "" --config "$T/sp ace 'q\" \$x.yaml" check
with_name "$T/class_up.yaml" 'up' && printf 'class: ../../outside\n' >>"$T/class_up.yaml"
run scenario_class_path 2 "class must be a name of at most 64 letters" check "$T/class_up.yaml"
with_name "$T/class_abs.yaml" 'abs' && printf 'class: /tmp/x\n' >>"$T/class_abs.yaml"
run scenario_class_absolute 2 "got '/tmp/x'" check "$T/class_abs.yaml"

echo "== replays: render --replay"
run replay_is_a_file 2 "--replay '$PAPER' is not a directory" render --replay "$PAPER" --out "$T/v.mp4"
run replay_link_loop 2 "--replay '$T/loop': is a symbolic link loop" render --replay "$T/loop" --out "$T/v.mp4"
mkdir -p "$T/jdir/replay.json"
run replay_json_directory 2 "'$T/jdir/replay.json': is a directory" render --replay "$T/jdir" --out "$T/v.mp4"
mkdir -p "$T/jzero" && ln -s /dev/zero "$T/jzero/replay.json"
run replay_json_dev_zero 2 "is a character device" render --replay "$T/jzero" --out "$T/v.mp4"
mkdir -p "$T/nowd" && cp "$T/rep/replay.json" "$T/nowd/"
run replay_world_missing 2 "cannot read '$T/nowd/world.xml': No such file" render --replay "$T/nowd" --out "$T/v.mp4"
mkdir -p "$T/wfifo" && cp "$T/rep/replay.json" "$T/wfifo/" && mkfifo "$T/wfifo/world.xml"
run replay_world_fifo 2 "'$T/wfifo/world.xml': is a FIFO" render --replay "$T/wfifo" --out "$T/v.mp4"
mkdir -p "$T/wzero" && sed 's|"world":"world.xml"|"world":"/dev/zero"|' "$T/rep/replay.json" >"$T/wzero/replay.json"
run replay_world_names_dev_zero 2 "cannot read '/dev/zero': is a character device" render --replay "$T/wzero" \
  --out "$T/v.mp4"
mkdir -p "$T/wpasswd" && sed 's|"world":"world.xml"|"world":"../../../../../../etc/passwd"|' \
  "$T/rep/replay.json" >"$T/wpasswd/replay.json"
run replay_world_names_etc_passwd 2 "does not compile as MuJoCo XML" render --replay "$T/wpasswd" --out "$T/v.mp4"
mkdir -p "$T/wtex" && cp "$T/rep/replay.json" "$T/wtex/" &&
  sed 's|<texture name="grid"|<texture file="/dev/zero" name="grid"|' "$T/rep/world.xml" >"$T/wtex/world.xml"
run replay_world_texture_file 2 "its attribute 'file' names a file" render --replay "$T/wtex" --out "$T/v.mp4"
mkdir -p "$T/wmesh" && cp "$T/rep/replay.json" "$T/wmesh/" &&
  sed 's|<compiler |<compiler meshdir="/dev" |' "$T/rep/world.xml" >"$T/wmesh/world.xml"
run replay_world_meshdir 2 "its attribute 'meshdir' names a file" render --replay "$T/wmesh" --out "$T/v.mp4"
mkdir -p "$T/wstack" && cp "$T/rep/replay.json" "$T/wstack/" &&
  sed 's|nstack="[0-9]*"|nstack="2000000000"|' "$T/rep/world.xml" >"$T/wstack/world.xml"
run replay_world_huge_stack 2 "asks for a 2000000000-number mjData stack" render --replay "$T/wstack" \
  --out "$T/v.mp4"
mkdir -p "$T/jbig" && cp "$T/rep/world.xml" "$T/jbig/" && truncate -s 2G "$T/jbig/replay.json"
run replay_json_2gb_sparse 2 "more than the 1024 MiB allowed for a replay" render --replay "$T/jbig" --out "$T/v.mp4"
mkdir -p "$T/jbad" && cp "$T/rep/world.xml" "$T/jbad/" && printf '{"format": 1, "scenario": "x"' >"$T/jbad/replay.json"
run replay_json_unterminated 2 "'$T/jbad/replay.json' is not a tandem replay" render --replay "$T/jbad" \
  --out "$T/v.mp4"

echo "== logs, runs and benchmarks"
run plot_fifo 2 "$T/fifo.csv" plot "$T/fifo.csv"
run plot_dev_zero 2 "/dev/zero" plot /dev/zero
: >"$T/empty.log.csv"
run plot_empty_log 2 "empty training log" plot "$T/empty.log.csv"
mkdir -p "$T/logloop" && ln -s a.log.csv "$T/logloop/a.log.csv"
run plot_dir_with_looping_log 2 "'$T/logloop/a.log.csv': is a symbolic link loop" plot "$T/logloop"
truncate -s 300M "$T/huge.log.csv"
run plot_300mb_sparse_log 2 "more than the 256 MiB allowed for a log" plot "$T/huge.log.csv"
run report_runs_file 2 "report --runs: '$PAPER' is not a directory" report --runs "$PAPER"
run report_runs_dangling 2 "is a dangling symbolic link" report --runs "$T/dangling.yaml"
mkdir -p "$T/runs/fpt" && mkfifo "$T/runs/fpt/latest.pt"
run report_runs_fifo_checkpoint 2 "'$T/runs/fpt/latest.pt': is a FIFO" report --runs "$T/runs/fpt"
mkdir -p "$T/runs/fmeta" && echo x >"$T/runs/fmeta/latest.pt" && mkfifo "$T/runs/fmeta/meta.json"
run report_runs_fifo_meta 2 "'$T/runs/fmeta/meta.json': is a FIFO" report --runs "$T/runs/fmeta"
mkdir -p "$T/runs/zmeta" && echo x >"$T/runs/zmeta/latest.pt" && ln -s /dev/zero "$T/runs/zmeta/meta.json"
run report_runs_dev_zero_meta 2 "meta.json': is a character device" report --runs "$T/runs/zmeta"
mkdir -p "$T/bench" && cp "$EMPTY" "$T/bench/a.yaml" && mkfifo "$T/bench/b.yaml"
run benchmark_dir_with_fifo 2 "'$T/bench/b.yaml': is a FIFO" report --benchmark "$T/bench" --method scripted \
  --trials 1 --no-planners --out "$T/bench_out"
absent benchmark_dir_with_fifo_left "$T/bench_out"
run benchmark_loop 2 "--benchmark '$T/loop': is a symbolic link loop" report --benchmark "$T/loop" \
  --method scripted --out "$T/bench_out"

echo "== outputs: --out, --export, --json"
run out_link_loop 2 "Too many levels of symbolic links" rollout --scenario $EMPTY --duration 1 --out "$T/loop"
run out_under_a_file 2 "Not a directory" rollout --scenario $EMPTY --duration 1 --out "$PAPER/out"
run train_out_link_loop 2 "Too many levels of symbolic links" --config $TINY train --out "$T/loop" --iterations 1
run train_out_is_a_file 2 "is not a directory" --config $TINY train --out "$T/a.yaml" --iterations 1
run export_into_a_directory 2 "cannot write '$T/dir.yaml'" world --export "$T/dir.yaml"
run export_link_loop 2 "cannot write '$T/loop.yaml': Too many levels" world --export "$T/loop.yaml"
run render_out_dir_loop 2 "--out '$T/loop': is a symbolic link loop" render --scenario $EMPTY --seconds 1 \
  --out "$T/loop/v.mp4"
run json_to_dev_stdout 0 "" eval --method scripted --scenario $EMPTY --trials 1 --duration 1 --json /dev/stdout
run eval_json_into_directory 2 "cannot write '$T/dir.yaml'" eval --method scripted --scenario $EMPTY --trials 1 \
  --duration 1 --json "$T/dir.yaml"

echo "== Python"
py python_load_policy_loop "loop.pt': is a symbolic link loop" "tandem.load_policy('$T/loop.pt')"
py python_load_policy_dev_zero "zero.mlp': is a character device" "tandem.load_policy('$T/zero.mlp')"
py python_vec_env_config_loop "loop.yaml': is a symbolic link loop" "tandem.VecEnv(config='$T/loop.yaml')"
py python_vec_env_long_scenario "name is too long" "tandem.VecEnv(scenario='$T/$LONG.yaml')"
py python_evaluate_directory "dir.yaml': is a directory" \
  "tandem.evaluate(scenario='$T/dir.yaml', policy='scripted', trials=1)"
py python_latin1_name "got byte 0xE9" "tandem.VecEnv(scenario='$T/latin1.yaml')"

echo
echo "files, paths and text: $pass passed, $fail failed, $((pass + fail)) cases"
[ "$fail" = 0 ]
