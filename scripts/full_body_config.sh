#!/usr/bin/env bash
# Writes configs/full_body.yaml from configs/paper.yaml: the same file with the two full-body changes
# (locomotion.model and sim.dt). tests/core/config_test.cpp fails when the two drift apart.
set -euo pipefail
cd "$(dirname "$0")/.."
{
  echo "# The full-body world (issue 5): configs/paper.yaml with the two changes below, nothing else (a test keeps the"
  echo "# two files in step; regenerate with scripts/full_body_config.sh). \`locomotion.model: full_body\` swaps the"
  echo "# reduced-order bases for two 12-joint quadrupeds; physics runs at 200 Hz (policy 50 Hz, high level 20 Hz)."
  sed -e 's|^  model: reduced_order .*|  model: full_body       # FULL BODY: two legged robots and the bar (paper.yaml: reduced_order)|' \
      -e 's|^  dt: 0.01 .*|  dt: 0.005              # FULL BODY: 200 Hz physics, 10 steps per decision (paper.yaml: 0.01)|' \
      configs/paper.yaml
} > configs/full_body.yaml
