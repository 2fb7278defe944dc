#include "env/episode_source.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/error.h"

namespace tandem {

namespace {
// Bar clearance is checked at this many points between the mounts.
constexpr int kBarSamples = 9;
// A spawn yaw is taken at once when the system keeps at least this gap to every obstacle [m].
constexpr double kSpawnComfortGap = 0.15;
// A tight goal is drawn at most this many times per episode, and each draw tries this many yaws of the system.
constexpr int kTightGoalAttempts = 50;
constexpr int kTightGoalYaws = 16;
// An obstacle lies ahead of a tight goal when one more metre along the approach loses at least this much clearance.
constexpr double kAheadLook = 1.0;
constexpr double kAheadLoss = 0.5;
}  // namespace

BoxIndex::BoxIndex(const std::vector<Box>& boxes, double cell) : boxes_(&boxes), cell_(cell) {
  if (boxes.empty()) return;
  double x1 = -std::numeric_limits<double>::infinity(), y1 = x1;
  x0_ = y0_ = std::numeric_limits<double>::infinity();
  for (const Box& b : boxes) {
    max_half_diagonal_ = std::max(max_half_diagonal_, 0.5 * std::hypot(b.size_x, b.size_y));
    x0_ = std::min(x0_, b.x);
    y0_ = std::min(y0_, b.y);
    x1 = std::max(x1, b.x);
    y1 = std::max(y1, b.y);
  }
  nx_ = static_cast<int>((x1 - x0_) / cell_) + 1;
  ny_ = static_cast<int>((y1 - y0_) / cell_) + 1;
  buckets_.assign(static_cast<std::size_t>(nx_) * ny_, {});
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const int ix = static_cast<int>((boxes[k].x - x0_) / cell_), iy = static_cast<int>((boxes[k].y - y0_) / cell_);
    buckets_[static_cast<std::size_t>(iy) * nx_ + ix].push_back(static_cast<int>(k));
  }
}

void BoxIndex::query(const Vec2& p, double radius, std::vector<std::pair<double, int>>& out) const {
  out.clear();
  if (!boxes_ || boxes_->empty()) return;
  // Boxes are bucketed by centre, so the search is widened by the largest half-diagonal.
  const double reach = radius + max_half_diagonal_;
  const int ix0 = std::max(0, static_cast<int>(std::floor((p.x() - reach - x0_) / cell_)));
  const int ix1 = std::min(nx_ - 1, static_cast<int>(std::floor((p.x() + reach - x0_) / cell_)));
  const int iy0 = std::max(0, static_cast<int>(std::floor((p.y() - reach - y0_) / cell_)));
  const int iy1 = std::min(ny_ - 1, static_cast<int>(std::floor((p.y() + reach - y0_) / cell_)));
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix)
      for (int k : buckets_[static_cast<std::size_t>(iy) * nx_ + ix]) {
        const double d = (*boxes_)[k].distance(p);
        if (d <= radius) out.emplace_back(d, k);
      }
  std::sort(out.begin(), out.end());
}

WorldSpec EpisodeSource::world_spec(const Config& cfg) const {
  WorldSpec spec = WorldSpec::from_sections(cfg.system, cfg.sim, cfg.locomotion, cfg.quadruped, bar_length());
  const int boxes = static_cast<int>(terrain().boxes.size()) + max_moving_obstacles();
  spec.box_slots = std::min(cfg.sim.box_slots, boxes);
  spec.relief = terrain().relief;
  return spec;
}

double system_clearance(const Terrain& terrain, const SE2& object, const SystemConfig& sys) {
  const double half = 0.5 * sys.L;
  const double r_base = 0.5 * std::hypot(sys.base_length, sys.base_width);
  double gap = std::numeric_limits<double>::infinity();
  for (double y : {-half, half}) {
    const Vec2 p = object.transform({0.0, y});
    gap = std::min(gap, terrain.distance.query(p.x(), p.y()) - r_base);
  }
  for (int k = 0; k < kBarSamples; ++k) {
    const double y = -half + sys.L * k / (kBarSamples - 1);
    const Vec2 p = object.transform({0.0, y});
    gap = std::min(gap, terrain.distance.query(p.x(), p.y()) - sys.bar_radius);
  }
  return gap;
}

std::optional<double> goal_fit_yaw(const Terrain& terrain, const Vec2& waypoint, const SystemConfig& sys, int samples,
                                   double fit_clearance, double max_fit_fraction) {
  TANDEM_CHECK(samples >= 1, "goal_fit_yaw needs at least one yaw");
  double best = -std::numeric_limits<double>::infinity(), best_yaw = 0.0;
  int fits = 0;
  for (int k = 0; k < samples; ++k) {
    const double yaw = std::numbers::pi * k / samples;
    const double c = system_clearance(terrain, SE2{waypoint.x(), waypoint.y(), yaw}, sys);
    fits += c >= fit_clearance;
    if (c > best) {
      best = c;
      best_yaw = yaw;
    }
  }
  if (fits == 0 || fits > max_fit_fraction * samples) return std::nullopt;
  return best_yaw;
}

std::optional<Vec2> draw_tight_goal(const Terrain& terrain, const Vec2& last, const PathConfig& cfg,
                                    const SystemConfig& sys, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double step = kClearanceStepCells * terrain.height.resolution();
  const bool ahead = cfg.tight_goal_ahead_prob > 0.0 && unit(rng) < cfg.tight_goal_ahead_prob;
  for (int a = 0; a < kTightGoalAttempts; ++a) {
    const double r = 2.0 * cfg.R_wp + (cfg.tight_goal_reach - 2.0 * cfg.R_wp) * unit(rng);
    const double phi = 2.0 * std::numbers::pi * unit(rng);
    const Vec2 dir(std::cos(phi), std::sin(phi));
    const Vec2 q = last + r * dir;
    const double c = terrain.distance.query(q.x(), q.y());
    if (c < cfg.tight_goal_clearance || c >= cfg.d_s_wp) continue;
    if (ahead) {
      const Vec2 beyond = q + kAheadLook * dir;
      if (terrain.distance.query(beyond.x(), beyond.y()) > c - kAheadLoss) continue;
    }
    if (segment_clearance(terrain.distance, last, q, step) < cfg.tight_goal_clearance) continue;
    for (int k = 0; k < kTightGoalYaws; ++k)
      if (system_clearance(terrain, SE2{q.x(), q.y(), std::numbers::pi * k / kTightGoalYaws}, sys) >= 0.0) return q;
  }
  return std::nullopt;
}

CurriculumSource::CurriculumSource(const Config& cfg, std::uint64_t seed) : cfg_(cfg) {
  std::mt19937_64 rng(seed);
  curriculum_ = generate_curriculum_terrain(cfg.terrain, rng);
  paths_ = build_path_library(curriculum_, cfg.paths, rng, &stats_);
  if (paths_.paths.empty())
    throw UserError(
        fmt::format("{}: the curriculum terrain yields no path with length in [l_min, l_max] = [{}, {}]; "
                    "lower paths.l_min or raise paths.n_p",
                    cfg.source, cfg.paths.l_min, cfg.paths.l_max));
  index_ = BoxIndex(curriculum_.terrain.boxes, cfg.terrain.s_max);
}

EpisodeSpec CurriculumSource::sample(int level, std::mt19937& rng) const {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // No draw without bays, so that the episodes of the recipes before them stay what they were.
  const Path* bay =
      cfg_.paths.bay_path_prob > 0.0 && unit(rng) < cfg_.paths.bay_path_prob ? paths_.sample_bay(level, rng) : nullptr;
  const Path& p = bay ? *bay : paths_.sample(level, rng);
  EpisodeSpec e;
  e.path = p.waypoints;
  e.path_length = p.length;
  e.level = p.level;
  e.duration_s = cfg_.terminations.episode_length_s;
  bool start_by_goal = false;  // the episode starts at the path's last waypoint, at any yaw
  double yaw_range = cfg_.spawn.yaw_range_deg;
  if (bay && cfg_.paths.bay_start_prob > 0.0 && unit(rng) < cfg_.paths.bay_start_prob) {
    // Started on the lane near the goal, the bar across it: the reverse curriculum's first step.
    const PathConfig& pc = cfg_.paths;
    const Vec2 goal = e.path.back(), dir = (goal - e.path.front()).normalized();
    const double r =
        std::min(pc.bay_start_reach[0] + (pc.bay_start_reach[1] - pc.bay_start_reach[0]) * unit(rng), e.path_length);
    e.path = {goal - r * dir, goal};
    e.path_length = r;
    yaw_range = pc.bay_start_yaw_deg;
  }
  if (!bay && cfg_.paths.tight_goal_prob > 0.0 && unit(rng) < cfg_.paths.tight_goal_prob)
    if (const auto q = draw_tight_goal(curriculum_.terrain, e.path.back(), cfg_.paths, cfg_.system, rng)) {
      e.path_length += (*q - e.path.back()).norm();
      e.path.push_back(*q);
      if (cfg_.paths.tight_goal_start_prob > 0.0 && unit(rng) < cfg_.paths.tight_goal_start_prob) {
        e.path = {e.path[e.path.size() - 2], *q};
        e.path_length = (*q - e.path[0]).norm();
        start_by_goal = true;
      }
    }
  const Vec2 d = e.path[1] - e.path[0];
  const double heading = std::atan2(d.y(), d.x());
  if (start_by_goal) yaw_range = 180.0;
  std::uniform_real_distribution<double> yaw_offset(-yaw_range, yaw_range);
  double best_gap = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < cfg_.spawn.attempts; ++a) {
    const SE2 pose{e.path[0].x(), e.path[0].y(), wrap_angle(heading + yaw_offset(rng) * std::numbers::pi / 180.0)};
    const double gap = system_clearance(curriculum_.terrain, pose, cfg_.system);
    if (gap > best_gap) {
      best_gap = gap;
      e.start = pose;
    }
    if (gap >= kSpawnComfortGap) break;
  }
  if (cfg_.curriculum.moving.prob > 0.0)
    e.moving = draw_moving_boxes(cfg_.curriculum.moving, cfg_.terrain.H_obs, e.path, e.start, level, num_levels(), rng,
                                 &curriculum_.terrain.distance);
  return e;
}

namespace {

/// Spacing of the clearance samples along a moving box's course [m]: a third of the distance field's 0.1 m cells
/// would be exact; 0.25 m misses at most a corner's few centimetres.
constexpr double kCourseCheckStep = 0.25;

/// One moving box for a path of `length`: where it meets the path, its course and speed, timed to meet the
/// system there.
MovingBox draw_one_moving_box(const MovingBoxCurriculum& cfg, double H_obs, const std::vector<Vec2>& path,
                              double length, double top_speed, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  // The meeting point: a fraction of the path's length along it, and the path's direction there.
  const double s = uniform(cfg.path_fraction[0], cfg.path_fraction[1]) * length;
  double walked = 0.0;
  Vec2 meet = path.back(), dir = (path.back() - path[path.size() - 2]).normalized();
  for (std::size_t k = 1; k < path.size(); ++k) {
    const double seg = (path[k] - path[k - 1]).norm();
    if (seg > 0.0 && walked + seg >= s) {
      dir = (path[k] - path[k - 1]) / seg;
      meet = path[k - 1] + dir * (s - walked);
      break;
    }
    walked += seg;
  }
  double speed = uniform(cfg.speed[0], std::max(cfg.speed[0], top_speed));
  const double t_meet = s / (cfg.nominal_speed * uniform(0.7, 1.3));
  MovingBox m;
  m.size_x = uniform(cfg.size[0], cfg.size[1]);
  m.size_y = uniform(cfg.size[0], cfg.size[1]);
  m.height = H_obs;
  const double yaw = uniform(0.0, std::numbers::pi);
  Vec2 course;  // unit direction of the box's motion
  if (unit(rng) < cfg.head_on_prob) {
    course = -dir;
    speed = std::min(speed, cfg.head_on_speed_max);
  } else {
    const double angle = uniform(-cfg.crossing_angle_deg, cfg.crossing_angle_deg) * std::numbers::pi / 180.0;
    course = rotate(Vec2(-dir.y(), dir.x()), angle) * (unit(rng) < 0.5 ? -1.0 : 1.0);
  }
  // The box reaches the meeting point at t_meet from at most approach_max before it (standing there until it must
  // leave), goes on as far again (at least 2 m), then stands.
  const double before = std::min(speed * t_meet, cfg.approach_max), after = std::max(before, 2.0);
  const Vec2 from = meet - course * before, to = meet + course * after;
  if (speed <= 0.0) {
    m.keyframes = {{0.0, from.x(), from.y(), yaw}};
  } else {
    const double t_leave = t_meet - before / speed;
    m.keyframes = {{t_leave, from.x(), from.y(), yaw}, {t_leave + (before + after) / speed, to.x(), to.y(), yaw}};
  }
  return m;
}

}  // namespace

std::vector<MovingBox> draw_moving_boxes(const MovingBoxCurriculum& cfg, double H_obs, const std::vector<Vec2>& path,
                                         const SE2& start, int level, int num_levels, std::mt19937& rng,
                                         const DistanceField* field) {
  std::vector<MovingBox> out;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  if (level < cfg.first_level || path.size() < 2 || unit(rng) >= cfg.prob) return out;
  double length = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) length += (path[k] - path[k - 1]).norm();
  if (length <= 0.0) return out;
  const double f = num_levels - 1 > cfg.first_level
                       ? static_cast<double>(level - cfg.first_level) / (num_levels - 1 - cfg.first_level)
                       : 1.0;
  const double top_speed = cfg.speed[0] + f * (cfg.speed[1] - cfg.speed[0]);
  const int n = std::uniform_int_distribution<int>(1, cfg.max_boxes)(rng);
  const bool check_courses = cfg.free_courses && field != nullptr;
  const int attempts = check_courses ? cfg.course_attempts : 1;
  for (int b = 0; b < n; ++b) {
    for (int attempt = 0; attempt < attempts; ++attempt) {
      MovingBox m = draw_one_moving_box(cfg, H_obs, path, length, top_speed, rng);
      const Vec2 from(m.keyframes.front().x, m.keyframes.front().y), to(m.keyframes.back().x, m.keyframes.back().y);
      if ((from - start.position()).norm() < cfg.start_clearance) continue;
      // Its footprint's half-diagonal plus course_clearance must stay free all along the course: a box never
      // drives through a wall, and whoever it meets has room beside its lane to step aside.
      if (check_courses && segment_clearance(*field, from, to, kCourseCheckStep) <
                               0.5 * std::hypot(m.size_x, m.size_y) + cfg.course_clearance)
        continue;
      out.push_back(std::move(m));
      break;
    }
  }
  return out;
}

std::vector<std::string> scenario_problems(const Config& cfg, const Scenario& sc) {
  const double L = sc.bar_length.value_or(cfg.system.L);
  std::vector<std::string> problems = scenario_geometry_problems(sc, cfg.system.base_length, cfg.system.base_width, L);
  const double reach = near_field_needed(cfg.system, L);
  if (sc.bar_length && L <= cfg.system.base_length)  // as system.L: the two robots would overlap
    problems.push_back(
        fmt::format("bar_length {} m must exceed system.base_length ({} m, {}) so the robots do not "
                    "overlap",
                    L, cfg.system.base_length, cfg.source));
  if (sc.bar_length && reach > cfg.sim.near_field_radius)
    problems.push_back(
        fmt::format("bar_length {} m puts the robots beyond sim.near_field_radius ({} m, {}): boxes "
                    "touching them would be left out of the physics; the bar may be at most {:.2f} m",
                    L, cfg.sim.near_field_radius, cfg.source, 2.0 * (cfg.sim.near_field_radius - reach + 0.5 * L)));
  if (static_cast<int>(sc.moving_obstacles.size()) > cfg.sim.box_slots)
    problems.push_back(fmt::format("{} moving obstacles need as many box slots, but sim.box_slots is {} ({})",
                                   sc.moving_obstacles.size(), cfg.sim.box_slots, cfg.source));
  return problems;
}

ScenarioSource::ScenarioSource(const Config& cfg, Scenario scenario) : cfg_(cfg), scenario_(std::move(scenario)) {
  const auto problems = scenario_problems(cfg, scenario_);
  if (!problems.empty())
    throw UserError(fmt::format("{}: {}{}", scenario_.source, problems.front(),
                                problems.size() > 1 ? fmt::format(" (and {} more)", problems.size() - 1) : ""));
  // The margin keeps the height map and distance field defined wherever the system can be at the edges.
  const double margin = 0.5 * std::hypot(cfg.observation.H, cfg.observation.W) + cfg.system.L;
  terrain_ = scenario_terrain(scenario_, cfg.terrain.grid_resolution, margin, cfg.terrain.relief.max_step);
  index_ = BoxIndex(terrain_.boxes, cfg.terrain.s_max);
}

EpisodeSpec ScenarioSource::sample(int, std::mt19937& rng) const {
  EpisodeSpec e;
  e.path.push_back(scenario_.start.position());
  for (const Vec2& w : scenario_.waypoints) e.path.push_back(w);
  for (std::size_t k = 1; k < e.path.size(); ++k) e.path_length += (e.path[k] - e.path[k - 1]).norm();
  e.duration_s = scenario_.duration_s;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  e.start = scenario_.start;
  e.start.x += cfg_.spawn.pos_jitter * u(rng);
  e.start.y += cfg_.spawn.pos_jitter * u(rng);
  e.start.yaw = wrap_angle(e.start.yaw + cfg_.spawn.yaw_jitter_deg * std::numbers::pi / 180.0 * u(rng));
  e.moving = scenario_.moving_obstacles;
  return e;
}

}  // namespace tandem
