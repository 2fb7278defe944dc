#pragma once
// Planner section of the config: the sampling-based baseline (PRM on OMPL) and its execution.
// Each key is declared once, below (core/config_fields.h); configs/paper.yaml holds every value.
#include <vector>

#include "core/config_fields.h"

namespace tandem {

class YamlMap;

// clang-format off
/// The keys of the `planner` section, one line each (core/config_fields.h).
#define TANDEM_PLANNER_KEYS(X) \
  X(integer, n_samples, Bound::closed(1, 1000000), "roadmap configurations (paper: 100 and 1,500)") \
  X(integer, k_neighbors, Bound::closed(1, 1000), "roadmap edges tried per new configuration (paper: 5)") \
  X(integer, interpolation_steps, Bound::closed(0, 1000), "collision checks inside each roadmap edge (paper: 5)") \
  X(number, max_edge, Bound::left_open(0.0, 100.0), "longest roadmap edge, configuration metric") \
  X(number, max_step, Bound::closed(0.01, 10.0), "bound on the distance between successive executed configurations") \
  X(integer, shortcut_iterations, Bound::closed(0, 100000), "random shortcut attempts on each roadmap path (0: the raw roadmap path)") \
  X(number, yaw_weight, Bound::closed(0.0, 100.0), "metres per radian of the object yaw in the configuration metric") \
  X(number, psi_weight, Bound::closed(0.0, 100.0), "metres per radian of the relative yaws in the metric") \
  X(number, psi_max_deg, Bound::left_open(0.0, 180.0), "|psi_obj_base_i| bound of the sampled configurations") \
  X(number, margin, Bound::closed(0.0, 2.0), "footprints are inflated by this for collision checks [m]") \
  X(integer, goal_samples, Bound::closed(1, 10000), "configurations tried at a visible waypoint as goal milestones") \
  X(number, plan_timeout_s, Bound::left_open(0.0, 60.0), "a roadmap stops growing after this, short of n_samples if need be") \
  X(number, execute_distance, Bound::left_open(0.0, 100.0), "local map: object travel along a plan before the next re-plan [m]") \
  X(number, min_progress, Bound::closed(0.0, 100.0), "a local plan must bring the object this much closer to the waypoint [m]") \
  X(integer, max_stuck_plans, Bound::closed(1, 10000), "consecutive local plans without progress before a trial fails") \
  X(integer, max_plans, Bound::closed(1, 100000), "plans per trial before it fails (the paper runs without a time limit)") \
  X(number, trial_plan_budget_s, Bound::left_open(0.0, 3600.0), "wall-clock a trial may spend planning in all; past it no plan starts [s]") \
  X(number, track_lookahead, Bound::left_open(0.0, 20.0), "low-level execution: target configuration ahead on the path [m]") \
  X(number, track_k_pos, Bound::left_open(0.0, 100.0), "low-level execution: object position gain [1/s]") \
  X(number, track_k_yaw, Bound::closed(0.0, 100.0), "low-level execution: object yaw gain [1/s]") \
  X(number, track_k_psi, Bound::closed(0.0, 100.0), "low-level execution: relative-yaw gain [1/s]") \
  X(number, max_duration_s, Bound::closed(1.0, 3600.0), "low-level execution: simulated time limit of a planner trial [s]")

/// The keys of `planner.route`.
#define TANDEM_PLANNER_ROUTE_KEYS(X) \
  X(number, cell, Bound::closed(0.05, 2.0), "xy cell of the configuration grid [m]") \
  X(integer, yaw_bins, Bound::closed(1, 180), "object-yaw bins over a half turn (the footprint repeats after pi)") \
  X(number, yaw_weight, Bound::closed(0.0, 100.0), "route cost per radian of object yaw [m/rad]") \
  X(number, clearance, Bound::closed(0.0, 2.0), "footprints grown by this for the route's collision checks [m]") \
  X(number, roomy_clearance, Bound::closed(0.0, 2.0), "states free with footprints grown by this are roomy; 0 or <= clearance: off [m]") \
  X(number, tight_weight, Bound::closed(0.0, 100.0), "a move into a state that is not roomy costs 1 + this times its length") \
  X(number, extent_margin, Bound::closed(0.0, 50.0), "the grid covers start, waypoints and boxes grown by this [m]") \
  X(integer, max_states, Bound::closed(1000, 50000000), "grid states at most (a bigger scene is a UserError)") \
  X(number, waypoint_reach, Bound::closed(0.0, 5.0), "a waypoint no free state lies within a cell of is passed within this; <= cell: off [m]") \
  X(number, replan_s, Bound::left_open(0.0, 60.0), "the route is re-planned from the current configuration this often [s]") \
  X(number, lookahead, Bound::closed(0.0, 20.0), "the policy's command points at the first route point this far ahead [m]")
// clang-format on

/// The sampling-based configuration planner (the paper's "Optimization-based baseline"): a PRM over
/// (object x, y, yaw, psi_obj_base1, psi_obj_base2) on OMPL.
struct PlannerConfig {
  TANDEM_PLANNER_KEYS(TANDEM_CONFIG_MEMBER)
  /// The global route above the learned policy (`eval --route global`, planner/route.h).
  struct Route {
    TANDEM_PLANNER_ROUTE_KEYS(TANDEM_CONFIG_MEMBER)
  } route;
};

/// Reads and range-checks the `planner` section; a bad value is a UserError naming file, line and key.
PlannerConfig read_planner(const YamlMap& m);
/// The `planner` keys (`route.` before the route's), for `tandem check --keys`.
std::vector<ConfigKeyDoc> planner_keys();

}  // namespace tandem
