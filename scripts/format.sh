#!/usr/bin/env bash
# Formats the project's C++ with .clang-format (clang-format-14), or with --check reports every file that
# differs and exits 1 (run by .ci/run). Only tracked files under src/ app/ tests/ fuzz/ benchmarks/ ros/ python/.
set -euo pipefail
cd "$(dirname "$0")/.."
fmt=$(command -v clang-format-14 || command -v clang-format || true)
[[ -n "$fmt" ]] || { echo "format.sh: clang-format-14 not found (scripts/setup.sh installs it)" >&2; exit 2; }
mapfile -t files < <(git ls-files -- src app tests fuzz bench ros python | grep -E '\.(cpp|h|hpp|cc)$')
if [[ "${1:-}" == "--check" ]]; then
  "$fmt" --dry-run --Werror "${files[@]}"
  echo "format.sh: ${#files[@]} files formatted as .clang-format says"
else
  "$fmt" -i "${files[@]}"
fi
