#!/usr/bin/env python3
"""ros_pair: tandem_ros against the simulated robot pair tandem_ros_sim over a ROS 1 master on a loopback port
(ros/tandem_ros_pair.sh), issue 13's assertions:
  A. Empty to the goal, with one bad message of each kind injected at 5 s: the goal reached, commands at 20 +- 1 Hz,
     no NaN command, each bad message rejected and counted once.
  B. 4 s on Empty recording every input, odometry stopped at 3 s: the commands identical (1e-5) to tandem's
     in-process DeployPipeline on the same inputs (tandem_ros_replay), and zero within 200 ms after odometry stops.
usage: ros_pair_test.py --bin BUILD_DIR --tandem TANDEM --src SOURCE_DIR --work WORK_DIR
"""
import argparse
import csv
import math
import os
import re
import shutil
import socket
import subprocess
import sys


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run_pair(a, out, sim_params, node_params):
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(out)
    cmd = [os.path.join(a.src, "ros", "tandem_ros_pair.sh"), a.bin, str(free_port()), out, a.policy,
           os.path.join(a.src, "configs", "scenarios", "empty.yaml"), "--"] + sim_params + ["--"] + node_params
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=150)
    print(p.stdout, p.stderr, sep="", end="")
    return p.returncode


def commands(path):
    rows = list(csv.DictReader(open(path)))
    return {k: [r for r in rows if r["agent"] == k] for k in ("1", "2")}


def counters(node_log):
    m = re.search(r"tandem_ros: decisions .*", open(node_log).read())
    check(m is not None, f"the counter line in {node_log}")
    if m is None:
        return {}
    return {k: int(v) for k, v in re.findall(r"(\w+) (-?\d+)", m.group(0))}


failures = []


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def main():
    ap = argparse.ArgumentParser()
    for k in ("bin", "tandem", "src", "work"):
        ap.add_argument("--" + k, required=True)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    a.policy = os.path.join(a.work, "ppo_centralized.mlp")
    subprocess.run([a.tandem, "export", "--policy", os.path.join(a.src, "models", "ppo_centralized.pt"), "--out",
                    a.policy], check=True, capture_output=True)

    # A: to the goal on Empty, faults injected on the way.
    out = os.path.join(a.work, "goal")
    rc = run_pair(a, out, ["_inject_faults_at_s:=5.0", "_log:=" + os.path.join(out, "cmds.csv")], [])
    check(rc == 0, f"A: the goal on Empty reached over ROS (tandem_ros_sim exit {rc})")
    cmds = commands(os.path.join(out, "cmds.csv"))
    for agent, rows in cmds.items():
        stamps = [float(r["stamp_s"]) for r in rows]
        rate = (len(stamps) - 1) / (stamps[-1] - stamps[0]) if len(stamps) > 1 else 0.0
        check(abs(rate - 20.0) <= 1.0, f"A: agent {agent}'s commands at {rate:.3f} Hz (20 +- 1) over {len(rows)}")
        finite = all(math.isfinite(float(r[k])) for r in rows for k in ("vx", "vy", "wz"))
        check(finite, f"A: agent {agent}'s commands all finite")
    c = counters(os.path.join(out, "node.log"))
    for k in ("rejected_non_finite", "rejected_out_of_order", "rejected_map_size", "rejected_joystick",
              "rejected_cloud"):
        check(c.get(k) == 1, f"A: {k} = {c.get(k)} (one injected)")
    # The simulator judges the goal on the true object; the node's own waypoint list, on its drifting estimate, may
    # end a little later (informational).
    print(f"A: the node's waypoint command done: {c.get('goal_reached')}")

    # B: in-process equality and the watchdog.
    out = os.path.join(a.work, "watchdog")
    rec = os.path.join(out, "record.txt")
    run_pair(a, out, ["_max_time_s:=4.0", "_stop_odom_after_s:=3.0", "_log:=" + os.path.join(out, "cmds.csv")],
             ["_record:=" + rec, "_record_points:=true"])
    p = subprocess.run([os.path.join(a.bin, "tandem_ros_replay"), os.path.join(a.src, "configs", "paper.yaml"),
                        a.policy, rec, "1e-5"], capture_output=True, text=True)
    print(p.stdout, p.stderr, sep="", end="")
    check(p.returncode == 0, "B: the node's commands identical to the in-process pipeline on the same inputs")
    m = re.search(r"odometry stopped at wall ([0-9.]+)", open(os.path.join(out, "sim.log")).read())
    check(m is not None, "B: the simulator stopped odometry")
    if m:
        t_stop = float(m.group(1))
        for agent, rows in commands(os.path.join(out, "cmds.csv")).items():
            after = [r for r in rows if float(r["stamp_s"]) >= t_stop]
            zero = [all(float(r[k]) == 0.0 for k in ("vx", "vy", "wz")) for r in after]
            first = next((i for i, z in enumerate(zero) if z), None)
            delay = float(after[first]["stamp_s"]) - t_stop if first is not None else math.inf
            check(delay <= 0.2 and all(zero[first:]),
                  f"B: agent {agent}'s commands zero {delay:.3f} s after odometry stopped (<= 0.2) and after")
    if failures:
        print(f"ros_pair: {len(failures)} failures")
        return 1
    shutil.rmtree(out, ignore_errors=True)  # the record holds every point of every scan
    return 0


if __name__ == "__main__":
    sys.exit(main())
