#include "report_verbs.h"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/config.h"
#include "eval/evaluate.h"
#include "planner_verbs.h"
#include "core/error.h"
#include "core/io.h"
#include "core/text.h"
#include "env/observation.h"
#include "report/benchmark_report.h"
#include "report/report.h"
#include "report/runs_report.h"
#include "train/run_identity.h"
#include "scenarios/scenario.h"
#include "viz/curves.h"

namespace tandem::cli {
namespace {

namespace fs = std::filesystem;

/// The training logs `tandem plot PATH` draws: PATH itself when it is a file; PATH/log.csv when PATH is a run
/// directory; else every PATH/*.log.csv (the logs shipped beside the policies in models/), sorted.
std::vector<fs::path> plot_logs(const fs::path& path) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) return {path};
  if (!fs::is_directory(path, ec))
    throw UserError(
        fmt::format("plot: '{}' is neither a training log (log.csv, NAME.log.csv) nor a directory holding "
                    "one (a `tandem train --out` run, or models/)",
                    path.string()));
  if (fs::is_regular_file(path / "log.csv", ec)) return {path / "log.csv"};
  std::vector<fs::path> logs;
  for (auto it = fs::directory_iterator(path, ec); !ec && it != fs::directory_iterator(); it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::error_code entry;  // a log whose status cannot be read (a link loop) is kept: its reader names the cause
    if (name.size() > 8 && name.ends_with(".log.csv") && (it->is_regular_file(entry) || entry))
      logs.push_back(it->path());
  }
  if (logs.empty())
    throw UserError(
        fmt::format("plot: directory '{}' holds no log.csv and no NAME.log.csv (a `tandem train --out` "
                    "run holds log.csv, models/ holds one NAME.log.csv per shipped policy)",
                    path.string()));
  std::sort(logs.begin(), logs.end());
  return logs;
}

/// Draws the learning curves of each log of `path` (plot_logs) as PNG and SVG: learning_curves.{png,svg} for a
/// run's log.csv, NAME.learning_curves.{png,svg} for NAME.log.csv; into `out_dir`, or beside each log.
int run_plot(const std::string& path, const std::string& out_dir) {
  if (!out_dir.empty()) make_dir(out_dir);
  for (const fs::path& log : plot_logs(path)) {
    const std::string name = log.filename().string();
    const std::string stem = name.ends_with(".log.csv") ? name.substr(0, name.size() - 8) + "." : "";
    const fs::path dir = out_dir.empty() ? log.parent_path() : fs::path(out_dir);
    for (const char* ext : {"png", "svg"}) {
      const fs::path out = dir / (stem + "learning_curves." + ext);
      draw_learning_curves(log.string(), out.string());
      std::printf("wrote %s\n", out.c_str());
    }
  }
  return 0;
}

/// Which methods a report compares beside the policy under test.
struct ReportMethods {
  std::string mappo_policy;  ///< a MAPPO checkpoint for the MAPPO column ("" leaves it out)
  bool planners = true;      ///< the planner columns: local 100, local 1500, full 1500
  int planner_trials = 10;   ///< the paper's 10 planner trials
  std::string planner_execution = "kinematic";
};

/// One evaluation of a report: a scenario file (a bar length > 0 overrides its own) and a method.
struct Job {
  std::string file;
  double bar_length;
  bool main;
  std::string method;  ///< "policy", "mappo" or "planner"
  PlannerFlags planner{};
};

/// The .yaml files in directory `dir` (none when it is no directory), sorted; `what` names it in errors.
std::vector<std::string> yaml_files_in(const std::string& dir, const std::string& what) {
  std::vector<std::string> files;
  if (path_kind(dir, what) != PathKind::kDirectory) return files;
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (it->path().extension() == ".yaml") files.push_back(it->path().string());
  if (ec) throw UserError(fmt::format("{} '{}': cannot list it: {}", what, dir, ec.message()));
  std::sort(files.begin(), files.end());
  return files;
}

std::string scenario_file(const std::string& name) { return resolve_input("configs/scenarios/" + name + ".yaml"); }

/// The scenario of `job`, its bar length overridden (and named "_L<length>") when the job gives one.
Scenario job_scenario(const Job& job) {
  Scenario sc = load_scenario(job.file);
  if (job.bar_length > 0.0) {
    sc.bar_length = job.bar_length;
    sc.name += fmt::format("_L{:.1f}", job.bar_length);
  }
  return sc;
}

Job planner_job(const ReportMethods& with, const std::string& file, const char* map, int samples) {
  return Job{file, 0.0, true, "planner", PlannerFlags{samples, map, with.planner_execution}};
}

/// The report's jobs, in the paper's column order: MAPPO, planner local 100, local 1500, ours, planner full
/// 1500 per scenario; then the generalization runs of the policy under test.
std::vector<Job> report_jobs(const ReportMethods& with, bool mappo, bool generalization) {
  std::vector<Job> jobs;
  for (const std::string& file : {scenario_file("empty"), scenario_file("corridor"), scenario_file("boxes")}) {
    if (mappo) jobs.push_back({file, 0.0, true, "mappo"});
    if (with.planners) {
      jobs.push_back(planner_job(with, file, "local", 100));
      jobs.push_back(planner_job(with, file, "local", 1500));
    }
    jobs.push_back({file, 0.0, true, "policy"});
    if (with.planners) jobs.push_back(planner_job(with, file, "full", 1500));
  }
  if (generalization) {
    for (const auto& [name, bar] : std::vector<std::pair<std::string, double>>{{"corridor_3p0", 0.0},
                                                                               {"corridor_2p5", 0.0},
                                                                               {"corridor_2p0", 0.0},
                                                                               {"dynamic", 0.0},
                                                                               {"boxes", 1.5},
                                                                               {"boxes", 2.5},
                                                                               {"boxes_mirror", 0.0}})
      jobs.push_back({scenario_file(name), bar, false, "policy"});
    // The probe scenarios (configs/probe/README.md): never trained or selected on.
    std::vector<std::string> probes;
    const std::string probe_dir = resolve_input("configs/probe");
    for (const std::string& f : yaml_files_in(probe_dir, "configs/probe")) probes.push_back(f);
    std::sort(probes.begin(), probes.end());
    for (const std::string& f : probes) jobs.push_back({f, 0.0, false, "policy"});
  }
  return jobs;
}

struct ReportFlags {
  std::string method = "ppo", policy, out = "out/report";
  std::string benchmark;     ///< --benchmark DIR: every scenario of DIR, pooled by class
  std::string label;         ///< --label: the policy's column name in a benchmark report (default: --method)
  std::string mappo_config;  ///< --mappo-config: the config the MAPPO checkpoint observes under (default: --config)
  bool route = false;        ///< --route: a benchmark column of the policy under the global route
  bool explored = false;     ///< --explored-route: a column of the policy under the route over what it has seen
  std::vector<std::string> runs;  ///< --runs: training run directories, evaluated one after another
  int checkpoint = 0;             ///< --checkpoint N: each run's model_N.pt instead of latest.pt
  int trials = 100;
  std::uint64_t seed = 0;
  bool no_generalization = false, no_planners = false;
  ReportMethods with;
};

int run_report(const std::string& config_path, const ReportFlags& f, const std::string& command) {
  if (f.checkpoint > 0)
    throw UserError("report: --checkpoint picks a checkpoint of each --runs directory; give --runs");
  const Config cfg = load_cli_config(config_path);
  ReportMethods with = f.with;
  with.planners = !f.no_planners;
  const LoadedPolicy policy = load_policy(cfg, f.method, f.policy, 0.0);
  const LoadedPolicy mappo =
      with.mappo_policy.empty() ? LoadedPolicy{} : load_policy(cfg, "mappo", with.mappo_policy, 0.0);
  const PaperResults paper = load_paper_results(resolve_input("configs/paper_results.yaml"));
  ReportInput in;
  in.policy_path = f.policy + (with.mappo_policy.empty() ? "" : ", MAPPO: " + with.mappo_policy);
  in.command = command;
  in.base_length = cfg.system.base_length;
  in.base_width = cfg.system.base_width;
  const std::vector<Job> jobs = report_jobs(with, static_cast<bool>(mappo.fn), !f.no_generalization);
  const auto boxes_planner = [&](const char* map) {
    return planner_method_name(cfg, planner_job(with, scenario_file("boxes"), map, 1500).planner.options());
  };
  in.figure_methods = {"mappo", boxes_planner("local"), f.method, boxes_planner("full")};

  Scenario boxes;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& job = jobs[k];
    const Scenario sc = job_scenario(job);
    if (job.file == scenario_file("boxes") && job.main) boxes = sc;
    EvalResult r;
    if (job.method == "planner") {
      r = evaluate_planner(cfg, sc, job.planner.options(), with.planner_trials, f.seed);
    } else {
      const LoadedPolicy& p = job.method == "mappo" ? mappo : policy;
      r = evaluate(cfg, sc, p.fn, job.method == "mappo" ? "mappo" : f.method, f.trials, f.seed, cfg.num_threads);
      r.decisions_per_s = measure_decision_rate(cfg, sc, p.fn, 1000);
    }
    const double done_s = since(t0);
    std::printf(
        "[%zu/%zu] %-14s %-20s L %.1f m: success %5.1f%%, collision-free %5.1f%%, L_obj %.2f +- %.2f m | ETA %.0f s\n",
        k + 1, jobs.size(), sc.name.c_str(), r.method.c_str(), r.bar_length, 100.0 * r.success_rate,
        100.0 * r.collision_free_success_rate, r.length_object.mean, r.length_object.std,
        done_s / (k + 1) * (jobs.size() - k - 1));
    std::fflush(stdout);
    (job.main ? in.main : in.generalization).push_back(std::move(r));
  }
  write_report(in, paper, boxes, f.out);
  std::printf("wrote %s/report.md, report.csv, report.json, boxes_trajectories.png/.svg\n", f.out.c_str());
  return 0;
}

/// The checkpoint of run directory `run` (latest.pt, or model_N.pt for N > 0) and its method from meta.json
/// (`fallback` when the run has none).
std::pair<std::string, std::string> run_checkpoint(const std::string& run, int n, const std::string& fallback) {
  const fs::path dir(run);
  if (path_kind(run, "report --runs") != PathKind::kDirectory)
    throw UserError(fmt::format("report --runs: '{}' is not a directory", run));
  const fs::path ckpt = dir / (n > 0 ? fmt::format("model_{}.pt", n) : std::string("latest.pt"));
  if (path_kind(ckpt.string(), "report --runs") == PathKind::kMissing)
    throw UserError(
        fmt::format("report --runs: run '{}' has no {} (a `tandem train --out` directory holds "
                    "latest.pt and model_N.pt)",
                    run, ckpt.filename().string()));
  std::string method = fallback;
  const fs::path meta = dir / "meta.json";
  if (path_kind(meta.string(), "report --runs") != PathKind::kMissing) {
    const nlohmann::json j = nlohmann::json::parse(read_user_file(meta.string(), kJsonFile), nullptr, false);
    if (j.is_discarded() || !j.is_object())
      throw UserError(fmt::format("report --runs: {} is not a JSON object", meta.string()));
    if (j.contains("method")) {
      if (!j["method"].is_string() || (j["method"] != "ppo" && j["method"] != "mappo"))
        throw UserError(fmt::format("report --runs: {}: method must be \"ppo\" or \"mappo\", got {}", meta.string(),
                                    json_text(j["method"])));
      method = j["method"].get<std::string>();
    }
  }
  return {ckpt.string(), method};
}

/// The config a run's policy was built with: the run's resolved config.yaml (written by `tandem train`) when it
/// has one, else `eval_cfg`. The run's networks come from it; the evaluation runs under `eval_cfg`, whose
/// observation must be the one the run was trained on.
Config policy_config(const Config& eval_cfg, const std::string& run) {
  const fs::path resolved = fs::path(run) / "config.yaml";
  if (path_kind(resolved.string(), "report --runs") == PathKind::kMissing ||
      read_user_file(resolved.string(), kYamlFile).rfind("# resolved from ", 0) != 0)
    return eval_cfg;
  const Config net = load_config(resolved.string());
  const int trained = ObsLayout::from_config(net.observation).dim();
  const int evaluated = ObsLayout::from_config(eval_cfg.observation).dim();
  if (trained != evaluated)
    throw UserError(
        fmt::format("report --runs: run '{}' observes {} entries ({}), the evaluation config {}: give "
                    "--config a config with the run's observation section",
                    run, trained, resolved.string(), evaluated));
  return net;
}

/// `tandem report --runs A B ...`: each run's checkpoint on the report's policy scenarios, then mean ± std.
int run_runs_report(const std::string& config_path, const ReportFlags& f, const std::string& command) {
  if (!f.policy.empty() || !f.with.mappo_policy.empty())
    throw UserError("report: --runs evaluates each run's own checkpoint; it takes neither --policy nor --mappo");
  const Config cfg = load_cli_config(config_path);
  std::vector<RunEvaluation> runs;
  for (const std::string& run : f.runs) {
    const auto [ckpt, method] = run_checkpoint(run, f.checkpoint, f.method);
    runs.push_back({run, ckpt, method, {}});
  }
  // Without planners and MAPPO every job is the policy's; each scenario is read once for all runs.
  std::vector<Scenario> scenarios;
  for (const Job& job : report_jobs(ReportMethods{"", false, 0, ""}, false, !f.no_generalization))
    scenarios.push_back(job_scenario(job));
  const std::size_t total = runs.size() * scenarios.size();
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t done = 0;
  // The runs are pooled only when they are one recipe: the same method and the same resolved config but for the
  // seed (checked before any is evaluated).
  for (std::size_t i = 0; i < runs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j) {
      std::error_code ec;
      if (fs::equivalent(runs[i].run, runs[j].run, ec))
        throw UserError(
            fmt::format("report --runs: '{}' and '{}' are the same run (each run counts once in the "
                        "mean ± std)",
                        runs[j].run, runs[i].run));
    }
  std::vector<Config> nets;
  for (const RunEvaluation& run : runs) nets.push_back(policy_config(cfg, run.run));
  for (std::size_t k = 1; k < runs.size(); ++k) {
    const RunEvaluation &a = runs.front(), &b = runs[k];
    const auto recipe = [&](std::size_t i) {
      // policy_config falls back to the evaluation config for a run without its own config.yaml.
      return nets[i].source == cfg.source ? std::string() : recipe_identity(nets[i].resolved_yaml, runs[i].method);
    };
    if (a.method != b.method)
      throw UserError(
          fmt::format("report --runs: run '{}' was trained with {} and run '{}' with {}: their mean ± std "
                      "would mix two methods; report each method's runs on their own",
                      a.run, a.method, b.run, b.method));
    const std::string ra = recipe(0), rb = recipe(k);
    if (ra.empty() != rb.empty())
      throw UserError(
          fmt::format("report --runs: run '{}' has {} config.yaml and run '{}' {}: their recipes cannot be "
                      "compared, so they are not pooled",
                      a.run, ra.empty() ? "no" : "a", b.run, rb.empty() ? "none" : "has one"));
    const std::string diff = first_difference(rb, ra, "in " + b.run, "in " + a.run);
    if (!diff.empty())
      throw UserError(
          fmt::format("report --runs: runs '{}' and '{}' are different recipes (their config.yaml differ "
                      "beyond the seed: {}); report each recipe's runs on their own",
                      a.run, b.run, diff));
  }
  for (std::size_t i = 0; i < runs.size(); ++i) {
    RunEvaluation& run = runs[i];
    const Config& net = nets[i];
    const LoadedPolicy policy = load_policy(net, run.method, run.checkpoint, 0.0);
    for (const Scenario& sc : scenarios) {
      EvalResult r = evaluate(cfg, sc, policy.fn, run.method, f.trials, f.seed, cfg.num_threads);
      ++done;
      std::printf("[%zu/%zu] %-24s %-18s success %5.1f%%, collision-free %5.1f%%, L_obj %.2f m | ETA %.0f s\n", done,
                  total, run.run.c_str(), sc.name.c_str(), 100.0 * r.success_rate,
                  100.0 * r.collision_free_success_rate, r.length_object.mean, since(t0) / done * (total - done));
      std::fflush(stdout);
      r.rollouts.clear();
      run.results.push_back(std::move(r));
    }
  }
  const std::vector<RunsSummaryRow> rows = write_runs_report(runs, command, f.out);
  std::printf("\n");
  for (std::size_t k = 0; k < runs.size(); ++k)
    std::printf("run %zu: %s (%s, %s)\n", k + 1, runs[k].run.c_str(), runs[k].checkpoint.c_str(),
                runs[k].method.c_str());
  std::printf("\n%s\nwrote %s/runs.md, runs.csv, runs.json\n", runs_markdown_table(runs, rows).c_str(), f.out.c_str());
  return 0;
}

/// `tandem report --benchmark DIR`: the policy (and, with --route, the policy under the global route), MAPPO and the
/// full-map planner on every scenario of DIR, then benchmark.md/.csv/.json and a figure per class.
int run_benchmark_report(const std::string& config_path, const ReportFlags& f, const std::string& command) {
  const Config cfg = load_cli_config(config_path);
  std::vector<std::string> files;
  const std::string dir = resolve_input(f.benchmark);
  if (path_kind(dir, "--benchmark") != PathKind::kDirectory)
    throw UserError("report: --benchmark " + f.benchmark + " is not a directory");
  files = yaml_files_in(dir, "--benchmark");
  if (files.empty()) throw UserError("report: --benchmark " + f.benchmark + " holds no .yaml scenario");
  std::vector<Scenario> scenarios;
  for (const std::string& file : files) scenarios.push_back(load_scenario(file));
  const std::string label = f.label.empty() ? f.method : f.label;
  const LoadedPolicy policy = load_policy(cfg, f.method, f.policy, 0.0);
  std::optional<Config> mappo_cfg;
  LoadedPolicy mappo;
  if (!f.with.mappo_policy.empty()) {
    mappo_cfg = f.mappo_config.empty() ? cfg : load_cli_config(f.mappo_config);
    mappo = load_policy(*mappo_cfg, "mappo", f.with.mappo_policy, 0.0);
  }
  const bool planner = !f.no_planners;
  const PlannerTrialOptions planner_options = PlannerFlags{0, "full", f.with.planner_execution}.options();
  const std::size_t per = 1 + (f.route ? 1 : 0) + (f.explored ? 1 : 0) + (mappo.fn ? 1 : 0) + (planner ? 1 : 0);
  const std::size_t total = per * scenarios.size();
  std::vector<BenchmarkCell> cells;
  const auto t0 = std::chrono::steady_clock::now();
  const auto add = [&](const Scenario& sc, EvalResult r) {
    std::printf("[%zu/%zu] %-34s %-22s success %5.1f%%, collision-free %5.1f%%, CF-SPL %.3f | ETA %.0f s\n",
                cells.size() + 1, total, sc.name.c_str(), r.method.c_str(), 100.0 * r.success_rate,
                100.0 * r.collision_free_success_rate, r.spl_collision_free,
                since(t0) / static_cast<double>(cells.size() + 1) * static_cast<double>(total - cells.size() - 1));
    std::fflush(stdout);
    cells.push_back({sc.category, std::move(r)});
  };
  for (const Scenario& sc : scenarios) {
    EvalResult r = evaluate(cfg, sc, policy.fn, label, f.trials, f.seed, cfg.num_threads);
    add(sc, std::move(r));
    if (f.route) {
      EvalResult rr = evaluate(cfg, sc, policy.fn, label + "_route", f.trials, f.seed, cfg.num_threads, std::nullopt,
                               global_route_guide(cfg, sc));
      add(sc, std::move(rr));
    }
    if (f.explored)
      add(sc, evaluate(cfg, sc, policy.fn, label + "_explored", f.trials, f.seed, cfg.num_threads, std::nullopt,
                       explored_route_guide(cfg, sc)));
    if (mappo.fn) add(sc, evaluate(*mappo_cfg, sc, mappo.fn, "mappo", f.trials, f.seed, cfg.num_threads));
    if (planner) add(sc, evaluate_planner(cfg, sc, planner_options, f.with.planner_trials, f.seed));
  }
  write_benchmark_report(cells, scenarios, f.route ? label + "_route" : label, cfg.system.base_length,
                         cfg.system.base_width, command, f.out);
  std::printf("\n%s\nwrote %s/benchmark.md, benchmark.csv, benchmark.json, figures/\n",
              read_file((fs::path(f.out) / "benchmark.md").string()).substr(0, 6000).c_str(), f.out.c_str());
  return 0;
}

}  // namespace

void add_report_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* report = app.add_subcommand(
      "report", "evaluate a policy on the paper's scenarios and write the table (or several runs: mean ± std)");
  auto f = std::make_shared<ReportFlags>();
  report->add_option("--method", f->method, "ppo, mappo or scripted")
      ->check(CLI::IsMember({"ppo", "mappo", "scripted"}));
  report->add_option("--policy", f->policy, "checkpoint (.pt) for --method ppo or mappo")->transform(input_file());
  report->add_option("--trials", f->trials, "trials per scenario")->check(in_range(1, 100000));
  report->add_option("--seed", f->seed, "seed of trial 0")->check(seed_range());
  report->add_option("--out", f->out, "output directory");
  report->add_flag("--no-generalization", f->no_generalization, "only the paper's three scenarios");
  report->add_option("--mappo", f->with.mappo_policy, "MAPPO checkpoint for the MAPPO column")->transform(input_file());
  report->add_flag("--no-planners", f->no_planners, "leave out the planner columns");
  report->add_option("--planner-trials", f->with.planner_trials, "trials per planner cell (the paper: 10)")
      ->check(in_range(1, 100000));
  report->add_option("--planner-execution", f->with.planner_execution, "kinematic (the paper's) or low_level")
      ->check(CLI::IsMember({"kinematic", "low_level"}));
  report
      ->add_option("--runs", f->runs,
                   "training run directories: evaluate each one's latest.pt (meta.json's method) on the policy "
                   "scenarios and write runs.md/.csv/.json with mean ± std over the runs")
      ->expected(1, 1000);
  report->add_option("--checkpoint", f->checkpoint, "with --runs: each run's model_N.pt instead of latest.pt")
      ->check(in_range(1, 1000000));
  report->add_option("--benchmark", f->benchmark,
                     "a benchmark directory (configs/benchmark_hard): the policy, --mappo and the full-map planner on "
                     "each scenario, pooled by the scenarios' class: benchmark.md/.csv/.json and figures/");
  report->add_option("--label", f->label, "with --benchmark: the policy's column name (default: --method)");
  report
      ->add_option("--mappo-config", f->mappo_config,
                   "with --benchmark: the config the --mappo checkpoint observes under (default: --config)")
      ->transform(input_file());
  report->add_flag("--route", f->route, "with --benchmark: also the policy under the global route (eval --route)");
  report->add_flag("--explored-route", f->explored,
                   "with --benchmark: also the policy under the route over the boxes it has seen (eval --route "
                   "explored)");
  verbs.add(report, [&inv, f] {
    if (!f->benchmark.empty()) {
      if (!f->runs.empty()) throw UserError("report: --benchmark and --runs exclude each other");
      return run_benchmark_report(inv.config, *f, inv.command);
    }
    if (!f->label.empty() || !f->mappo_config.empty() || f->route || f->explored)
      throw UserError("report: --label, --mappo-config, --route and --explored-route go with --benchmark");
    return f->runs.empty() ? run_report(inv.config, *f, inv.command) : run_runs_report(inv.config, *f, inv.command);
  });
}

void add_plot_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs) {
  auto* plot = app.add_subcommand(
      "plot",
      "draw a training run's learning curves: tandem plot runs/NAME, or a shipped run's log, e.g. tandem plot "
      "models/ppo_centralized.log.csv --out out/plots");
  auto run = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  plot->add_option("run", *run,
                   "a run directory holding log.csv, a log file (log.csv, NAME.log.csv), or a directory of "
                   "NAME.log.csv files (models/: one figure per log)")
      ->required();
  plot->add_option("--out", *out, "directory of the figures (default: beside each log)");
  verbs.add(plot, [run, out] { return run_plot(*run, *out); });
}

}  // namespace tandem::cli
