#pragma once
// Scenarios shared by the tests, as scenario YAML text (load_scenario_from_string).

namespace tandem::testing {

/// A 1 m box crossing the object's +x axis at x = 1.5 from y = -3 (t = 0) to y = 3 (t = 4 s), 1.5 m/s; the object
/// starts at the origin facing +x.
inline constexpr const char* kCrossingBox = R"(
name: moving
duration_s: 10
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[20.0, 0.0]]
moving_obstacles:
  - {size_x: 1.0, size_y: 1.0, height: 1.0, keyframes: [{t: 0, x: 1.5, y: -3}, {t: 4, x: 1.5, y: 3}]}
)";

/// The goal behind the object frame: the object at the origin facing -x (yaw 180), the goal 6 m away at +x, a 1 m
/// box beside the way (what observation.turn is for).
inline constexpr const char* kGoalBehind = R"(
name: behind
duration_s: 20
start: {x: 0.0, y: 0.0, yaw_deg: 180.0}
waypoints: [[6.0, 0.5]]
obstacles:
  - {x: 2.0, y: 2.0, size_x: 1.0, size_y: 1.0, height: 1.0}
)";

}  // namespace tandem::testing
