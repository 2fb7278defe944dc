#pragma once
// What every rank of a data-parallel run must agree on before it trains: the method, the task and the resolved
// config (overlays and --set applied), less the thread counts a machine may choose for itself.
#include <string>

#include "config/config.h"

namespace tandem {

class Distributed;

/// The run as text: "method: M\ntask: T\n" and cfg.resolved_yaml without its `num_threads:` lines (env workers
/// and torch threads change how fast a rank runs, not what it computes).
std::string run_identity(const Config& cfg, const std::string& method, const std::string& task);

/// A trained run's recipe as text, to tell whether runs may be pooled: "method: M\n" and `resolved_yaml` (a run's
/// config.yaml as loaded) without its `num_threads:` lines and its top-level `seed:` line (a sweep's runs differ
/// in the seed alone).
std::string recipe_identity(const std::string& resolved_yaml, const std::string& method);

/// The first line where `ours` and `theirs` differ, as "line N (section S): 'ours' here, 'theirs' on rank 0"
/// (`here` and `there` name the two sides); "" when they are equal.
std::string first_difference(const std::string& ours, const std::string& theirs, const std::string& here = "here",
                             const std::string& there = "on rank 0");

/// Compares every rank's `identity` with rank 0's (one broadcast, one all-reduce). When any differs, every rank
/// throws a UserError: a differing rank names its first differing line, the others how many ranks differ.
void check_same_run(Distributed& comm, const std::string& identity);

}  // namespace tandem
