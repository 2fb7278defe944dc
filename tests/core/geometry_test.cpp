#include "core/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tandem {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTol = 1e-12;

void expect_vec_near(const Vec2& a, const Vec2& b, double tol = kTol) {
  EXPECT_NEAR(a.x(), b.x(), tol) << "a = (" << a.x() << ", " << a.y() << "), b = (" << b.x() << ", " << b.y() << ")";
  EXPECT_NEAR(a.y(), b.y(), tol) << "a = (" << a.x() << ", " << a.y() << "), b = (" << b.x() << ", " << b.y() << ")";
}

// ---- wrap_angle -------------------------------------------------------------------------------------------

TEST(WrapAngle, PiStaysPi) { EXPECT_DOUBLE_EQ(wrap_angle(kPi), kPi); }

TEST(WrapAngle, MinusPiBecomesPi) { EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi); }

TEST(WrapAngle, OddMultiplesOfPiBecomePi) {
  EXPECT_NEAR(wrap_angle(3.0 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-3.0 * kPi), kPi, 1e-12);
  EXPECT_GT(wrap_angle(3.0 * kPi), 0.0);
  EXPECT_GT(wrap_angle(-3.0 * kPi), 0.0);
}

TEST(WrapAngle, SmallValuesUnchanged) {
  for (double a : {0.0, 0.1, -0.1, 1.0, -1.0, 3.0, -3.0, kPi - 1e-9, -kPi + 1e-9}) EXPECT_DOUBLE_EQ(wrap_angle(a), a);
}

TEST(WrapAngle, ResultInHalfOpenInterval) {
  for (double a = -20.0; a <= 20.0; a += 0.137) {
    const double w = wrap_angle(a);
    EXPECT_GT(w, -kPi) << a;
    EXPECT_LE(w, kPi) << a;
    // Same angle: differs by a whole number of turns.
    const double turns = (a - w) / (2.0 * kPi);
    EXPECT_NEAR(turns, std::round(turns), 1e-9) << a;
  }
  EXPECT_NEAR(wrap_angle(2.0 * kPi), 0.0, 1e-12);
  EXPECT_NEAR(wrap_angle(1.5 * kPi), -0.5 * kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-1.5 * kPi), 0.5 * kPi, 1e-12);
}

// ---- rotate -----------------------------------------------------------------------------------------------

TEST(Rotate, QuarterAndHalfTurns) {
  expect_vec_near(rotate({1.0, 0.0}, 0.5 * kPi), {0.0, 1.0});
  expect_vec_near(rotate({0.0, 1.0}, 0.5 * kPi), {-1.0, 0.0});
  expect_vec_near(rotate({1.0, 2.0}, kPi), {-1.0, -2.0});
  expect_vec_near(rotate({1.0, 2.0}, 0.0), {1.0, 2.0});
  expect_vec_near(rotate({1.0, 0.0}, -0.5 * kPi), {0.0, -1.0});
}

TEST(Rotate, ArbitraryAngleByHand) {
  // 30 deg: cos = sqrt(3)/2, sin = 1/2. (2, 1) -> (2c - s, 2s + c).
  const double c = std::sqrt(3.0) / 2.0, s = 0.5;
  expect_vec_near(rotate({2.0, 1.0}, kPi / 6.0), {2.0 * c - s, 2.0 * s + c});
}

TEST(Rotate, InverseAndNorm) {
  const Vec2 v{0.3, -1.7};
  for (double yaw : {0.2, -2.5, 4.0}) {
    expect_vec_near(rotate(rotate(v, yaw), -yaw), v);
    EXPECT_NEAR(rotate(v, yaw).norm(), v.norm(), kTol);
  }
}

// ---- SE2 --------------------------------------------------------------------------------------------------

TEST(SE2, TransformByHand) {
  const SE2 pose{1.0, 2.0, 0.5 * kPi};
  // Local +x is world +y.
  expect_vec_near(pose.transform({1.0, 0.0}), {1.0, 3.0});
  expect_vec_near(pose.transform({0.0, 1.0}), {0.0, 2.0});
  expect_vec_near(pose.inverse_transform({1.0, 3.0}), {1.0, 0.0});
  expect_vec_near(pose.position(), {1.0, 2.0});
  expect_vec_near(pose.transform({0.0, 0.0}), pose.position());
}

TEST(SE2, TransformRoundTrip) {
  for (const SE2& pose : {SE2{0.0, 0.0, 0.0}, SE2{1.5, -2.0, 0.7}, SE2{-3.0, 4.0, -2.9}, SE2{10.0, 0.1, kPi}}) {
    for (const Vec2& p : {Vec2{0.0, 0.0}, Vec2{1.0, -1.0}, Vec2{-2.5, 3.25}}) {
      expect_vec_near(pose.inverse_transform(pose.transform(p)), p, 1e-12);
      expect_vec_near(pose.transform(pose.inverse_transform(p)), p, 1e-12);
    }
  }
}

// ---- Twist2 -----------------------------------------------------------------------------------------------

TEST(Twist2, ExpressedInRotatedByHand) {
  const Twist2 t{1.0, 0.0, 0.3};
  // A frame rotated by +90 deg: world +x is its -y.
  const Twist2 q = t.expressed_in_rotated(0.5 * kPi);
  EXPECT_NEAR(q.vx, 0.0, kTol);
  EXPECT_NEAR(q.vy, -1.0, kTol);
  EXPECT_EQ(q.wz, 0.3);
  // Rotated by 180 deg: both components flip, the yaw rate does not.
  const Twist2 h = Twist2{0.5, -0.25, -1.0}.expressed_in_rotated(kPi);
  EXPECT_NEAR(h.vx, -0.5, kTol);
  EXPECT_NEAR(h.vy, 0.25, kTol);
  EXPECT_EQ(h.wz, -1.0);
  // 30 deg: R(-30) (2, 1) = (2c + s, -2s + c).
  const double c = std::sqrt(3.0) / 2.0, s = 0.5;
  const Twist2 r = Twist2{2.0, 1.0, 0.0}.expressed_in_rotated(kPi / 6.0);
  EXPECT_NEAR(r.vx, 2.0 * c + s, kTol);
  EXPECT_NEAR(r.vy, -2.0 * s + c, kTol);
  expect_vec_near(Twist2{2.0, 1.0, 0.0}.linear(), {2.0, 1.0});
}

TEST(Twist2, ExpressedInRotatedMatchesSE2) {
  // A velocity in world, expressed in a frame with yaw `yaw`, is the frame's inverse rotation of it.
  const SE2 frame{3.0, -1.0, 1.1};
  const Twist2 world{0.4, -0.9, 0.2};
  const Twist2 local = world.expressed_in_rotated(frame.yaw);
  expect_vec_near(local.linear(), frame.inverse_transform(frame.position() + world.linear()));
  const Twist2 back = local.expressed_in_rotated(-frame.yaw);
  expect_vec_near(back.linear(), world.linear());
}

// ---- object frame from mounts -----------------------------------------------------------------------------

TEST(ObjectFrame, MountsAlongYGiveYawZero) {
  const Vec2 m1{0.0, -1.0}, m2{0.0, 1.0};
  const SE2 f = object_frame_from_mounts(m1, m2);
  EXPECT_NEAR(f.x, 0.0, kTol);
  EXPECT_NEAR(f.y, 0.0, kTol);
  EXPECT_NEAR(f.yaw, 0.0, kTol);
  expect_vec_near(f.transform({0.0, 1.0}), m2);
  expect_vec_near(f.transform({0.0, -1.0}), m1);
}

TEST(ObjectFrame, MountsAlongMinusXGiveYawHalfPi) {
  // d = m2 - m1 = (-2, 0): object +y is world -x, so object +x is world +y: yaw = atan2(0, -2) - pi/2 = pi/2.
  const Vec2 m1{1.0, 0.0}, m2{-1.0, 0.0};
  const SE2 f = object_frame_from_mounts(m1, m2);
  EXPECT_NEAR(f.x, 0.0, kTol);
  EXPECT_NEAR(f.y, 0.0, kTol);
  EXPECT_NEAR(f.yaw, 0.5 * kPi, kTol);
  expect_vec_near(f.transform({0.0, 1.0}), m2);
  expect_vec_near(f.transform({0.0, -1.0}), m1);
  expect_vec_near(f.transform({1.0, 0.0}), {0.0, 1.0});  // object +x is world +y
}

TEST(ObjectFrame, MountsAlongPlusXGiveYawMinusHalfPi) {
  const SE2 f = object_frame_from_mounts({-1.0, 0.0}, {1.0, 0.0});
  EXPECT_NEAR(f.yaw, -0.5 * kPi, kTol);
  expect_vec_near(f.transform({0.0, 1.0}), {1.0, 0.0});
}

TEST(ObjectFrame, MountsAlongMinusYGiveYawPi) {
  // d = (0, -2): atan2 = -pi/2, minus pi/2 is -pi, which wraps to +pi.
  const SE2 f = object_frame_from_mounts({0.0, 1.0}, {0.0, -1.0});
  EXPECT_NEAR(f.yaw, kPi, kTol);
  expect_vec_near(f.transform({0.0, 1.0}), {0.0, -1.0});
}

TEST(ObjectFrame, GeneralMountsRecoverThePose) {
  // Build mounts from a known object pose and bar length, recover the pose.
  const double half = 1.0;  // L = 2
  for (const SE2& pose : {SE2{2.0, -3.0, 0.4}, SE2{-1.0, 5.0, -2.2}, SE2{0.5, 0.5, 3.0}}) {
    const Vec2 m1 = pose.transform({0.0, -half}), m2 = pose.transform({0.0, half});
    const SE2 f = object_frame_from_mounts(m1, m2);
    EXPECT_NEAR(f.x, pose.x, 1e-12);
    EXPECT_NEAR(f.y, pose.y, 1e-12);
    EXPECT_NEAR(wrap_angle(f.yaw - pose.yaw), 0.0, 1e-12);
    EXPECT_GT(f.yaw, -kPi);
    EXPECT_LE(f.yaw, kPi);
    expect_vec_near(f.transform({0.0, half}), m2, 1e-12);
    expect_vec_near(f.inverse_transform(m1), {0.0, -half}, 1e-12);
  }
}

}  // namespace
}  // namespace tandem
