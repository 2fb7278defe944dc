// The tandem command line: a thin shell over the library. Each verb parses its flags, calls the library,
// prints a human table and, with --json, writes machine-readable results. Bad input exits with code 2.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdlib>

#include "bench/env_bench.h"
#include "cli_util.h"
#include "locomotion_verbs.h"
#include "planner_verbs.h"
#include "eval/evaluate.h"
#include "report/report.h"
#include "rl/ppo.h"
#include "viz/curves.h"
#include "train/trainer.h"
#include "core/config.h"
#include "core/error.h"
#include "env/episode_source.h"
#include "env/rollout.h"
#include "env/scripted.h"
#include "scenarios/scenario.h"
#include "sim/world.h"
#include "viz/figures.h"

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace tandem;

namespace {

using cli::load_cli_config;
using cli::make_dir;
using cli::since;
using cli::write_text;

json pose_json(const SE2& p) { return {p.x, p.y, p.yaw}; }

// ---- tandem check -------------------------------------------------------------------------------------
int run_check(const std::string& config_path, const std::vector<std::string>& scenarios) {
  const Config cfg = load_cli_config(config_path);
  std::printf("%s: ok (L = %.2f m, N_C = %d, %d physics steps per %.0f Hz decision)\n", cfg.source.c_str(),
              cfg.system.L, cfg.terrain.N_C, cfg.sim.decimation(), cfg.sim.hl_rate_hz);
  for (const std::string& s : scenarios) {
    const Scenario sc = load_scenario(s);
    const auto problems = scenario_geometry_problems(sc, cfg.system.base_length, cfg.system.base_width,
                                                     sc.bar_length.value_or(cfg.system.L));
    for (const std::string& p : problems) std::fprintf(stderr, "tandem: error: %s: %s\n", s.c_str(), p.c_str());
    if (!problems.empty()) return 2;
    std::printf("%s: ok (%s, %zu waypoints, %zu boxes, %zu moving)\n", s.c_str(), sc.name.c_str(), sc.waypoints.size(),
                sc.obstacles.size(), sc.moving_obstacles.size());
  }
  return 0;
}

// ---- tandem world --export ----------------------------------------------------------------------------
int run_world(const std::string& config_path, const std::string& scenario_path, const std::string& out) {
  const Config cfg = load_cli_config(config_path);
  std::vector<Box> boxes;
  SE2 start;
  double bar_length = 0.0;
  if (!scenario_path.empty()) {
    const Scenario sc = load_scenario(scenario_path);
    boxes = sc.obstacles;
    for (const MovingBox& m : sc.moving_obstacles) boxes.push_back(m.at(0.0));
    start = sc.start;
    bar_length = sc.bar_length.value_or(0.0);
  }
  write_text(out, export_world_mjcf(WorldSpec::from_config(cfg, bar_length), boxes, start));
  std::printf("wrote %s (%zu boxes; open with: mujoco-simulate %s, keyframe 'start')\n", out.c_str(), boxes.size(),
              out.c_str());
  return 0;
}

// ---- tandem terrain -----------------------------------------------------------------------------------
int run_terrain(const std::string& config_path, const std::string& out_dir, int max_paths, bool want_json) {
  const Config cfg = load_cli_config(config_path);
  const auto t0 = std::chrono::steady_clock::now();
  const CurriculumSource source(cfg, cfg.seed);
  const double build_s = since(t0);
  const CurriculumTerrain& ct = source.curriculum();
  const PathLibrary& lib = source.paths();
  const PathStats& st = source.path_stats();
  make_dir(out_dir);
  const fs::path png = fs::path(out_dir) / "terrain.png", svg = fs::path(out_dir) / "terrain.svg";
  draw_terrain_figure(png.string(), ct, lib, max_paths);
  draw_terrain_figure(svg.string(), ct, lib, max_paths);

  std::printf("curriculum terrain: %d levels x %d rows of %.0f m, %zu boxes, built with %zu paths in %.2f s\n", ct.levels,
              ct.rows, ct.sub_size, ct.terrain.boxes.size(), lib.paths.size(), build_s);
  std::printf("%6s %10s %10s %8s %10s %12s\n", "level", "target", "measured", "paths", "gap [m]", "narrow gap %");
  json levels = json::array();
  double worst = 0.0;
  for (int l = 0; l < ct.levels; ++l) {
    const int n = static_cast<int>(lib.by_level[l].size());
    worst = std::max(worst, std::abs(ct.measured_occupancy[l] - ct.target_occupancy[l]));
    const double gap = ct.passage_gap(l);
    const double narrow = st.narrow_gap_fraction[l];
    if (l % std::max(1, ct.levels / 10) == 0 || l == ct.levels - 1)
      std::printf("%6d %10.4f %10.4f %8d %10.2f %12.1f\n", l, ct.target_occupancy[l], ct.measured_occupancy[l], n, gap,
                  100.0 * narrow);
    levels.push_back({{"level", l}, {"target_occupancy", ct.target_occupancy[l]},
                      {"measured_occupancy", ct.measured_occupancy[l]}, {"paths", n}, {"passage_gap", gap},
                      {"narrow_gap_fraction", narrow}});
  }
  std::printf("worst occupancy error %.4f; %d free points, %d edges; path length %.2f..%.2f m (mean %.2f), "
              "min clearance %.3f m\n", worst, st.free_points, st.edges, st.min_length, st.max_length, st.mean_length,
              st.min_clearance);
  std::printf("%zu passages, %d passage paths; paths crossing a gap <= %.1f m: %.1f %% over the upper half of the "
              "levels\n", ct.passages.size(), st.passage_paths, kNarrowGap, 100.0 * st.narrow_gap_fraction_upper);
  std::printf("wrote %s and %s\n", png.c_str(), svg.c_str());
  if (want_json) {
    const json j = {{"config", cfg.source}, {"seed", cfg.seed}, {"levels", ct.levels}, {"rows", ct.rows},
                    {"sub_terrain_size", ct.sub_size}, {"boxes", ct.terrain.boxes.size()},
                    {"build_seconds", build_s}, {"occupancy_worst_error", worst}, {"per_level", levels},
                    {"paths", {{"count", st.paths}, {"free_points", st.free_points}, {"edges", st.edges},
                               {"min_length", st.min_length}, {"max_length", st.max_length},
                               {"mean_length", st.mean_length}, {"min_clearance", st.min_clearance},
                               {"passage_paths", st.passage_paths}, {"narrow_gap_max", kNarrowGap},
                               {"narrow_gap_fraction_upper", st.narrow_gap_fraction_upper}}},
                    {"passages", ct.passages.size()}};
    const fs::path jp = fs::path(out_dir) / "terrain.json";
    write_text(jp, j.dump(2) + "\n");
    std::printf("wrote %s\n", jp.c_str());
  }
  return 0;
}

// ---- tandem bench env ---------------------------------------------------------------------------------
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
  std::fprintf(stderr, "bench env: %s, %d envs x %d steps, bare mj_step, then 1 and 2 worker threads, then %d envs "
               "for memory...\n", world.c_str(), opt.envs, opt.steps, opt.memory_envs);
  const EnvBenchResult r = bench_env(cfg, source, world, opt);
  const bool full_body = cfg.locomotion.model == "full_body";
  std::printf("%s env on '%s' (%d envs, %d high-level steps, %d physics steps each; medians of %d)\n",
              full_body ? "full-body" : "reduced-order", r.world.c_str(), r.envs, r.steps, r.decimation, r.repeats);
  std::printf("  %-44s %12.0f /s\n", "bare mj_step, same worlds, 1 thread", r.bare_mj_steps_per_s);
  std::printf("  %-44s %12.0f /s\n", "env high-level steps, 1 thread", r.env_steps_per_s_1);
  std::printf("  %-44s %12.0f /s  (%.0f per core)\n", "env high-level steps, 2 threads", r.env_steps_per_s_2,
              r.env_steps_per_s_2 / 2.0);
  std::printf("  %-44s %12.2f x   (target <= 1.5)\n", "high-level step cost / its bare mj_steps", r.cost_ratio);
  if (full_body)
    std::printf("  %-44s %12.0f /s  (target >= 1,500 per core)\n", "full body: high-level steps per core", r.env_steps_per_s_2 / 2.0);
  std::printf("  %-44s %12.2f x\n", "scaling 1 -> 2 threads", r.scaling_2_threads);
  if (r.memory_envs > 0)
    std::printf("  %-44s %12.0f MiB (%.0f KiB per env)\n", fmt::format("peak memory with {} envs", r.memory_envs).c_str(),
                r.peak_rss_mib, r.rss_per_env_kib);
  if (!json_out.empty()) {
    const json j = {{"world", r.world}, {"locomotion", cfg.locomotion.model}, {"envs", r.envs}, {"steps", r.steps}, {"decimation", r.decimation}, {"repeats", r.repeats},
                    {"bare_mj_steps_per_s", r.bare_mj_steps_per_s}, {"env_steps_per_s_1_thread", r.env_steps_per_s_1},
                    {"env_steps_per_s_2_threads", r.env_steps_per_s_2},
                    {"env_steps_per_s_per_core", r.env_steps_per_s_2 / 2.0}, {"cost_ratio", r.cost_ratio},
                    {"scaling_2_threads", r.scaling_2_threads}, {"memory_envs", r.memory_envs},
                    {"peak_rss_mib", r.peak_rss_mib}, {"rss_per_env_kib", r.rss_per_env_kib}};
    cli::emit_json(j.dump(2), json_out);
  }
  return 0;
}

// ---- tandem train ------------------------------------------------------------------------------------
std::atomic<bool> g_stop{false};
void on_sigint(int) { g_stop.store(true); }

/// The command line as typed, for run records.
std::string command_line(int argc, char** argv) {
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  return command;
}

std::string git_commit() {
  std::string out;
  if (FILE* p = popen("git rev-parse --short HEAD 2>/dev/null", "r")) {
    char buf[64] = {0};
    if (fgets(buf, sizeof(buf), p)) out = buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out.empty() ? "unknown" : out;
}

int run_train(const std::string& config_path, const std::string& out_dir, bool resume, bool force, int iterations,
              const std::string& method, const std::string& task, const std::string& init_from,
              const std::string& command) {
  const Config cfg = load_cli_config(config_path);
  std::signal(SIGINT, on_sigint);
  TrainOptions opt;
  opt.out_dir = out_dir;
  opt.resume = resume;
  opt.force = force;
  opt.max_iterations = iterations;
  opt.method = method;
  opt.task = task;
  opt.init_from = init_from;
  opt.stop = &g_stop;
  make_dir(out_dir);
  const json meta = {{"command", command}, {"commit", git_commit()}, {"config", config_path}, {"resume", resume},
                     {"method", method}, {"task", task}, {"init", init_from}};
  write_text(fs::path(out_dir) / (resume ? "meta_resume.json" : "meta.json"), meta.dump(2) + "\n");
  const auto rows = train_policy(cfg, opt);
  if (!rows.empty())
    std::printf("done: %d iterations, success %.2f, level %.2f, %.1f min\n", rows.back().iteration,
                rows.back().success_rate, rows.back().mean_level, rows.back().elapsed_s / 60.0);
  return 0;
}

// ---- policies for eval --------------------------------------------------------------------------------
struct LoadedPolicy {
  std::unique_ptr<Ppo> ppo;
  std::unique_ptr<ScriptedController> scripted;
  BatchPolicy fn;
};

LoadedPolicy load_policy(const Config& cfg, const std::string& method, const std::string& path, double L) {
  LoadedPolicy p;
  if (method == "scripted") {
    p.scripted = std::make_unique<ScriptedController>(cfg.scripted, ObsLayout::from_config(cfg.observation), cfg.action,
                                                      L > 0.0 ? L : cfg.system.L);
    const int dim = ObsLayout::from_config(cfg.observation).dim();
    p.fn = [c = p.scripted.get(), dim](const float* obs, float* act, int n) {
      for (int i = 0; i < n; ++i) {
        const auto a = c->act(obs + static_cast<std::size_t>(i) * dim);
        std::copy(a.begin(), a.end(), act + 6 * i);
      }
    };
    return p;
  }
  if (path.empty()) throw UserError("--policy FILE is required for --method " + method);
  const PolicySpec spec = carry_policy_spec(cfg, method);  // ppo or mappo
  PpoConfig pc = carry_ppo_config(cfg, method);
  pc.num_threads = 1;
  p.ppo = std::make_unique<Ppo>(pc, spec, 1, 0);
  p.ppo->load(path);
  p.fn = [q = p.ppo.get()](const float* obs, float* act, int n) { q->act_deterministic(obs, act, n); };
  return p;
}

// ---- tandem rollout -----------------------------------------------------------------------------------
int run_rollout_verb(const std::string& config_path, const std::string& scenario_path, const std::string& out_dir,
                     std::uint64_t seed, double duration, double snapshot_s, const std::string& method,
                     const std::string& policy_path) {
  const Config cfg = load_cli_config(config_path);
  Scenario sc = load_scenario(scenario_path);
  if (duration > 0.0) sc.duration_s = duration;
  auto source = std::make_shared<const ScenarioSource>(cfg, sc);
  const double L = source->bar_length() > 0.0 ? source->bar_length() : cfg.system.L;
  const LoadedPolicy policy = load_policy(cfg, method, policy_path, L);
  const auto t0 = std::chrono::steady_clock::now();
  const RolloutResult r = run_rollout(cfg, source, [&](const float* o) {
    std::array<float, 6> a{};
    policy.fn(o, a.data(), 1);
    return a;
  }, seed);
  const double wall = since(t0);

  make_dir(out_dir);
  const fs::path csv = fs::path(out_dir) / "trajectory.csv";
  std::string text = "t,obj_x,obj_y,obj_yaw,base1_x,base1_y,base1_yaw,base2_x,base2_y,base2_yaw,"
                     "a1_vx,a1_vy,a1_wz,a2_vx,a2_vy,a2_wz,reward,d_min_base1,d_min_base2,d_min_obj,"
                     "f_base1,f_base2,f_bar,f_bar_joint,next_waypoint\n";
  for (const RolloutSample& s : r.samples) {
    text += fmt::format("{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f},{:.4f}", s.t, s.object.x,
                        s.object.y, s.object.yaw, s.base1.x, s.base1.y, s.base1.yaw, s.base2.x, s.base2.y, s.base2.yaw);
    for (float a : s.action) text += fmt::format(",{:.4f}", a);
    text += fmt::format(",{:.5f},{:.4f},{:.4f},{:.4f},{:.2f},{:.2f},{:.2f},{:.2f},{}\n", s.reward, s.d_min[0], s.d_min[1],
                        s.d_min[2], s.contact_force[0], s.contact_force[1], s.contact_force[2], s.bar_force,
                        s.next_waypoint);
  }
  write_text(csv, text);
  Trajectory traj;
  traj.bar_length = L;
  traj.base_length = cfg.system.base_length;
  traj.base_width = cfg.system.base_width;
  for (const RolloutSample& s : r.samples) traj.samples.push_back({s.t, s.object, s.base1, s.base2});
  const fs::path png = fs::path(out_dir) / "rollout.png", svg = fs::path(out_dir) / "rollout.svg";
  const std::string controller =
      fmt::format("{}{}, seed {}, {}{}", method, policy_path.empty() ? "" : " " + fs::path(policy_path).filename().string(),
                  seed, r.success ? "goal" : end_reason_name(r.reason),
                  r.success ? (r.collision_free ? ", collision-free" : ", with contact") : "");
  draw_rollout_figure(png.string(), sc, traj, snapshot_s, controller);
  draw_rollout_figure(svg.string(), sc, traj, snapshot_s, controller);

  json terms = json::object();
  for (std::size_t k = 0; k < r.term_names.size(); ++k) terms[r.term_names[k]] = r.term_sums[k];
  json samples = json::array();
  for (const RolloutSample& s : r.samples)
    samples.push_back({{"t", s.t}, {"object", pose_json(s.object)}, {"base1", pose_json(s.base1)},
                       {"base2", pose_json(s.base2)}, {"action", s.action}, {"reward", s.reward}});
  const json j = {{"scenario", sc.name}, {"method", method}, {"seed", seed}, {"duration_s", sc.duration_s},
                  {"success", r.success}, {"collision_free", r.collision_free}, {"end", end_reason_name(r.reason)},
                  {"time_s", r.time_s}, {"wall_s", wall},
                  {"path_length", {{"agent1", r.length_agent1}, {"agent2", r.length_agent2}, {"object", r.length_object}}},
                  {"return", r.episode_return}, {"term_sums", terms}, {"samples", samples}};
  const fs::path jp = fs::path(out_dir) / "trajectory.json";
  write_text(jp, j.dump(1) + "\n");

  std::printf("rollout of '%s' with %s (seed %llu)\n", sc.name.c_str(), method.c_str(),
              static_cast<unsigned long long>(seed));
  std::printf("  end %-14s success %-5s collision-free %-5s time %.2f s (simulated in %.3f s wall)\n",
              end_reason_name(r.reason), r.success ? "yes" : "no", r.collision_free ? "yes" : "no", r.time_s, wall);
  std::printf("  path length: agent1 %.2f m, agent2 %.2f m, object %.2f m; return %.3f\n", r.length_agent1,
              r.length_agent2, r.length_object, r.episode_return);
  std::printf("  %-26s %10s\n", "reward term", "episode sum");
  for (std::size_t k = 0; k < r.term_names.size(); ++k)
    std::printf("  %-26s %10.4f\n", r.term_names[k].c_str(), r.term_sums[k]);
  std::printf("wrote %s, %s, %s, %s\n", csv.c_str(), jp.c_str(), png.c_str(), svg.c_str());
  return 0;
}

// ---- tandem eval --------------------------------------------------------------------------------------
int run_eval(const std::string& config_path, const std::string& method, const std::string& policy_path,
             const std::string& scenario_path, int trials, double duration, std::uint64_t seed,
             const std::string& json_out, double bar_length) {
  const Config cfg = load_cli_config(config_path);
  FILE* human = json_out == "-" ? stderr : stdout;  // JSON on stdout stays parseable
  Scenario sc = load_scenario(scenario_path);
  if (duration > 0.0) sc.duration_s = duration;
  if (bar_length > 0.0) sc.bar_length = bar_length;
  const LoadedPolicy policy = load_policy(cfg, method, policy_path, sc.bar_length.value_or(cfg.system.L));
  std::fprintf(stderr, "eval %s on '%s': %d trials of %.0f s...\n", method.c_str(), sc.name.c_str(), trials, sc.duration_s);
  EvalResult r = evaluate(cfg, sc, policy.fn, method, trials, seed, cfg.num_threads);
  r.decisions_per_s = measure_decision_rate(cfg, sc, policy.fn, 2000);
  std::fprintf(human, "%s on '%s' (%d trials, %.0f s, L = %.2f m): success %.1f%% [%.1f, %.1f], collision-free success "
              "%.1f%% [%.1f, %.1f] (95 %% Wilson)\n",
              method.c_str(), sc.name.c_str(), r.trials, r.duration_s, r.bar_length, 100.0 * r.success_rate,
              100.0 * r.success_rate_ci95.lo, 100.0 * r.success_rate_ci95.hi, 100.0 * r.collision_free_success_rate,
              100.0 * r.collision_free_success_rate_ci95.lo, 100.0 * r.collision_free_success_rate_ci95.hi);
  std::fprintf(human, "  commands: mean |a_t - a_t-1| %.4f per step and entry, %.1f%% of entries at the bounds; "
              "mirror equivariance error %.4f per entry\n",
              r.mean_action_rate, 100.0 * r.fraction_at_bounds, r.equivariance_error);
  std::fprintf(human, "  path length over %d successes: agent1 %.2f +- %.2f, agent2 %.2f +- %.2f, object %.2f +- %.2f m\n",
              r.length_object.n, r.length_agent1.mean, r.length_agent1.std, r.length_agent2.mean, r.length_agent2.std,
              r.length_object.mean, r.length_object.std);
  std::fprintf(human, "  time to goal %.2f +- %.2f s; control %.0f Hz; %.0f decisions/s on one core; %.1f s wall\n",
              r.time_to_goal.mean, r.time_to_goal.std, r.control_rate_hz, r.decisions_per_s, r.wall_s);
  cli::emit_json(eval_json(r), json_out);
  return 0;
}

// ---- tandem bench policy ------------------------------------------------------------------------------
int run_bench_policy(const std::string& config_path, const std::string& policy_path, const std::string& json_out) {
  const Config cfg = load_cli_config(config_path);
  FILE* human = json_out == "-" ? stderr : stdout;
  const ObsLayout layout = ObsLayout::from_config(cfg.observation);
  PpoConfig pc = cfg.ppo;
  pc.num_threads = 1;
  const PolicyTiming t = time_policy(layout.dim(), ObsLayout::kActionDim, pc, 2000);
  const Scenario sc = load_scenario(cli::resolve_input("configs/scenarios/boxes.yaml"));
  const LoadedPolicy policy = policy_path.empty() ? LoadedPolicy{} : load_policy(cfg, "ppo", policy_path, 0.0);
  double decisions = 0.0;
  if (policy.fn) decisions = measure_decision_rate(cfg, sc, policy.fn, 5000);
  std::fprintf(human, "policy MLP %d -> [128,128,128] -> 6, one thread\n", layout.dim());
  std::fprintf(human, "  %-52s %8.1f us\n", "raw libtorch forward, batch 1", t.raw_forward_us_b1);
  std::fprintf(human, "  %-52s %8.1f us\n", "Ppo::act_deterministic (normaliser + squash), batch 1", t.act_deterministic_us_b1);
  std::fprintf(human, "  %-52s %8.1f us\n", "raw libtorch forward, batch 512", t.raw_forward_us_b512);
  std::fprintf(human, "  %-52s %8.1f us\n", "Ppo::act (sampling, buffer), batch 512", t.act_us_b512);
  if (decisions > 0.0)
    std::fprintf(human, "  %-52s %8.1f us (target <= 100)\n", "one decision: observation + policy, batch 1", 1e6 / decisions);
  json j = {{"raw_forward_us_b1", t.raw_forward_us_b1}, {"act_deterministic_us_b1", t.act_deterministic_us_b1},
            {"raw_forward_us_b512", t.raw_forward_us_b512}, {"act_us_b512", t.act_us_b512}};
  j["decision_us_b1"] = decisions > 0.0 ? json(1e6 / decisions) : json(nullptr);  // measured only with --policy
  cli::emit_json(j.dump(2), json_out);
  return 0;
}

// ---- tandem plot --------------------------------------------------------------------------------------
int run_plot(const std::string& run_dir) {
  const fs::path log = fs::path(run_dir) / "log.csv";
  for (const char* ext : {"png", "svg"}) {
    const fs::path out = fs::path(run_dir) / (std::string("learning_curves.") + ext);
    draw_learning_curves(log.string(), out.string());
    std::printf("wrote %s\n", out.c_str());
  }
  return 0;
}

// ---- tandem report ------------------------------------------------------------------------------------
/// Which methods a report compares beside the policy under test.
struct ReportMethods {
  std::string mappo_policy;          ///< a MAPPO checkpoint for the MAPPO column ("" leaves it out)
  bool planners = true;              ///< the planner columns: local 100, local 1500, full 1500
  int planner_trials = 10;           ///< the paper's 10 planner trials
  std::string planner_execution = "kinematic";
};

int run_report(const std::string& config_path, const std::string& method, const std::string& policy_path, int trials,
               std::uint64_t seed, const std::string& out_dir, bool generalization, const std::string& command,
               const ReportMethods& with) {
  const Config cfg = load_cli_config(config_path);
  const LoadedPolicy policy = load_policy(cfg, method, policy_path, 0.0);
  const LoadedPolicy mappo = with.mappo_policy.empty() ? LoadedPolicy{} : load_policy(cfg, "mappo", with.mappo_policy, 0.0);
  const PaperResults paper = load_paper_results(cli::resolve_input("configs/paper_results.yaml"));
  ReportInput in;
  in.policy_path = policy_path + (with.mappo_policy.empty() ? "" : ", MAPPO: " + with.mappo_policy);
  in.command = command;
  in.base_length = cfg.system.base_length;
  in.base_width = cfg.system.base_width;

  // One job per (scenario, method), in the paper's column order: MAPPO, planner local 100, local 1500, ours,
  // planner full 1500; then the generalization runs of the policy under test.
  struct Job {
    std::string file;
    double bar_length;
    bool main;
    std::string method;            ///< "policy", "mappo" or "planner"
    cli::PlannerFlags planner{};
  };
  const auto planner_job = [&](const std::string& file, const char* map, int samples) {
    return Job{file, 0.0, true, "planner", cli::PlannerFlags{samples, map, with.planner_execution}};
  };
  std::vector<Job> jobs;
  const auto scenario_file = [](const std::string& name) { return cli::resolve_input("configs/scenarios/" + name + ".yaml"); };
  for (const std::string file : {scenario_file("empty"), scenario_file("corridor"), scenario_file("boxes")}) {
    if (mappo.fn) jobs.push_back({file, 0.0, true, "mappo"});
    if (with.planners) {
      jobs.push_back(planner_job(file, "local", 100));
      jobs.push_back(planner_job(file, "local", 1500));
    }
    jobs.push_back({file, 0.0, true, "policy"});
    if (with.planners) jobs.push_back(planner_job(file, "full", 1500));
  }
  if (generalization) {
    for (const auto& [name, bar] : std::vector<std::pair<std::string, double>>{
             {"corridor_3p0", 0.0}, {"corridor_2p5", 0.0}, {"corridor_2p0", 0.0}, {"dynamic", 0.0}, {"boxes", 1.5},
             {"boxes", 2.5}, {"boxes_mirror", 0.0}})
      jobs.push_back({scenario_file(name), bar, false, "policy"});
    // The probe scenarios (configs/probe/README.md): never trained or selected on.
    std::vector<std::string> probes;
    const std::string probe_dir = cli::resolve_input("configs/probe");
    if (fs::is_directory(probe_dir))
      for (const auto& e : fs::directory_iterator(probe_dir))
        if (e.path().extension() == ".yaml") probes.push_back(e.path().string());
    std::sort(probes.begin(), probes.end());
    for (const std::string& f : probes) jobs.push_back({f, 0.0, false, "policy"});
  }
  in.figure_methods = {"mappo", planner_method_name(cfg, planner_job(scenario_file("boxes"), "local", 1500).planner.options()),
                       method, planner_method_name(cfg, planner_job(scenario_file("boxes"), "full", 1500).planner.options())};

  Scenario boxes;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& job = jobs[k];
    Scenario sc = load_scenario(job.file);
    if (job.bar_length > 0.0) {
      sc.bar_length = job.bar_length;
      sc.name += fmt::format("_L{:.1f}", job.bar_length);
    }
    if (job.file == scenario_file("boxes") && job.main) boxes = sc;
    EvalResult r;
    if (job.method == "planner") {
      r = evaluate_planner(cfg, sc, job.planner.options(), with.planner_trials, seed);
    } else {
      const LoadedPolicy& p = job.method == "mappo" ? mappo : policy;
      r = evaluate(cfg, sc, p.fn, job.method == "mappo" ? "mappo" : method, trials, seed, cfg.num_threads);
      r.decisions_per_s = measure_decision_rate(cfg, sc, p.fn, 1000);
    }
    const double done_s = since(t0);
    std::printf("[%zu/%zu] %-14s %-20s L %.1f m: success %5.1f%%, collision-free %5.1f%%, L_obj %.2f +- %.2f m | ETA %.0f s\n",
                k + 1, jobs.size(), sc.name.c_str(), r.method.c_str(), r.bar_length, 100.0 * r.success_rate,
                100.0 * r.collision_free_success_rate, r.length_object.mean, r.length_object.std,
                done_s / (k + 1) * (jobs.size() - k - 1));
    std::fflush(stdout);
    (job.main ? in.main : in.generalization).push_back(std::move(r));
  }
  write_report(in, paper, boxes, out_dir);
  std::printf("wrote %s/report.md, report.csv, report.json, boxes_trajectories.png/.svg\n", out_dir.c_str());
  return 0;
}

/// False for invocations that never run torch: --help anywhere, or the verbs check, world, terrain and plot.
bool needs_passive_omp(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") return false;
    if (a == "--config" || a == "--set") {
      ++i;  // its value
      continue;
    }
    if (!a.empty() && a[0] != '-') return !(a == "check" || a == "world" || a == "terrain" || a == "plot");
  }
  return false;  // no verb: CLI11 prints the usage
}

}  // namespace

int main(int argc, char** argv) {
  // libgomp (behind libtorch) reads OMP_WAIT_POLICY once, when it loads. Its default spin-waiting threads
  // starve the env worker threads between policy calls: measured 3,000 env steps/s and 7 s updates,
  // against 17,000 and 0.7 s with PASSIVE. So the process restarts itself once with PASSIVE set.
  // It cannot be changed after load, hence the re-exec; verbs that run no torch thread pool skip it (startup
  // of `tandem --help` or `check` is then one library load, not two).
  if (std::getenv("OMP_WAIT_POLICY") == nullptr && needs_passive_omp(argc, argv)) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv("/proc/self/exe", argv);
  }
  CLI::App app{"tandem: two quadrupeds carrying a bar through clutter (see README.md)"};
  app.option_defaults()->always_capture_default();  // --help shows every default
  app.require_subcommand(1);
  app.fallthrough();  // --config may come before or after the verb
  std::string config = "configs/paper.yaml";
  app.add_option("--config", config, "config file (the paper's parameters)")->transform(cli::input_file());
  std::vector<std::string> config_overrides;
  app.add_option("--set", config_overrides, "override one config value, KEY=VALUE (dotted key, YAML value); repeatable");

  auto* check = app.add_subcommand("check", "validate a config and scenario files");
  std::vector<std::string> check_scenarios;
  check->add_option("scenarios", check_scenarios, "scenario files to validate too")->transform(cli::input_file());

  auto* world = app.add_subcommand("world", "write the MuJoCo world as MJCF");
  std::string world_scenario, world_export;
  world->add_option("--scenario", world_scenario, "place this scenario's boxes and start pose")->transform(cli::input_file());
  world->add_option("--export", world_export, "output .xml file")->required();

  auto* terrain = app.add_subcommand("terrain", "generate the curriculum terrain and path library, draw them");
  std::string terrain_out = "out/terrain";
  int max_paths = 300;
  bool terrain_json = false;
  terrain->add_option("--out", terrain_out, "output directory");
  terrain->add_option("--max-paths", max_paths, "paths drawn")->check(CLI::NonNegativeNumber);
  terrain->add_flag("--json", terrain_json, "also write terrain.json");

  auto* rollout = app.add_subcommand("rollout", "run the scripted controller on a scenario, record and draw it");
  std::string rollout_scenario, rollout_out = "out/rollout";
  std::uint64_t rollout_seed = 0;
  double rollout_duration = 0.0, snapshot_s = 5.0;
  std::string rollout_method = "scripted", rollout_policy;
  rollout->add_option("--scenario", rollout_scenario, "scenario file")->transform(cli::input_file())->required();
  rollout->add_option("--method", rollout_method, "scripted, ppo or mappo")
      ->check(CLI::IsMember({"ppo", "mappo", "scripted"}));
  rollout->add_option("--policy", rollout_policy, "checkpoint (.pt) for --method ppo or mappo")->transform(cli::input_file());
  rollout->add_option("--out", rollout_out, "output directory");
  rollout->add_option("--seed", rollout_seed, "trial seed (start jitter, noise)");
  rollout->add_option("--duration", rollout_duration, "override the scenario's duration [s]")->check(CLI::PositiveNumber);
  rollout->add_option("--snapshot-every", snapshot_s, "footprint drawn every this many seconds")
      ->check(CLI::PositiveNumber);

  auto* bench = app.add_subcommand("bench", "benchmarks");
  bench->require_subcommand(1);
  auto* bench_env_cmd = bench->add_subcommand("env", "high-level env throughput next to bare mj_step");
  std::string bench_scenario = "configs/scenarios/boxes.yaml", bench_json;
  bool bench_curriculum = false;
  EnvBenchOptions bopt;
  bench_env_cmd->add_option("--scenario", bench_scenario, "world to step")->transform(cli::input_file());
  bench_env_cmd->add_flag("--curriculum", bench_curriculum, "step the training curriculum instead");
  bench_env_cmd->add_option("--envs", bopt.envs, "envs per measurement")->check(CLI::Range(1, 100000));
  bench_env_cmd->add_option("--steps", bopt.steps, "high-level steps per measurement")->check(CLI::Range(1, 10000000));
  bench_env_cmd->add_option("--repeats", bopt.repeats, "interleaved repetitions; figures are medians")
      ->check(CLI::Range(1, 100));
  bench_env_cmd->add_option("--memory-envs", bopt.memory_envs, "envs for the memory measurement (0 skips)")
      ->check(CLI::Range(0, 100000));
  cli::add_json_option(bench_env_cmd, bench_json);

  auto* train = app.add_subcommand("train", "train the high-level policy with PPO (or MAPPO) on the curriculum");
  std::string train_out;
  bool train_resume = false;
  int train_iterations = 0;
  train->add_option("--out", train_out, "run directory, e.g. runs/NAME")->required();
  train->add_flag("--resume", train_resume, "continue from the run's latest checkpoint");
  bool train_force = false;
  train->add_flag("--force", train_force, "replace the run already in --out (its log and checkpoints are removed)");
  train->add_option("--iterations", train_iterations, "override train.max_iterations")->check(CLI::PositiveNumber);
  std::string train_method = "ppo";
  train->add_option("--method", train_method, "ppo (centralized policy) or mappo (decentralized baseline)")
      ->check(CLI::IsMember({"ppo", "mappo"}));
  std::string train_task = "carry";
  train->add_option("--task", train_task, "carry (the high-level policy) or locomotion (the full-body robot's low level)")
      ->check(CLI::IsMember({"carry", "locomotion"}));
  std::string train_init;
  train->add_option("--init", train_init, "start from this checkpoint (fine-tuning; iterations count from 0)")->transform(cli::input_file());

  auto* eval = app.add_subcommand("eval", "evaluate a policy on a scenario over seeded trials");
  std::string eval_method = "ppo", eval_policy, eval_scenario, eval_json_out;
  int eval_trials = 100;
  double eval_duration = 0.0, eval_bar = 0.0;
  std::uint64_t eval_seed = 0;
  eval->add_option("--method", eval_method, "ppo, mappo, scripted or planner")
      ->check(CLI::IsMember({"ppo", "mappo", "scripted", "planner"}));
  cli::PlannerFlags eval_planner;
  eval->add_option("--samples", eval_planner.samples, "planner: roadmap configurations (default planner.n_samples)")
      ->check(CLI::PositiveNumber);
  eval->add_option("--map", eval_planner.map, "planner: local (height-map area) or full map knowledge")
      ->check(CLI::IsMember({"local", "full"}));
  eval->add_option("--execution", eval_planner.execution, "planner: kinematic (the paper's) or low_level")
      ->check(CLI::IsMember({"kinematic", "low_level"}));
  eval->add_option("--policy", eval_policy, "checkpoint (.pt) for --method ppo or mappo")->transform(cli::input_file());
  eval->add_option("--scenario", eval_scenario, "scenario file")->transform(cli::input_file())->required();
  auto* eval_trials_opt = eval->add_option("--trials", eval_trials, "trials (planner: 10 unless given, as in the paper)")
                              ->check(CLI::Range(1, 100000));
  eval->add_option("--duration", eval_duration, "override the scenario's duration [s]")->check(CLI::PositiveNumber);
  eval->add_option("--bar-length", eval_bar, "override the bar length [m]")->check(CLI::PositiveNumber);
  eval->add_option("--seed", eval_seed, "seed of trial 0 (trial k uses seed + k)");
  cli::add_json_option(eval, eval_json_out);

  auto* bench_policy_cmd = bench->add_subcommand("policy", "one high-level decision next to a raw libtorch forward");
  std::string bench_policy_path, bench_policy_json;
  bench_policy_cmd->add_option("--policy", bench_policy_path, "checkpoint to time observation + policy with")->transform(cli::input_file());
  cli::add_json_option(bench_policy_cmd, bench_policy_json);

  auto* plan = app.add_subcommand("plan", "one trial of the configuration planner; draws its roadmap and path");
  std::string plan_scenario, plan_out = "out/plan";
  std::uint64_t plan_seed = 0;
  cli::PlannerFlags plan_flags;
  plan->add_option("--scenario", plan_scenario, "scenario file")->transform(cli::input_file())->required();
  plan->add_option("--samples", plan_flags.samples, "roadmap configurations (default planner.n_samples)")
      ->check(CLI::PositiveNumber);
  plan->add_option("--map", plan_flags.map, "local (height-map area, receding horizon) or full")
      ->check(CLI::IsMember({"local", "full"}));
  plan->add_option("--execution", plan_flags.execution, "kinematic (the paper's) or low_level (through the env)")
      ->check(CLI::IsMember({"kinematic", "low_level"}));
  plan->add_option("--seed", plan_seed, "trial seed (start jitter, sampling)");
  plan->add_option("--out", plan_out, "output directory");

  auto* bench_planner_cmd = bench->add_subcommand("planner", "one re-plan next to a bare OMPL PRM of the same size");
  int bench_planner_samples = 1500, bench_planner_repeats = 11;
  std::string bench_planner_json;
  bench_planner_cmd->add_option("--samples", bench_planner_samples, "roadmap configurations")->check(CLI::PositiveNumber);
  bench_planner_cmd->add_option("--repeats", bench_planner_repeats, "timed plans")->check(CLI::PositiveNumber);
  cli::add_json_option(bench_planner_cmd, bench_planner_json);
  auto* bench_loco_cmd =
      bench->add_subcommand("locomotion", "the full-body robot's velocity tracking, falls and step responses");
  std::string bench_loco_policy, bench_loco_json, bench_loco_figure;
  double bench_loco_fall_s = 1000.0;
  bench_loco_cmd->add_option("--policy", bench_loco_policy, "frozen locomotion policy (.mlp; default locomotion.policy)")->transform(cli::input_file());
  bench_loco_cmd->add_option("--fall-seconds", bench_loco_fall_s, "simulated seconds of random commands for the fall count")
      ->check(CLI::NonNegativeNumber);
  bench_loco_cmd->add_option("--figure", bench_loco_figure, "step-response figure (.svg or .png)");
  cli::add_json_option(bench_loco_cmd, bench_loco_json);

  auto* sysid = app.add_subcommand("sysid", "fit the reduced-order model's lag, limits and noise to the full-body robot");
  std::string sysid_policy, sysid_json;
  sysid->add_option("--policy", sysid_policy, "frozen locomotion policy (.mlp; default locomotion.policy)")->transform(cli::input_file());
  cli::add_json_option(sysid, sysid_json);

  auto* plot = app.add_subcommand("plot", "draw a training run's learning curves");
  std::string plot_run;
  plot->add_option("run", plot_run, "run directory holding log.csv")->required();

  auto* report = app.add_subcommand("report", "evaluate a policy on the paper's scenarios and write the table");
  std::string report_method = "ppo", report_policy, report_out = "out/report";
  int report_trials = 100;
  std::uint64_t report_seed = 0;
  bool report_no_gen = false;
  report->add_option("--method", report_method, "ppo, mappo or scripted")
      ->check(CLI::IsMember({"ppo", "mappo", "scripted"}));
  report->add_option("--policy", report_policy, "checkpoint (.pt) for --method ppo or mappo")->transform(cli::input_file());
  report->add_option("--trials", report_trials, "trials per scenario")->check(CLI::Range(1, 100000));
  report->add_option("--seed", report_seed, "seed of trial 0");
  report->add_option("--out", report_out, "output directory");
  report->add_flag("--no-generalization", report_no_gen, "only the paper's three scenarios");
  ReportMethods report_with;
  bool report_no_planners = false;
  report->add_option("--mappo", report_with.mappo_policy, "MAPPO checkpoint for the MAPPO column")->transform(cli::input_file());
  report->add_flag("--no-planners", report_no_planners, "leave out the planner columns");
  report->add_option("--planner-trials", report_with.planner_trials, "trials per planner cell (the paper: 10)")
      ->check(CLI::Range(1, 100000));
  report->add_option("--planner-execution", report_with.planner_execution, "kinematic (the paper's) or low_level")
      ->check(CLI::IsMember({"kinematic", "low_level"}));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::fprintf(stderr, "tandem: error: %s (tandem [VERB] --help lists the flags)\n", e.what());
    return 2;
  }
  cli::set_config_overrides(config_overrides);
  try {
    if (*check) return run_check(config, check_scenarios);
    if (*world) return run_world(config, world_scenario, world_export);
    if (*terrain) return run_terrain(config, terrain_out, max_paths, terrain_json);
    if (*rollout) return run_rollout_verb(config, rollout_scenario, rollout_out, rollout_seed, rollout_duration, snapshot_s,
                                           rollout_method, rollout_policy);
    if (*train) {
      return run_train(config, train_out, train_resume, train_force, train_iterations, train_method, train_task, train_init, command_line(argc, argv));
    }
    if (*eval && eval_method == "planner")
      return cli::run_eval_planner(config, eval_scenario, eval_planner, eval_trials_opt->count() > 0 ? eval_trials : 10,
                                   eval_seed, eval_json_out);
    if (*eval)
      return run_eval(config, eval_method, eval_policy, eval_scenario, eval_trials, eval_duration, eval_seed,
                      eval_json_out, eval_bar);
    if (*bench_policy_cmd) return run_bench_policy(config, bench_policy_path, bench_policy_json);
    if (*plot) return run_plot(plot_run);
    if (*sysid) return cli::run_sysid(config, sysid_policy, sysid_json);
    if (*plan) return cli::run_plan(config, plan_scenario, plan_flags, plan_seed, plan_out);
    if (*bench_loco_cmd)
      return cli::run_bench_locomotion(config, bench_loco_policy, bench_loco_fall_s, bench_loco_figure, bench_loco_json);
    if (*bench_planner_cmd) {
      const std::string js = bench_planner_cmd->count("--json") ? (bench_planner_json.empty() ? "-" : bench_planner_json) : "";
      return cli::run_bench_planner(config, bench_planner_samples, bench_planner_repeats, js);
    }
    if (*report) {
      report_with.planners = !report_no_planners;
      return run_report(config, report_method, report_policy, report_trials, report_seed, report_out, !report_no_gen,
                        command_line(argc, argv), report_with);
    }
    if (*bench_env_cmd) {
      const std::string js = bench_env_cmd->count("--json") ? (bench_json.empty() ? "-" : bench_json) : "";
      return run_bench_env(config, bench_scenario, bench_curriculum, bopt, js);
    }
  } catch (const UserError& e) {
    std::fprintf(stderr, "tandem: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
