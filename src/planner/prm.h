#pragma once
// The paper's "Optimization-based baseline" as a probabilistic roadmap over system configurations
// (object x, y, yaw and the two relative yaws) on OMPL's PRM: n_samples collision-free configurations, each
// connected to its k nearest neighbours by straight edges checked at `interpolation_steps` points, a query
// from the current configuration toward a waypoint, and the resulting path densified so that successive
// configurations lie within max_step. OMPL stays inside prm.cpp.
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "config/config.h"
#include "planner/footprint.h"

namespace tandem {

/// What one plan is asked for.
struct PlanRequest {
  SystemConfiguration start;
  Vec2 target{0.0, 0.0};       ///< the waypoint the plan heads for
  double goal_radius = 0.5;    ///< a configuration within this of the target reaches it (R_wp)
  std::vector<Box> obstacles;  ///< what the planner knows (cropped to the height map for a local plan)
  OrientedRect region;         ///< where object positions are sampled and must stay
  bool best_effort = false;    ///< local map: when the target is not reachable, go to the reachable
                               ///< configuration nearest to it
};

/// How a plan ended.
enum class PlanStatus {
  kReachedGoal,  ///< the path ends within goal_radius of the target
  kProgress,     ///< best effort: the path ends at least min_progress closer to the target
  kNoPath,       ///< no roadmap path to the target (full map) or no progress toward it (local map)
};
/// Short lowercase name of a status.
const char* plan_status_name(PlanStatus s);

/// A plan and its figures.
struct Plan {
  PlanStatus status = PlanStatus::kNoPath;
  std::vector<SystemConfiguration> path;  ///< from the start, successive configurations within max_step
  bool start_valid = true;                ///< false when the start itself touches an obstacle (grown by margin)
  int milestones = 0, edges = 0;          ///< roadmap size, start and goal milestones included
  double distance_to_target = 0.0;        ///< of the path's last configuration (of the start if no path)
  double plan_s = 0.0;                    ///< wall-clock of this plan
};

/// A roadmap for drawing: its configurations and edges (vertex index pairs).
struct Roadmap {
  std::vector<SystemConfiguration> vertices;
  std::vector<std::pair<int, int>> edges;
};

/// Plans with a fresh roadmap per call (the obstacles and the visible region change between calls).
class ConfigurationPlanner {
 public:
  /// `n_samples` overrides cfg.n_samples when > 0. Sampling uses std::mt19937_64(seed), advanced by every call.
  ConfigurationPlanner(const PlannerConfig& cfg, const SystemGeometry& geometry, int n_samples, std::uint64_t seed);
  ~ConfigurationPlanner();
  ConfigurationPlanner(const ConfigurationPlanner&) = delete;
  ConfigurationPlanner& operator=(const ConfigurationPlanner&) = delete;

  /// Builds a roadmap of n_samples configurations in `req.region` and queries it.
  Plan plan(const PlanRequest& req);
  /// The roadmap of the last plan (empty before the first).
  const Roadmap& last_roadmap() const;
  /// Distance between two configurations in the planner's metric.
  double distance(const SystemConfiguration& a, const SystemConfiguration& b) const;
  int n_samples() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Seconds for a bare OMPL PRM on the same 5-D state space and bounds, with every state valid and OMPL's
/// default motion check: a roadmap of `n_samples` milestones grown with k_neighbors, then one query between
/// two of its milestones (OMPL's own sampler and rng). The reference beside which `tandem bench planner`
/// reports our plans.
double time_bare_prm(const PlannerConfig& cfg, const OrientedRect& region, int n_samples);

}  // namespace tandem
