#include "scenarios/scenario.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/yaml_reader.h"
#include "sim/sim_config.h"

namespace tandem {

namespace {

/// Largest random-obstacle area fraction accepted (beyond it the region is mostly wall).
constexpr double kMaxRandomDensity = 0.6;

/// A coordinate in the scenario's world [m], a box side [m], a box height [m], a yaw in the file [deg].
const Bound kCoord = Bound::closed(-kScenarioExtent, kScenarioExtent);
const Bound kSide = Bound::closed(kMinBoxSide, 50.0);
const Bound kHeight = Bound::closed(kMinBoxHeight, 10.0);
const Bound kYawDeg = Bound::closed(-720.0, 720.0);

double deg_to_rad(double deg) { return deg * std::numbers::pi / 180.0; }

/// Levenshtein distance between two keys.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// Refuses a key of `m` (the mapping `where` of the scenario file, "" at its top) that is not one of `known`,
/// before any key is read: a misspelt key ("waypoint") is then named as unknown, with the nearest known key,
/// rather than reported as a missing "waypoints".
void reject_unknown_keys(const YamlMap& m, const std::string& where, std::initializer_list<const char*> known) {
  YAML::Node node;
  try {
    node = YAML::Load(m.dump());
  } catch (const YAML::Exception&) {
    return;  // finish() still refuses what was not read
  }
  if (!node.IsMap()) return;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) continue;  // finish() names it
    const std::string key = it->first.Scalar();
    std::string nearest, list;
    std::size_t best = 3;  // suggest keys at most two edits away
    bool found = false;
    for (const char* k : known) {
      found = found || key == k;
      list += (list.empty() ? "" : ", ") + std::string(k);
      const std::size_t d = edit_distance(key, k);
      if (d < best) best = d, nearest = k;
    }
    if (found) continue;
    throw UserError(fmt::format("{}:{}: unknown key '{}{}'{}; the keys {} are {}", m.file_of(key), m.line(key),
                                where.empty() ? "" : where + ".", key,
                                nearest.empty() ? "" : " (did you mean '" + nearest + "'?)",
                                where.empty() ? "of a scenario" : "of " + where, list));
  }
}

/// Distance from `p` to the footprint of an axis-aligned box centred at (cx, cy) with sides sx, sy.
double axis_aligned_distance(double cx, double cy, double sx, double sy, const Vec2& p) {
  const double dx = std::max(std::abs(p.x() - cx) - 0.5 * sx, 0.0);
  const double dy = std::max(std::abs(p.y() - cy) - 0.5 * sy, 0.0);
  return std::hypot(dx, dy);
}

Box read_box(const YamlMap& m, const std::string& where) {
  reject_unknown_keys(m, where, {"x", "y", "size_x", "size_y", "height", "yaw_deg"});
  Box b;
  b.x = m.number("x", kCoord);
  b.y = m.number("y", kCoord);
  b.size_x = m.number("size_x", kSide);
  b.size_y = m.number("size_y", kSide);
  b.height = m.number("height", kHeight);
  b.yaw = deg_to_rad(m.number_or("yaw_deg", 0.0, kYawDeg));
  m.finish();
  return b;
}

MovingBox read_moving_box(const YamlMap& m, const std::string& where) {
  reject_unknown_keys(m, where, {"size_x", "size_y", "height", "keyframes"});
  MovingBox mb;
  mb.size_x = m.number("size_x", kSide);
  mb.size_y = m.number("size_y", kSide);
  mb.height = m.number("height", kHeight);
  const std::vector<YamlMap> kfs = m.maps("keyframes", kMaxKeyframes);
  if (kfs.empty()) m.fail("keyframes", "must list at least one keyframe");
  for (std::size_t j = 0; j < kfs.size(); ++j) {
    const YamlMap& k = kfs[j];
    reject_unknown_keys(k, fmt::format("{}.keyframes[{}]", where, j), {"t", "x", "y", "yaw_deg"});
    Keyframe f;
    f.t = k.number("t", Bound::closed(0.0, kMaxScenarioDuration));
    f.x = k.number("x", kCoord);
    f.y = k.number("y", kCoord);
    f.yaw = deg_to_rad(k.number_or("yaw_deg", 0.0, kYawDeg));
    if (!mb.keyframes.empty() && f.t <= mb.keyframes.back().t)
      k.fail("t", fmt::format("must be strictly greater than the previous keyframe's t ({}), got {}",
                              mb.keyframes.back().t, f.t));
    if (!mb.keyframes.empty()) {
      const Keyframe& prev = mb.keyframes.back();
      const double speed = std::hypot(f.x - prev.x, f.y - prev.y) / (f.t - prev.t);
      if (speed > kMaxObstacleSpeed)
        k.fail("t", fmt::format("makes the box move at {:.3g} m/s from the previous keyframe, faster than the {} m/s "
                                "a moving obstacle may have",
                                speed, kMaxObstacleSpeed));
    }
    k.finish();
    mb.keyframes.push_back(f);
  }
  m.finish();
  return mb;
}

RandomObstacles read_random(const YamlMap& m) {
  reject_unknown_keys(m, "random_obstacles", {"density", "seed", "region", "size", "height"});
  RandomObstacles r;
  r.density = m.number("density", Bound::closed(0.0, kMaxRandomDensity));
  r.seed = static_cast<unsigned>(m.integer("seed", Bound::closed(0, 2147483647)));
  const std::vector<double> reg = m.numbers("region", 4, kCoord);
  if (reg[0] >= reg[2] || reg[1] >= reg[3])
    m.fail("region", fmt::format("must be [min_x, min_y, max_x, max_y] with min_x < max_x and min_y < max_y, "
                                 "got [{}, {}, {}, {}]",
                                 reg[0], reg[1], reg[2], reg[3]));
  r.region = {reg[0], reg[1], reg[2], reg[3]};
  const std::vector<double> size = m.numbers("size", 2, Bound::closed(0.2, 50.0));
  if (size[0] > size[1])
    m.fail("size", fmt::format("must be [min, max] with min <= max, got [{}, {}]", size[0], size[1]));
  r.size_min = size[0];
  r.size_max = size[1];
  if (r.size_max > r.region.width() || r.size_max > r.region.height())
    m.fail("region", fmt::format("must be at least size max ({}) wide and high, got {} x {}", r.size_max,
                                 r.region.width(), r.region.height()));
  r.height = m.number("height", kHeight);
  // Work budget: the boxes the density asks for, at the smallest side, must stay within the obstacle count.
  const double most_boxes = r.density * r.region.width() * r.region.height() / (r.size_min * r.size_min);
  if (most_boxes > kMaxScenarioObstacles)
    m.fail("density", fmt::format("asks for up to {:.0f} boxes of side {} m in the region, more than the {} a scenario "
                                  "may hold; lower the density or the region, or raise size",
                                  most_boxes, r.size_min, kMaxScenarioObstacles));
  m.finish();
  return r;
}

double summed_area(const std::vector<Box>& boxes) {
  double a = 0.0;
  for (const Box& b : boxes) a += b.size_x * b.size_y;
  return a;
}

std::vector<Box> scatter(const RandomObstacles& spec, const Vec2* start, const std::vector<Vec2>& waypoints) {
  std::mt19937 rng(spec.seed);
  std::uniform_real_distribution<double> side(spec.size_min, spec.size_max);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Rect& reg = spec.region;
  const double target = spec.density * reg.width() * reg.height();
  std::vector<Box> boxes;
  double area = 0.0;
  while (area < target) {
    bool placed = false;
    for (int draw = 0; draw < kRandomMaxDraws && !placed; ++draw) {
      Box b;
      b.size_x = side(rng);
      b.size_y = side(rng);
      b.height = spec.height;
      b.x = reg.min_x + 0.5 * b.size_x + unit(rng) * (reg.width() - b.size_x);
      b.y = reg.min_y + 0.5 * b.size_y + unit(rng) * (reg.height() - b.size_y);
      bool clear = true;
      if (start && axis_aligned_distance(b.x, b.y, b.size_x, b.size_y, *start) < kRandomStartClearance) clear = false;
      for (const Vec2& w : waypoints)
        if (axis_aligned_distance(b.x, b.y, b.size_x, b.size_y, w) < kRandomWaypointClearance) clear = false;
      if (!clear) continue;
      boxes.push_back(b);
      area += b.size_x * b.size_y;
      placed = true;
    }
    if (!placed) break;
  }
  return boxes;
}

/// Walkable heights [m], a relief element's length and width [m], a step's rise [m] and run [m].
const Bound kReliefHeight = Bound::closed(0.0, 5.0);
const Bound kReliefLength = Bound::closed(0.1, 50.0);
const Bound kStepRise = Bound::closed(-0.5, 0.5);
const Bound kStepRun = Bound::closed(0.1, 2.0);
/// Steepest ramp a scenario may hold [deg] (the robots' own limit is far below).
constexpr double kMaxRampSlopeDeg = 45.0;
constexpr int kMaxFlightSteps = 100;
/// Relief lower than this under a robot's footprint at the start counts as the floor [m].
constexpr double kStartReliefTolerance = 1e-3;

/// One element of `relief:` (`type: ramp | stairs | landing`), appended to `out` as its slabs.
void read_relief(const YamlMap& m, const std::string& where, std::vector<Slab>& out) {
  const std::string type = m.text("type", {"ramp", "stairs", "landing"});
  if (type == "ramp")
    reject_unknown_keys(m, where, {"type", "x", "y", "yaw_deg", "length", "width", "from", "to"});
  else if (type == "stairs")
    reject_unknown_keys(m, where, {"type", "x", "y", "yaw_deg", "width", "steps", "rise", "run", "from"});
  else
    reject_unknown_keys(m, where, {"type", "x", "y", "yaw_deg", "size_x", "size_y", "height"});
  const double x = m.number("x", kCoord), y = m.number("y", kCoord);
  const double yaw = deg_to_rad(m.number_or("yaw_deg", 0.0, kYawDeg));
  if (type == "ramp") {
    RampSpec r{x, y, yaw};
    r.length = m.number("length", kReliefLength);
    r.width = m.number("width", kReliefLength);
    r.from = m.number_or("from", 0.0, kReliefHeight);
    r.to = m.number("to", kReliefHeight);
    const double slope = std::atan2(std::abs(r.to - r.from), r.length) * 180.0 / std::numbers::pi;
    if (slope > kMaxRampSlopeDeg)
      m.fail("to", fmt::format("makes a slope of {:.1f} deg from {} over {} m, steeper than {} deg", slope, r.from,
                               r.length, kMaxRampSlopeDeg));
    out.push_back(ramp_slab(r));
  } else if (type == "stairs") {
    StairsSpec st{x, y, yaw};
    st.width = m.number("width", kReliefLength);
    st.steps = m.integer("steps", Bound::closed(1, kMaxFlightSteps));
    st.rise = m.number("rise", kStepRise);
    st.run = m.number("run", kStepRun);
    st.from = m.number_or("from", 0.0, kReliefHeight);
    if (st.rise == 0.0) m.fail("rise", "must not be 0 (a flat tread is a landing)");
    const double last = st.from + st.steps * st.rise;
    if (last < -1e-9 || last > kReliefHeight.hi)
      m.fail("steps", fmt::format("put the last tread at from + steps x rise = {} + {} x {} = {:.3f} m, outside {}",
                                  st.from, st.steps, st.rise, last, kReliefHeight.interval()));
    for (const Slab& s : stairs_slabs(st)) out.push_back(s);
  } else {
    LandingSpec l{x, y, yaw};
    l.size_x = m.number("size_x", kReliefLength);
    l.size_y = m.number("size_y", kReliefLength);
    l.height = m.number("height", Bound::left_open(0.0, kReliefHeight.hi));
    out.push_back(landing_slab(l));
  }
  m.finish();
}

Scenario read_scenario(const YamlMap& m, const std::string& source) {
  reject_unknown_keys(m, "",
                      {"name", "description", "class", "duration_s", "bar_length", "start", "waypoints", "obstacles",
                       "moving_obstacles", "random_obstacles", "relief"});
  Scenario s;
  s.source = source;
  s.name = m.text("name");
  if (s.name.find_first_not_of(" \t") == std::string::npos) m.fail("name", "must not be empty");
  s.description = m.text_or("description", "");
  s.category = m.text_or("class", "");
  // The class names a figure file of `report --benchmark` (figures/<class>.png): a plain file name only.
  if (s.category.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-.") !=
          std::string::npos ||
      s.category == "." || s.category == ".." || s.category.size() > 64)
    m.fail("class", fmt::format("must be a name of at most 64 letters, digits, '_', '-' or '.' (it names a figure "
                                "file), got '{}'",
                                s.category));
  s.duration_s = m.number("duration_s", Bound::closed(kMinScenarioDuration, kMaxScenarioDuration));
  if (m.has("bar_length")) s.bar_length = m.number("bar_length", Bound::closed(kMinBarLength, kMaxBarLength));

  const YamlMap st = m.map("start");
  reject_unknown_keys(st, "start", {"x", "y", "yaw_deg"});
  s.start.x = st.number("x", kCoord);
  s.start.y = st.number("y", kCoord);
  s.start.yaw = deg_to_rad(st.number_or("yaw_deg", 0.0, kYawDeg));
  st.finish();

  for (const auto& row : m.number_rows("waypoints", 2, kMaxWaypoints, kCoord)) s.waypoints.emplace_back(row[0], row[1]);
  if (s.waypoints.empty()) m.fail("waypoints", "must list at least one waypoint [x, y]");

  if (m.has("obstacles"))
    for (const YamlMap& o : m.maps("obstacles", kMaxScenarioObstacles))
      s.obstacles.push_back(read_box(o, fmt::format("obstacles[{}]", s.obstacles.size())));
  if (m.has("moving_obstacles"))
    for (const YamlMap& o : m.maps("moving_obstacles", kMaxMovingObstacles))
      s.moving_obstacles.push_back(read_moving_box(o, fmt::format("moving_obstacles[{}]", s.moving_obstacles.size())));

  if (m.has("relief")) {
    const std::vector<YamlMap> elements = m.maps("relief", kMaxReliefSlabs);
    for (std::size_t k = 0; k < elements.size(); ++k) {
      read_relief(elements[k], fmt::format("relief[{}]", k), s.relief);
      if (s.relief.size() > static_cast<std::size_t>(kMaxReliefSlabs))
        elements[k].fail("type", fmt::format("brings the relief to {} slabs (treads, ramps, landings), more than the "
                                             "{} a scenario may hold",
                                             s.relief.size(), kMaxReliefSlabs));
    }
  }

  if (const auto r = m.map_opt("random_obstacles")) {
    s.random_obstacles = read_random(*r);
    const std::vector<Box> scattered = expand_random_obstacles(*s.random_obstacles, s.start.position(), s.waypoints);
    const RandomObstacles& spec = *s.random_obstacles;
    const double target = spec.density * spec.region.width() * spec.region.height();
    if (summed_area(scattered) < target)
      r->fail("density", fmt::format("cannot be reached: boxes must keep {} m from the start and {} m from every "
                                     "waypoint, and only {:.2f} of {:.2f} m^2 fit in the region",
                                     kRandomStartClearance, kRandomWaypointClearance, summed_area(scattered), target));
    s.obstacles.insert(s.obstacles.end(), scattered.begin(), scattered.end());
    if (s.obstacles.size() > static_cast<std::size_t>(kMaxScenarioObstacles))
      r->fail("density", fmt::format("gives {} boxes with the obstacles listed, more than the {} a scenario may hold",
                                     s.obstacles.size(), kMaxScenarioObstacles));
  }
  m.finish();
  return s;
}

}  // namespace

Box MovingBox::at(double t) const {
  TANDEM_CHECK(!keyframes.empty(), "a MovingBox needs at least one keyframe");
  Box b;
  b.size_x = size_x;
  b.size_y = size_y;
  b.height = height;
  const auto next =
      std::upper_bound(keyframes.begin(), keyframes.end(), t, [](double tt, const Keyframe& k) { return tt < k.t; });
  Keyframe k;
  if (next == keyframes.begin()) {
    k = keyframes.front();
  } else if (next == keyframes.end()) {
    k = keyframes.back();
  } else {
    const Keyframe& a = *(next - 1);
    const Keyframe& c = *next;
    const double u = (t - a.t) / (c.t - a.t);
    k = {t, a.x + u * (c.x - a.x), a.y + u * (c.y - a.y), a.yaw + u * (c.yaw - a.yaw)};
  }
  b.x = k.x;
  b.y = k.y;
  b.yaw = k.yaw;
  return b;
}

Scenario load_scenario(const std::string& path) { return read_scenario(YamlMap::load_file(path), path); }

Scenario load_scenario_from_string(const std::string& text, const std::string& name) {
  return read_scenario(YamlMap::from_string(text, name), name);
}

std::vector<Box> expand_random_obstacles(const RandomObstacles& spec) { return scatter(spec, nullptr, {}); }

std::vector<Box> expand_random_obstacles(const RandomObstacles& spec, const Vec2& start,
                                         const std::vector<Vec2>& waypoints) {
  return scatter(spec, &start, waypoints);
}

Terrain scenario_terrain(const Scenario& scenario, double resolution, double margin, double relief_max_step) {
  TANDEM_CHECK(resolution > 0.0, "terrain resolution must be positive");
  TANDEM_CHECK(margin >= 0.0, "terrain margin must be non-negative");
  const double inf = std::numeric_limits<double>::infinity();
  Rect r{inf, inf, -inf, -inf};
  const auto grow = [&r](const Vec2& p) {
    r.min_x = std::min(r.min_x, p.x());
    r.min_y = std::min(r.min_y, p.y());
    r.max_x = std::max(r.max_x, p.x());
    r.max_y = std::max(r.max_y, p.y());
  };
  grow(scenario.start.position());
  for (const Vec2& w : scenario.waypoints) grow(w);
  for (const Box& b : scenario.obstacles)
    for (const Vec2& c : b.corners()) grow(c);
  for (const MovingBox& mb : scenario.moving_obstacles)
    for (const Keyframe& k : mb.keyframes)
      for (const Vec2& c : Box{k.x, k.y, mb.size_x, mb.size_y, mb.height, k.yaw}.corners()) grow(c);
  for (const Slab& sl : scenario.relief) {
    const double rr = sl.footprint_radius();
    grow({sl.centre.x() - rr, sl.centre.y() - rr});
    grow({sl.centre.x() + rr, sl.centre.y() + rr});
  }
  r.min_x -= margin;
  r.min_y -= margin;
  r.max_x += margin;
  r.max_y += margin;
  return make_terrain(scenario.obstacles, r, resolution, scenario.relief, relief_max_step);
}

namespace {

/// True when the footprints of two boxes (any yaw) overlap: a corner, an edge midpoint or the centre of one lies
/// inside the other (the midpoints catch a thin box crossing a wide one).
bool footprints_overlap(const Box& a, const Box& b) {
  const auto reaches = [](const Box& from, const Box& into) {
    for (const double u : {-0.5, 0.0, 0.5})
      for (const double v : {-0.5, 0.0, 0.5})
        if (into.contains(from.at(u, v))) return true;
    return false;
  };
  return reaches(a, b) || reaches(b, a);
}

}  // namespace

std::vector<std::string> scenario_geometry_problems(const Scenario& sc, double base_length, double base_width,
                                                    double L) {
  std::vector<std::string> problems;
  const Vec2 y_axis = rotate({0.0, 1.0}, sc.start.yaw);
  const Vec2 centre{sc.start.x, sc.start.y};
  std::vector<std::pair<std::string, Box>> boxes;
  for (std::size_t k = 0; k < sc.obstacles.size(); ++k)
    boxes.emplace_back(fmt::format("obstacles[{}]", k), sc.obstacles[k]);
  for (std::size_t k = 0; k < sc.moving_obstacles.size(); ++k)
    if (!sc.moving_obstacles[k].keyframes.empty())
      boxes.emplace_back(fmt::format("moving_obstacles[{}] at t = 0", k), sc.moving_obstacles[k].at(0.0));
  for (const auto& [name, box] : boxes) {
    for (int i = 0; i < 2; ++i) {
      const Vec2 p = centre + y_axis * (i == 0 ? -0.5 * L : 0.5 * L);
      const Box robot{p.x(), p.y(), base_length, base_width, 1.0, sc.start.yaw};
      if (footprints_overlap(robot, box))
        problems.push_back(fmt::format("{} (at {:.2f}, {:.2f}) overlaps robot {} at the start pose ({:.2f}, {:.2f})",
                                       name, box.x, box.y, i + 1, p.x(), p.y()));
    }
    constexpr int kBarSamples = 20;
    for (int k = 0; k <= kBarSamples; ++k)
      if (box.contains(centre + y_axis * L * (static_cast<double>(k) / kBarSamples - 0.5))) {
        problems.push_back(
            fmt::format("{} (at {:.2f}, {:.2f}) overlaps the bar at the start pose", name, box.x, box.y));
        break;
      }
  }
  for (int i = 0; i < 2; ++i) {
    const Vec2 p = centre + y_axis * (i == 0 ? -0.5 * L : 0.5 * L);
    bool on_relief = relief_height(sc.relief, p.x(), p.y()) > kStartReliefTolerance;
    for (double u : {-0.5, 0.5})
      for (double v : {-0.5, 0.5}) {
        const Vec2 c = p + rotate({u * base_length, v * base_width}, sc.start.yaw);
        on_relief = on_relief || relief_height(sc.relief, c.x(), c.y()) > kStartReliefTolerance;
      }
    if (on_relief)
      problems.push_back(
          fmt::format("robot {} at the start pose ({:.2f}, {:.2f}) stands on relief: a trial starts on the floor",
                      i + 1, p.x(), p.y()));
  }
  for (std::size_t w = 0; w < sc.waypoints.size(); ++w)
    for (std::size_t k = 0; k < sc.obstacles.size(); ++k)
      if (sc.obstacles[k].contains(sc.waypoints[w]))
        problems.push_back(fmt::format("waypoints[{}] ({:.2f}, {:.2f}) lies inside obstacles[{}] (at {:.2f}, {:.2f})",
                                       w, sc.waypoints[w].x(), sc.waypoints[w].y(), k, sc.obstacles[k].x,
                                       sc.obstacles[k].y));
  return problems;
}

}  // namespace tandem
