#include "report/benchmark_report.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>

#include "core/error.h"
#include "core/io.h"
#include "core/text.h"
#include "report/report.h"
#include "viz/figures.h"

namespace tandem {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

/// Seconds between drawn footprints in the class figures.
constexpr double kSnapshotEveryS = 4.0;

std::string category_of(const BenchmarkCell& c) { return c.category.empty() ? "unclassified" : c.category; }

/// Trial-weighted means of finite values: sum(w x) / sum(w) over finite x; NaN when none.
struct WeightedMean {
  double sum = 0.0, weight = 0.0;
  void add(double x, double w) {
    if (std::isfinite(x)) sum += w * x, weight += w;
  }
  double value() const { return weight > 0.0 ? sum / weight : std::numeric_limits<double>::quiet_NaN(); }
};

ClassSummary pool(const std::string& category, const std::string& method, const std::vector<const EvalResult*>& rs) {
  ClassSummary s;
  s.category = category;
  s.method = method;
  WeightedMean spl, spl_cf, ratio;
  for (const EvalResult* r : rs) {
    ++s.scenarios;
    s.trials += r->trials;
    s.successes += static_cast<int>(std::lround(r->success_rate * r->trials));
    s.collision_free += static_cast<int>(std::lround(r->collision_free_success_rate * r->trials));
    spl.add(r->spl, r->trials);
    spl_cf.add(r->spl_collision_free, r->trials);
    ratio.add(r->agent_path_ratio, r->length_object.n);
    s.worst_collision_free = std::min(s.worst_collision_free, r->collision_free_success_rate);
  }
  if (s.trials > 0) {
    s.success_rate = static_cast<double>(s.successes) / s.trials;
    s.collision_free_success_rate = static_cast<double>(s.collision_free) / s.trials;
  }
  s.success_rate_ci95 = wilson_interval(s.successes, s.trials);
  s.collision_free_success_rate_ci95 = wilson_interval(s.collision_free, s.trials);
  s.spl = spl.value();
  s.spl_collision_free = spl_cf.value();
  s.agent_path_ratio = ratio.value();
  return s;
}

/// Values in order of first appearance.
template <typename F>
std::vector<std::string> ordered(const std::vector<BenchmarkCell>& cells, F key) {
  std::vector<std::string> out;
  for (const BenchmarkCell& c : cells)
    if (std::find(out.begin(), out.end(), key(c)) == out.end()) out.push_back(key(c));
  return out;
}

std::string pct(double v) { return std::isfinite(v) ? fmt::format("{:.1f}", 100.0 * v) : "--"; }
std::string num(double v, int digits) { return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : "--"; }
json finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json summary_json(const ClassSummary& s) {
  return {{"class", s.category},
          {"method", s.method},
          {"scenarios", s.scenarios},
          {"trials", s.trials},
          {"success_rate", s.success_rate},
          {"success_rate_ci95", {s.success_rate_ci95.lo, s.success_rate_ci95.hi}},
          {"collision_free_success_rate", s.collision_free_success_rate},
          {"collision_free_success_rate_ci95",
           {s.collision_free_success_rate_ci95.lo, s.collision_free_success_rate_ci95.hi}},
          {"worst_scenario_collision_free", s.worst_collision_free},
          {"spl", finite(s.spl)},
          {"spl_collision_free", finite(s.spl_collision_free)},
          {"agent_path_ratio", finite(s.agent_path_ratio)}};
}

}  // namespace

std::vector<ClassSummary> summarize_benchmark(const std::vector<BenchmarkCell>& cells) {
  const auto methods = ordered(cells, [](const BenchmarkCell& c) { return c.result.method; });
  auto classes = ordered(cells, category_of);
  classes.push_back("overall");
  std::vector<ClassSummary> out;
  for (const std::string& category : classes)
    for (const std::string& method : methods) {
      std::vector<const EvalResult*> rs;
      for (const BenchmarkCell& c : cells)
        if (c.result.method == method && (category == "overall" || category_of(c) == category)) rs.push_back(&c.result);
      if (!rs.empty()) out.push_back(pool(category, method, rs));
    }
  return out;
}

void write_benchmark_report(const std::vector<BenchmarkCell>& cells, const std::vector<Scenario>& scenarios,
                            const std::string& figure_method, double base_length, double base_width,
                            const std::string& command, const std::string& out_dir) {
  const fs::path dir(out_dir);
  std::error_code ec;
  fs::create_directories(dir / "figures", ec);
  if (ec) throw UserError(fmt::format("cannot create {}: {}", (dir / "figures").string(), ec.message()));
  const std::vector<ClassSummary> summaries = summarize_benchmark(cells);
  const auto methods = ordered(cells, [](const BenchmarkCell& c) { return c.result.method; });

  // Markdown: per class, each method's collision-free success [95 % CI], success, SPL; then every scenario.
  std::string md = "# Hard benchmark\n\n`" + command + "`\n\n";
  md +=
      "Collision-free success % [95 % Wilson interval] / success % / collision-free SPL, pooled over the class's "
      "trials; `worst` is the class's lowest scenario collision-free %; `walk` the agents' path over the "
      "object's.\n\n| class |";
  for (const std::string& m : methods) md += fmt::format(" {} CF-SR | SR | CF-SPL | worst | walk |", m);
  md += "\n| --- |";
  for (std::size_t k = 0; k < methods.size(); ++k) md += " --- | --- | --- | --- | --- |";
  md += "\n";
  for (const std::string& category : [&] {
         auto c = ordered(cells, category_of);
         c.push_back("overall");
         return c;
       }()) {
    md += "| " + (category == "overall" ? "**overall**" : category) + " |";
    for (const std::string& m : methods) {
      const auto s = std::find_if(summaries.begin(), summaries.end(),
                                  [&](const ClassSummary& x) { return x.category == category && x.method == m; });
      if (s == summaries.end()) {
        md += " | | | | |";
        continue;
      }
      md += fmt::format(" {} [{}, {}] | {} | {} | {} | {} |", pct(s->collision_free_success_rate),
                        pct(s->collision_free_success_rate_ci95.lo), pct(s->collision_free_success_rate_ci95.hi),
                        pct(s->success_rate), num(s->spl_collision_free, 3), pct(s->worst_collision_free),
                        num(s->agent_path_ratio, 2));
    }
    md += "\n";
  }
  md +=
      "\n## Per scenario\n\n| scenario | class | method | trials | SR % | CF-SR % | shortest m | object path m | SPL | "
      "CF-SPL | walk | time s |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  std::string csv =
      "scenario,class,method,trials,success_rate,collision_free_success_rate,shortest_route_m,object_path_m,spl,"
      "spl_collision_free,agent_path_ratio,time_to_goal_s\n";
  json per = json::array();
  for (const BenchmarkCell& c : cells) {
    const EvalResult& r = c.result;
    md += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", r.scenario, category_of(c),
                      r.method, r.trials, pct(r.success_rate), pct(r.collision_free_success_rate),
                      num(r.shortest_route_m, 2), num(r.length_object.mean, 2), num(r.spl, 3),
                      num(r.spl_collision_free, 3), num(r.agent_path_ratio, 2), num(r.time_to_goal.mean, 1));
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", r.scenario, category_of(c), r.method, r.trials,
                       r.success_rate, r.collision_free_success_rate, r.shortest_route_m, r.length_object.mean, r.spl,
                       r.spl_collision_free, r.agent_path_ratio, r.time_to_goal.mean);
    json j = eval_result_json(r);
    j["class"] = category_of(c);
    per.push_back(std::move(j));
  }
  json sums = json::array();
  for (const ClassSummary& s : summaries) sums.push_back(summary_json(s));
  write_file_atomic((dir / "benchmark.md").string(), md);
  write_file_atomic((dir / "benchmark.csv").string(), csv);
  write_file_atomic((dir / "benchmark.json").string(),
                    json_text(json{{"command", command}, {"classes", sums}, {"scenarios", per}}, 1) + "\n");

  // One figure per class: figure_method's first trial on the class's first scenario.
  std::map<std::string, bool> drawn;
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const BenchmarkCell& c = cells[k];
    if (c.result.method != figure_method || drawn[category_of(c)] || c.result.rollouts.empty()) continue;
    drawn[category_of(c)] = true;
    const Scenario* sc = nullptr;
    for (const Scenario& s : scenarios)
      if (s.name == c.result.scenario) sc = &s;
    TANDEM_CHECK(sc != nullptr, "a benchmark cell's scenario is among the scenarios");
    const RolloutResult& roll = c.result.rollouts.front();
    const std::string label =
        fmt::format("{}, trial 0, {}{}", figure_method, roll.success ? "goal" : end_reason_name(roll.reason),
                    roll.success ? (roll.collision_free ? ", collision-free" : ", with contact") : "");
    draw_rollout_figure((dir / "figures" / (category_of(c) + ".png")).string(), *sc,
                        to_trajectory(roll, c.result.bar_length, base_length, base_width), kSnapshotEveryS, label);
  }
}

}  // namespace tandem
