#!/usr/bin/env python3
"""The deployment table of docs/results.md from the JSON files scripts/eval_deploy.sh writes (tandem eval --json).
usage: scripts/deploy_table.py DIR"""
import json
import os
import sys


def cell(path):
    if not os.path.exists(path):
        return None
    j = json.load(open(path))
    d = j.get("deploy") or {}
    row = [f"{100 * j['success_rate']:.0f}", f"{100 * j['collision_free_success_rate']:.0f}",
           f"{j['path_length']['object']['mean']:.2f}", f"{j['time_to_goal_s']['mean']:.1f}"]
    if d:
        p, y = d["object_position_error_m"], d["object_yaw_error_rad"]
        row += [f"{100 * p['mean']:.1f} / {100 * p['max']:.1f}", f"{1000 * y['mean']:.1f} / {1000 * y['max']:.1f}",
                f"{100 * d['submap_cells_within_0p1m']:.1f}", f"{d['watchdog_stops']} / {d['decisions']}"]
    else:
        row += ["-"] * 4
    return row


def main(out):
    print("| scenario | perception | latency [ms] | compensation | SR [%] | CF-SR [%] | L_obj [m] | time to goal [s] | "
          "position error [cm] mean / max | yaw error [mrad] mean / max | submap cells within 0.1 m [%] | "
          "stops / decisions |")
    print("| --- " * 12 + "|")
    for s in ("empty", "corridor", "boxes"):
        rows = [("env", 0, "-", f"{s}_env")]
        for tag, name in (("nocomp", "off"), ("comp", "on")):
            rows.append(("privileged", 100, name, f"{s}_privileged_100_{tag}"))
        for lat in (0, 50, 100, 200):
            for tag, name in (("nocomp", "off"), ("comp", "on")):
                rows.append(("onboard", lat, name, f"{s}_onboard_{lat}_{tag}"))
        for perception, lat, comp, stem in rows:
            c = cell(os.path.join(out, stem + ".json"))
            if c is not None:
                print("| " + " | ".join([s, perception, str(lat), comp] + c) + " |")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
