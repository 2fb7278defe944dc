#pragma once
// Scenarios as YAML files (configs/scenarios/*.yaml): start pose, waypoints, static, moving and random
// obstacles, duration, optional bar length. See the README for the schema.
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
  std::string source;                ///< file it was loaded from
};

/// Loads a scenario; every problem is a UserError naming file, line and key.
Scenario load_scenario(const std::string& path);
/// The same from YAML text; `name` stands for the file in messages.
Scenario load_scenario_from_string(const std::string& text, const std::string& name);

/// Scatters boxes for a RandomObstacles spec (deterministic by its seed).
std::vector<Box> expand_random_obstacles(const RandomObstacles& spec);

/// The static terrain of a scenario: its boxes over the bounding rectangle of start, waypoints and boxes
/// grown by `margin`.
Terrain scenario_terrain(const Scenario& scenario, double resolution, double margin);

}  // namespace tandem
