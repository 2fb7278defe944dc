#pragma once
// The command line's training verb: `tandem train` (PPO or MAPPO on the curriculum, or the full-body robot's
// locomotion policy), with its run record and a clean stop on Ctrl-C.
#include <CLI/CLI.hpp>

#include "cli_util.h"

namespace tandem::cli {

/// Registers `tandem train`: writes RUN/meta.json (the command, commit and flags), then trains (train_policy).
void add_train_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);

}  // namespace tandem::cli
