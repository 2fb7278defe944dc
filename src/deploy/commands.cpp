#include "deploy/commands.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"
#include "env/route_target.h"

namespace tandem {

WaypointCommand::WaypointCommand(std::vector<Vec2> waypoints, double radius)
    : waypoints_(std::move(waypoints)), radius_(radius), next_(waypoints_.size() > 1 ? 1 : 0) {
  if (waypoints_.empty()) throw UserError("a waypoint command needs at least one waypoint");
  for (std::size_t k = 0; k < waypoints_.size(); ++k)
    if (!waypoints_[k].allFinite()) throw UserError(fmt::format("waypoint {} is not finite", k));
  TANDEM_CHECK(radius_ > 0.0, "the waypoint radius must be positive");
}

Vec2 WaypointCommand::update(const SE2& object) { return update(object, {}, 0.0); }

Vec2 WaypointCommand::update(const SE2& object, const std::vector<Vec2>& route, double lookahead) {
  const int n = static_cast<int>(waypoints_.size());
  while (next_ < n && (waypoints_[next_] - object.position()).norm() < radius_) ++next_;
  const Vec2& wp = waypoints_[std::min(next_, n - 1)];
  const Vec2 target = route.empty() ? wp : route_lookahead_target(route, wp, object.position(), radius_, lookahead);
  const Vec2 to_wp = target - object.position();
  if (to_wp.norm() > 1e-9) c_obj_ = rotate(to_wp, -object.yaw).normalized();
  d_wp_ = route_length_to_waypoint(route, wp, object.position(), radius_, lookahead);
  return c_obj_;
}

JoystickCommand::JoystickCommand(double deadzone) : deadzone_(deadzone) {}

std::optional<std::string> JoystickCommand::set_axes(double forward, double left) {
  for (const double a : {forward, left})
    if (!std::isfinite(a) || std::abs(a) > 1.0) {
      ++rejected_;
      return fmt::format("joystick axis {} outside [-1, 1]", a);
    }
  const Vec2 d(forward, left);
  if (d.norm() > deadzone_ && d.norm() > 1e-9) {
    c_obj_ = d.normalized();
    engaged_ = true;
  }
  return std::nullopt;
}

}  // namespace tandem
