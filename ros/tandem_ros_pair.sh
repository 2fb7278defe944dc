#!/usr/bin/env bash
# Starts a ROS 1 master on a loopback port, the simulated robot pair tandem_ros_sim on a scenario and the node
# tandem_ros next to it; waits for the episode to end, stops the node (SIGINT: it flushes its ~record) and the master.
# Exit status: the simulator's (0 goal reached, 1 not, 2 bad input).
#   ros/tandem_ros_pair.sh BIN_DIR PORT OUT_DIR POLICY.mlp [SCENARIO.yaml] [-- SIM_PARAMS... [-- NODE_PARAMS...]]
# SIM_PARAMS and NODE_PARAMS are ROS private parameters (_name:=value). Logs, the master's and both nodes', go to
# OUT_DIR (master.log, sim.log, node.log, ROS_HOME and ROS_LOG_DIR); nothing is written elsewhere.
set -euo pipefail
src=$(cd "$(dirname "$0")/.." && pwd)
[[ $# -ge 4 ]] || { echo "usage: $0 BIN_DIR PORT OUT_DIR POLICY.mlp [SCENARIO] [-- SIM_PARAMS [-- NODE_PARAMS]]" >&2; exit 2; }
bin=$1 port=$2 out=$3 policy=$4
shift 4
scenario=$src/configs/scenarios/empty.yaml
if [[ $# -gt 0 && $1 != "--" ]]; then scenario=$1; shift; fi
config=${TANDEM_CONFIG:-$src/configs/paper.yaml}
sim_params=() node_params=()
if [[ $# -gt 0 && $1 == "--" ]]; then
  shift
  while [[ $# -gt 0 && $1 != "--" ]]; do sim_params+=("$1"); shift; done
  [[ $# -gt 0 ]] && shift
  node_params=("$@")
fi
mkdir -p "$out"
export ROS_MASTER_URI=http://127.0.0.1:$port ROS_IP=127.0.0.1 ROS_HOME=$out/ros_home ROS_LOG_DIR=$out/ros_log
pids=()
cleanup() {
  local p
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
}
trap cleanup EXIT
master_up() { python3 -c "import xmlrpc.client as x; x.ServerProxy('$ROS_MASTER_URI').getPid('/tandem_ros_pair')" \
  >/dev/null 2>&1; }
if master_up; then echo "$0: a ROS master already answers on port $port" >&2; exit 2; fi
rosmaster --core -p "$port" >"$out/master.log" 2>&1 &
pids+=($!)
t0=$(date +%s.%N)
for _ in $(seq 1 150); do master_up && break; sleep 0.1; done
master_up || { echo "$0: the ROS master did not start on port $port (see $out/master.log)" >&2; exit 2; }
echo "tandem_ros_pair: master up after $(python3 -c "print(f'{$(date +%s.%N) - $t0:.2f}')") s on $ROS_MASTER_URI"

"$bin/tandem_ros_sim" "_config:=$config" "_scenario:=$scenario" "${sim_params[@]}" >"$out/sim.log" 2>&1 &
sim=$!
pids+=($sim)
# The simulator sets agent 2's odometry frame in agent 1's (the node's world) once its world is built.
w=""
for _ in $(seq 1 150); do
  w=$(python3 -c "
import xmlrpc.client as x
code, _, v = x.ServerProxy('$ROS_MASTER_URI').getParam('/tandem_ros_pair', '/tandem_ros_sim/world_from_odom2')
assert code == 1
print('[%r, %r, %r]' % tuple(v))" 2>/dev/null) && break
  kill -0 "$sim" 2>/dev/null || break
  sleep 0.1
done
[[ -n "$w" ]] || { echo "$0: tandem_ros_sim did not start (see $out/sim.log)" >&2; cat "$out/sim.log" >&2; exit 2; }
"$bin/tandem_ros" "_config:=$config" "_policy:=$policy" "_world_from_odom2:=$w" "${node_params[@]}" \
  >"$out/node.log" 2>&1 &
node=$!
pids+=($node)
rc=0
wait "$sim" || rc=$?
kill -INT "$node" 2>/dev/null || true
wait "$node" || true
tail -n 3 "$out/sim.log"
exit "$rc"
