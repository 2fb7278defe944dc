#pragma once
// Shared by the tests of src/rl: a small PPO configuration and policy spec, random inputs, one training
// iteration, policy comparison, temp files and the message of an expected UserError.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "rl/ppo.h"
#include "config/config.h"

namespace tandem::testing {

/// Small nets on one thread, so the suite stays fast and deterministic.
inline PpoConfig small_config() {
  PpoConfig c = load_config(std::string(TANDEM_SOURCE_DIR) + "/configs/paper.yaml").ppo;
  c.actor_hidden_dims = {32, 32};
  c.critic_hidden_dims = {32, 32};
  c.num_steps_per_env = 4;
  c.num_learning_epochs = 2;
  c.num_mini_batches = 2;
  c.num_threads = 1;
  return c;
}

inline PolicySpec make_spec(int obs_dim, int action_dim, const std::string& layout = "test-v1") {
  PolicySpec s;
  s.obs_dim = obs_dim;
  s.action_dim = action_dim;
  s.action_low.assign(action_dim, -1.0f);
  s.action_high.assign(action_dim, 1.0f);
  s.layout_id = layout;
  return s;
}

inline std::vector<float> random_vector(std::size_t n, std::mt19937& rng, float scale = 1.0f) {
  std::uniform_real_distribution<float> u(-scale, scale);
  std::vector<float> v(n);
  for (float& x : v) x = u(rng);
  return v;
}

/// One act / process_env_step x num_steps_per_env, compute_returns, update, with rewards from `reward_of`.
template <typename RewardFn>
PpoUpdateStats run_iteration(Ppo& ppo, std::mt19937& rng, RewardFn&& reward_of, double* mean_reward = nullptr) {
  const int n = ppo.num_envs(), d = ppo.spec().obs_dim, a = ppo.spec().action_dim;
  std::vector<float> actions(static_cast<std::size_t>(n) * a), rewards(n);
  std::vector<std::uint8_t> dones(n, 1);
  double reward_sum = 0.0;
  for (int s = 0; s < ppo.config().num_steps_per_env; ++s) {
    const std::vector<float> obs = random_vector(static_cast<std::size_t>(n) * d, rng);
    ppo.act(obs.data(), actions.data());
    for (int i = 0; i < n; ++i) reward_sum += rewards[i] = reward_of(&actions[static_cast<std::size_t>(i) * a]);
    ppo.process_env_step(rewards.data(), dones.data(), nullptr);
  }
  if (mean_reward) *mean_reward = reward_sum / (static_cast<double>(n) * ppo.config().num_steps_per_env);
  const std::vector<float> last = random_vector(static_cast<std::size_t>(n) * d, rng);
  ppo.compute_returns(last.data());
  return ppo.update();
}

inline float zero_reward(const float*) { return 0.0f; }

/// `a` and `b` give the same deterministic actions and values on `n` observations `obs`.
inline void expect_same_policy(const Ppo& a, const Ppo& b, const std::vector<float>& obs, int n) {
  const std::size_t act = static_cast<std::size_t>(n) * a.spec().action_dim;
  std::vector<float> act_a(act), act_b(act), v_a(n), v_b(n);
  a.act_deterministic(obs.data(), act_a.data(), n);
  b.act_deterministic(obs.data(), act_b.data(), n);
  a.values(obs.data(), v_a.data(), n);
  b.values(obs.data(), v_b.data(), n);
  EXPECT_EQ(act_a, act_b);
  EXPECT_EQ(v_a, v_b);
}

inline std::string temp_file(const std::string& name) { return ::testing::TempDir() + "tandem_rl_" + name; }

template <typename Fn>
void expect_user_error(Fn&& fn, const std::string& substring) {
  try {
    fn();
    ADD_FAILURE() << "no UserError; expected one mentioning '" << substring << "'";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find(substring), std::string::npos) << e.what();
  }
}

/// Two agents of a 7-entry observation: agent 1 sees {0, 1, 2, 3}, agent 2 sees {0, 1, 4, 5} (entry 6 is nobody's,
/// entries 0 and 1 everybody's); agent 1 outputs joint actions {0, 1}, agent 2 outputs {3, 2} (in that order).
inline PolicySpec two_agent_spec(const std::string& layout = "test-v1:agents") {
  PolicySpec s = make_spec(7, 4, layout);
  s.agents = {AgentSlice{{0, 1, 2, 3}, {0, 1}}, AgentSlice{{0, 1, 4, 5}, {3, 2}}};
  return s;
}

}  // namespace tandem::testing
