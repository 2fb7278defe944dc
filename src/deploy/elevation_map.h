#pragma once
// Per-robot elevation maps of paper V: each robot keeps a square grid of heights in its odometry frame, centred on
// it (8 x 8 m at 4 cm in the paper), fills the cells it cannot see (box tops above its cameras) with the paper's max
// filter, and the two maps merge into the 4 x 6 m submap at 0.3 m, centred on and aligned with the object frame,
// that is the height-map part of the observation (env/observation.h, ObsLayout).
#include <array>
#include <cstdint>
#include <vector>

#include "core/geometry.h"
#include "env/observation.h"

namespace tandem {

/// A height measured at a point of a robot's odometry frame [m].
struct HeightSample {
  double x, y;
  float z;
};

/// One robot's elevation map: cell (ix, iy) covers [x0 + ix r, x0 + (ix + 1) r) x [y0 + iy r, ...) of the odometry
/// frame; NaN marks a cell nothing was measured in.
class ElevationMap {
 public:
  /// A map of side `size` (rounded up to whole cells) at `resolution`, centred on the odometry origin, all empty.
  ElevationMap(double size, double resolution);

  int cells_per_side() const { return n_; }
  double resolution() const { return res_; }
  /// The odometry-frame corner (x0, y0) of cell (0, 0).
  Vec2 origin() const { return origin_; }
  /// Moves the map by whole cells so that `centre` (odometry frame) lies in its centre cell; cells that leave are
  /// dropped, cells that enter are empty.
  void recentre(const Vec2& centre);
  /// One scan: every cell hit takes the highest height of this scan's samples in it (older data is replaced);
  /// samples outside the map or non-finite are skipped. Returns the samples used.
  int integrate(const std::vector<HeightSample>& scan);
  /// The height of cell (ix, iy) (NaN when empty); out-of-range indices are a programmer bug.
  float at(int ix, int iy) const;
  /// The measured height of the cell holding `p` (NaN when empty or outside the map).
  float height_at(const Vec2& p) const;
  /// The paper's max filter at `p`: the cell's height when measured, else the highest measured height among cells
  /// whose centres lie within `radius` of the cell's centre, else NaN.
  float filtered_height_at(const Vec2& p, double radius) const;
  /// The whole map with the max filter applied to every empty cell (filtered_height_at for each; tests, figures).
  ElevationMap max_filtered(double radius) const;

 private:
  bool cell_of(const Vec2& p, int& ix, int& iy) const;
  float filtered_cell(int ix, int iy, double radius) const;

  int n_ = 0;
  double res_ = 0.0;
  Vec2 origin_;
  std::vector<float> h_;  ///< row iy, column ix: h_[iy * n_ + ix]
};

/// Where each robot's map lies in the world: its odometry frame's pose in world (T_world_odom).
struct PlacedMap {
  const ElevationMap* map;
  SE2 world_from_odom;
};

/// Merges the two robots' maps into the observation's height map seen from `object` (world): point (i, j) of
/// `layout` on agent 1's side of the bar (object y < 0) reads agent 1's map, on agent 2's side (y > 0) agent 2's,
/// on the bar's line (y = 0) the higher of the two (paper V: each robot samples its own portion, so neither sees the
/// other robot as an obstacle). Each read applies the max filter of `radius`; a cell empty in both reads `unknown`.
/// The bar's own cells are kept as sensed, as in the paper, whose policy is trained with the bar seen as an
/// obstacle at times (observation.noise.bar_artifact_prob). Returns the cells that read `unknown`.
int merged_submap(const ObsLayout& layout, const SE2& object, const std::array<PlacedMap, 2>& maps, double radius,
                  float unknown, float* z);

}  // namespace tandem
