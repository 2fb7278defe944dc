#include "terrain/terrain.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

#include "core/error.h"

namespace tandem {

namespace {

/// Slack [cells] when a length is turned into a cell count, so that 10 m / 0.1 m gives 100 cells and not 101
/// through floating-point round-off.
constexpr double kCellCountSlack = 1e-9;

/// Box draws per raster cell of a sub-terrain after which the generator gives up on reaching the target.
/// Never reached for D_max <= 0.6 (a new box can always cover a free cell); it only bounds the loop.
constexpr int kBoxDrawsPerCell = 100;

int cell_count(double length, double resolution) {
  return std::max(1, static_cast<int>(std::ceil(length / resolution - kCellCountSlack)));
}

/// Inclusive index range [lo, hi] of cells along one axis whose centres x0 + (i + 0.5) r lie in [a, b],
/// clamped to [0, n - 1]; empty when lo > hi.
void centre_range(double a, double b, double x0, double r, int n, int& lo, int& hi) {
  lo = std::max(0, static_cast<int>(std::ceil((a - x0) / r - 0.5)));
  hi = std::min(n - 1, static_cast<int>(std::floor((b - x0) / r - 0.5)));
}

/// One Felzenszwalb-Huttenlocher pass: d[q] = min_p (q - p)^2 + f[p] over the finite samples of f.
/// Infinite samples (no obstacle seen yet) are left out of the lower envelope; an all-infinite f gives an
/// all-infinite d. `v` and `z` are scratch buffers of at least n and n + 1 entries.
void edt_1d(const double* f, double* d, int n, int* v, double* z) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (!std::isfinite(f[q])) continue;
    if (k < 0) {
      k = 0;
      v[0] = q;
      z[0] = -kInf;
      z[1] = kInf;
      continue;
    }
    const auto intersect = [&](int p) {
      return ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
    };
    double s = intersect(v[k]);
    while (s <= z[k]) s = intersect(v[--k]);  // z[0] = -inf stops the walk at k = 0
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  if (k < 0) {
    std::fill(d, d + n, kInf);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = q - v[j];
    d[q] = dq * dq + f[v[j]];
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// Box

bool Box::contains(const Vec2& p) const {
  const Vec2 local = rotate(p - Vec2(x, y), -yaw);
  return std::abs(local.x()) <= 0.5 * size_x && std::abs(local.y()) <= 0.5 * size_y;
}

Vec2 Box::at(double u, double v) const { return Vec2(x, y) + rotate({u * size_x, v * size_y}, yaw); }

double Box::distance(const Vec2& p) const {
  const Vec2 local = rotate(p - Vec2(x, y), -yaw);
  const double dx = std::max(std::abs(local.x()) - 0.5 * size_x, 0.0);
  const double dy = std::max(std::abs(local.y()) - 0.5 * size_y, 0.0);
  return std::hypot(dx, dy);
}

// ---------------------------------------------------------------------------------------------------------
// HeightGrid

HeightGrid::HeightGrid(const Rect& bounds, double resolution) : bounds_(bounds), res_(resolution) {
  TANDEM_CHECK(resolution > 0.0, "grid resolution must be positive");
  TANDEM_CHECK(bounds.width() > 0.0 && bounds.height() > 0.0, "grid bounds must have positive area");
  nx_ = cell_count(bounds.width(), resolution);
  ny_ = cell_count(bounds.height(), resolution);
  h_.assign(static_cast<std::size_t>(nx_) * ny_, 0.0f);
}

void HeightGrid::rasterize(const std::vector<Box>& boxes) {
  for (const Box& b : boxes) {
    const double c = std::abs(std::cos(b.yaw)), s = std::abs(std::sin(b.yaw));
    const double ex = 0.5 * (c * b.size_x + s * b.size_y), ey = 0.5 * (s * b.size_x + c * b.size_y);
    int ix0, ix1, iy0, iy1;
    centre_range(b.x - ex, b.x + ex, bounds_.min_x, res_, nx_, ix0, ix1);
    centre_range(b.y - ey, b.y + ey, bounds_.min_y, res_, ny_, iy0, iy1);
    const float hb = static_cast<float>(b.height);
    for (int iy = iy0; iy <= iy1; ++iy) {
      const double cy = bounds_.min_y + (iy + 0.5) * res_;
      for (int ix = ix0; ix <= ix1; ++ix) {
        const double cx = bounds_.min_x + (ix + 0.5) * res_;
        if (!b.contains({cx, cy})) continue;
        float& h = h_[static_cast<std::size_t>(iy) * nx_ + ix];
        h = std::max(h, hb);
      }
    }
  }
}

float HeightGrid::sample(double x, double y) const {
  const double u = std::floor((x - bounds_.min_x) / res_), v = std::floor((y - bounds_.min_y) / res_);
  if (!(u >= 0.0 && u < nx_ && v >= 0.0 && v < ny_)) return 0.0f;
  return at(static_cast<int>(u), static_cast<int>(v));
}

double HeightGrid::occupancy(const Rect& r, float threshold) const {
  int ix0, ix1, iy0, iy1;
  centre_range(r.min_x, r.max_x, bounds_.min_x, res_, nx_, ix0, ix1);
  centre_range(r.min_y, r.max_y, bounds_.min_y, res_, ny_, iy0, iy1);
  if (ix0 > ix1 || iy0 > iy1) return 0.0;
  std::size_t occupied = 0;
  for (int iy = iy0; iy <= iy1; ++iy)
    for (int ix = ix0; ix <= ix1; ++ix) occupied += at(ix, iy) > threshold ? 1 : 0;
  return static_cast<double>(occupied) / (static_cast<double>(ix1 - ix0 + 1) * (iy1 - iy0 + 1));
}

// ---------------------------------------------------------------------------------------------------------
// DistanceField

DistanceField::DistanceField(const HeightGrid& grid, float threshold)
    : bounds_(grid.bounds()), res_(grid.resolution()), nx_(grid.nx()), ny_(grid.ny()) {
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
  d_.assign(cells, 0.0f);
  if (cells == 0) return;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> d2(cells);
  bool any_occupied = false;
  for (int iy = 0; iy < ny_; ++iy)
    for (int ix = 0; ix < nx_; ++ix) {
      const bool occ = grid.at(ix, iy) > threshold;
      any_occupied = any_occupied || occ;
      d2[static_cast<std::size_t>(iy) * nx_ + ix] = occ ? 0.0 : kInf;
    }
  if (!any_occupied) {
    std::fill(d_.begin(), d_.end(), static_cast<float>(kNoObstacleDistance));
    return;
  }
  const int n = std::max(nx_, ny_);
  std::vector<double> f(n), out(n), z(n + 1);
  std::vector<int> v(n);
  for (int iy = 0; iy < ny_; ++iy) {  // rows: along x
    double* row = d2.data() + static_cast<std::size_t>(iy) * nx_;
    std::copy(row, row + nx_, f.begin());
    edt_1d(f.data(), row, nx_, v.data(), z.data());
  }
  for (int ix = 0; ix < nx_; ++ix) {  // columns: along y
    for (int iy = 0; iy < ny_; ++iy) f[iy] = d2[static_cast<std::size_t>(iy) * nx_ + ix];
    edt_1d(f.data(), out.data(), ny_, v.data(), z.data());
    for (int iy = 0; iy < ny_; ++iy)
      d_[static_cast<std::size_t>(iy) * nx_ + ix] = static_cast<float>(std::sqrt(out[iy]) * res_);
  }
}

double DistanceField::query(double x, double y) const {
  if (d_.empty()) return kNoObstacleDistance;
  const double gx1 = bounds_.min_x + nx_ * res_, gy1 = bounds_.min_y + ny_ * res_;
  const double cx = std::clamp(x, bounds_.min_x, gx1), cy = std::clamp(y, bounds_.min_y, gy1);
  const double outside = std::hypot(x - cx, y - cy);
  const double u = std::clamp((cx - bounds_.min_x) / res_ - 0.5, 0.0, nx_ - 1.0);
  const double v = std::clamp((cy - bounds_.min_y) / res_ - 0.5, 0.0, ny_ - 1.0);
  const int i0 = std::min(static_cast<int>(u), nx_ - 1), j0 = std::min(static_cast<int>(v), ny_ - 1);
  const int i1 = std::min(i0 + 1, nx_ - 1), j1 = std::min(j0 + 1, ny_ - 1);
  const double tu = u - i0, tv = v - j0;
  auto cell = [&](int i, int j) { return static_cast<double>(d_[static_cast<std::size_t>(j) * nx_ + i]); };
  const double lo = (1.0 - tu) * cell(i0, j0) + tu * cell(i1, j0);
  const double hi = (1.0 - tu) * cell(i0, j1) + tu * cell(i1, j1);
  return (1.0 - tv) * lo + tv * hi + outside;
}

double DistanceField::max_value() const {
  return d_.empty() ? 0.0 : static_cast<double>(*std::max_element(d_.begin(), d_.end()));
}

// ---------------------------------------------------------------------------------------------------------
// Terrain

Terrain make_terrain(std::vector<Box> boxes, const Rect& bounds, double resolution) {
  Terrain t;
  t.boxes = std::move(boxes);
  t.bounds = bounds;
  t.height = HeightGrid(bounds, resolution);
  t.height.rasterize(t.boxes);
  t.distance = DistanceField(t.height);
  return t;
}

Terrain make_terrain(std::vector<Box> boxes, const Rect& bounds, double resolution, std::vector<Slab> relief,
                     double relief_max_step) {
  Terrain t = make_terrain(std::move(boxes), bounds, resolution);
  if (relief.empty()) return t;
  t.relief = std::move(relief);
  t.ground = HeightGrid(bounds, resolution);
  rasterize_relief(t.relief, t.ground);
  t.obstacles = t.height;  // the boxes, plus the relief's cliffs
  mark_cliffs(t.ground, relief_max_step, t.obstacles);
  t.distance = DistanceField(t.obstacles);
  return t;
}

double point_segment_distance(const Vec2& x, const Vec2& p, const Vec2& q) {
  const Vec2 d = q - p;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((x - p).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (p + t * d - x).norm();
}

bool segments_intersect(const Vec2& p1, const Vec2& p2, const Vec2& q1, const Vec2& q2) {
  // z of (b - a) x (c - a): the side of c relative to the line a-b.
  const auto orient = [](const Vec2& a, const Vec2& b, const Vec2& c) {
    return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  };
  const double d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2);
  const double d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

double narrowest_crossed_gap(const std::vector<Vec2>& polyline, const std::vector<Passage>& passages) {
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t w = 1; w < polyline.size(); ++w)
    for (const Passage& p : passages)
      if (p.gap < gap && segments_intersect(polyline[w - 1], polyline[w], p.a, p.b)) gap = p.gap;
  return gap;
}

double CurriculumTerrain::passage_gap(int level) const {
  for (const Passage& p : passages)
    if (p.level == level && !p.elbow && !p.narrow && !p.relief && !p.bay) return p.gap;
  return 0.0;
}

int CurriculumTerrain::bays() const {
  return static_cast<int>(std::count_if(passages.begin(), passages.end(), [](const Passage& p) { return p.bay; }));
}

int CurriculumTerrain::level_at(const Vec2& p) const {
  TANDEM_CHECK(levels > 0 && sub_size > 0.0, "curriculum terrain is empty");
  const double l = std::floor((p.x() - border) / sub_size);
  return static_cast<int>(std::clamp(l, 0.0, static_cast<double>(levels - 1)));
}

Rect CurriculumTerrain::sub_terrain(int level, int row) const {
  TANDEM_CHECK(level >= 0 && level < levels, "level out of range");
  TANDEM_CHECK(row >= 0 && row < rows, "row out of range");
  const double x0 = border + level * sub_size, y0 = border + row * sub_size;
  return {x0, y0, x0 + sub_size, y0 + sub_size};
}

namespace {

/// Draw attempts for a gate orientation that keeps both boxes inside their sub-terrain, and for a lane that
/// stays inside the terrain; a gate (lane) that finds none is left out.
constexpr int kGateAttempts = 32;
constexpr int kLaneAttempts = 16;
/// Lanes keep this far inside the terrain's bounds [m].
constexpr double kLaneMargin = 1.0;

/// True when every point of `lane` keeps kLaneMargin inside the terrain's `bounds`.
bool lane_inside(const std::vector<Vec2>& lane, const Rect& bounds) {
  const Rect inner{bounds.min_x + kLaneMargin, bounds.min_y + kLaneMargin, bounds.max_x - kLaneMargin,
                   bounds.max_y - kLaneMargin};
  return std::all_of(lane.begin(), lane.end(), [&](const Vec2& q) { return inner.contains(q); });
}

/// Draws a lane with `draw` up to kLaneAttempts times and keeps the first that lies inside `bounds` in `lanes`;
/// none when every draw leaves them.
template <class Draw>
void add_lane_inside(const Rect& bounds, std::vector<std::vector<Vec2>>& lanes, Draw draw) {
  for (int attempt = 0; attempt < kLaneAttempts; ++attempt) {
    std::vector<Vec2> lane = draw();
    if (lane_inside(lane, bounds)) {
      lanes.push_back(std::move(lane));
      return;
    }
  }
}

/// A lane's last leg, as passages.turn_prob draws it: a point passages.exit on from `exit` along `dir` turned by
/// passages.turn_deg to a random side, appended to `lane`; nothing otherwise.
void maybe_turn(const PassageConfig& pc, const Vec2& exit, const Vec2& dir, std::mt19937_64& rng,
                std::vector<Vec2>& lane) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  if (unit(rng) >= pc.turn_prob) return;
  const double turn_deg = uniform(pc.turn_deg[0], pc.turn_deg[1]);
  const double side = unit(rng) < 0.5 ? -1.0 : 1.0;
  lane.push_back(exit + rotate(dir, turn_deg * std::numbers::pi / 180.0 * side) * uniform(pc.exit[0], pc.exit[1]));
}

/// Where `level` stands between `first` (0) and the last of `levels` levels (1); 1 when no level lies beyond first.
double level_fraction(int level, int first, int levels) {
  return levels - 1 > first ? static_cast<double>(level - first) / (levels - 1 - first) : 1.0;
}

bool box_inside(const Box& b, const Rect& r) {
  const auto c = b.corners();
  return std::all_of(c.begin(), c.end(), [&](const Vec2& p) { return r.contains(p); });
}

/// The two facing boxes of a gate centred at `c` with its line along angle `theta`, opening `gap`, and the
/// opening's passage (no lanes yet).
std::pair<std::array<Box, 2>, Passage> gate_at(const TerrainConfig& cfg, const Vec2& c, double theta, double gap,
                                               int level, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const PassageConfig& pc = cfg.passages;
  const Vec2 t{std::cos(theta), std::sin(theta)};
  const double la = uniform(pc.wall_length[0], pc.wall_length[1]), lb = uniform(pc.wall_length[0], pc.wall_length[1]);
  const Vec2 pa = c + t * (0.5 * gap + 0.5 * la), pb = c - t * (0.5 * gap + 0.5 * lb);
  const Box A{pa.x(), pa.y(), la, uniform(cfg.s_min, cfg.s_max), cfg.H_obs, theta};
  const Box B{pb.x(), pb.y(), lb, uniform(cfg.s_min, cfg.s_max), cfg.H_obs, theta};
  Passage p;
  p.a = c + 0.5 * gap * t;
  p.b = c - 0.5 * gap * t;
  p.gap = gap;
  p.level = level;
  return {{A, B}, p};
}

/// A gate in sub-terrain `sub` of gap `gap` (its boxes appended to `boxes`) and its lanes, or nothing. With
/// probability chain_prob (from chain_first_level on) a second gate of the same gap stands chain_spacing behind
/// the first, its opening shifted by chain_offset along the line and the line turned within chain_turn_deg; the
/// lanes then pass both openings (both centres are waypoints) and the second passage holds no lanes of its own.
/// A `narrow` gate's lanes come within narrow_approach_angle_deg of its normal, the others' within approach_angle_deg.
std::vector<Passage> make_gate(const TerrainConfig& cfg, const Rect& sub, const Rect& bounds, double gap, bool narrow,
                               int level, std::mt19937_64& rng, std::vector<Box>& boxes) {
  const PassageConfig& pc = cfg.passages;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const auto sign = [&]() { return unit(rng) < 0.5 ? -1.0 : 1.0; };
  const Vec2 centre{0.5 * (sub.min_x + sub.max_x), 0.5 * (sub.min_y + sub.max_y)};
  // No draw without chains, so that the paper's and ours' terrains stay what they were.
  const bool chain = pc.chain_prob > 0.0 && level >= pc.chain_first_level && unit(rng) < pc.chain_prob;
  for (int attempt = 0; attempt < kGateAttempts; ++attempt) {
    const Vec2 jitter(uniform(-pc.centre_jitter, pc.centre_jitter), uniform(-pc.centre_jitter, pc.centre_jitter));
    const double theta = uniform(0.0, std::numbers::pi);
    const Vec2 n{-std::sin(theta), std::cos(theta)};
    // A chain's first gate sits half the spacing back from the centre, so that both fit the sub-terrain.
    const double spacing = chain ? uniform(pc.chain_spacing[0], pc.chain_spacing[1]) : 0.0;
    const Vec2 c = centre + jitter - 0.5 * spacing * n;
    auto [first, p] = gate_at(cfg, c, theta, gap, level, rng);
    if (!box_inside(first[0], sub) || !box_inside(first[1], sub)) continue;
    std::vector<Passage> out;
    std::vector<Box> gate_boxes(first.begin(), first.end());
    // Gate centres in order along +n, and the lane direction leaving the last one.
    std::vector<Vec2> centres = {c};
    Vec2 n_last = n;
    if (chain) {
      const double theta2 = theta + sign() * uniform(0.0, pc.chain_turn_deg) * std::numbers::pi / 180.0;
      const Vec2 t{std::cos(theta), std::sin(theta)};
      const Vec2 c2 = c + spacing * n + sign() * uniform(pc.chain_offset[0], pc.chain_offset[1]) * t;
      auto [second, p2] = gate_at(cfg, c2, theta2, gap, level, rng);
      if (!box_inside(second[0], sub) || !box_inside(second[1], sub)) continue;
      gate_boxes.insert(gate_boxes.end(), second.begin(), second.end());
      centres.push_back(c2);
      n_last = {-std::sin(theta2), std::cos(theta2)};
      out.push_back(p);
      out.push_back(p2);
    } else {
      out.push_back(p);
    }
    const double max_angle = (narrow ? pc.narrow_approach_angle_deg : pc.approach_angle_deg) * std::numbers::pi / 180.0;
    for (int k = 0; k < pc.lanes_per_gate; ++k) {
      const bool forward = k % 2 == 0;  // both directions through the gate
      // Entry and exit gate centres and the normals the lane follows there (into and out of the chain).
      const Vec2 entry = forward ? centres.front() : centres.back();
      const Vec2 leave = forward ? centres.back() : centres.front();
      const Vec2 n_in = forward ? n : Vec2(-n_last);
      const Vec2 n_out = forward ? n_last : Vec2(-n);
      add_lane_inside(bounds, out.front().lanes, [&] {
        const Vec2 dir_in = rotate(n_in, uniform(-max_angle, max_angle));
        const Vec2 dir_out = chain ? rotate(n_out, uniform(-max_angle, max_angle)) : dir_in;
        const Vec2 across{-dir_in.y(), dir_in.x()};
        std::vector<Vec2> lane;
        lane.push_back(entry - dir_in * uniform(pc.approach[0], pc.approach[1]) +
                       across * uniform(-pc.lateral_offset, pc.lateral_offset));
        if (chain) {
          lane.push_back(entry);
          lane.push_back(leave);
        } else if (unit(rng) < pc.gate_waypoint_prob) {
          lane.push_back(entry);
        }
        const Vec2 exit = leave + dir_out * uniform(pc.exit[0], pc.exit[1]);
        lane.push_back(exit);
        maybe_turn(pc, exit, dir_out, rng, lane);
        return lane;
      });
    }
    boxes.insert(boxes.end(), gate_boxes.begin(), gate_boxes.end());
    return out;
  }
  return {};
}

/// A box of footprint [u0, u1] x [v0, v1] in the frame at `c` with axes `u`, `v` (v = u turned +-90 deg).
Box box_in_frame(const Vec2& c, const Vec2& u, const Vec2& v, double u0, double u1, double v0, double v1,
                 double height) {
  const Vec2 centre = c + u * (0.5 * (u0 + u1)) + v * (0.5 * (v0 + v1));
  return {centre.x(), centre.y(), u1 - u0, v1 - v0, height, std::atan2(u.y(), u.x())};
}

/// An L corridor in sub-terrain `sub` (its four walls appended to `boxes`) and its lanes, or nothing. In the
/// frame of the bend point C, the corridor comes in along u and leaves along v (u turned 90 deg to a random
/// side); its centre lines are C - u [0, leg_in] and C + v [0, leg_out], half width h. Walls of thickness t:
/// outer along u at v in [-h - t, -h] up to u = h + t and along v at u in [h, h + t]; inner along u at
/// v in [h, h + t] up to u = -h and along v at u in [-h - t, -h] from v = h. Lanes start in one leg, have the bend
/// point as a waypoint (as a corridor's route has its corner) and end in the other leg or past its mouth. The
/// passage is the bend's diagonal from the inner to the outer corner, of gap 2h.
std::vector<Passage> make_elbow(const TerrainConfig& cfg, const Rect& sub, const Rect& bounds, int level,
                                std::mt19937_64& rng, std::vector<Box>& boxes) {
  const PassageConfig& pc = cfg.passages;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const Vec2 centre{0.5 * (sub.min_x + sub.max_x), 0.5 * (sub.min_y + sub.max_y)};
  for (int attempt = 0; attempt < kGateAttempts; ++attempt) {
    const double h = 0.5 * uniform(pc.elbow_width[0], pc.elbow_width[1]);
    const double t = uniform(cfg.s_min, cfg.s_max);
    const double leg_in = uniform(pc.elbow_leg[0], pc.elbow_leg[1]),
                 leg_out = uniform(pc.elbow_leg[0], pc.elbow_leg[1]);
    const double theta = uniform(-std::numbers::pi, std::numbers::pi);
    const Vec2 u{std::cos(theta), std::sin(theta)};
    const Vec2 v = unit(rng) < 0.5 ? Vec2(-u.y(), u.x()) : Vec2(u.y(), -u.x());
    // The walls' bounding box [-leg_in, h + t] x [-h - t, leg_out] centred on the sub-terrain, then jittered.
    const Vec2 jitter(uniform(-pc.centre_jitter, pc.centre_jitter), uniform(-pc.centre_jitter, pc.centre_jitter));
    const Vec2 c = centre + jitter - u * (0.5 * (h + t - leg_in)) - v * (0.5 * (leg_out - h - t));
    const std::array<Box, 4> walls = {
        box_in_frame(c, u, v, -leg_in, h + t, -h - t, -h, cfg.H_obs),  // outer, along the incoming leg
        box_in_frame(c, u, v, h, h + t, -h, leg_out, cfg.H_obs),       // outer, along the outgoing leg
        box_in_frame(c, u, v, -leg_in, -h, h, h + t, cfg.H_obs),       // inner, along the incoming leg
        box_in_frame(c, u, v, -h - t, -h, h + t, leg_out, cfg.H_obs),  // inner, along the outgoing leg
    };
    if (!std::all_of(walls.begin(), walls.end(), [&](const Box& b) { return box_inside(b, sub); })) continue;
    Passage p;
    p.a = c - u * h + v * h;
    p.b = c + u * h - v * h;
    p.gap = 2.0 * h;
    p.level = level;
    p.elbow = true;
    for (int k = 0; k < pc.lanes_per_gate; ++k) {
      const bool forward = k % 2 == 0;  // both ways round the bend
      const Vec2 in = forward ? Vec2(-u) : v, out = forward ? v : Vec2(-u);
      const double len_in = forward ? leg_in : leg_out, len_out = forward ? leg_out : leg_in;
      add_lane_inside(bounds, p.lanes, [&] {
        // Starts at least elbow_start_min into the leg (the system fits there), ends anywhere from that far
        // into the other leg to an exit length past its mouth.
        const double a = uniform(std::min(pc.elbow_start_min, len_in), len_in);
        const double b = uniform(std::min(pc.elbow_start_min, len_out), len_out + pc.exit[1]);
        const Vec2 across = rotate(in, 0.5 * std::numbers::pi);
        return std::vector<Vec2>{c + in * a + across * uniform(-pc.elbow_lateral_offset, pc.elbow_lateral_offset), c,
                                 c + out * b};
      });
    }
    boxes.insert(boxes.end(), walls.begin(), walls.end());
    return {p};
  }
  return {};
}

/// A bay in sub-terrain `sub` (its three walls appended to `boxes`) and its lanes, or nothing. In the frame of
/// the mouth's centre M, u points into the bay and v across it: side walls of thickness t at |v| in [w/2, w/2 + t]
/// for u in [0, d], the back wall at u in [d, d + t] across both. Every lane comes in: it starts bay_approach
/// before the mouth, within approach_angle_deg of u and lateral_offset off the axis, and ends at the goal
/// M + u (d - bay_goal_depth). The passage is the mouth, of gap w.
std::vector<Passage> make_bay(const TerrainConfig& cfg, const Rect& sub, const Rect& bounds, int level,
                              std::mt19937_64& rng, std::vector<Box>& boxes) {
  const PassageConfig& pc = cfg.passages;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const Vec2 centre{0.5 * (sub.min_x + sub.max_x), 0.5 * (sub.min_y + sub.max_y)};
  for (int attempt = 0; attempt < kGateAttempts; ++attempt) {
    const double w = uniform(pc.bay_width[0], pc.bay_width[1]), d = uniform(pc.bay_depth[0], pc.bay_depth[1]);
    const double t = uniform(cfg.s_min, cfg.s_max);
    const double goal_depth = uniform(pc.bay_goal_depth[0], pc.bay_goal_depth[1]);
    const double theta = uniform(-std::numbers::pi, std::numbers::pi);
    const Vec2 u{std::cos(theta), std::sin(theta)}, v{-u.y(), u.x()};
    // The walls' bounding box [0, d + t] along u, centred on the sub-terrain, then jittered.
    const Vec2 jitter(uniform(-pc.centre_jitter, pc.centre_jitter), uniform(-pc.centre_jitter, pc.centre_jitter));
    const Vec2 M = centre + jitter - u * (0.5 * (d + t));
    const double h = 0.5 * w;
    const std::array<Box, 3> walls = {
        box_in_frame(M, u, v, 0.0, d, h, h + t, cfg.H_obs),         // side wall, +v
        box_in_frame(M, u, v, 0.0, d, -h - t, -h, cfg.H_obs),       // side wall, -v
        box_in_frame(M, u, v, d, d + t, -h - t, h + t, cfg.H_obs),  // back wall
    };
    if (!std::all_of(walls.begin(), walls.end(), [&](const Box& b) { return box_inside(b, sub); })) continue;
    Passage p;
    p.a = M + v * h;
    p.b = M - v * h;
    p.gap = w;
    p.level = level;
    p.bay = true;
    const Vec2 goal = M + u * (d - goal_depth);
    const double max_angle = pc.approach_angle_deg * std::numbers::pi / 180.0;
    for (int k = 0; k < pc.lanes_per_gate; ++k)
      add_lane_inside(bounds, p.lanes, [&] {
        const Vec2 dir = rotate(u, uniform(-max_angle, max_angle));
        const Vec2 across{-dir.y(), dir.x()};
        return std::vector<Vec2>{M - dir * uniform(pc.bay_approach[0], pc.bay_approach[1]) +
                                     across * uniform(-pc.lateral_offset, pc.lateral_offset),
                                 goal};
      });
    boxes.insert(boxes.end(), walls.begin(), walls.end());
    return {p};
  }
  return {};
}

/// True when `b` comes within `clearance` of a lane of a passage near it (box footprint as its circumcircle).
bool blocks_a_lane(const Box& b, const std::vector<Passage>& passages, double clearance) {
  const Vec2 c{b.x, b.y};
  const double r = 0.5 * std::hypot(b.size_x, b.size_y) + clearance;
  for (const Passage& p : passages)
    for (const auto& lane : p.lanes)
      for (std::size_t w = 1; w < lane.size(); ++w)
        if (point_segment_distance(c, lane[w - 1], lane[w]) < r) return true;
  return false;
}

}  // namespace

namespace {

/// Attempts at placing a relief patch clear of its sub-terrain's gate before the sub-terrain goes without one.
constexpr int kReliefPatchAttempts = 20;
/// Margin [m] between a relief patch's bounding circle and its sub-terrain's edge or a gate box.
constexpr double kReliefPatchMargin = 0.5;

struct ReliefPatch {
  std::vector<Slab> slabs;
  Vec2 centre = Vec2::Zero();
  double radius = 0.0;                    ///< of a circle holding its footprint
  Vec2 dir = Vec2::UnitX();               ///< a ridge's axis
  double half_length = 0.0, width = 0.0;  ///< a ridge's half extent along and its width across
  enum class Kind { kMound, kRampRidge, kStairRidge } kind = Kind::kMound;
};

/// Lanes along a ridge, both ways (passages.lanes_per_gate): from passages.approach before one foot, through the
/// platform's centre, to passages.exit past the other, maybe turning after (maybe_turn), as a gate's lanes.
Passage ridge_lanes(const PassageConfig& pc, const ReliefPatch& p, int level, const Rect& bounds,
                    std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  const Vec2 across(-p.dir.y(), p.dir.x());
  Passage out;
  out.a = p.centre - p.dir * p.half_length - across * (0.5 * p.width);
  out.b = p.centre - p.dir * p.half_length + across * (0.5 * p.width);
  out.gap = p.width;
  out.level = level;
  out.relief = true;
  // Off the centre line by at most a quarter of the width, so that the pair keeps off the ridge's cliffs.
  const double offset = std::min(pc.lateral_offset, 0.25 * p.width);
  for (int k = 0; k < pc.lanes_per_gate; ++k) {
    const Vec2 d = k % 2 == 0 ? p.dir : Vec2(-p.dir);
    add_lane_inside(bounds, out.lanes, [&] {
      const Vec2 exit = p.centre + d * (p.half_length + uniform(pc.exit[0], pc.exit[1]));
      std::vector<Vec2> lane = {
          p.centre - d * (p.half_length + uniform(pc.approach[0], pc.approach[1])) + across * uniform(-offset, offset),
          p.centre, exit};
      maybe_turn(pc, exit, d, rng, lane);
      return lane;
    });
  }
  return out;
}

/// A stair mound, a ramp ridge or a stair ridge inside `sub`, its bounding circle clear of `gates`, its heights'
/// ranges scaled by `difficulty` in [0, 1] (the level's place past first_level) when relief.level_scaled; nullopt
/// when none fits.
std::optional<ReliefPatch> make_relief_patch(const TerrainReliefConfig& rc, const Rect& sub,
                                             const std::vector<Box>& gates, double difficulty, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  // The heights' ranges up to `difficulty` of the way from their lower to their upper end (relief.level_scaled).
  const auto harder = [&](const double(&r)[2]) {
    return rc.level_scaled ? uniform(r[0], r[0] + difficulty * (r[1] - r[0])) : uniform(r[0], r[1]);
  };
  const double room = 0.5 * std::min(sub.width(), sub.height()) - kReliefPatchMargin;
  ReliefPatch p;
  const double yaw = uniform(-std::numbers::pi, std::numbers::pi);
  const double platform = uniform(rc.platform[0], rc.platform[1]);
  const bool mound = unit(rng) < rc.mound_prob;
  // No draw without stair ridges, so that the terrains of the recipes without them stay what they were.
  const bool flight = !mound && rc.flight_prob > 0.0 && unit(rng) < rc.flight_prob;
  const auto draw_steps = [&] { return std::max(1, static_cast<int>(std::lround(harder(rc.steps)))); };
  int steps = 0;
  double rise = 0.0, run = 0.0, slope = 0.0, top = 0.0, ramp = 0.0;
  if (mound) {
    steps = draw_steps();
    rise = harder(rc.rise);
    run = uniform(rc.run[0], rc.run[1]);
    while (steps > 1 && std::sqrt(2.0) * (0.5 * platform + steps * run) > room) --steps;
    p.radius = std::sqrt(2.0) * (0.5 * platform + steps * run);
  } else if (flight) {
    steps = draw_steps();
    rise = harder(rc.rise);
    run = uniform(rc.run[0], rc.run[1]);
    p.width = uniform(rc.width[0], rc.width[1]);
    const double max_half = std::sqrt(std::max(0.0, room * room - 0.25 * p.width * p.width));
    while (steps > 1 && 0.5 * platform + (steps - 1) * run > max_half) --steps;
    p.half_length = 0.5 * platform + (steps - 1) * run;
    p.radius = std::hypot(p.half_length, 0.5 * p.width);
  } else {
    slope = harder(rc.slope_deg) * std::numbers::pi / 180.0;
    top = harder(rc.top);
    p.width = uniform(rc.width[0], rc.width[1]);
    ramp = top / std::tan(slope);
    const double max_half = std::sqrt(std::max(0.0, room * room - 0.25 * p.width * p.width));
    if (0.5 * platform + ramp > max_half) {  // too long for the sub-terrain: a lower top at the same slope
      ramp = std::max(0.0, max_half - 0.5 * platform);
      top = ramp * std::tan(slope);
    }
    p.half_length = 0.5 * platform + ramp;
    p.radius = std::hypot(p.half_length, 0.5 * p.width);
  }
  if (p.radius > room || (!mound && !flight && ramp <= 0.0)) return std::nullopt;
  p.dir = Vec2(std::cos(yaw), std::sin(yaw));
  for (int a = 0; a < kReliefPatchAttempts; ++a) {
    const Vec2 c(uniform(sub.min_x + kReliefPatchMargin + p.radius, sub.max_x - kReliefPatchMargin - p.radius),
                 uniform(sub.min_y + kReliefPatchMargin + p.radius, sub.max_y - kReliefPatchMargin - p.radius));
    bool clear = true;
    for (const Box& g : gates) clear = clear && g.distance(c) > p.radius + kReliefPatchMargin;
    if (!clear) continue;
    p.centre = c;
    p.kind = mound    ? ReliefPatch::Kind::kMound
             : flight ? ReliefPatch::Kind::kStairRidge
                      : ReliefPatch::Kind::kRampRidge;
    p.slabs = mound    ? stair_mound(c, yaw, platform, steps, rise, run)
              : flight ? stair_ridge(c, yaw, steps, rise, run, platform, p.width)
                       : ramp_ridge(c, yaw, ramp, platform, p.width, top);
    return p;
  }
  return std::nullopt;
}

}  // namespace

CurriculumTerrain generate_curriculum_terrain(const TerrainConfig& cfg, std::mt19937_64& rng) {
  TANDEM_CHECK(cfg.N_C >= 1 && cfg.rows >= 1, "need at least one level and one row");
  TANDEM_CHECK(cfg.s_min > 0.0 && cfg.s_min <= cfg.s_max && cfg.s_max <= cfg.sub_terrain_size,
               "box sides must fit the sub-terrain");
  CurriculumTerrain ct;
  ct.levels = cfg.N_C;
  ct.rows = cfg.rows;
  ct.sub_size = cfg.sub_terrain_size;
  ct.border = cfg.border;
  const double S = cfg.sub_terrain_size, r = cfg.grid_resolution;
  const Rect bounds{0.0, 0.0, 2.0 * cfg.border + cfg.N_C * S, 2.0 * cfg.border + cfg.rows * S};

  // Local raster of one sub-terrain: n x n cells, a cell counts as covered when its centre is in a box.
  const int n = cell_count(S, r);
  const double cells = static_cast<double>(n) * n;
  std::vector<unsigned char> covered(static_cast<std::size_t>(n) * n);
  const long max_draws = static_cast<long>(kBoxDrawsPerCell) * n * n;

  std::uniform_real_distribution<double> side(cfg.s_min, cfg.s_max);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * unit(rng); };
  std::vector<Box> boxes;

  // Gates first (their lanes must be known before the clutter that keeps off them).
  const PassageConfig& pc = cfg.passages;
  // The gate boxes of each sub-terrain: [first, end) indices into `boxes`.
  std::vector<std::vector<std::pair<int, int>>> gate_of(static_cast<std::size_t>(cfg.N_C),
                                                        std::vector<std::pair<int, int>>(cfg.rows, {0, 0}));
  // Sub-terrains that hold a relief patch in place of a gate (a ridge, with its lanes, is their passage); no draw
  // without them, so that the terrains of the recipes before them stay what they were.
  const TerrainReliefConfig& rc = cfg.relief;
  std::vector<std::vector<char>> in_place_of_gate(static_cast<std::size_t>(cfg.N_C), std::vector<char>(cfg.rows, 0));
  if (rc.replace_gate_prob > 0.0)
    for (int l = rc.first_level; l < cfg.N_C; ++l)
      for (int row = 0; row < cfg.rows; ++row)
        in_place_of_gate[static_cast<std::size_t>(l)][row] = unit(rng) < rc.replace_gate_prob;
  if (cfg.layout == TerrainLayout::kPassages) {
    for (int l = pc.first_level; l < cfg.N_C; ++l) {
      const double gap = pc.gap_max - level_fraction(l, pc.first_level, cfg.N_C) * (pc.gap_max - pc.gap_min);
      for (int row = 0; row < cfg.rows; ++row) {
        if (in_place_of_gate[static_cast<std::size_t>(l)][row]) continue;
        const int first = static_cast<int>(boxes.size());
        // No draw without elbows, so that the terrains of the recipes without them stay what they were.
        const bool elbow = pc.elbow_prob > 0.0 && l >= pc.elbow_first_level && unit(rng) < pc.elbow_prob;
        // Likewise no draw without bays, nor without narrow gates.
        const bool bay = !elbow && pc.bay_prob > 0.0 && l >= pc.bay_first_level && unit(rng) < pc.bay_prob;
        const bool narrow =
            !elbow && !bay && pc.narrow_prob > 0.0 && l >= pc.narrow_first_level && unit(rng) < pc.narrow_prob;
        const double gate_gap = narrow ? uniform(pc.narrow_gap[0], pc.narrow_gap[1]) : gap;
        const Rect sub = ct.sub_terrain(l, row);
        auto gates = elbow ? make_elbow(cfg, sub, bounds, l, rng, boxes)
                     : bay ? make_bay(cfg, sub, bounds, l, rng, boxes)
                           : make_gate(cfg, sub, bounds, gate_gap, narrow, l, rng, boxes);
        gate_of[static_cast<std::size_t>(l)][row] = {first, static_cast<int>(boxes.size())};
        for (Passage& p : gates) {
          p.narrow = narrow;
          ct.passages.push_back(std::move(p));
        }
      }
    }
  }
  const std::vector<Box> gate_boxes = boxes;

  // Relief patches next (the clutter keeps off them); no draw without them (the other recipes' terrains stay).
  std::vector<Slab> relief;
  std::vector<std::vector<std::pair<Vec2, double>>> patch_of(static_cast<std::size_t>(cfg.N_C),
                                                             std::vector<std::pair<Vec2, double>>(cfg.rows));
  if (rc.prob > 0.0 || rc.replace_gate_prob > 0.0)
    for (int l = rc.first_level; l < cfg.N_C; ++l)
      for (int row = 0; row < cfg.rows; ++row) {
        const bool in_place = in_place_of_gate[static_cast<std::size_t>(l)][row];
        if (!in_place && !(rc.prob > 0.0 && unit(rng) < rc.prob)) continue;
        const auto [g0, g1] = gate_of[static_cast<std::size_t>(l)][row];
        std::vector<Box> gates(gate_boxes.begin() + g0, gate_boxes.begin() + g1);
        const double difficulty = level_fraction(l, rc.first_level, cfg.N_C);
        if (auto patch = make_relief_patch(rc, ct.sub_terrain(l, row), gates, difficulty, rng)) {
          patch_of[static_cast<std::size_t>(l)][row] = {patch->centre, patch->radius};
          relief.insert(relief.end(), patch->slabs.begin(), patch->slabs.end());
          using Kind = ReliefPatch::Kind;
          ++(patch->kind == Kind::kMound       ? ct.relief_mounds
             : patch->kind == Kind::kRampRidge ? ct.relief_ramp_ridges
                                               : ct.relief_stair_ridges);
          if (in_place && patch->kind != Kind::kMound) ct.passages.push_back(ridge_lanes(pc, *patch, l, bounds, rng));
        }
      }

  for (int l = 0; l < cfg.N_C; ++l) {
    const double D_l = cfg.N_C == 1 ? cfg.D_max : cfg.D_max * l / (cfg.N_C - 1);
    ct.target_occupancy.push_back(D_l);
    for (int row = 0; row < cfg.rows; ++row) {
      const Rect sub = ct.sub_terrain(l, row);
      // A dense sub-terrain's occupancy is drawn, never below its level's; no draw without them (the paper's
      // and ours' terrains stay what they were).
      double D_sub = D_l;
      if (cfg.dense_prob > 0.0 && l >= cfg.dense_first_level && unit(rng) < cfg.dense_prob)
        D_sub = std::max(D_l, uniform(cfg.dense_D[0], cfg.dense_D[1]));
      const double target = D_sub * cells;
      std::fill(covered.begin(), covered.end(), 0);
      long count = 0;
      // The gate's boxes (any yaw) cover their cells first.
      const auto [g0, g1] = gate_of[static_cast<std::size_t>(l)][row];
      if (g1 > g0)
        for (int iy = 0; iy < n; ++iy)
          for (int ix = 0; ix < n; ++ix) {
            const Vec2 centre{sub.min_x + (ix + 0.5) * r, sub.min_y + (iy + 0.5) * r};
            unsigned char& cell = covered[static_cast<std::size_t>(iy) * n + ix];
            if (cell) continue;
            for (int g = g0; g < g1; ++g)
              if (gate_boxes[g].contains(centre)) {
                cell = 1;
                ++count;
                break;
              }
          }
      for (long draw = 0; count < target && draw < max_draws; ++draw) {
        const double sx = side(rng), sy = side(rng);
        const double lx = 0.5 * sx + unit(rng) * (S - sx), ly = 0.5 * sy + unit(rng) * (S - sy);
        const Box box{sub.min_x + lx, sub.min_y + ly, sx, sy, cfg.H_obs, 0.0};
        if (!ct.passages.empty() && blocks_a_lane(box, ct.passages, pc.lane_clearance)) continue;
        if (const auto& [pc_centre, pc_radius] = patch_of[static_cast<std::size_t>(l)][row];
            pc_radius > 0.0 && (Vec2(box.x, box.y) - pc_centre).norm() < pc_radius + 0.5 * std::hypot(sx, sy))
          continue;  // off the relief patch
        int ix0, ix1, iy0, iy1;
        centre_range(lx - 0.5 * sx, lx + 0.5 * sx, 0.0, r, n, ix0, ix1);
        centre_range(ly - 0.5 * sy, ly + 0.5 * sy, 0.0, r, n, iy0, iy1);
        long added = 0;
        for (int iy = iy0; iy <= iy1; ++iy)
          for (int ix = ix0; ix <= ix1; ++ix) added += covered[static_cast<std::size_t>(iy) * n + ix] ? 0 : 1;
        const long next = count + added;
        if (next >= target && std::abs(next - target) >= std::abs(count - target)) break;
        for (int iy = iy0; iy <= iy1; ++iy)
          for (int ix = ix0; ix <= ix1; ++ix) covered[static_cast<std::size_t>(iy) * n + ix] = 1;
        count = next;
        boxes.push_back(box);
      }
    }
  }

  ct.terrain = make_terrain(std::move(boxes), bounds, r, std::move(relief), rc.max_step);
  for (int l = 0; l < cfg.N_C; ++l) {
    double sum = 0.0;
    for (int row = 0; row < cfg.rows; ++row) sum += ct.terrain.height.occupancy(ct.sub_terrain(l, row));
    ct.measured_occupancy.push_back(sum / cfg.rows);
  }
  return ct;
}

}  // namespace tandem
