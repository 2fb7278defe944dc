#include "env/route_target.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tandem {
namespace {

TEST(RouteLengthToWaypoint, WithoutARouteIsTheStraightDistance) {
  EXPECT_DOUBLE_EQ(route_length_to_waypoint({}, {3.0, 4.0}, {0.0, 0.0}, 0.5, 1.5), 5.0);
}

TEST(RouteLengthToWaypoint, FollowsTheRouteFromItsLookaheadPointToTheWaypoint) {
  // Object at the origin, waypoint (4, 0) behind a wall; route (0.5, 0.5), (0, 2), (4, 2), (4, 0.2).
  // The look-ahead point (>= 1.5 m away) is (0, 2): 2, then 4 to (4, 2), then (4, 0.2) stands for the waypoint
  // (within 0.5), so the last leg runs from (4, 2) to the waypoint itself: 2 + 4 + 2 = 8.
  const std::vector<Vec2> route = {{0.5, 0.5}, {0.0, 2.0}, {4.0, 2.0}, {4.0, 0.2}};
  EXPECT_DOUBLE_EQ(route_length_to_waypoint(route, {4.0, 0.0}, {0.0, 0.0}, 0.5, 1.5), 8.0);
  // The look-ahead target is the waypoint itself once a point within reach comes first: the straight distance.
  EXPECT_DOUBLE_EQ(route_length_to_waypoint(route, {4.0, 0.0}, {3.0, 1.5}, 0.5, 5.0), std::hypot(1.0, 1.5));
}

TEST(RouteLengthToWaypoint, RunsStraightOnFromTheRoutesEnd) {
  // No point is 1.5 m away, so the target is the route's last point (1, 0), then straight on to (5, 0): 1 + 4.
  EXPECT_DOUBLE_EQ(route_length_to_waypoint({{0.5, 0.0}, {1.0, 0.0}}, {5.0, 0.0}, {0.0, 0.0}, 0.5, 1.5), 5.0);
  // A route that never comes near the waypoint: to its look-ahead point (2, 0), along it to (2, 3), then 3 on.
  EXPECT_DOUBLE_EQ(route_length_to_waypoint({{2.0, 0.0}, {2.0, 3.0}}, {5.0, 3.0}, {0.0, 0.0}, 0.5, 1.5), 8.0);
}

}  // namespace
}  // namespace tandem
