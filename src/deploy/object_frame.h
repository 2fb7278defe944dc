#pragma once
// The shared world frame and the object frame of paper V ("Hardware setup") from the two robots' pose estimates:
// each robot estimates its base pose and twist in its own odometry frame; fixed transforms put both odometry frames
// into one world frame, and the object frame follows from the two base positions there.
#include <array>

#include "core/geometry.h"

namespace tandem {

/// One robot's state estimate as its odometry publishes it (nav_msgs/Odometry): pose in its odometry frame,
/// twist in its base frame, stamped with the time of the measurement [s].
struct RobotEstimate {
  double stamp;
  SE2 pose_in_odom;
  Twist2 twist_in_base;
};

/// The paper's alignment of the two odometry frames (V): with both bases' x-axes aligned at start, world is agent 1's
/// odometry frame (identity) and agent 2's odometry frame is world translated by +L along y (the paper publishes world
/// from map2 "with a translation of -L along the y-axis"). Returns T_world_odom for agent 1 and agent 2.
std::array<SE2, 2> paper_odometry_alignment(double L);

/// A pose in odometry frame `odom` expressed in world, given T_world_odom.
SE2 compose(const SE2& world_from_odom, const SE2& pose_in_odom);

/// The object frame and every twist the observation needs, in world and object frames.
struct ObjectState {
  SE2 object;               ///< object frame in world
  std::array<SE2, 2> base;  ///< base poses in world
  Twist2 v_obj_in_world;    ///< object twist in world
  std::array<Twist2, 2> v_base_in_world;
  Twist2 v_obj_in_obj;
  std::array<Twist2, 2> v_base_in_obj;
  std::array<double, 2> psi_obj_base;  ///< yaw of base i relative to the object frame, wrapped [rad]
};

/// The object state from both robots' estimates and their odometry-to-world transforms (paper V, the equations
/// after "where all the quantities are expressed in world frame"): r_obj = (r_base1 + r_base2) / 2,
/// v_obj = (v_base1 + v_base2) / 2, w_obj = (v_base2 - v_base1) . perp(r_base2 - r_base1) / |r_base2 - r_base1|^2,
/// y-axis from agent 1 to agent 2 (geometry.h object_frame_from_mounts, the same as the simulator's World).
ObjectState object_state(const std::array<RobotEstimate, 2>& robots, const std::array<SE2, 2>& world_from_odom);

/// `e` carried forward to time `t` at its own constant body twist (latency compensation): the SE(2) exponential
/// of twist_in_base over dt = t - e.stamp (dt < 0 is taken as 0), stamped `t`; the twist is kept.
RobotEstimate predicted_to(const RobotEstimate& e, double t);

/// The object twist by finite difference of two object poses `dt` apart (an alternative to the robots' twists): the
/// linear part in world, the yaw rate of the wrapped yaw difference.
Twist2 object_twist_by_difference(const SE2& before, const SE2& after, double dt);

}  // namespace tandem
