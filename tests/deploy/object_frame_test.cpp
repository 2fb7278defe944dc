#include "deploy/object_frame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tandem {
namespace {

constexpr double kPi = std::numbers::pi;

RobotEstimate at(double x, double y, double yaw, Twist2 v = {}) { return {0.0, {x, y, yaw}, v}; }

TEST(ObjectFrame, PaperAlignmentPutsAgentTwoAtPlusL) {
  const auto a = paper_odometry_alignment(2.0);
  EXPECT_DOUBLE_EQ(a[0].x, 0.0);
  EXPECT_DOUBLE_EQ(a[0].y, 0.0);
  EXPECT_DOUBLE_EQ(a[1].x, 0.0);
  EXPECT_DOUBLE_EQ(a[1].y, 2.0);
  EXPECT_DOUBLE_EQ(a[1].yaw, 0.0);
  // Both robots at their odometry origins: the object sits at (0, 1) with yaw 0 (y-axis from agent 1 to 2).
  const ObjectState s = object_state({at(0, 0, 0), at(0, 0, 0)}, a);
  EXPECT_NEAR(s.object.x, 0.0, 1e-12);
  EXPECT_NEAR(s.object.y, 1.0, 1e-12);
  EXPECT_NEAR(s.object.yaw, 0.0, 1e-12);
}

TEST(ObjectFrame, HandComputedPoseAndTwists) {
  // Agent 1 at (1, 1), agent 2 at (3, 1) in world: r = (2, 0), so the y-axis points along +x and yaw = -pi/2;
  // the origin is (2, 1). Base 1 yawed 0, base 2 yawed pi/2.
  // Twists in base frames: base 1 moves (0.2, 0) in its frame = (0.2, 0) in world; base 2 moves (0.4, 0) in its
  // frame = (0, 0.4) in world. v_obj = (0.1, 0.2); w = (v2 - v1) . perp(r) / |r|^2 = (-0.2, 0.4) . (0, 2) / 4 = 0.2.
  const std::array<SE2, 2> identity{};
  const ObjectState s = object_state({at(1, 1, 0, {0.2, 0.0, 0.1}), at(3, 1, kPi / 2, {0.4, 0.0, -0.3})}, identity);
  EXPECT_NEAR(s.object.x, 2.0, 1e-12);
  EXPECT_NEAR(s.object.y, 1.0, 1e-12);
  EXPECT_NEAR(s.object.yaw, -kPi / 2, 1e-12);
  EXPECT_NEAR(s.v_obj_in_world.vx, 0.1, 1e-12);
  EXPECT_NEAR(s.v_obj_in_world.vy, 0.2, 1e-12);
  EXPECT_NEAR(s.v_obj_in_world.wz, 0.2, 1e-12);
  // In the object frame (yaw -pi/2): world (0.1, 0.2) -> rotate by +pi/2 -> (-0.2, 0.1).
  EXPECT_NEAR(s.v_obj_in_obj.vx, -0.2, 1e-12);
  EXPECT_NEAR(s.v_obj_in_obj.vy, 0.1, 1e-12);
  EXPECT_NEAR(s.psi_obj_base[0], kPi / 2, 1e-12);
  EXPECT_NEAR(std::abs(s.psi_obj_base[1]), kPi, 1e-9);
  EXPECT_NEAR(s.v_base_in_world[1].vx, 0.0, 1e-12);
  EXPECT_NEAR(s.v_base_in_world[1].vy, 0.4, 1e-12);
  EXPECT_NEAR(s.v_base_in_obj[1].vx, -0.4, 1e-12);
  EXPECT_NEAR(s.v_base_in_obj[1].wz, -0.3, 1e-12);
}

TEST(ObjectFrame, OdometryFramesAreComposed) {
  // Agent 2's odometry frame is rotated by pi/2 and shifted by (5, 0): its pose (1, 0, 0) is world (5, 1, pi/2).
  const SE2 p = compose({5.0, 0.0, kPi / 2}, {1.0, 0.0, 0.0});
  EXPECT_NEAR(p.x, 5.0, 1e-12);
  EXPECT_NEAR(p.y, 1.0, 1e-12);
  EXPECT_NEAR(p.yaw, kPi / 2, 1e-12);
}

TEST(ObjectFrame, PredictionIntegratesTheBodyTwistExactly) {
  // Straight ahead: facing +y at (1, 2), 1 m/s forward for 0.5 s -> (1, 2.5).
  RobotEstimate e{0.0, {1.0, 2.0, kPi / 2}, {1.0, 0.0, 0.0}};
  RobotEstimate p = predicted_to(e, 0.5);
  EXPECT_NEAR(p.pose_in_odom.x, 1.0, 1e-12);
  EXPECT_NEAR(p.pose_in_odom.y, 2.5, 1e-12);
  EXPECT_NEAR(p.pose_in_odom.yaw, kPi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(p.stamp, 0.5);
  EXPECT_DOUBLE_EQ(p.twist_in_base.vx, 1.0);
  // A quarter circle: 1 m/s forward at pi/2 rad/s for 1 s from the origin, radius R = 2/pi -> (R, R, pi/2).
  e = {0.0, {0.0, 0.0, 0.0}, {1.0, 0.0, kPi / 2}};
  p = predicted_to(e, 1.0);
  EXPECT_NEAR(p.pose_in_odom.x, 2.0 / kPi, 1e-12);
  EXPECT_NEAR(p.pose_in_odom.y, 2.0 / kPi, 1e-12);
  EXPECT_NEAR(p.pose_in_odom.yaw, kPi / 2, 1e-12);
  // Sideways (v_y = 1) on the same turn: V(pi/2) (0, 1) = (-(1 - cos) / theta, sin / theta) = (-2/pi, 2/pi).
  e.twist_in_base = {0.0, 1.0, kPi / 2};
  p = predicted_to(e, 1.0);
  EXPECT_NEAR(p.pose_in_odom.x, -2.0 / kPi, 1e-12);
  EXPECT_NEAR(p.pose_in_odom.y, 2.0 / kPi, 1e-12);
  // A turn too small for the closed form (1e-8 rad) agrees with the straight line to 1e-12 m.
  e.twist_in_base = {1.0, 0.0, 1e-8};
  p = predicted_to(e, 1.0);
  EXPECT_NEAR(p.pose_in_odom.x, 1.0, 1e-12);
  EXPECT_NEAR(p.pose_in_odom.y, 0.5e-8, 1e-12);
  // An estimate from the future is not moved back.
  e.stamp = 2.0;
  p = predicted_to(e, 1.0);
  EXPECT_DOUBLE_EQ(p.pose_in_odom.x, 0.0);
  EXPECT_DOUBLE_EQ(p.stamp, 2.0);
}

TEST(ObjectFrame, FiniteDifferenceTwistWrapsTheYaw) {
  const Twist2 v = object_twist_by_difference({0, 0, kPi - 0.01}, {0.1, -0.05, -kPi + 0.01}, 0.05);
  EXPECT_NEAR(v.vx, 2.0, 1e-12);
  EXPECT_NEAR(v.vy, -1.0, 1e-12);
  EXPECT_NEAR(v.wz, 0.4, 1e-9);
}

}  // namespace
}  // namespace tandem
