#include "env/rollout.h"

#include <gtest/gtest.h>

#include <numbers>

#include "env/scripted.h"
#include "support/test_config.h"

namespace tandem {
namespace {

constexpr double kPi = std::numbers::pi;

RolloutResult scripted_rollout(const std::string& scenario, std::uint64_t seed) {
  const Config cfg = testing::paper_config();
  auto src = std::make_shared<const ScenarioSource>(cfg, load_scenario(testing::repo_path(scenario)));
  const ScriptedController ctl(cfg.scripted, ObsLayout::from_config(cfg.observation), cfg.action, cfg.system.L);
  return run_rollout(
      cfg, src, [&](const float* o) { return ctl.act(o); }, seed);
}

TEST(Rollout, ScriptedControllerCrossesTheEmptyScenario) {
  const RolloutResult r = scripted_rollout("configs/scenarios/empty.yaml", 3);
  EXPECT_TRUE(r.success);
  EXPECT_TRUE(r.collision_free);
  EXPECT_EQ(r.reason, EndReason::kGoal);
  // The waypoints are 3 m and then 5.5 m away; each is reached within R_wp = 0.5.
  EXPECT_GT(r.length_object, 8.5 - 2 * 0.5 - 0.2);
  EXPECT_LT(r.length_object, 10.0);
  EXPECT_GT(r.length_agent1, 0.0);
  EXPECT_EQ(r.samples.front().t, 0.0);
  EXPECT_NEAR(r.samples.back().t, r.time_s, 1e-9);
  EXPECT_EQ(r.term_names.size(), r.term_sums.size());
}

TEST(Rollout, TheHookRunsBeforeEveryDecisionAndCanSetARoute) {
  const Config cfg = testing::paper_config();
  auto src =
      std::make_shared<const ScenarioSource>(cfg, load_scenario(testing::repo_path("configs/scenarios/empty.yaml")));
  const ScriptedController ctl(cfg.scripted, ObsLayout::from_config(cfg.observation), cfg.action, cfg.system.L);
  const double dt_hl = cfg.sim.decimation() * cfg.sim.dt;
  int calls = 0;
  bool routed = false;
  const BeforeDecision hook = [&](CarryEnv& env) {
    EXPECT_NEAR(env.episode_time(), calls * dt_hl, 1e-9) << "one call per decision, before it";
    if (calls++ == 0) env.set_route({{1.0, 2.0}, {3.0, 0.0}}, 1.5);
    routed = routed || env.route_target().has_value();
  };
  const RolloutResult r = run_rollout(
      cfg, src, [&](const float* o) { return ctl.act(o); }, 3, false, hook);
  EXPECT_EQ(calls, static_cast<int>(std::lround(r.time_s / dt_hl)));
  EXPECT_TRUE(routed);
}

TEST(Rollout, PathLengthsAndTurnsFromTheSamples) {
  RolloutResult r;
  RolloutSample s;
  s.base1 = {0.0, 1.0, 3.0};  // yaw 3 rad, then -3 rad: a 0.28 rad turn across +-pi, not 6 rad
  s.base2 = {0.0, -1.0, 0.0};
  r.samples.push_back(s);
  s.object = {3.0, 4.0, 0.0};
  s.base1 = {3.0, 5.0, -3.0};
  s.base2 = {3.0, 3.0, 0.5};
  r.samples.push_back(s);
  s.base2.yaw = -0.25;
  r.samples.push_back(s);
  measure_path_lengths(r);
  EXPECT_NEAR(r.length_object, 5.0, 1e-12);
  EXPECT_NEAR(r.length_agent1, 5.0, 1e-12);
  EXPECT_NEAR(r.length_agent2, 5.0, 1e-12);
  EXPECT_NEAR(r.turn_agent1, 2.0 * kPi - 6.0, 1e-12);
  EXPECT_NEAR(r.turn_agent2, 0.5 + 0.75, 1e-12);
}

TEST(Rollout, SameSeedSameTrajectory) {
  const RolloutResult a = scripted_rollout("configs/scenarios/boxes.yaml", 5);
  const RolloutResult b = scripted_rollout("configs/scenarios/boxes.yaml", 5);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_DOUBLE_EQ(a.samples.back().object.x, b.samples.back().object.x);
  EXPECT_DOUBLE_EQ(a.length_agent2, b.length_agent2);
}

}  // namespace
}  // namespace tandem
