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

/// The first line where `ours` and `theirs` differ, as "line N (section S): 'ours' here, 'theirs' on rank 0";
/// "" when they are equal.
std::string first_difference(const std::string& ours, const std::string& theirs);

/// Compares every rank's `identity` with rank 0's (one broadcast, one all-reduce). When any differs, every rank
/// throws a UserError: a differing rank names its first differing line, the others how many ranks differ.
void check_same_run(Distributed& comm, const std::string& identity);

}  // namespace tandem
