// Data-parallel training (rl/distributed.h, TrainOptions::distributed): two ranks as two threads of this
// process, meeting through a FileStore on loopback Gloo.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include <unistd.h>

#include "config/config.h"
#include "env/episode_source.h"
#include "env/vec_env.h"
#include "rl/distributed.h"
#include "rl/ppo.h"
#include "support/test_config.h"
#include "train/trainer.h"

namespace fs = std::filesystem;

namespace tandem {
namespace {

Config tiny_config() { return load_config(testing::repo_path("tests/train/tiny_distributed.yaml")); }

/// The options of `rank` of a 2-rank group meeting at a fresh FileStore `store`.
DistributedOptions rank_options(const fs::path& store, int rank, int world) {
  DistributedOptions o;
  o.rank = rank;
  o.world_size = world;
  o.file_store = store.string();
  o.timeout_s = 30.0;
  return o;
}

fs::path fresh(const std::string& name) {
  // The process id keeps concurrent test runs (other build directories) out of each other's stores.
  const fs::path p = fs::temp_directory_path() / ("tandem_distributed_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

/// Runs fn(rank) on `world` threads; each gets its rank.
template <class Fn>
void on_ranks(int world, Fn fn) {
  std::vector<std::thread> threads;
  for (int r = 0; r < world; ++r) threads.emplace_back([&fn, r] { fn(r); });
  for (std::thread& t : threads) t.join();
}

TEST(Distributed, TwoRanksHoldIdenticalParametersAfterFiveUpdates) {
  if (!Distributed::available()) GTEST_SKIP() << "built with -DTANDEM_DISTRIBUTED=OFF";
  const Config cfg = tiny_config();
  const fs::path out = fresh("identical"), store = fresh("identical_store");
  std::vector<float> params[2];
  std::vector<TrainLogRow> rows[2];
  on_ranks(2, [&](int rank) {
    TrainOptions opt;
    opt.out_dir = out.string();
    opt.max_iterations = 5;
    opt.quiet = true;
    opt.distributed = rank_options(store, rank, 2);
    opt.final_parameters = &params[rank];
    rows[rank] = train_policy(cfg, opt);
  });
  ASSERT_EQ(rows[0].size(), 5u);
  ASSERT_EQ(rows[1].size(), 5u);
  ASSERT_FALSE(params[0].empty());
  ASSERT_EQ(params[0].size(), params[1].size());
  // Every rank applies the same averaged gradients to the same broadcast start: bitwise equal.
  EXPECT_EQ(params[0], params[1]);
  // The logged figures are every rank's (all-reduced) on both ranks; only rank 0 wrote the run.
  EXPECT_EQ(rows[0].back().episodes, rows[1].back().episodes);
  EXPECT_EQ(rows[0].back().mean_return, rows[1].back().mean_return);
  EXPECT_EQ(rows[0].back().learning_rate, rows[1].back().learning_rate);
  EXPECT_TRUE(fs::exists(out / "latest.pt"));
  EXPECT_TRUE(fs::exists(out / "log.csv"));

  // Resuming the distributed run continues from rank 0's checkpoint on both ranks, identically.
  const fs::path store2 = fresh("identical_store2");
  on_ranks(2, [&](int rank) {
    TrainOptions opt;
    opt.out_dir = out.string();
    opt.max_iterations = 6;
    opt.resume = true;
    opt.quiet = true;
    opt.distributed = rank_options(store2, rank, 2);
    opt.final_parameters = &params[rank];
    rows[rank] = train_policy(cfg, opt);
  });
  ASSERT_EQ(rows[0].size(), 1u);
  EXPECT_EQ(rows[0].back().iteration, 6);
  EXPECT_EQ(params[0], params[1]);
}

/// The gradient of the first update (the whole rollout as one mini-batch) of `world` ranks of `n` envs each,
/// seeded as the trainer seeds them.
std::vector<float> first_gradient(const Config& cfg, int world, int n, const fs::path& store) {
  std::vector<float> grads[2];
  on_ranks(world, [&](int rank) {
    std::unique_ptr<Distributed> comm;
    if (world > 1) comm = Distributed::connect(rank_options(store, rank, world));
    Config env_cfg = cfg;
    env_cfg.seed = rank_env_seed(cfg.seed, rank, n);
    VecEnv venv(env_cfg, std::make_shared<const CurriculumSource>(cfg, cfg.seed), n, 1);
    Ppo ppo(carry_ppo_config(cfg, "ppo"), carry_policy_spec(cfg, "ppo"), n, cfg.seed);
    ppo.set_distributed(comm.get());
    std::vector<float> actions(static_cast<std::size_t>(n) * VecEnv::action_dim());
    venv.reset();
    for (int s = 0; s < cfg.ppo.num_steps_per_env; ++s) {
      ppo.act(venv.observations(), actions.data());
      venv.step(actions.data());
      ppo.process_env_step(venv.rewards(), venv.dones(), venv.time_outs());
    }
    ppo.compute_returns(venv.observations());
    grads[rank] = ppo.rollout_gradient();
  });
  if (world > 1) {
    EXPECT_EQ(grads[0], grads[1]);  // the all-reduced gradient is the same on every rank
  }
  return grads[0];
}

TEST(Distributed, TwoRanksOfNEnvsMatchOneRankOfTwoNInTheFirstGradient) {
  if (!Distributed::available()) GTEST_SKIP() << "built with -DTANDEM_DISTRIBUTED=OFF";
  const Config cfg = tiny_config();
  const int n = cfg.num_envs;
  const std::vector<float> two = first_gradient(cfg, 2, n, fresh("gradient_store"));
  const std::vector<float> one = first_gradient(cfg, 1, 2 * n, fs::path());
  ASSERT_EQ(two.size(), one.size());
  double max_abs = 0.0, max_diff = 0.0;
  for (std::size_t i = 0; i < one.size(); ++i) {
    max_abs = std::max(max_abs, std::abs(static_cast<double>(one[i])));
    max_diff = std::max(max_diff, std::abs(static_cast<double>(one[i]) - two[i]));
  }
  ASSERT_GT(max_abs, 0.0);
  // Same envs, same noise, same normaliser and advantage statistics: the two differ only in the order of float
  // sums (mean of two rank means against one mean). Tolerance: 1e-4 of the largest gradient entry.
  EXPECT_LE(max_diff, 1e-4 * max_abs) << "max |g_2ranks - g_1rank| " << max_diff << ", max |g| " << max_abs;
  RecordProperty("max_relative_gradient_difference", std::to_string(max_diff / max_abs));
}

TEST(Distributed, ARankOutsideTheWorldIsAUserError) {
  DistributedOptions o = rank_options(fresh("bad_store"), 2, 2);
  EXPECT_THROW(Distributed::connect(o), UserError);
}

}  // namespace
}  // namespace tandem
