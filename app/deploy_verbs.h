#pragma once
// The command line's deployment verbs: `tandem export` (a high-level .pt actor as a frozen core/MlpPolicy .mlp) and
// `tandem bench deploy` (one deployed decision, map merge + observation + policy, next to the policy alone).
#include <CLI/CLI.hpp>

#include "cli_util.h"

namespace tandem::cli {

/// Registers `tandem export --policy X.pt --out X.mlp`.
void add_export_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);
/// Registers `tandem bench deploy` under `bench`.
void add_bench_deploy(CLI::App* bench, const Invocation& inv, VerbTable& verbs);

}  // namespace tandem::cli
