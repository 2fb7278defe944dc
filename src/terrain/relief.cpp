#include "terrain/relief.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"
#include "terrain/terrain.h"

namespace tandem {

namespace {
/// Height tolerance [m]: a tread whose top is this close to the floor is the floor.
constexpr double kFloorTolerance = 1e-9;
/// Smallest side of a rough tile's block [m].
constexpr double kRoughBlockMin = 0.2;
/// The half side [m] of the flat square at a stairs tile's centre the robot starts on (a robot's length and more).
constexpr double kStairsCentreHalf = 1.0;
}  // namespace

Eigen::Matrix3d Slab::rotation() const {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Eigen::Vector4d Slab::quaternion() const {
  const Eigen::Quaterniond q(rotation());
  return {q.w(), q.x(), q.y(), q.z()};
}

std::optional<double> Slab::top_height(double x, double y) const {
  const Eigen::Matrix3d R = rotation();
  const Eigen::Vector3d n = R.col(2);
  const Eigen::Vector3d top = centre + half.z() * n;  // centre of the top face
  if (n.z() <= 0.0) return std::nullopt;              // a slab turned past vertical has no top face
  const double z = top.z() - (n.x() * (x - top.x()) + n.y() * (y - top.y())) / n.z();
  const Eigen::Vector3d local = R.transpose() * (Eigen::Vector3d(x, y, z) - centre);
  if (std::abs(local.x()) > half.x() || std::abs(local.y()) > half.y()) return std::nullopt;
  return z;
}

double relief_height(const std::vector<Slab>& slabs, double x, double y) {
  double h = 0.0;
  for (const Slab& s : slabs) {
    const double dx = x - s.centre.x(), dy = y - s.centre.y(), r = s.footprint_radius();
    if (dx * dx + dy * dy > r * r) continue;
    if (const auto z = s.top_height(x, y)) h = std::max(h, *z);
  }
  return h;
}

Slab ramp_slab(const RampSpec& r) {
  TANDEM_CHECK(r.length > 0.0 && r.width > 0.0, "a ramp needs a positive length and width");
  Slab s;
  s.yaw = r.yaw;
  s.pitch = std::atan2(r.to - r.from, r.length);
  const double top_length = std::hypot(r.length, r.to - r.from);
  const double thickness = (std::max(r.from, r.to) + kRampUnderside) / std::cos(s.pitch);
  s.half = {0.5 * top_length, 0.5 * r.width, 0.5 * thickness};
  const Eigen::Vector3d top_centre(r.x + 0.5 * r.length * std::cos(r.yaw), r.y + 0.5 * r.length * std::sin(r.yaw),
                                   0.5 * (r.from + r.to));
  s.centre = top_centre - s.half.z() * s.rotation().col(2);
  return s;
}

std::vector<Slab> stairs_slabs(const StairsSpec& st) {
  TANDEM_CHECK(st.run > 0.0 && st.width > 0.0 && st.steps >= 1, "stairs need a positive run, width and step count");
  std::vector<Slab> out;
  const double c = std::cos(st.yaw), s = std::sin(st.yaw);
  for (int k = 1; k <= st.steps; ++k) {
    const double top = st.from + k * st.rise;
    if (top <= kFloorTolerance) continue;
    const double along = (k - 0.5) * st.run;
    Slab t;
    t.yaw = st.yaw;
    t.half = {0.5 * st.run, 0.5 * st.width, 0.5 * top};
    t.centre = {st.x + along * c, st.y + along * s, 0.5 * top};
    out.push_back(t);
  }
  return out;
}

Slab landing_slab(const LandingSpec& l) {
  TANDEM_CHECK(l.size_x > 0.0 && l.size_y > 0.0 && l.height > 0.0, "a landing needs positive sides and height");
  Slab s;
  s.yaw = l.yaw;
  s.half = {0.5 * l.size_x, 0.5 * l.size_y, 0.5 * l.height};
  s.centre = {l.x, l.y, 0.5 * l.height};
  return s;
}

void rasterize_relief(const std::vector<Slab>& slabs, HeightGrid& grid) {
  const Rect& b = grid.bounds();
  const double r = grid.resolution();
  for (const Slab& s : slabs) {  // each slab over the cells of its footprint's bounding square
    const double rr = s.footprint_radius();
    const int ix0 = std::max(0, static_cast<int>(std::floor((s.centre.x() - rr - b.min_x) / r)));
    const int ix1 = std::min(grid.nx() - 1, static_cast<int>(std::floor((s.centre.x() + rr - b.min_x) / r)));
    const int iy0 = std::max(0, static_cast<int>(std::floor((s.centre.y() - rr - b.min_y) / r)));
    const int iy1 = std::min(grid.ny() - 1, static_cast<int>(std::floor((s.centre.y() + rr - b.min_y) / r)));
    for (int iy = iy0; iy <= iy1; ++iy)
      for (int ix = ix0; ix <= ix1; ++ix)
        if (const auto h = s.top_height(b.min_x + (ix + 0.5) * r, b.min_y + (iy + 0.5) * r))
          if (*h > grid.at(ix, iy)) grid.set(ix, iy, static_cast<float>(*h));
  }
}

bool ground_level_at(const HeightGrid& ground, const SE2& pose, double probe, double tol) {
  const Vec2 offsets[] = {{0.0, 0.0}, {probe, 0.0}, {-probe, 0.0}, {0.0, probe}, {0.0, -probe}};
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (const Vec2& o : offsets) {
    const Vec2 p = pose.transform(o);
    const float h = ground.sample(p.x(), p.y());
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  return hi - lo <= tol;
}

void mark_cliffs(const HeightGrid& ground, double max_step, HeightGrid& obstacles) {
  TANDEM_CHECK(ground.nx() == obstacles.nx() && ground.ny() == obstacles.ny(), "mark_cliffs: grids differ");
  for (int iy = 0; iy < ground.ny(); ++iy)
    for (int ix = 0; ix < ground.nx(); ++ix) {
      const float h = ground.at(ix, iy);
      const auto cliff = [&](int jx, int jy) {
        return jx >= 0 && jy >= 0 && jx < ground.nx() && jy < ground.ny() && std::abs(ground.at(jx, jy) - h) > max_step;
      };
      if (cliff(ix - 1, iy) || cliff(ix + 1, iy) || cliff(ix, iy - 1) || cliff(ix, iy + 1))
        obstacles.set(ix, iy, std::max(obstacles.at(ix, iy), std::max(h, kCliffMarkHeight)));
    }
}

std::vector<Slab> stair_mound(const Vec2& centre, double yaw, double top_side, int steps, double rise, double run) {
  std::vector<Slab> out;
  for (int j = 1; j <= steps; ++j) {
    const double a = 0.5 * top_side + (steps - j) * run;
    out.push_back(landing_slab({centre.x(), centre.y(), yaw, 2.0 * a, 2.0 * a, j * rise}));
  }
  return out;
}

std::vector<Slab> ramp_ridge(const Vec2& centre, double yaw, double ramp_length, double platform, double width,
                             double top) {
  const Vec2 dir(std::cos(yaw), std::sin(yaw));
  const Vec2 up = centre - dir * (0.5 * platform + ramp_length), down = centre + dir * (0.5 * platform);
  return {ramp_slab({up.x(), up.y(), yaw, ramp_length, width, 0.0, top}),
          landing_slab({centre.x(), centre.y(), yaw, platform, width, top}),
          ramp_slab({down.x(), down.y(), yaw, ramp_length, width, top, 0.0})};
}

std::vector<Slab> stair_ridge(const Vec2& centre, double yaw, int steps, double rise, double run, double platform,
                              double width) {
  TANDEM_CHECK(steps >= 1 && rise > 0.0, "a stair ridge needs a step and a positive rise");
  const Vec2 dir(std::cos(yaw), std::sin(yaw));
  // steps risers each way: steps - 1 treads up to the landing, the landing's edge the last riser, and down alike.
  const double flight = (steps - 1) * run, top = steps * rise;
  const Vec2 up = centre - dir * (0.5 * platform + flight), down = centre + dir * (0.5 * platform);
  std::vector<Slab> out;
  if (steps > 1) out = stairs_slabs({up.x(), up.y(), yaw, width, run, rise, 0.0, steps - 1});
  out.push_back(landing_slab({centre.x(), centre.y(), yaw, platform, width, top}));
  if (steps > 1) {
    const std::vector<Slab> descent = stairs_slabs({down.x(), down.y(), yaw, width, run, -rise, top, steps - 1});
    out.insert(out.end(), descent.begin(), descent.end());
  }
  return out;
}

const char* relief_tile_name(ReliefTileType t) {
  switch (t) {
    case ReliefTileType::kFlat: return "flat";
    case ReliefTileType::kRough: return "rough";
    case ReliefTileType::kSlope: return "slope";
    case ReliefTileType::kStairsUp: return "stairs_up";
    case ReliefTileType::kStairsDown: return "stairs_down";
    case ReliefTileType::kNumTypes: break;
  }
  panic("relief_tile_name: not a tile type");
}

namespace {

/// A solid block from the floor: x in [x0, x1], y in [y0, y1], top at `h`.
Slab block(double x0, double x1, double y0, double y1, double h) {
  Slab s;
  s.half = {0.5 * (x1 - x0), 0.5 * (y1 - y0), 0.5 * h};
  s.centre = {0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * h};
  return s;
}

}  // namespace

std::vector<Slab> relief_tile(ReliefTileType type, const ReliefTileParams& p, std::mt19937& rng) {
  const double half = 0.5 * p.tile_size;
  std::vector<Slab> out;
  switch (type) {
    case ReliefTileType::kFlat: break;
    case ReliefTileType::kRough: {
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      const double side_max = std::max(kRoughBlockMin, p.rough_block_size);
      for (int k = 0; k < p.rough_blocks; ++k) {
        const double sx = kRoughBlockMin + (side_max - kRoughBlockMin) * unit(rng);
        const double sy = kRoughBlockMin + (side_max - kRoughBlockMin) * unit(rng);
        const double x = (half - 0.5 * sx) * (2.0 * unit(rng) - 1.0), y = (half - 0.5 * sy) * (2.0 * unit(rng) - 1.0);
        const double h = p.rough_height * (0.25 + 0.75 * unit(rng));
        out.push_back(block(x - 0.5 * sx, x + 0.5 * sx, y - 0.5 * sy, y + 0.5 * sy, h));
      }
      break;
    }
    case ReliefTileType::kSlope: {
      if (p.slope_deg <= 0.0) break;
      const double rise = half * std::tan(p.slope_deg * M_PI / 180.0);
      for (int k = 0; k < 4; ++k)  // four ramps from the centre outward; their upper envelope is a bowl
        out.push_back(ramp_slab({0.0, 0.0, k * 0.5 * M_PI, half, p.tile_size, 0.0, rise}));
      break;
    }
    case ReliefTileType::kStairsUp: {
      // A pit: ring k (1..steps) between half sides a = c + (k-1) run and b = c + k run (the last to the tile's
      // edge), solid at k rise, as four blocks: two across the whole ring along x, two between them along y.
      for (int k = 1; k <= p.stair_steps; ++k) {
        const double a = kStairsCentreHalf + (k - 1) * p.stair_run;
        if (a >= half) break;
        const double b = k == p.stair_steps ? half : std::min(half, a + p.stair_run);
        const double h = k * p.stair_rise;
        out.push_back(block(-b, b, a, b, h));
        out.push_back(block(-b, b, -b, -a, h));
        out.push_back(block(a, b, -a, a, h));
        out.push_back(block(-b, -a, -a, a, h));
      }
      break;
    }
    case ReliefTileType::kStairsDown: {
      // A mound: nested squares, square j (1..steps) of half side c + (steps - j) run at j rise.
      for (int j = 1; j <= p.stair_steps; ++j) {
        const double a = std::min(half, kStairsCentreHalf + (p.stair_steps - j) * p.stair_run);
        out.push_back(block(-a, a, -a, a, j * p.stair_rise));
      }
      break;
    }
    case ReliefTileType::kNumTypes: panic("relief_tile: not a tile type");
  }
  return out;
}

}  // namespace tandem
