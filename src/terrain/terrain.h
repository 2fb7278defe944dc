#pragma once
// Obstacles and the fields derived from them: boxes, a height grid for the height-map observation and a
// Euclidean distance field for the d_min queries of the distance penalty (paper III-B and III-F).
#include <array>
#include <cstdint>
#include <random>
#include <vector>

#include "terrain/relief.h"
#include "terrain/terrain_config.h"
#include "core/geometry.h"

namespace tandem {

/// A box obstacle standing on the ground; sizes are full side lengths, yaw about world z [rad].
struct Box {
  double x = 0.0, y = 0.0;
  double size_x = 1.0, size_y = 1.0, height = 1.0;
  double yaw = 0.0;
  /// True when the world point lies inside the box footprint.
  bool contains(const Vec2& p) const;
  /// Distance from a world point to the box footprint (0 inside).
  double distance(const Vec2& p) const;
  /// The point at fractions (u, v) in [-0.5, 0.5] of the box's sides from its centre, in world coordinates.
  Vec2 at(double u, double v) const;
  /// The four footprint corners, counter-clockwise from (+x, +y) of the box's frame.
  std::array<Vec2, 4> corners() const { return {at(0.5, 0.5), at(-0.5, 0.5), at(-0.5, -0.5), at(0.5, -0.5)}; }
};

/// Axis-aligned world rectangle [min_x, max_x] x [min_y, max_y].
struct Rect {
  double min_x = 0.0, min_y = 0.0, max_x = 0.0, max_y = 0.0;
  bool contains(const Vec2& p) const { return p.x() >= min_x && p.x() <= max_x && p.y() >= min_y && p.y() <= max_y; }
  double width() const { return max_x - min_x; }
  double height() const { return max_y - min_y; }
};

/// Heights on a regular grid; cell (ix, iy) covers [x0 + ix r, x0 + (ix+1) r) x [y0 + iy r, ...).
class HeightGrid {
 public:
  HeightGrid() = default;
  HeightGrid(const Rect& bounds, double resolution);
  /// Raises every cell whose centre lies inside a box to that box's height.
  void rasterize(const std::vector<Box>& boxes);
  /// Height at a world point (nearest cell); 0 outside the grid.
  float sample(double x, double y) const;
  float at(int ix, int iy) const { return h_[static_cast<std::size_t>(iy) * nx_ + ix]; }
  void set(int ix, int iy, float h) { h_[static_cast<std::size_t>(iy) * nx_ + ix] = h; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  double resolution() const { return res_; }
  const Rect& bounds() const { return bounds_; }
  /// Fraction of cells inside `r` whose height exceeds `threshold`.
  double occupancy(const Rect& r, float threshold = 1e-3f) const;

 private:
  Rect bounds_;
  double res_ = 0.1;
  int nx_ = 0, ny_ = 0;
  std::vector<float> h_;
};

/// Value every DistanceField query returns when its grid holds no occupied cell [m]: "no obstacle", kept
/// finite so that sums and comparisons stay well defined.
inline constexpr double kNoObstacleDistance = 1e6;

/// Exact Euclidean distance transform of the occupied cells of a HeightGrid (Felzenszwalb-Huttenlocher),
/// queried with bilinear interpolation: distance from a point to the nearest obstacle, 0 inside one.
class DistanceField {
 public:
  DistanceField() = default;
  explicit DistanceField(const HeightGrid& grid, float threshold = 1e-3f);
  /// Distance [m] from a world point to the nearest occupied cell; outside the grid, the distance to the
  /// grid's edge is added to the value at the nearest edge cell.
  double query(double x, double y) const;
  /// Largest value the field holds (for tests and pictures).
  double max_value() const;

 private:
  Rect bounds_;
  double res_ = 0.1;
  int nx_ = 0, ny_ = 0;
  std::vector<float> d_;
};

/// Static obstacles and traversable relief with the boxes' height grid, the relief's own (`ground`, empty without
/// relief; the height map reads the higher of the two) and the distance field of the obstacles (boxes and the
/// relief's cliffs; stairs and ramps are walked on, not avoided), over `bounds`.
struct Terrain {
  std::vector<Box> boxes;
  std::vector<Slab> relief;
  Rect bounds;
  HeightGrid height;
  HeightGrid ground;
  HeightGrid
      obstacles;  ///< the boxes and the relief's cliffs (kCliffMarkHeight up), the field's input; empty without relief
  DistanceField distance;
};

/// Builds the grids and field for `boxes` over `bounds` at `resolution`.
Terrain make_terrain(std::vector<Box> boxes, const Rect& bounds, double resolution);
/// The same with `relief`, whose edges higher than `relief_max_step` between neighbouring cells are obstacles.
Terrain make_terrain(std::vector<Box> boxes, const Rect& bounds, double resolution, std::vector<Slab> relief,
                     double relief_max_step);

/// Distance from x to the segment p-q.
double point_segment_distance(const Vec2& x, const Vec2& p, const Vec2& q);
/// True when the segments p1-p2 and q1-q2 cross (each one's ends on opposite sides of the other's line).
bool segments_intersect(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2);

/// A gate of two facing boxes (layout passages): `a`-`b` is its opening between their inner faces, of width
/// `gap`; `lanes` are polylines through it (start, maybe the gap centre, exit, maybe a turn's end). An elbow
/// (an L corridor) has `a`-`b` from the bend's inner to its outer corner, `gap` its width, and lanes through
/// the bend point. A bay's lanes end at its goal (passages.bay_*).
struct Passage {
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();
  double gap = 0.0;
  int level = 0;
  bool elbow = false;
  bool narrow = false;  ///< its gap drawn from passages.narrow_gap, not its level's
  bool relief = false;  ///< lanes along a relief ridge (a, b across its foot, gap its width), not a gate
  bool bay = false;     ///< a bay (a, b across its mouth, gap its width): every lane ends at its goal inside
  std::vector<std::vector<Vec2>> lanes;
};

/// Gap of the narrowest passage whose opening the polyline crosses, or +infinity when it crosses none.
double narrowest_crossed_gap(const std::vector<Vec2>& polyline, const std::vector<Passage>& passages);

/// The training terrain: N_C levels along world x, `rows` sub-terrains per level along world y.
struct CurriculumTerrain {
  std::vector<Passage> passages;  ///< layout passages: one per sub-terrain from first_level on
  Terrain terrain;
  int levels = 0;
  int rows = 0;
  double sub_size = 0.0;
  double border = 0.0;
  std::vector<double> target_occupancy;    ///< D_l = D_max * l / (N_C - 1), per level
  std::vector<double> measured_occupancy;  ///< measured on the height grid, per level (mean over rows)
  int relief_mounds = 0, relief_ramp_ridges = 0, relief_stair_ridges = 0;  ///< relief patches placed, by kind
  /// The gap of `level`'s first gate [m] (elbows, narrow gates, bays and ridges left out), 0 when the level has none.
  double passage_gap(int level) const;
  /// How many of the passages are bays (passages.bay_*).
  int bays() const;
  /// Curriculum level of the sub-terrain holding a point (clamped to [0, levels-1]).
  int level_at(const Vec2& p) const;
  /// The rectangle of sub-terrain (level, row).
  Rect sub_terrain(int level, int row) const;
};

/// Generates the curriculum terrain: random boxes of sides in [s_min, s_max] until each sub-terrain's
/// covered fraction is as close as one box allows to its level's target. Layout passages first places a gate
/// and its lanes in every sub-terrain from passages.first_level on (the gate's boxes count toward the target)
/// and keeps the random boxes off the lanes. Deterministic given `rng`.
CurriculumTerrain generate_curriculum_terrain(const TerrainConfig& cfg, std::mt19937_64& rng);

}  // namespace tandem
