#include "terrain/terrain.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

  // Local raster of one sub-terrain: n x n cells, a cell counts as covered when its centre is in a box.
  const int n = cell_count(S, r);
  const double cells = static_cast<double>(n) * n;
  std::vector<unsigned char> covered(static_cast<std::size_t>(n) * n);
  const long max_draws = static_cast<long>(kBoxDrawsPerCell) * n * n;

  std::uniform_real_distribution<double> side(cfg.s_min, cfg.s_max);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Box> boxes;
  for (int l = 0; l < cfg.N_C; ++l) {
    const double D_l = cfg.N_C == 1 ? cfg.D_max : cfg.D_max * l / (cfg.N_C - 1);
    ct.target_occupancy.push_back(D_l);
    const double target = D_l * cells;
    for (int row = 0; row < cfg.rows; ++row) {
      const Rect sub = ct.sub_terrain(l, row);
      std::fill(covered.begin(), covered.end(), 0);
      long count = 0;
      for (long draw = 0; count < target && draw < max_draws; ++draw) {
        const double sx = side(rng), sy = side(rng);
        const double lx = 0.5 * sx + unit(rng) * (S - sx), ly = 0.5 * sy + unit(rng) * (S - sy);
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
        boxes.push_back({sub.min_x + lx, sub.min_y + ly, sx, sy, cfg.H_obs, 0.0});
      }
    }
  }

  const Rect bounds{0.0, 0.0, 2.0 * cfg.border + cfg.N_C * S, 2.0 * cfg.border + cfg.rows * S};
  ct.terrain = make_terrain(std::move(boxes), bounds, r);
  for (int l = 0; l < cfg.N_C; ++l) {
    double sum = 0.0;
    for (int row = 0; row < cfg.rows; ++row) sum += ct.terrain.height.occupancy(ct.sub_terrain(l, row));
    ct.measured_occupancy.push_back(sum / cfg.rows);
  }
  return ct;
}

}  // namespace tandem
