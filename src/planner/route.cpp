#include "planner/route.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <numbers>
#include <optional>
#include <queue>
#include <span>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "core/error.h"

namespace tandem {

RouteOptions route_options(const PlannerConfig& cfg) {
  RouteOptions o;
  o.cell = cfg.route.cell;
  o.yaw_bins = cfg.route.yaw_bins;
  o.yaw_weight = cfg.route.yaw_weight;
  o.clearance = cfg.route.clearance;
  o.roomy_clearance = cfg.route.roomy_clearance;
  o.tight_weight = cfg.route.tight_weight;
  o.extent_margin = cfg.route.extent_margin;
  o.max_states = cfg.route.max_states;
  o.waypoint_reach = cfg.route.waypoint_reach;
  return o;
}
namespace {

constexpr double kPi = std::numbers::pi;
/// The most the octile (8-connected grid) distance exceeds the Euclidean one, at 22.5 deg: sqrt(4 - 2 sqrt 2).
const double kOctilePerEuclid = std::sqrt(4.0 - 2.0 * std::numbers::sqrt2);
/// Side of a broad-phase bucket as a fraction of the reach of the system's footprint (a speed choice only).
constexpr double kBucketPerReach = 0.5;
/// Hash-table slots start at this count and double at half load.
constexpr std::size_t kInitialSlots = std::size_t{1} << 16;
/// An object within this fraction of a cell (and this many radians of yaw) of a grid state is on it: its route
/// then starts on the grid, as plan_route's does from its start (which the grid is anchored at).
constexpr double kOnGridTolerance = 1e-9;
/// Descent steps whose values (move cost + cost-to-go) differ by at most this many float epsilons (relative) are
/// ties: the fields are stored as float, so closer values are not told apart.
constexpr double kTieEpsilons = 2.0;
/// The cost-to-go of a state that reaches no goal.
constexpr float kNoRoute = std::numeric_limits<float>::infinity();

/// The grid's shortest 8-connected length of an xy displacement.
double octile(const Vec2& d) {
  const double ax = std::abs(d.x()), ay = std::abs(d.y());
  return std::max(ax, ay) + (std::numbers::sqrt2 - 1.0) * std::min(ax, ay);
}

/// The angle a wrapped to (-pi/2, pi/2]: yaw differences of a footprint that repeats under a half turn.
double wrap_half_turn(double a) {
  a = std::remainder(a, kPi);
  return a <= -0.5 * kPi ? a + kPi : a;
}

/// Farthest point of the footprint (psi = 0) grown by `margin` from the object frame [m].
double reach(const SystemGeometry& g, double margin) {
  return std::max(std::hypot(0.5 * g.base_length + margin, 0.5 * g.L + 0.5 * g.base_width + margin),
                  0.5 * g.L + g.bar_radius + margin);
}

/// Per-caller scratch of collision queries (the boxes near the pose), so that the queries themselves are const.
using Scratch = std::vector<Box>;

/// Collision queries of the system at psi = 0 against the boxes that can reach it: a bucket grid over `area`
/// lists, per bucket, the boxes within `reach_m` of some point of it. A pose outside `area` collides.
class Checker {
 public:
  Checker(const std::vector<Box>& boxes, const Rect& area, double reach_m)
      : boxes_(boxes), area_(area), reach_(reach_m) {
    bucket_ = kBucketPerReach * reach_m;
    nx_ = static_cast<int>(std::floor(area.width() / bucket_)) + 1;
    ny_ = static_cast<int>(std::floor(area.height() / bucket_)) + 1;
    buckets_.resize(static_cast<std::size_t>(nx_) * ny_);
    radius_.resize(boxes.size());
    const double half_diagonal = std::numbers::sqrt2 * 0.5 * bucket_;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      const Box& b = boxes[k];
      radius_[k] = 0.5 * std::hypot(b.size_x, b.size_y);
      const double r = radius_[k] + reach_m + half_diagonal;  // bucket centres within r can list the box
      const int ix0 = std::max(0, static_cast<int>(std::floor((b.x - r - area.min_x) / bucket_)));
      const int ix1 = std::min(nx_ - 1, static_cast<int>(std::floor((b.x + r - area.min_x) / bucket_)));
      const int iy0 = std::max(0, static_cast<int>(std::floor((b.y - r - area.min_y) / bucket_)));
      const int iy1 = std::min(ny_ - 1, static_cast<int>(std::floor((b.y + r - area.min_y) / bucket_)));
      for (int iy = iy0; iy <= iy1; ++iy)
        for (int ix = ix0; ix <= ix1; ++ix) {
          const Vec2 c(area.min_x + (ix + 0.5) * bucket_, area.min_y + (iy + 0.5) * bucket_);
          if ((c - Vec2(b.x, b.y)).norm() <= r) buckets_[static_cast<std::size_t>(iy) * nx_ + ix].push_back(k);
        }
    }
  }

  /// True when the system at `object` (psi = 0) with geometry `g` (grown by at most the reach's margin) collides.
  /// Writes only `scratch`: safe to call from several threads, each with its own scratch.
  bool collides(const SE2& object, const SystemGeometry& g, Scratch& scratch) const {
    if (!area_.contains(object.position())) return true;
    const int ix = std::min(nx_ - 1, static_cast<int>((object.x - area_.min_x) / bucket_));
    const int iy = std::min(ny_ - 1, static_cast<int>((object.y - area_.min_y) / bucket_));
    const std::vector<std::size_t>& near = buckets_[static_cast<std::size_t>(iy) * nx_ + ix];
    if (near.empty()) return false;
    scratch.clear();
    for (const std::size_t k : near)
      if ((object.position() - Vec2(boxes_[k].x, boxes_[k].y)).norm() <= reach_ + radius_[k])
        scratch.push_back(boxes_[k]);
    return !scratch.empty() && system_collides(SystemConfiguration{object, 0.0, 0.0}, g, scratch);
  }

 private:
  std::vector<Box> boxes_;
  Rect area_;
  double reach_, bucket_ = 1.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<std::size_t>> buckets_;
  std::vector<double> radius_;
};

/// Open-addressing map from a search key (layer, grid state) to a node index.
class NodeIndex {
 public:
  NodeIndex() : keys_(kInitialSlots, kEmpty), values_(kInitialSlots, -1) {}
  /// The node index stored for `key`, or -1.
  int find(std::uint64_t key) const {
    for (std::size_t i = slot(key);; i = (i + 1) & (keys_.size() - 1)) {
      if (keys_[i] == key) return values_[i];
      if (keys_[i] == kEmpty) return -1;
    }
  }
  /// Stores a new key (not yet present).
  void insert(std::uint64_t key, int value) {
    if (2 * (size_ + 1) > keys_.size()) grow();
    place(key, value);
    ++size_;
  }

 private:
  static constexpr std::uint64_t kEmpty = std::numeric_limits<std::uint64_t>::max();
  std::size_t slot(std::uint64_t key) const {
    key ^= key >> 33;
    key *= 0xff51afd7ed558ccdULL;  // splitmix / murmur finaliser
    key ^= key >> 33;
    return static_cast<std::size_t>(key) & (keys_.size() - 1);
  }
  void place(std::uint64_t key, int value) {
    std::size_t i = slot(key);
    while (keys_[i] != kEmpty) i = (i + 1) & (keys_.size() - 1);
    keys_[i] = key;
    values_[i] = value;
  }
  void grow() {
    std::vector<std::uint64_t> keys(2 * keys_.size(), kEmpty);
    std::vector<int> values(keys.size(), -1);
    keys.swap(keys_);
    values.swap(values_);
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] != kEmpty) place(keys[i], values[i]);
  }
  std::vector<std::uint64_t> keys_;
  std::vector<int> values_;
  std::size_t size_ = 0;
};

/// One move of the search: xy cell steps, yaw-bin step and its cost.
struct Move {
  int dx, dy, db;
  double cost;
};

/// A search node: cost from the start, parent node, grid state and waypoints passed so far.
struct Node {
  double g;
  int parent;
  int state;
  int layer;
  bool closed;
};

/// A heap entry: f = g + h, ties to the larger g (deeper first).
struct Entry {
  double f, g;
  int node;
  bool operator<(const Entry& o) const { return f > o.f || (f == o.f && g < o.g); }
};

void check_inputs(const char* who, const SE2& start, const std::vector<Vec2>& waypoints, const RouteOptions& o) {
  const auto bad = [who](const std::string& what) { throw UserError(fmt::format("{}: {}", who, what)); };
  if (!(std::isfinite(o.cell) && o.cell > 0.0)) bad(fmt::format("cell {} must be a positive length", o.cell));
  if (o.yaw_bins < 1) bad(fmt::format("yaw_bins {} must be at least 1", o.yaw_bins));
  if (!(std::isfinite(o.yaw_weight) && o.yaw_weight >= 0.0))
    bad(fmt::format("yaw_weight {} must be finite and >= 0", o.yaw_weight));
  if (!(std::isfinite(o.clearance) && o.clearance >= 0.0))
    bad(fmt::format("clearance {} must be finite and >= 0", o.clearance));
  if (!(std::isfinite(o.roomy_clearance) && o.roomy_clearance >= 0.0))
    bad(fmt::format("roomy_clearance {} must be finite and >= 0", o.roomy_clearance));
  if (!(std::isfinite(o.tight_weight) && o.tight_weight >= 0.0))
    bad(fmt::format("tight_weight {} must be finite and >= 0", o.tight_weight));
  if (!(std::isfinite(o.extent_margin) && o.extent_margin >= 0.0))
    bad(fmt::format("extent_margin {} must be finite and >= 0", o.extent_margin));
  if (o.max_states < 1) bad(fmt::format("max_states {} must be at least 1", o.max_states));
  if (o.start_search_cells < 0) bad(fmt::format("start_search_cells {} must be >= 0", o.start_search_cells));
  if (!(std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(start.yaw)))
    bad(fmt::format("start ({}, {}, {}) must be finite", start.x, start.y, start.yaw));
  if (waypoints.empty()) bad("no waypoints: the route needs a goal");
  for (std::size_t k = 0; k < waypoints.size(); ++k)
    if (!waypoints[k].allFinite())
      bad(fmt::format("waypoint {} ({}, {}) must be finite", k, waypoints[k].x(), waypoints[k].y()));
}

/// The grid of plan_route and RouteField: states (x, y in cells counted from the anchor, yaw bins from the
/// anchor's yaw), moves, per-state collision flags (filled on demand), edge checks, and the dense path, waypoint
/// placement and shortcut of a grid path. The const members only read: safe from several threads at once.
class RouteGrid {
 public:
  RouteGrid(const std::vector<Box>& boxes, const SystemGeometry& g, const SE2& anchor,
            const std::vector<Vec2>& waypoints, const RouteOptions& o)
      : o_(o), anchor_(anchor), waypoints_(waypoints), nominal_(g), grown_(g), safe_(g), roomy_(g) {
    TANDEM_CHECK(g.L > 0.0 && g.base_length > 0.0 && g.base_width > 0.0 && g.margin >= 0.0,
                 "plan_route needs a system geometry with positive sizes");
    grown_.margin = g.margin + o.clearance;
    nb_ = o.yaw_bins;
    dyaw_ = kPi / nb_;
    // A move displaces any point of the grown footprint by at most its xy step plus reach * yaw step; an edge
    // whose two ends are free under the footprint grown by half that is free all along (see move_free).
    const double max_yaw_step = nb_ >= 2 ? dyaw_ : 0.0;
    safe_.margin = grown_.margin + 0.5 * (std::numbers::sqrt2 * o.cell + reach(g, grown_.margin) * max_yaw_step);
    prefer_roomy_ = o.tight_weight > 0.0 && o.roomy_clearance > o.clearance;
    roomy_.margin = g.margin + (prefer_roomy_ ? o.roomy_clearance : o.clearance);
    build_grid(boxes);
  }

 protected:
  void build_grid(const std::vector<Box>& boxes) {
    double min_x = anchor_.x, max_x = anchor_.x, min_y = anchor_.y, max_y = anchor_.y;
    const auto cover = [&](const Vec2& p) {
      min_x = std::min(min_x, p.x());
      max_x = std::max(max_x, p.x());
      min_y = std::min(min_y, p.y());
      max_y = std::max(max_y, p.y());
    };
    for (const Vec2& w : waypoints_) cover(w);
    for (const Box& b : boxes)
      for (const Vec2& c : b.corners()) cover(c);
    min_x -= o_.extent_margin;
    min_y -= o_.extent_margin;
    max_x += o_.extent_margin;
    max_y += o_.extent_margin;
    // The anchor is a grid node: cells count outward from it.
    const double below_x = std::ceil((anchor_.x - min_x) / o_.cell);
    const double above_x = std::ceil((max_x - anchor_.x) / o_.cell);
    const double below_y = std::ceil((anchor_.y - min_y) / o_.cell);
    const double above_y = std::ceil((max_y - anchor_.y) / o_.cell);
    const double states = (below_x + above_x + 1.0) * (below_y + above_y + 1.0) * nb_;
    if (states > static_cast<double>(o_.max_states) || states > std::numeric_limits<int>::max()) {
      too_big_ = true;
      return;
    }
    nx_ = static_cast<int>(below_x + above_x) + 1;
    ny_ = static_cast<int>(below_y + above_y) + 1;
    anchor_ix_ = static_cast<int>(below_x);
    anchor_iy_ = static_cast<int>(below_y);
    x0_ = anchor_.x - below_x * o_.cell;
    y0_ = anchor_.y - below_y * o_.cell;
    n_states_ = static_cast<long>(states);
    flags_.assign(static_cast<std::size_t>(n_states_), 0);
    const Rect area{x0_ - o_.cell, y0_ - o_.cell, x0_ + nx_ * o_.cell, y0_ + ny_ * o_.cell};
    checker_.emplace(boxes, area, reach(nominal_, std::max(safe_.margin, roomy_.margin)));
    // Moves: 8 xy neighbours and staying, each with -1, 0, +1 yaw bins (a yaw step of +-1 is one move when
    // there are two bins, none with one).
    for (int db = -1; db <= 1; ++db) {
      if ((nb_ == 1 && db != 0) || (nb_ == 2 && db == -1)) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          if (dx == 0 && dy == 0 && db == 0) continue;
          moves_.push_back({dx, dy, db, o_.cell * std::hypot(dx, dy) + o_.yaw_weight * dyaw_ * std::abs(db)});
        }
    }
  }

  int state_of(int ix, int iy, int b) const { return (iy * nx_ + ix) * nb_ + b; }
  Vec2 xy_of(int s) const {
    const int cell = s / nb_;
    return {x0_ + (cell % nx_) * o_.cell, y0_ + (cell / nx_) * o_.cell};
  }
  double grid_yaw(int b) const { return anchor_.yaw + b * dyaw_; }
  SE2 pose_of(int s) const {
    const Vec2 p = xy_of(s);
    return {p.x(), p.y(), grid_yaw(s % nb_)};
  }
  /// The state `mv` leads to from s, or -1 when that leaves the grid (`sign` -1: the state that `mv` leads to s).
  int neighbour(int s, const Move& mv, int sign = 1) const {
    const int cell = s / nb_, b = s % nb_;
    const int jx = cell % nx_ + sign * mv.dx, jy = cell / nx_ + sign * mv.dy;
    if (jx < 0 || jy < 0 || jx >= nx_ || jy >= ny_) return -1;
    return state_of(jx, jy, (b + sign * mv.db + nb_) % nb_);
  }

  enum : std::uint8_t { kFreeKnown = 1, kFree = 2, kSafeKnown = 4, kSafe = 8, kRoomyKnown = 16, kRoomy = 32 };
  /// Free under the grown geometry (cached).
  bool free(int s) {
    std::uint8_t& f = flags_[static_cast<std::size_t>(s)];
    if (!(f & kFreeKnown)) f |= kFreeKnown | (checker_->collides(pose_of(s), grown_, scratch_) ? 0 : kFree);
    return f & kFree;
  }
  /// Free under the geometry grown by half the largest move's displacement (cached).
  bool safe(int s) {
    std::uint8_t& f = flags_[static_cast<std::size_t>(s)];
    if (!(f & kSafeKnown)) f |= kSafeKnown | (checker_->collides(pose_of(s), safe_, scratch_) ? 0 : kSafe);
    return f & kSafe;
  }
  /// Free under the roomy geometry (cached; every state is roomy when the preference is off).
  bool roomy(int s) {
    if (!prefer_roomy_) return true;
    std::uint8_t& f = flags_[static_cast<std::size_t>(s)];
    if (!(f & kRoomyKnown)) f |= kRoomyKnown | (checker_->collides(pose_of(s), roomy_, scratch_) ? 0 : kRoomy);
    return f & kRoomy;
  }
  bool known_roomy(int s) const { return !prefer_roomy_ || (flags_[static_cast<std::size_t>(s)] & kRoomy); }
  /// The cost of move `mv` into state t: its length, times 1 + tight_weight when t is not roomy.
  double move_cost(const Move& mv, bool t_roomy) const { return t_roomy ? mv.cost : mv.cost * (1.0 + o_.tight_weight); }
  /// free(s) and safe(s) once computed: the const reads of a grid whose flags were all filled.
  bool known_free(int s) const { return flags_[static_cast<std::size_t>(s)] & kFree; }
  bool known_safe(int s) const { return flags_[static_cast<std::size_t>(s)] & kSafe; }

  /// Samples of the straight interpolation a -> b (xy and yaw): at most cell / 2 apart in xy and half a bin in yaw.
  int intervals(const SE2& a, const SE2& b) const {
    const double n =
        std::max(std::hypot(b.x - a.x, b.y - a.y) / (0.5 * o_.cell), std::abs(b.yaw - a.yaw) / (0.5 * dyaw_));
    return std::max(1, static_cast<int>(std::ceil(n)));
  }
  /// The yaw bin nearest `yaw`, modulo pi (the footprint repeats under a half turn).
  int nearest_bin(double yaw) const {
    double turn = std::fmod(yaw - anchor_.yaw, kPi);
    if (turn < 0.0) turn += kPi;
    return static_cast<int>(std::lround(turn / dyaw_)) % nb_;
  }
  /// True when the grid state nearest q (x, y to the cell, yaw to the bin modulo pi) is known safe: then q, within
  /// half a move's displacement of it, is free under the grown geometry (and any smaller one). False when unknown.
  bool near_safe_state(const SE2& q) const {
    if (nb_ < 2) return false;  // one bin: the nearest state's yaw may be a quarter turn off
    const double fx = std::round((q.x - x0_) / o_.cell), fy = std::round((q.y - y0_) / o_.cell);
    if (!(fx >= 0.0 && fy >= 0.0 && fx <= nx_ - 1 && fy <= ny_ - 1)) return false;
    return known_safe(state_of(static_cast<int>(fx), static_cast<int>(fy), nearest_bin(q.yaw)));
  }
  /// True when every sample of a -> b (ends included when `ends`) is free for geometry `g` (grown by at most the
  /// clearance). A sample near a known safe state needs no check.
  bool segment_free(const SE2& a, const SE2& b, const SystemGeometry& g, bool ends, Scratch& scratch) const {
    TANDEM_CHECK(g.margin <= grown_.margin, "segment checks are for geometries within the grown one");
    const int n = intervals(a, b);
    for (int i = ends ? 0 : 1; i <= (ends ? n : n - 1); ++i) {
      const double t = static_cast<double>(i) / n;
      const SE2 q{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.yaw + t * (b.yaw - a.yaw)};
      if (!near_safe_state(q) && checker_->collides(q, g, scratch)) return false;
    }
    return true;
  }
  /// True when every sample of a -> b (ends included) is free for the roomy geometry (always when it is off).
  bool roomy_segment(const SE2& a, const SE2& b, Scratch& scratch) const {
    if (!prefer_roomy_) return true;
    const int n = intervals(a, b);
    for (int i = 0; i <= n; ++i) {
      const double t = static_cast<double>(i) / n;
      if (checker_->collides({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.yaw + t * (b.yaw - a.yaw)}, roomy_,
                             scratch))
        return false;
    }
    return true;
  }
  /// A move s -> t (yaw step db) between free states is free: exactly (swept) when both ends are safe
  /// (`both_safe`), each point of the footprint then staying within half a move's displacement of one end; else
  /// at the samples.
  bool move_free(int s, int t, int db, bool both_safe, Scratch& scratch) const {
    if (both_safe) return true;
    SE2 a = pose_of(s), b = pose_of(t);
    b.yaw = a.yaw + db * dyaw_;  // the move's yaw step, not the bins' wrapped difference
    return segment_free(a, b, grown_, false, scratch);
  }

  /// The distance within which a state passes waypoint k: one cell, or RouteOptions::waypoint_reach for a waypoint
  /// that no free state lies within one cell of (set_waypoint_reach).
  double reach_of(int k) const { return reach_.empty() ? o_.cell : reach_[static_cast<std::size_t>(k)]; }
  /// True when state s is within reach_of(k) of waypoint k: it passes the waypoint.
  bool reaches(int s, int k) const { return (xy_of(s) - waypoints_[k]).norm() <= reach_of(k); }
  /// The waypoints passed at xy p by a route that had passed `layer` of them.
  int advance(int layer, const Vec2& p) const {
    const int m = static_cast<int>(waypoints_.size());
    while (layer < m && (p - waypoints_[layer]).norm() <= reach_of(layer)) ++layer;
    return layer;
  }
  /// Calls f(s) for every state within reach_of(k) of waypoint k until f returns true; true when one did.
  template <class F>
  bool any_state_near(int k, const F& f) const {
    const Vec2& w = waypoints_[k];
    const double r = reach_of(k);
    const int ix0 = std::max(0, static_cast<int>(std::floor((w.x() - r - x0_) / o_.cell)));
    const int iy0 = std::max(0, static_cast<int>(std::floor((w.y() - r - y0_) / o_.cell)));
    const int ix1 = std::min(nx_ - 1, static_cast<int>(std::ceil((w.x() + r - x0_) / o_.cell)));
    const int iy1 = std::min(ny_ - 1, static_cast<int>(std::ceil((w.y() + r - y0_) / o_.cell)));
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix)
        for (int b = 0; b < nb_; ++b) {
          const int s = state_of(ix, iy, b);
          if (reaches(s, k) && f(s)) return true;
        }
    return false;
  }
  /// Sets each waypoint's reach: one cell, or, for a waypoint with no free state within one cell (a goal by a wall,
  /// where the whole footprint does not fit on it), RouteOptions::waypoint_reach when that is wider (the env reaches
  /// waypoints within R_wp). True when every waypoint has a free state within its reach (else no route passes it).
  template <class Free>
  bool set_waypoint_reach(const Free& is_free) {
    reach_.assign(waypoints_.size(), o_.cell);
    bool all = true;
    for (int k = 0; k < static_cast<int>(waypoints_.size()); ++k) {
      if (any_state_near(k, is_free)) continue;
      if (o_.waypoint_reach > o_.cell) {
        reach_[static_cast<std::size_t>(k)] = o_.waypoint_reach;
        if (any_state_near(k, is_free)) continue;
      }
      all = false;
    }
    return all;
  }

  // --- the route from a grid path -----------------------------------------------------------------------------
  /// The poses of a grid path (`start` first, then the first state's pose unless the start is on it, yaws
  /// continuous from the start's) and, in `pins`, the dense index where each of the `m` waypoints is passed:
  /// layers[i] = the waypoints passed at states[i].
  void build_dense(const SE2& start, bool start_on_grid, const std::vector<int>& states, const std::vector<int>& layers,
                   int m, std::vector<SE2>& dense, std::vector<int>& pins) const {
    TANDEM_CHECK(!states.empty() && states.size() == layers.size() && layers.back() == m,
                 "a grid path must end with every waypoint passed");
    dense.clear();
    pins.assign(static_cast<std::size_t>(m), 0);
    dense.push_back(start);
    const int s0 = states.front();
    double yaw = start.yaw + wrap_half_turn(grid_yaw(s0 % nb_) - start.yaw);
    if (!start_on_grid) dense.push_back({xy_of(s0).x(), xy_of(s0).y(), yaw});
    int layer = 0;
    for (std::size_t i = 0; i < states.size(); ++i) {
      if (i > 0) {
        const int step = (states[i] % nb_ - states[i - 1] % nb_ + nb_) % nb_;
        yaw += step == 0 ? 0.0 : (step == 1 ? dyaw_ : -dyaw_);
        dense.push_back({xy_of(states[i]).x(), xy_of(states[i]).y(), yaw});
      }
      for (; layer < layers[i]; ++layer) pins[layer] = static_cast<int>(dense.size()) - 1;
    }
  }

  /// Moves each waypoint's pinned pose onto the waypoint itself (wps[k] for pins[k]) where that pose and its two
  /// segments are free.
  void place_waypoints(std::span<const Vec2> wps, std::vector<SE2>& dense, const std::vector<int>& pins,
                       Scratch& scratch) const {
    for (std::size_t k = 0; k < pins.size(); ++k) {
      const int i = pins[k];
      const bool shared = (k > 0 && pins[k - 1] == i) || (k + 1 < pins.size() && pins[k + 1] == i);
      if (i == 0 || shared) continue;
      const SE2 q{wps[k].x(), wps[k].y(), dense[i].yaw};
      if (checker_->collides(q, grown_, scratch) || !segment_free(dense[i - 1], q, grown_, false, scratch)) continue;
      if (i + 1 < static_cast<int>(dense.size()) && !segment_free(q, dense[i + 1], grown_, false, scratch)) continue;
      dense[i] = q;
    }
  }

  /// Shortcuts the dense path between consecutive waypoints: from each kept pose, the farthest pose ahead whose
  /// straight segment (and every one before it) is free; then, over the kept poses, the farthest one ahead whose
  /// segment is free, until nothing changes. Fills route's points, yaws, waypoint_index and length.
  void simplify(const std::vector<SE2>& dense, const std::vector<int>& pins, Scratch& scratch, Route& route) const {
    // tight_before[i]: dense poses before i that are not roomy. A shortcut over an all-roomy stretch stays roomy.
    std::vector<int> tight_before(dense.size() + 1, 0);
    for (std::size_t i = 0; i < dense.size(); ++i)
      tight_before[i + 1] = tight_before[i] + (prefer_roomy_ && checker_->collides(dense[i], roomy_, scratch) ? 1 : 0);
    const auto shortcut_free = [&](int a, int b) {
      if (!segment_free(dense[a], dense[b], grown_, true, scratch)) return false;
      return tight_before[b + 1] - tight_before[a] > 0 || roomy_segment(dense[a], dense[b], scratch);
    };
    std::vector<int> breaks = pins;
    breaks.push_back(0);
    breaks.push_back(static_cast<int>(dense.size()) - 1);
    std::sort(breaks.begin(), breaks.end());
    breaks.erase(std::unique(breaks.begin(), breaks.end()), breaks.end());
    std::vector<int> kept{0};
    for (std::size_t j = 0; j + 1 < breaks.size(); ++j) {
      std::vector<int> leg{breaks[j]};
      while (leg.back() < breaks[j + 1]) {
        const int i = leg.back();
        int best = i + 1;
        for (int t = i + 2; t <= breaks[j + 1] && shortcut_free(i, t); ++t) best = t;
        leg.push_back(best);
      }
      for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t a = 0; a + 2 < leg.size(); ++a)
          for (std::size_t b = leg.size() - 1; b >= a + 2; --b)
            if (shortcut_free(leg[a], leg[b])) {
              leg.erase(leg.begin() + static_cast<std::ptrdiff_t>(a) + 1, leg.begin() + static_cast<std::ptrdiff_t>(b));
              changed = true;
              break;
            }
      }
      kept.insert(kept.end(), leg.begin() + 1, leg.end());
    }
    std::vector<int> out_index(dense.size(), -1);
    for (std::size_t j = 0; j < kept.size(); ++j) {
      out_index[kept[j]] = static_cast<int>(j);
      route.points.push_back(dense[kept[j]].position());
      route.yaws.push_back(dense[kept[j]].yaw);
      if (j > 0) route.length += (route.points[j] - route.points[j - 1]).norm();
    }
    for (const int i : pins) {
      TANDEM_CHECK(out_index[i] >= 0, "a waypoint's pose was dropped by the simplification");
      route.waypoint_index.push_back(out_index[i]);
    }
  }

  /// The dense path's route: waypoints placed, shortcut, found.
  Route finish(std::span<const Vec2> wps, std::vector<SE2> dense, const std::vector<int>& pins, double cost,
               long expanded, Scratch& scratch) const {
    Route route;
    route.cost = cost;
    route.expanded = expanded;
    place_waypoints(wps, dense, pins, scratch);
    simplify(dense, pins, scratch, route);
    route.found = true;
    route.dense = std::move(dense);
    return route;
  }

  RouteOptions o_;
  SE2 anchor_;
  std::vector<Vec2> waypoints_;
  std::vector<double> reach_;  ///< per waypoint: within this it is passed (set_waypoint_reach; empty: one cell)
  SystemGeometry nominal_, grown_, safe_, roomy_;
  bool prefer_roomy_ = false;
  int nb_ = 1;
  double dyaw_ = kPi;
  bool too_big_ = false;
  int nx_ = 0, ny_ = 0, anchor_ix_ = 0, anchor_iy_ = 0;
  double x0_ = 0.0, y0_ = 0.0;
  long n_states_ = 0;
  std::vector<std::uint8_t> flags_;
  std::optional<Checker> checker_;
  std::vector<Move> moves_;
  Scratch scratch_;  ///< of the non-const members (the cached checks)
};

/// The A* of one plan_route call over its own grid (anchored at the start).
class RoutePlanner : public RouteGrid {
 public:
  RoutePlanner(const std::vector<Box>& boxes, const SystemGeometry& g, const SE2& start,
               const std::vector<Vec2>& waypoints, const RouteOptions& o)
      : RouteGrid(boxes, g, start, waypoints, o) {
    if (too_big_) return;
    // Heuristic: the octile distance to the current waypoint less the reach tolerance, plus the rest of the
    // legs less theirs: admissible and consistent (octile is the grid's free-space length, and a step costs at
    // least its octile length).
    rest_.assign(waypoints_.size() + 1, 0.0);  // filled by search(), once each waypoint's reach is known
  }

  /// Searches, then places the waypoints on the grid path and simplifies it.
  Route plan() {
    Route route;
    if (too_big_) return route;
    const std::vector<int> path = search(route.expanded);
    if (path.empty()) return route;
    std::vector<int> states, layers;
    for (const int k : path) {
      states.push_back(nodes_[k].state);
      layers.push_back(nodes_[k].layer);
    }
    std::vector<SE2> dense;
    std::vector<int> pins;
    build_dense(anchor_, states.front() == state_of(anchor_ix_, anchor_iy_, 0), states, layers,
                static_cast<int>(waypoints_.size()), dense, pins);
    return finish(waypoints_, std::move(dense), pins, nodes_[path.back()].g, route.expanded, scratch_);
  }

 private:
  bool edge_free(int s, int t, int db) { return move_free(s, t, db, safe(s) && safe(t), scratch_); }

  double heuristic(const Vec2& p, int layer) const {
    if (layer >= static_cast<int>(waypoints_.size())) return 0.0;
    return std::max(0.0, octile(waypoints_[layer] - p) - tolerance(layer)) + rest_[layer];
  }
  /// How much shorter than the octile distance to waypoint k a path that reaches it may be.
  double tolerance(int k) const { return kOctilePerEuclid * reach_of(k); }

  /// The grid state the search starts from: the start node, or (when it collides under the clearance) the
  /// nearest free state within start_search_cells that the nominal system reaches in a straight line; -1: none.
  int start_state() {
    const int s0 = state_of(anchor_ix_, anchor_iy_, 0);
    if (free(s0)) return s0;
    struct Candidate {
      double d;
      int s;
    };
    std::vector<Candidate> candidates;
    const int r = o_.start_search_cells;
    for (int iy = std::max(0, anchor_iy_ - r); iy <= std::min(ny_ - 1, anchor_iy_ + r); ++iy)
      for (int ix = std::max(0, anchor_ix_ - r); ix <= std::min(nx_ - 1, anchor_ix_ + r); ++ix)
        for (int b = 0; b < nb_; ++b) {
          const int s = state_of(ix, iy, b);
          const double d = (xy_of(s) - anchor_.position()).norm() + o_.yaw_weight * std::abs(wrap_half_turn(b * dyaw_));
          candidates.push_back({d, s});
        }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.d < b.d; });
    for (const Candidate& c : candidates) {
      if (!free(c.s)) continue;
      SE2 q = pose_of(c.s);
      q.yaw = anchor_.yaw + wrap_half_turn(q.yaw - anchor_.yaw);
      if (segment_free(anchor_, q, nominal_, true, scratch_)) return c.s;
    }
    return -1;
  }

  /// A* from the start state to a state that has passed every waypoint; the nodes from start to goal, or empty.
  std::vector<int> search(long& expanded) {
    // A waypoint no free state lies near spares a search of the whole grid.
    if (!set_waypoint_reach([this](int s) { return free(s); })) return {};
    for (int k = static_cast<int>(waypoints_.size()) - 2; k >= 0; --k)
      rest_[k] =
          rest_[k + 1] + std::max(0.0, octile(waypoints_[k + 1] - waypoints_[k]) - tolerance(k) - tolerance(k + 1));
    const int s0 = start_state();
    if (s0 < 0) return {};
    const int m = static_cast<int>(waypoints_.size());
    const std::uint64_t n = static_cast<std::uint64_t>(n_states_);
    NodeIndex index;
    std::priority_queue<Entry> open;
    const int layer0 = advance(0, xy_of(s0));
    nodes_.push_back({0.0, -1, s0, layer0, false});
    index.insert(static_cast<std::uint64_t>(layer0) * n + s0, 0);
    open.push({heuristic(xy_of(s0), layer0), 0.0, 0});
    while (!open.empty()) {
      const Entry e = open.top();
      open.pop();
      if (nodes_[e.node].closed || e.g > nodes_[e.node].g) continue;
      nodes_[e.node].closed = true;
      if (++expanded > o_.max_states) return {};
      const Node cur = nodes_[e.node];
      if (cur.layer == m) {
        std::vector<int> path;
        for (int k = e.node; k >= 0; k = nodes_[k].parent) path.push_back(k);
        std::reverse(path.begin(), path.end());
        return path;
      }
      for (const Move& mv : moves_) {
        const int t = neighbour(cur.state, mv);
        if (t < 0 || !free(t)) continue;
        const Vec2 p = xy_of(t);
        const int layer = advance(cur.layer, p);
        const std::uint64_t key = static_cast<std::uint64_t>(layer) * n + t;
        const double g = cur.g + move_cost(mv, roomy(t));
        int k = index.find(key);
        if (k >= 0 && (nodes_[k].closed || g >= nodes_[k].g)) continue;
        if (!edge_free(cur.state, t, mv.db)) continue;
        if (k < 0) {
          k = static_cast<int>(nodes_.size());
          nodes_.push_back({g, e.node, t, layer, false});
          index.insert(key, k);
        } else {
          nodes_[k].g = g;
          nodes_[k].parent = e.node;
        }
        open.push({g + heuristic(p, layer), g, k});
      }
    }
    return {};
  }

  std::vector<double> rest_;
  std::vector<Node> nodes_;
};

}  // namespace

/// The grid of a RouteField with every state's flags filled and the cost-to-go of each leg.
class RouteField::Impl : public RouteGrid {
 public:
  Impl(const std::vector<Box>& boxes, const SystemGeometry& g, const SE2& anchor, const std::vector<Vec2>& waypoints,
       const RouteOptions& o)
      : RouteGrid(boxes, g, anchor, waypoints, o) {
    if (too_big_) return;
    for (int s = 0; s < n_states_; ++s)
      if (free(s)) {
        safe(s);
        roomy(s);
      }
    set_waypoint_reach([this](int s) { return known_free(s); });  // an unreachable waypoint leaves its field empty
    const int m = static_cast<int>(waypoints_.size());
    fields_.resize(static_cast<std::size_t>(m));
    for (int k = m - 1; k >= 0; --k) fields_[static_cast<std::size_t>(k)] = cost_to_go(k);
    Scratch scratch;
    bool on_grid = false;
    reachable_ = join(anchor_, fields_.front(), on_grid, scratch) >= 0;  // from a joined state the descent ends
  }

  bool reachable() const { return reachable_; }

  Route route_from(const SE2& object, int first) const {
    const int m = static_cast<int>(waypoints_.size());
    if (!(std::isfinite(object.x) && std::isfinite(object.y) && std::isfinite(object.yaw)))
      throw UserError(
          fmt::format("RouteField::route_from: object ({}, {}, {}) must be finite", object.x, object.y, object.yaw));
    if (first < 0 || first >= m)
      throw UserError(fmt::format("RouteField::route_from: first {} must be in [0, {})", first, m));
    if (too_big_) return {};
    Scratch scratch;
    bool on_grid = false;
    const int s0 = join(object, fields_[static_cast<std::size_t>(first)], on_grid, scratch);
    if (s0 < 0) return {};
    // Descent: each step lowers the current leg's cost-to-go (a plateau of turns in place, which only a zero or
    // float-negligible yaw weight makes, is crossed by its shortest turn), so it ends; a state that reaches the
    // leg's waypoint switches to the next leg's field, which there holds the same cost.
    std::vector<int> states{s0}, layers;
    int leg = advance(first, xy_of(s0));
    layers.push_back(leg - first);
    int previous = -1;
    double cost = 0.0;
    std::vector<Step> steps;
    const std::size_t max_states = static_cast<std::size_t>(n_states_) * static_cast<std::size_t>(m - first) + 1;
    while (leg < m) {
      TANDEM_CHECK(states.size() <= max_states, "the descent of a route field does not end");
      const std::vector<float>& f = fields_[static_cast<std::size_t>(leg)];
      const int s = states.back();
      const int mv = descend(s, f, previous, steps, scratch);
      if (mv < 0) {
        const std::vector<int> turn = turn_to_descent(s, f, steps, scratch);
        TANDEM_CHECK(!turn.empty(), "a state of finite cost-to-go has no descent");
        for (const int t : turn) {
          cost += (known_roomy(t) ? 1.0 : 1.0 + o_.tight_weight) * o_.yaw_weight * dyaw_;
          states.push_back(t);
          layers.push_back(leg - first);  // the same cell: no waypoint is passed
        }
        previous = -1;
        continue;
      }
      const int t = neighbour(s, moves_[static_cast<std::size_t>(mv)]);
      cost += move_cost(moves_[static_cast<std::size_t>(mv)], known_roomy(t));
      states.push_back(t);
      leg = advance(leg, xy_of(t));
      layers.push_back(leg - first);
      previous = mv;
    }
    std::vector<SE2> dense;
    std::vector<int> pins;
    build_dense(object, on_grid, states, layers, m - first, dense, pins);
    return finish(std::span<const Vec2>(waypoints_).subspan(static_cast<std::size_t>(first)), std::move(dense), pins,
                  cost, static_cast<long>(states.size()), scratch);
  }

 private:
  /// A candidate step of the descent: its value (move cost + cost-to-go there) and move index.
  struct Step {
    double value;
    int move;
  };

  /// The exact cost-to-go of leg k from every state (backward Dijkstra over the reversed moves, which cost the
  /// same): to reach waypoint k and then, from the state that does, the rest (fields_[k + 1], already computed).
  /// A state that reaches waypoint k keeps the next leg's cost.
  std::vector<float> cost_to_go(int k) const {
    const int m = static_cast<int>(waypoints_.size());
    std::vector<double> dist(static_cast<std::size_t>(n_states_), std::numeric_limits<double>::infinity());
    using Open = std::pair<double, int>;
    std::priority_queue<Open, std::vector<Open>, std::greater<>> open;
    any_state_near(k, [&](int s) {
      const double rest = k + 1 < m ? fields_[static_cast<std::size_t>(k) + 1][static_cast<std::size_t>(s)] : 0.0;
      if (known_free(s) && std::isfinite(rest)) {
        dist[static_cast<std::size_t>(s)] = rest;
        open.push({rest, s});
      }
      return false;
    });
    Scratch scratch;
    while (!open.empty()) {
      const auto [d, u] = open.top();
      open.pop();
      if (d > dist[static_cast<std::size_t>(u)]) continue;
      for (const Move& mv : moves_) {
        const int s = neighbour(u, mv, -1);  // s --mv--> u
        if (s < 0 || !known_free(s)) continue;
        const double c = d + move_cost(mv, known_roomy(u));
        if (c >= dist[static_cast<std::size_t>(s)] || reaches(s, k)) continue;
        if (!move_free(s, u, mv.db, known_safe(s) && known_safe(u), scratch)) continue;  // plan_route's forward check
        dist[static_cast<std::size_t>(s)] = c;
        open.push({c, s});
      }
    }
    std::vector<float> field(dist.size());
    for (std::size_t s = 0; s < dist.size(); ++s)
      field[s] = std::isfinite(dist[s]) ? static_cast<float>(dist[s]) : kNoRoute;
    return field;
  }

  /// The grid state the object joins for a route along field f (see route_from), or -1; `on_grid` when the object
  /// is on that state's pose.
  int join(const SE2& object, const std::vector<float>& f, bool& on_grid, Scratch& scratch) const {
    const auto joinable = [&](int s) {
      SE2 q = pose_of(s);
      q.yaw = object.yaw + wrap_half_turn(q.yaw - object.yaw);
      return segment_free(object, q, nominal_, true, scratch);
    };
    const auto chosen = [&](int s) {
      on_grid = (xy_of(s) - object.position()).norm() <= kOnGridTolerance * o_.cell &&
                std::abs(wrap_half_turn(grid_yaw(s % nb_) - object.yaw)) <= kOnGridTolerance;
      return s;
    };
    const double fx = std::round((object.x - x0_) / o_.cell), fy = std::round((object.y - y0_) / o_.cell);
    const int b = nearest_bin(object.yaw);
    if (fx >= 0.0 && fy >= 0.0 && fx <= nx_ - 1 && fy <= ny_ - 1) {
      const int s = state_of(static_cast<int>(fx), static_cast<int>(fy), b);
      if (f[static_cast<std::size_t>(s)] < kNoRoute && joinable(s)) return chosen(s);
    }
    const int r = o_.start_search_cells;
    if (fx < -r || fy < -r || fx > nx_ - 1 + r || fy > ny_ - 1 + r) return -1;
    struct Candidate {
      double d;
      int s;
    };
    std::vector<Candidate> candidates;
    const int cx = static_cast<int>(fx), cy = static_cast<int>(fy);
    for (int iy = std::max(0, cy - r); iy <= std::min(ny_ - 1, cy + r); ++iy)
      for (int ix = std::max(0, cx - r); ix <= std::min(nx_ - 1, cx + r); ++ix)
        for (int c = 0; c < nb_; ++c) {
          const int s = state_of(ix, iy, c);
          const float cost = f[static_cast<std::size_t>(s)];
          if (!(cost < kNoRoute)) continue;
          const double join_length = (xy_of(s) - object.position()).norm() +
                                     o_.yaw_weight * std::abs(wrap_half_turn(grid_yaw(c) - object.yaw));
          candidates.push_back({join_length + cost, s});
        }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& a, const Candidate& b) { return a.d < b.d; });
    for (const Candidate& c : candidates)
      if (joinable(c.s)) return chosen(c.s);
    return -1;
  }

  /// The move of the descent from s along field f: of the free moves that lower f, the one of least value (move
  /// cost + f there), ties broken as below; -1 when no free move lowers f.
  int descend(int s, const std::vector<float>& f, int previous, std::vector<Step>& steps, Scratch& scratch) const {
    const float here = f[static_cast<std::size_t>(s)];
    steps.clear();
    for (std::size_t i = 0; i < moves_.size(); ++i) {
      const int t = neighbour(s, moves_[i]);
      if (t < 0) continue;
      const float there = f[static_cast<std::size_t>(t)];
      if (there < here) steps.push_back({move_cost(moves_[i], known_roomy(t)) + there, static_cast<int>(i)});
    }
    std::sort(steps.begin(), steps.end(), [](const Step& a, const Step& b) {
      return a.value < b.value || (a.value == b.value && a.move < b.move);
    });
    const auto free_step = [&](const Step& st) {
      const Move& mv = moves_[static_cast<std::size_t>(st.move)];
      const int t = neighbour(s, mv);
      return move_free(s, t, mv.db, known_safe(s) && known_safe(t), scratch);
    };
    const auto best = std::find_if(steps.begin(), steps.end(), free_step);
    if (best == steps.end()) return -1;
    // Of the ties, the longest move (the most cost-to-go done in one step, like plan_route's A*, which prefers the
    // deeper of two equal nodes), then the previous move: fewer, straighter grid steps.
    const double tie = kTieEpsilons * std::numeric_limits<float>::epsilon() * std::max(1.0, best->value);
    int chosen = best->move;
    for (auto it = best + 1; it != steps.end() && it->value <= best->value + tie; ++it) {
      const double cost = moves_[static_cast<std::size_t>(it->move)].cost;
      const double chosen_cost = moves_[static_cast<std::size_t>(chosen)].cost;
      if ((cost > chosen_cost || (cost == chosen_cost && it->move == previous)) && free_step(*it)) chosen = it->move;
    }
    return chosen;
  }

  /// The shortest turn in place (free moves through states of the same cost) from s, where no move lowers f, to a
  /// state where one does: the states after s; empty when there is none.
  std::vector<int> turn_to_descent(int s, const std::vector<float>& f, std::vector<Step>& steps,
                                   Scratch& scratch) const {
    const float here = f[static_cast<std::size_t>(s)];
    const int cell = s / nb_;
    std::vector<int> parent(static_cast<std::size_t>(nb_), -2);  // per bin of the cell: the bin before, -2: unseen
    parent[static_cast<std::size_t>(s % nb_)] = -1;
    std::queue<int> open;
    open.push(s);
    while (!open.empty()) {
      const int u = open.front();
      open.pop();
      if (u != s && descend(u, f, -1, steps, scratch) >= 0) {
        std::vector<int> turn;
        for (int b = u % nb_; parent[static_cast<std::size_t>(b)] >= 0; b = parent[static_cast<std::size_t>(b)])
          turn.push_back(cell * nb_ + b);
        std::reverse(turn.begin(), turn.end());
        return turn;
      }
      for (const Move& mv : moves_) {
        if (mv.dx != 0 || mv.dy != 0) continue;
        const int t = neighbour(u, mv);
        if (parent[static_cast<std::size_t>(t % nb_)] != -2 || f[static_cast<std::size_t>(t)] != here) continue;
        if (!move_free(u, t, mv.db, known_safe(u) && known_safe(t), scratch)) continue;
        parent[static_cast<std::size_t>(t % nb_)] = u % nb_;
        open.push(t);
      }
    }
    return {};
  }

  std::vector<std::vector<float>> fields_;  ///< per leg, per state: the cost-to-go (kNoRoute: none)
  bool reachable_ = false;
};

Route plan_route(const std::vector<Box>& boxes, const SystemGeometry& g, const SE2& start,
                 const std::vector<Vec2>& waypoints, const RouteOptions& o) {
  check_inputs("plan_route", start, waypoints, o);
  return RoutePlanner(boxes, g, start, waypoints, o).plan();
}

double shortest_route_length(const std::vector<Box>& boxes, const SystemGeometry& g, const SE2& start,
                             const std::vector<Vec2>& waypoints, const RouteOptions& o) {
  RouteOptions shortest = o;
  shortest.tight_weight = 0.0;
  const Route r = plan_route(boxes, g, start, waypoints, shortest);
  return r.found ? r.length : std::numeric_limits<double>::quiet_NaN();
}

RouteField::RouteField(const std::vector<Box>& boxes, const SystemGeometry& g, const SE2& anchor,
                       const std::vector<Vec2>& waypoints, const RouteOptions& o) {
  check_inputs("RouteField", anchor, waypoints, o);
  impl_ = std::make_unique<const Impl>(boxes, g, anchor, waypoints, o);
}

RouteField::~RouteField() = default;
RouteField::RouteField(RouteField&&) noexcept = default;
RouteField& RouteField::operator=(RouteField&&) noexcept = default;

Route RouteField::route_from(const SE2& object, int first) const {
  TANDEM_CHECK(impl_ != nullptr, "route_from on a moved-from RouteField");
  return impl_->route_from(object, first);
}

bool RouteField::reachable() const {
  TANDEM_CHECK(impl_ != nullptr, "reachable on a moved-from RouteField");
  return impl_->reachable();
}

}  // namespace tandem
