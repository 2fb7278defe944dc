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

}  // namespace tandem
