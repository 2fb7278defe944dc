#include "planner_verbs.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "cli_util.h"
#include "core/error.h"
#include "core/stats.h"
#include "core/text.h"
#include "eval/evaluate.h"
#include "report/report.h"
#include "viz/figures.h"

namespace tandem::cli {
namespace {

using json = nlohmann::ordered_json;

constexpr double kBenchStandOff = 1.5;  ///< [m] the benchmark plan starts this far short of Boxes' waypoint 1

void print_eval(const EvalResult& r) {
  std::printf("%s on '%s' (%d trials): success %.1f%%, collision-free %.1f%%\n", r.method.c_str(), r.scenario.c_str(),
              r.trials, 100.0 * r.success_rate, 100.0 * r.collision_free_success_rate);
  std::printf("  path length over %d successes: agent1 %.2f +- %.2f, agent2 %.2f +- %.2f, object %.2f +- %.2f m\n",
              r.length_object.n, r.length_agent1.mean, r.length_agent1.std, r.length_agent2.mean, r.length_agent2.std,
              r.length_object.mean, r.length_object.std);
  std::printf("  time to goal %.2f +- %.2f s; %d plans at %.2f plans/s (one core); %.1f s wall\n", r.time_to_goal.mean,
              r.time_to_goal.std, r.plans, r.frequency_hz, r.wall_s);
}

}  // namespace

PlannerTrialOptions PlannerFlags::options() const {
  PlannerTrialOptions o;
  o.map = parse_map_mode(map);
  o.execution = parse_plan_execution(execution);
  if (samples < 0) throw UserError(fmt::format("--samples must be >= 1, got {}", samples));
  o.n_samples = samples;
  return o;
}

int run_plan(const std::string& config_path, const std::string& scenario_path, const PlannerFlags& flags,
             std::uint64_t seed, const std::string& out_dir) {
  const Config cfg = load_cli_config(config_path);
  const Scenario sc = load_scenario(scenario_path);
  const PlannerTrialOptions opt = flags.options();
  const PlannerTrial t = run_planner_trial(cfg, sc, opt, seed, 0);
  const double L = sc.bar_length.value_or(cfg.system.L);
  const RolloutResult& r = t.rollout;
  std::printf("%s on '%s' (%s execution, seed %llu): %s after %d plans (%.2f plans/s), success %s, collision-free %s\n",
              planner_method_name(cfg, opt).c_str(), sc.name.c_str(), plan_execution_name(opt.execution),
              static_cast<unsigned long long>(seed), t.end.c_str(), t.plans,
              t.plan_wall_s > 0 ? t.plans / t.plan_wall_s : 0.0, r.success ? "yes" : "no",
              r.collision_free ? "yes" : "no");
  std::printf(
      "  path lengths: agent1 %.2f, agent2 %.2f, object %.2f m; time %.1f s; first roadmap %zu vertices, %zu edges\n",
      r.length_agent1, r.length_agent2, r.length_object, r.time_s, t.first_roadmap.vertices.size(),
      t.first_roadmap.edges.size());

  Trajectory traj = to_trajectory(r, L, cfg.system.base_length, cfg.system.base_width);
  for (const SystemConfiguration& v : t.first_roadmap.vertices) traj.roadmap_vertices.push_back(v.object.position());
  for (const auto& [a, b] : t.first_roadmap.edges)
    traj.roadmap_edges.emplace_back(t.first_roadmap.vertices[a].object.position(),
                                    t.first_roadmap.vertices[b].object.position());
  for (const SystemConfiguration& q : t.first_path) traj.planned_path.push_back(q.object.position());
  const std::string title = fmt::format("{} ({}): {}, {} plans", planner_method_name(cfg, opt),
                                        plan_execution_name(opt.execution), t.end, t.plans);
  json j = {
      {"scenario", sc.name},
      {"method", planner_method_name(cfg, opt)},
      {"execution", plan_execution_name(opt.execution)},
      {"seed", seed},
      {"end", t.end},
      {"success", r.success},
      {"collision_free", r.collision_free},
      {"plans", t.plans},
      {"plan_wall_s", t.plan_wall_s},
      {"time_s", r.time_s},
      {"path_length", {{"agent1", r.length_agent1}, {"agent2", r.length_agent2}, {"object", r.length_object}}},
      {"first_roadmap", {{"vertices", t.first_roadmap.vertices.size()}, {"edges", t.first_roadmap.edges.size()}}}};
  const std::string json_out = json_text(j, 2) + "\n";
  // Every check has passed and the JSON is made: only now is --out touched, and undone if a write fails.
  OutputScope out(out_dir);
  for (const char* ext : {"png", "svg"})
    draw_trajectory_comparison(out.file(fmt::format("plan.{}", ext)).string(), sc, {{title, traj}}, 5.0);
  write_text(out.file("plan.json"), json_out);
  out.commit();
  std::printf("wrote %s/plan.png, plan.svg, plan.json\n", out_dir.c_str());
  return 0;
}

int run_eval_planner(const std::string& config_path, const std::string& scenario_path, const PlannerFlags& flags,
                     int trials, std::uint64_t seed, const std::string& json_out) {
  const Config cfg = load_cli_config(config_path);
  const Scenario sc = load_scenario(scenario_path);
  const PlannerTrialOptions opt = flags.options();
  std::fprintf(stderr, "eval %s (%s execution) on '%s': %d trials...\n", planner_method_name(cfg, opt).c_str(),
               plan_execution_name(opt.execution), sc.name.c_str(), trials);
  const EvalResult r = evaluate_planner(cfg, sc, opt, trials, seed);
  print_eval(r);
  emit_json(eval_json(r), json_out);
  return 0;
}

int run_bench_planner(const std::string& config_path, int samples, int repeats, const std::string& json_out) {
  const Config cfg = load_cli_config(config_path);
  if (samples < 1) throw UserError(fmt::format("--samples must be >= 1, got {}", samples));
  if (repeats < 1) throw UserError(fmt::format("--repeats must be >= 1, got {}", repeats));
  const Scenario sc = load_scenario(resolve_input("configs/scenarios/boxes.yaml"));
  const double H = cfg.observation.H, W = cfg.observation.W;
  const SystemGeometry g = SystemGeometry::from_config(cfg.system, cfg.system.L, cfg.planner.margin);
  // A local plan of a Boxes trial in front of the first corridor (object 1.5 m short of waypoint 1, both
  // corridor boxes in view), toward waypoint 1.
  const SE2 from{sc.waypoints.front().x() - kBenchStandOff, sc.waypoints.front().y(), 0.0};
  PlanRequest req;
  req.start = {from, 0.0, 0.0};
  req.target = sc.waypoints.front();
  req.goal_radius = cfg.paths.R_wp;
  req.region = height_map_area(from, H, W);
  req.obstacles = crop_to_height_map(sc.obstacles, from, H, W);
  req.best_effort = true;
  std::vector<double> ours, bare;
  int reached = 0;
  for (int k = 0; k < repeats; ++k) {  // interleaved, so drifts of a noisy machine hit both alike
    ConfigurationPlanner planner(cfg.planner, g, samples, static_cast<std::uint64_t>(k));
    const Plan p = planner.plan(req);
    ours.push_back(p.plan_s);
    reached += p.status != PlanStatus::kNoPath;
    bare.push_back(time_bare_prm(cfg.planner, req.region, samples));
  }
  const double ours_s = median(ours), bare_s = median(bare);
  std::printf(
      "planner, %d configurations, k = %d, %d interpolation steps, Boxes local map before the corridor (%zu boxes), "
      "median of %d, one thread\n",
      samples, cfg.planner.k_neighbors, cfg.planner.interpolation_steps, req.obstacles.size(), repeats);
  std::printf("  %-50s %9.2f ms  (%.1f plans/s, target >= 1)\n", "one plan (roadmap + query + densify)", 1e3 * ours_s,
              1.0 / ours_s);
  std::printf("  %-50s %9.2f ms\n", "bare OMPL PRM, same size, every state valid", 1e3 * bare_s);
  std::printf("  %-50s %9.2f x\n", "ratio", ours_s / bare_s);
  std::printf("  plans that moved toward the waypoint: %d of %d\n", reached, repeats);
  const json j = {{"samples", samples},
                  {"repeats", repeats},
                  {"plan_ms", 1e3 * ours_s},
                  {"plans_per_s", 1.0 / ours_s},
                  {"bare_prm_ms", 1e3 * bare_s},
                  {"ratio", ours_s / bare_s},
                  {"plans_with_progress", reached}};
  emit_json(json_text(j, 2), json_out);
  return 0;
}

}  // namespace tandem::cli
