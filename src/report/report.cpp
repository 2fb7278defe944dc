#include "report/report.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <utility>

#include "core/error.h"
#include "core/io.h"
#include "core/text.h"
#include "core/yaml_reader.h"
#include "env/carry_env.h"

namespace tandem {
namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

constexpr const char* kOurPpo = "ppo";
constexpr const char* kPaperOurs = "ours";
constexpr double kDefaultBarLength = 2.0;      ///< [m] when neither the result nor the scenario gives one
constexpr double kFigureSnapshotEveryS = 5.0;  ///< footprints in the Boxes figure, as in the README figure
constexpr const char* kFigureStem = "boxes_trajectories";
constexpr const char* kNone = "--";  ///< a cell with no value, as in the paper

/// The paper's column headings, by paper method.
const std::map<std::string, std::string>& paper_method_titles() {
  static const std::map<std::string, std::string> titles{{"mappo", "MAPPO"},
                                                         {"planner_local_100", "Opt.-based local, n_samples 100"},
                                                         {"planner_local_1500", "Opt.-based local, n_samples 1500"},
                                                         {"ours", "Ours"},
                                                         {"planner_full_1500", "Opt.-based full, n_samples 1500"}};
  return titles;
}

void read_mean_std(const YamlMap& cell, const std::string& key, double& mean, double& sd) {
  const YamlMap m = cell.map(key);
  mean = m.number("mean", Bound::closed(0.0, 1e9));
  sd = m.number("std", Bound::closed(0.0, 1e9));
  m.finish();
}

std::string percent(double fraction) { return fmt::format("{:.0f}%", 100.0 * fraction); }

/// A rate with its 95 % interval in percent: "99% [94.6, 99.8]".
std::string rate_text(double fraction, const WilsonInterval& ci) {
  return fmt::format("{} [{:.1f}, {:.1f}]", percent(fraction), 100.0 * ci.lo, 100.0 * ci.hi);
}

/// The Markdown shows the command smoothness of RL methods (a planner's, when measured, only in CSV and JSON).
bool shows_action_metrics(const EvalResult& r) { return r.plans == 0 && r.action_metrics; }
std::string action_rate_text(const EvalResult& r) {
  return shows_action_metrics(r) ? fmt::format("{:.3f}", r.mean_action_rate) : kNone;
}
std::string at_bounds_text(const EvalResult& r) {
  return shows_action_metrics(r) ? fmt::format("{:.1f}%", 100.0 * r.fraction_at_bounds) : kNone;
}

std::string mean_std_text(double mean, double sd) { return fmt::format("{:.2f} ± {:.2f}", mean, sd); }

/// A rate as the paper prints it: "20 Hz", "1e-2 Hz", "2.5e-3 Hz"; "--" when not positive.
std::string frequency_text(double hz) {
  if (!std::isfinite(hz) || hz <= 0.0) return kNone;
  if (hz >= 100.0) return fmt::format("{:.0f} Hz", hz);
  if (hz >= 1.0) return fmt::format("{:.3g} Hz", hz);
  int e = static_cast<int>(std::floor(std::log10(hz)));
  double m = hz / std::pow(10.0, e);
  if (std::round(m * 10.0) >= 100.0) m = 1.0, ++e;
  if (std::abs(m - std::round(m)) < 0.05) return fmt::format("{}e{} Hz", static_cast<int>(std::round(m)), e);
  return fmt::format("{:.1f}e{} Hz", m, e);
}

/// The table's f: the re-planning rate of a planner, the control rate of an RL policy.
double table_frequency(const EvalResult& r) { return r.plans > 0 ? r.frequency_hz : r.control_rate_hz; }

std::string capitalised(std::string s) {
  if (!s.empty()) s[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[0])));
  return s;
}

/// "ours (paper X)" when the paper has a value, else "ours".
std::string beside(const std::string& ours, const std::optional<std::string>& paper) {
  return paper ? ours + " (paper " + *paper + ")" : ours;
}

std::string length_text(const MeanStd& m) { return m.n > 0 ? mean_std_text(m.mean, m.std) : kNone; }

/// Rejects two results of the same scenario and method in one table.
void check_unique(const std::vector<EvalResult>& results, const std::string& table) {
  std::set<std::pair<std::string, std::string>> seen;
  for (const EvalResult& r : results)
    if (!seen.insert({r.scenario, r.method}).second)
      throw UserError(
          fmt::format("report: two {} results for scenario '{}' and method '{}'", table, r.scenario, r.method));
}

template <class T>
std::vector<std::string> unique_in_order(const std::vector<EvalResult>& results, T key) {
  std::vector<std::string> out;
  for (const EvalResult& r : results)
    if (std::find(out.begin(), out.end(), key(r)) == out.end()) out.push_back(key(r));
  return out;
}

const EvalResult* find_result(const std::vector<EvalResult>& results, const std::string& scenario,
                              const std::string& method) {
  for (const EvalResult& r : results)
    if (r.scenario == scenario && r.method == method) return &r;
  return nullptr;
}

// ---- Markdown ---------------------------------------------------------------------------------------

std::string markdown_row(const std::vector<std::string>& cells) {
  std::string s = "|";
  for (const std::string& c : cells) s += " " + c + " |";
  return s + "\n";
}

/// One row of the paper's table: its name, our value and the paper's (nullptr: a row the paper does not have).
struct Metric {
  const char* name;
  std::string (*ours)(const EvalResult&);
  std::string (*paper)(const PaperCell&);
};

const std::vector<Metric>& table_metrics() {
  static const std::vector<Metric> metrics{
      {"SR", [](const EvalResult& r) { return rate_text(r.success_rate, r.success_rate_ci95); },
       [](const PaperCell& c) { return percent(c.success_rate); }},
      {"CF-SR",
       [](const EvalResult& r) { return rate_text(r.collision_free_success_rate, r.collision_free_success_rate_ci95); },
       nullptr},
      {"f", [](const EvalResult& r) { return frequency_text(table_frequency(r)); },
       [](const PaperCell& c) { return c.frequency; }},
      {"L_agent1 [m]", [](const EvalResult& r) { return length_text(r.length_agent1); },
       [](const PaperCell& c) { return mean_std_text(c.l1_mean, c.l1_std); }},
      {"L_agent2 [m]", [](const EvalResult& r) { return length_text(r.length_agent2); },
       [](const PaperCell& c) { return mean_std_text(c.l2_mean, c.l2_std); }},
      {"L_obj [m]", [](const EvalResult& r) { return length_text(r.length_object); },
       [](const PaperCell& c) { return mean_std_text(c.lo_mean, c.lo_std); }},
      {"Δa", action_rate_text, nullptr},
      {"at bounds", at_bounds_text, nullptr},
  };
  return metrics;
}

std::string main_table(const ReportInput& in, const PaperResults& paper) {
  const auto methods = unique_in_order(in.main, [](const EvalResult& r) { return r.method; });
  const auto scenarios = unique_in_order(in.main, [](const EvalResult& r) { return r.scenario; });
  std::vector<std::string> head{"scenario", "metric"};
  for (const std::string& m : methods) {
    const std::string pm = paper_method_for(m);
    head.push_back(pm.empty() ? m : m + " (paper: " + paper_method_titles().at(pm) + ")");
  }
  std::string s = markdown_row(head) + markdown_row(std::vector<std::string>(head.size(), "---"));
  for (const std::string& sc : scenarios) {
    bool first = true;
    for (const Metric& metric : table_metrics()) {
      std::vector<std::string> cells{first ? "**" + capitalised(sc) + "**" : "", metric.name};
      first = false;
      for (const std::string& m : methods) {
        const EvalResult* r = find_result(in.main, sc, m);
        const PaperCell* p = paper.find(sc, paper_method_for(m));
        if (!r)
          cells.push_back(kNone);
        else if (p && metric.paper)
          cells.push_back(beside(metric.ours(*r), metric.paper(*p)));
        else
          cells.push_back(metric.ours(*r));
      }
      s += markdown_row(cells);
    }
  }
  return s;
}

std::string generalization_table(const std::vector<EvalResult>& results) {
  const std::vector<std::string> head{"scenario",         "method", "bar length [m]", "SR", "CF-SR", "L_obj [m]",
                                      "time to goal [s]", "Δa",     "at bounds"};
  std::string s = markdown_row(head) + markdown_row(std::vector<std::string>(head.size(), "---"));
  for (const EvalResult& r : results) {
    const std::string ttg =
        r.time_to_goal.n > 0 ? fmt::format("{:.1f} ± {:.1f}", r.time_to_goal.mean, r.time_to_goal.std) : kNone;
    s += markdown_row({r.scenario, r.method, fmt::format("{:.2f}", r.bar_length),
                       rate_text(r.success_rate, r.success_rate_ci95),
                       rate_text(r.collision_free_success_rate, r.collision_free_success_rate_ci95),
                       length_text(r.length_object), ttg, action_rate_text(r), at_bounds_text(r)});
  }
  return s;
}

/// One bullet per method: its trials per scenario and its measured decision rate.
std::string trials_note(const std::vector<EvalResult>& results) {
  std::string s;
  for (const std::string& m : unique_in_order(results, [](const EvalResult& r) { return r.method; })) {
    std::string runs;
    double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
    bool planner = false;
    int plans = 0;
    for (const EvalResult& r : results) {
      if (r.method != m) continue;
      planner = r.plans > 0;
      plans += r.plans;
      const std::string length = r.duration_s > 0.0 ? fmt::format("{:g} s", r.duration_s) : "no time limit";
      runs += fmt::format("{}{} {} x {}", runs.empty() ? "" : ", ", r.scenario, r.trials, length);
      const double rate = planner ? r.frequency_hz : r.decisions_per_s;
      lo = std::min(lo, rate), hi = std::max(hi, rate);
    }
    const std::string rate = planner
                                 ? (hi - lo < 0.05 ? fmt::format("{:.1f}", hi) : fmt::format("{:.1f}-{:.1f}", lo, hi))
                                 : (hi - lo < 0.5 ? fmt::format("{:.0f}", hi) : fmt::format("{:.0f}-{:.0f}", lo, hi));
    if (planner)
      s += fmt::format(
          "- {}: trials {}; {} plans at {} plans/s of wall-clock (one core), f in the table is this "
          "re-planning rate\n",
          m, runs, plans, rate);
    else
      s += fmt::format("- {}: trials {}; {} decisions/s (observation + policy, batch 1, one core)\n", m, runs, rate);
  }
  return s;
}

// ---- CSV and JSON -----------------------------------------------------------------------------------

const std::vector<std::string>& csv_columns() {
  static const std::vector<std::string> columns{"table",
                                                "scenario",
                                                "method",
                                                "paper_method",
                                                "trials",
                                                "duration_s",
                                                "bar_length",
                                                "success_rate",
                                                "success_rate_ci95_lo",
                                                "success_rate_ci95_hi",
                                                "collision_free_success_rate",
                                                "collision_free_success_rate_ci95_lo",
                                                "collision_free_success_rate_ci95_hi",
                                                "frequency_hz",
                                                "decisions_per_s",
                                                "mean_action_rate",
                                                "fraction_at_bounds",
                                                "l1_mean",
                                                "l1_std",
                                                "l2_mean",
                                                "l2_std",
                                                "lo_mean",
                                                "lo_std",
                                                "time_to_goal_mean",
                                                "time_to_goal_std",
                                                "paper_success_rate",
                                                "paper_frequency",
                                                "paper_l1_mean",
                                                "paper_l1_std",
                                                "paper_l2_mean",
                                                "paper_l2_std",
                                                "paper_lo_mean",
                                                "paper_lo_std"};
  return columns;
}

std::string csv_text(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string num(double v) { return fmt::format("{:.6g}", v); }

std::string csv_row(const std::string& table, const EvalResult& r, const PaperCell* p) {
  const std::string pm = paper_method_for(r.method);
  std::vector<std::string> f{table,
                             csv_text(r.scenario),
                             csv_text(r.method),
                             csv_text(p ? pm : ""),
                             std::to_string(r.trials),
                             num(r.duration_s),
                             num(r.bar_length),
                             num(r.success_rate),
                             num(r.success_rate_ci95.lo),
                             num(r.success_rate_ci95.hi),
                             num(r.collision_free_success_rate),
                             num(r.collision_free_success_rate_ci95.lo),
                             num(r.collision_free_success_rate_ci95.hi),
                             num(table_frequency(r)),
                             num(r.decisions_per_s),
                             r.action_metrics ? num(r.mean_action_rate) : "",
                             r.action_metrics ? num(r.fraction_at_bounds) : ""};
  for (const MeanStd* m : {&r.length_agent1, &r.length_agent2, &r.length_object, &r.time_to_goal}) {
    f.push_back(m->n > 0 ? num(m->mean) : "");
    f.push_back(m->n > 0 ? num(m->std) : "");
  }
  if (p) {
    for (const std::string& v : {num(p->success_rate), csv_text(p->frequency), num(p->l1_mean), num(p->l1_std),
                                 num(p->l2_mean), num(p->l2_std), num(p->lo_mean), num(p->lo_std)})
      f.push_back(v);
  } else {
    f.resize(csv_columns().size());
  }
  std::string s;
  for (const std::string& v : f) s += (s.empty() ? "" : ",") + v;
  return s + "\n";
}

ojson result_json(const EvalResult& r, const PaperCell* p) {
  ojson j = eval_result_json(r);
  j.erase("end_reasons");
  j.erase("wall_s");
  j["paper_method"] = p ? ojson(paper_method_for(r.method)) : ojson(nullptr);
  j["frequency"] = frequency_text(table_frequency(r));
  if (p) {
    const auto ms = [](double mean, double sd) { return ojson{{"mean", mean}, {"std", sd}}; };
    j["paper"] = {{"success_rate", p->success_rate},
                  {"frequency", p->frequency},
                  {"path_length",
                   {{"agent1", ms(p->l1_mean, p->l1_std)},
                    {"agent2", ms(p->l2_mean, p->l2_std)},
                    {"object", ms(p->lo_mean, p->lo_std)}}}};
  } else {
    j["paper"] = nullptr;
  }
  return j;
}

// ---- figure -----------------------------------------------------------------------------------------

/// One panel per method with a Boxes result: its first successful trial, else its first trial.
std::vector<TitledTrajectory> boxes_panels(const ReportInput& in, const Scenario& boxes) {
  std::vector<TitledTrajectory> panels;
  for (const std::string& m : unique_in_order(in.main, [](const EvalResult& r) { return r.method; })) {
    const EvalResult* r = find_result(in.main, boxes.name, m);
    if (!r) continue;
    if (!in.figure_methods.empty() &&
        std::find(in.figure_methods.begin(), in.figure_methods.end(), m) == in.figure_methods.end())
      continue;
    const double bar = r->bar_length > 0.0 ? r->bar_length : boxes.bar_length.value_or(kDefaultBarLength);
    if (r->rollouts.empty()) {
      panels.push_back({m + ": no trials kept", to_trajectory(RolloutResult{}, bar, in.base_length, in.base_width)});
      continue;
    }
    const auto it =
        std::find_if(r->rollouts.begin(), r->rollouts.end(), [](const RolloutResult& x) { return x.success; });
    const std::size_t k = it == r->rollouts.end() ? 0 : static_cast<std::size_t>(it - r->rollouts.begin());
    const RolloutResult& trial = r->rollouts[k];
    const std::string outcome = trial.success ? fmt::format("goal in {:.1f} s", trial.time_s)
                                              : fmt::format("no success ({})", end_reason_name(trial.reason));
    panels.push_back({fmt::format("{}: trial {} of {}, {}", m, k + 1, r->rollouts.size(), outcome),
                      to_trajectory(trial, bar, in.base_length, in.base_width)});
  }
  return panels;
}

}  // namespace

const PaperCell* PaperResults::find(const std::string& scenario, const std::string& method) const {
  const auto s = cells.find(scenario);
  if (s == cells.end()) return nullptr;
  const auto m = s->second.find(method);
  return m == s->second.end() ? nullptr : &m->second;
}

const std::vector<std::string>& paper_scenarios() {
  static const std::vector<std::string> names{"empty", "corridor", "boxes"};
  return names;
}

const std::vector<std::string>& paper_methods() {
  static const std::vector<std::string> names{"mappo", "planner_local_100", "planner_local_1500", "ours",
                                              "planner_full_1500"};
  return names;
}

PaperResults load_paper_results(const std::string& path) {
  const YamlMap root = YamlMap::load_file(path);
  PaperResults out;
  for (const std::string& sc : paper_scenarios()) {
    const std::optional<YamlMap> methods = root.map_opt(sc);
    if (!methods) continue;
    for (const std::string& m : paper_methods()) {
      const std::optional<YamlMap> c = methods->map_opt(m);
      if (!c) continue;
      PaperCell cell;
      cell.success_rate = c->number("success_rate", Bound::closed(0.0, 1.0));
      cell.frequency = c->text("frequency");
      if (cell.frequency.empty()) c->fail("frequency", "must not be empty (\"--\" where the paper gives none)");
      read_mean_std(*c, "L_agent1", cell.l1_mean, cell.l1_std);
      read_mean_std(*c, "L_agent2", cell.l2_mean, cell.l2_std);
      read_mean_std(*c, "L_obj", cell.lo_mean, cell.lo_std);
      c->finish();
      out.cells[sc][m] = cell;
    }
    methods->finish();
    if (!out.cells.count(sc))
      throw UserError(fmt::format("{}:{}: {} has none of the paper's methods ({})", path, root.line(sc), sc,
                                  fmt::join(paper_methods(), ", ")));
  }
  root.finish();
  if (out.cells.empty())
    throw UserError(fmt::format("{}:1: none of the paper's scenarios ({})", path, fmt::join(paper_scenarios(), ", ")));
  return out;
}

std::string paper_method_for(const std::string& method) {
  if (method == kOurPpo) return kPaperOurs;
  const auto& m = paper_methods();
  return std::find(m.begin(), m.end(), method) != m.end() ? method : "";
}

Trajectory to_trajectory(const RolloutResult& rollout, double bar_length, double base_length, double base_width) {
  Trajectory t;
  t.bar_length = bar_length;
  t.base_length = base_length;
  t.base_width = base_width;
  for (const RolloutSample& s : rollout.samples) t.samples.push_back({s.t, s.object, s.base1, s.base2});
  return t;
}

void write_report(const ReportInput& in, const PaperResults& paper, const Scenario& boxes, const std::string& out_dir) {
  check_unique(in.main, "main");
  check_unique(in.generalization, "generalization");
  const fs::path dir(out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UserError(fmt::format("cannot create {}: {}", dir.string(), ec.message()));

  const std::vector<TitledTrajectory> panels = boxes_panels(in, boxes);
  if (!panels.empty())
    for (const char* ext : {".png", ".svg"})
      draw_trajectory_comparison((dir / (std::string(kFigureStem) + ext)).string(), boxes, panels,
                                 kFigureSnapshotEveryS);

  std::string md = "# tandem evaluation report\n\n## Paper benchmarks\n\n";
  md +=
      "Our results beside the paper's Table I (in parentheses, from configs/paper_results.yaml). SR: success rate "
      "over all trials, with its 95 % Wilson score interval; CF-SR: collision-free success rate (goal reached with "
      "no system-obstacle contact above threshold) over all trials, with its interval; f: control rate of an RL "
      "policy, re-planning rate (plans per second of wall-clock, one core) of a planner; L: path lengths of agent 1, "
      "agent 2 and the object over successful trials, mean ± std; Δa: mean |a_t - a_(t-1)| of consecutive commands, "
      "per step and entry [m/s, rad/s], and at bounds: the fraction of command entries at v_min or v_max, both over "
      "all trials of an RL method. The paper gives SR, f and L only. The paper evaluates RL methods over 100 trials "
      "of 70 s and the planners over 10.\n\n";
  md += in.main.empty() ? std::string("No evaluations.\n") : main_table(in, paper);
  if (!in.main.empty()) md += "\n" + trials_note(in.main);
  md += "\n## Boxes trajectories\n\n";
  if (panels.empty()) {
    md += "No evaluation of the Boxes scenario ('" + boxes.name + "'): no trajectory figure.\n";
  } else {
    md += fmt::format("![Boxes trajectories]({}.png)\n\n", kFigureStem);
    std::string titles;
    for (const TitledTrajectory& p : panels) titles += (titles.empty() ? "" : "; ") + p.first;
    md += fmt::format(
        "*{} ({}.svg): {}. Object path black, agent 1 blue, agent 2 orange, waypoints red stars, the "
        "footprint of both bases and the bar every {:g} s.*\n",
        capitalised(boxes.name), kFigureStem, titles, kFigureSnapshotEveryS);
  }
  md += "\n## Generalization\n\nScenarios beyond the paper's table (no paper values).\n\n";
  md += in.generalization.empty() ? std::string("No generalization runs.\n") : generalization_table(in.generalization);
  md += "\n## Run\n\n";
  md += "- command: `" + (in.command.empty() ? std::string(kNone) : in.command) + "`\n";
  md += "- policy: `" + (in.policy_path.empty() ? std::string(kNone) : in.policy_path) + "`\n";
  write_file_atomic((dir / "report.md").string(), md);

  std::string csv;
  for (const std::string& c : csv_columns()) csv += (csv.empty() ? "" : ",") + c;
  csv += "\n";
  ojson j{{"command", in.command},
          {"policy", in.policy_path},
          {"main", ojson::array()},
          {"generalization", ojson::array()}};
  for (const EvalResult& r : in.main) {
    const PaperCell* p = paper.find(r.scenario, paper_method_for(r.method));
    csv += csv_row("main", r, p);
    j["main"].push_back(result_json(r, p));
  }
  for (const EvalResult& r : in.generalization) {
    csv += csv_row("generalization", r, nullptr);
    j["generalization"].push_back(result_json(r, nullptr));
  }
  j["figures"] = panels.empty() ? ojson::array()
                                : ojson::array({std::string(kFigureStem) + ".png", std::string(kFigureStem) + ".svg"});
  write_file_atomic((dir / "report.csv").string(), csv);
  write_file_atomic((dir / "report.json").string(), json_text(j, 2) + "\n");
}

}  // namespace tandem
