#pragma once
// The carrying system as the configuration planner sees it: a configuration (object pose and the two
// relative yaws of the bases to the bar), the footprints it covers (two base rectangles and the bar's
// capsule), and exact planar collision checks of those footprints against boxes.
#include <array>
#include <vector>

#include "config/config.h"
#include "core/geometry.h"
#include "terrain/terrain.h"

namespace tandem {

/// One system configuration: the object frame in world and the yaw of each base relative to it (the paper's
/// relative orientations of the agents with respect to the bar).
struct SystemConfiguration {
  SE2 object;
  double psi_obj_base1 = 0.0, psi_obj_base2 = 0.0;
};

/// Dimensions of the system's footprints and the heights that decide which boxes they can touch.
struct SystemGeometry {
  double L = 2.0;             ///< bar length between the mounts
  double base_length = 0.9;   ///< base footprint along base x
  double base_width = 0.5;    ///< base footprint along base y
  double base_bottom = 0.35;  ///< lowest point of a base: a box lower than this passes under it
  double bar_radius = 0.03;
  double bar_bottom = 0.82;  ///< lowest point of the bar
  double margin = 0.0;       ///< every footprint is grown by this [m]

  /// The geometry of a config's system (bar length `L` may differ from cfg.system.L), grown by `margin`.
  static SystemGeometry from_config(const SystemConfig& cfg, double L, double margin);
};

/// A rectangle in the plane: centre, half extents along its own axes, and yaw.
struct OrientedRect {
  Vec2 centre{0.0, 0.0};
  double half_x = 0.0, half_y = 0.0, yaw = 0.0;
  /// The footprint of a box.
  static OrientedRect of_box(const Box& b);
  std::array<Vec2, 4> corners() const;
  /// True when the point lies inside or on the rectangle.
  bool contains(const Vec2& p) const;
};

/// The height map's area seen from `object`: H along object x, W along object y, centred on the object frame.
inline OrientedRect height_map_area(const SE2& object, double H, double W) {
  return {object.position(), 0.5 * H, 0.5 * W, object.yaw};
}

/// True when two oriented rectangles overlap (separating-axis test; touching counts as overlap).
bool rects_overlap(const OrientedRect& a, const OrientedRect& b);
/// Distance from the segment p-q to an oriented rectangle (0 when they intersect).
double segment_rect_distance(const Vec2& p, const Vec2& q, const OrientedRect& r);

/// Poses of base 1 and base 2 (their mount points) for a configuration: base 1 at object y = -L/2.
std::array<SE2, 2> base_poses(const SystemConfiguration& q, double L);

/// Which part of the system a collision involves.
enum class Contact { kNone, kBase1, kBase2, kBar };

/// The first part of the system (base 1, base 2, then the bar) whose footprint, grown by the geometry's
/// margin, overlaps a box tall enough to reach it; kNone when the configuration is free.
Contact system_collision(const SystemConfiguration& q, const SystemGeometry& g, const std::vector<Box>& boxes);
/// True when system_collision is not kNone.
inline bool system_collides(const SystemConfiguration& q, const SystemGeometry& g, const std::vector<Box>& boxes) {
  return system_collision(q, g, boxes) != Contact::kNone;
}

/// The boxes whose footprint overlaps height_map_area(object, H, W): the local map knowledge the policy has.
std::vector<Box> crop_to_height_map(const std::vector<Box>& boxes, const SE2& object, double H, double W);

}  // namespace tandem
