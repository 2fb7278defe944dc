#pragma once
// The command line's result verbs: `tandem report` (the paper's table and figures) and `tandem plot` (a
// training run's learning curves).
#include <CLI/CLI.hpp>

#include "cli_util.h"

namespace tandem::cli {

/// Registers `tandem report`: evaluates the paper's columns on its scenarios (and the generalization runs) and
/// writes report.md/.csv/.json and the Boxes trajectory figure.
void add_report_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);
/// Registers `tandem plot`: learning_curves.png/.svg of a run directory's log.csv.
void add_plot_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);

}  // namespace tandem::cli
