"""tandem.VecEnv: shapes, dtypes, spaces, aliasing, determinism by seed and the batch's per-env seeds."""
import numpy as np
import pytest

import tandem
from conftest import BOXES, MINI


def random_actions(env, steps, seed):
    rng = np.random.default_rng(seed)
    return rng.uniform(env.action_low, env.action_high, (steps, env.num_envs, 6)).astype(np.float32)


def rollout(env, actions):
    obs = [np.array(env.reset())]
    rewards, terminated, truncated = [], [], []
    for a in actions:
        o, r, te, tr, _ = env.step(a)
        obs.append(np.array(o))
        rewards.append(np.array(r))
        terminated.append(np.array(te))
        truncated.append(np.array(tr))
    return np.stack(obs), np.stack(rewards), np.stack(terminated), np.stack(truncated)


def test_shapes_dtypes_and_spaces():
    env = tandem.VecEnv(config=MINI, num_envs=4, seed=3, threads=2)
    assert env.obs_dim == 19 + 14 * 21 and env.action_dim == 6 and env.num_envs == 4
    obs = env.reset()
    assert obs.shape == (4, env.obs_dim) and obs.dtype == np.float32
    assert env.observation_space.shape == (4, env.obs_dim) and env.single_observation_space.shape == (env.obs_dim,)
    assert env.action_space.shape == (4, 6) and env.single_action_space.shape == (6,)
    assert np.all(env.action_space.low == np.float32(env.action_low)) and env.action_low == -env.action_high
    assert env.action_space.contains(env.action_space.sample(np.random.default_rng(0)))
    obs, reward, terminated, truncated, infos = env.step(np.zeros((4, 6), np.float32))
    assert obs.shape == (4, env.obs_dim) and obs.dtype == np.float32
    assert reward.shape == (4,) and reward.dtype == np.float32
    assert terminated.dtype == np.bool_ and truncated.dtype == np.bool_ and terminated.shape == (4,)
    names = env.reward_term_names
    assert len(names) == len(env.reward_term_weights) >= 9 and "tracking_command" in names
    assert infos["reward_terms"].shape == (4, len(names)) and infos["reward_terms"].dtype == np.float32
    assert infos["level"].dtype == np.int32 and infos["end_reason"].dtype == np.int8
    assert infos["success"].dtype == np.bool_ and infos["episodes"] == []
    assert env.end_reason_names[0] == "none" and "goal" in env.end_reason_names
    assert env.uses_curriculum and env.num_levels == 6 and not env.full_body and env.dt == pytest.approx(0.05)
    # the step's reward is the sum of its weighted terms
    np.testing.assert_allclose(infos["reward_terms"].sum(axis=1), reward, rtol=1e-5, atol=1e-6)


def test_arrays_are_readonly_views_overwritten_by_the_next_step():
    env = tandem.VecEnv(scenario=BOXES, num_envs=2, seed=0, threads=1)
    obs = env.reset()
    with pytest.raises(ValueError):
        obs[0, 0] = 1.0
    kept = np.array(obs)
    obs2, *_ = env.step(np.full((2, 6), 0.3, np.float32))
    assert np.shares_memory(obs, obs2) and np.array_equal(obs, obs2)  # the same C++ buffer
    assert not np.array_equal(kept, obs2)
    assert env.observations.base is not None


def test_float64_and_lists_are_converted():
    env = tandem.VecEnv(scenario=BOXES, num_envs=2, seed=0, threads=1)
    env.reset()
    env.step(np.zeros((2, 6)))              # float64
    env.step([[0.1] * 6, [0.2] * 6])        # nested lists


def test_same_seed_same_rollout_other_seed_differs():
    a = tandem.VecEnv(config=MINI, num_envs=3, seed=11, threads=2)
    actions = random_actions(a, 40, 1)
    first = rollout(a, actions)
    second = rollout(tandem.VecEnv(config=MINI, num_envs=3, seed=11, threads=1), actions)  # threads do not matter
    for x, y in zip(first, second):
        np.testing.assert_array_equal(x, y)
    other = rollout(tandem.VecEnv(config=MINI, num_envs=3, seed=12, threads=2), actions)
    assert not np.array_equal(first[0], other[0])


def test_env_i_of_seed_s_is_env_0_of_seed_s_plus_i():
    batch = tandem.VecEnv(scenario=BOXES, num_envs=3, seed=5, threads=2)
    actions = random_actions(batch, 30, 2)
    obs, rew, _, _ = rollout(batch, actions)
    for i in range(3):
        single = tandem.VecEnv(scenario=BOXES, num_envs=1, seed=5 + i, threads=1)
        o, r, _, _ = rollout(single, actions[:, i:i + 1])
        np.testing.assert_array_equal(o[:, 0], obs[:, i])
        np.testing.assert_array_equal(r[:, 0], rew[:, i])


def test_episodes_end_with_reasons_and_levels():
    env = tandem.VecEnv(config=MINI, num_envs=4, seed=0, threads=2,
                        overrides=["terminations.episode_length_s=1.0"])
    env.reset()
    assert set(env.levels) <= {0, 1, 2}
    ended = []
    for _ in range(25):  # 1 s episodes: 20 steps
        _, _, terminated, truncated, infos = env.step(np.zeros((4, 6), np.float32))
        done = terminated | truncated
        assert np.array_equal(done, infos["end_reason"] > 0)
        ended += infos["episodes"]
    assert len(ended) >= 4
    for e in ended:
        assert e["end_reason"] in env.end_reason_names and set(e["term_sums"]) == set(env.reward_term_names)
    assert any(e["end_reason"] == "time_out" for e in ended)
    env.set_levels([5, 4, 3, 0])
    assert list(env.levels) == [5, 4, 3, 0] and env.mean_level == pytest.approx(3.0)
