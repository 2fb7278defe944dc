#include "planner/trial.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_config.h"

namespace tandem {
namespace {

Scenario scenario(const std::string& name) {
  return load_scenario(testing::repo_path("configs/scenarios/" + name + ".yaml"));
}

/// Scenario text with the start at the origin and the goal 6 m ahead, plus `obstacles` (YAML list items).
Scenario straight(const std::string& obstacles) {
  return load_scenario_from_string(
      "name: straight\nduration_s: 70\nstart: {x: 0.0, y: 0.0, yaw_deg: 0.0}\n"
      "waypoints: [[6.0, 0.0]]\n" +
          obstacles,
      "straight.yaml");
}

TEST(PlannerTrial, ModeNamesParseAndBadOnesAreUserErrors) {
  EXPECT_EQ(parse_map_mode("local"), MapMode::kLocal);
  EXPECT_EQ(parse_map_mode("full"), MapMode::kFull);
  EXPECT_EQ(parse_plan_execution("low_level"), PlanExecution::kLowLevel);
  EXPECT_THROW(parse_map_mode("global"), UserError);
  EXPECT_THROW(parse_plan_execution("teleport"), UserError);
}

TEST(PlannerTrial, KinematicLocalReachesTheGoalOnAnEmptyMap) {
  const Config cfg = testing::paper_config();
  PlannerTrialOptions opt;
  opt.n_samples = 300;
  const PlannerTrial t = run_planner_trial(cfg, straight(""), opt, 0, 0);
  EXPECT_EQ(t.end, "goal");
  EXPECT_TRUE(t.rollout.success);
  EXPECT_TRUE(t.rollout.collision_free);
  EXPECT_GE(t.plans, 4) << "a local plan covers at most the height map's 2 m ahead, executed 1 m at a time";
  const RolloutSample& last = t.rollout.samples.back();
  EXPECT_LE((last.object.position() - Vec2(6.0, 0.0)).norm(), cfg.paths.R_wp + 1e-9);
  EXPECT_GE(t.rollout.length_object, 5.3);
  EXPECT_GT(t.rollout.time_s, t.rollout.length_object / cfg.action.v_max - 1e-9);
  EXPECT_FALSE(t.first_roadmap.vertices.empty());
}

TEST(PlannerTrial, NoPlanStartsPastTheTrialsPlanningBudget) {
  Config cfg = testing::paper_config();
  cfg.planner.trial_plan_budget_s = 1e-9;  // any first plan takes longer: the trial ends before its second
  PlannerTrialOptions opt;
  opt.n_samples = 300;
  for (const PlanExecution e : {PlanExecution::kKinematic, PlanExecution::kLowLevel}) {
    opt.execution = e;
    const PlannerTrial t = run_planner_trial(cfg, straight(""), opt, 0, 0);
    EXPECT_EQ(t.end, "plan_budget") << plan_execution_name(e);
    EXPECT_EQ(t.plans, 1) << plan_execution_name(e);
    EXPECT_FALSE(t.rollout.success) << "a local plan covers 2 m of the 6 m";
  }
}

TEST(PlannerTrial, BlockedMapFailsAsStuckWithoutCrashing) {
  Config cfg = testing::paper_config();
  cfg.planner.max_stuck_plans = 3;
  PlannerTrialOptions opt;
  opt.n_samples = 200;
  const Scenario wall = straight("obstacles:\n  - {x: 3.0, y: 0.0, size_x: 0.6, size_y: 14.0, height: 1.0}\n");
  for (const MapMode map : {MapMode::kLocal, MapMode::kFull}) {
    opt.map = map;
    const PlannerTrial t = run_planner_trial(cfg, wall, opt, 0, 0);
    EXPECT_EQ(t.end, "stuck") << map_mode_name(map);
    EXPECT_FALSE(t.rollout.success);
    for (const RolloutSample& s : t.rollout.samples) EXPECT_LT(s.object.x, 3.0) << map_mode_name(map);
  }
}

TEST(PlannerTrial, FullMapCorridorThroughTheLowLevel) {
  const Config cfg = testing::paper_config();
  PlannerTrialOptions opt;
  opt.map = MapMode::kFull;
  opt.execution = PlanExecution::kLowLevel;
  opt.n_samples = 1500;
  const PlannerTrial t = run_planner_trial(cfg, scenario("corridor"), opt, 0, 0);
  EXPECT_TRUE(t.rollout.success) << t.end;
  EXPECT_EQ(t.rollout.reason, EndReason::kGoal);
  // Through the env the time axis is simulated steps at 20 Hz.
  ASSERT_GE(t.rollout.samples.size(), 2u);
  EXPECT_NEAR(t.rollout.samples[1].t - t.rollout.samples[0].t, 1.0 / cfg.sim.hl_rate_hz, 1e-9);
}

TEST(PlannerTrial, TrialsDifferBySeedAndRepeatExactly) {
  const Config cfg = testing::paper_config();
  PlannerTrialOptions opt;
  opt.n_samples = 200;
  const Scenario sc = straight("");
  const PlannerTrial a = run_planner_trial(cfg, sc, opt, 5, 0), b = run_planner_trial(cfg, sc, opt, 5, 0);
  const PlannerTrial c = run_planner_trial(cfg, sc, opt, 5, 1);
  EXPECT_EQ(a.rollout.length_object, b.rollout.length_object);
  EXPECT_NE(a.rollout.samples.front().object.x, c.rollout.samples.front().object.x) << "start jitter per trial";
}

}  // namespace
}  // namespace tandem
