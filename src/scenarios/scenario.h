#pragma once
// Scenarios as YAML files (configs/scenarios/*.yaml): start pose, waypoints, static, moving and random
// obstacles, duration, optional bar length. See docs/cli.md and docs/design.md for the schema. Angles are degrees in the files
// (keys ending in _deg) and radians in these structs.
#include <optional>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "terrain/terrain.h"

namespace tandem {

/// A keyframe of a moving obstacle: time [s] and world position (and yaw, radians).
struct Keyframe {
  double t = 0.0, x = 0.0, y = 0.0, yaw = 0.0;
};

/// A box moving piecewise-linearly through keyframes; it holds the first/last pose before/after them.
struct MovingBox {
  double size_x = 1.0, size_y = 1.0, height = 1.0;
  std::vector<Keyframe> keyframes;  ///< strictly increasing t
  /// The box at time `t`: x, y and yaw interpolated linearly (yaw as given, not wrapped). Needs a keyframe.
  Box at(double t) const;
};

/// Boxes scattered over `region` at area fraction `density`, reproducible by `seed`.
struct RandomObstacles {
  double density = 0.0;
  unsigned seed = 0;
  Rect region;
  double size_min = 1.0, size_max = 1.5;
  double height = 1.0;
};

/// The work budget of a scenario, checked at load: every coordinate within +-kScenarioExtent [m] (so the height
/// grid stays within (2 kScenarioExtent / resolution)^2 cells), at most this many boxes (given or scattered),
/// moving boxes, keyframes per moving box and waypoints, and a duration of at most kMaxScenarioDuration [s].
inline constexpr double kScenarioExtent = 100.0;
inline constexpr int kMaxScenarioObstacles = 2000;
inline constexpr int kMaxMovingObstacles = 64;
inline constexpr int kMaxKeyframes = 1000;
inline constexpr int kMaxWaypoints = 1000;
inline constexpr double kMaxScenarioDuration = 1800.0;
/// At most this many slabs of relief (a tread, a ramp or a landing each) in a scenario.
inline constexpr int kMaxReliefSlabs = 500;
/// The physical lower bounds of a scenario (configs/paper.yaml states them): a trial lasts at least
/// kMinScenarioDuration [s] (20 decisions at 20 Hz), and a box is at least kMinBoxSide [m] wide and
/// kMinBoxHeight [m] high (a finer box falls between the height grid's cells and the physics' tolerances).
inline constexpr double kMinScenarioDuration = 1.0;
inline constexpr double kMinBoxSide = 0.05;
inline constexpr double kMinBoxHeight = 0.05;
/// The fastest a moving obstacle may move between keyframes [m/s] (the system moves at most ~1 m/s).
inline constexpr double kMaxObstacleSpeed = 10.0;

/// One benchmark scenario.
struct Scenario {
  std::string name;
  double duration_s = 70.0;
  std::optional<double> bar_length;  ///< overrides the config's L when set
  SE2 start;                         ///< object frame at t = 0 (yaw in radians)
  std::vector<Vec2> waypoints;       ///< world xy, in order; the last is the goal
  std::vector<Box> obstacles;        ///< static boxes (random ones already expanded)
  std::vector<MovingBox> moving_obstacles;
  std::optional<RandomObstacles> random_obstacles;  ///< as given in the file (expanded into obstacles)
  std::vector<Slab> relief;                         ///< ramps, stairs and landings (walked on, not avoided)
  std::string source;                               ///< file it was loaded from
  std::string description;                          ///< optional free text from the file (empty when absent)
  /// Optional `class:` of the file (e.g. "moving", "dead_end"): a benchmark's tables pool its scenarios by it.
  std::string category;
};

/// Loads a scenario; every problem is a UserError naming file, line and key.
Scenario load_scenario(const std::string& path);
/// The same from YAML text; `name` stands for the file in messages.
Scenario load_scenario_from_string(const std::string& text, const std::string& name);

/// Scatters boxes for a RandomObstacles spec (deterministic by its seed): axis-aligned boxes, each side
/// uniform in [size_min, size_max], centre uniform so the box lies inside `region`, overlap allowed, added
/// until their summed area reaches density * region area. Keeps no clearance from anything.
std::vector<Box> expand_random_obstacles(const RandomObstacles& spec);
/// The same, but a drawn box whose footprint comes within kRandomStartClearance of `start` or within
/// kRandomWaypointClearance of a waypoint is re-drawn (at most kRandomMaxDraws tries per box), so that
/// the start and the waypoints stay free. When a box cannot be placed the boxes so far are returned,
/// short of the target area (load_scenario reports that as a UserError).
std::vector<Box> expand_random_obstacles(const RandomObstacles& spec, const Vec2& start,
                                         const std::vector<Vec2>& waypoints);
/// Clearance [m] of a random box's footprint from the start position (about a bar plus a robot).
inline constexpr double kRandomStartClearance = 1.5;
/// Clearance [m] of a random box's footprint from every waypoint (the paper's d_s,wp).
inline constexpr double kRandomWaypointClearance = 0.75;
/// Draws tried for one random box before giving up on the target area.
inline constexpr int kRandomMaxDraws = 1000;

/// What is wrong with a scenario's geometry for a system of footprint `sys` and bar length `L`: a box (static,
/// or moving at t = 0) overlapping a robot's footprint or the bar at the start pose, or a waypoint inside a
/// static box. One sentence per problem, naming the box by its index and position; empty when all is well.
std::vector<std::string> scenario_geometry_problems(const Scenario& scenario, double base_length, double base_width,
                                                    double L);

/// The static terrain of a scenario: its boxes and relief over the bounding rectangle of start, waypoints, boxes
/// and relief grown by `margin`; relief edges higher than `relief_max_step` are obstacles (cliffs).
Terrain scenario_terrain(const Scenario& scenario, double resolution, double margin, double relief_max_step);

}  // namespace tandem
