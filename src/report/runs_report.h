#pragma once
// `tandem report --runs A B C`: one policy evaluation per training run (a seed sweep, a config sweep) on the same
// scenarios, and per scenario the spread over the runs: each run's figures and their mean ± std, as Markdown,
// CSV and JSON.
#include <string>
#include <vector>

#include "eval/evaluate.h"

namespace tandem {

/// One training run's evaluations: its directory, the checkpoint evaluated and one result per scenario.
struct RunEvaluation {
  std::string run;         ///< the run directory as given
  std::string checkpoint;  ///< the checkpoint evaluated (e.g. runs/a/latest.pt)
  std::string method;      ///< "ppo" or "mappo" (the run's meta.json)
  std::vector<EvalResult> results;
};

/// One scenario over the runs: every run's value (in the runs' order) and the mean ± population std of the
/// values. Path length and time to goal average each run's mean over its successful trials; a run without a
/// success has none and is left out of those two (their n says how many runs count).
struct RunsSummaryRow {
  std::string scenario;
  int trials = 0;                                                 ///< per run
  std::vector<double> success_rate, collision_free_success_rate;  ///< per run, fractions
  MeanStd sr, cf_sr, length_object, time_to_goal, action_rate;
};

/// The rows of `runs`, one per scenario in the first run's order. Every run must hold the same scenarios, each
/// once, over the same number of trials; otherwise a UserError names the run and the scenario.
std::vector<RunsSummaryRow> summarize_runs(const std::vector<RunEvaluation>& runs);

/// The Markdown table of `rows`: scenario, each run's SR / CF-SR [%], and the mean ± std columns.
std::string runs_markdown_table(const std::vector<RunEvaluation>& runs, const std::vector<RunsSummaryRow>& rows);

/// Writes out_dir/runs.md, runs.csv (one row per run and scenario, then one "mean" and one "std" row per
/// scenario) and runs.json (runs, their results without samples, and the summary); creates out_dir. Returns the
/// summary it wrote (summarize_runs).
std::vector<RunsSummaryRow> write_runs_report(const std::vector<RunEvaluation>& runs, const std::string& command,
                                              const std::string& out_dir);

}  // namespace tandem
