#pragma once
// `tandem report`: our evaluations beside the paper's Table I (configs/paper_results.yaml) as Markdown, CSV and
// JSON, the generalization runs in a second table, and the trajectory figure of the Boxes scenario.
#include <map>
#include <string>
#include <vector>

#include "env/rollout.h"
#include "eval/evaluate.h"
#include "scenarios/scenario.h"
#include "viz/figures.h"

namespace tandem {

/// One cell of the paper's table: success rate (fraction), frequency as printed ("20 Hz", "1e-2 Hz", "--"),
/// and the path lengths of agent 1, agent 2 and the object over successful trials [m].
struct PaperCell {
  double success_rate = 0.0;
  std::string frequency;
  double l1_mean = 0.0, l1_std = 0.0, l2_mean = 0.0, l2_std = 0.0, lo_mean = 0.0, lo_std = 0.0;
};

/// The paper's table: scenario ("empty", "corridor", "boxes") -> paper method -> cell.
struct PaperResults {
  std::map<std::string, std::map<std::string, PaperCell>> cells;
  /// The cell of `scenario` and paper method `method`, or nullptr.
  const PaperCell* find(const std::string& scenario, const std::string& method) const;
};

/// The paper's scenarios and methods (table columns, left to right), as named in paper_results.yaml.
const std::vector<std::string>& paper_scenarios();
const std::vector<std::string>& paper_methods();

/// Loads configs/paper_results.yaml strictly (YamlMap): any subset of the paper's scenarios and methods, every
/// cell key required; problems are UserErrors naming file and line.
PaperResults load_paper_results(const std::string& path);

/// The paper method our method stands for: "ppo" -> "ours"; a paper method name -> itself; otherwise "".
std::string paper_method_for(const std::string& method);

/// What a report is made of.
struct ReportInput {
  std::vector<EvalResult> main;            ///< the paper's scenarios (one result per scenario and method)
  std::vector<EvalResult> generalization;  ///< other scenarios (e.g. bar lengths), no paper column
  std::string policy_path;
  std::string command;                         ///< the command line that produced the evaluations
  double base_length = 0.9, base_width = 0.5;  ///< base footprint for the figure [m]
  std::vector<std::string> figure_methods;     ///< methods drawn in the Boxes figure (empty: all)
};

/// A rollout as the viz figures draw it: its samples' poses and the system's dimensions.
Trajectory to_trajectory(const RolloutResult& rollout, double bar_length, double base_length, double base_width);

/// Writes out_dir/report.md, report.csv, report.json and, when `in.main` holds a result for `boxes` (matched by
/// its name), boxes_trajectories.png and .svg: one panel per method (in.main's order, those of in.figure_methods
/// when it is not empty) with its first successful
/// trial, or its first trial when none succeeded. Creates out_dir; I/O problems and duplicated (scenario,
/// method) results are UserErrors.
void write_report(const ReportInput& in, const PaperResults& paper, const Scenario& boxes, const std::string& out_dir);

}  // namespace tandem
