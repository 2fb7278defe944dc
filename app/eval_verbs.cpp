#include "eval_verbs.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "config/config.h"
#include "core/text.h"
#include "env/episode_source.h"
#include "env/rollout.h"
#include "eval/evaluate.h"
#include "planner_verbs.h"
#include "render/replay.h"
#include "scenarios/scenario.h"
#include "viz/figures.h"

namespace tandem::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json pose_json(const SE2& p) { return {p.x, p.y, p.yaw}; }

/// trajectory.csv: one row per high-level step (see docs/cli.md, `tandem rollout`).
std::string trajectory_csv(const RolloutResult& r) {
  std::string text =
      "t,obj_x,obj_y,obj_yaw,base1_x,base1_y,base1_yaw,base2_x,base2_y,base2_yaw,"
      "a1_vx,a1_vy,a1_wz,a2_vx,a2_vy,a2_wz,reward,d_min_base1,d_min_base2,d_min_obj,"
      "f_base1,f_base2,f_bar,f_bar_joint,next_waypoint\n";
  for (const RolloutSample& s : r.samples) {
    text += fmt::format("{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}", s.t, s.object.x,
                        s.object.y, s.object.yaw, s.base1.x, s.base1.y, s.base1.yaw, s.base2.x, s.base2.y, s.base2.yaw);
    for (float a : s.action) text += fmt::format(",{:.4f}", a);
    text += fmt::format(",{:.5f},{:.4f},{:.4f},{:.4f},{:.2f},{:.2f},{:.2f},{:.2f},{}\n", s.reward, s.d_min[0],
                        s.d_min[1], s.d_min[2], s.contact_force[0], s.contact_force[1], s.contact_force[2], s.bar_force,
                        s.next_waypoint);
  }
  return text;
}

/// The rollout's poses as the figures draw them, with bar length `L`.
Trajectory rollout_trajectory(const Config& cfg, const RolloutResult& r, double L) {
  Trajectory traj;
  traj.bar_length = L;
  traj.base_length = cfg.system.base_length;
  traj.base_width = cfg.system.base_width;
  for (const RolloutSample& s : r.samples) traj.samples.push_back({s.t, s.object, s.base1, s.base2});
  return traj;
}

/// trajectory.json: the rollout's metrics, per-term reward sums and samples.
json trajectory_json(const Scenario& sc, const std::string& method, std::uint64_t seed, const RolloutResult& r,
                     double wall) {
  json terms = json::object();
  for (std::size_t k = 0; k < r.term_names.size(); ++k) terms[r.term_names[k]] = r.term_sums[k];
  json samples = json::array();
  for (const RolloutSample& s : r.samples)
    samples.push_back({{"t", s.t},
                       {"object", pose_json(s.object)},
                       {"base1", pose_json(s.base1)},
                       {"base2", pose_json(s.base2)},
                       {"action", s.action},
                       {"reward", s.reward}});
  return {{"scenario", sc.name},
          {"method", method},
          {"seed", seed},
          {"duration_s", sc.duration_s},
          {"success", r.success},
          {"collision_free", r.collision_free},
          {"end", end_reason_name(r.reason)},
          {"time_s", r.time_s},
          {"wall_s", wall},
          {"path_length", {{"agent1", r.length_agent1}, {"agent2", r.length_agent2}, {"object", r.length_object}}},
          {"return", r.episode_return},
          {"term_sums", terms},
          {"samples", samples}};
}

void print_rollout(const Scenario& sc, const std::string& method, std::uint64_t seed, const RolloutResult& r,
                   double wall) {
  std::printf("rollout of '%s' with %s (seed %llu)\n", sc.name.c_str(), method.c_str(),
              static_cast<unsigned long long>(seed));
  std::printf("  end %-14s success %-5s collision-free %-5s time %.2f s (simulated in %.3f s wall)\n",
              end_reason_name(r.reason), r.success ? "yes" : "no", r.collision_free ? "yes" : "no", r.time_s, wall);
  std::printf("  path length: agent1 %.2f m, agent2 %.2f m, object %.2f m; return %.3f\n", r.length_agent1,
              r.length_agent2, r.length_object, r.episode_return);
  std::printf("  %-26s %10s\n", "reward term", "episode sum");
  for (std::size_t k = 0; k < r.term_names.size(); ++k)
    std::printf("  %-26s %10.4f\n", r.term_names[k].c_str(), r.term_sums[k]);
}

struct RolloutFlags {
  std::string scenario, out = "out/rollout";
  std::uint64_t seed = 0;
  double duration = 0.0, snapshot_s = 5.0;
  std::string method = "scripted", policy, route = "none";
};

/// How long the planner may sample, as --samples states it.
constexpr const char* kPlanBudgetHelp =
    "a plan samples (roadmap, goal milestones, shortcuts) for at most planner.plan_timeout_s, short of the count if "
    "need be, and a trial makes at most planner.max_plans plans within planner.trial_plan_budget_s";

/// The most footprints a rollout figure draws (--snapshot-every is checked against the rollout's duration).
constexpr double kMaxFootprints = 1000;

int run_rollout_verb(const std::string& config_path, const RolloutFlags& f) {
  const Config cfg = load_cli_config(config_path);
  Scenario sc = load_scenario(f.scenario);
  if (f.duration > 0.0) sc.duration_s = f.duration;
  if (sc.duration_s / f.snapshot_s > kMaxFootprints)
    throw UserError(fmt::format(
        "--snapshot-every {:g} draws {:.3g} footprints over the {:g} s rollout, more than the "
        "{:g} a figure holds: give at least {:g} s",
        f.snapshot_s, sc.duration_s / f.snapshot_s, sc.duration_s, kMaxFootprints, sc.duration_s / kMaxFootprints));
  auto source = std::make_shared<const ScenarioSource>(cfg, sc);
  const double L = source->bar_length() > 0.0 ? source->bar_length() : cfg.system.L;
  const LoadedPolicy policy = load_policy(cfg, f.method, f.policy, L);
  const auto t0 = std::chrono::steady_clock::now();
  const RolloutResult r =
      rollout_with(cfg, source, policy, f.seed,
                   f.route == "none" ? std::nullopt : std::optional<RouteGuide>(make_route_guide(f.route, cfg, sc)));
  const double wall = since(t0);

  // Every output is made in memory first: a failure (an unwritable directory, text that is no JSON) leaves
  // --out as it was.
  const std::string csv_text = trajectory_csv(r);
  const std::string json_out = json_text(trajectory_json(sc, f.method, f.seed, r, wall), 1) + "\n";
  const Replay replay = make_replay(cfg, *source, sc.waypoints, r, sc.name, f.method);
  const Trajectory traj = rollout_trajectory(cfg, r, L);
  const std::string controller =
      fmt::format("{}{}, seed {}, {}{}", f.method, f.policy.empty() ? "" : " " + fs::path(f.policy).filename().string(),
                  f.seed, r.success ? "goal" : end_reason_name(r.reason),
                  r.success ? (r.collision_free ? ", collision-free" : ", with contact") : "");

  OutputScope out(f.out);
  const fs::path csv = out.file("trajectory.csv"), jp = out.file("trajectory.json");
  const fs::path png = out.file("rollout.png"), svg = out.file("rollout.svg");
  write_text(csv, csv_text);
  draw_rollout_figure(png.string(), sc, traj, f.snapshot_s, controller);
  draw_rollout_figure(svg.string(), sc, traj, f.snapshot_s, controller);
  write_text(jp, json_out);
  out.file("replay.json");
  out.file("world.xml");
  write_replay(f.out, replay);  // for `tandem render --replay`
  out.commit();

  print_rollout(sc, f.method, f.seed, r, wall);
  std::printf("wrote %s, %s, %s, %s and replay.json, world.xml (tandem render --replay %s)\n", csv.c_str(), jp.c_str(),
              png.c_str(), svg.c_str(), f.out.c_str());
  return 0;
}

struct EvalFlags {
  std::string method = "ppo", policy, scenario, json_out, perception, route = "none";
  double latency_ms = -1.0;  ///< --latency-ms; negative: deploy.sensing.latency_s
  int trials = 100;
  double duration = 0.0, bar_length = 0.0;
  std::uint64_t seed = 0;
  PlannerFlags planner;
  CLI::Option* trials_option = nullptr;  ///< --trials, to tell a given count from the default
};

int run_eval(const std::string& config_path, const EvalFlags& f) {
  const Config cfg = load_cli_config(config_path);
  FILE* human = f.json_out == "-" ? stderr : stdout;  // JSON on stdout stays parseable
  Scenario sc = load_scenario(f.scenario);
  if (f.duration > 0.0) sc.duration_s = f.duration;
  if (f.bar_length > 0.0) sc.bar_length = f.bar_length;
  const LoadedPolicy policy = load_policy(cfg, f.method, f.policy, sc.bar_length.value_or(cfg.system.L));
  std::fprintf(stderr, "eval %s on '%s': %d trials of %.0f s...\n", f.method.c_str(), sc.name.c_str(), f.trials,
               sc.duration_s);
  std::optional<DeployEvalOptions> deploy;
  if (!f.perception.empty())
    deploy = DeployEvalOptions{parse_perception(f.perception),
                               f.latency_ms >= 0.0 ? 1e-3 * f.latency_ms : cfg.deploy.sensing.latency_s};
  EvalResult r =
      evaluate(cfg, sc, policy.fn, f.method, f.trials, f.seed, cfg.num_threads, deploy,
               f.route == "none" ? std::nullopt : std::optional<RouteGuide>(make_route_guide(f.route, cfg, sc)));
  r.decisions_per_s = measure_decision_rate(cfg, sc, policy.fn, 2000);
  std::fprintf(human,
               "%s on '%s' (%d trials, %.0f s, L = %.2f m): success %.1f%% [%.1f, %.1f], collision-free success "
               "%.1f%% [%.1f, %.1f] (95 %% Wilson)\n",
               f.method.c_str(), sc.name.c_str(), r.trials, r.duration_s, r.bar_length, 100.0 * r.success_rate,
               100.0 * r.success_rate_ci95.lo, 100.0 * r.success_rate_ci95.hi, 100.0 * r.collision_free_success_rate,
               100.0 * r.collision_free_success_rate_ci95.lo, 100.0 * r.collision_free_success_rate_ci95.hi);
  std::fprintf(human,
               "  commands: mean |a_t - a_t-1| %.4f per step and entry, %.1f%% of entries at the bounds; "
               "mirror equivariance error %.4f per entry\n",
               r.mean_action_rate, 100.0 * r.fraction_at_bounds, r.equivariance_error);
  std::fprintf(human,
               "  path length over %d successes: agent1 %.2f +- %.2f, agent2 %.2f +- %.2f, object %.2f +- %.2f m\n",
               r.length_object.n, r.length_agent1.mean, r.length_agent1.std, r.length_agent2.mean, r.length_agent2.std,
               r.length_object.mean, r.length_object.std);
  std::fprintf(human, "  time to goal %.2f +- %.2f s; control %.0f Hz; %.0f decisions/s on one core; %.1f s wall\n",
               r.time_to_goal.mean, r.time_to_goal.std, r.control_rate_hz, r.decisions_per_s, r.wall_s);
  // The walk and the turn rate are means over successes: none reads "--", not nan.
  const auto over_successes = [](double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : std::string("--"); };
  std::fprintf(human,
               "  path efficiency: shortest route %.2f m, SPL %.3f, collision-free SPL %.3f; agents walk %sx the "
               "object's path, their bases turn %s rad/s\n",
               r.shortest_route_m, r.spl, r.spl_collision_free, over_successes(r.agent_path_ratio).c_str(),
               over_successes(r.base_turn_rate).c_str());
  if (r.falls > 0 || cfg.locomotion.model == LocomotionFidelity::kFullBody)
    std::fprintf(human, "  falls: %d in %.0f simulated seconds (%.2f per 1,000 s)\n", r.falls, r.simulated_s,
                 r.simulated_s > 0.0 ? 1000.0 * r.falls / r.simulated_s : 0.0);
  if (r.route != "none")
    std::fprintf(human, "  route %s: %ld re-plans (%ld found none), %.1f ms each\n", r.route.c_str(), r.route_plans,
                 r.route_failures, r.route_plan_ms);
  if (deploy) {
    const DeployStats& d = r.deploy;
    std::fprintf(human,
                 "  deploy pipeline, %s perception, %.0f ms latency: object position error %.3f m mean (max %.3f), "
                 "yaw %.4f rad (max %.4f); %.1f%% of submap cells within %.1f m of the true map; %ld of %ld "
                 "decisions stopped by the watchdog\n",
                 r.perception.c_str(), r.latency_ms, d.estimates ? d.sum_position_error / d.estimates : 0.0,
                 d.max_position_error, d.estimates ? d.sum_yaw_error / d.estimates : 0.0, d.max_yaw_error,
                 d.cells ? 100.0 * d.cells_within / d.cells : 0.0, kMapTolerance, d.stopped, d.decisions);
  }
  emit_json(eval_json(r), f.json_out);
  return 0;
}

}  // namespace

void add_rollout_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* rollout = app.add_subcommand("rollout", "run the scripted controller on a scenario, record and draw it");
  auto f = std::make_shared<RolloutFlags>();
  rollout->add_option("--scenario", f->scenario, "scenario file")->transform(input_file())->required();
  rollout->add_option("--method", f->method, "scripted, ppo or mappo")
      ->check(CLI::IsMember({"ppo", "mappo", "scripted"}));
  rollout->add_option("--policy", f->policy, "checkpoint (.pt) for --method ppo or mappo")->transform(input_file());
  rollout->add_option("--out", f->out, "output directory");
  rollout->add_option("--seed", f->seed, "trial seed (start jitter, noise)")->check(seed_range());
  rollout->add_option("--duration", f->duration, "override the scenario's duration [s]")
      ->check(in_range(kMinScenarioDuration, kMaxScenarioDuration));
  rollout
      ->add_option(
          "--snapshot-every", f->snapshot_s,
          fmt::format("footprint drawn every this many seconds (at most {:g} footprints per rollout)", kMaxFootprints))
      ->check(above(0, 3600));
  rollout
      ->add_option("--route", f->route,
                   "none, global or explored: the route above the policy, as `eval --route` runs it (its trial "
                   "--seed is this rollout)")
      ->check(CLI::IsMember({"none", "global", "explored"}));
  verbs.add(rollout, [&inv, f] { return run_rollout_verb(inv.config, *f); });
}

void add_eval_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* eval = app.add_subcommand(
      "eval",
      "evaluate a policy on a scenario over seeded trials. SR: the goal reached within the scenario's time. "
      "Collision-free SR: the goal reached and, at no physics step of the trial, a summed contact force above "
      "rewards.contact_threshold (1 N in configs/paper.yaml) on base 1, base 2 (each with its legs) or the bar from a "
      "box or the floor (feet on the floor do not count); planners: no footprint overlap with a box along the path "
      "(docs/evaluation.md)");
  auto f = std::make_shared<EvalFlags>();
  eval->add_option("--method", f->method, "ppo, mappo, scripted or planner")
      ->check(CLI::IsMember({"ppo", "mappo", "scripted", "planner"}));
  eval->add_option("--samples", f->planner.samples,
                   "planner: roadmap configurations (default planner.n_samples); " + std::string(kPlanBudgetHelp))
      ->check(in_range(1, 1000000));
  eval->add_option("--map", f->planner.map, "planner: local (height-map area) or full map knowledge")
      ->check(CLI::IsMember({"local", "full"}));
  eval->add_option("--execution", f->planner.execution, "planner: kinematic (the paper's) or low_level")
      ->check(CLI::IsMember({"kinematic", "low_level"}));
  eval->add_option("--policy", f->policy, "checkpoint (.pt) for --method ppo or mappo")->transform(input_file());
  eval->add_option("--scenario", f->scenario, "scenario file")->transform(input_file())->required();
  f->trials_option = eval->add_option("--trials", f->trials, "trials (planner: 10 unless given, as in the paper)")
                         ->check(in_range(1, 100000));
  eval->add_option("--duration", f->duration, "override the scenario's duration [s]")
      ->check(in_range(kMinScenarioDuration, kMaxScenarioDuration));
  eval->add_option("--bar-length", f->bar_length, "override the bar length [m]")
      ->check(in_range(kMinBarLength, kMaxBarLength));
  eval->add_option("--seed", f->seed, "seed of trial 0 (trial k uses seed + k)")->check(seed_range());
  auto* perception =
      eval->add_option("--perception", f->perception,
                       "run through the deploy pipeline (src/deploy): onboard (simulated sensors) or privileged "
                       "(exact poses and map); default: the env's own observation")
          ->check(CLI::IsMember({"onboard", "privileged"}));
  eval->add_option("--latency-ms", f->latency_ms,
                   "--perception: end-to-end input latency [ms] (default "
                   "deploy.sensing.latency_s)")
      ->check(in_range(0, 2000))
      ->needs(perception);
  eval->add_option("--route", f->route,
                   "ppo, mappo, scripted: none (the paper's local policy), global (a route over the scenario's map, "
                   "re-planned every planner.route.replan_s, gives the policy its waypoints; with --perception from "
                   "the pipeline's own object estimate) or explored (the same over only the boxes the trial's height "
                   "map has read so far: no map beforehand)")
      ->check(CLI::IsMember({"none", "global", "explored"}));
  add_json_option(eval, f->json_out);
  verbs.add(eval, [&inv, f] {
    if (f->method == "planner" && f->route != "none")
      throw UserError("--route guides a policy; the planner plans itself");
    if (f->method == "planner" && !f->perception.empty())
      throw UserError("--perception runs a policy through the deploy pipeline; the planner has none");
    if (f->method == "planner")
      return run_eval_planner(inv.config, f->scenario, f->planner, f->trials_option->count() > 0 ? f->trials : 10,
                              f->seed, f->json_out);
    return run_eval(inv.config, *f);
  });
}

void add_plan_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* plan = app.add_subcommand("plan", "one trial of the configuration planner; draws its roadmap and path");
  struct Flags {
    std::string scenario, out = "out/plan";
    std::uint64_t seed = 0;
    PlannerFlags planner;
  };
  auto f = std::make_shared<Flags>();
  plan->add_option("--scenario", f->scenario, "scenario file")->transform(input_file())->required();
  plan->add_option("--samples", f->planner.samples,
                   "roadmap configurations (default planner.n_samples); " + std::string(kPlanBudgetHelp))
      ->check(in_range(1, 1000000));
  plan->add_option("--map", f->planner.map, "local (height-map area, receding horizon) or full")
      ->check(CLI::IsMember({"local", "full"}));
  plan->add_option("--execution", f->planner.execution, "kinematic (the paper's) or low_level (through the env)")
      ->check(CLI::IsMember({"kinematic", "low_level"}));
  plan->add_option("--seed", f->seed, "trial seed (start jitter, sampling)")->check(seed_range());
  plan->add_option("--out", f->out, "output directory");
  verbs.add(plan, [&inv, f] { return run_plan(inv.config, f->scenario, f->planner, f->seed, f->out); });
}

}  // namespace tandem::cli
