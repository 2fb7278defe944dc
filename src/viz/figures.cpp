#include "viz/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "viz/canvas.h"

namespace tandem {
namespace {

// Terrain figure.
constexpr double kTerrainPlotWidthPx = 2400.0;
constexpr double kTerrainPlotMaxHeightPx = 2400.0;
constexpr Margins kTerrainMargins{75.0, 30.0, 130.0, 80.0};
constexpr double kTerrainTitleV = 12.0;
constexpr double kStripCaptionV = 48.0;
constexpr double kStripTopV = 68.0;
constexpr double kStripHeightPx = 50.0;
constexpr double kStripBarFill = 0.8;  ///< fraction of a level's width a bar covers
constexpr Rgb kStripBackground{0.94, 0.94, 0.94};
constexpr Rgb kTargetTick{0.0, 0.0, 0.0};
constexpr Rgb kBoxLow{0.62, 0.62, 0.62};   ///< shade of the lowest box
constexpr Rgb kBoxTall{0.27, 0.27, 0.27};  ///< shade of the tallest box
constexpr Rgb kLevelSeparator{0.55, 0.55, 0.55};
constexpr double kLevelSeparatorPx = 0.8;
constexpr int kLevelLabelEvery = 5;
constexpr double kLevelLabelSize = 12.0;
const Rgb kPassageOpening{0.95, 0.55, 0.05};  ///< passage openings (orange)
constexpr double kPassageOpeningPx = 3.0;
constexpr double kXLabelOffsetTerrainPx = 26.0;
constexpr Rgb kColdLevel = rgb_hex(0x1f4fd8);
constexpr Rgb kMidLevel = rgb_hex(0x9b3fb5);
constexpr Rgb kHotLevel = rgb_hex(0xd62728);
constexpr double kTerrainPathPx = 1.4;
constexpr double kTerrainPathAlpha = 0.9;
constexpr double kPathStartDotPx = 2.8;
constexpr Rgb kPathStartOutline{0.1, 0.1, 0.1};

// Rollout figure.
constexpr double kRolloutPlotMaxWidthPx = 1100.0;
constexpr double kRolloutPlotMaxHeightPx = 800.0;
constexpr Margins kRolloutMargins{75.0, 15.0, 50.0, 60.0};  ///< the legend's width is added on the right
constexpr int kRolloutMinWidthPx = 700;
constexpr double kRolloutBoundsMargin = 1.0;  ///< [m] around everything drawn
constexpr double kRolloutTitleV = 14.0;
constexpr Rgb kRoadmap{0.55, 0.7, 0.55};  ///< planner roadmap vertices and edges
constexpr double kRoadmapEdgePx = 0.6;
constexpr double kRoadmapAlpha = 0.5;
constexpr double kRoadmapDotPx = 1.6;
constexpr Rgb kPlannedPath = rgb_hex(0x2ca02c);  ///< the planner's first chosen path
constexpr double kPlannedPathPx = 2.5;
constexpr double kXLabelOffsetRolloutPx = 8.0;
constexpr double kLegendGapPx = 20.0;
constexpr double kComparisonPlotTotalPx = 2200.0;  ///< plot width shared by the panels of a comparison
constexpr double kComparisonMinPanelPx = 420.0;    ///< narrowest plot width of one comparison panel
constexpr Rgb kStaticBoxFill = rgb_hex(0x9e9e9e);
constexpr Rgb kStaticBoxEdge = rgb_hex(0x5a5a5a);
constexpr Rgb kReliefLow = rgb_hex(0xd6e4f0);   ///< relief at the floor
constexpr Rgb kReliefHigh = rgb_hex(0x4a7db3);  ///< relief at its highest (or 1 m)
constexpr double kReliefEdgePx = 0.5;
constexpr Rgb kMovingBox = rgb_hex(0x555555);
constexpr double kMovingBoxPx = 1.6;
constexpr double kKeyframeLabelSize = 11.0;
constexpr Rgb kWaypointFill = rgb_hex(0xe41a1c);
constexpr Rgb kWaypointEdge = rgb_hex(0x7f0000);
constexpr double kWaypointStarPx = 9.0;
constexpr double kGoalStarPx = 15.0;
constexpr Rgb kObjectPath{0.0, 0.0, 0.0};
constexpr double kObjectPathPx = 2.4;
constexpr Rgb kAgent1 = rgb_hex(0x1f77b4);
constexpr Rgb kAgent2 = rgb_hex(0xff7f0e);
constexpr double kBasePathPx = 1.8;
constexpr double kFootprintAlpha = 0.28;
constexpr double kFootprintEdgePx = 1.0;
constexpr double kFootprintFrontPx = 3.0;  ///< the base's front (+x) edge is drawn thicker
constexpr Rgb kBar = rgb_hex(0x333333);
constexpr double kBarPx = 2.0;
constexpr Rgb kStartFill{1.0, 1.0, 1.0};
constexpr double kStartDotPx = 4.5;
constexpr Rgb kInkText{0.1, 0.1, 0.1};

/// Colour of a curriculum level: blue at level 0 through purple to red at the top level.
Rgb level_colour(int level, int levels) {
  const double f = levels > 1 ? std::clamp(static_cast<double>(level) / (levels - 1), 0.0, 1.0) : 0.0;
  return f < 0.5 ? mix(kColdLevel, kMidLevel, 2.0 * f) : mix(kMidLevel, kHotLevel, 2.0 * f - 1.0);
}

std::string format(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

/// Up to `max_paths` path indices, taken round-robin over levels so that every level is shown.
std::vector<int> pick_paths(const PathLibrary& lib, int levels, int max_paths) {
  std::vector<int> picked;
  if (max_paths <= 0 || lib.paths.empty()) return picked;
  const int n_levels = std::max(levels, 1);
  std::vector<std::vector<int>> groups(n_levels);
  for (int i = 0; i < static_cast<int>(lib.paths.size()); ++i)
    groups[std::clamp(lib.paths[i].level, 0, n_levels - 1)].push_back(i);
  for (std::size_t round = 0; static_cast<int>(picked.size()) < max_paths; ++round) {
    bool any = false;
    for (const auto& g : groups) {
      if (round >= g.size() || static_cast<int>(picked.size()) >= max_paths) continue;
      picked.push_back(g[round]);
      any = true;
    }
    if (!any) break;
  }
  return picked;
}

/// Grows `r` to hold `p`.
void include(Rect& r, const Vec2& p) {
  r.min_x = std::min(r.min_x, p.x()), r.max_x = std::max(r.max_x, p.x());
  r.min_y = std::min(r.min_y, p.y()), r.max_y = std::max(r.max_y, p.y());
}

Box keyframe_box(const MovingBox& m, const Keyframe& k) {
  Box b;
  b.x = k.x, b.y = k.y, b.yaw = k.yaw;
  b.size_x = m.size_x, b.size_y = m.size_y, b.height = m.height;
  return b;
}

Box base_box(const SE2& pose, const Trajectory& tr) {
  Box b;
  b.x = pose.x, b.y = pose.y, b.yaw = pose.yaw;
  b.size_x = tr.base_length, b.size_y = tr.base_width;
  return b;
}

/// One base as a rotated rectangle, its front edge (corners 1 and 2 of box_corners) marked.
void draw_base(Canvas& c, const SE2& pose, const Trajectory& tr, const Rgb& colour) {
  const std::vector<Vec2> corners = box_corners(base_box(pose, tr));
  c.polygon(corners, colour, kFootprintAlpha, colour, kFootprintEdgePx);
  c.polyline({corners[1], corners[2]}, colour, kFootprintFrontPx);
}

void draw_footprint(Canvas& c, const TrajectorySample& s, const Trajectory& tr) {
  draw_base(c, s.base1, tr, kAgent1);
  draw_base(c, s.base2, tr, kAgent2);
  c.polyline({s.base1.position(), s.base2.position()}, kBar, kBarPx);
}

std::vector<LegendEntry> rollout_legend(const Scenario& scenario, const Trajectory& trajectory) {
  std::vector<LegendEntry> legend{
      {LegendEntry::Glyph::line, kObjectPath, "object (bar centre)"},
      {LegendEntry::Glyph::line, kAgent1, "agent 1"},
      {LegendEntry::Glyph::line, kAgent2, "agent 2"},
      {LegendEntry::Glyph::star, kWaypointFill, "waypoints (goal larger)"},
      {LegendEntry::Glyph::dot, kObjectPath, "start"},
      {LegendEntry::Glyph::patch, kStaticBoxFill, "static obstacle"},
  };
  if (!scenario.moving_obstacles.empty())
    legend.push_back({LegendEntry::Glyph::dashed_outline, kMovingBox, "moving obstacle (first/last)"});
  if (!scenario.relief.empty()) legend.push_back({LegendEntry::Glyph::patch, kReliefHigh, "relief (darker: higher)"});
  if (!trajectory.samples.empty()) legend.push_back({LegendEntry::Glyph::line, kBar, "bar and bases (snapshots)"});
  if (!trajectory.roadmap_vertices.empty())
    legend.push_back({LegendEntry::Glyph::dot, kRoadmap, "roadmap (object position)"});
  if (!trajectory.planned_path.empty())
    legend.push_back({LegendEntry::Glyph::line, kPlannedPath, "first plan (object)"});
  return legend;
}

/// The terrain figure's legend: box shades, path colours by level, path starts, level boundaries, passage openings.
std::vector<LegendEntry> terrain_legend(const CurriculumTerrain& terrain) {
  const int levels = std::max(terrain.levels, 1);
  std::vector<LegendEntry> legend{
      {LegendEntry::Glyph::patch, kBoxLow, "box, lowest"},
      {LegendEntry::Glyph::patch, kBoxTall, "box, tallest (darker: taller)"},
      {LegendEntry::Glyph::line, level_colour(0, levels), "path of level 0"},
  };
  if (levels > 2)
    legend.push_back(
        {LegendEntry::Glyph::line, level_colour(levels / 2, levels), "path of level " + std::to_string(levels / 2)});
  if (levels > 1)
    legend.push_back(
        {LegendEntry::Glyph::line, level_colour(levels - 1, levels), "path of level " + std::to_string(levels - 1)});
  legend.push_back({LegendEntry::Glyph::dot, kPathStartOutline, "path start"});
  if (!terrain.terrain.relief.empty())
    legend.push_back({LegendEntry::Glyph::patch, kReliefHigh, "relief patch (darker: higher)"});
  legend.push_back({LegendEntry::Glyph::line, kLevelSeparator, "level boundary"});
  if (!terrain.passages.empty())
    legend.push_back({LegendEntry::Glyph::line, kPassageOpening, "passage opening (the gap)"});
  return legend;
}

}  // namespace

FigureLayout terrain_figure_layout(const CurriculumTerrain& terrain) {
  const Vec2 legend = legend_size(terrain_legend(terrain));
  Margins margins = kTerrainMargins;
  margins.right += kLegendGapPx + legend.x();  // the legend right of the plot
  FigureLayout l = fit_layout(terrain.terrain.bounds, kTerrainPlotWidthPx, kTerrainPlotMaxHeightPx, margins);
  l.height = std::max(l.height, static_cast<int>(std::ceil(margins.top + legend.y() + kLegendGapPx)));
  return l;
}

namespace {

/// Relief slabs lowest first, shaded by their top's height up to the highest (at least 1 m).
void draw_relief(Canvas& c, const std::vector<Slab>& relief) {
  double top = 1.0;
  std::vector<std::pair<double, const Slab*>> order;
  for (const Slab& s : relief) {
    const double h = relief_height({s}, s.centre.x(), s.centre.y());
    top = std::max(top, h);
    order.emplace_back(h, &s);
  }
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [h, s] : order) {
    const Rgb shade = mix(kReliefLow, kReliefHigh, h / top);
    c.polygon(slab_corners(*s), shade, 1.0, kReliefHigh, kReliefEdgePx);
  }
}

}  // namespace

void draw_terrain_figure(const std::string& path, const CurriculumTerrain& terrain, const PathLibrary& paths,
                         int max_paths) {
  const FigureLayout layout = terrain_figure_layout(terrain);
  Canvas c(path, layout);
  const int levels = terrain.levels;
  // Level columns exist only for a terrain with levels, rows and a sub-terrain size (sub_terrain requires it).
  const int level_columns = (terrain.rows > 0 && terrain.sub_size > 0.0) ? std::max(levels, 0) : 0;

  double h_max = 0.0;
  for (const Box& b : terrain.terrain.boxes) h_max = std::max(h_max, b.height);
  c.clip_to_plot(true);
  draw_relief(c, terrain.terrain.relief);
  for (const Box& b : terrain.terrain.boxes) {
    const Rgb shade = mix(kBoxLow, kBoxTall, h_max > 0.0 ? b.height / h_max : 1.0);
    c.polygon(box_corners(b), shade, 1.0, shade, 0.0);
  }
  for (int l = 1; l < level_columns; ++l) {
    const double x = terrain.sub_terrain(l, 0).min_x;
    const double u = c.px({x, 0.0}).x();
    c.pixel_line(u, c.plot_top(), u, c.plot_bottom(), kLevelSeparator, kLevelSeparatorPx);
  }
  const std::vector<int> picked = pick_paths(paths, levels, max_paths);
  for (int i : picked) {
    const Path& p = paths.paths[i];
    c.polyline(p.waypoints, level_colour(p.level, levels), kTerrainPathPx, kTerrainPathAlpha);
  }
  for (int i : picked) {
    const Path& p = paths.paths[i];
    if (!p.waypoints.empty())
      c.dot(p.waypoints.front(), kPathStartDotPx, level_colour(p.level, levels), kPathStartOutline, 0.6);
  }
  // Passage openings (layout passages): a bright segment across each gate's gap.
  for (const Passage& g : terrain.passages) c.polyline({g.a, g.b}, kPassageOpening, kPassageOpeningPx, 1.0);
  c.clip_to_plot(false);

  // Occupancy strip: one bar per level (measured), a black tick at the level's target.
  double occ_max = 0.0;
  for (double v : terrain.measured_occupancy) occ_max = std::max(occ_max, v);
  for (double v : terrain.target_occupancy) occ_max = std::max(occ_max, v);
  if (occ_max <= 0.0) occ_max = 1.0;
  const double strip_bottom = kStripTopV + kStripHeightPx;
  c.pixel_rect(c.plot_left(), kStripTopV, c.plot_right() - c.plot_left(), kStripHeightPx, kStripBackground);
  for (int l = 0; l < level_columns; ++l) {
    const Rect r = terrain.sub_terrain(l, 0);
    const double u0 = c.px({r.min_x, 0.0}).x(), u1 = c.px({r.max_x, 0.0}).x();
    const double w = (u1 - u0) * kStripBarFill, uc = 0.5 * (u0 + u1);
    if (l < static_cast<int>(terrain.measured_occupancy.size())) {
      const double h = kStripHeightPx * terrain.measured_occupancy[l] / occ_max;
      c.pixel_rect(uc - 0.5 * w, strip_bottom - h, w, h, level_colour(l, levels));
    }
    if (l < static_cast<int>(terrain.target_occupancy.size())) {
      const double v = strip_bottom - kStripHeightPx * terrain.target_occupancy[l] / occ_max;
      c.pixel_line(uc - 0.5 * w, v, uc + 0.5 * w, v, kTargetTick, 1.5);
    }
  }
  c.text(c.plot_left(), kStripCaptionV,
         "occupancy per level: measured (bars) and target D_l (black ticks); strip top = " + format("%.3f", occ_max),
         12.0, HAlign::left, VAlign::top, kInkText);
  c.text(c.plot_left() - 6.0, strip_bottom, "0", 11.0, HAlign::right, VAlign::baseline, kInkText);
  c.text(c.plot_left() - 6.0, kStripTopV, format("%.3f", occ_max), 11.0, HAlign::right, VAlign::top, kInkText);

  // Level numbers along the bottom, centred under their level.
  for (int l = 0; l < level_columns; l += kLevelLabelEvery) {
    const Rect r = terrain.sub_terrain(l, 0);
    const double uc = c.px({0.5 * (r.min_x + r.max_x), 0.0}).x();
    const double gap = terrain.passage_gap(l);
    c.text(uc, c.plot_bottom() + 4.0, std::to_string(l) + (gap > 0.0 ? format(" (gap %.2f m)", gap) : ""),
           kLevelLabelSize, HAlign::centre, VAlign::top, level_colour(l, levels), true);
  }
  c.text(c.plot_left() - 8.0, c.plot_bottom() + 4.0, "level", kLevelLabelSize, HAlign::right, VAlign::top, kInkText);
  c.axes(kXLabelOffsetTerrainPx);

  const double d_max = terrain.target_occupancy.empty() ? 0.0 : terrain.target_occupancy.back();
  std::string title = "curriculum terrain: " + std::to_string(levels) + " levels, D 0.." + format("%.2f", d_max) +
                      ", " + std::to_string(picked.size());
  if (picked.size() < paths.paths.size()) title += " of " + std::to_string(paths.paths.size());
  title += " paths";
  if (!terrain.passages.empty())
    title += ", " + std::to_string(terrain.passages.size()) + " passages (gap openings in orange)";
  c.title(title, kTerrainTitleV);
  c.legend(c.plot_right() + kLegendGapPx, c.plot_top(), terrain_legend(terrain));
  c.finish();
}

namespace {

/// Everything a rollout figure shows, grown by kRolloutBoundsMargin.
Rect rollout_bounds(const Scenario& scenario, const Trajectory& trajectory) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Rect r{inf, inf, -inf, -inf};
  include(r, scenario.start.position());
  for (const Vec2& w : scenario.waypoints) include(r, w);
  for (const Box& b : scenario.obstacles)
    for (const Vec2& p : box_corners(b)) include(r, p);
  for (const MovingBox& m : scenario.moving_obstacles)
    for (const Keyframe& k : m.keyframes)
      for (const Vec2& p : box_corners(keyframe_box(m, k))) include(r, p);
  for (const TrajectorySample& s : trajectory.samples) {
    include(r, s.object.position());
    for (const SE2* base : {&s.base1, &s.base2})
      for (const Vec2& p : box_corners(base_box(*base, trajectory))) include(r, p);
  }
  r.min_x -= kRolloutBoundsMargin, r.min_y -= kRolloutBoundsMargin;
  r.max_x += kRolloutBoundsMargin, r.max_y += kRolloutBoundsMargin;
  return r;
}

/// The legend of a figure of `panels` over `scenario`: the rollout legend of any panel with samples.
std::vector<LegendEntry> comparison_legend(const Scenario& scenario, const std::vector<TitledTrajectory>& panels) {
  for (const TitledTrajectory& p : panels)
    if (!p.second.samples.empty()) return rollout_legend(scenario, p.second);
  return rollout_legend(scenario, Trajectory{});
}

/// Panel 0 of a figure of `n` panels side by side over `world`, one legend on the right; the layout's width and
/// height are the whole figure's. Panel k is this layout shifted right by k times `pitch` pixels.
FigureLayout comparison_layout(const Rect& world, int n, const Vec2& legend, double& pitch) {
  const double max_width =
      n == 1 ? kRolloutPlotMaxWidthPx : std::max(kComparisonMinPanelPx, kComparisonPlotTotalPx / n);
  FigureLayout l = fit_layout(world, max_width, kRolloutPlotMaxHeightPx, kRolloutMargins);
  pitch = kRolloutMargins.left + l.world.width() * l.scale + kRolloutMargins.right;
  l.width = std::max(static_cast<int>(std::ceil(n * pitch + kLegendGapPx + legend.x())), kRolloutMinWidthPx);
  l.height = std::max(l.height, static_cast<int>(std::ceil(kRolloutMargins.top + legend.y() + kLegendGapPx)));
  return l;
}

/// Static and moving boxes, footprints every `snapshot_every_s`, the paths, start and waypoints, clipped to the
/// canvas's current plot area.
void draw_scene(Canvas& c, const Scenario& scenario, const Trajectory& trajectory, double snapshot_every_s) {
  c.clip_to_plot(true);
  draw_relief(c, scenario.relief);
  for (const Box& b : scenario.obstacles) c.polygon(box_corners(b), kStaticBoxFill, 1.0, kStaticBoxEdge, 1.0);
  for (const MovingBox& m : scenario.moving_obstacles) {
    if (m.keyframes.empty()) continue;
    const Keyframe& first = m.keyframes.front();
    const Keyframe& last = m.keyframes.back();
    c.outline(box_corners(keyframe_box(m, first)), kMovingBox, kMovingBoxPx, true);
    const Vec2 p0{first.x, first.y};
    c.text(c.px(p0).x(), c.px(p0).y(), format("t=%.0f s", first.t), kKeyframeLabelSize, HAlign::centre, VAlign::middle,
           kMovingBox);
    if (m.keyframes.size() < 2) continue;
    c.outline(box_corners(keyframe_box(m, last)), kMovingBox, kMovingBoxPx, true);
    const Vec2 p1{last.x, last.y};
    c.text(c.px(p1).x(), c.px(p1).y(), format("t=%.0f s", last.t), kKeyframeLabelSize, HAlign::centre, VAlign::middle,
           kMovingBox);
    std::vector<Vec2> route;
    for (const Keyframe& k : m.keyframes) route.emplace_back(k.x, k.y);
    // Arrow from just outside the first box to just short of the last one's label, along the keyframes.
    const double inset = 0.5 * std::min(m.size_x, m.size_y);
    const Vec2 d0 = route[1] - route[0], d1 = route.back() - route[route.size() - 2];
    if (d0.norm() > 2.0 * inset && d1.norm() > 2.0 * inset) {
      route.front() += inset * d0.normalized();
      route.back() -= inset * d1.normalized();
    }
    std::vector<Vec2> shaft(route.begin(), route.end() - 1);
    c.polyline(shaft, kMovingBox, kMovingBoxPx);
    c.arrow(route[route.size() - 2], route.back(), kMovingBox, kMovingBoxPx);
  }

  for (const auto& [a, b] : trajectory.roadmap_edges) c.polyline({a, b}, kRoadmap, kRoadmapEdgePx, kRoadmapAlpha);
  for (const Vec2& v : trajectory.roadmap_vertices) c.dot(v, kRoadmapDotPx, kRoadmap, kRoadmap, 0.0);
  if (trajectory.planned_path.size() > 1) c.polyline(trajectory.planned_path, kPlannedPath, kPlannedPathPx);

  const auto& samples = trajectory.samples;
  if (!samples.empty()) {
    const double t0 = samples.front().t;
    double next = t0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const bool last = i + 1 == samples.size();
      if (snapshot_every_s > 0.0 && samples[i].t >= next - 1e-9) {
        draw_footprint(c, samples[i], trajectory);
        // The first multiple of the period past this sample, in one step (a tiny period would take ~t / period).
        next = t0 + (std::floor((samples[i].t + 1e-9 - t0) / snapshot_every_s) + 1.0) * snapshot_every_s;
      } else if (i == 0 || last) {
        draw_footprint(c, samples[i], trajectory);
      }
    }
    std::vector<Vec2> obj, b1, b2;
    for (const TrajectorySample& s : samples) {
      obj.push_back(s.object.position());
      b1.push_back(s.base1.position());
      b2.push_back(s.base2.position());
    }
    c.polyline(b1, kAgent1, kBasePathPx);
    c.polyline(b2, kAgent2, kBasePathPx);
    c.polyline(obj, kObjectPath, kObjectPathPx);
  }

  c.dot(scenario.start.position(), kStartDotPx, kStartFill, kObjectPath, 1.5);
  for (std::size_t i = 0; i < scenario.waypoints.size(); ++i) {
    const bool goal = i + 1 == scenario.waypoints.size();
    c.star(scenario.waypoints[i], goal ? kGoalStarPx : kWaypointStarPx, kWaypointFill, kWaypointEdge);
  }
  c.clip_to_plot(false);
}

/// "boxes, ppo model_800.pt, seed 0, goal: 21.4 s trajectory, footprint every 5 s".
std::string rollout_title(const Scenario& scenario, const Trajectory& trajectory, double snapshot_every_s,
                          const std::string& controller) {
  const auto& samples = trajectory.samples;
  const double duration = samples.empty() ? 0.0 : samples.back().t - samples.front().t;
  const std::string name =
      (scenario.name.empty() ? std::string("rollout") : scenario.name) + (controller.empty() ? "" : ", " + controller);
  std::string title = name + ": " + format("%.1f", duration) + " s trajectory";
  if (!samples.empty())
    title += snapshot_every_s > 0.0 ? ", footprint every " + format("%g", snapshot_every_s) + " s"
                                    : ", footprint at start and end";
  return title;
}

}  // namespace

FigureLayout rollout_figure_layout(const Scenario& scenario, const Trajectory& trajectory) {
  double pitch = 0.0;
  return comparison_layout(rollout_bounds(scenario, trajectory), 1, legend_size(rollout_legend(scenario, trajectory)),
                           pitch);
}

void draw_rollout_figure(const std::string& path, const Scenario& scenario, const Trajectory& trajectory,
                         double snapshot_every_s, const std::string& controller) {
  draw_trajectory_comparison(path, scenario,
                             {{rollout_title(scenario, trajectory, snapshot_every_s, controller), trajectory}},
                             snapshot_every_s);
}

void draw_trajectory_comparison(const std::string& path, const Scenario& scenario,
                                const std::vector<TitledTrajectory>& panels, double snapshot_every_s) {
  if (panels.empty()) throw UserError("cannot draw figure " + path + ": no trajectories to compare");
  constexpr double inf = std::numeric_limits<double>::infinity();
  Rect world{inf, inf, -inf, -inf};
  for (const TitledTrajectory& p : panels) {
    const Rect r = rollout_bounds(scenario, p.second);
    include(world, {r.min_x, r.min_y});
    include(world, {r.max_x, r.max_y});
  }
  const std::vector<LegendEntry> legend = comparison_legend(scenario, panels);
  double pitch = 0.0;
  const FigureLayout first = comparison_layout(world, static_cast<int>(panels.size()), legend_size(legend), pitch);
  Canvas c(path, first);
  for (std::size_t k = 0; k < panels.size(); ++k) {
    FigureLayout panel = first;
    panel.origin_u += static_cast<double>(k) * pitch;
    c.set_layout(panel);
    draw_scene(c, scenario, panels[k].second, snapshot_every_s);
    c.axes(kXLabelOffsetRolloutPx);
    c.title(panels[k].first, kRolloutTitleV);
  }
  c.legend(c.plot_right() + kLegendGapPx, c.plot_top(), legend);
  c.finish();
}

}  // namespace tandem
