#pragma once
// Planner section of the config: the sampling-based baseline (PRM on OMPL) and its execution.
// The struct holds no defaults: configs/paper.yaml does (every key is required), the reader below checks ranges.

namespace tandem {

class YamlMap;

/// The sampling-based configuration planner (the paper's "Optimization-based baseline"): a PRM over
/// (object x, y, yaw, psi_obj_base1, psi_obj_base2) on OMPL.
struct PlannerConfig {
  int n_samples;               ///< roadmap configurations (paper: 100 and 1,500)
  int k_neighbors;             ///< roadmap edges tried per new configuration (paper: 5)
  int interpolation_steps;     ///< collision checks inside each roadmap edge (paper: 5)
  double max_edge;             ///< longest roadmap edge, configuration metric
  double max_step;             ///< bound on the distance between successive executed configurations
  int shortcut_iterations;     ///< random shortcut attempts on each roadmap path (0: the raw roadmap path)
  double yaw_weight;           ///< metres per radian of the object yaw in the configuration metric
  double psi_weight;           ///< metres per radian of the relative yaws in the metric
  double psi_max_deg;          ///< |psi_obj_base_i| bound of the sampled configurations
  double margin;               ///< footprints are inflated by this for collision checks [m]
  int goal_samples;            ///< configurations tried at a visible waypoint as goal milestones
  double plan_timeout_s;       ///< a roadmap stops growing after this, short of n_samples if need be
  double execute_distance;     ///< local map: object travel along a plan before the next re-plan [m]
  double min_progress;         ///< a local plan must bring the object this much closer to the waypoint [m]
  int max_stuck_plans;         ///< consecutive local plans without progress before a trial fails
  int max_plans;               ///< plans per trial before it fails (the paper runs without a time limit)
  double trial_plan_budget_s;  ///< wall-clock a trial may spend planning in all; past it no plan starts [s]
  double track_lookahead;      ///< low-level execution: target configuration ahead on the path [m]
  double track_k_pos;          ///< low-level execution: object position gain [1/s]
  double track_k_yaw;          ///< low-level execution: object yaw gain [1/s]
  double track_k_psi;          ///< low-level execution: relative-yaw gain [1/s]
  double max_duration_s;       ///< low-level execution: simulated time limit of a planner trial [s]
  /// The global route above the learned policy (`eval --route global`, planner/route.h).
  struct Route {
    double cell;           ///< xy cell of the configuration grid [m]
    int yaw_bins;          ///< object-yaw bins over a half turn (the footprint repeats after pi)
    double yaw_weight;     ///< route cost per radian of object yaw [m/rad]
    double clearance;      ///< footprints grown by this for the route's collision checks [m]
    double extent_margin;  ///< the grid covers start, waypoints and boxes grown by this [m]
    long max_states;       ///< grid states at most (a bigger scene is a UserError)
    double replan_s;       ///< the route is re-planned from the current configuration this often [s]
    double lookahead;      ///< the policy's command points at the first route point this far ahead [m]
  } route;
};

/// Reads and range-checks the `planner` section; a bad value is a UserError naming file, line and key.
PlannerConfig read_planner(const YamlMap& m);

}  // namespace tandem
