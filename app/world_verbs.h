#pragma once
// The command line's verbs on configs, scenarios and worlds: `tandem check`, `tandem world`, `tandem terrain`.
#include <CLI/CLI.hpp>

#include "cli_util.h"

namespace tandem::cli {

/// Registers `tandem check`: loads the config and each scenario strictly, refusing bad scenario geometry.
void add_check_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);
/// Registers `tandem world`: the MuJoCo world (with a scenario's boxes and start pose) as MJCF.
void add_world_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);
/// Registers `tandem terrain`: the curriculum terrain and path library, their figures and statistics.
void add_terrain_verb(CLI::App& app, const Invocation& inv, VerbTable& verbs);

}  // namespace tandem::cli
