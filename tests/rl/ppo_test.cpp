#include "rl/ppo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include <torch/torch.h>

#include "core/error.h"
#include "rl/normalizer.h"
#include "support/ppo_helpers.h"

namespace tandem {
namespace {

using namespace tandem::testing;

TEST(SquashedGaussian, SquashMapsOntoTheActionRange) {
  PolicySpec s = make_spec(1, 2);
  s.action_low = {-1.0f, 0.0f};
  s.action_high = {1.0f, 4.0f};
  const float u[] = {0.0f, 0.0f, 20.0f, -20.0f, 0.5f, 0.5f};
  float a[6];
  squash_actions(u, a, 3, s);
  EXPECT_FLOAT_EQ(a[0], 0.0f);
  EXPECT_FLOAT_EQ(a[1], 2.0f);
  EXPECT_FLOAT_EQ(a[2], 1.0f);
  EXPECT_FLOAT_EQ(a[3], 0.0f);
  EXPECT_NEAR(a[4], std::tanh(0.5), 1e-6);
  EXPECT_NEAR(a[5], 2.0 * (std::tanh(0.5) + 1.0), 1e-6);
}

TEST(SquashedGaussian, LogProbMatchesHandFormula) {
  PolicySpec s = make_spec(1, 2);
  s.action_low = {-1.0f, 0.0f};
  s.action_high = {1.0f, 4.0f};
  const float u[] = {0.5f, -1.0f}, mu[] = {0.2f, 0.0f};
  const float log_std[] = {static_cast<float>(std::log(0.5)), 0.0f};
  // k0: z = 0.6:  -0.18 + log 2 - log(2 pi)/2 - log(1 (1 - tanh(0.5)^2) + 1e-6) = -0.16556361
  // k1: z = -1:   -0.5 - log(2 pi)/2 - log(2 (1 - tanh(1)^2) + 1e-6)             = -1.24452524
  EXPECT_NEAR(squashed_gaussian_log_prob(u, mu, log_std, s), -1.4100888536, 1e-6);
  const float zero = 0.0f;
  EXPECT_NEAR(squashed_gaussian_log_prob(&zero, &zero, &zero, make_spec(1, 1)), -0.9189395332, 1e-7);
}

TEST(SquashedGaussian, EntropyEstimateMatchesNumericalIntegration) {
  PolicySpec s = make_spec(1, 1);
  s.action_low = {-0.5f};
  s.action_high = {1.5f};
  const float mu = 0.4f, log_std = static_cast<float>(std::log(0.6));
  const double sigma = std::exp(static_cast<double>(log_std));
  const double low = s.action_low[0], range = s.action_high[0] - s.action_low[0];
  // -int p(a) log p(a) da over (low, high) by the midpoint rule, with the change of variables
  // p(a) = N(u(a); mu, sigma) / |da/du|,  u(a) = atanh(y),  y = 2 (a - low) / range - 1,  da/du = range/2 (1 - y^2).
  const int cells = 200000;
  const double h = range / cells;
  double entropy = 0.0;
  for (int i = 0; i < cells; ++i) {
    const double y = 2.0 * ((low + (i + 0.5) * h) - low) / range - 1.0;
    const double u = std::atanh(y);
    const double z = (u - mu) / sigma;
    const double p = std::exp(-0.5 * z * z) / (sigma * std::sqrt(2.0 * M_PI)) / (0.5 * range * (1.0 - y * y));
    if (p > 0.0) entropy -= p * std::log(p) * h;
  }
  const double estimate = squashed_gaussian_entropy_estimate(&mu, &log_std, s, 200000, 11);
  EXPECT_NEAR(estimate, entropy, 2e-2);
  EXPECT_LT(entropy, 0.5 * std::log(2.0 * M_PI * M_E * sigma * sigma));  // the squash shrinks it
}

TEST(ClippedGaussian, LogProbIsTheDiagonalGaussiansAtTheUnclippedSample) {
  const float x[] = {0.5f, -1.0f}, mean[] = {0.2f, 0.0f};
  const float log_std[] = {static_cast<float>(std::log(0.5)), 0.0f};
  // k0: z = 0.6: -0.18 + log 2 - log(2 pi)/2 = -0.40579135;  k1: z = -1: -0.5 - log(2 pi)/2 = -1.41893853
  EXPECT_NEAR(gaussian_log_prob(x, mean, log_std, 2), -1.8247298858, 1e-5);  // float inputs
  const float far = 3.0f, zero = 0.0f;  // outside the action range: still the Gaussian's density
  EXPECT_NEAR(gaussian_log_prob(&far, &zero, &zero, 1), -4.5 - 0.9189385332, 1e-6);
}

TEST(ClippedGaussian, ClipKeepsEachActionInItsRange) {
  PolicySpec s = make_spec(1, 2);
  s.action_low = {-1.0f, 0.0f};
  s.action_high = {1.0f, 4.0f};
  const float x[] = {-3.0f, 5.0f, 0.25f, 2.0f};
  float a[4];
  clip_actions(x, a, 2, s);
  EXPECT_EQ(a[0], -1.0f);
  EXPECT_EQ(a[1], 4.0f);
  EXPECT_EQ(a[2], 0.25f);
  EXPECT_EQ(a[3], 2.0f);
}

TEST(RunningNormalizer, MatchesTwoPassStatisticsAndClips) {
  const int dim = 3;
  RunningNormalizer norm(dim);
  std::mt19937 rng(2);
  std::normal_distribution<float> g(0.0f, 1.0f);
  std::vector<float> all;
  for (int n : {1, 5, 17, 64, 3}) {
    std::vector<float> batch(static_cast<std::size_t>(n) * dim);
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < dim; ++k) batch[static_cast<std::size_t>(i) * dim + k] = 2.0f + (k + 1) * g(rng);
    norm.update(batch.data(), n);
    all.insert(all.end(), batch.begin(), batch.end());
  }
  const int total = static_cast<int>(all.size()) / dim;
  EXPECT_EQ(norm.count(), total);
  for (int k = 0; k < dim; ++k) {
    double mean = 0.0, var = 0.0;
    for (int i = 0; i < total; ++i) mean += all[static_cast<std::size_t>(i) * dim + k];
    mean /= total;
    for (int i = 0; i < total; ++i) var += std::pow(all[static_cast<std::size_t>(i) * dim + k] - mean, 2);
    var /= total;
    EXPECT_NEAR(norm.mean()[k], mean, 1e-9);
    EXPECT_NEAR(norm.var()[k], var, 1e-9);
  }
  const float far[] = {1e6f, -1e6f, static_cast<float>(norm.mean()[2])};
  float y[3];
  norm.normalize(far, y, 1);
  EXPECT_FLOAT_EQ(y[0], 5.0f);
  EXPECT_FLOAT_EQ(y[1], -5.0f);
  EXPECT_NEAR(y[2], 0.0f, 1e-5);
}

TEST(Ppo, TimeOutBootstrapAddsDiscountedValue) {
  PpoConfig c = small_config();
  c.gamma = 0.9;
  Ppo ppo(c, make_spec(3, 2), 2, 1);
  std::mt19937 rng(1);
  const std::vector<float> obs = random_vector(6, rng);
  float actions[4];
  ppo.act(obs.data(), actions);
  const float rewards[] = {1.0f, 1.0f};
  const std::uint8_t dones[] = {1, 1}, time_outs[] = {1, 0};
  ppo.process_env_step(rewards, dones, time_outs);
  const RolloutScalars r = ppo.rollout_scalars();
  ASSERT_EQ(r.steps, 1);
  EXPECT_NE(r.values[0], 0.0f);
  EXPECT_FLOAT_EQ(r.rewards[0], 1.0f + 0.9f * r.values[0]);
  EXPECT_FLOAT_EQ(r.rewards[1], 1.0f);
  EXPECT_EQ(r.dones[0], 1);
}

TEST(Ppo, ComputeReturnsIsGaeOnTheBufferWithNormalisedAdvantages) {
  PpoConfig c = small_config();
  const int envs = 3;
  Ppo ppo(c, make_spec(2, 1), envs, 4);
  std::mt19937 rng(4);
  float actions[envs];
  for (int s = 0; s < c.num_steps_per_env; ++s) {
    const std::vector<float> obs = random_vector(2 * envs, rng);
    ppo.act(obs.data(), actions);
    const std::vector<float> rewards = random_vector(envs, rng);
    const std::uint8_t dones[envs] = {0, static_cast<std::uint8_t>(s == 1), 0};
    ppo.process_env_step(rewards.data(), dones, nullptr);
  }
  const std::vector<float> last = random_vector(2 * envs, rng);
  float last_values[envs];
  ppo.values(last.data(), last_values, envs);
  ppo.compute_returns(last.data());
  const RolloutScalars r = ppo.rollout_scalars();
  const int n = c.num_steps_per_env * envs;
  std::vector<float> adv(n), ret(n);
  compute_gae(r.rewards.data(), r.values.data(), r.dones.data(), last_values, c.num_steps_per_env, envs, c.gamma, c.lam,
              adv.data(), ret.data());
  double mean = 0.0, var = 0.0;
  for (float x : adv) mean += x;
  mean /= n;
  for (float x : adv) var += (x - mean) * (x - mean);
  const double sd = std::sqrt(var / (n - 1));
  for (int j = 0; j < n; ++j) {
    EXPECT_NEAR(r.returns[j], ret[j], 1e-6) << j;
    EXPECT_NEAR(r.advantages[j], (adv[j] - mean) / sd, 1e-5) << j;
  }
}

class PpoDistribution : public ::testing::TestWithParam<ActionDistribution> {};

/// "clipped" or "squashed", the test name of a distribution parameter.
std::string distribution_name(const ::testing::TestParamInfo<ActionDistribution>& info) {
  return to_string(info.param);
}

TEST_P(PpoDistribution, BanditLearnsTheBestAction) {
  // One-step bandit: reward -(a - 0.3)^2 whatever the observation; the deterministic action must move to 0.3.
  PpoConfig c = small_config();
  c.action_distribution = GetParam();
  c.num_steps_per_env = 1;
  c.num_learning_epochs = 5;
  c.num_mini_batches = 4;
  const int envs = 64, iterations = 40;
  Ppo ppo(c, make_spec(1, 1), envs, 3);
  std::mt19937 rng(3);
  const auto reward = [](const float* a) { return -(a[0] - 0.3f) * (a[0] - 0.3f); };
  double first = 0.0, last = 0.0, mean_reward = 0.0, first_value_loss = 0.0;
  PpoUpdateStats stats;
  for (int it = 0; it < iterations; ++it) {
    stats = run_iteration(ppo, rng, reward, &mean_reward);
    if (it == 0) first_value_loss = stats.value_loss;
    if (it < 5) first += mean_reward / 5;
    if (it >= iterations - 5) last += mean_reward / 5;
  }
  const float probes[] = {-0.8f, 0.0f, 0.9f};
  float a[3];
  ppo.act_deterministic(probes, a, 3);
  for (float x : a) EXPECT_NEAR(x, 0.3f, 0.1f);
  EXPECT_GT(last, first + 0.1) << "mean reward " << first << " -> " << last;
  EXPECT_LT(stats.value_loss, first_value_loss);
  EXPECT_LT(stats.mean_std, c.init_noise_std);
  EXPECT_TRUE(std::isfinite(stats.entropy) && std::isfinite(stats.kl));
}

TEST_P(PpoDistribution, SampledActionsStayInTheRangeAndCheckpointsKeepTheDistribution) {
  PpoConfig c = small_config();
  c.action_distribution = GetParam();
  c.init_noise_std = 3.0;  // wide: many samples fall outside the range before the clip or the squash
  c.max_log_std = 2.0;
  const PolicySpec s = make_spec(2, 3);
  const int envs = 64;
  Ppo ppo(c, s, envs, 4);
  std::mt19937 rng(4);
  const std::vector<float> obs = random_vector(envs * 2, rng);
  std::vector<float> actions(envs * 3);
  ppo.act(obs.data(), actions.data());
  int at_bound = 0;
  for (float x : actions) {
    EXPECT_TRUE(x >= -1.0f && x <= 1.0f) << x;
    at_bound += std::abs(x) == 1.0f;
  }
  if (GetParam() == ActionDistribution::kClipped) {
    EXPECT_GT(at_bound, envs);  // P(|N(0, 3)| > 1) = 0.74 per action
  }

  const std::string path = temp_file(std::string("distribution_") + to_string(GetParam()) + ".pt");
  ppo.save(path, 1);
  PpoConfig other = c;
  other.action_distribution =
      GetParam() == ActionDistribution::kClipped ? ActionDistribution::kSquashed : ActionDistribution::kClipped;
  Ppo loaded(other, s, envs, 5);
  loaded.load(path);
  EXPECT_EQ(loaded.config().action_distribution, GetParam());
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Ppo, PpoDistribution,
                         ::testing::Values(ActionDistribution::kClipped, ActionDistribution::kSquashed),
                         distribution_name);

TEST(Ppo, SquashedEntropyBonusFindsAFiniteStdInsteadOfTheClamp) {
  // H(a) of a squashed Gaussian peaks at a finite sigma (a wider u only piles mass on the bounds); the
  // pre-squash entropy H(u) would drive sigma to exp(max_log_std) = 7.4.
  PpoConfig c = small_config();
  c.action_distribution = ActionDistribution::kSquashed;
  c.entropy_coef = 1.0;
  c.schedule = LrSchedule::kFixed;
  c.learning_rate = 2e-2;
  c.init_noise_std = 0.5;
  c.max_log_std = 2.0;
  Ppo ppo(c, make_spec(3, 2), 32, 6);
  std::mt19937 rng(6);
  PpoUpdateStats stats;
  for (int it = 0; it < 60; ++it) stats = run_iteration(ppo, rng, zero_reward);
  EXPECT_GT(stats.mean_std, 0.6);
  EXPECT_LT(stats.mean_std, 2.0);
}

TEST(Ppo, LogStdStaysFiniteAndClampedUnderHugeEntropyCoefficients) {
  for (const double coef : {100.0, -100.0}) {
    PpoConfig c = small_config();
    c.entropy_coef = coef;
    c.schedule = LrSchedule::kFixed;
    c.learning_rate = 1e-2;
    c.min_log_std = -0.3;
    c.max_log_std = 0.1;
    Ppo ppo(c, make_spec(3, 2), 4, 6);
    std::mt19937 rng(6);
    PpoUpdateStats stats;
    for (int it = 0; it < 15; ++it) {
      stats = run_iteration(ppo, rng, zero_reward);
      ASSERT_TRUE(std::isfinite(stats.mean_std) && std::isfinite(stats.entropy)) << coef;
      ASSERT_LE(stats.mean_std, std::exp(c.max_log_std) + 1e-6);
      ASSERT_GE(stats.mean_std, std::exp(c.min_log_std) - 1e-6);
    }
    EXPECT_NEAR(stats.mean_std, std::exp(coef > 0 ? c.max_log_std : c.min_log_std), 1e-5) << coef;
  }
}

TEST(Ppo, SameSeedSameNumbers) {
  const PpoConfig c = small_config();
  const PolicySpec s = make_spec(4, 3);
  Ppo a(c, s, 3, 21), b(c, s, 3, 21), other(c, s, 3, 22);
  std::mt19937 rng(0);
  const std::vector<float> obs = random_vector(12, rng);
  std::vector<float> act_a(9), act_b(9), act_o(9);
  a.act(obs.data(), act_a.data());
  b.act(obs.data(), act_b.data());
  other.act(obs.data(), act_o.data());
  EXPECT_EQ(act_a, act_b);
  EXPECT_NE(act_a, act_o);
  for (float x : act_a) EXPECT_TRUE(x >= -1.0f && x <= 1.0f);

  Ppo p(c, s, 3, 8), q(c, s, 3, 8);
  std::mt19937 rng_p(1), rng_q(1);
  const auto reward = [](const float* x) { return x[0] - x[2]; };
  for (int it = 0; it < 2; ++it) {
    const PpoUpdateStats sp = run_iteration(p, rng_p, reward), sq = run_iteration(q, rng_q, reward);
    EXPECT_EQ(sp.surrogate_loss, sq.surrogate_loss);
    EXPECT_EQ(sp.learning_rate, sq.learning_rate);
  }
  p.act(obs.data(), act_a.data());
  q.act(obs.data(), act_b.data());
  EXPECT_EQ(act_a, act_b);
}

TEST(Ppo, CriticOnlyUpdatesLeaveTheActorItsNoiseAndTheLearningRate) {
  PpoConfig c = small_config();
  c.normalize_observations = false;  // a moving normaliser would change the actor's outputs on its own
  ASSERT_EQ(c.schedule, LrSchedule::kAdaptive);
  const PolicySpec s = make_spec(4, 3);
  Ppo p(c, s, 8, 5);
  std::mt19937 rng(3);
  const auto reward = [](const float* x) { return x[0] - x[2]; };
  // A full update first: the actor's gradients and Adam's moments exist, and would move it on a zero gradient.
  const PpoUpdateStats first = run_iteration(p, rng, reward);
  const std::vector<float> probe = random_vector(40, rng);
  const auto actions = [&] {
    std::vector<float> a(30);
    p.act_deterministic(probe.data(), a.data(), 10);
    return a;
  };
  const auto values = [&] {
    std::vector<float> v(10);
    p.values(probe.data(), v.data(), 10);
    return v;
  };
  const std::vector<float> a0 = actions(), v0 = values();
  p.set_critic_only(true);
  PpoUpdateStats st;
  for (int it = 0; it < 3; ++it) st = run_iteration(p, rng, reward);
  EXPECT_EQ(actions(), a0);
  EXPECT_NE(values(), v0);
  EXPECT_EQ(st.learning_rate, first.learning_rate);  // a frozen actor's KL is ~0: no x1.5 per mini-batch
  EXPECT_EQ(st.mean_std, first.mean_std);
  p.set_critic_only(false);
  run_iteration(p, rng, reward);
  EXPECT_NE(actions(), a0);
}

TEST(Ppo, BadConfigIsAUserError) {
  PpoConfig c = small_config();
  c.schedule = LrSchedule::kAdaptive;
  c.desired_kl = 0.0;
  expect_user_error([&] { Ppo(c, make_spec(2, 1), 2, 0); }, "desired_kl");
  c.schedule = LrSchedule::kFixed;  // desired_kl is the adaptive schedule's alone
  Ppo(c, make_spec(2, 1), 2, 0);
  c = small_config();
  c.num_mini_batches = 9;  // 4 steps x 2 envs = 8 transitions
  expect_user_error([&] { Ppo(c, make_spec(2, 1), 2, 0); }, "num_mini_batches");
}

void act_past_the_rollout_length() {
  const PpoConfig c = small_config();
  Ppo ppo(c, make_spec(2, 1), 1, 0);
  const float obs[2] = {0.1f, 0.2f}, reward = 0.0f;
  const std::uint8_t done = 0;
  float a;
  for (int s = 0; s <= c.num_steps_per_env; ++s) {
    ppo.act(obs, &a);
    ppo.process_env_step(&reward, &done, nullptr);
  }
}

TEST(PpoDeathTest, ActingPastTheRolloutLengthIsABug) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(act_past_the_rollout_length(), "rollout buffer full");
}

TEST(ValueNormalizer, IsMappoDebiasedExponentialMovingAverage) {
  ValueNormalizer vn(0.9);
  // Before any update: m = q = b = 0, so mu = 0 and the variance sits at its clamp.
  EXPECT_EQ(vn.mean(), 0.0);
  EXPECT_EQ(vn.var(), ValueNormalizer::kMinVar);
  // By hand, beta = 0.9:
  //   {1, 2, 3}: mean 2, mean square 14/3  -> m = 0.2,   q = 0.46667, b = 0.1  -> mu = 2,        var = 2/3
  //   {10}:      mean 10, mean square 100 -> m = 1.18,  q = 10.42,   b = 0.19 -> mu = 6.2105263, var = 16.271468
  //   {-4, 4}:   mean 0, mean square 16   -> m = 1.062, q = 10.978,  b = 0.271 -> mu = 3.9188192, var = 25.152081
  const float b1[] = {1.0f, 2.0f, 3.0f}, b2[] = {10.0f}, b3[] = {-4.0f, 4.0f};
  vn.update(b1, 3);
  EXPECT_NEAR(vn.mean(), 2.0, 1e-12);
  EXPECT_NEAR(vn.var(), 2.0 / 3.0, 1e-12);
  vn.update(b2, 1);
  EXPECT_NEAR(vn.running_mean(), 1.18, 1e-12);
  EXPECT_NEAR(vn.debiasing_term(), 0.19, 1e-12);
  EXPECT_NEAR(vn.mean(), 1.18 / 0.19, 1e-12);
  EXPECT_NEAR(vn.var(), 10.42 / 0.19 - std::pow(1.18 / 0.19, 2), 1e-9);
  vn.update(b3, 2);
  EXPECT_NEAR(vn.running_mean_sq(), 10.978, 1e-12);
  EXPECT_NEAR(vn.mean(), 3.9188192, 1e-6);
  EXPECT_NEAR(vn.var(), 25.152081, 1e-5);
  vn.update(b3, 0);  // an empty batch changes nothing
  EXPECT_NEAR(vn.debiasing_term(), 0.271, 1e-12);

  const float x[] = {-3.0f, 3.9188192f, 20.0f};
  float y[3], back[3];
  vn.normalize(x, y, 3);
  EXPECT_NEAR(y[0], (-3.0 - 3.9188192) / std::sqrt(25.152081), 1e-5);
  EXPECT_NEAR(y[1], 0.0, 1e-6);
  vn.denormalize(y, back, 3);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(back[i], x[i], 1e-5);

  ValueNormalizer constant(0.99999);
  const float same[] = {5.0f, 5.0f};
  constant.update(same, 2);
  EXPECT_NEAR(constant.mean(), 5.0, 1e-9);
  EXPECT_EQ(constant.var(), ValueNormalizer::kMinVar) << "a constant target's variance is clamped";
}

/// The actor of a checkpoint, run by hand: elu MLP with the stored weights, scaled tanh onto [-1, 1].
torch::Tensor oracle_actor(const std::string& checkpoint, const torch::Tensor& input, int layers) {
  torch::serialize::InputArchive ar;
  ar.load_from(checkpoint);
  torch::Tensor h = input;
  for (int i = 0; i < layers; ++i) {
    torch::Tensor w, b;
    ar.read("actor.linear" + std::to_string(i) + ".weight", w);
    ar.read("actor.linear" + std::to_string(i) + ".bias", b);
    h = torch::matmul(h, w.t()) + b;
    if (i + 1 < layers) h = torch::elu(h);
  }
  return torch::tanh(h);  // low + (tanh + 1)/2 (high - low) with low = -1, high = 1
}

TEST(PpoAgents, OneSharedActorOnEachLocalObservationAndOneHot) {
  PpoConfig c = small_config();
  c.normalize_observations = false;
  const PolicySpec s = two_agent_spec();
  Ppo ppo(c, s, 2, 7);
  std::mt19937 rng(7);
  for (int it = 0; it < 3; ++it) run_iteration(ppo, rng, [](const float* a) { return a[0] - a[3]; });
  const std::string path = temp_file("agents_oracle.pt");
  ppo.save(path, 3);

  // The checkpoint holds one actor, of (4 local entries + 2 one-hot) inputs and 2 outputs, and one log-std of 2.
  {
    torch::serialize::InputArchive ar;
    ar.load_from(path);
    torch::Tensor w0, w_last, log_std, unused;
    ar.read("actor.linear0.weight", w0);
    ar.read("actor.linear2.weight", w_last);
    ar.read("log_std", log_std);
    EXPECT_EQ(w0.sizes(), (std::vector<int64_t>{32, 6}));
    EXPECT_EQ(w_last.sizes(), (std::vector<int64_t>{2, 32}));
    EXPECT_EQ(log_std.sizes(), (std::vector<int64_t>{2}));
    EXPECT_FALSE(ar.try_read("actor.linear3.weight", unused));
  }
  // Both agents' actions are that one actor on [local observation, one-hot], scattered to their entries.
  const float obs[] = {0.3f, -0.7f, 1.2f, 0.4f, -1.1f, 0.9f, 2.0f};
  float joint[4];
  ppo.act_deterministic(obs, joint, 1);
  const torch::Tensor input =
      torch::tensor({{0.3f, -0.7f, 1.2f, 0.4f, 1.0f, 0.0f}, {0.3f, -0.7f, -1.1f, 0.9f, 0.0f, 1.0f}});
  const torch::Tensor want = oracle_actor(path, input, 3);
  EXPECT_NEAR(joint[0], want[0][0].item<float>(), 1e-6);
  EXPECT_NEAR(joint[1], want[0][1].item<float>(), 1e-6);
  EXPECT_NEAR(joint[3], want[1][0].item<float>(), 1e-6);
  EXPECT_NEAR(joint[2], want[1][1].item<float>(), 1e-6);

  // Local: an entry only agent 2 sees moves only agent 2's actions; entry 6 moves none.
  float other[4];
  const float obs2[] = {0.3f, -0.7f, 1.2f, 0.4f, 0.5f, 0.9f, -3.0f};
  ppo.act_deterministic(obs2, other, 1);
  EXPECT_EQ(other[0], joint[0]);
  EXPECT_EQ(other[1], joint[1]);
  EXPECT_NE(other[3], joint[3]);
  // The one-hot matters: both agents with the same local observation still act differently.
  const float same[] = {0.3f, -0.7f, 1.2f, 0.4f, 1.2f, 0.4f, 0.0f};
  ppo.act_deterministic(same, other, 1);
  EXPECT_NE(other[0], other[3]);
  EXPECT_NE(other[1], other[2]);
  std::filesystem::remove(path);
}

class PpoAgentsDistribution : public ::testing::TestWithParam<ActionDistribution> {};

TEST_P(PpoAgentsDistribution, SharedActorLearnsADifferentBestActionPerAgent) {
  // Bandit: two agents that see the same (random) observation entry; the reward pays agent 1 for a = 0.3 and
  // agent 2 for a = -0.4, so only the one-hot tells the shared actor which optimum is its own.
  PpoConfig c = small_config();
  c.action_distribution = GetParam();
  c.value_normalization = true;
  c.num_steps_per_env = 1;
  c.num_learning_epochs = 5;
  c.num_mini_batches = 4;
  PolicySpec s = make_spec(1, 2, "test-v1:bandit2");
  s.agents = {AgentSlice{{0}, {0}}, AgentSlice{{0}, {1}}};
  const int envs = 64, iterations = 80;
  Ppo ppo(c, s, envs, 3);
  std::mt19937 rng(3);
  const auto reward = [](const float* a) { return -(a[0] - 0.3f) * (a[0] - 0.3f) - (a[1] + 0.4f) * (a[1] + 0.4f); };
  double first = 0.0, last = 0.0, mean_reward = 0.0;
  for (int it = 0; it < iterations; ++it) {
    run_iteration(ppo, rng, reward, &mean_reward);
    if (it < 5) first += mean_reward / 5;
    if (it >= iterations - 5) last += mean_reward / 5;
  }
  const float probes[] = {-0.8f, 0.0f, 0.9f};
  float a[6];
  ppo.act_deterministic(probes, a, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(a[2 * i], 0.3f, 0.1f) << "agent 1, probe " << i;
    EXPECT_NEAR(a[2 * i + 1], -0.4f, 0.1f) << "agent 2, probe " << i;
  }
  EXPECT_GT(last, first + 0.1) << "mean reward " << first << " -> " << last;
}

INSTANTIATE_TEST_SUITE_P(Ppo, PpoAgentsDistribution,
                         ::testing::Values(ActionDistribution::kClipped, ActionDistribution::kSquashed),
                         distribution_name);

TEST(PpoValueNormalization, ValueLossIsOnNormalisedTargetsAndValuesAreDenormalised) {
  // Rewards near 1000: without value normalization the first value loss is ~1e6, with it ~1.
  PpoConfig c = small_config();
  c.num_steps_per_env = 1;
  const auto reward = [](const float* a) { return 1000.0f + 10.0f * a[0]; };
  PpoConfig plain = c;
  Ppo raw(plain, make_spec(2, 1), 32, 5);
  c.value_normalization = true;
  Ppo normalised(c, make_spec(2, 1), 32, 5);
  std::mt19937 rng_a(5), rng_b(5);
  EXPECT_GT(run_iteration(raw, rng_a, reward).value_loss, 1e5);
  PpoUpdateStats st;
  for (int it = 0; it < 30; ++it) {
    st = run_iteration(normalised, rng_b, reward);
    ASSERT_LT(st.value_loss, 10.0) << it;
  }
  // Every step ends its episode, so V(s) is the mean reward, inside [990, 1010]; values() and the buffer say so
  // in reward units, and agree with each other.
  std::mt19937 rng(6);
  const std::vector<float> obs = random_vector(64, rng);
  std::vector<float> v(32), actions(32);
  normalised.values(obs.data(), v.data(), 32);
  for (float x : v) EXPECT_TRUE(x > 990.0f && x < 1010.0f) << x;
  normalised.act(obs.data(), actions.data());  // the observation normaliser takes obs first
  normalised.values(obs.data(), v.data(), 32);
  const std::vector<float> rewards(32, 0.0f);
  const std::vector<std::uint8_t> dones(32, 1);
  normalised.process_env_step(rewards.data(), dones.data(), nullptr);
  const RolloutScalars r = normalised.rollout_scalars();
  ASSERT_EQ(r.values.size(), 32u);
  for (int i = 0; i < 32; ++i) EXPECT_FLOAT_EQ(r.values[i], v[i]) << i;
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

using namespace tandem::testing;

/// A contextual bandit with a mirror symmetry: obs (x, y), best action (0.5 x, 0.5 y); the mirror flips y and
/// a_1. Training only ever shows y > 0; returns the worst error of the deterministic action on y < 0.
double mirrored_half_error(bool augment, double mirror_coef) {
  PpoConfig c = small_config();
  c.num_steps_per_env = 1;
  c.num_learning_epochs = 5;
  c.num_mini_batches = 4;
  c.symmetry_augmentation = augment;
  c.mirror_loss_coef = mirror_coef;
  PolicySpec spec = make_spec(2, 2, "test-v1:mirror");
  spec.obs_mirror = {{0, 1}, {1.0f, -1.0f}};
  spec.action_mirror = {{0, 1}, {1.0f, -1.0f}};
  const int envs = 64;
  Ppo ppo(c, spec, envs, 5);
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> ux(-1.0f, 1.0f), uy(0.2f, 1.0f);
  std::vector<float> obs(2 * envs), actions(2 * envs), rewards(envs);
  std::vector<std::uint8_t> dones(envs, 1);
  for (int it = 0; it < 60; ++it) {
    for (int i = 0; i < envs; ++i) {
      obs[2 * i] = ux(rng);
      obs[2 * i + 1] = uy(rng);
    }
    ppo.act(obs.data(), actions.data());
    for (int i = 0; i < envs; ++i) {
      const float e0 = actions[2 * i] - 0.5f * obs[2 * i], e1 = actions[2 * i + 1] - 0.5f * obs[2 * i + 1];
      rewards[i] = -(e0 * e0 + e1 * e1);
    }
    ppo.process_env_step(rewards.data(), dones.data(), nullptr);
    ppo.compute_returns(obs.data());
    const PpoUpdateStats s = ppo.update();
    EXPECT_TRUE(std::isfinite(s.mirror_loss));
  }
  const float probes[] = {0.5f, -0.8f, -0.5f, -0.5f, 0.0f, -1.0f};
  float a[6];
  ppo.act_deterministic(probes, a, 3);
  double worst = 0.0;
  for (int k = 0; k < 6; ++k) worst = std::max(worst, double(std::abs(a[k] - 0.5f * probes[k])));
  return worst;
}

TEST(PpoSymmetry, AugmentationAndMirrorLossTeachTheUnseenMirrorHalf) {
  const double plain = mirrored_half_error(false, 0.0);
  const double augmented = mirrored_half_error(true, 0.0);
  const double mirror_loss = mirrored_half_error(false, 1.0);
  EXPECT_LT(augmented, 0.12) << "plain " << plain;
  EXPECT_LT(mirror_loss, 0.15) << "plain " << plain;
  EXPECT_GT(plain, augmented + 0.1) << "the unseen half is not learnt without the symmetry";
}

TEST(PpoSymmetry, NeedsTheTasksMirrorMaps) {
  PpoConfig c = small_config();
  c.symmetry_augmentation = true;
  expect_user_error([&] { Ppo ppo(c, make_spec(2, 2), 4, 1); }, "mirror maps");
}

/// Expects `wide` (a widened `stored`) to give `stored`'s deterministic actions and values on the same `n` states,
/// `wide_obs` holding each state of `narrow_obs` with new entries; returns the stored actions (2 per state).
std::vector<float> expect_acts_as_stored(Ppo& stored, Ppo& wide, const std::vector<float>& narrow_obs,
                                         const std::vector<float>& wide_obs, int n) {
  std::vector<float> a(2 * n), b(2 * n), va(n), vb(n);
  stored.act_deterministic(narrow_obs.data(), a.data(), n);
  wide.act_deterministic(wide_obs.data(), b.data(), n);
  stored.values(narrow_obs.data(), va.data(), n);
  wide.values(wide_obs.data(), vb.data(), n);
  for (int k = 0; k < 2 * n; ++k) EXPECT_NEAR(a[k], b[k], 1e-6);
  for (int k = 0; k < n; ++k) EXPECT_NEAR(va[k], vb[k], 1e-5);
  return a;
}

TEST(Ppo, AWidenedPolicyActsAsTheStoredOneWhateverTheNewInputsHold) {
  const PpoConfig c = small_config();
  Ppo stored(c, make_spec(5, 2, "narrow"), 8, 3);
  std::mt19937 rng(3);
  for (int it = 0; it < 2; ++it) run_iteration(stored, rng, zero_reward);  // a trained normaliser and weights
  const std::string path = temp_file("widen.pt");
  stored.save(path, 2);
  Ppo wide(c, make_spec(9, 2, "wide"), 8, 4);
  EXPECT_EQ(wide.load_widened(path, make_spec(5, 2, "narrow")), 2);
  const int n = 16;
  const std::vector<float> narrow_obs = random_vector(static_cast<std::size_t>(n) * 5, rng, 2.0f);
  std::vector<float> wide_obs;
  for (int i = 0; i < n; ++i) {
    wide_obs.insert(wide_obs.end(), narrow_obs.begin() + 5 * i, narrow_obs.begin() + 5 * (i + 1));
    for (int k = 0; k < 4; ++k) wide_obs.push_back(static_cast<float>(10 * (k + 1)));  // large, and ignored
  }
  const std::vector<float> a = expect_acts_as_stored(stored, wide, narrow_obs, wide_obs, n);
  std::vector<float> b(2 * n);
  // It trains on: the new inputs' weights move off zero.
  run_iteration(wide, rng, [](const float* act) { return act[0]; });
  wide.act_deterministic(wide_obs.data(), b.data(), n);
  double moved = 0.0;
  for (int k = 0; k < 2 * n; ++k) moved += std::abs(a[k] - b[k]);
  EXPECT_GT(moved, 0.0);
  // A narrower target, or a stored spec that is not the checkpoint's, is refused.
  Ppo narrower(c, make_spec(3, 2, "narrower"), 8, 4);
  EXPECT_THROW(narrower.load_widened(path, make_spec(5, 2, "narrow")), UserError);
  EXPECT_THROW(wide.load_widened(path, make_spec(6, 2, "other")), UserError);
  std::filesystem::remove(path);
}

TEST(Ppo, AWidenedDecentralizedActorReadsItsStoredEntriesAmongTheNewOnes) {
  const PpoConfig c = small_config();
  PolicySpec narrow = make_spec(5, 2, "narrow-mappo");
  narrow.agents = {AgentSlice{{0, 1, 2}, {0}}, AgentSlice{{0, 3, 4}, {1}}};
  Ppo stored(c, narrow, 8, 3);
  std::mt19937 rng(5);
  for (int it = 0; it < 2; ++it) run_iteration(stored, rng, zero_reward);
  const std::string path = temp_file("widen_mappo.pt");
  stored.save(path, 2);
  // Each agent reads one more entry (5 and 6), placed among its old ones, as the motion channel's half-map is.
  PolicySpec wide_spec = make_spec(7, 2, "wide-mappo");
  wide_spec.agents = {AgentSlice{{0, 1, 5, 2}, {0}}, AgentSlice{{0, 3, 6, 4}, {1}}};
  Ppo wide(c, wide_spec, 8, 4);
  EXPECT_EQ(wide.load_widened(path, narrow), 2);
  const int n = 16;
  const std::vector<float> narrow_obs = random_vector(static_cast<std::size_t>(n) * 5, rng, 2.0f);
  std::vector<float> wide_obs;
  for (int i = 0; i < n; ++i) {
    wide_obs.insert(wide_obs.end(), narrow_obs.begin() + 5 * i, narrow_obs.begin() + 5 * (i + 1));
    wide_obs.push_back(-30.0f);  // large, and ignored
    wide_obs.push_back(40.0f);
  }
  expect_acts_as_stored(stored, wide, narrow_obs, wide_obs, n);
  // An agent that no longer reads a stored entry (agent 1 without entry 4), and a centralized target, are refused.
  PolicySpec lost = wide_spec;
  lost.agents[1].obs_indices = {0, 3, 6, 5};
  Ppo lost_policy(c, lost, 8, 4);
  expect_user_error([&] { lost_policy.load_widened(path, narrow); }, "observation entry 4");
  Ppo centralized(c, make_spec(7, 2, "wide"), 8, 4);
  expect_user_error([&] { centralized.load_widened(path, narrow); }, "agents");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

using namespace tandem::testing;

/// One rollout of random observations whose transitions are labelled by `teacher` (where `labelled`), then the
/// returns; the caller updates.
template <typename TeacherFn>
void labelled_rollout(Ppo& p, std::mt19937& rng, TeacherFn&& teacher, const std::vector<std::uint8_t>* labelled,
                      std::vector<float>* all_obs = nullptr, std::vector<float>* all_labels = nullptr) {
  const int n = p.num_envs(), d = p.spec().obs_dim, a = p.spec().action_dim;
  std::vector<float> actions(static_cast<std::size_t>(n) * a), labels(actions.size()), rewards(n, 0.0f);
  const std::vector<std::uint8_t> dones(n, 1);
  for (int s = 0; s < p.config().num_steps_per_env; ++s) {
    const std::vector<float> obs = random_vector(static_cast<std::size_t>(n) * d, rng);
    p.act(obs.data(), actions.data());
    for (int i = 0; i < n; ++i)
      teacher(&obs[static_cast<std::size_t>(i) * d], &labels[static_cast<std::size_t>(i) * a]);
    p.set_teacher_actions(labels.data(), labelled ? labelled->data() : nullptr);
    p.process_env_step(rewards.data(), dones.data(), nullptr);
    if (all_obs) all_obs->insert(all_obs->end(), obs.begin(), obs.end());
    if (all_labels) all_labels->insert(all_labels->end(), labels.begin(), labels.end());
  }
  const std::vector<float> last = random_vector(static_cast<std::size_t>(n) * d, rng);
  p.compute_returns(last.data());
}

PpoConfig distill_config() {
  PpoConfig c = small_config();
  c.distill_coef = 1.0;
  c.distill_only = true;
  c.normalize_observations = false;  // the stored observations are the raw ones: the oracle below recomputes them
  c.schedule = LrSchedule::kFixed;
  return c;
}

TEST(PpoDistill, TheLossIsTheLabelledRowsMeanSquaredErrorInHalfRanges) {
  PpoConfig c = distill_config();
  c.learning_rate = 1e-12;  // the update leaves the actor where the oracle evaluates it
  c.num_mini_batches = 1;
  c.num_learning_epochs = 1;
  PolicySpec s = make_spec(3, 2);
  s.action_low = {-1.0f, 0.0f};
  s.action_high = {1.0f, 4.0f};  // half ranges 1 and 2
  Ppo p(c, s, 4, 7);
  std::mt19937 rng(1);
  const auto teacher = [](const float* o, float* t) {
    t[0] = 0.5f * o[0];
    t[1] = 2.0f + o[1];
  };
  std::vector<std::uint8_t> labelled = {1, 0, 1, 1};
  std::vector<float> obs, labels;
  labelled_rollout(p, rng, teacher, &labelled, &obs, &labels);
  const int rows = static_cast<int>(obs.size() / 3);
  std::vector<float> a(static_cast<std::size_t>(rows) * 2);
  p.act_deterministic(obs.data(), a.data(), rows);
  double sum = 0.0;
  int counted = 0;
  for (int j = 0; j < rows; ++j) {
    if (!labelled[j % 4]) continue;
    const double e0 = (a[2 * j] - labels[2 * j]) / 1.0, e1 = (a[2 * j + 1] - labels[2 * j + 1]) / 2.0;
    sum += e0 * e0 + e1 * e1;
    ++counted;
  }
  const PpoUpdateStats st = p.update();
  EXPECT_NEAR(st.distill_loss, sum / counted, 1e-5);
}

TEST(PpoDistill, DistillOnlyPullsTheActorToTheTeacherAndLeavesTheStd) {
  PpoConfig c = distill_config();
  c.learning_rate = 3e-3;
  c.num_learning_epochs = 5;
  Ppo p(c, make_spec(4, 2), 16, 3);
  std::mt19937 rng(2);
  const auto teacher = [](const float* o, float* t) {
    t[0] = std::tanh(o[0] - o[1]);
    t[1] = 0.6f * o[2];
  };
  const std::vector<float> probe = random_vector(4 * 50, rng);
  const auto error = [&] {
    std::vector<float> a(100), t(100);
    p.act_deterministic(probe.data(), a.data(), 50);
    for (int i = 0; i < 50; ++i) teacher(&probe[4 * i], &t[2 * i]);
    double e = 0.0;
    for (int k = 0; k < 100; ++k) e += (a[k] - t[k]) * (a[k] - t[k]);
    return e / 50;
  };
  const double before = error();
  PpoUpdateStats first, last;
  for (int it = 0; it < 60; ++it) {
    labelled_rollout(p, rng, teacher, nullptr);
    last = p.update();
    if (it == 0) first = last;
  }
  EXPECT_LT(error(), 0.1 * before);
  EXPECT_LT(last.distill_loss, 0.1 * first.distill_loss);
  EXPECT_EQ(last.mean_std, first.mean_std) << "no term of distill_only reaches the log-std";
  EXPECT_EQ(last.learning_rate, c.learning_rate);
}

TEST(PpoDistill, UnlabelledTransitionsTeachNothing) {
  Ppo p(distill_config(), make_spec(4, 2), 8, 5);
  std::mt19937 rng(4);
  const std::vector<float> probe = random_vector(40, rng);
  std::vector<float> a0(20), a1(20);
  p.act_deterministic(probe.data(), a0.data(), 10);
  const std::vector<std::uint8_t> none(8, 0);
  labelled_rollout(
      p, rng, [](const float*, float* t) { t[0] = t[1] = 0.9f; }, &none);
  EXPECT_EQ(p.update().distill_loss, 0.0);
  p.act_deterministic(probe.data(), a1.data(), 10);
  EXPECT_EQ(a1, a0);
}

TEST(PpoDistill, LabelsBelongBetweenActAndTheEnvStep) {
  Ppo p(distill_config(), make_spec(2, 1), 2, 0);
  const float label[] = {0.0f, 0.0f};
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_DEATH(p.set_teacher_actions(label, nullptr), "set_teacher_actions needs a preceding act");
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

using namespace tandem::testing;

/// The actor's pre-tanh outputs y on `obs` (n rows): atanh of the deterministic actions on the range [-1, 1].
std::vector<double> pre_tanh_outputs(const Ppo& p, const std::vector<float>& obs, int n) {
  std::vector<float> a(static_cast<std::size_t>(n) * p.spec().action_dim);
  p.act_deterministic(obs.data(), a.data(), n);
  std::vector<double> y(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) y[k] = std::atanh(static_cast<double>(a[k]));
  return y;
}

/// sum over entries of max(|y| - limit, 0)^2, over `rows`.
double bound_oracle(const std::vector<double>& y, double limit, int rows) {
  double sum = 0.0;
  for (double v : y) sum += std::pow(std::max(std::abs(v) - limit, 0.0), 2);
  return sum / rows;
}

/// A policy trained to push its first action entry to the top of its range (reward a[0]), saved to `path`.
void train_saturating(const PpoConfig& c, const std::string& path, int iterations) {
  Ppo p(c, make_spec(3, 2), 16, 5);
  std::mt19937 rng(7);
  for (int it = 0; it < iterations; ++it) run_iteration(p, rng, [](const float* a) { return a[0]; });
  p.save(path, iterations);
}

PpoConfig bound_config() {
  PpoConfig c = small_config();
  c.normalize_observations = false;  // the oracle feeds the raw observations
  c.learning_rate = 3e-3;
  c.schedule = LrSchedule::kFixed;
  return c;
}

TEST(PpoBoundLoss, IsTheMeanSquaredExcessOfThePreTanhOutputsOverTheLimit) {
  PpoConfig c = bound_config();
  const std::string path = temp_file("bound_oracle.pt");
  train_saturating(c, path, 30);
  c.bound_loss_coef = 1.0;
  c.bound_loss_limit = 0.5;
  c.learning_rate = 1e-12;  // the update leaves the actor where the oracle evaluates it
  c.num_learning_epochs = 1;
  c.num_mini_batches = 1;
  Ppo p(c, make_spec(3, 2), 16, 5);
  p.load(path);
  std::mt19937 rng(3);
  const int n = p.num_envs(), d = p.spec().obs_dim;
  std::vector<float> all_obs, actions(static_cast<std::size_t>(n) * 2), rewards(n, 0.0f);
  const std::vector<std::uint8_t> dones(n, 1);
  for (int s = 0; s < c.num_steps_per_env; ++s) {
    const std::vector<float> obs = random_vector(static_cast<std::size_t>(n) * d, rng);
    p.act(obs.data(), actions.data());
    p.process_env_step(rewards.data(), dones.data(), nullptr);
    all_obs.insert(all_obs.end(), obs.begin(), obs.end());
  }
  const std::vector<float> last = random_vector(static_cast<std::size_t>(n) * d, rng);
  p.compute_returns(last.data());
  const int rows = n * c.num_steps_per_env;
  const double expected = bound_oracle(pre_tanh_outputs(p, all_obs, rows), c.bound_loss_limit, rows);
  ASSERT_GT(expected, 0.0) << "the trained actor should exceed the limit";
  EXPECT_NEAR(p.update().bound_loss, expected, 1e-3 * expected + 1e-6);
  std::remove(path.c_str());
}

TEST(PpoBoundLoss, HoldsTheOutputsNearTheLimitWhereTheRewardDrivesThemIntoSaturation) {
  PpoConfig c = bound_config();
  const std::string plain = temp_file("bound_plain.pt"), bounded = temp_file("bound_bounded.pt");
  train_saturating(c, plain, 80);
  c.bound_loss_coef = 10.0;
  c.bound_loss_limit = 1.0;
  train_saturating(c, bounded, 80);
  std::mt19937 rng(6);
  const std::vector<float> probe = random_vector(3 * 100, rng);
  const auto mean_y0 = [&](const std::string& path, const PpoConfig& cfg) {
    Ppo p(cfg, make_spec(3, 2), 16, 5);
    p.load(path);
    const std::vector<double> y = pre_tanh_outputs(p, probe, 100);
    double sum = 0.0;
    for (int i = 0; i < 100; ++i) sum += y[2 * i];
    return sum / 100;
  };
  const double y_plain = mean_y0(plain, bound_config()), y_bounded = mean_y0(bounded, c);
  EXPECT_GT(y_plain, 1.5) << "the reward alone drives a[0] into saturation";
  EXPECT_LT(y_bounded, 1.3) << "the bound loss holds it near the limit, 1.0";
  EXPECT_GT(y_bounded, 0.5) << "and leaves the reward its direction";
  std::remove(plain.c_str());
  std::remove(bounded.c_str());
}

}  // namespace
}  // namespace tandem
