#include "deploy_verbs.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/text.h"
#include "deploy/sim_trial.h"
#include "env/episode_source.h"
#include "scenarios/scenario.h"
#include "viz/curves.h"

namespace tandem::cli {
namespace {

using json = nlohmann::json;

/// Median of `repeats` timings of `fn` [us], each the mean of `inner` calls.
template <typename Fn>
double median_us(int repeats, int inner, Fn&& fn) {
  std::vector<double> t;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < inner; ++k) fn();
    t.push_back(1e6 * since(t0) / inner);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

/// One onboard trial at `latency_s` driven by `mlp`, drawn as the object frame's estimation error and the submap's
/// accuracy over time into `out` (.png or .svg).
void draw_deploy_figure(const Config& cfg, const MlpPolicy& mlp, const Scenario& sc, double latency_s,
                        const std::string& out) {
  auto source = std::make_shared<const ScenarioSource>(cfg, sc);
  CarryEnv env(cfg, source, compile_world_model(source->world_spec(cfg)), 0, 0);
  env.set_auto_reset(false);
  std::vector<float> obs(static_cast<std::size_t>(env.obs_dim()));
  env.reset(obs.data());
  DeployedTrial trial(cfg, source, Perception::kOnboard, latency_s, 0);
  trial.reset(env);
  TrainingLog log;
  log.source = "bench deploy";
  log.columns = {"t", "position_error_cm", "yaw_error_mrad", "cells_within_pct"};
  for (int k = 0; k < 20 * static_cast<int>(sc.duration_s); ++k) {
    const DeployStats before = trial.stats();
    trial.observe(env, obs.data());
    const DeployStats& now = trial.stats();
    std::array<float, 6> raw{};
    mlp.act(obs.data(), raw.data());
    const std::array<float, 6> a = trial.act(env, raw.data());
    const long cells = now.cells - before.cells;
    log.rows.push_back({env.episode_time(), 100.0 * (now.sum_position_error - before.sum_position_error),
                        1000.0 * (now.sum_yaw_error - before.sum_yaw_error),
                        cells > 0 ? 100.0 * (now.cells_within - before.cells_within) / cells : NAN});
    if (env.step(a.data(), obs.data()).done()) break;
  }
  draw_series_figure(log, "t", "time [s]",
                     {{"object position error [cm]", {"position_error_cm"}, {"|r_obj est - r_obj true|"}},
                      {"object yaw error [mrad]", {"yaw_error_mrad"}, {"|yaw est - yaw true|"}},
                      {"submap cells within 0.1 m [%]", {"cells_within_pct"}, {"cells within"}}},
                     fmt::format("deploy pipeline on '{}': onboard perception, {:.0f} ms latency, seed 0", sc.name,
                                 1000.0 * latency_s),
                     out);
  std::printf("wrote %s (%zu decisions)\n", out.c_str(), log.rows.size());
}

int run_bench_deploy(const std::string& config_path, const std::string& policy, const std::string& scenario_path,
                     const std::string& figure, const std::string& json_out) {
  const Config cfg = load_cli_config(config_path);
  const LoadedPolicy p = load_policy(cfg, "ppo", policy, 0.0);
  const MlpPolicy mlp = p.ppo->export_actor();
  const Scenario sc = load_scenario(scenario_path);
  auto source = std::make_shared<const ScenarioSource>(cfg, sc);
  CarryEnv env(cfg, source, compile_world_model(source->world_spec(cfg)), 0, 0);
  env.set_auto_reset(false);
  std::vector<float> obs(static_cast<std::size_t>(env.obs_dim()));
  env.reset(obs.data());
  DeployedTrial trial(cfg, source, Perception::kOnboard, 0.0, 0);
  trial.reset(env);
  // Three seconds of deployed driving fill both robots' elevation maps.
  for (int k = 0; k < 60; ++k) {
    trial.observe(env, obs.data());
    std::array<float, 6> raw{};
    mlp.act(obs.data(), raw.data());
    const std::array<float, 6> a = trial.act(env, raw.data());
    env.step(a.data(), obs.data());
  }
  DeployPipeline& pipe = trial.mutable_pipeline();
  const double now = env.episode_time() - cfg.sim.dt * cfg.sim.decimation();  // the newest inputs are fresh
  std::array<float, 6> raw{};
  const int repeats = 21, inner = 200;
  const double policy_us = median_us(repeats, inner, [&] { mlp.act(obs.data(), raw.data()); });
  const double torch_us = median_us(repeats, inner, [&] { p.ppo->act_deterministic(obs.data(), raw.data(), 1); });
  const double observe_us = median_us(repeats, inner, [&] {
    pipe.observe(now, obs.data());
    pipe.take_age_log();
  });
  bool stopped = false;
  const double decision_us = median_us(repeats, inner, [&] {
    stopped |= pipe.decide(now, mlp).stopped;
    pipe.take_age_log();
  });
  std::printf("deployed decision on '%s' (one core, median of %d x %d):\n", sc.name.c_str(), repeats, inner);
  std::printf("  %-58s %8.1f us\n", "frozen actor alone (core/MlpPolicy::act)", policy_us);
  std::printf("  %-58s %8.1f us\n", "the same actor in libtorch (Ppo::act_deterministic)", torch_us);
  std::printf("  %-58s %8.1f us\n", "map merge + max filter + observation (DeployPipeline::observe)", observe_us);
  std::printf("  %-58s %8.1f us (target <= 1000)%s\n", "one decision: merge + observation + MlpPolicy + clamp",
              decision_us, stopped ? " [watchdog stopped: inputs too old]" : "");
  json j = {{"scenario", sc.name},      {"policy_us", policy_us},     {"torch_policy_us", torch_us},
            {"observe_us", observe_us}, {"decision_us", decision_us}, {"watchdog_stopped", stopped}};
  emit_json(json_text(j, 2), json_out);
  if (!figure.empty()) draw_deploy_figure(cfg, mlp, sc, cfg.deploy.sensing.latency_s, figure);
  return 0;
}

}  // namespace

void add_bench_deploy(CLI::App* bench, const Invocation& inv, VerbTable& verbs) {
  auto* cmd = bench->add_subcommand("deploy",
                                    "one deployed decision (map merge + observation + policy) next to the "
                                    "policy alone");
  struct Flags {
    std::string policy = "models/ppo_centralized.pt", scenario = "configs/scenarios/boxes.yaml", figure, json_out;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--policy", f->policy, "centralized PPO checkpoint (.pt)")->transform(input_file());
  cmd->add_option("--scenario", f->scenario, "world the maps are sensed in")->transform(input_file());
  cmd->add_option("--figure", f->figure,
                  "also draw one onboard trial's object-frame error and submap accuracy over time (.png or .svg)");
  add_json_option(cmd, f->json_out);
  verbs.add(cmd, [&inv, f] { return run_bench_deploy(inv.config, f->policy, f->scenario, f->figure, f->json_out); });
}

}  // namespace tandem::cli
