#include "paths/paths.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "core/error.h"

namespace tandem {

namespace {

/// Rejection-sampling draws allowed per requested free point before giving up with fewer points.
constexpr int kSampleAttemptsPerPoint = 50;

struct Edge {
  int to;
  double w;
};

/// Free points with clearance >= d_s_wp, drawn uniformly over the sub-terrains.
std::vector<Vec2> sample_free_points(const CurriculumTerrain& ct, const PathConfig& cfg, std::mt19937_64& rng) {
  const Rect& b = ct.terrain.bounds;
  std::uniform_real_distribution<double> ux(b.min_x + ct.border, b.max_x - ct.border);
  std::uniform_real_distribution<double> uy(b.min_y + ct.border, b.max_y - ct.border);
  std::vector<Vec2> points;
  points.reserve(static_cast<std::size_t>(cfg.n_p));
  const long max_attempts = static_cast<long>(kSampleAttemptsPerPoint) * cfg.n_p;
  for (long a = 0; a < max_attempts && static_cast<int>(points.size()) < cfg.n_p; ++a) {
    const Vec2 p(ux(rng), uy(rng));
    if (ct.terrain.distance.query(p.x(), p.y()) >= cfg.d_s_wp) points.push_back(p);
  }
  return points;
}

/// Graph of free points closer than connect_radius whose joining segment keeps clearance >= d_s_wp. Neighbours
/// are found through a uniform bucket grid of cell size connect_radius (3 x 3 buckets per point).
std::vector<std::vector<Edge>> connect(const std::vector<Vec2>& pts, const DistanceField& field, const PathConfig& cfg,
                                       double step, int& edges) {
  const int n = static_cast<int>(pts.size());
  std::vector<std::vector<Edge>> adj(static_cast<std::size_t>(n));
  edges = 0;
  if (n == 0) return adj;
  double x0 = pts[0].x(), y0 = pts[0].y(), x1 = x0, y1 = y0;
  for (const Vec2& p : pts) {
    x0 = std::min(x0, p.x()), y0 = std::min(y0, p.y());
    x1 = std::max(x1, p.x()), y1 = std::max(y1, p.y());
  }
  const double cs = cfg.connect_radius;
  const int bx = static_cast<int>((x1 - x0) / cs) + 1, by = static_cast<int>((y1 - y0) / cs) + 1;
  auto bucket_of = [&](const Vec2& p) {
    return std::pair{std::min(bx - 1, static_cast<int>((p.x() - x0) / cs)),
                     std::min(by - 1, static_cast<int>((p.y() - y0) / cs))};
  };
  // Counting sort of the points into buckets: start[b] .. start[b + 1] indexes `order`.
  std::vector<int> start(static_cast<std::size_t>(bx) * by + 1, 0), order(static_cast<std::size_t>(n));
  for (const Vec2& p : pts) {
    const auto [i, j] = bucket_of(p);
    ++start[static_cast<std::size_t>(j) * bx + i + 1];
  }
  for (std::size_t b = 1; b < start.size(); ++b) start[b] += start[b - 1];
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int k = 0; k < n; ++k) {
      const auto [i, j] = bucket_of(pts[k]);
      order[static_cast<std::size_t>(fill[static_cast<std::size_t>(j) * bx + i]++)] = k;
    }
  }
  for (int a = 0; a < n; ++a) {
    const auto [i, j] = bucket_of(pts[a]);
    for (int jj = std::max(0, j - 1); jj <= std::min(by - 1, j + 1); ++jj)
      for (int ii = std::max(0, i - 1); ii <= std::min(bx - 1, i + 1); ++ii) {
        const std::size_t b = static_cast<std::size_t>(jj) * bx + ii;
        for (int s = start[b]; s < start[b + 1]; ++s) {
          const int c = order[static_cast<std::size_t>(s)];
          if (c <= a) continue;
          const double w = (pts[c] - pts[a]).norm();
          if (w >= cfg.connect_radius) continue;
          if (segment_clearance(field, pts[a], pts[c], step) < cfg.d_s_wp) continue;
          adj[static_cast<std::size_t>(a)].push_back({c, w});
          adj[static_cast<std::size_t>(c)].push_back({a, w});
          ++edges;
        }
      }
  }
  return adj;
}

}  // namespace

namespace {

/// A random path of `index`'s level `level`, or of the nearest level at most `reach` away that has one (the lower
/// first at equal distance); nullptr when none does.
const Path* sample_nearest(const std::vector<Path>& paths, const std::vector<std::vector<int>>& index, int level,
                           int reach, std::mt19937& rng) {
  const int levels = static_cast<int>(index.size());
  for (int k = 0; k <= reach; ++k)
    for (const int l : {level - k, level + k}) {
      if (l < 0 || l >= levels || index[static_cast<std::size_t>(l)].empty()) continue;
      const auto& ids = index[static_cast<std::size_t>(l)];
      std::uniform_int_distribution<std::size_t> pick(0, ids.size() - 1);
      return &paths[static_cast<std::size_t>(ids[pick(rng)])];
    }
  return nullptr;
}

}  // namespace

const Path& PathLibrary::sample(int level, std::mt19937& rng) const {
  TANDEM_CHECK(!paths.empty(), "sampling from an empty path library");
  const int levels = static_cast<int>(by_level.size());
  TANDEM_CHECK(levels > 0, "path library has no levels");
  const Path* p = sample_nearest(paths, by_level, std::clamp(level, 0, levels - 1), levels - 1, rng);
  TANDEM_CHECK(p != nullptr, "paths exist but none is indexed by level");
  return *p;
}

const Path* PathLibrary::sample_bay(int level, std::mt19937& rng) const {
  return sample_nearest(paths, bay_by_level, level, kBayLevelReach, rng);
}

double segment_clearance(const DistanceField& field, const Vec2& a, const Vec2& b, double step) {
  TANDEM_CHECK(step > 0.0, "clearance sampling step must be positive");
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
  double clearance = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i) {
    const Vec2 p = a + (b - a) * (static_cast<double>(i) / n);
    clearance = std::min(clearance, field.query(p.x(), p.y()));
  }
  return clearance;
}

namespace {

/// Files `path` under its level (a bay's lane apart).
void add_path(PathLibrary& lib, Path path, bool bay = false) {
  (bay ? lib.bay_by_level : lib.by_level)[static_cast<std::size_t>(path.level)].push_back(
      static_cast<int>(lib.paths.size()));
  lib.paths.push_back(std::move(path));
}

/// The paper's paths: Dijkstra from the free points in random order, pruned at l_max, keeping up to
/// paths_per_source targets at least l_min away per source, until the library holds N_P paths.
void add_dijkstra_paths(const CurriculumTerrain& terrain, const PathConfig& cfg, const std::vector<Vec2>& pts,
                        const std::vector<std::vector<Edge>>& adj, std::mt19937_64& rng, PathLibrary& lib) {
  const int n = static_cast<int>(pts.size());
  std::vector<int> sources(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) sources[static_cast<std::size_t>(i)] = i;
  std::shuffle(sources.begin(), sources.end(), rng);

  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<std::size_t>(n), kInf);
  std::vector<int> prev(static_cast<std::size_t>(n), -1), touched, settled;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;

  for (const int src : sources) {
    if (static_cast<int>(lib.paths.size()) >= cfg.N_P) break;
    // Dijkstra from src, pruned at l_max: nodes farther than l_max cannot be targets, and every prefix of a
    // shortest path to a node within l_max is itself within l_max.
    for (const int t : touched) {
      dist[static_cast<std::size_t>(t)] = kInf;
      prev[static_cast<std::size_t>(t)] = -1;
    }
    touched.clear();
    settled.clear();
    dist[static_cast<std::size_t>(src)] = 0.0;
    touched.push_back(src);
    heap.push({0.0, src});
    while (!heap.empty()) {
      const auto [d, u] = heap.top();
      heap.pop();
      if (d > dist[static_cast<std::size_t>(u)]) continue;
      settled.push_back(u);
      for (const Edge& e : adj[static_cast<std::size_t>(u)]) {
        const double nd = d + e.w;
        if (nd > cfg.l_max || nd >= dist[static_cast<std::size_t>(e.to)]) continue;
        if (!std::isfinite(dist[static_cast<std::size_t>(e.to)])) touched.push_back(e.to);
        dist[static_cast<std::size_t>(e.to)] = nd;
        prev[static_cast<std::size_t>(e.to)] = u;
        heap.push({nd, e.to});
      }
    }
    std::vector<int> targets;
    for (const int u : settled)
      if (dist[static_cast<std::size_t>(u)] >= cfg.l_min) targets.push_back(u);
    const int keep = std::min<int>(cfg.paths_per_source, static_cast<int>(targets.size()));
    for (int k = 0; k < keep && static_cast<int>(lib.paths.size()) < cfg.N_P; ++k) {
      std::uniform_int_distribution<int> pick(k, static_cast<int>(targets.size()) - 1);
      std::swap(targets[static_cast<std::size_t>(k)], targets[static_cast<std::size_t>(pick(rng))]);
      Path path;
      for (int u = targets[static_cast<std::size_t>(k)]; u >= 0; u = prev[static_cast<std::size_t>(u)])
        path.waypoints.push_back(pts[static_cast<std::size_t>(u)]);
      std::reverse(path.waypoints.begin(), path.waypoints.end());
      for (std::size_t w = 1; w < path.waypoints.size(); ++w)
        path.length += (path.waypoints[w] - path.waypoints[w - 1]).norm();
      path.level = terrain.level_at(path.waypoints.front());
      add_path(lib, std::move(path));
    }
  }
}

/// The passage lanes (layout passages), already clear of the random boxes by construction, checked here against
/// every obstacle: waypoints d_s_wp clear, segments min(d_s_wp, 0.4 gap). Returns how many were kept.
int add_passage_lanes(const CurriculumTerrain& terrain, const PathConfig& cfg, double step, PathLibrary& lib) {
  const DistanceField& field = terrain.terrain.distance;
  int kept = 0;
  for (const Passage& passage : terrain.passages)
    for (const auto& lane : passage.lanes) {
      const Vec2& goal = lane.back();
      const double d_wp = passage.bay ? std::min(cfg.d_s_wp, field.query(goal.x(), goal.y())) : cfg.d_s_wp;
      bool ok = true;
      for (std::size_t w = 0; w < lane.size() && ok; ++w) {
        ok = field.query(lane[w].x(), lane[w].y()) >= d_wp;
        if (ok && w > 0) ok = segment_clearance(field, lane[w - 1], lane[w], step) >= std::min(d_wp, 0.4 * passage.gap);
      }
      if (!ok) continue;
      Path path;
      path.waypoints = lane;
      for (std::size_t w = 1; w < lane.size(); ++w) path.length += (lane[w] - lane[w - 1]).norm();
      path.level = passage.level;
      add_path(lib, std::move(path), passage.bay);
      ++kept;
    }
  return kept;
}

/// The library's statistics: narrow-gap shares per level and over the upper half, lengths, clearance.
PathStats path_stats(const CurriculumTerrain& terrain, const PathLibrary& lib, double step) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  PathStats st;
  st.narrow_gap_fraction.assign(static_cast<std::size_t>(terrain.levels), 0.0);
  int upper_paths = 0, upper_narrow = 0;
  for (int l = 0; l < terrain.levels; ++l) {
    const auto& ids = lib.by_level[static_cast<std::size_t>(l)];
    int narrow = 0;
    for (const int id : ids)
      narrow +=
          narrowest_crossed_gap(lib.paths[static_cast<std::size_t>(id)].waypoints, terrain.passages) <= kNarrowGap;
    if (!ids.empty()) st.narrow_gap_fraction[static_cast<std::size_t>(l)] = static_cast<double>(narrow) / ids.size();
    if (2 * l >= terrain.levels) {
      upper_paths += static_cast<int>(ids.size());
      upper_narrow += narrow;
    }
  }
  st.narrow_gap_fraction_upper = upper_paths > 0 ? static_cast<double>(upper_narrow) / upper_paths : 0.0;
  st.paths = static_cast<int>(lib.paths.size());
  if (!lib.paths.empty()) {
    const DistanceField& field = terrain.terrain.distance;
    st.min_length = kInf;
    st.min_clearance = kInf;
    double sum = 0.0;
    for (const Path& p : lib.paths) {
      st.min_length = std::min(st.min_length, p.length);
      st.max_length = std::max(st.max_length, p.length);
      sum += p.length;
      for (std::size_t w = 1; w < p.waypoints.size(); ++w)
        st.min_clearance =
            std::min(st.min_clearance, segment_clearance(field, p.waypoints[w - 1], p.waypoints[w], step));
    }
    st.mean_length = sum / static_cast<double>(lib.paths.size());
  }
  return st;
}

}  // namespace

PathLibrary build_path_library(const CurriculumTerrain& terrain, const PathConfig& cfg, std::mt19937_64& rng,
                               PathStats* stats) {
  TANDEM_CHECK(terrain.levels > 0, "path library needs a curriculum terrain");
  TANDEM_CHECK(cfg.l_min <= cfg.l_max && cfg.paths_per_source >= 1, "bad path config");
  const double step = kClearanceStepCells * terrain.terrain.height.resolution();
  const std::vector<Vec2> pts = sample_free_points(terrain, cfg, rng);
  int edges = 0;
  const auto adj = connect(pts, terrain.terrain.distance, cfg, step, edges);
  PathLibrary lib;
  lib.by_level.resize(static_cast<std::size_t>(terrain.levels));
  lib.bay_by_level.resize(static_cast<std::size_t>(terrain.levels));
  add_dijkstra_paths(terrain, cfg, pts, adj, rng, lib);
  const int passage_paths = add_passage_lanes(terrain, cfg, step, lib);
  if (stats) {
    *stats = path_stats(terrain, lib, step);
    stats->passage_paths = passage_paths;
    for (const auto& ids : lib.bay_by_level) stats->bay_paths += static_cast<int>(ids.size());
    stats->free_points = static_cast<int>(pts.size());
    stats->edges = edges;
  }
  return lib;
}

}  // namespace tandem
