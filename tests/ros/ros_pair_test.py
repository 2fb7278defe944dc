#!/usr/bin/env python3
"""ros_pair: tandem_ros against the simulated robot pair tandem_ros_sim over a ROS 1 master on a loopback port
(ros/tandem_ros_pair.sh), the assertions of the deployed node:
  A. Empty to the goal, with one bad message of each kind injected at 5 s: the goal reached, commands at 20 +- 1 Hz,
     no NaN command, each bad message rejected and counted once.
     The world -> object tf (recorded by tests/ros/ros_pair_probe.py): at 20 +- 1 Hz, each the midpoint of the two
     odometries (agent 2's through the simulator's world_from_odom2) it was computed from.
  B. 4 s on Empty recording every input, a joystick (the probe: stick full left from 0.5 s after the first tf, and
     one reading out of range), odometry stopped at 3 s: the node switches to the joystick and c_obj = (0, 1), the
     object moves to its left, the out-of-range reading is counted, the commands identical (1e-5) to tandem's
     in-process DeployPipeline on the same inputs (tandem_ros_replay), and zero within 200 ms after odometry stops.
usage: ros_pair_test.py --bin BUILD_DIR --tandem TANDEM --src SOURCE_DIR --work WORK_DIR
"""
import argparse
import csv
import math
import os
import re
import shutil
import signal
import socket
import subprocess
import sys


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def run_pair(a, out, sim_params, node_params, probe_args):
    """ros/tandem_ros_pair.sh with the probe listening on the same master; the probe's CSVs land in out/probe."""
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(os.path.join(out, "probe"))
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI=f"http://127.0.0.1:{port}", ROS_IP="127.0.0.1",
               ROS_HOME=os.path.join(out, "probe"), ROS_LOG_DIR=os.path.join(out, "probe"))
    probe = subprocess.Popen(["/usr/bin/python3", os.path.join(a.src, "tests", "ros", "ros_pair_probe.py"), "--out",
                              os.path.join(out, "probe")] + probe_args, env=env,
                             stdout=open(os.path.join(out, "probe", "probe.log"), "w"), stderr=subprocess.STDOUT)
    cmd = [os.path.join(a.src, "ros", "tandem_ros_pair.sh"), a.bin, str(port), out, a.policy,
           os.path.join(a.src, "configs", "scenarios", "empty.yaml"), "--"] + sim_params + ["--"] + node_params
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=150)
    finally:
        probe.send_signal(signal.SIGINT)
        try:
            probe.wait(timeout=10)
        except subprocess.TimeoutExpired:
            probe.kill()
            probe.wait()
    print(p.stdout, p.stderr, sep="", end="")
    return p.returncode


def rows(path):
    return list(csv.DictReader(open(path))) if os.path.exists(path) else []


def world_from_odom2(out):
    """Agent 2's odometry frame in agent 1's: the simulator's parameter the node was given, as the probe read it."""
    path = os.path.join(out, "probe", "world_from_odom2.txt")
    return tuple(float(v) for v in open(path).read().split()) if os.path.exists(path) else None


def predicted(o, t):
    """Odometry o = [stamp, x, y, yaw, vx, vy, wz] carried to time t at its body twist (deploy.latency_compensation:
    deploy/object_frame.h predicted_to, the SE(2) exponential), as [x, y]."""
    dt = max(t - o[0], 0.0)
    th = o[6] * dt
    a, b = (math.sin(th) / th, (1.0 - math.cos(th)) / th) if abs(th) > 1e-6 else (1.0 - th * th / 6.0, th / 2.0)
    dx, dy = o[4] * dt, o[5] * dt
    bx, by = a * dx - b * dy, b * dx + a * dy
    c, s = math.cos(o[3]), math.sin(o[3])
    return [o[1] + c * bx - s * by, o[2] + s * bx + c * by]


def check_tf(out):
    """A: the world -> object tf at 20 +- 1 Hz, each the midpoint of two odometries the probe saw.

    The node publishes r_obj = (r_base1 + w2 * r_base2) / 2 (float64 throughout) from the latest odometry it had
    taken at the tick, each pose carried to the tick's time at its own twist (deploy.latency_compensation, on in
    paper.yaml); the probe sees the same messages: one of the last three each robot sent up to the tf's stamp (the
    node may not have taken the newest yet), carried the same way, gives the tf's translation to TF_TOLERANCE."""
    tf = [r for r in rows(os.path.join(out, "probe", "tf.csv")) if r["parent"] == "world" and r["child"] == "object"]
    stamps = [float(r["stamp_s"]) for r in tf]
    rate = (len(stamps) - 1) / (stamps[-1] - stamps[0]) if len(stamps) > 1 else 0.0
    check(len(tf) > 100 and abs(rate - 20.0) <= 1.0, f"A: world -> object on /tf at {rate:.3f} Hz over {len(tf)}")
    w = world_from_odom2(out)
    check(w is not None, "A: the probe read /tandem_ros_sim/world_from_odom2")
    if w is None or not tf:
        return
    odom = []
    for i in (1, 2):
        kept, last = [], -math.inf
        for r in rows(os.path.join(out, "probe", f"odom{i}.csv")):
            v = [float(r[k]) for k in ("stamp_s", "x", "y", "yaw", "vx", "vy", "wz")]
            if all(math.isfinite(x) for x in v) and v[0] >= last:  # what the node takes (it rejects the rest)
                kept.append(v)
                last = v[0]
        odom.append(kept)
    c, s = math.cos(w[2]), math.sin(w[2])
    worst, far, judged = 0.0, 0, 0
    for r in tf:
        t, x, y = float(r["stamp_s"]), float(r["x"]), float(r["y"])
        cands = [[o for o in odom[i] if o[0] <= t][-3:] for i in (0, 1)]
        if not cands[0] or not cands[1]:
            continue
        judged += 1
        best = math.inf
        for p1 in cands[0]:
            q1 = predicted(p1, t)
            for p2 in cands[1]:
                q2 = predicted(p2, t)
                mx = 0.5 * (q1[0] + w[0] + c * q2[0] - s * q2[1])
                my = 0.5 * (q1[1] + w[1] + s * q2[0] + c * q2[1])
                best = min(best, math.hypot(mx - x, my - y))
        worst = max(worst, best)
        far += best > TF_TOLERANCE
    check(judged > 100 and far == 0,
          f"A: {judged} tf translations the midpoint of two odometries within {TF_TOLERANCE} m (worst {worst:.2e} m)")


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
JOY_MIN_LEFT = 0.1  # [m] measured: see docs/results.md "ROS 1"
# [m] float64 rounding of a few operations on coordinates of at most ~10 m (~1e-14), and of the prediction's dt: the
# node's and the probe's stamps (~1.8e9 s, one ulp 2.4e-7 s) may round one ulp apart, at most 1 m/s -> ~5e-7 m.
TF_TOLERANCE = 1e-6


def check(ok, what):
    print(("ok:   " if ok else "FAIL: ") + what)
    if not ok:
        failures.append(what)


def check_joystick(out):
    """B: the probe's stick (full left) makes the joystick the command source with c_obj = (0, 1), the object moves to
    its left, and the one reading out of range is rejected and counted."""
    joy = rows(os.path.join(out, "probe", "joy.csv"))
    check(len(joy) > 20, f"B: the probe published {len(joy)} joystick readings")
    if not joy:
        return
    t_joy = float(joy[0]["wall_s"])
    diag = [r for r in rows(os.path.join(out, "probe", "diag.csv")) if float(r["recv_s"]) >= t_joy + 0.1]
    joy_diag = [r for r in diag if r["command_source"] == "joystick"]
    check(joy_diag and len(joy_diag) == len(diag),
          f"B: /diagnostics' command_source joystick in {len(joy_diag)} of {len(diag)} messages after the stick")
    c_obj = [(float(r["c_obj_x"]), float(r["c_obj_y"])) for r in joy_diag if r["c_obj_x"]]
    check(c_obj and all(abs(x) < 1e-6 and abs(y - 1.0) < 1e-6 for x, y in c_obj),
          f"B: c_obj = (0, 1) (stick full left) in /diagnostics: {c_obj}")
    tf = [r for r in rows(os.path.join(out, "probe", "tf.csv")) if r["child"] == "object"]
    before = [r for r in tf if float(r["stamp_s"]) <= t_joy]
    after = [r for r in tf if float(r["stamp_s"]) > t_joy + 1.0]
    if before and after:
        x0, y0, yaw0 = (float(before[-1][k]) for k in ("x", "y", "yaw"))
        dx, dy = float(after[-1]["x"]) - x0, float(after[-1]["y"]) - y0
        left = -math.sin(yaw0) * dx + math.cos(yaw0) * dy
        ahead = math.cos(yaw0) * dx + math.sin(yaw0) * dy
        dt = float(after[-1]["stamp_s"]) - float(before[-1]["stamp_s"])
        check(left > JOY_MIN_LEFT,
              f"B: the object moved {left:.3f} m to its left (> {JOY_MIN_LEFT}) and {ahead:.3f} m ahead in {dt:.2f} s "
              "of the stick")
    else:
        check(False, "B: tf before and more than 1 s after the stick")
    check(counters(os.path.join(out, "node.log")).get("rejected_joystick") == 1,
          "B: the joystick reading out of range rejected and counted once")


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
    rc = run_pair(a, out, ["_inject_faults_at_s:=5.0", "_log:=" + os.path.join(out, "cmds.csv")], [],
                  ["--joy-after-s", "-1"])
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
    check_tf(out)

    # B: in-process equality and the watchdog.
    out = os.path.join(a.work, "watchdog")
    rec = os.path.join(out, "record.txt")
    run_pair(a, out, ["_max_time_s:=4.0", "_stop_odom_after_s:=3.0", "_log:=" + os.path.join(out, "cmds.csv")],
             ["_record:=" + rec, "_record_points:=true"], ["--joy-after-s", "0.5"])
    check_joystick(out)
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
