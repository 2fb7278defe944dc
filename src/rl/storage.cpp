// The rollout buffer and GAE of rl/storage.h.
#include "rl/storage.h"

#include <cmath>

namespace tandem {

void compute_gae(const float* rewards, const float* values, const std::uint8_t* dones, const float* last_values,
                 int steps, int envs, double gamma, double lam, float* advantages, float* returns) {
  for (int e = 0; e < envs; ++e) {
    double advantage = 0.0;  // A_{t+1}; A_T = 0
    for (int t = steps - 1; t >= 0; --t) {
      const std::size_t j = static_cast<std::size_t>(t) * envs + e;
      const double next_value = t == steps - 1 ? last_values[e] : values[j + envs];
      const double not_done = dones[j] ? 0.0 : 1.0;
      const double delta = rewards[j] + gamma * next_value * not_done - values[j];
      advantage = delta + gamma * lam * not_done * advantage;
      advantages[j] = static_cast<float>(advantage);
      returns[j] = static_cast<float>(advantage + values[j]);
    }
  }
}

RolloutStorage::RolloutStorage(int steps, int num_envs, int obs_dim, int action_dim, int log_prob_groups, bool mirrored)
    : steps_per_env(steps), envs(num_envs) {
  const std::size_t n = transitions();
  obs.resize(n * obs_dim);
  if (mirrored) obs_mirror.resize(n * obs_dim);
  u.resize(n * action_dim);
  mu.resize(n * action_dim);
  teacher_action.resize(n * action_dim);
  teacher_mask.resize(n);
  log_prob.resize(n * log_prob_groups);
  for (auto* v : {&value, &value_pred, &reward, &advantage, &ret}) v->resize(n);
  done.resize(n);
}

void RolloutStorage::clear() {
  step = 0;
  awaiting_env_step = returns_ready = false;
}

void RolloutStorage::compute_returns(const float* last_values, double gamma, double lam,
                                     const std::function<void(double*, std::size_t)>& reduce_sum) {
  compute_gae(reward.data(), value.data(), done.data(), last_values, steps_per_env, envs, gamma, lam, advantage.data(),
              ret.data());
  double n = static_cast<double>(transitions());
  double sums[2] = {0.0, n};  // sum of A, count
  for (float x : advantage) sums[0] += x;
  if (reduce_sum) reduce_sum(sums, 2);
  n = sums[1];
  if (n > 1) {
    double mean = sums[0], sq = 0.0;
    mean /= n;
    for (float x : advantage) sq += (x - mean) * (x - mean);
    if (reduce_sum) reduce_sum(&sq, 1);
    const double denom = std::sqrt(sq / (n - 1)) + kAdvantageEps;
    for (float& x : advantage) x = static_cast<float>((x - mean) / denom);
  }
  returns_ready = true;
}

RolloutScalars RolloutStorage::scalars() const {
  RolloutScalars r;
  r.steps = step;
  r.envs = envs;
  const std::size_t n = row();
  r.rewards.assign(reward.begin(), reward.begin() + n);
  r.values.assign(value.begin(), value.begin() + n);
  r.dones.assign(done.begin(), done.begin() + n);
  if (returns_ready) {
    r.returns.assign(ret.begin(), ret.begin() + n);
    r.advantages.assign(advantage.begin(), advantage.begin() + n);
  }
  return r;
}

}  // namespace tandem
