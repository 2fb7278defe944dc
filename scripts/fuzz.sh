#!/usr/bin/env bash
# Fuzzes the readers of hostile input: builds the libFuzzer harnesses of fuzz/ (clang-14, ASan + UBSan, in
# build-asan, shared with scripts/sanitize.sh) if needed and runs each for SECONDS (default 60) on a copy of its seed corpus fuzz/corpus/<harness>/.
# Prints the executions of each harness and its crashes (inputs that raise anything but tandem::UserError, abort,
# trip a sanitizer, run past 10 s or allocate past 2 GB); exits 1 if there is any. A crash's input is kept as
# build-asan/fuzz-out/<harness>/crash-*, its log beside it: `build-asan/fuzz/<harness> FILE` replays it.
#   scripts/fuzz.sh [SECONDS]       env: FUZZ_BUILD (build-asan), JOBS (nproc), FUZZ_HARNESSES (all four)
set -euo pipefail
cd "$(dirname "$0")/.."

seconds=${1:-60}
build=${FUZZ_BUILD:-build-asan}
jobs=${JOBS:-$(nproc)}
read -r -a harnesses <<< "${FUZZ_HARNESSES:-fuzz_config fuzz_scenario fuzz_mlp fuzz_checkpoint}"

if [ ! -f "$build/build.ninja" ]; then
  mkdir -p "$build"
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTANDEM_FUZZ=ON -DTANDEM_SANITIZE=ON > "$build/configure.log" || { cat "$build/configure.log"; exit 1; }
fi
cmake --build "$build" -j "$jobs" --target fuzzers

out=$build/fuzz-out
rm -rf "$out"
scratch=$(mktemp -d /dev/shm/tandem-fuzz.XXXXXX 2>/dev/null || mktemp -d)
trap 'rm -rf "$scratch"' EXIT
export TANDEM_FUZZ_SCRATCH=$scratch  # the harnesses' files for readers that take a path
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:symbolize=1:strict_string_checks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer  # stacks with function names and lines
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0
export OMP_NUM_THREADS=1

failed=0
for h in "${harnesses[@]}"; do
  mkdir -p "$out/$h/corpus"
  cp fuzz/corpus/"$h"/* "$out/$h/corpus/"
  args=(-max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1
        -artifact_prefix="$out/$h/")
  case $h in fuzz_config | fuzz_scenario) args+=(-dict=fuzz/yaml.dict) ;; esac
  rc=0
  "$build/fuzz/$h" "${args[@]}" "$out/$h/corpus" > "$out/$h/log" 2>&1 || rc=$?
  execs=$(awk '/stat::number_of_executed_units/ {print $2}' "$out/$h/log")
  mapfile -t crashes < <(find "$out/$h" -maxdepth 1 -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' \
                                                             -o -name 'oom-*' \) | sort)
  echo "fuzz: $h: ${execs:-?} executions in ${seconds} s, ${#crashes[@]} crashes (exit $rc)"
  if [ "$rc" -ne 0 ] || [ ${#crashes[@]} -gt 0 ]; then
    failed=1
    for c in "${crashes[@]}"; do echo "fuzz:   $c"; done
    grep -m1 -A25 -E '^==[0-9]+==ERROR|runtime error|deadly signal|ERROR: libFuzzer' "$out/$h/log" || tail -40 "$out/$h/log"
  fi
done
exit $failed
