#include "eval/evaluate.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "env/scripted.h"
#include "support/test_config.h"

namespace tandem {
namespace {

BatchPolicy scripted(const Config& cfg) {
  auto ctl = std::make_shared<ScriptedController>(cfg.scripted, ObsLayout::from_config(cfg.observation), cfg.action,
                                                  cfg.system.L);
  const int dim = ObsLayout::from_config(cfg.observation).dim();
  return [ctl, dim](const float* obs, float* act, int n) {
    for (int i = 0; i < n; ++i) {
      const auto a = ctl->act(obs + static_cast<std::size_t>(i) * dim);
      std::copy(a.begin(), a.end(), act + 6 * i);
    }
  };
}

TEST(MeanStd, PopulationStatistics) {
  const MeanStd m = mean_std({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.5);
  EXPECT_NEAR(m.std, std::sqrt(1.25), 1e-12);
  EXPECT_EQ(m.n, 4);
  EXPECT_EQ(mean_std({}).n, 0);
}

TEST(Evaluate, ScriptedControllerOnEmptyAndTheJsonSchema) {
  const Config cfg = testing::paper_config();
  const Scenario sc = load_scenario(testing::repo_path("configs/scenarios/empty.yaml"));
  const EvalResult r = evaluate(cfg, sc, scripted(cfg), "scripted", 6, 0, 2);
  EXPECT_EQ(r.trials, 6);
  EXPECT_DOUBLE_EQ(r.success_rate, 1.0);
  EXPECT_EQ(r.length_object.n, 6);
  EXPECT_GT(r.length_object.mean, 7.0);
  EXPECT_GT(r.length_object.std, 0.0) << "trials differ by seed";
  EXPECT_EQ(r.rollouts.size(), 6u);
  const auto j = nlohmann::json::parse(eval_json(r));
  for (const char* k : {"scenario", "method", "trials", "duration_s", "success_rate", "collision_free_rate",
                        "control_rate_hz", "decisions_per_s", "path_length", "time_to_goal_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_TRUE(j["path_length"].contains("agent1"));
  EXPECT_TRUE(j["path_length"]["object"].contains("std"));
}

TEST(Evaluate, ThreadsDoNotChangeTheOutcome) {
  const Config cfg = testing::paper_config();
  const Scenario sc = load_scenario(testing::repo_path("configs/scenarios/boxes.yaml"));
  const EvalResult a = evaluate(cfg, sc, scripted(cfg), "scripted", 3, 7, 1);
  const EvalResult b = evaluate(cfg, sc, scripted(cfg), "scripted", 3, 7, 2);
  EXPECT_DOUBLE_EQ(a.length_agent1.mean, b.length_agent1.mean);
  EXPECT_EQ(a.end_reasons, b.end_reasons);
}

TEST(Evaluate, DecisionRateIsMeasured) {
  const Config cfg = testing::paper_config();
  const Scenario sc = load_scenario(testing::repo_path("configs/scenarios/boxes.yaml"));
  EXPECT_GT(measure_decision_rate(cfg, sc, scripted(cfg), 200), 1000.0);
}

TEST(EvaluatePlanner, TrialsAggregateLikeTheRlMethodsAndTheJsonAddsTheFrequency) {
  const Config cfg = testing::paper_config();
  const Scenario sc = load_scenario(testing::repo_path("configs/scenarios/empty.yaml"));
  PlannerTrialOptions opt;
  opt.n_samples = 100;
  const EvalResult r = evaluate_planner(cfg, sc, opt, 3, 0);
  EXPECT_EQ(r.method, "planner_local_100");
  EXPECT_EQ(r.trials, 3);
  EXPECT_DOUBLE_EQ(r.success_rate, 1.0);
  EXPECT_EQ(r.length_object.n, 3);
  EXPECT_GT(r.length_object.mean, 7.5);  // 3 m to the waypoint, 5.5 m on to the goal, less R_wp
  EXPECT_GE(r.plans, 3 * 8);
  EXPECT_GT(r.frequency_hz, 1.0);
  const auto j = nlohmann::json::parse(eval_json(r));
  EXPECT_EQ(j["plans"], r.plans);
  EXPECT_DOUBLE_EQ(j["frequency_hz"].get<double>(), r.frequency_hz);
  opt.map = MapMode::kFull;
  opt.execution = PlanExecution::kLowLevel;
  EXPECT_EQ(planner_method_name(cfg, opt), "planner_full_100_ll");
}

}  // namespace
}  // namespace tandem
