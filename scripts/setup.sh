#!/usr/bin/env bash
# Installs every Debian package tandem needs (DESIGN.md section 6). Idempotent: skips what is installed.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config
  libmujoco-dev libqhull-dev   # Debian's mujocoConfig.cmake names /usr/include/libqhull_r
  libtorch-dev libopenblas0-pthread
  libgloo-dev                           # headers of libtorch's c10d ProcessGroupGloo: `train --distributed`
  libompl-dev
  libeigen3-dev
  libyaml-cpp-dev
  libcli11-dev
  libspdlog-dev libfmt-dev
  nlohmann-json3-dev
  libcairo2-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  clang-14 libclang-rt-14-dev llvm-14   # scripts/sanitize.sh and scripts/fuzz.sh: ASan, UBSan, libFuzzer, symbolizer
  clang-format-14                       # scripts/format.sh --check (.ci/run)
  ros-core-dev libtf2-ros-dev           # ros/: the ROS 1 node tandem_ros, tandem_ros_sim and the ros_pair test
  python3-diagnostic-msgs python3-nav-msgs python3-sensor-msgs  # ros_pair's probe (rospy comes with ros-core)
  python3-dev python3-pybind11 python3-numpy python3-pytest  # the Python module tandem (python/) and its python_* tests
  python3-torch                         # examples/python/ppo_torch.py only
  libegl-dev libopengl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri ffmpeg  # tandem render: EGL surfaceless (Mesa), encoder
  libonnx-dev libprotobuf-dev           # tandem export --format onnx: the ModelProto (src/export)
  python3-onnx                          # docs/onnx.md's example reads the graph's metadata_props
)
# ONNX Runtime for the onnx_runtime test and docs/onnx.md's example: onnxruntime-node from the npm registry (its CPU
# library ships inside the package), under TANDEM_ORT_DIR (CMake's cache variable of the same name), on node/npm
# (Debian's nodejs and npm, unless a node with npm is already there).
ORT_DIR=${TANDEM_ORT_DIR:-/opt/tandem-ort}
ORT_VERSION=1.30.0

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then missing+=(nodejs npm); fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} packages already installed"
else
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

ort_installed() {
  node -e "const p = require('$ORT_DIR/node_modules/onnxruntime-node/package.json');
           process.exit(p.version === '$ORT_VERSION' ? 0 : 1)" >/dev/null 2>&1
}
if ort_installed; then
  echo "setup: onnxruntime-node $ORT_VERSION already installed in $ORT_DIR"
else
  echo "setup: installing onnxruntime-node $ORT_VERSION into $ORT_DIR"
  $SUDO mkdir -p "$ORT_DIR"
  (cd "$ORT_DIR" && $SUDO npm install --ignore-scripts --no-audit --no-fund --loglevel=error \
    "onnxruntime-node@$ORT_VERSION")
  ort_installed || { echo "setup: onnxruntime-node did not install into $ORT_DIR" >&2; exit 1; }
fi
echo "setup: done"
