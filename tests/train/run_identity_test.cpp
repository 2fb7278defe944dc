// The run every rank must agree on (train/run_identity.h); check_same_run between two ranks is in
// tests/train/distributed_test.cpp.
#include "train/run_identity.h"

#include <gtest/gtest.h>

#include "config/config.h"
#include "support/test_config.h"

namespace tandem {
namespace {

Config tiny(const std::vector<std::string>& overrides = {}) {
  return load_config(testing::repo_path("tests/train/tiny_distributed.yaml"), overrides);
}

TEST(RunIdentity, ThreadCountsDoNotChangeTheRun) {
  const std::string one = run_identity(tiny(), "ppo", "carry");
  EXPECT_EQ(one, run_identity(tiny({"num_threads=2", "ppo.num_threads=1"}), "ppo", "carry"));
  EXPECT_EQ(one.rfind("method: ppo\ntask: carry\n", 0), 0u);
  EXPECT_EQ(one.find("num_threads"), std::string::npos);
}

TEST(RunIdentity, TheMethodTheTaskAndEveryOtherKeyDo) {
  const std::string one = run_identity(tiny(), "ppo", "carry");
  EXPECT_NE(one, run_identity(tiny(), "mappo", "carry"));
  EXPECT_NE(one, run_identity(tiny(), "ppo", "locomotion"));
  EXPECT_NE(one, run_identity(tiny({"seed=8"}), "ppo", "carry"));
  const std::string lr = run_identity(tiny({"ppo.learning_rate=0.002"}), "ppo", "carry");
  const std::string diff = first_difference(lr, one);
  EXPECT_NE(diff.find("(ppo): 'learning_rate: 0.002' here, 'learning_rate: 1.0e-3' on rank 0"), std::string::npos)
      << diff;
}

TEST(RunIdentity, FirstDifferenceNamesTheLineAndItsSection) {
  EXPECT_EQ(first_difference("a: 1\nb:\n  c: 2\n", "a: 1\nb:\n  c: 2\n"), "");
  EXPECT_EQ(first_difference("a: 1\nb:\n  c: 2\n", "a: 1\nb:\n  c: 3\n"), "line 3 (b): 'c: 2' here, 'c: 3' on rank 0");
  EXPECT_EQ(first_difference("a: 1\n", "a: 2\n"), "line 1 (top level): 'a: 1' here, 'a: 2' on rank 0");
  EXPECT_EQ(first_difference("a: 1\n", "a: 1\nb: 2\n"), "line 2 (top level): '(end)' here, 'b: 2' on rank 0");
}

TEST(RecipeIdentity, RunsOfOneSweepAreOneRecipe) {
  // A sweep's runs differ in the seed alone: one recipe; another method or any other key is another recipe.
  const std::string one = recipe_identity(tiny({"seed=1"}).resolved_yaml, "ppo");
  EXPECT_EQ(one, recipe_identity(tiny({"seed=2", "num_threads=1"}).resolved_yaml, "ppo"));
  EXPECT_EQ(one.rfind("method: ppo\n", 0), 0u);
  EXPECT_NE(one, recipe_identity(tiny({"seed=1"}).resolved_yaml, "mappo"));
  const std::string other = recipe_identity(tiny({"seed=1", "rewards.w_3=-1"}).resolved_yaml, "ppo");
  EXPECT_NE(one, other);
  EXPECT_NE(first_difference(other, one, "in B", "in A").find("(rewards): 'w_3: -1' in B, 'w_3: -7.5' in A"),
            std::string::npos)
      << first_difference(other, one, "in B", "in A");
}

}  // namespace
}  // namespace tandem
