#pragma once
// The command line's trial verbs: `tandem rollout` (one recorded episode), `tandem eval` (seeded trials of a
// policy or the planner) and `tandem plan` (one planner trial).
#include <CLI/CLI.hpp>

#include "cli_util.h"

namespace tandem::cli {

/// Registers `tandem rollout`: one episode of a policy on a scenario, written as trajectory.csv/.json and drawn.
void add_rollout_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);
/// Registers `tandem eval`: seeded trials of a policy (or, --method planner, of the planner) on a scenario.
void add_eval_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);
/// Registers `tandem plan`: one trial of the configuration planner, its roadmap and path drawn (run_plan).
void add_plan_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);

}  // namespace tandem::cli
