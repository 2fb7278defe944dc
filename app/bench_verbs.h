#pragma once
// The command line's measurement verbs: `tandem bench` (env, policy, planner, locomotion) and `tandem sysid`.
#include <CLI/CLI.hpp>

#include "cli_util.h"

namespace tandem::cli {

/// Registers `tandem bench` and its sub-verbs env, policy, planner (run_bench_planner) and locomotion
/// (run_bench_locomotion).
void add_bench_verbs(CLI::App& app, const Invocation& inv, VerbTable& verbs);
/// Registers `tandem sysid`: the reduced-order model fitted to the full-body robot (run_sysid).
void add_sysid_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);

}  // namespace tandem::cli
