#pragma once
// The command line's full-body locomotion verbs: `tandem bench locomotion` and `tandem sysid`.
#include <string>

#include "bench/locomotion_bench.h"

namespace tandem::cli {

/// `tandem bench locomotion`: steady-state tracking over held commands, falls in `fall_s` simulated seconds of
/// random commands, step responses (figure `figure_out`, .svg or .png) and the policy's cost beside bare
/// mj_step; `json_out` "-" prints the JSON.
int run_bench_locomotion(const std::string& config_path, const std::string& policy_path, double fall_s,
                         const std::string& figure_out, const std::string& json_out);

/// `tandem bench locomotion --relief`: walking at `walk.speed` on the relief cases, `walk.seconds` each.
int run_bench_locomotion_relief(const std::string& config_path, const std::string& policy_path,
                                const ReliefBenchOptions& walk, const std::string& json_out);

/// `tandem sysid`: the reduced-order model's lag, rate limits and noise fitted to the full-body robot's step
/// responses, printed beside the config's current values and as the `locomotion:` YAML lines to paste.
int run_sysid(const std::string& config_path, const std::string& policy_path, const std::string& json_out);

/// `tandem sysid --relief`: the relief walks of `walk` (its slope and rise) head-on and sideways, and
/// locomotion.relief fitted to them (sysid/sysid.h's fit_relief_limits), as a table, YAML and JSON.
int run_sysid_relief(const std::string& config_path, const std::string& policy_path, const ReliefBenchOptions& walk,
                     const std::string& json_out);

}  // namespace tandem::cli
