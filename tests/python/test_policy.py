"""tandem.load_policy: .pt checkpoints through the C++ learner, .mlp frozen actors, the scripted controller."""
import numpy as np

import tandem
from conftest import BOXES


def test_checkpoint_acts_deterministically_within_bounds():
    env = tandem.VecEnv(scenario=BOXES, num_envs=4, seed=0, threads=1)
    obs = np.array(env.reset())
    p = tandem.load_policy("models/ppo_centralized.pt")
    assert (p.obs_dim, p.action_dim) == (env.obs_dim, 6)
    a = p.act(obs)
    assert a.shape == (4, 6) and a.dtype == np.float32
    assert np.array_equal(a, p.act(obs))
    np.testing.assert_allclose(a[1], p.act(obs[1]), atol=1e-5)  # batch 1 vs 4: float rounding of the matmuls
    assert np.all(a >= env.action_low) and np.all(a <= env.action_high)
    env.step(a)


def test_mappo_checkpoint_is_told_apart_by_its_layout():
    p = tandem.load_policy("models/mappo.pt")
    assert p.kind == "mappo" and p.act(np.zeros(p.obs_dim, np.float32)).shape == (6,)


def test_frozen_actor():
    p = tandem.load_policy("models/locomotion.mlp")
    assert p.kind == "mlp" and p.obs_dim > 0 and p.action_dim > 0
    x = np.zeros((3, p.obs_dim), np.float32)
    assert p.act(x).shape == (3, p.action_dim) and np.all(np.isfinite(p.act(x)))
