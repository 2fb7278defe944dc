#pragma once
// The command sources of paper V: waypoint following (a list, as in the scenarios) and the operator's joystick
// (sensor_msgs/Joy axes); both give the unit command direction c_obj in the object frame.
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"

namespace tandem {

/// Follows a waypoint list in world: the next waypoint advances while the object origin is within `radius` of it
/// (as CarryEnv does with paths.R_wp); c_obj is the unit direction to it in the object frame.
class WaypointCommand {
 public:
  /// `waypoints` in world; waypoint 0 is the start and counts as reached (the scenarios' convention), so the first
  /// target is waypoint 1 (a single waypoint is its own target). Non-finite entries are a UserError.
  WaypointCommand(std::vector<Vec2> waypoints, double radius);
  /// Advances past reached waypoints and returns c_obj; when the object sits on the target, the last direction.
  Vec2 update(const SE2& object);
  /// As update(object), aiming along a global route: at route_lookahead_target(route, next waypoint, object,
  /// radius, lookahead) (env/route_target.h) when `route` is not empty.
  Vec2 update(const SE2& object, const std::vector<Vec2>& route, double lookahead);
  /// True when the last waypoint was reached.
  bool done() const { return next_ >= static_cast<int>(waypoints_.size()); }
  int next_waypoint() const { return next_; }
  /// The way left to the target waypoint as of the last update (env/route_target.h's route_length_to_waypoint).
  double distance() const { return d_wp_; }

 private:
  std::vector<Vec2> waypoints_;
  double radius_;
  int next_;
  Vec2 c_obj_{1.0, 0.0};
  double d_wp_ = 0.0;
};

/// The operator's stick: axes (forward, left) in [-1, 1] in the object frame; a deflection above the dead zone sets
/// the direction (normalised), a smaller one keeps the last.
class JoystickCommand {
 public:
  explicit JoystickCommand(double deadzone);
  /// Takes one reading; an axis that is non-finite or outside [-1, 1] is rejected (counted, the reading ignored)
  /// and the reason returned, else nullopt.
  std::optional<std::string> set_axes(double forward, double left);
  Vec2 c_obj() const { return c_obj_; }
  /// False until a deflection above the dead zone was read.
  bool engaged() const { return engaged_; }
  int rejected() const { return rejected_; }

 private:
  double deadzone_;
  Vec2 c_obj_{1.0, 0.0};
  bool engaged_ = false;
  int rejected_ = 0;
};

}  // namespace tandem
