#pragma once
// Paths section of the config (paper III-C): the waypoint graph and the commanded paths.
// The struct holds no defaults: configs/paper.yaml does (every key is required), the reader below checks ranges.

namespace tandem {

class YamlMap;

/// Path commands (paper III-C).
struct PathConfig {
  int n_p;
  double d_s_wp;
  int N_P;
  double l_min, l_max;
  double R_wp;
  double connect_radius;  ///< free points closer than this are graph neighbours [m]
  int paths_per_source;   ///< Dijkstra targets kept per source node
};

/// Reads and range-checks the `paths` section; a bad value is a UserError naming file, line and key.
PathConfig read_paths(const YamlMap& m);

}  // namespace tandem
