"""Bad arguments raise Python exceptions carrying the C++ message; the interpreter survives every one."""
import numpy as np
import pytest

import tandem
from conftest import BOXES, MINI


def test_bad_config_file_and_value():
    with pytest.raises(ValueError, match="no_such_config.yaml"):
        tandem.VecEnv(config="configs/no_such_config.yaml")
    with pytest.raises(ValueError, match=r"action\.v_max"):
        tandem.VecEnv(config=MINI, overrides=["action.v_max=nan"])
    with pytest.raises(ValueError, match="KEY=VALUE|="):
        tandem.VecEnv(config=MINI, overrides=["no_equals_sign"])


def test_bad_counts_and_seeds():
    with pytest.raises(ValueError, match=r"num_envs must be in \[1, 65536\], got 0"):
        tandem.VecEnv(config=MINI, num_envs=0)
    with pytest.raises(ValueError, match=r"seed must be in \[0, 2147483647\], got -1"):
        tandem.VecEnv(config=MINI, seed=-1)
    with pytest.raises(ValueError, match="threads must be"):
        tandem.VecEnv(config=MINI, threads=0)
    with pytest.raises(TypeError):
        tandem.VecEnv(config=MINI, num_envs="four")


def test_bad_scenario():
    with pytest.raises(ValueError, match="missing.yaml"):
        tandem.VecEnv(scenario="configs/scenarios/missing.yaml")


def test_bad_actions():
    env = tandem.VecEnv(scenario=BOXES, num_envs=2, seed=0, threads=1)
    env.reset()
    with pytest.raises(ValueError, match=r"actions must have shape \(2, 6\), got \(2, 5\)"):
        env.step(np.zeros((2, 5), np.float32))
    with pytest.raises(ValueError, match=r"got \(12,\)"):
        env.step(np.zeros(12, np.float32))
    with pytest.raises(TypeError, match="float array"):
        env.step(np.zeros((2, 6), np.int64))
    with pytest.raises(TypeError):
        env.step(None)
    with pytest.raises(ValueError, match="levels"):
        env.set_levels([0])
    env.step(np.zeros((2, 6), np.float32))  # still usable


def test_bad_policies_and_evaluations():
    with pytest.raises(ValueError, match="nothing.pt"):
        tandem.load_policy("models/nothing.pt")
    with pytest.raises(ValueError, match="nothing.mlp"):
        tandem.load_policy("models/nothing.mlp")
    with pytest.raises(ValueError, match="method must be ppo, mappo or mlp, got 'sac'"):
        tandem.load_policy("models/ppo_centralized.pt", method="sac")
    with pytest.raises(ValueError, match=r"trials must be in \[1, 100000\], got 0"):
        tandem.evaluate(scenario=BOXES, policy="scripted", trials=0)
    with pytest.raises(ValueError, match="carrying task needs"):
        tandem.evaluate(scenario=BOXES, policy=tandem.load_policy("models/locomotion.mlp"), trials=1)
    with pytest.raises(TypeError, match="policy must be"):
        tandem.evaluate(scenario=BOXES, policy=3, trials=1)
    p = tandem.scripted_policy()
    with pytest.raises(ValueError, match=r"obs must have shape \(n, 313\)"):
        p.act(np.zeros((2, 7), np.float32))
