#!/usr/bin/env bash
# The test suite under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer: configures build-asan
# with clang-14, -DTANDEM_SANITIZE=ON and -DTANDEM_FUZZ=ON (one build serves this script and scripts/fuzz.sh; clang
# builds this about twice as fast as GCC 12 does), builds the tests and the CLI, and runs ctest. Any sanitizer report fails its test. Leaks of Debian's libraries that tandem cannot
# fix are suppressed in scripts/lsan.supp, each with its reason. The Debian libraries (libtorch, yaml-cpp, MuJoCo,
# OMPL, cairo) are not instrumented: their memory errors show only where they touch tandem's memory.
#   scripts/sanitize.sh [CTEST ARGS...]       env: ASAN_BUILD (build-asan), JOBS (nproc)
set -euo pipefail
cd "$(dirname "$0")/.."

build=${ASAN_BUILD:-build-asan}
jobs=${JOBS:-$(nproc)}

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export ASAN_SYMBOLIZER_PATH=/usr/lib/llvm-14/bin/llvm-symbolizer  # stacks with function names and lines
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp:print_suppressions=0

if [ ! -f "$build/build.ninja" ]; then
  mkdir -p "$build"
  CC=clang-14 CXX=clang++-14 cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTANDEM_SANITIZE=ON \
    -DTANDEM_FUZZ=ON > "$build/configure.log" || { cat "$build/configure.log"; exit 1; }
fi
start=$(date +%s)
cmake --build "$build" -j "$jobs"
built=$(date +%s)
# cli_docs is left out: it compares each verb's --help with docs/cli.md, no memory behaviour beyond what
# cli_exit_codes runs, and every run of the sanitized CLI spends about 3 s starting up (140 s in all).
(cd "$build" && ctest --output-on-failure -j "$jobs" -E '^cli_docs$' "$@")
echo "sanitize: build $((built - start)) s, tests $(($(date +%s) - built)) s"
