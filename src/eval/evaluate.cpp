#include "eval/evaluate.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

#include "core/error.h"
#include "core/text.h"
#include "env/memory_budget.h"
#include "env/observation.h"
#include "env/vec_env.h"
#include "planner/route.h"

namespace tandem {

MeanStd mean_std(const std::vector<double>& v) {
  MeanStd m;
  m.n = static_cast<int>(v.size());
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= m.n;
  for (double x : v) m.std += (x - m.mean) * (x - m.mean);
  m.std = std::sqrt(m.std / m.n);
  return m;
}

ActionSmoothness action_smoothness(const std::vector<RolloutResult>& rollouts, double v_min, double v_max) {
  ActionSmoothness out;
  double rate_sum = 0.0;
  long at_bounds = 0;
  const auto applied = [&](float a) { return std::clamp(static_cast<double>(a), v_min, v_max); };
  for (const RolloutResult& r : rollouts) {
    // samples[0] is the start state (its action is the recorder's zero placeholder): actions are samples[1..].
    for (std::size_t k = 1; k < r.samples.size(); ++k) {
      for (int j = 0; j < 6; ++j) {
        const double a = applied(r.samples[k].action[j]);
        at_bounds += a >= v_max - kAtBoundTolerance || a <= v_min + kAtBoundTolerance;
        ++out.entries;
        if (k >= 2) {
          rate_sum += std::abs(a - applied(r.samples[k - 1].action[j]));
          ++out.rate_terms;
        }
      }
    }
  }
  if (out.rate_terms > 0) out.mean_action_rate = rate_sum / out.rate_terms;
  if (out.entries > 0) out.fraction_at_bounds = static_cast<double>(at_bounds) / out.entries;
  return out;
}

namespace {

/// Stores the command smoothness of r.rollouts under the action bounds of `cfg`.
void measure_actions(const Config& cfg, EvalResult& r) {
  const ActionSmoothness s = action_smoothness(r.rollouts, cfg.action.v_min, cfg.action.v_max);
  r.action_metrics = true;
  r.mean_action_rate = s.mean_action_rate;
  r.fraction_at_bounds = s.fraction_at_bounds;
}

/// Success and collision-free success rates with their intervals and the paper's lengths (over successes) of
/// finished trials.
EvalResult summarize(const Scenario& scenario, const std::string& method, std::vector<RolloutResult> results,
                     double shortest) {
  EvalResult r;
  r.scenario = scenario.name;
  r.method = method;
  r.trials = static_cast<int>(results.size());
  std::vector<double> l1, l2, lo, tg;
  int successes = 0, clean = 0, obstacle_free = 0;
  long steps = 0, ground_steps = 0;
  for (const RolloutResult& x : results) {
    steps += std::max<long>(0, static_cast<long>(x.samples.size()) - 1);
    ground_steps += x.ground_contact_steps;
    r.end_reasons.push_back(end_reason_name(x.reason));
    r.falls += x.reason == EndReason::kTilt || x.reason == EndReason::kHeight || x.reason == EndReason::kFall ? 1 : 0;
    r.simulated_s += x.time_s;
    if (!x.success) continue;
    ++successes;
    clean += x.collision_free;
    obstacle_free += x.obstacle_free;
    l1.push_back(x.length_agent1);
    l2.push_back(x.length_agent2);
    lo.push_back(x.length_object);
    tg.push_back(x.time_s);
  }
  r.success_rate = static_cast<double>(successes) / r.trials;
  r.collision_free_success_rate = static_cast<double>(clean) / r.trials;
  r.success_rate_ci95 = wilson_interval(successes, r.trials);
  r.collision_free_success_rate_ci95 = wilson_interval(clean, r.trials);
  r.obstacle_free_success_rate = static_cast<double>(obstacle_free) / r.trials;
  r.obstacle_free_success_rate_ci95 = wilson_interval(obstacle_free, r.trials);
  r.ground_contact_fraction = steps > 0 ? static_cast<double>(ground_steps) / steps : 0.0;
  r.length_agent1 = mean_std(l1);
  r.length_agent2 = mean_std(l2);
  r.length_object = mean_std(lo);
  r.time_to_goal = mean_std(tg);
  std::vector<double> spl, spl_cf, ratio, turn;
  for (const RolloutResult& x : results) {
    spl.push_back(spl_term(x.success, shortest, x.length_object));
    spl_cf.push_back(spl_term(x.success && x.collision_free, shortest, x.length_object));
    if (x.success && x.length_object > 0.0)
      ratio.push_back((x.length_agent1 + x.length_agent2) / (2.0 * x.length_object));
    if (x.success && x.time_s > 0.0) turn.push_back((x.turn_agent1 + x.turn_agent2) / (2.0 * x.time_s));
  }
  r.base_turn_rate = turn.empty() ? std::numeric_limits<double>::quiet_NaN() : mean_std(turn).mean;
  r.shortest_route_m = shortest;
  r.spl = mean_spl(spl);
  r.spl_collision_free = mean_spl(spl_cf);
  r.agent_path_ratio = ratio.empty() ? std::numeric_limits<double>::quiet_NaN() : mean_std(ratio).mean;
  r.rollouts = std::move(results);
  return r;
}

/// The equivariance check samples every this many decisions of every trial.
constexpr long kEquivarianceEvery = 10;

/// Mean |pi(o) - M_a pi(M_o o)| per action entry over the observations `obs`.
double equivariance_error(const Config& cfg, const BatchPolicy& policy, const std::vector<float>& obs) {
  const ObsLayout layout = ObsLayout::from_config(cfg.observation);
  const int d = layout.dim(), n = static_cast<int>(obs.size() / static_cast<std::size_t>(d));
  if (n == 0) return 0.0;
  const SignedPermutation M_o = mirror_observation_map(layout), M_a = mirror_action_map();
  std::vector<float> mirrored(obs.size()), a(static_cast<std::size_t>(n) * 6), a_m(a.size()), back(a.size());
  M_o.apply(obs.data(), mirrored.data(), n);
  policy(obs.data(), a.data(), n);
  policy(mirrored.data(), a_m.data(), n);
  M_a.apply(a_m.data(), back.data(), n);
  double sum = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += std::abs(a[i] - back[i]);
  return sum / static_cast<double>(a.size());
}

}  // namespace

EvalResult evaluate(const Config& cfg, const Scenario& scenario, const BatchPolicy& policy, const std::string& method,
                    int trials, std::uint64_t seed, int threads, const std::optional<DeployEvalOptions>& deploy,
                    const std::optional<RouteGuide>& route) {
  TANDEM_CHECK(trials >= 1, "evaluate needs at least one trial");
  const auto t0 = std::chrono::steady_clock::now();
  auto source = std::make_shared<const ScenarioSource>(cfg, scenario);
  const auto prototype = compile_world_model(source->world_spec(cfg));
  // The trials run in lockstep: every env and every recorded rollout is held at once.
  const double decisions = std::ceil(scenario.duration_s * cfg.sim.hl_rate_hz) + 1.0;
  const std::size_t per_trial =
      carry_env_bytes(cfg, prototype.get()) + static_cast<std::size_t>(decisions) * sizeof(RolloutSample);
  require_memory(per_trial * static_cast<std::size_t>(trials),
                 fmt::format("{} trials of {:g} s (--trials, duration_s)", trials, scenario.duration_s),
                 fmt::format("{:.0f} KiB per trial, its env and its recorded rollout", per_trial / 1024.0));
  std::vector<std::unique_ptr<CarryEnv>> envs;
  std::vector<RolloutRecorder> recorders;
  std::vector<std::unique_ptr<DeployedTrial>> deployed;
  std::vector<RolloutResult> results(trials);
  const int obs_dim = ObsLayout::from_config(cfg.observation).dim();
  std::vector<float> obs(static_cast<std::size_t>(trials) * obs_dim);
  for (int k = 0; k < trials; ++k) {
    envs.push_back(std::make_unique<CarryEnv>(cfg, source, prototype, k, seed));
    envs.back()->set_auto_reset(false);
    envs.back()->reset(obs.data() + static_cast<std::size_t>(k) * obs_dim);
    recorders.emplace_back(*envs.back());
    if (deploy) {
      deployed.push_back(std::make_unique<DeployedTrial>(cfg, source, deploy->perception, deploy->latency_s,
                                                         seed + static_cast<std::uint64_t>(k)));
      deployed.back()->reset(*envs.back());
    }
  }
  WorkerPool pool(threads);
  std::vector<int> active(trials);
  for (int k = 0; k < trials; ++k) active[k] = k;
  std::vector<float> batch_obs, batch_act, probe_obs;
  long decision = 0;
  // Route: the simulated time of each trial's last plan, and the plans' counts and wall-clock.
  std::vector<double> last_plan(static_cast<std::size_t>(trials), -std::numeric_limits<double>::infinity());
  std::vector<long> plans(static_cast<std::size_t>(trials), 0), failures(plans);
  std::vector<double> plan_s(static_cast<std::size_t>(trials), 0.0);
  if (route && route->begin) route->begin(trials);
  while (!active.empty()) {
    const int n = static_cast<int>(active.size());
    if (route) {
      pool.run(n, [&](int b, int e) {
        for (int j = b; j < e; ++j) {
          const int k = active[j];
          CarryEnv& env = *envs[k];
          if (!route->due(env.episode_time(), last_plan[k])) continue;
          last_plan[k] = env.episode_time();
          const auto p0 = std::chrono::steady_clock::now();
          // Deployed, the route starts where the pipeline estimates the object (the start pose before its first
          // decision: where the robots were put down) and aims at the pipeline's next waypoint.
          DeployedTrial* d = deploy ? deployed[k].get() : nullptr;
          const bool estimated = d && d->pipeline().diagnostics().decisions > 0;
          std::vector<Vec2> points = route->plan(k, estimated ? d->estimated_object() : env.world().object_pose(),
                                                 d ? d->next_waypoint() : env.next_waypoint());
          plan_s[k] += std::chrono::duration<double>(std::chrono::steady_clock::now() - p0).count();
          ++plans[k];
          failures[k] += points.empty();
          if (d)
            d->set_route(std::move(points), route->lookahead);
          else
            env.set_route(std::move(points), route->lookahead);
        }
      });
    }
    batch_obs.resize(static_cast<std::size_t>(n) * obs_dim);
    batch_act.resize(static_cast<std::size_t>(n) * 6);
    if (deploy) {
      pool.run(n, [&](int b, int e) {
        for (int j = b; j < e; ++j) deployed[active[j]]->observe(*envs[active[j]], batch_obs.data() + j * obs_dim);
      });
    } else {
      for (int j = 0; j < n; ++j)
        std::copy_n(obs.data() + static_cast<std::size_t>(active[j]) * obs_dim, obs_dim,
                    batch_obs.data() + j * obs_dim);
    }
    policy(batch_obs.data(), batch_act.data(), n);
    // Observations kept for the equivariance check after the trials (a stateful controller must not see
    // extra calls while it drives).
    if (decision % kEquivarianceEvery == 0) probe_obs.insert(probe_obs.end(), batch_obs.begin(), batch_obs.end());
    ++decision;
    std::vector<std::uint8_t> done(n, 0);
    pool.run(n, [&](int b, int e) {
      for (int j = b; j < e; ++j) {
        const int k = active[j];
        std::array<float, 6> a;
        if (deploy)
          a = deployed[k]->act(*envs[k], batch_act.data() + 6 * j);
        else
          std::copy_n(batch_act.data() + 6 * j, 6, a.begin());
        const StepResult r = envs[k]->step(a.data(), obs.data() + static_cast<std::size_t>(k) * obs_dim);
        recorders[k].record(*envs[k], r.reward);
        if (r.done()) {
          results[k] = recorders[k].finish(*envs[k], *envs[k]->take_finished_episode());
          done[j] = 1;
        }
      }
    });
    std::vector<int> still;
    for (int j = 0; j < n; ++j)
      if (!done[j]) still.push_back(active[j]);
    active.swap(still);
  }

  EvalResult r = summarize(scenario, method, std::move(results), scenario_shortest_route(cfg, scenario));
  measure_actions(cfg, r);
  r.equivariance_error = equivariance_error(cfg, policy, probe_obs);
  r.duration_s = scenario.duration_s;
  r.bar_length = source->world_spec(cfg).system.L;
  r.control_rate_hz = cfg.sim.hl_rate_hz;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (route) {
    r.route = route->name;
    double total_s = 0.0;
    for (int k = 0; k < trials; ++k) {
      r.route_plans += plans[k];
      r.route_failures += failures[k];
      total_s += plan_s[k];
    }
    r.route_plan_ms = r.route_plans > 0 ? 1000.0 * total_s / static_cast<double>(r.route_plans) : 0.0;
  }
  if (deploy) {
    r.perception = perception_name(deploy->perception);
    r.latency_ms = 1000.0 * deploy->latency_s;
    for (const auto& d : deployed) r.deploy.merge(d->stats());
  }
  return r;
}

namespace {

/// The footprint the route planner checks for `scenario`: its bar length, grown by planner.margin.
SystemGeometry route_geometry(const Config& cfg, const Scenario& scenario) {
  return SystemGeometry::from_config(cfg.system, scenario.bar_length.value_or(cfg.system.L), cfg.planner.margin);
}

/// The scenario waypoint a route starts toward: the env's path holds the start at index 0, so scenario waypoint
/// k is path index k + 1.
std::size_t first_scenario_waypoint(int next_waypoint) {
  return static_cast<std::size_t>(std::max(next_waypoint, 1) - 1);
}

/// What a guide hands the env: a found route's points after its first (the object's own pose), else none.
std::vector<Vec2> points_ahead(const Route& r) {
  if (!r.found) return {};
  return {r.points.begin() + 1, r.points.end()};
}

}  // namespace

RouteGuide global_route_guide(const Config& cfg, const Scenario& scenario) {
  const SystemGeometry g = route_geometry(cfg, scenario);
  RouteGuide guide;
  guide.replan_s = cfg.planner.route.replan_s;
  guide.lookahead = cfg.planner.route.lookahead;
  guide.name = "global";
  // One cost-to-go field over the static map, shared by every trial and re-plan (route_from is const and
  // thread-safe); none without waypoints, when every plan is empty.
  std::shared_ptr<const RouteField> field;
  if (!scenario.waypoints.empty())
    field = std::make_shared<const RouteField>(scenario.obstacles, g, scenario.start, scenario.waypoints,
                                               route_options(cfg.planner));
  guide.plan = [field, n = scenario.waypoints.size()](int, const SE2& object, int next_waypoint) -> std::vector<Vec2> {
    const std::size_t first = first_scenario_waypoint(next_waypoint);
    if (first >= n) return {};
    return points_ahead(field->route_from(object, static_cast<int>(first)));
  };
  return guide;
}

RouteGuide explored_route_guide(const Config& cfg, const Scenario& scenario) {
  RouteGuide guide;
  guide.replan_s = cfg.planner.route.replan_s;
  guide.lookahead = cfg.planner.route.lookahead;
  guide.name = "explored";
  /// One trial's map: which of the scenario's static boxes its height map has read.
  struct Known {
    std::vector<std::uint8_t> seen;
    std::vector<Box> boxes;
  };
  auto known = std::make_shared<std::vector<Known>>();
  const auto boxes = std::make_shared<const std::vector<Box>>(scenario.obstacles);
  guide.begin = [known, boxes](int trials) {
    known->assign(static_cast<std::size_t>(trials), Known{std::vector<std::uint8_t>(boxes->size(), 0), {}});
  };
  const ObsLayout layout = ObsLayout::from_config(cfg.observation);
  // A box farther than this from the object cannot hold a height-map point: half the map's diagonal.
  const double reach = 0.5 * std::hypot((layout.nx - 1) * layout.h_res, (layout.ny - 1) * layout.h_res);
  guide.plan = [known, boxes, layout, reach, g = route_geometry(cfg, scenario), o = route_options(cfg.planner),
                waypoints = scenario.waypoints](int trial, const SE2& object, int next_waypoint) -> std::vector<Vec2> {
    Known& k = (*known)[static_cast<std::size_t>(trial)];
    for (std::size_t b = 0; b < boxes->size(); ++b) {
      const Box& box = (*boxes)[b];
      if (k.seen[b] || box.distance(object.position()) > reach) continue;
      for (int i = 0; i < layout.nx && !k.seen[b]; ++i)
        for (int j = 0; j < layout.ny && !k.seen[b]; ++j)
          if (box.contains(object.position() + rotate(layout.point_in_obj(i, j), object.yaw))) k.seen[b] = 1;
      if (k.seen[b]) k.boxes.push_back(box);
    }
    const std::size_t first = first_scenario_waypoint(next_waypoint);
    if (first >= waypoints.size()) return {};
    return points_ahead(
        plan_route(k.boxes, g, object, {waypoints.begin() + static_cast<long>(first), waypoints.end()}, o));
  };
  return guide;
}

RouteGuide make_route_guide(const std::string& name, const Config& cfg, const Scenario& scenario) {
  if (name == "global") return global_route_guide(cfg, scenario);
  if (name == "explored") return explored_route_guide(cfg, scenario);
  throw UserError(fmt::format("route '{}' is not global or explored", name));
}

double scenario_shortest_route(const Config& cfg, const Scenario& scenario) {
  return shortest_route_length(scenario.obstacles, route_geometry(cfg, scenario), scenario.start, scenario.waypoints,
                               route_options(cfg.planner));
}

std::string planner_method_name(const Config& cfg, const PlannerTrialOptions& opt) {
  const int n = opt.n_samples > 0 ? opt.n_samples : cfg.planner.n_samples;
  return std::string("planner_") + map_mode_name(opt.map) + "_" + std::to_string(n) +
         (opt.execution == PlanExecution::kLowLevel ? "_ll" : "");
}

EvalResult evaluate_planner(const Config& cfg, const Scenario& scenario, const PlannerTrialOptions& opt, int trials,
                            std::uint64_t seed) {
  TANDEM_CHECK(trials >= 1, "evaluate_planner needs at least one trial");
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<RolloutResult> results;
  int plans = 0;
  double plan_s = 0.0;
  for (int k = 0; k < trials; ++k) {
    PlannerTrial t = run_planner_trial(cfg, scenario, opt, seed, k);
    plans += t.plans;
    plan_s += t.plan_wall_s;
    results.push_back(std::move(t.rollout));
  }
  EvalResult r =
      summarize(scenario, planner_method_name(cfg, opt), std::move(results), scenario_shortest_route(cfg, scenario));
  if (opt.execution == PlanExecution::kLowLevel) measure_actions(cfg, r);  // kinematic trials issue no commands
  r.duration_s = opt.execution == PlanExecution::kLowLevel ? cfg.planner.max_duration_s : 0.0;
  r.bar_length = scenario.bar_length.value_or(cfg.system.L);
  r.control_rate_hz = opt.execution == PlanExecution::kLowLevel ? cfg.sim.hl_rate_hz : 0.0;
  r.plans = plans;
  r.frequency_hz = plan_s > 0.0 ? plans / plan_s : 0.0;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

double measure_decision_rate(const Config& cfg, const Scenario& scenario, const BatchPolicy& policy, int repeats) {
  auto source = std::make_shared<const ScenarioSource>(cfg, scenario);
  CarryEnv env(cfg, source, compile_world_model(source->world_spec(cfg)), 0, 0);
  std::vector<float> obs(env.obs_dim());
  std::array<float, 6> a{};
  env.reset(obs.data());
  for (int k = 0; k < 20; ++k) {
    env.observe(obs.data());
    policy(obs.data(), a.data(), 1);
  }
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < repeats; ++k) {
    env.observe(obs.data());
    policy(obs.data(), a.data(), 1);
  }
  return repeats / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::ordered_json eval_result_json(const EvalResult& r) {
  using json = nlohmann::ordered_json;
  auto ms = [](const MeanStd& m) { return json{{"mean", m.mean}, {"std", m.std}, {"n", m.n}}; };
  auto ci = [](const WilsonInterval& w) { return json::array({w.lo, w.hi}); };
  // null where the method issues no velocity commands (kinematic planner trials).
  auto action = [&](double v) { return r.action_metrics ? json(v) : json(nullptr); };
  json j{{"scenario", r.scenario},
         {"method", r.method},
         {"trials", r.trials},
         {"duration_s", r.duration_s},
         {"bar_length", r.bar_length},
         {"success_rate", r.success_rate},
         {"success_rate_ci95", ci(r.success_rate_ci95)},
         {"collision_free_success_rate", r.collision_free_success_rate},
         {"collision_free_success_rate_ci95", ci(r.collision_free_success_rate_ci95)},
         {"control_rate_hz", r.control_rate_hz},
         {"decisions_per_s", r.decisions_per_s},
         {"mean_action_rate", action(r.mean_action_rate)},
         {"fraction_at_bounds", action(r.fraction_at_bounds)},
         {"equivariance_error",
          r.plans > 0 ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.equivariance_error)}};
  if (r.plans > 0) {
    j["frequency_hz"] = r.frequency_hz;
    j["plans"] = r.plans;
  }
  j["path_length"] = {
      {"agent1", ms(r.length_agent1)}, {"agent2", ms(r.length_agent2)}, {"object", ms(r.length_object)}};
  j["time_to_goal_s"] = ms(r.time_to_goal);
  const auto number = [](double v) { return std::isfinite(v) ? json(v) : json(nullptr); };  // NaN: null
  j["path_efficiency"] = {{"shortest_route_m", number(r.shortest_route_m)},
                          {"spl", number(r.spl)},
                          {"spl_collision_free", number(r.spl_collision_free)},
                          {"agent_path_ratio", number(r.agent_path_ratio)},
                          {"base_turn_rate_rad_s", number(r.base_turn_rate)}};
  j["end_reasons"] = r.end_reasons;
  j["falls"] = r.falls;
  j["simulated_s"] = r.simulated_s;
  j["obstacle_free_success_rate"] = r.obstacle_free_success_rate;
  j["obstacle_free_success_rate_ci95"] = ci(r.obstacle_free_success_rate_ci95);
  j["ground_contact_fraction"] = r.ground_contact_fraction;
  j["wall_s"] = r.wall_s;
  j["perception"] = r.perception;
  j["latency_ms"] = r.latency_ms;
  j["route"] = r.route;
  if (r.route != "none")
    j["route_plans"] = {{"plans", r.route_plans}, {"failures", r.route_failures}, {"mean_ms", r.route_plan_ms}};
  if (r.perception != "env") {
    const DeployStats& d = r.deploy;
    const auto mean = [](double sum, long n) { return n > 0 ? sum / static_cast<double>(n) : 0.0; };
    j["deploy"] = {
        {"object_position_error_m", {{"mean", mean(d.sum_position_error, d.estimates)}, {"max", d.max_position_error}}},
        {"object_yaw_error_rad", {{"mean", mean(d.sum_yaw_error, d.estimates)}, {"max", d.max_yaw_error}}},
        {"submap_cells_within_0p1m", mean(static_cast<double>(d.cells_within), d.cells)},
        {"submap_unknown_fraction", mean(static_cast<double>(d.unknown_cells), d.cells)},
        {"decisions", d.decisions},
        {"watchdog_stops", d.stopped},
        {"oldest_input_age_s", {{"mean", mean(d.sum_max_age, d.decisions)}, {"max", d.max_age}}}};
  }
  return j;
}

std::string eval_json(const EvalResult& r) { return json_text(eval_result_json(r), 2); }

}  // namespace tandem
