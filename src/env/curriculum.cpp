#include "env/curriculum.h"

#include <algorithm>

#include "core/error.h"

namespace tandem {

double path_progress(const std::vector<Vec2>& path, int next_wp, const Vec2& r_obj) {
  TANDEM_CHECK(path.size() >= 2, "a path needs a start and a waypoint");
  double total = 0.0;
  for (std::size_t k = 1; k < path.size(); ++k) total += (path[k] - path[k - 1]).norm();
  if (total <= 0.0 || next_wp >= static_cast<int>(path.size())) return 1.0;
  double covered = 0.0;
  for (int k = 1; k < next_wp; ++k) covered += (path[k] - path[k - 1]).norm();
  const Vec2 a = path[std::max(next_wp - 1, 0)], b = path[std::max(next_wp, 1)];
  const double len = (b - a).norm();
  if (len > 0.0) covered += std::clamp((r_obj - a).dot(b - a) / len, 0.0, len);
  return std::clamp(covered / total, 0.0, 1.0);
}

int next_level(int level, double progress, int num_levels, const CurriculumConfig& cfg, std::mt19937& rng) {
  if (progress > cfg.promote_fraction) {
    if (level + 1 >= num_levels) return std::uniform_int_distribution<int>(0, num_levels - 1)(rng);
    return level + 1;
  }
  if (progress < cfg.demote_fraction) return std::max(level - 1, 0);
  return level;
}

}  // namespace tandem
