#pragma once
// Path commands (paper III-C): free points with clearance d_s_wp, a graph of collision-free neighbours,
// Dijkstra shortest paths, N_P of them kept with lengths in [l_min, l_max], each tagged with the level of
// its start.
#include <random>
#include <vector>

#include "paths/path_config.h"
#include "core/geometry.h"
#include "terrain/terrain.h"

namespace tandem {

/// One path: waypoints in world xy (the first is the start), its length and its curriculum level.
struct Path {
  std::vector<Vec2> waypoints;
  double length = 0.0;
  int level = 0;
};

/// Statistics of a path library build, for `tandem terrain --json` and tests.
struct PathStats {
  int free_points = 0;
  int edges = 0;
  int paths = 0;
  double min_length = 0.0, max_length = 0.0, mean_length = 0.0;
  double min_clearance = 0.0;  ///< smallest distance-field value along any kept path
  int passage_paths = 0;       ///< paths made from the terrain's passage lanes (layout passages), bays' included
  int bay_paths = 0;           ///< of those, the bays' (filed apart: PathLibrary::sample_bay)
  /// Per level: the fraction of its paths that cross a passage opening of gap <= kNarrowGap.
  std::vector<double> narrow_gap_fraction;
  double narrow_gap_fraction_upper = 0.0;  ///< the same over the upper half of the levels
};

/// A passage this narrow or narrower is "a facing gap of at most the bar's length plus a half metre" [m].
inline constexpr double kNarrowGap = 2.5;

/// All kept paths, indexed by level.
struct PathLibrary {
  std::vector<Path> paths;
  std::vector<std::vector<int>> by_level;      ///< path indices per level (bay lanes left out)
  std::vector<std::vector<int>> bay_by_level;  ///< the bays' lanes per level (paths.bay_path_prob draws them)
  /// A random path of `level`, or of the nearest level that has one. Requires a non-empty library.
  const Path& sample(int level, std::mt19937& rng) const;
  /// A random bay lane of `level`, or of the nearest level within kBayLevelReach that has one; nullptr when none
  /// does (below the bays' first level, say).
  const Path* sample_bay(int level, std::mt19937& rng) const;
  /// How many levels away sample_bay looks for a bay: a level without one borrows a neighbour's, no harder.
  static constexpr int kBayLevelReach = 2;
};

/// Spacing of segment_clearance's samples along a segment, in distance-field cells: half a cell, so that no obstacle
/// cell can fall between two samples.
inline constexpr double kClearanceStepCells = 0.5;

/// Clearance of the straight segment a-b: the smallest distance-field value sampled along it.
double segment_clearance(const DistanceField& field, const Vec2& a, const Vec2& b, double step);

/// Builds the library on the curriculum terrain: the paper's Dijkstra paths, then every passage lane whose
/// waypoints keep d_s_wp and whose segments keep min(d_s_wp, 0.4 gap) from the obstacles, at its gate's level.
/// A bay's lane ends at a goal nearer its walls than d_s_wp: there the goal's own clearance takes d_s_wp's place
/// (no point of the lane is tighter than its goal). Deterministic given `rng`.
PathLibrary build_path_library(const CurriculumTerrain& terrain, const PathConfig& cfg, std::mt19937_64& rng,
                               PathStats* stats = nullptr);

}  // namespace tandem
