#!/usr/bin/env bash
# The data-parallel run from the command line, on loopback with tests/train/tiny_distributed.yaml:
#  1. `tandem launch --nproc 2 -- train` trains 2 iterations and exits 0, rank 0 alone writing the run;
#  2. two ranks started by hand (RANK, WORLD_SIZE, MASTER_ADDR, MASTER_PORT): rank 1 is killed (SIGKILL) after the
#     checkpoint of iteration 2; rank 0 must exit non-zero within 60 s naming the failure, and the last
#     checkpoint must resume (one rank alone).
#   tests/train/distributed_cli.sh TANDEM SOURCE_DIR
set -u
tandem=$1
cfg=$2/tests/train/tiny_distributed.yaml
dir=$(mktemp -d)
p0="" p1=""
cleanup() {
  [ -n "$p0" ] && kill -9 "$p0" 2>/dev/null
  [ -n "$p1" ] && kill -9 "$p1" 2>/dev/null
  rm -rf "$dir"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for f in "$dir"/*.out "$dir"/*.err; do [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }; done
  exit 1
}
export OMP_WAIT_POLICY=PASSIVE

"$tandem" --config "$cfg" launch --nproc 2 -- train --out "$dir/launched" --iterations 2 >"$dir/launch.out" \
  2>"$dir/launch.err" || fail "launch --nproc 2 exited $?"
rows=$(($(wc -l <"$dir/launched/log.csv") - 1))
[ "$rows" -eq 2 ] || fail "launched run logged $rows rows, expected 2"
[ -f "$dir/launched/latest.pt" ] || fail "launched run wrote no checkpoint"
grep -q "2 ranks" "$dir/launch.out" || fail "launch did not report 2 ranks"

port=$(python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export WORLD_SIZE=2 MASTER_ADDR=127.0.0.1 MASTER_PORT=$port
RANK=0 "$tandem" --config "$cfg" train --distributed --out "$dir/run" >"$dir/r0.out" 2>"$dir/r0.err" &
p0=$!
RANK=1 "$tandem" --config "$cfg" train --distributed --out "$dir/run" >"$dir/r1.out" 2>"$dir/r1.err" &
p1=$!
for _ in $(seq 1200); do
  [ -f "$dir/run/model_2.pt" ] && break
  sleep 0.1
done
[ -f "$dir/run/model_2.pt" ] || fail "no checkpoint of iteration 2 within 120 s"
kill -9 "$p1"
t0=$(date +%s)
wait "$p0"
rc=$?
dt=$(($(date +%s) - t0))
p0="" p1=""
[ "$rc" -ne 0 ] || fail "rank 0 exited 0 after rank 1 died"
[ "$dt" -le 60 ] || fail "rank 0 took $dt s to stop"
grep -q "distributed training stopped" "$dir/r0.err" || fail "rank 0 did not say why it stopped"
echo "rank 0 stopped $dt s after rank 1 was killed, exit code $rc: $(grep 'distributed training stopped' "$dir/r0.err")"

unset RANK WORLD_SIZE MASTER_ADDR MASTER_PORT
last=$(tail -1 "$dir/run/log.csv" | cut -d, -f1)
"$tandem" --config "$cfg" train --out "$dir/run" --resume --iterations $((last + 1)) >"$dir/resume.out" \
  2>"$dir/resume.err" || fail "resuming the last checkpoint alone exited $?"
echo "PASS"
