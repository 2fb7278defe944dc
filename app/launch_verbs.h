#pragma once
// The command line's process verbs: `tandem launch` (the ranks of a data-parallel run on this machine, as
// torchrun starts them) and `tandem sweep` (one run per seed, one after another).
#include <CLI/CLI.hpp>

#include "cli_util.h"

namespace tandem::cli {

/// Registers `tandem launch` and `tandem sweep`.
void add_launch_verbs(CLI::App& app, const Invocation& inv, VerbTable& verbs);

}  // namespace tandem::cli
