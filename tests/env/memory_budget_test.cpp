#include "env/memory_budget.h"

#include <gtest/gtest.h>

#include <limits>
#include <memory>
#include <string>

#include "core/error.h"
#include "env/vec_env.h"
#include "scenarios/scenario.h"
#include "sim/world.h"
#include "support/test_config.h"

namespace tandem {
namespace {

Scenario open_scenario() {
  return load_scenario_from_string("name: open\nduration_s: 10\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n", "o.yaml");
}

TEST(MemoryBudget, EnvBytesCoverTheMujocoWorldAndScaleWithTheCount) {
  const Config cfg = testing::small_config();
  const ScenarioSource source(cfg, open_scenario());
  const auto world = compile_world_model(source.world_spec(cfg));
  const std::size_t mujoco = mujoco_world_bytes(world.get());
  EXPECT_GT(mujoco, static_cast<std::size_t>(world->nstack) * sizeof(mjtNum));  // the stack alone, at least
  const std::size_t one = carry_env_bytes(cfg, world.get());
  EXPECT_GT(one, mujoco);
  EXPECT_EQ(carry_envs_bytes(cfg, source, 1), one);
  EXPECT_EQ(carry_envs_bytes(cfg, source, 1000), 1000 * one);
  EXPECT_GT(locomotion_envs_bytes(cfg, 2), 0u);
}

TEST(MemoryBudget, RolloutBufferCountsEveryTransition) {
  EXPECT_EQ(rollout_buffer_bytes(0, 24, 313, 6), 0u);
  EXPECT_EQ(rollout_buffer_bytes(2, 24, 313, 6), 2 * rollout_buffer_bytes(1, 24, 313, 6));
  EXPECT_GE(rollout_buffer_bytes(1, 1, 313, 6), 4 * 313 * sizeof(float));
}

TEST(MemoryBudget, AvailableMemoryIsReadAndRequestsBeyondItAreRefused) {
  const std::size_t available = available_memory_bytes();
  ASSERT_GT(available, 0u);
  EXPECT_NO_THROW(require_memory(1024, "a little"));
  if (available == std::numeric_limits<std::size_t>::max()) GTEST_SKIP() << "no MemAvailable to compare with";
  try {
    require_memory(available + (std::size_t{1} << 40), "num_envs = 65536 envs", "1 MiB per env");
    ADD_FAILURE() << "a request beyond the memory was accepted";
  } catch (const UserError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("num_envs = 65536 envs needs about"), std::string::npos) << msg;
    EXPECT_NE(msg.find("(1 MiB per env)"), std::string::npos) << msg;
    EXPECT_NE(msg.find("available"), std::string::npos) << msg;
  }
}

TEST(MemoryBudget, AVecEnvBeyondTheMemoryIsRefusedBeforeItsEnvsAreBuilt) {
  const Config cfg = testing::small_config();
  auto source = std::make_shared<const ScenarioSource>(cfg, open_scenario());
  if (carry_envs_bytes(cfg, *source, 1 << 20) < available_memory_bytes()) GTEST_SKIP() << "2^20 envs fit here";
  EXPECT_THROW(VecEnv(cfg, source, 1 << 20, 1), UserError);
}

}  // namespace
}  // namespace tandem
