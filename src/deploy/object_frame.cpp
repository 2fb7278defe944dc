#include "deploy/object_frame.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace tandem {

std::array<SE2, 2> paper_odometry_alignment(double L) { return {SE2{0.0, 0.0, 0.0}, SE2{0.0, L, 0.0}}; }

SE2 compose(const SE2& world_from_odom, const SE2& pose_in_odom) {
  const Vec2 p = world_from_odom.transform(pose_in_odom.position());
  return {p.x(), p.y(), wrap_angle(world_from_odom.yaw + pose_in_odom.yaw)};
}

RobotEstimate predicted_to(const RobotEstimate& e, double t) {
  const double dt = std::max(t - e.stamp, 0.0);
  const double theta = e.twist_in_base.wz * dt;
  // Displacement in the start base frame: V(theta) v dt with V = [[sin, -(1 - cos)], [1 - cos, sin]] / theta
  // (-> the identity as theta -> 0; the series below 1e-6 rad keeps it exact to double precision).
  double a = 1.0, b = 0.0;  // sin(theta) / theta, (1 - cos(theta)) / theta
  if (std::abs(theta) > 1e-6) {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta;
  } else {
    a = 1.0 - theta * theta / 6.0;
    b = theta / 2.0;
  }
  const Vec2 v = e.twist_in_base.linear() * dt;
  const Vec2 d_in_base{a * v.x() - b * v.y(), b * v.x() + a * v.y()};
  RobotEstimate out = e;
  const Vec2 p = e.pose_in_odom.transform(d_in_base);
  out.pose_in_odom = {p.x(), p.y(), wrap_angle(e.pose_in_odom.yaw + theta)};
  out.stamp = std::max(t, e.stamp);
  return out;
}

ObjectState object_state(const std::array<RobotEstimate, 2>& robots, const std::array<SE2, 2>& world_from_odom) {
  ObjectState s;
  for (int i = 0; i < 2; ++i) {
    s.base[i] = compose(world_from_odom[i], robots[i].pose_in_odom);
    // The twist is measured in the base frame; rotate it into world by the base's world yaw.
    const Vec2 v = rotate(robots[i].twist_in_base.linear(), s.base[i].yaw);
    s.v_base_in_world[i] = {v.x(), v.y(), robots[i].twist_in_base.wz};
  }
  // Paper V, eq. (position): r_obj = (r_base1 + r_base2) / 2; y-axis from agent 1 to agent 2 (eq. 9 of the method).
  s.object = object_frame_from_mounts(s.base[0].position(), s.base[1].position());
  // Paper V, eq. (linear velocity): v_obj_xy = (v_base1_xy + v_base2_xy) / 2.
  const Vec2 v1 = s.v_base_in_world[0].linear(), v2 = s.v_base_in_world[1].linear();
  const Vec2 v = 0.5 * (v1 + v2);
  // Paper V, eq. (angular velocity): the relative velocity of the mounts projected on the bar's normal, over the
  // mount distance — w_obj_z = (v_base2 - v_base1) . perp(r) / |r|^2 with r = r_base2 - r_base1 (the paper prints
  // r_obj; with both mounts on the bar this is the rigid-body yaw rate, as sim/world.cpp computes it).
  const Vec2 r = s.base[1].position() - s.base[0].position();
  const Vec2 perp(-r.y(), r.x());
  const double wz = (v2 - v1).dot(perp) / std::max(r.squaredNorm(), 1e-12);
  s.v_obj_in_world = {v.x(), v.y(), wz};
  s.v_obj_in_obj = s.v_obj_in_world.expressed_in_rotated(s.object.yaw);
  for (int i = 0; i < 2; ++i) {
    s.v_base_in_obj[i] = s.v_base_in_world[i].expressed_in_rotated(s.object.yaw);
    s.psi_obj_base[i] = wrap_angle(s.base[i].yaw - s.object.yaw);
  }
  return s;
}

Twist2 object_twist_by_difference(const SE2& before, const SE2& after, double dt) {
  TANDEM_CHECK(dt > 0.0, "a finite-difference twist needs dt > 0");
  return {(after.x - before.x) / dt, (after.y - before.y) / dt, wrap_angle(after.yaw - before.yaw) / dt};
}

}  // namespace tandem
