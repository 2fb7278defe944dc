"""The bound env and evaluate() against the CLI: `tandem rollout` records the rewards and actions of the same
env (scenario, seed: env rng seed + 0) under the same scripted controller, `tandem eval --json` the same dict."""
import csv
import json
import subprocess

import numpy as np

import tandem
from conftest import BOXES

TIMING_KEYS = {"wall_s", "decisions_per_s"}  # measured, not computed


def test_rewards_and_actions_match_tandem_rollout(tandem_bin, tmp_path):
    out = tmp_path / "rollout"
    subprocess.run([tandem_bin, "rollout", "--scenario", BOXES, "--seed", "4", "--duration", "6", "--out", str(out)],
                   check=True, capture_output=True)
    with open(out / "trajectory.csv") as f:
        rows = list(csv.DictReader(f))[1:]  # row 0 is the start state
    env = tandem.VecEnv(scenario=BOXES, num_envs=1, seed=4, threads=1, overrides=["num_threads=1"])
    policy = tandem.scripted_policy()
    obs = env.reset()
    for k, row in enumerate(rows):
        action = policy.act(obs)
        expected = [float(row[c]) for c in ("a1_vx", "a1_vy", "a1_wz", "a2_vx", "a2_vy", "a2_wz")]
        np.testing.assert_allclose(action[0], expected, atol=1e-4, err_msg=f"step {k}")
        obs, reward, terminated, truncated, _ = env.step(action)
        assert abs(float(reward[0]) - float(row["reward"])) <= 1e-5 + 1e-4 * abs(float(row["reward"])), f"step {k}"
        assert not (terminated[0] or truncated[0])  # the CLI's --duration 6 ends its run; the env runs 70 s
    assert len(rows) == 120  # 6 s at 20 Hz


def test_evaluate_returns_the_eval_json(tandem_bin):
    args = ["--scenario", BOXES, "--method", "ppo", "--policy", "models/ppo_centralized.pt", "--trials", "3",
            "--duration", "8", "--seed", "2"]
    cli = json.loads(subprocess.run([tandem_bin, "eval", *args, "--json"], check=True, capture_output=True,
                                    text=True).stdout)
    policy = tandem.load_policy("models/ppo_centralized.pt")
    assert policy.kind == "ppo"
    py = tandem.evaluate(scenario=BOXES, policy=policy, trials=3, duration=8, seed=2)
    assert list(py) == list(cli)
    for key in cli:
        if key not in TIMING_KEYS:
            assert py[key] == cli[key], key
    # a path, and a Python callable, give the same trials
    by_path = tandem.evaluate(scenario=BOXES, policy="models/ppo_centralized.pt", trials=3, duration=8, seed=2)
    by_call = tandem.evaluate(scenario=BOXES, policy=lambda o: policy.act(o), trials=3, duration=8, seed=2)
    for d in (by_path, by_call):
        assert d["success_rate"] == cli["success_rate"] and d["end_reasons"] == cli["end_reasons"]
    assert by_call["method"] == "python"
