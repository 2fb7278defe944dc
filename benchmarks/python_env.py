#!/usr/bin/env python3
"""Throughput of tandem.VecEnv stepped from Python next to the same C++ VecEnv stepped from C++ in the same run.

    PYTHONPATH=build/python /usr/bin/python3 bench/python_env.py [--envs 64] [--steps 400] [--repeats 3]

Both step the same worlds (as `tandem bench env`: configs/scenarios/boxes.yaml unless --curriculum) with the
same random actions from [v_min, v_max]; the C++ reference (tandem._cpp_step_rate) is VecEnv::step in a C++
loop, the Python figure is env.step(actions) in a Python loop with every output the binding returns (the views,
the infos dict). Figures are medians of interleaved repeats; the ratio is the target (>= 0.8).
"""
import argparse
import json
import statistics
import time

import numpy as np

import tandem


def python_rate(args, actions):
    env = tandem.VecEnv(config=args.config, num_envs=args.envs, seed=args.seed, scenario=args.scenario,
                        threads=args.threads)
    env.reset()
    env.step(actions[0])  # warm-up, as the C++ reference
    t0 = time.perf_counter()
    for a in actions[1:]:
        obs, reward, terminated, truncated, infos = env.step(a)
    return args.envs * (len(actions) - 1) / (time.perf_counter() - t0)


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--config", default="configs/paper.yaml")
    p.add_argument("--scenario", default="configs/scenarios/boxes.yaml")
    p.add_argument("--curriculum", action="store_true", help="step the training curriculum instead")
    p.add_argument("--envs", type=int, default=64)
    p.add_argument("--steps", type=int, default=400)
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--seed", type=int, default=7)
    p.add_argument("--json", action="store_true", help="print the figures as JSON")
    args = p.parse_args()
    if args.curriculum:
        args.scenario = None
    probe = tandem.VecEnv(config=args.config, num_envs=1, scenario=args.scenario, threads=1)
    rng = np.random.default_rng(args.seed)
    actions = rng.uniform(probe.action_low, probe.action_high, (args.steps + 1, args.envs, 6)).astype(np.float32)
    cpp, py = [], []
    for _ in range(args.repeats):
        cpp.append(tandem._cpp_step_rate(args.config, args.scenario, args.envs, args.seed, args.threads, actions))
        py.append(python_rate(args, actions))
    r = {"world": args.scenario or "curriculum", "fidelity": "full_body" if probe.full_body else "reduced_order",
         "envs": args.envs, "steps": args.steps, "threads": args.threads, "repeats": args.repeats,
         "cpp_env_steps_per_s": statistics.median(cpp), "python_env_steps_per_s": statistics.median(py)}
    r["ratio"] = r["python_env_steps_per_s"] / r["cpp_env_steps_per_s"]
    if args.json:
        print(json.dumps(r, indent=2))
    else:
        print(f"{r['fidelity']} env on {r['world']}: {args.envs} envs x {args.steps} steps, {args.threads} threads, "
              f"medians of {args.repeats}")
        print(f"  C++ VecEnv::step loop      {r['cpp_env_steps_per_s']:10.0f} env steps/s")
        print(f"  Python tandem.VecEnv.step  {r['python_env_steps_per_s']:10.0f} env steps/s")
        print(f"  Python / C++               {r['ratio']:10.3f}   (target >= 0.8)")


if __name__ == "__main__":
    main()
