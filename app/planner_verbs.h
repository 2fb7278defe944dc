#pragma once
// The command line's planner verbs: `tandem plan`, `tandem eval --method planner`, `tandem bench planner`.
#include <cstdint>
#include <string>

#include "planner/trial.h"

namespace tandem::cli {

/// The planner flags shared by the verbs, as typed.
struct PlannerFlags {
  int samples = 0;                      ///< 0: the config's planner.n_samples
  std::string map = "local";            ///< local | full
  std::string execution = "kinematic";  ///< kinematic | low_level
  /// The trial options these flags mean; a bad value is a UserError.
  PlannerTrialOptions options() const;
};

/// One planner trial on a scenario: prints its outcome and writes plan.png/.svg (the first roadmap, the first
/// plan and the executed trajectory) and plan.json into `out_dir`.
int run_plan(const std::string& config_path, const std::string& scenario_path, const PlannerFlags& flags,
             std::uint64_t seed, const std::string& out_dir);
/// `tandem eval --method planner`: `trials` trials, the eval JSON plus frequency_hz.
int run_eval_planner(const std::string& config_path, const std::string& scenario_path, const PlannerFlags& flags,
                     int trials, std::uint64_t seed, const std::string& json_out);
/// `tandem bench planner`: plans per second with `samples` configurations on the Boxes scenario's first local
/// map, beside a bare OMPL PRM of the same size on the same region; `json_out` "-" prints the JSON.
int run_bench_planner(const std::string& config_path, int samples, int repeats, const std::string& json_out);

}  // namespace tandem::cli
