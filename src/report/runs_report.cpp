#include "report/runs_report.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <set>

#include "core/error.h"
#include "core/io.h"
#include "core/text.h"

namespace tandem {
namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

const EvalResult* find_scenario(const RunEvaluation& run, const std::string& scenario) {
  for (const EvalResult& r : run.results)
    if (r.scenario == scenario) return &r;
  return nullptr;
}

std::string pct(double fraction) { return fmt::format("{:.0f}", 100.0 * fraction); }
std::string pct_mean_std(const MeanStd& m) { return fmt::format("{:.1f} ± {:.1f}", 100.0 * m.mean, 100.0 * m.std); }
/// "mean ± std" with `digits` decimals, "-" when no run counts.
std::string mean_std_or_none(const MeanStd& m, int digits) {
  return m.n == 0 ? std::string("-") : fmt::format("{:.{}f} ± {:.{}f}", m.mean, digits, m.std, digits);
}

ojson mean_std_json(const MeanStd& m) { return {{"mean", m.mean}, {"std", m.std}, {"n", m.n}}; }

}  // namespace

std::vector<RunsSummaryRow> summarize_runs(const std::vector<RunEvaluation>& runs) {
  if (runs.empty()) throw UserError("report --runs: no runs to summarize");
  const RunEvaluation& first = runs.front();
  std::vector<RunsSummaryRow> rows;
  std::set<std::string> seen;
  for (const EvalResult& r : first.results) {
    if (!seen.insert(r.scenario).second)
      throw UserError(fmt::format("report --runs: run '{}' holds scenario '{}' twice", first.run, r.scenario));
    RunsSummaryRow row;
    row.scenario = r.scenario;
    row.trials = r.trials;
    std::vector<double> lengths, times, rates;
    for (const RunEvaluation& run : runs) {
      if (run.results.size() != first.results.size())
        throw UserError(fmt::format("report --runs: run '{}' holds {} scenarios, run '{}' {}", run.run,
                                    run.results.size(), first.run, first.results.size()));
      const EvalResult* x = find_scenario(run, r.scenario);
      if (x == nullptr)
        throw UserError(fmt::format("report --runs: run '{}' has no result for scenario '{}'", run.run, r.scenario));
      if (x->trials != r.trials)
        throw UserError(fmt::format("report --runs: run '{}' ran {} trials of '{}', run '{}' {}", run.run, x->trials,
                                    r.scenario, first.run, r.trials));
      row.success_rate.push_back(x->success_rate);
      row.collision_free_success_rate.push_back(x->collision_free_success_rate);
      if (x->length_object.n > 0) lengths.push_back(x->length_object.mean);
      if (x->time_to_goal.n > 0) times.push_back(x->time_to_goal.mean);
      if (x->action_metrics) rates.push_back(x->mean_action_rate);
    }
    row.sr = mean_std(row.success_rate);
    row.cf_sr = mean_std(row.collision_free_success_rate);
    row.length_object = mean_std(lengths);
    row.time_to_goal = mean_std(times);
    row.action_rate = mean_std(rates);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::string runs_markdown_table(const std::vector<RunEvaluation>& runs, const std::vector<RunsSummaryRow>& rows) {
  std::string head = "| scenario | trials |", rule = "| --- | --- |";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    head += fmt::format(" run {} SR / CF-SR [%] |", k + 1);
    rule += " --- |";
  }
  head += " SR [%] mean ± std | CF-SR [%] mean ± std | L_obj [m] | time to goal [s] | Δa |\n";
  rule += " --- | --- | --- | --- | --- |\n";
  std::string md = head + rule;
  for (const RunsSummaryRow& r : rows) {
    md += fmt::format("| {} | {} |", r.scenario, r.trials);
    for (std::size_t k = 0; k < runs.size(); ++k)
      md += fmt::format(" {} / {} |", pct(r.success_rate[k]), pct(r.collision_free_success_rate[k]));
    md += fmt::format(" {} | {} | {} | {} | {} |\n", pct_mean_std(r.sr), pct_mean_std(r.cf_sr),
                      mean_std_or_none(r.length_object, 2), mean_std_or_none(r.time_to_goal, 1),
                      mean_std_or_none(r.action_rate, 3));
  }
  return md;
}

std::vector<RunsSummaryRow> write_runs_report(const std::vector<RunEvaluation>& runs, const std::string& command,
                                              const std::string& out_dir) {
  const std::vector<RunsSummaryRow> rows = summarize_runs(runs);
  const fs::path dir(out_dir);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UserError(fmt::format("cannot create {}: {}", dir.string(), ec.message()));

  std::string md = "# tandem runs report\n\n";
  md +=
      "One evaluation per training run on the same scenarios and trial seeds. SR: success rate, CF-SR: "
      "collision-free success rate (goal reached with no system-obstacle contact above threshold), both over all "
      "trials; L_obj: object path length and time to goal, each run's mean over its successful trials; Δa: mean "
      "|a_t - a_(t-1)| per step and entry. Mean ± std over the runs (population std; L_obj and time over the runs "
      "with a success).\n\n";
  md += "| run | checkpoint | method |\n| --- | --- | --- |\n";
  for (std::size_t k = 0; k < runs.size(); ++k)
    md += fmt::format("| {} `{}` | `{}` | {} |\n", k + 1, runs[k].run, runs[k].checkpoint, runs[k].method);
  md += "\n" + runs_markdown_table(runs, rows);
  md += "\n- command: `" + command + "`\n";
  write_file_atomic((dir / "runs.md").string(), md);

  std::string csv =
      "run,checkpoint,scenario,trials,success_rate,collision_free_success_rate,length_object,"
      "time_to_goal,mean_action_rate\n";
  const auto opt = [](const MeanStd& m) { return m.n > 0 ? fmt::format("{:.6g}", m.mean) : std::string(); };
  for (const RunEvaluation& run : runs)
    for (const EvalResult& r : run.results)
      csv += fmt::format("{},{},{},{},{:.6g},{:.6g},{},{},{}\n", run.run, run.checkpoint, r.scenario, r.trials,
                         r.success_rate, r.collision_free_success_rate, opt(r.length_object), opt(r.time_to_goal),
                         r.action_metrics ? fmt::format("{:.6g}", r.mean_action_rate) : std::string());
  for (const char* stat : {"mean", "std"})
    for (const RunsSummaryRow& r : rows) {
      const auto pick = [&](const MeanStd& m) {
        return m.n > 0 ? fmt::format("{:.6g}", stat[0] == 'm' ? m.mean : m.std) : std::string();
      };
      csv += fmt::format("{},,{},{},{},{},{},{},{}\n", stat, r.scenario, r.trials, pick(r.sr), pick(r.cf_sr),
                         pick(r.length_object), pick(r.time_to_goal), pick(r.action_rate));
    }
  write_file_atomic((dir / "runs.csv").string(), csv);

  ojson j{{"command", command}, {"runs", ojson::array()}, {"summary", ojson::array()}};
  for (const RunEvaluation& run : runs) {
    ojson results = ojson::array();
    for (const EvalResult& r : run.results) results.push_back(eval_result_json(r));
    j["runs"].push_back(
        {{"run", run.run}, {"checkpoint", run.checkpoint}, {"method", run.method}, {"results", results}});
  }
  for (const RunsSummaryRow& r : rows)
    j["summary"].push_back({{"scenario", r.scenario},
                            {"trials", r.trials},
                            {"success_rate", r.success_rate},
                            {"collision_free_success_rate", r.collision_free_success_rate},
                            {"success_rate_over_runs", mean_std_json(r.sr)},
                            {"collision_free_success_rate_over_runs", mean_std_json(r.cf_sr)},
                            {"length_object_over_runs", mean_std_json(r.length_object)},
                            {"time_to_goal_over_runs", mean_std_json(r.time_to_goal)},
                            {"mean_action_rate_over_runs", mean_std_json(r.action_rate)}});
  write_file_atomic((dir / "runs.json").string(), json_text(j, 2) + "\n");
  return rows;
}

}  // namespace tandem
