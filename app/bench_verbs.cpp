#include "bench_verbs.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <string>

#include "bench/env_bench.h"
#include "deploy_verbs.h"
#include "config/config.h"
#include "core/text.h"
#include "env/episode_source.h"
#include "env/memory_budget.h"
#include "env/observation.h"
#include "eval/evaluate.h"
#include "locomotion_verbs.h"
#include "planner_verbs.h"
#include "rl/ppo.h"
#include "scenarios/scenario.h"

namespace tandem::cli {
namespace {

using json = nlohmann::json;

/// What `--json [FILE]` of `cmd` asks for: "" when not given, "-" for stdout, else the file.
std::string json_target(const CLI::App* cmd, const std::string& value) {
  return cmd->count("--json") ? (value.empty() ? "-" : value) : "";
}

void print_bench_env(const EnvBenchResult& r, bool full_body) {
  std::printf("%s env on '%s' (%d envs, %d high-level steps, %d physics steps each; medians of %d)\n",
              full_body ? "full-body" : "reduced-order", r.world.c_str(), r.envs, r.steps, r.decimation, r.repeats);
  std::printf("  %-44s %12.0f /s\n", "bare mj_step, same worlds, 1 thread", r.bare_mj_steps_per_s);
  std::printf("  %-44s %12.0f /s\n", "env high-level steps, 1 thread", r.env_steps_per_s_1);
  std::printf("  %-44s %12.0f /s  (%.0f per core)\n", "env high-level steps, 2 threads", r.env_steps_per_s_2,
              r.env_steps_per_s_2 / 2.0);
  std::printf("  %-44s %12.2f x   (target <= 1.5)\n", "high-level step cost / its bare mj_steps", r.cost_ratio);
  if (full_body)
    std::printf("  %-44s %12.0f /s  (target >= 1,500 per core)\n", "full body: high-level steps per core",
                r.env_steps_per_s_2 / 2.0);
  std::printf("  %-44s %12.2f x\n", "scaling 1 -> 2 threads", r.scaling_2_threads);
  if (r.memory_envs > 0)
    std::printf("  %-44s %12.0f MiB (%.0f KiB per env)\n",
                fmt::format("peak memory with {} envs", r.memory_envs).c_str(), r.peak_rss_mib, r.rss_per_env_kib);
}

int run_bench_env(const std::string& config_path, const std::string& scenario_path, bool curriculum,
                  const EnvBenchOptions& opt, const std::string& json_out) {
  const Config cfg = load_cli_config(config_path);
  std::shared_ptr<const EpisodeSource> source;
  std::string world;
  if (curriculum) {
    source = std::make_shared<const CurriculumSource>(cfg, cfg.seed);
    world = "curriculum";
  } else {
    const Scenario sc = load_scenario(scenario_path);
    source = std::make_shared<const ScenarioSource>(cfg, sc);
    world = sc.name;
  }
  // Both env counts are checked against the memory before the first measurement.
  const std::size_t per_env = carry_envs_bytes(cfg, *source, 1);
  require_memory(per_env * static_cast<std::size_t>(opt.envs), fmt::format("--envs {}", opt.envs),
                 fmt::format("{:.0f} KiB per env", per_env / 1024.0));
  require_memory(per_env * static_cast<std::size_t>(opt.memory_envs), fmt::format("--memory-envs {}", opt.memory_envs),
                 fmt::format("{:.0f} KiB per env", per_env / 1024.0));
  std::fprintf(stderr,
               "bench env: %s, %d envs x %d steps, bare mj_step, then 1 and 2 worker threads, then %d envs "
               "for memory...\n",
               world.c_str(), opt.envs, opt.steps, opt.memory_envs);
  const EnvBenchResult r = bench_env(cfg, source, world, opt);
  print_bench_env(r, cfg.locomotion.model == LocomotionFidelity::kFullBody);
  if (!json_out.empty()) {
    const json j = {{"world", r.world},
                    {"locomotion", to_string(cfg.locomotion.model)},
                    {"envs", r.envs},
                    {"steps", r.steps},
                    {"decimation", r.decimation},
                    {"repeats", r.repeats},
                    {"bare_mj_steps_per_s", r.bare_mj_steps_per_s},
                    {"env_steps_per_s_1_thread", r.env_steps_per_s_1},
                    {"env_steps_per_s_2_threads", r.env_steps_per_s_2},
                    {"env_steps_per_s_per_core", r.env_steps_per_s_2 / 2.0},
                    {"cost_ratio", r.cost_ratio},
                    {"scaling_2_threads", r.scaling_2_threads},
                    {"memory_envs", r.memory_envs},
                    {"peak_rss_mib", r.peak_rss_mib},
                    {"rss_per_env_kib", r.rss_per_env_kib}};
    emit_json(json_text(j, 2), json_out);
  }
  return 0;
}

int run_bench_policy(const std::string& config_path, const std::string& policy_path, const std::string& json_out) {
  const Config cfg = load_cli_config(config_path);
  FILE* human = json_out == "-" ? stderr : stdout;
  const ObsLayout layout = ObsLayout::from_config(cfg.observation);
  PpoConfig pc = cfg.ppo;
  pc.num_threads = 1;
  const PolicyTiming t = time_policy(layout.dim(), ObsLayout::kActionDim, pc, 2000);
  const Scenario sc = load_scenario(resolve_input("configs/scenarios/boxes.yaml"));
  const LoadedPolicy policy = policy_path.empty() ? LoadedPolicy{} : load_policy(cfg, "ppo", policy_path, 0.0);
  double decisions = 0.0;
  if (policy.fn) decisions = measure_decision_rate(cfg, sc, policy.fn, 5000);
  std::fprintf(human, "policy MLP %d -> [128,128,128] -> 6, one thread\n", layout.dim());
  std::fprintf(human, "  %-52s %8.1f us\n", "raw libtorch forward, batch 1", t.raw_forward_us_b1);
  std::fprintf(human, "  %-52s %8.1f us\n", "Ppo::act_deterministic (normaliser + squash), batch 1",
               t.act_deterministic_us_b1);
  std::fprintf(human, "  %-52s %8.1f us\n", "raw libtorch forward, batch 512", t.raw_forward_us_b512);
  std::fprintf(human, "  %-52s %8.1f us\n", "Ppo::act (sampling, buffer), batch 512", t.act_us_b512);
  if (decisions > 0.0)
    std::fprintf(human, "  %-52s %8.1f us (target <= 100)\n", "one decision: observation + policy, batch 1",
                 1e6 / decisions);
  json j = {{"raw_forward_us_b1", t.raw_forward_us_b1},
            {"act_deterministic_us_b1", t.act_deterministic_us_b1},
            {"raw_forward_us_b512", t.raw_forward_us_b512},
            {"act_us_b512", t.act_us_b512}};
  j["decision_us_b1"] = decisions > 0.0 ? json(1e6 / decisions) : json(nullptr);  // measured only with --policy
  emit_json(json_text(j, 2), json_out);
  return 0;
}

void add_bench_env(CLI::App* bench, const Invocation& inv, VerbTable& verbs) {
  auto* cmd = bench->add_subcommand("env", "high-level env throughput next to bare mj_step");
  struct Flags {
    std::string scenario = "configs/scenarios/boxes.yaml", json_out;
    bool curriculum = false;
    EnvBenchOptions opt;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--scenario", f->scenario, "world to step")->transform(input_file());
  cmd->add_flag("--curriculum", f->curriculum, "step the training curriculum instead");
  cmd->add_option("--envs", f->opt.envs, "envs per measurement")->check(in_range(1, 65536));
  cmd->add_option("--steps", f->opt.steps, "high-level steps per measurement")->check(in_range(1, 10000000));
  cmd->add_option("--repeats", f->opt.repeats, "interleaved repetitions; figures are medians")->check(in_range(1, 100));
  cmd->add_option("--memory-envs", f->opt.memory_envs, "envs for the memory measurement (0 skips)")
      ->check(in_range(0, 65536));
  add_json_option(cmd, f->json_out);
  verbs.add(cmd, [&inv, f, cmd] {
    return run_bench_env(inv.config, f->scenario, f->curriculum, f->opt, json_target(cmd, f->json_out));
  });
}

void add_bench_policy(CLI::App* bench, const Invocation& inv, VerbTable& verbs) {
  auto* cmd = bench->add_subcommand("policy", "one high-level decision next to a raw libtorch forward");
  struct Flags {
    std::string policy, json_out;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--policy", f->policy, "checkpoint to time observation + policy with")->transform(input_file());
  add_json_option(cmd, f->json_out);
  verbs.add(cmd, [&inv, f] { return run_bench_policy(inv.config, f->policy, f->json_out); });
}

void add_bench_planner(CLI::App* bench, const Invocation& inv, VerbTable& verbs) {
  auto* cmd = bench->add_subcommand("planner", "one re-plan next to a bare OMPL PRM of the same size");
  struct Flags {
    int samples = 1500, repeats = 11;
    std::string json_out;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--samples", f->samples,
                  "roadmap configurations (a plan grows its roadmap for at most planner.plan_timeout_s)")
      ->check(in_range(1, 1000000));
  cmd->add_option("--repeats", f->repeats, "timed plans")->check(in_range(1, 10000));
  add_json_option(cmd, f->json_out);
  verbs.add(cmd, [&inv, f, cmd] {
    return run_bench_planner(inv.config, f->samples, f->repeats, json_target(cmd, f->json_out));
  });
}

void add_bench_locomotion(CLI::App* bench, const Invocation& inv, VerbTable& verbs) {
  auto* cmd = bench->add_subcommand("locomotion", "the full-body robot's velocity tracking, falls and step responses");
  struct Flags {
    std::string policy, json_out, figure;
    double fall_s = 1000.0;
    bool relief = false;
    ReliefBenchOptions walk;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--policy", f->policy, "frozen locomotion policy (.mlp; default locomotion.policy)")
      ->transform(input_file());
  cmd->add_option("--fall-seconds", f->fall_s, "simulated seconds of random commands for the fall count")
      ->check(in_range(0, 3600));
  cmd->add_option("--figure", f->figure, "step-response figure (.svg or .png)");
  cmd->add_flag("--relief", f->relief,
                "instead: walk forward on relief tiles (flat, 20 deg slope, 15 cm stairs up and down) and count falls");
  cmd->add_option("--relief-seconds", f->walk.seconds, "with --relief: simulated seconds of walking per tile")
      ->check(in_range(1, 36000));
  cmd->add_option("--speed", f->walk.speed, "with --relief: the command's speed [m/s]")->check(in_range(0.05, 2.0));
  cmd->add_option("--command-angle", f->walk.command_angle_deg,
                  "with --relief: the command's angle from base x [deg] (90: sideways)")
      ->check(in_range(-180, 180));
  cmd->add_option("--slope-deg", f->walk.slope_deg, "with --relief: the slope tile's slope [deg]")
      ->check(in_range(1, 35));
  cmd->add_option("--stair-rise", f->walk.stair_rise, "with --relief: the stair tiles' rise [m]")
      ->check(in_range(0.02, 0.3));
  cmd->add_flag(
      "--pulls", f->walk.pulls,
      "with --relief: walk under the locomotion task's pushes and mount pulls, the bar's (as sysid --relief)");
  add_json_option(cmd, f->json_out);
  verbs.add(cmd, [&inv, f] {
    if (f->relief) return run_bench_locomotion_relief(inv.config, f->policy, f->walk, f->json_out);
    return run_bench_locomotion(inv.config, f->policy, f->fall_s, f->figure, f->json_out);
  });
}

}  // namespace

void add_bench_verbs(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* bench = app.add_subcommand("bench", "benchmarks");
  bench->require_subcommand(1);
  add_bench_env(bench, inv, verbs);
  add_bench_policy(bench, inv, verbs);
  add_bench_planner(bench, inv, verbs);
  add_bench_locomotion(bench, inv, verbs);
  add_bench_deploy(bench, inv, verbs);
}

void add_sysid_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* sysid =
      app.add_subcommand("sysid", "fit the reduced-order model's lag, limits and noise to the full-body robot");
  struct Flags {
    std::string policy, json_out;
    bool relief = false;
    ReliefBenchOptions walk{.seconds = 300.0, .slope_deg = 15.0, .stair_rise = 0.12, .pulls = true};
  };
  auto f = std::make_shared<Flags>();
  sysid->add_option("--policy", f->policy, "frozen locomotion policy (.mlp; default locomotion.policy)")
      ->transform(input_file());
  sysid->add_flag("--relief", f->relief,
                  "instead: fit locomotion.relief (gains, falls) to head-on and sideways walks on relief tiles");
  sysid->add_option("--relief-seconds", f->walk.seconds, "with --relief: simulated seconds of each walk")
      ->check(in_range(1, 36000));
  sysid->add_option("--speed", f->walk.speed, "with --relief: the command's speed [m/s]")->check(in_range(0.05, 2.0));
  sysid->add_option("--slope-deg", f->walk.slope_deg, "with --relief: the slope tile's slope [deg]")
      ->check(in_range(1, 35));
  sysid->add_option("--stair-rise", f->walk.stair_rise, "with --relief: the stair tiles' rise [m]")
      ->check(in_range(0.02, 0.3));
  sysid->add_option("--pulls", f->walk.pulls,
                    "with --relief: walk under the locomotion task's pushes and mount pulls, the bar's (default true)");
  add_json_option(sysid, f->json_out);
  verbs.add(sysid, [&inv, f] {
    if (f->relief) return run_sysid_relief(inv.config, f->policy, f->walk, f->json_out);
    return run_sysid(inv.config, f->policy, f->json_out);
  });
}

}  // namespace tandem::cli
