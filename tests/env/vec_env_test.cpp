#include "env/vec_env.h"

#include <gtest/gtest.h>

#include <atomic>

#include "env/scripted.h"
#include "support/test_config.h"

namespace tandem {
namespace {

TEST(WorkerPool, EveryIndexRunsExactlyOnce) {
  for (int threads : {1, 2, 3}) {
    WorkerPool pool(threads);
    for (int n : {0, 1, 5, 64, 1001}) {
      std::vector<std::atomic<int>> hits(n);
      pool.run(n, [&](int b, int e) {
        for (int i = b; i < e; ++i) hits[i]++;
      });
      for (int i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << threads << " threads, n " << n;
    }
  }
}

class VecEnvTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cfg_ = new Config(testing::small_config(/*noise=*/true));
    source_ = new std::shared_ptr<const EpisodeSource>(std::make_shared<const CurriculumSource>(*cfg_, cfg_->seed));
  }
  static void TearDownTestSuite() {
    delete source_;
    delete cfg_;
  }
  static Config* cfg_;
  static std::shared_ptr<const EpisodeSource>* source_;
};
Config* VecEnvTest::cfg_ = nullptr;
std::shared_ptr<const EpisodeSource>* VecEnvTest::source_ = nullptr;

TEST_F(VecEnvTest, ThreadCountDoesNotChangeTheNumbers) {
  VecEnv one(*cfg_, *source_, 6, 1), two(*cfg_, *source_, 6, 2);
  one.reset();
  two.reset();
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-0.8f, 0.8f);
  std::vector<float> actions(6 * 6);
  for (int s = 0; s < 50; ++s) {
    for (float& a : actions) a = u(rng);
    one.step(actions.data());
    two.step(actions.data());
  }
  const int n = one.num_envs() * one.obs_dim();
  EXPECT_TRUE(std::equal(one.observations(), one.observations() + n, two.observations()));
  EXPECT_TRUE(std::equal(one.rewards(), one.rewards() + one.num_envs(), two.rewards()));
}

TEST_F(VecEnvTest, EnvsAreSeededByIdAndStartLow) {
  VecEnv v(*cfg_, *source_, 8, 2);
  v.reset();
  EXPECT_LE(v.mean_level(), cfg_->curriculum.init_max_level);
  // Different envs see different starts.
  const int d = v.obs_dim();
  EXPECT_FALSE(std::equal(v.observations(), v.observations() + d, v.observations() + d));
}

TEST_F(VecEnvTest, ScriptedControlClimbsTheCurriculumAndEpisodesAreLogged) {
  Config cfg = *cfg_;
  cfg.terminations.episode_length_s = 30.0;
  VecEnv v(cfg, *source_, 16, 2);
  v.reset();
  const ScriptedController ctl(cfg.scripted, v.env(0).layout(), cfg.action, cfg.system.L);
  std::vector<float> actions(16 * 6);
  int episodes = 0, successes = 0, time_outs = 0;
  for (int s = 0; s < 1200; ++s) {
    for (int i = 0; i < 16; ++i) {
      const auto a = ctl.act(v.observations() + static_cast<std::size_t>(i) * v.obs_dim());
      std::copy(a.begin(), a.end(), actions.begin() + 6 * i);
    }
    v.step(actions.data());
    for (int i = 0; i < 16; ++i) time_outs += v.time_outs()[i];
    for (const EpisodeLog& log : v.drain_episode_logs()) {
      ++episodes;
      successes += log.success;
      ASSERT_EQ(log.term_sums.size(), 16u);  // the paper's nine terms and ours (env/rewards.h)
    }
  }
  EXPECT_GT(episodes, 16);
  EXPECT_GT(successes, episodes / 3) << "the scripted controller reaches most low-level goals";
  EXPECT_GT(v.mean_level(), 1.0) << "successful systems were promoted";
  EXPECT_EQ(v.invalid_action_resets(), 0);
  EXPECT_EQ(v.diverged_resets(), 0);
}

}  // namespace
}  // namespace tandem
