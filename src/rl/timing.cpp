// time_policy of rl/ppo.h, for `tandem bench policy`: a raw libtorch forward of an actor MLP next to the Ppo's
// own calls. It stays in src/rl (not next to src/bench's benchmarks) because the raw forward needs torch, which
// only src/rl includes.
#include <ATen/CPUGeneratorImpl.h>

#include <chrono>
#include <cmath>

#include "core/error.h"
#include "core/stats.h"
#include "rl/networks.h"
#include "rl/ppo.h"

namespace tandem {
namespace {

constexpr int kTimingWarmup = 20;        // untimed calls before each timed figure ...
constexpr double kTimingWarmupUs = 5e4;  // ... and at least this long untimed [us]
constexpr int kTimingBatch = 512;        // the large batch of time_policy
constexpr int kTimingActChunk = 16;      // rollout length of the Ppo that times act (a fresh one per chunk)

/// Median microseconds of `repeats` calls of fn after a warm-up.
template <typename Fn>
double time_us(int repeats, Fn&& fn) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0;
       i < kTimingWarmup ||
       std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() < kTimingWarmupUs;
       ++i)
    fn();
  std::vector<double> us(repeats);
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    us[i] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
  return median(std::move(us));
}

}  // namespace

PolicyTiming time_policy(int obs_dim, int action_dim, const PpoConfig& cfg, int repeats) {
  TANDEM_CHECK(obs_dim > 0 && action_dim > 0 && repeats > 0, "time_policy needs positive sizes and repeats");
  PolicySpec spec;
  spec.obs_dim = obs_dim;
  spec.action_dim = action_dim;
  spec.action_low.assign(action_dim, -1.0f);
  spec.action_high.assign(action_dim, 1.0f);
  spec.layout_id = "timing";
  PolicyTiming t;

  PpoConfig one_cfg = cfg;
  one_cfg.num_mini_batches = 1;           // a one-env rollout may be shorter than cfg's mini-batch count
  Ppo one(one_cfg, spec, 1, /*seed=*/0);  // also validates cfg and sets the thread count
  {
    at::Generator gen = at::detail::createCPUGenerator(0);
    Mlp raw(obs_dim, cfg.actor_hidden_dims, action_dim, cfg.activation);
    init_mlp(raw, kActorHeadGain, true, gen);
    torch::InferenceMode inference;
    const torch::Tensor x1 = torch::randn({1, obs_dim}, gen, torch::kFloat);
    const torch::Tensor xb = torch::randn({kTimingBatch, obs_dim}, gen, torch::kFloat);
    t.raw_forward_us_b1 = time_us(repeats, [&] { raw->forward(x1); });
    t.raw_forward_us_b512 = time_us(repeats, [&] { raw->forward(xb); });
  }
  std::vector<float> obs(static_cast<std::size_t>(kTimingBatch) * obs_dim), actions(kTimingBatch * action_dim);
  for (std::size_t i = 0; i < obs.size(); ++i) obs[i] = static_cast<float>(std::sin(0.1 * static_cast<double>(i)));
  t.act_deterministic_us_b1 = time_us(repeats, [&] { one.act_deterministic(obs.data(), actions.data(), 1); });

  PpoConfig rollout_cfg = cfg;
  rollout_cfg.num_steps_per_env = kTimingActChunk;
  std::vector<double> us;
  std::vector<float> rewards(kTimingBatch, 0.0f);
  std::vector<std::uint8_t> dones(kTimingBatch, 0);
  while (static_cast<int>(us.size()) < repeats) {
    Ppo batch(rollout_cfg, spec, kTimingBatch, /*seed=*/us.size());
    for (int s = 0; s < kTimingActChunk && static_cast<int>(us.size()) < repeats; ++s) {
      const auto t0 = std::chrono::steady_clock::now();
      batch.act(obs.data(), actions.data());
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      batch.process_env_step(rewards.data(), dones.data(), nullptr);
    }
  }
  t.act_us_b512 = median(std::move(us));
  return t;
}

}  // namespace tandem
