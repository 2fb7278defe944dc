#pragma once
// Terrain section of the config (paper III-B): the curriculum of box clutter and our passage gates.
// The struct holds no defaults: configs/paper.yaml does (every key is required), the reader below checks ranges.

namespace tandem {

class YamlMap;

/// The most curriculum levels (terrain.N_C); a first level of a feature at or past N_C switches it off.
inline constexpr int kMaxLevels = 200;

/// The largest curriculum height grid accepted (about 0.5 GB for the heights and the distance field).
inline constexpr double kMaxTerrainCells = 3.0e7;
/// The most boxes the curriculum may ask for (D_max of every sub-terrain covered with the smallest boxes).
inline constexpr double kMaxTerrainBoxes = 1.0e5;

/// Passage sub-terrains (ours): from `first_level` on, each sub-terrain holds a gate of two facing boxes on a
/// line of random orientation, its gap narrowing linearly from gap_max to gap_min over the levels, and
/// `lanes_per_gate` paths through it (start `approach` before the gap, end `exit` past it, sometimes a turn
/// after); the paper's random boxes fill the rest to the level's occupancy, kept `lane_clearance` off the lanes.
struct PassageConfig {
  int first_level;
  double gap_max, gap_min;    ///< gap between the gate's facing boxes [m]
  double wall_length[2];      ///< side of a gate box along the gate line [m]
  double approach[2];         ///< start distance before the gap [m]
  double exit[2];             ///< end distance past the gap, and the turn's leg [m]
  double approach_angle_deg;  ///< lane direction drawn within +-this of the gate normal
  double lateral_offset;      ///< start offset across the lane, +-[m]
  double centre_jitter;       ///< gate centre within +-this of the sub-terrain centre [m]
  double gate_waypoint_prob;  ///< chance the gap centre is a waypoint of the lane
  double turn_prob;           ///< chance a lane turns after the gap
  double turn_deg[2];         ///< turn angle range (either side) [deg]
  double lane_clearance;      ///< random boxes stay this far from every lane [m]
  int lanes_per_gate;
  double chain_prob;  ///< chance a gate from chain_first_level on has a second gate behind it
  int chain_first_level;
  double chain_spacing[2];  ///< distance between the two gate lines [m]
  double chain_offset[2];   ///< the second opening's shift along the gate line, either side [m]
  double chain_turn_deg;    ///< the second gate line turned within +-this of the first [deg]
};

/// Which terrain the curriculum trains on: the paper's random boxes, or those plus passages (PassageConfig).
enum class TerrainLayout { kRandomBoxes, kPassages };

/// Curriculum terrain (paper III-B): N_C levels of box clutter from 0 to D_max.
struct TerrainConfig {
  TerrainLayout layout;
  PassageConfig passages;
  int N_C;
  double D_max;
  double H_obs;
  double s_min, s_max;
  double sub_terrain_size;  ///< side of one square sub-terrain [m]
  int rows;                 ///< sub-terrains per level (independent random draws)
  double border;            ///< free margin around the whole terrain [m]
  double grid_resolution;   ///< height grid and distance field cell size [m]
};

/// Reads and range-checks the `terrain` section; a bad value is a UserError naming file, line and key.
TerrainConfig read_terrain(const YamlMap& m);

}  // namespace tandem
