#pragma once
// The game-inspired curriculum of paper III-C: progress along the assigned path decides the next level.
#include <random>
#include <vector>

#include "config/config.h"
#include "core/geometry.h"

namespace tandem {

/// Fraction of `path` (path[0] is the start) covered: the arc length up to waypoint next_wp - 1 plus the
/// object's projection onto the segment toward path[next_wp], over the total length. 1 once next_wp is past
/// the end.
double path_progress(const std::vector<Vec2>& path, int next_wp, const Vec2& r_obj);

/// The level of the next episode: up one above promote_fraction, down one below demote_fraction (not below
/// 0), and a uniformly random level for a system promoted past the top one (against forgetting).
int next_level(int level, double progress, int num_levels, const CurriculumConfig& cfg, std::mt19937& rng);

}  // namespace tandem
