#pragma once
// The command line's deployment verb `tandem bench deploy` (one deployed decision, map merge + observation + policy,
// next to the policy alone); `tandem export` is app/export_verbs.h.
#include <CLI/CLI.hpp>

#include "cli_util.h"

namespace tandem::cli {

/// Registers `tandem bench deploy` under `bench`.
void add_bench_deploy(CLI::App* bench, const Invocation& inv, VerbTable& verbs);

}  // namespace tandem::cli
