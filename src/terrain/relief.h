#pragma once
// Traversable relief (the paper's future work: slopes, stairs, staircases with turns): ramps, stairs and landings
// the legged robots walk on, beside the boxes they steer around. Every element expands into slabs, oriented
// boxes whose top faces are the walking surface; the ground's height at a point is the upper envelope of the
// floor (0) and the slabs' top faces. Relief is geometry in MuJoCo, not a height field: box geoms stepped 2.9x
// faster than an hfield of the same stairs (docs/results.md, "Relief: geometry or a height field").
#include <Eigen/Dense>

#include <optional>
#include <random>
#include <vector>

#include "core/geometry.h"

namespace tandem {

class HeightGrid;

/// An oriented box: centre and half sizes along its own axes, turned by `yaw` about world z and then by `pitch`
/// about its own y axis (pitch > 0 raises its +x end).
struct Slab {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d half{0.5, 0.5, 0.5};
  double yaw = 0.0, pitch = 0.0;
  /// The slab's axes in world coordinates (columns x, y, z).
  Eigen::Matrix3d rotation() const;
  /// MuJoCo's quaternion (w, x, y, z) of rotation().
  Eigen::Vector4d quaternion() const;
  /// Height of the top face above the world point (x, y), or nullopt where the top face does not cover it.
  std::optional<double> top_height(double x, double y) const;
  /// Radius of the slab's footprint about its centre's (x, y) (half its horizontal diagonal, pitch ignored).
  double footprint_radius() const { return std::hypot(half.x(), half.y()); }
};

/// The ground's height at (x, y): the floor (0) or the highest slab top covering the point.
double relief_height(const std::vector<Slab>& slabs, double x, double y);

/// A ramp: its low edge's centre at (x, y), climbing along heading `yaw` over a horizontal `length` from height
/// `from` to height `to` (to < from: it descends), `width` across; its slab reaches kRampUnderside below the floor.
struct RampSpec {
  double x = 0.0, y = 0.0, yaw = 0.0;
  double length = 2.0, width = 2.0, from = 0.0, to = 0.5;
};
/// Stairs: the first riser's centre at (x, y), walking along `yaw`; `steps` treads of `run`, tread k (1..steps) at
/// `from + k rise` (rise < 0 goes down), each a solid block from the floor; a tread at or below the floor is left out.
struct StairsSpec {
  double x = 0.0, y = 0.0, yaw = 0.0;
  double width = 2.0, run = 0.3, rise = 0.12, from = 0.0;
  int steps = 6;
};
/// A landing (or platform): a solid block centred at (x, y), turned by `yaw`, its top at `height`.
struct LandingSpec {
  double x = 0.0, y = 0.0, yaw = 0.0;
  double size_x = 2.0, size_y = 2.0, height = 0.5;
};

/// How far below its lowest point a ramp's slab reaches [m], so that its high end never floats.
inline constexpr double kRampUnderside = 0.1;

/// The slab of a ramp: its top face from (x, y, from) to the far edge at `to`.
Slab ramp_slab(const RampSpec& r);
/// The treads of a flight of stairs, first riser first.
std::vector<Slab> stairs_slabs(const StairsSpec& s);
/// The block of a landing.
Slab landing_slab(const LandingSpec& l);

/// True when `ground`'s height at the pose's centre and `probe` ahead, behind and to each side of it (the pose's
/// axes) spans at most `tol`: a base stands on the floor or a landing, not on stairs or a ramp.
bool ground_level_at(const HeightGrid& ground, const SE2& pose, double probe, double tol);
/// Raises every cell of `grid` to the relief's height at its centre where that is higher.
void rasterize_relief(const std::vector<Slab>& slabs, HeightGrid& grid);
/// The height a cliff cell is marked with in an obstacle grid at least [m] (above any occupancy threshold).
inline constexpr float kCliffMarkHeight = 1.0f;
/// Marks as obstacles in `obstacles` (same cells as `ground`) the cells of `ground` whose height differs from a
/// 4-neighbour's by more than `max_step`: a cliff the robots cannot step, unlike a stair's riser.
void mark_cliffs(const HeightGrid& ground, double max_step, HeightGrid& obstacles);

/// A mound of stairs on all four sides: `steps` nested squares turned by `yaw`, the top one `top_side` wide,
/// each `run` wider on every side than the one above and `rise` lower.
std::vector<Slab> stair_mound(const Vec2& centre, double yaw, double top_side, int steps, double rise, double run);
/// A ramp ridge along `yaw`: a ramp of horizontal `ramp_length` up to a `platform` long landing `top` high and a
/// ramp down, `width` across (its long sides are cliffs).
std::vector<Slab> ramp_ridge(const Vec2& centre, double yaw, double ramp_length, double platform, double width,
                             double top);
/// A stair ridge along `yaw`: `steps` risers of `rise` (treads `run` deep) up to a `platform` long landing
/// `steps x rise` high and as many down, `width` across (its long sides are cliffs where a tread is high enough).
std::vector<Slab> stair_ridge(const Vec2& centre, double yaw, int steps, double rise, double run, double platform,
                              double width);

/// One square tile of the locomotion task's relief curriculum (legged_gym's terrain types), centred at the origin.
enum class ReliefTileType : int { kFlat = 0, kRough, kSlope, kStairsUp, kStairsDown, kNumTypes };
/// "flat", "rough", "slope", "stairs_up", "stairs_down".
const char* relief_tile_name(ReliefTileType t);

/// What a tile of a given difficulty holds, drawn by `relief_tile`.
struct ReliefTileParams {
  double tile_size = 8.0;         ///< side of the square tile [m]
  double slope_deg = 0.0;         ///< slope tiles: a bowl of four planes at this slope
  double stair_rise = 0.1;        ///< stairs: step height [m]
  double stair_run = 0.3;         ///< stairs: tread depth [m]
  int stair_steps = 8;            ///< stairs: treads from the centre outward
  double rough_height = 0.03;     ///< rough: blocks up to this high [m]
  int rough_blocks = 24;          ///< rough: this many flat blocks
  double rough_block_size = 0.6;  ///< rough: block sides up to this [m]
};

/// The slabs of a tile of `type` centred at the origin, the robot starting at the centre on the floor or the top:
/// slope, a bowl (the ground rises outward along both axes at slope_deg, the centre at 0); stairs up, a pit whose
/// rings of treads climb outward by stair_rise (4 slabs a ring); stairs down, a mound whose centre platform stands
/// stair_steps x stair_rise high and whose treads descend outward; rough, random flat blocks. Deterministic given rng.
std::vector<Slab> relief_tile(ReliefTileType type, const ReliefTileParams& p, std::mt19937& rng);

}  // namespace tandem
