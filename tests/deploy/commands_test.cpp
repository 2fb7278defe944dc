#include "deploy/commands.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace tandem {
namespace {

TEST(WaypointCommand, PointsToTheNextWaypointInTheObjectFrame) {
  WaypointCommand w({{0, 0}, {3, 0}, {3, 4}}, 0.5);
  EXPECT_EQ(w.next_waypoint(), 1);
  // Object at the origin facing +y (yaw pi/2): waypoint (3, 0) lies along the object's -y.
  Vec2 c = w.update({0, 0, std::numbers::pi / 2});
  EXPECT_NEAR(c.x(), 0.0, 1e-12);
  EXPECT_NEAR(c.y(), -1.0, 1e-12);
  // Within 0.5 m of (3, 0): on to (3, 4), straight ahead of an object with yaw pi/2.
  c = w.update({2.7, 0.1, std::numbers::pi / 2});
  EXPECT_EQ(w.next_waypoint(), 2);
  EXPECT_NEAR(c.x(), 3.9 / std::hypot(0.3, 3.9), 1e-12);
  EXPECT_NEAR(c.y(), -0.3 / std::hypot(0.3, 3.9), 1e-12);
  EXPECT_NEAR(c.norm(), 1.0, 1e-12);
  EXPECT_FALSE(w.done());
  w.update({3, 3.8, 0});
  EXPECT_TRUE(w.done());
}

TEST(WaypointCommand, TheDistanceIsTheWayLeftToTheTargetWaypoint) {
  WaypointCommand w({{0, 0}, {3, 0}, {3, 4}}, 0.5);
  w.update({0, 0, 0});
  EXPECT_NEAR(w.distance(), 3.0, 1e-12);
  w.update({2.7, 0.0, 0});  // on to (3, 4): hypot(0.3, 4)
  EXPECT_NEAR(w.distance(), std::hypot(0.3, 4.0), 1e-12);
  // Along a route around a wall: (2.7, 0) -> (5, 0) -> (5, 4) -> (3, 4): 2.3 + 4 + 2.
  w.update({2.7, 0.0, 0}, {{5, 0}, {5, 4}, {3, 4}}, 1.0);
  EXPECT_NEAR(w.distance(), 8.3, 1e-12);
}

TEST(WaypointCommand, RejectsNonFiniteWaypoints) {
  EXPECT_THROW(WaypointCommand({{0, 0}, {NAN, 1}}, 0.5), UserError);
  EXPECT_THROW(WaypointCommand({}, 0.5), UserError);
}

TEST(JoystickCommand, NormalisesAboveTheDeadZoneAndRejectsBadAxes) {
  JoystickCommand j(0.2);
  EXPECT_FALSE(j.engaged());
  EXPECT_FALSE(j.set_axes(0.1, 0.1).has_value());  // inside the dead zone: no direction yet
  EXPECT_FALSE(j.engaged());
  EXPECT_FALSE(j.set_axes(0.3, 0.4).has_value());
  EXPECT_TRUE(j.engaged());
  EXPECT_NEAR(j.c_obj().x(), 0.6, 1e-12);
  EXPECT_NEAR(j.c_obj().y(), 0.8, 1e-12);
  EXPECT_FALSE(j.set_axes(0.05, 0.0).has_value());  // released: the last direction is kept
  EXPECT_NEAR(j.c_obj().x(), 0.6, 1e-12);
  EXPECT_TRUE(j.set_axes(1.5, 0.0).has_value());
  EXPECT_TRUE(j.set_axes(0.0, NAN).has_value());
  EXPECT_EQ(j.rejected(), 2);
  EXPECT_NEAR(j.c_obj().y(), 0.8, 1e-12);
}

}  // namespace
}  // namespace tandem
