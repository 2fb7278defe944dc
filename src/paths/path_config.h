#pragma once
// Paths section of the config (paper III-C): the waypoint graph and the commanded paths.
// Each key is declared once, below (core/config_fields.h); configs/paper.yaml holds every value.
#include <vector>

#include "core/config_fields.h"

namespace tandem {

class YamlMap;

// clang-format off
/// The keys of the `paths` section, one line each (core/config_fields.h).
#define TANDEM_PATH_KEYS(X)                                                                                     \
  X(integer, n_p, Bound::closed(2, 100000), "free points sampled over the terrain (paper: n_p)")                \
  X(number, d_s_wp, Bound::closed(0.0, 10.0), "clearance of every point and edge from obstacles [m] (paper: d_s,wp)") \
  X(integer, N_P, Bound::closed(1, 100000), "paths kept (paper: N_P)")                                          \
  X(number, l_min, Bound::closed(0.1, 1000.0), "shortest path kept [m] (paper: l_min)")                         \
  X(number, l_max, Bound::closed(0.1, 1000.0), "longest path kept [m] (paper: l_max)")                          \
  X(number, R_wp, Bound::closed(0.01, 10.0), "a waypoint is reached within this radius of the object frame [m] (paper: R_wp)") \
  X(number, connect_radius, Bound::closed(0.1, 50.0), "free points closer than this are graph neighbours [m]")  \
  X(integer, paths_per_source, Bound::closed(1, 1000), "Dijkstra targets kept per source node")             \
  X(number, tight_goal_prob, Bound::closed(0.0, 1.0), "share of training episodes whose path gains a last waypoint by an obstacle (ours)") \
  X(number, tight_goal_clearance, Bound::closed(0.0, 10.0), "that waypoint's clearance lies in [this, d_s_wp) [m]") \
  X(number, tight_goal_reach, Bound::closed(0.1, 50.0), "and it lies between 2 R_wp and this far from the path's last waypoint [m]") \
  X(number, tight_goal_ahead_prob, Bound::closed(0.0, 1.0), "share of the tight goals whose obstacle lies ahead, across the approach (a goal before a wall), not beside it") \
  X(number, tight_goal_start_prob, Bound::closed(0.0, 1.0), "share of the tight-goal episodes that start at the path's last waypoint at any yaw: the goal 1-3 m off, maybe behind the bar") \
  X(number, bay_path_prob, Bound::closed(0.0, 1.0), "share of the training episodes on a level with bays (terrain.passages.bay_prob) that walk a bay's lane to its goal inside") \
  X(number, bay_start_prob, Bound::closed(0.0, 1.0), "share of those that start on the lane bay_start_reach before the goal, the bar across the lane: the pair need only keep it so") \
  X(range, bay_start_reach, Bound::closed(0.0, 30.0), "that start's distance before the goal, along the lane [m]") \
  X(number, bay_start_yaw_deg, Bound::closed(0.0, 180.0), "its object yaw within +-this of the lane's heading (the spawn's yaw_range_deg for it) [deg]")
// clang-format on

/// Path commands (paper III-C).
struct PathConfig {
  TANDEM_PATH_KEYS(TANDEM_CONFIG_MEMBER)
};

/// Reads and range-checks the `paths` section; a bad value is a UserError naming file, line and key.
PathConfig read_paths(const YamlMap& m);
/// The `paths` keys, for `tandem check --keys`.
std::vector<ConfigKeyDoc> path_keys();

}  // namespace tandem
