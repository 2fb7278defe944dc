#pragma once
// `tandem report --benchmark DIR`: every method over a benchmark's scenarios (configs/benchmark_hard/), pooled by
// each scenario's `class:`: success and collision-free success with 95 % Wilson intervals over the pooled trials,
// SPL path efficiency and the agents' walk against the object's, as Markdown, CSV and JSON, and a figure per class.
#include <string>
#include <vector>

#include "eval/evaluate.h"
#include "scenarios/scenario.h"

namespace tandem {

/// One method's evaluation of one benchmark scenario.
struct BenchmarkCell {
  std::string category;  ///< the scenario's class ("" pools as "unclassified")
  EvalResult result;
};

/// A method's results pooled over the scenarios of one class (or over all: category "overall").
struct ClassSummary {
  std::string category, method;
  int scenarios = 0, trials = 0, successes = 0, collision_free = 0;
  double success_rate = 0.0, collision_free_success_rate = 0.0;
  WilsonInterval success_rate_ci95, collision_free_success_rate_ci95;
  /// Trial-weighted means of the scenarios' SPL and collision-free SPL (scenarios with no shortest route left out;
  /// NaN when all are) and of their agent-to-object path ratios (over scenarios with a success).
  double spl = 0.0, spl_collision_free = 0.0, agent_path_ratio = 0.0;
  double worst_collision_free = 1.0;  ///< the lowest collision-free rate of the class's scenarios
};

/// The classes in order of first appearance, each method in order of first appearance, then "overall" per method.
std::vector<ClassSummary> summarize_benchmark(const std::vector<BenchmarkCell>& cells);

/// Writes out_dir/benchmark.md (the per-class table, one column group per method, then the per-scenario table),
/// benchmark.csv (one row per scenario and method), benchmark.json (summaries and per-scenario results), and
/// out_dir/figures/CLASS.png: for each class, the first trial of `figure_method` on the class's first scenario.
/// `scenarios` are the benchmark's files in cell order; `command` is recorded. I/O problems are UserErrors.
void write_benchmark_report(const std::vector<BenchmarkCell>& cells, const std::vector<Scenario>& scenarios,
                            const std::string& figure_method, double base_length, double base_width,
                            const std::string& command, const std::string& out_dir);

}  // namespace tandem
