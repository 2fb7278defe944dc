// Data-parallel training (rl/distributed.h, TrainOptions::distributed): two ranks as two threads of this
// process, meeting through a FileStore on loopback Gloo.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include <unistd.h>

#include "config/config.h"
#include "core/error.h"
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

/// Trains `iterations` updates of `method` on `task` with two ranks (rank 1 with its own `rank1_overrides`);
/// returns each rank's final parameters.
std::array<std::vector<float>, 2> two_rank_parameters(const std::string& name, const std::string& method,
                                                      const std::string& task, int iterations,
                                                      const std::vector<std::string>& overrides,
                                                      const std::vector<std::string>& rank1_overrides) {
  const fs::path out = fresh(name), store = fresh(name + "_store");
  std::array<std::vector<float>, 2> params;
  on_ranks(2, [&](int rank) {
    std::vector<std::string> o = overrides;
    if (rank == 1) o.insert(o.end(), rank1_overrides.begin(), rank1_overrides.end());
    const Config cfg = load_config(testing::repo_path("tests/train/tiny_distributed.yaml"), o);
    TrainOptions opt;
    opt.out_dir = out.string();
    opt.max_iterations = iterations;
    opt.quiet = true;
    opt.method = method;
    opt.task = task;
    opt.distributed = rank_options(store, rank, 2);
    opt.final_parameters = &params[rank];
    train_policy(cfg, opt);
  });
  return params;
}

TEST(Distributed, MappoRanksHoldIdenticalParametersWhateverTheirThreadCounts) {
  if (!Distributed::available()) GTEST_SKIP() << "built with -DTANDEM_DISTRIBUTED=OFF";
  const auto params = two_rank_parameters("mappo", "mappo", "carry", 3, {}, {"num_threads=2", "ppo.num_threads=2"});
  ASSERT_FALSE(params[0].empty());
  EXPECT_EQ(params[0], params[1]);
}

TEST(Distributed, LocomotionTaskRanksHoldIdenticalParameters) {
  if (!Distributed::available()) GTEST_SKIP() << "built with -DTANDEM_DISTRIBUTED=OFF";
  // Two full-body robots per rank, 8 policy steps of the legged robot per update.
  const std::vector<std::string> small = {"locomotion_task.num_envs=2", "locomotion_task.ppo.num_steps_per_env=8",
                                          "locomotion_task.ppo.num_mini_batches=2"};
  const auto params = two_rank_parameters("locomotion", "ppo", "locomotion", 2, small, {});
  ASSERT_FALSE(params[0].empty());
  EXPECT_EQ(params[0], params[1]);
}

TEST(Distributed, RanksStartedWithDifferentConfigsStopWithAUserErrorNamingTheKey) {
  if (!Distributed::available()) GTEST_SKIP() << "built with -DTANDEM_DISTRIBUTED=OFF";
  const fs::path out = fresh("mismatch"), store = fresh("mismatch_store");
  std::string errors[2];
  on_ranks(2, [&](int rank) {
    const Config cfg =
        load_config(testing::repo_path("tests/train/tiny_distributed.yaml"),
                    rank == 1 ? std::vector<std::string>{"ppo.learning_rate=0.002"} : std::vector<std::string>{});
    TrainOptions opt;
    opt.out_dir = out.string();
    opt.max_iterations = 1;
    opt.quiet = true;
    opt.distributed = rank_options(store, rank, 2);
    try {
      train_policy(cfg, opt);
    } catch (const UserError& e) {
      errors[rank] = e.what();
    }
  });
  EXPECT_NE(errors[0].find("1 of 2 ranks were started with a different run than rank 0"), std::string::npos)
      << errors[0];
  EXPECT_NE(errors[1].find("rank 1 was started with a different run than rank 0"), std::string::npos) << errors[1];
  EXPECT_NE(errors[1].find("(ppo): 'learning_rate: 0.002' here"), std::string::npos) << errors[1];
  EXPECT_FALSE(fs::exists(out / "log.csv"));  // nothing was trained or written
}

TEST(Distributed, ARankOutsideTheWorldIsAUserError) {
  DistributedOptions o = rank_options(fresh("bad_store"), 2, 2);
  EXPECT_THROW(Distributed::connect(o), UserError);
}

}  // namespace
}  // namespace tandem
