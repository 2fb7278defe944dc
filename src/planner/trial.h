#pragma once
// One benchmark trial of the configuration planner on a scenario, in the paper's receding-horizon form:
// plan toward the next waypoint on what the map mode lets the planner know, execute part of the plan, plan
// again. Execution is either kinematic (the paper's: the system is moved along the linear interpolation of
// the planned configurations) or through the low level (the configurations become object-frame base
// velocity commands for the same CarryEnv, low level and success definition as the RL policies).
#include <cstdint>
#include <string>
#include <vector>

#include "config/config.h"
#include "env/rollout.h"
#include "planner/prm.h"
#include "scenarios/scenario.h"

namespace tandem {

/// What the planner may know: the obstacles inside the height map's area around the object (`kLocal`,
/// re-planned as it moves) or all of them (`kFull`).
enum class MapMode { kLocal, kFull };
/// How a plan is carried out.
enum class PlanExecution { kKinematic, kLowLevel };
/// "local"/"full" and "kinematic"/"low_level"; anything else is a UserError.
MapMode parse_map_mode(const std::string& s);
PlanExecution parse_plan_execution(const std::string& s);
const char* map_mode_name(MapMode m);
const char* plan_execution_name(PlanExecution e);

/// A trial's settings beside the config.
struct PlannerTrialOptions {
  MapMode map = MapMode::kLocal;
  PlanExecution execution = PlanExecution::kKinematic;
  int n_samples = 0;  ///< 0: cfg.planner.n_samples
};

/// A finished trial: the rollout (trajectory and the paper's metrics) and the planner's own figures.
struct PlannerTrial {
  RolloutResult rollout;
  int plans = 0;             ///< plans made
  double plan_wall_s = 0.0;  ///< wall-clock spent planning
  std::string end;  ///< "goal", "stuck" (no progress max_stuck_plans times), "max_plans", "plan_budget", "time_out"
  Roadmap first_roadmap;                        ///< the roadmap of the first plan, for drawing
  std::vector<SystemConfiguration> first_path;  ///< the first plan's path
};

/// Runs trial `trial` of `scenario`: the start is jittered as the RL evaluation's trial (EpisodeSource with
/// std::mt19937(seed + trial)), and the planner samples from std::mt19937_64(seed + trial). Kinematic
/// trials have no time limit (cfg.planner.max_plans bounds them); their time axis is the time the system
/// needs at the action bound v_max for each step. Low-level trials run up to cfg.planner.max_duration_s of
/// simulated time, the simulation paused while the planner plans.
PlannerTrial run_planner_trial(const Config& cfg, const Scenario& scenario, const PlannerTrialOptions& opt,
                               std::uint64_t seed, int trial);

}  // namespace tandem
