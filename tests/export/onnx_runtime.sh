#!/usr/bin/env bash
# CTest onnx_runtime: the shipped policies exported to ONNX (tandem export --format onnx), run in ONNX Runtime
# (onnxruntime-node, tests/export/onnx_check.js) on observations recorded from rollouts (tests/export/onnx_record:
# Boxes and Corridor for the carrying policies, the locomotion task for the locomotion policies, blind and with the
# height scan) and compared with
# tandem's own actions: max |difference| <= 1e-5. Exits 77 (reported as skipped, with the reason) when node or
# ONNX Runtime is missing; scripts/setup.sh installs both.
#   tests/export/onnx_runtime.sh TANDEM ONNX_RECORD SRC OUT_DIR
set -euo pipefail
TANDEM=$1 RECORD=$2 SRC=$3 OUT=$4
NODE=${TANDEM_NODE:-node}
ORT_DIR=${TANDEM_ORT_DIR:-/opt/tandem-ort}
if ! command -v "$NODE" >/dev/null 2>&1; then
  echo "SKIPPED: node is not installed (TANDEM_NODE='$NODE'); bash scripts/setup.sh installs nodejs and ONNX Runtime"
  exit 77
fi
if ! TANDEM_ORT_DIR=$ORT_DIR "$NODE" -e "require('$ORT_DIR/node_modules/onnxruntime-node')" >/dev/null 2>&1; then
  echo "SKIPPED: ONNX Runtime is not installed: no onnxruntime-node under TANDEM_ORT_DIR=$ORT_DIR;" \
       "bash scripts/setup.sh installs it (npm install --ignore-scripts onnxruntime-node@1.30.0)"
  exit 77
fi
cd "$SRC"
rm -rf "$OUT"
mkdir -p "$OUT"
export OMP_WAIT_POLICY=PASSIVE

# The centralized PPO policy and MAPPO, trained with configs/ours.yaml (models/*.meta.json).
"$TANDEM" --config configs/ours.yaml export --policy models/ppo_centralized.pt --format onnx --out "$OUT/ppo.onnx"
"$TANDEM" --config configs/ours.yaml export --policy models/mappo.pt --format onnx --out "$OUT/mappo.onnx"
# The locomotion policy, from its checkpoint and from the frozen actor the full-body model loads.
"$TANDEM" export --policy models/locomotion.pt --format onnx --out "$OUT/locomotion.onnx"
"$TANDEM" export --policy models/locomotion.mlp --out "$OUT/locomotion_mlp.onnx"
# The locomotion policy that reads the height scan (105 inputs), on the relief curriculum's tiles.
"$TANDEM" --config configs/relief_scan.yaml export --policy models/ablation/locomotion_relief_scan.pt --format onnx \
  --out "$OUT/locomotion_scan.onnx"

scenarios=(--scenario configs/scenarios/boxes.yaml --scenario configs/scenarios/corridor.yaml)
"$RECORD" --config configs/ours.yaml --method ppo --policy models/ppo_centralized.pt "${scenarios[@]}" \
  --per-scenario 600 --out "$OUT/ppo.rec"
"$RECORD" --config configs/ours.yaml --method mappo --policy models/mappo.pt "${scenarios[@]}" \
  --per-scenario 600 --out "$OUT/mappo.rec"
"$RECORD" --method locomotion --policy models/locomotion.pt --mlp models/locomotion.mlp --steps 1200 \
  --out "$OUT/locomotion.rec"
"$RECORD" --config configs/relief_scan.yaml --method locomotion --policy models/ablation/locomotion_relief_scan.pt \
  --mlp models/ablation/locomotion_relief_scan.mlp --steps 1200 --out "$OUT/locomotion_scan.rec"

status=0
for pair in ppo:ppo mappo:mappo locomotion:locomotion locomotion_mlp:locomotion locomotion_scan:locomotion_scan; do
  model=${pair%%:*} rec=${pair##*:}
  TANDEM_ORT_DIR=$ORT_DIR "$NODE" tests/export/onnx_check.js "$OUT/$model.onnx" "$OUT/$rec.rec" --tol 1e-5 \
    --json "$OUT/$model.check.json" || status=1
done

# docs/onnx.md's example: each carrying graph drives tandem.VecEnv (the Python module) on Boxes for 20 trials; its
# successes must match `tandem eval` of the same checkpoint to within one trial.
if [ -z "${TANDEM_PYTHONPATH:-}" ] || ! PYTHONPATH=$TANDEM_PYTHONPATH /usr/bin/python3 -c "import tandem, onnx" 2>/dev/null; then
  echo "onnx_runtime: docs/onnx.md's example not run: no Python module tandem (TANDEM_PYTHONPATH='${TANDEM_PYTHONPATH:-}')" \
       "or no python3-onnx"
  exit $status
fi
for pair in ppo:ppo_centralized mappo:mappo; do
  model=${pair%%:*} ckpt=${pair##*:}
  line=$(PYTHONPATH=$TANDEM_PYTHONPATH TANDEM_ORT_DIR=$ORT_DIR TANDEM_NODE=$NODE \
         /usr/bin/python3 examples/onnx/run_boxes.py "$OUT/$model.onnx" 20)
  echo "$line"
  "$TANDEM" --config configs/ours.yaml eval --method "$model" --policy "models/$ckpt.pt" \
    --scenario configs/scenarios/boxes.yaml --trials 20 --json "$OUT/$model.eval.json" >/dev/null
  onnx_ok=$(sed -E 's#.*: ([0-9]+)/20 trials.*#\1#' <<<"$line")
  eval_ok=$(/usr/bin/python3 -c "import json; print(round(20 * json.load(open('$OUT/$model.eval.json'))['success_rate']))")
  echo "onnx_runtime: $model on Boxes: ONNX Runtime driving tandem.VecEnv $onnx_ok/20, tandem eval $eval_ok/20"
  if [ $((onnx_ok - eval_ok)) -gt 1 ] || [ $((eval_ok - onnx_ok)) -gt 1 ]; then
    echo "FAIL: $model: the example's $onnx_ok/20 differs from tandem eval's $eval_ok/20 by more than one trial"
    status=1
  fi
done
exit $status
