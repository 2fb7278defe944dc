#pragma once
// The command line's full-body locomotion verbs: `tandem bench locomotion` and `tandem sysid`.
#include <string>

namespace tandem::cli {

/// `tandem bench locomotion`: steady-state tracking over held commands, falls in `fall_s` simulated seconds of
/// random commands, step responses (figure `figure_out`, .svg or .png) and the policy's cost beside bare
/// mj_step; `json_out` "-" prints the JSON.
int run_bench_locomotion(const std::string& config_path, const std::string& policy_path, double fall_s,
                         const std::string& figure_out, const std::string& json_out);

/// `tandem bench locomotion --relief`: forward walking at `speed` on the relief cases, `seconds` of walking each.
int run_bench_locomotion_relief(const std::string& config_path, const std::string& policy_path, double speed,
                                double seconds, const std::string& json_out);

/// `tandem sysid`: the reduced-order model's lag, rate limits and noise fitted to the full-body robot's step
/// responses, printed beside the config's current values and as the `locomotion:` YAML lines to paste.
int run_sysid(const std::string& config_path, const std::string& policy_path, const std::string& json_out);

}  // namespace tandem::cli
