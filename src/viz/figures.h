#pragma once
// Figures a person can open: top-down pictures of the curriculum terrain with its paths and of a rollout
// (boxes, waypoints as red stars, object path in black, agents in colour, system footprints), alone or several
// side by side, as PNG or SVG chosen by the file extension. Drawn with cairo. Learning curves: viz/curves.h.
#include <string>
#include <utility>
#include <vector>

#include "core/geometry.h"
#include "paths/paths.h"
#include "scenarios/scenario.h"
#include "terrain/terrain.h"

namespace tandem {

/// One recorded instant of a rollout: poses of the object frame and both bases in world.
struct TrajectorySample {
  double t = 0.0;
  SE2 object, base1, base2;
};

/// What a rollout figure draws beside the scenario: the samples and the system's dimensions.
struct Trajectory {
  std::vector<TrajectorySample> samples;
  double bar_length = 2.0;
  double base_length = 0.9, base_width = 0.5;
  /// Optional overlay of a configuration planner, drawn under the paths: its roadmap projected on the
  /// object position (edges and vertices) and the object path of the plan it chose.
  std::vector<std::pair<Vec2, Vec2>> roadmap_edges;
  std::vector<Vec2> roadmap_vertices;
  std::vector<Vec2> planned_path;
};

/// Where a figure puts the world, in image pixels: u = origin_u + scale x, v = origin_v - scale y (y up).
struct FigureLayout {
  int width = 0, height = 0;              ///< image size [px]
  double scale = 1.0;                     ///< pixels per metre (equal along x and y)
  double origin_u = 0.0, origin_v = 0.0;  ///< pixel of the world origin
  Rect world;                             ///< the world rectangle the plot area shows
  /// Pixel coordinates (u right, v down) of a world point.
  Vec2 to_pixel(const Vec2& p) const { return {origin_u + scale * p.x(), origin_v - scale * p.y()}; }
};

/// The layout draw_terrain_figure uses for `terrain` (about 2400 px of plot width, aspect kept).
FigureLayout terrain_figure_layout(const CurriculumTerrain& terrain);

/// The layout draw_rollout_figure uses: boxes, waypoints, start and samples grown by 1 m.
FigureLayout rollout_figure_layout(const Scenario& scenario, const Trajectory& trajectory);

/// Draws the curriculum terrain (levels left to right, boxes shaded by height) and up to `max_paths`
/// sampled paths coloured by level. Writes PNG or SVG by `path`'s extension; a bad extension is a UserError.
void draw_terrain_figure(const std::string& path, const CurriculumTerrain& terrain, const PathLibrary& paths,
                         int max_paths);

/// Draws a rollout over its scenario: static boxes (moving boxes at their first and last keyframe, dashed),
/// waypoints as red stars, the object path in black, agent 1 and agent 2 in colour, and the system's
/// footprint (both bases and the bar) every `snapshot_every_s` seconds. `controller` (e.g. "ppo model_800.pt,
/// seed 3, goal, collision-free") is put in the title after the scenario's name when given.
void draw_rollout_figure(const std::string& path, const Scenario& scenario, const Trajectory& trajectory,
                         double snapshot_every_s, const std::string& controller = "");

/// A panel of a trajectory comparison: its title and the trajectory it draws.
using TitledTrajectory = std::pair<std::string, Trajectory>;

/// Draws trajectories over one scenario side by side (left to right, one panel each, same scale, titled), with
/// one legend: each panel as draw_rollout_figure draws it (the paper's trajectory comparison figure). An empty
/// list, a bad extension or an unwritable file is a UserError.
void draw_trajectory_comparison(const std::string& path, const Scenario& scenario,
                                const std::vector<TitledTrajectory>& panels, double snapshot_every_s = 5.0);

}  // namespace tandem
