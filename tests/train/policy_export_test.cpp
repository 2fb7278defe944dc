// `tandem export`'s path: the shipped high-level policy's actor, written as a core/MlpPolicy .mlp and read back,
// gives the .pt actor's deterministic action (normaliser included) to float rounding.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/mlp.h"
#include "rl/ppo.h"
#include "support/test_config.h"
#include "train/trainer.h"

namespace tandem {
namespace {

TEST(PolicyExport, ShippedActorAsMlpMatchesTheCheckpoint) {
  const Config cfg = testing::paper_config();
  PpoConfig pc = carry_ppo_config(cfg, "ppo");
  pc.num_threads = 1;
  Ppo ppo(pc, carry_policy_spec(cfg, "ppo"), 1, 0);
  ppo.load(testing::repo_path("models/ppo_centralized.pt"));
  const std::string path = ::testing::TempDir() + "tandem_export_ppo_centralized.mlp";
  ppo.export_actor().save(path);
  const MlpPolicy mlp = MlpPolicy::load(path);
  ASSERT_EQ(mlp.obs_dim(), 313);
  ASSERT_EQ(mlp.action_dim(), 6);
  // Observations around the normaliser's statistics, some far outside (the clip).
  std::mt19937 rng(7);
  std::normal_distribution<float> n01(0.0f, 1.0f);
  double worst = 0.0;
  for (int trial = 0; trial < 64; ++trial) {
    std::vector<float> obs(313);
    const float spread = trial < 56 ? 1.0f : 20.0f;
    for (int k = 0; k < 313; ++k) obs[k] = mlp.obs_mean[k] + spread * mlp.obs_denom[k] * n01(rng);
    float a[6], b[6];
    ppo.act_deterministic(obs.data(), a, 1);
    mlp.act(obs.data(), b);
    for (int k = 0; k < 6; ++k) worst = std::max(worst, static_cast<double>(std::abs(a[k] - b[k])));
  }
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace tandem
