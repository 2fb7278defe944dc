#include "eval/evaluate.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <memory>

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

/// The same six actions at every step.
BatchPolicy constant(const std::array<float, 6>& a) {
  return [a](const float*, float* act, int n) {
    for (int i = 0; i < n; ++i) std::copy(a.begin(), a.end(), act + 6 * i);
  };
}

/// Entry 0 alternates +0.8, -0.8, +0.8, ... from call to call (the trials step in lockstep, one call per step);
/// the other entries are zero.
BatchPolicy alternating() {
  auto calls = std::make_shared<int>(0);
  return [calls](const float*, float* act, int n) {
    const float v = (*calls)++ % 2 == 0 ? 0.8f : -0.8f;
    for (int i = 0; i < n; ++i) {
      std::fill_n(act + 6 * i, 6, 0.0f);
      act[6 * i] = v;
    }
  };
}

/// A rollout whose samples carry `actions` after the start sample (whose action is the recorder's zeros).
RolloutResult with_actions(const std::vector<std::array<float, 6>>& actions) {
  RolloutResult r;
  r.samples.emplace_back();
  for (const auto& a : actions) {
    RolloutSample s;
    s.action = a;
    r.samples.push_back(s);
  }
  return r;
}

/// Straight ahead at 0.5 m/s toward a goal 2 m ahead (reached within R_wp = 0.5, at object x = 1.5), with a
/// box in front of one base only (y from 0.6 to 1.4, the base at y = 1 with the bar along y, L = 2) whose
/// near face at x = 1.9 the base's front (x + 0.45) reaches at object x = 1.45: that base is held there and
/// the other swings the object on to the goal. `box_y` moves the box sideways (far off: no contact).
Scenario one_box_scenario(double box_y) {
  return load_scenario_from_string(fmt::format(R"(
name: one_box
duration_s: 20
start: {{x: 0.0, y: 0.0, yaw_deg: 0.0}}
waypoints: [[2.0, 0.0]]
obstacles:
  - {{x: 2.3, y: {}, size_x: 0.8, size_y: 0.8, height: 1.0}}
)",
                                               box_y),
                                   "one_box");
}

TEST(ActionSmoothness, ConstantAndAlternatingCommands) {
  // Constant commands: no change between steps, none at a bound (0.79 is 0.01 inside v_max = 0.8).
  const std::array<float, 6> c{0.3f, -0.2f, 0.1f, 0.3f, -0.2f, 0.79f};
  ActionSmoothness s = action_smoothness({with_actions({c, c, c, c})}, -0.8, 0.8);
  EXPECT_DOUBLE_EQ(s.mean_action_rate, 0.0) << "the start sample's zero action is not compared";
  EXPECT_DOUBLE_EQ(s.fraction_at_bounds, 0.0);
  EXPECT_EQ(s.rate_terms, 3 * 6);
  EXPECT_EQ(s.entries, 4 * 6);
  // +0.8 / -0.8 on one entry: |a_t - a_t-1| = 1.6 on that entry, 0 on the five others: 1.6 / 6 per entry;
  // one entry in six at a bound.
  const std::array<float, 6> up{0.8f, 0, 0, 0, 0, 0}, down{-0.8f, 0, 0, 0, 0, 0};
  s = action_smoothness({with_actions({up, down, up, down, up})}, -0.8, 0.8);
  EXPECT_NEAR(s.mean_action_rate, 1.6 / 6.0, 1e-6);
  EXPECT_NEAR(s.fraction_at_bounds, 1.0 / 6.0, 1e-12);
  // Trials pool by step, and consecutive means within a trial: the last action of one trial is not compared with
  // the first of the next. Commands beyond a bound count as the bound (the env clamps them).
  const std::array<float, 6> beyond{2.0f, 0, 0, 0, 0, 0}, zero{};
  s = action_smoothness({with_actions({up, down}), with_actions({beyond, beyond}), with_actions({zero})}, -0.8, 0.8);
  EXPECT_EQ(s.rate_terms, 2 * 6);
  EXPECT_NEAR(s.mean_action_rate, 1.6 / 12.0, 1e-6);
  EXPECT_EQ(s.entries, 5 * 6);
  EXPECT_NEAR(s.fraction_at_bounds, 4.0 / 30.0, 1e-12);
  // Asymmetric bounds: at v_min counts as much as at v_max.
  EXPECT_NEAR(action_smoothness({with_actions({{-0.5f, 0.5f, 0, 0, 0, 0}})}, -0.5, 1.0).fraction_at_bounds, 1.0 / 6.0,
              1e-12);
  // Nothing recorded: zeros.
  s = action_smoothness({RolloutResult{}, with_actions({})}, -0.8, 0.8);
  EXPECT_EQ(s.entries, 0);
  EXPECT_DOUBLE_EQ(s.mean_action_rate, 0.0);
  EXPECT_DOUBLE_EQ(s.fraction_at_bounds, 0.0);
}

TEST(Evaluate, SmoothnessOfAConstantAndAnAlternatingPolicy) {
  const Config cfg = testing::small_config();
  Scenario sc = load_scenario(testing::repo_path("configs/scenarios/empty.yaml"));
  sc.duration_s = 2.0;
  const EvalResult c = evaluate(cfg, sc, constant({0.4f, 0.0f, 0.0f, 0.4f, 0.0f, 0.0f}), "constant", 2, 0, 1);
  EXPECT_TRUE(c.action_metrics);
  EXPECT_DOUBLE_EQ(c.mean_action_rate, 0.0);
  EXPECT_DOUBLE_EQ(c.fraction_at_bounds, 0.0);
  const EvalResult a = evaluate(cfg, sc, alternating(), "alternating", 2, 0, 1);
  ASSERT_GT(a.rollouts[0].samples.size(), 10u);
  EXPECT_NEAR(a.mean_action_rate, 1.6 / 6.0, 1e-6);
  EXPECT_NEAR(a.fraction_at_bounds, 1.0 / 6.0, 1e-12);
  const auto j = nlohmann::json::parse(eval_json(a));
  EXPECT_NEAR(j["mean_action_rate"].get<double>(), 1.6 / 6.0, 1e-6);
  EXPECT_NEAR(j["fraction_at_bounds"].get<double>(), 1.0 / 6.0, 1e-12);
}

TEST(Evaluate, EquivarianceErrorOfASymmetricAndALopsidedPolicy) {
  const Config cfg = testing::small_config();
  Scenario sc = load_scenario(testing::repo_path("configs/scenarios/empty.yaml"));
  sc.duration_s = 2.0;
  // Straight ahead: its mirror image is itself. Drifting +y with both bases: the mirror drifts -y, so entries
  // 1 and 4 differ by 2 x 0.3 and the mean over six entries is 0.2.
  EXPECT_NEAR(evaluate(cfg, sc, constant({0.4f, 0.0f, 0.0f, 0.4f, 0.0f, 0.0f}), "s", 2, 0, 1).equivariance_error, 0.0,
              1e-7);
  const EvalResult r = evaluate(cfg, sc, constant({0.4f, 0.3f, 0.0f, 0.4f, 0.3f, 0.0f}), "l", 2, 0, 1);
  EXPECT_NEAR(r.equivariance_error, 0.2, 1e-6);
  EXPECT_NEAR(nlohmann::json::parse(eval_json(r))["equivariance_error"].get<double>(), 0.2, 1e-6);
}

TEST(Evaluate, TouchingABoxOnTheWayIsASuccessButNotACollisionFreeOne) {
  const Config cfg = testing::small_config();
  const BatchPolicy straight = constant({0.5f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f});
  const EvalResult touched = evaluate(cfg, one_box_scenario(1.0), straight, "straight", 2, 0, 1);
  EXPECT_DOUBLE_EQ(touched.success_rate, 1.0) << touched.end_reasons[0];
  EXPECT_DOUBLE_EQ(touched.collision_free_success_rate, 0.0);
  EXPECT_FALSE(touched.rollouts[0].collision_free);
  double peak = 0.0;
  for (const RolloutSample& s : touched.rollouts[0].samples)
    peak = std::max(peak, s.contact_force[0] + s.contact_force[1]);
  EXPECT_GT(peak, cfg.rewards.contact_threshold) << "a base pressed against the box";
  EXPECT_NEAR(touched.success_rate_ci95.lo, 2.0 / (2.0 + 1.959964 * 1.959964), 1e-9);  // s = n: [n/(n+z^2), 1]
  EXPECT_DOUBLE_EQ(touched.collision_free_success_rate_ci95.lo, 0.0);
  EXPECT_DOUBLE_EQ(touched.obstacle_free_success_rate, 0.0) << "a box is an obstacle, not the ground";
  EXPECT_DOUBLE_EQ(touched.ground_contact_fraction, 0.0) << "the planar bases never touch the floor";

  const EvalResult clear = evaluate(cfg, one_box_scenario(6.0), straight, "straight", 2, 0, 1);
  EXPECT_DOUBLE_EQ(clear.success_rate, 1.0);
  EXPECT_DOUBLE_EQ(clear.collision_free_success_rate, 1.0);
  EXPECT_TRUE(clear.rollouts[0].collision_free);
  EXPECT_DOUBLE_EQ(clear.collision_free_success_rate_ci95.hi, 1.0);
  EXPECT_DOUBLE_EQ(clear.obstacle_free_success_rate, 1.0);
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
  EXPECT_DOUBLE_EQ(r.collision_free_success_rate, 1.0) << "nothing to touch on Empty";
  EXPECT_TRUE(r.action_metrics);
  EXPECT_GT(r.mean_action_rate, 0.0);
  EXPECT_LT(r.mean_action_rate, 0.2) << "the scripted controller changes its commands smoothly";
  EXPECT_EQ(r.length_object.n, 6);
  EXPECT_GT(r.length_object.mean, 7.0);
  EXPECT_GT(r.length_object.std, 0.0) << "trials differ by seed";
  EXPECT_EQ(r.rollouts.size(), 6u);
  const auto j = nlohmann::json::parse(eval_json(r));
  for (const char* k : {"scenario", "method", "trials", "duration_s", "success_rate", "success_rate_ci95",
                        "collision_free_success_rate", "collision_free_success_rate_ci95", "control_rate_hz",
                        "decisions_per_s", "mean_action_rate", "fraction_at_bounds", "path_length", "time_to_goal_s",
                        "obstacle_free_success_rate", "obstacle_free_success_rate_ci95", "ground_contact_fraction"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_FALSE(j.contains("collision_free_rate")) << "renamed collision_free_success_rate";
  // 6/6: [6/(6+z^2), 1] = [6/9.841459, 1] = [0.609665, 1].
  ASSERT_EQ(j["success_rate_ci95"].size(), 2u);
  EXPECT_NEAR(j["success_rate_ci95"][0].get<double>(), 0.609665, 1e-6);
  EXPECT_DOUBLE_EQ(j["success_rate_ci95"][1].get<double>(), 1.0);
  EXPECT_EQ(j["collision_free_success_rate_ci95"], j["success_rate_ci95"]);
  EXPECT_DOUBLE_EQ(j["mean_action_rate"].get<double>(), r.mean_action_rate);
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
  EXPECT_DOUBLE_EQ(r.collision_free_success_rate, 1.0);
  EXPECT_FALSE(r.action_metrics) << "kinematic execution issues no velocity commands";
  EXPECT_TRUE(j["mean_action_rate"].is_null());
  EXPECT_TRUE(j["fraction_at_bounds"].is_null());
  opt.map = MapMode::kFull;
  opt.execution = PlanExecution::kLowLevel;
  EXPECT_EQ(planner_method_name(cfg, opt), "planner_full_100_ll");
}

TEST(Evaluate, PathEfficiencyOfAStraightRunOnEmpty) {
  const Config cfg = testing::paper_config();
  const Scenario sc = load_scenario(testing::repo_path("configs/scenarios/empty.yaml"));
  const EvalResult r = evaluate(cfg, sc, scripted(cfg), "scripted", 3, 0, 1);
  // Empty: the shortest route is the polyline through the waypoints (within the grid's reach of one cell).
  double straight = 0.0;
  Vec2 from = sc.start.position();
  for (const Vec2& w : sc.waypoints) straight += (w - from).norm(), from = w;
  EXPECT_NEAR(r.shortest_route_m, straight, cfg.planner.route.cell + 1e-9);
  // Every trial succeeds, so SPL is the mean of shortest / max(path, shortest), within (0, 1].
  double expected = 0.0;
  for (const RolloutResult& x : r.rollouts)
    expected += r.shortest_route_m / std::max(x.length_object, r.shortest_route_m);
  EXPECT_NEAR(r.spl, expected / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.spl_collision_free, r.spl);
  EXPECT_GT(r.agent_path_ratio, 0.9);
  const auto j = nlohmann::json::parse(eval_json(r));
  EXPECT_NEAR(j["path_efficiency"]["spl"].get<double>(), r.spl, 1e-12);
  EXPECT_EQ(j["route"], "none");
}

TEST(Evaluate, AGlobalRouteTakesTheScriptedControllerOutOfADeadEnd) {
  // A pocket open toward the start: straight at the goal, the controller pushes into its back wall.
  const char* pocket = R"(
name: pocket
duration_s: 60
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[10.0, 0.0]]
obstacles:
  - {x: 5.0, y: 0.0, size_x: 0.6, size_y: 7.0, height: 1.0}
  - {x: 3.2, y: 3.2, size_x: 4.2, size_y: 0.6, height: 1.0}
  - {x: 3.2, y: -3.2, size_x: 4.2, size_y: 0.6, height: 1.0}
)";
  const Config cfg = testing::paper_config();
  const Scenario sc = load_scenario_from_string(pocket, "pocket.yaml");
  const EvalResult local = evaluate(cfg, sc, scripted(cfg), "scripted", 2, 0, 1);
  EXPECT_DOUBLE_EQ(local.success_rate, 0.0);
  EXPECT_EQ(local.route, "none");
  const EvalResult routed =
      evaluate(cfg, sc, scripted(cfg), "scripted", 2, 0, 1, std::nullopt, global_route_guide(cfg, sc));
  EXPECT_DOUBLE_EQ(routed.success_rate, 1.0);
  EXPECT_EQ(routed.route, "global");
  EXPECT_GT(routed.route_plans, 10);  // re-planned about every second
  EXPECT_EQ(routed.route_failures, 0);
  EXPECT_GT(routed.shortest_route_m, 10.0);  // around the pocket
  EXPECT_GT(routed.spl, 0.5);
  // Without the map: the route over what the height map has read walks into the pocket until its walls are seen,
  // then out and around: the goal still, by a longer walk than the global route's.
  const EvalResult explored =
      evaluate(cfg, sc, scripted(cfg), "scripted", 2, 0, 1, std::nullopt, explored_route_guide(cfg, sc));
  EXPECT_DOUBLE_EQ(explored.success_rate, 1.0);
  EXPECT_EQ(explored.route, "explored");
  EXPECT_GT(explored.route_plans, 10);
  EXPECT_GT(explored.length_object.mean, routed.length_object.mean);
  EXPECT_THROW(make_route_guide("oracle", cfg, sc), UserError);
  // Through the deploy pipeline (its onboard sensing and 100 ms latency): the route is re-planned from the
  // pipeline's own object estimate and steers its waypoint command.
  const EvalResult deployed = evaluate(cfg, sc, scripted(cfg), "scripted", 2, 0, 1,
                                       DeployEvalOptions{Perception::kOnboard, 0.1}, global_route_guide(cfg, sc));
  EXPECT_DOUBLE_EQ(deployed.success_rate, 1.0);
  EXPECT_EQ(deployed.route, "global");
  EXPECT_GT(deployed.route_plans, 10);
  EXPECT_EQ(deployed.perception, "onboard");
}

}  // namespace
}  // namespace tandem
