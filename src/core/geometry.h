#pragma once
// Planar geometry in the paper's frames: `world` (fixed), `object` (bar centre, y from agent 1 to agent 2),
// `base_i` (robot i). SE2 is a planar pose, Twist2 a planar velocity (v_x, v_y, w_z) expressed in some frame.
#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace tandem {

using Vec2 = Eigen::Vector2d;

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

/// Rotates a planar vector by `yaw` (frame b expressed in frame a: v_a = R(yaw) v_b).
inline Vec2 rotate(const Vec2& v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

/// Planar velocity (v_x, v_y, w_z). The frame it is expressed in is part of the variable's name.
struct Twist2 {
  double vx = 0.0, vy = 0.0, wz = 0.0;
  Vec2 linear() const { return {vx, vy}; }
  /// The same twist expressed in a frame rotated by `yaw` relative to the current one (inverse rotation).
  Twist2 expressed_in_rotated(double yaw) const {
    const Vec2 v = rotate(linear(), -yaw);
    return {v.x(), v.y(), wz};
  }
};

/// Planar pose of a frame in world: position (x, y) and heading yaw.
struct SE2 {
  double x = 0.0, y = 0.0, yaw = 0.0;
  Vec2 position() const { return {x, y}; }
  /// Maps a point given in this frame to the parent frame.
  Vec2 transform(const Vec2& p_local) const { return position() + rotate(p_local, yaw); }
  /// Maps a point given in the parent frame into this frame.
  Vec2 inverse_transform(const Vec2& p_parent) const { return rotate(p_parent - position(), -yaw); }
};

/// Object frame from the two mount points (paper eq. 9): origin at the midpoint, y-axis from 1 to 2.
inline SE2 object_frame_from_mounts(const Vec2& r_mount1_in_world, const Vec2& r_mount2_in_world) {
  const Vec2 mid = 0.5 * (r_mount1_in_world + r_mount2_in_world);
  const Vec2 d = r_mount2_in_world - r_mount1_in_world;
  return {mid.x(), mid.y(), wrap_angle(std::atan2(d.y(), d.x()) - 0.5 * std::numbers::pi)};
}

}  // namespace tandem
