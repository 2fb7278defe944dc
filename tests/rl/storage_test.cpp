#include "rl/storage.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

namespace tandem {
namespace {

TEST(ComputeGae, MatchesHandComputedValuesWithDoneAndBootstrap) {
  // steps 3 x envs 2, row-major by step; gamma 0.9, lambda 0.8 (gamma * lambda = 0.72).
  const float rewards[] = {1.0f, -1.0f, 0.0f, 0.5f, 2.0f, 0.0f};
  const float values[] = {0.5f, 0.0f, 1.0f, 0.2f, 1.5f, -0.4f};
  const std::uint8_t dones[] = {0, 0, 1, 0, 0, 1};
  const float last_values[] = {2.0f, 10.0f};
  float adv[6], ret[6];
  compute_gae(rewards, values, dones, last_values, 3, 2, 0.9, 0.8, adv, ret);
  // env 0 (done at t = 1, bootstrapped from V = 2 at the end):
  //   t2: delta = 2 + 0.9 * 2 - 1.5 = 2.3, A = 2.3;  t1: delta = 0 - 1 = -1 (done), A = -1;
  //   t0: delta = 1 + 0.9 * 1 - 0.5 = 1.4, A = 1.4 + 0.72 * (-1) = 0.68.
  // env 1 (done at the last step, so V = 10 is ignored):
  //   t2: delta = 0 + 0.4 = 0.4, A = 0.4;  t1: delta = 0.5 + 0.9 * (-0.4) - 0.2 = -0.06, A = -0.06 + 0.72 * 0.4 = 0.228;
  //   t0: delta = -1 + 0.9 * 0.2 = -0.82, A = -0.82 + 0.72 * 0.228 = -0.65584.
  const float want_adv[] = {0.68f, -0.65584f, -1.0f, 0.228f, 2.3f, 0.4f};
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(adv[j], want_adv[j], 1e-6) << j;
    EXPECT_NEAR(ret[j], want_adv[j] + values[j], 1e-6) << j;
  }
}

TEST(ComputeGae, LambdaOneGivesDiscountedReturnsWithBootstrap) {
  const float rewards[] = {1.0f, 2.0f, 3.0f};
  const float values[] = {0.3f, -0.7f, 1.1f};
  const std::uint8_t dones[] = {0, 0, 0};
  const float last_value = 4.0f;
  float adv[3], ret[3];
  compute_gae(rewards, values, dones, &last_value, 3, 1, 0.5, 1.0, adv, ret);
  EXPECT_NEAR(ret[2], 3.0 + 0.5 * 4.0, 1e-6);
  EXPECT_NEAR(ret[1], 2.0 + 0.5 * 5.0, 1e-6);
  EXPECT_NEAR(ret[0], 1.0 + 0.5 * 4.5, 1e-6);
}

TEST(RolloutStorage, ComputeReturnsIsGaeWithAdvantagesNormalisedOverTheRollout) {
  // 2 steps x 2 envs, filled as Ppo does; gamma 0.9, lambda 0.8.
  RolloutStorage r(2, 2, /*obs_dim=*/3, /*action_dim=*/1, /*log_prob_groups=*/1, /*mirrored=*/false);
  EXPECT_EQ(r.transitions(), 4u);
  EXPECT_EQ(r.obs.size(), 12u);
  EXPECT_TRUE(r.obs_mirror.empty());
  r.reward = {1.0f, -0.5f, 0.25f, 2.0f};
  r.value = {0.5f, 0.1f, -0.3f, 0.7f};
  r.done = {0, 1, 0, 0};
  r.step = 2;
  EXPECT_TRUE(r.scalars().returns.empty()) << "no returns before compute_returns";
  const float last_values[] = {1.5f, -1.0f};
  r.compute_returns(last_values, 0.9, 0.8);
  ASSERT_TRUE(r.returns_ready);

  float adv[4], ret[4];
  compute_gae(r.reward.data(), r.value.data(), r.done.data(), last_values, 2, 2, 0.9, 0.8, adv, ret);
  double mean = 0.0, var = 0.0;
  for (float a : adv) mean += a / 4.0;
  for (float a : adv) var += (a - mean) * (a - mean) / 3.0;  // unbiased, as torch.std
  const RolloutScalars s = r.scalars();
  ASSERT_EQ(s.returns.size(), 4u);
  for (int j = 0; j < 4; ++j) {
    EXPECT_FLOAT_EQ(s.returns[j], ret[j]) << j;
    EXPECT_NEAR(s.advantages[j], (adv[j] - mean) / (std::sqrt(var) + RolloutStorage::kAdvantageEps), 1e-6) << j;
  }

  r.clear();
  EXPECT_EQ(r.step, 0);
  EXPECT_FALSE(r.returns_ready || r.awaiting_env_step);
  EXPECT_TRUE(r.scalars().rewards.empty());
}

TEST(RolloutStorage, SizesFollowTheLogProbGroupsAndTheMirror) {
  const RolloutStorage r(4, 3, /*obs_dim=*/5, /*action_dim=*/2, /*log_prob_groups=*/2, /*mirrored=*/true);
  EXPECT_EQ(r.obs.size(), 60u);
  EXPECT_EQ(r.obs_mirror.size(), 60u);
  EXPECT_EQ(r.u.size(), 24u);
  EXPECT_EQ(r.mu.size(), 24u);
  EXPECT_EQ(r.log_prob.size(), 24u);
  EXPECT_EQ(r.value.size(), 12u);
  EXPECT_EQ(r.done.size(), 12u);
}

}  // namespace
}  // namespace tandem
