#pragma once
// Where a global route steers the object: one rule for training and evaluation (CarryEnv::set_route) and for the
// deployed pipeline (DeployPipeline::set_route), so that a policy meets the same commands in both.
#include <vector>

#include "core/geometry.h"

namespace tandem {

/// The first point of `route` at least `lookahead` from `object`, but never past `next_waypoint`: a route point
/// within `reach` of the waypoint stands for it, and the waypoint itself is returned (it must be reached within
/// R_wp, not cut). The route's last point when none is that far; `route` must not be empty.
inline Vec2 route_lookahead_target(const std::vector<Vec2>& route, const Vec2& next_waypoint, const Vec2& object,
                                   double reach, double lookahead) {
  for (const Vec2& p : route) {
    if ((p - next_waypoint).norm() <= reach) return next_waypoint;
    if ((p - object).norm() >= lookahead) return p;
  }
  return route.back();
}

/// The way left to `next_waypoint` along the commanded line (observation.waypoint_distance's d_wp): from `object` to
/// route_lookahead_target's point, then along the route to the first point within `reach` of the waypoint, then to
/// the waypoint (straight on from the route's end when none is). An empty route: the straight distance.
inline double route_length_to_waypoint(const std::vector<Vec2>& route, const Vec2& next_waypoint, const Vec2& object,
                                       double reach, double lookahead) {
  if (route.empty()) return (next_waypoint - object).norm();
  // The look-ahead target's index, as route_lookahead_target picks it.
  std::size_t t = 0;
  while (t < route.size() && (route[t] - next_waypoint).norm() > reach && (route[t] - object).norm() < lookahead) ++t;
  if (t < route.size() && (route[t] - next_waypoint).norm() <= reach) return (next_waypoint - object).norm();
  if (t == route.size()) t = route.size() - 1;  // no point that far: the route's last point is the target
  double d = (route[t] - object).norm();
  for (std::size_t i = t + 1; i < route.size(); ++i) {
    if ((route[i] - next_waypoint).norm() <= reach) return d + (next_waypoint - route[i - 1]).norm();
    d += (route[i] - route[i - 1]).norm();
  }
  return d + (next_waypoint - route.back()).norm();
}

}  // namespace tandem
