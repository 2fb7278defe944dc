#include "deploy/elevation_map.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace tandem {

namespace {
constexpr float kEmpty = std::numeric_limits<float>::quiet_NaN();
}

ElevationMap::ElevationMap(double size, double resolution) : res_(resolution) {
  TANDEM_CHECK(size > 0.0 && resolution > 0.0, "an elevation map needs a positive size and resolution");
  n_ = static_cast<int>(std::ceil(size / resolution - 1e-9));
  if (n_ % 2 == 0) ++n_;  // odd: a centre cell holds the robot
  origin_ = Vec2(-0.5 * n_ * res_, -0.5 * n_ * res_);
  h_.assign(static_cast<std::size_t>(n_) * n_, kEmpty);
}

bool ElevationMap::cell_of(const Vec2& p, int& ix, int& iy) const {
  const double fx = std::floor((p.x() - origin_.x()) / res_), fy = std::floor((p.y() - origin_.y()) / res_);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < n_ && fy < n_)) return false;  // also rejects NaN
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

void ElevationMap::recentre(const Vec2& centre) {
  TANDEM_CHECK(std::isfinite(centre.x()) && std::isfinite(centre.y()), "recentre needs a finite centre");
  const int half = n_ / 2;
  const int cx = static_cast<int>(std::floor((centre.x() - origin_.x()) / res_));
  const int cy = static_cast<int>(std::floor((centre.y() - origin_.y()) / res_));
  const int sx = cx - half, sy = cy - half;  // cells the map moves by
  if (sx == 0 && sy == 0) return;
  std::vector<float> moved(h_.size(), kEmpty);
  for (int iy = 0; iy < n_; ++iy) {
    const int oy = iy + sy;
    if (oy < 0 || oy >= n_) continue;
    for (int ix = 0; ix < n_; ++ix) {
      const int ox = ix + sx;
      if (ox >= 0 && ox < n_)
        moved[static_cast<std::size_t>(iy) * n_ + ix] = h_[static_cast<std::size_t>(oy) * n_ + ox];
    }
  }
  h_.swap(moved);
  origin_ += Vec2(sx * res_, sy * res_);
}

int ElevationMap::integrate(const std::vector<HeightSample>& scan) {
  // Cells of this scan start from -inf so that the scan's highest sample wins over older data.
  std::vector<std::size_t> touched;
  touched.reserve(scan.size());
  std::vector<float> best;
  best.reserve(scan.size());
  int used = 0;
  for (const HeightSample& s : scan) {
    int ix = 0, iy = 0;
    if (!std::isfinite(s.z) || !cell_of({s.x, s.y}, ix, iy)) continue;
    touched.push_back(static_cast<std::size_t>(iy) * n_ + ix);
    best.push_back(s.z);
    ++used;
  }
  for (std::size_t k = 0; k < touched.size(); ++k) h_[touched[k]] = -std::numeric_limits<float>::infinity();
  for (std::size_t k = 0; k < touched.size(); ++k) h_[touched[k]] = std::max(h_[touched[k]], best[k]);
  return used;
}

float ElevationMap::at(int ix, int iy) const {
  TANDEM_CHECK(ix >= 0 && iy >= 0 && ix < n_ && iy < n_, fmt::format("cell ({}, {}) outside the map", ix, iy));
  return h_[static_cast<std::size_t>(iy) * n_ + ix];
}

float ElevationMap::height_at(const Vec2& p) const {
  int ix = 0, iy = 0;
  return cell_of(p, ix, iy) ? h_[static_cast<std::size_t>(iy) * n_ + ix] : kEmpty;
}

float ElevationMap::filtered_cell(int ix, int iy, double radius) const {
  const float h = h_[static_cast<std::size_t>(iy) * n_ + ix];
  if (!std::isnan(h)) return h;
  const int r = static_cast<int>(std::floor(radius / res_ + 1e-9));
  const double r2 = (radius / res_) * (radius / res_) + 1e-9;
  float best = -std::numeric_limits<float>::infinity();
  for (int dy = -r; dy <= r; ++dy) {
    const int y = iy + dy;
    if (y < 0 || y >= n_) continue;
    for (int dx = -r; dx <= r; ++dx) {
      const int x = ix + dx;
      if (x < 0 || x >= n_ || dx * dx + dy * dy > r2) continue;
      const float v = h_[static_cast<std::size_t>(y) * n_ + x];
      if (v > best) best = v;  // NaN compares false
    }
  }
  return best == -std::numeric_limits<float>::infinity() ? kEmpty : best;
}

float ElevationMap::filtered_height_at(const Vec2& p, double radius) const {
  int ix = 0, iy = 0;
  return cell_of(p, ix, iy) ? filtered_cell(ix, iy, radius) : kEmpty;
}

ElevationMap ElevationMap::max_filtered(double radius) const {
  ElevationMap out = *this;
  for (int iy = 0; iy < n_; ++iy)
    for (int ix = 0; ix < n_; ++ix) out.h_[static_cast<std::size_t>(iy) * n_ + ix] = filtered_cell(ix, iy, radius);
  return out;
}

int merged_submap(const ObsLayout& layout, const SE2& object, const std::array<PlacedMap, 2>& maps, double radius,
                  float unknown, float* z) {
  int unknown_cells = 0;
  const auto read = [&](int agent, const Vec2& world) {
    const PlacedMap& m = maps[agent];
    return m.map->filtered_height_at(m.world_from_odom.inverse_transform(world), radius);
  };
  for (int i = 0; i < layout.nx; ++i) {
    for (int j = 0; j < layout.ny; ++j) {
      const Vec2 p = layout.point_in_obj(i, j);
      const Vec2 world = object.transform(p);
      float h = kEmpty;
      if (p.y() < -1e-9) {
        h = read(0, world);
      } else if (p.y() > 1e-9) {
        h = read(1, world);
      } else {
        const float a = read(0, world), b = read(1, world);
        h = std::isnan(a) ? b : std::isnan(b) ? a : std::max(a, b);
      }
      if (std::isnan(h)) {
        h = unknown;
        ++unknown_cells;
      }
      z[i * layout.ny + j] = h;
    }
  }
  return unknown_cells;
}

}  // namespace tandem
