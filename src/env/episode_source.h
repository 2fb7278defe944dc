#pragma once
// Where episodes come from: the curriculum (training terrain and its path library) or a scenario file.
// Sources are immutable once built and shared by every env.
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <vector>

#include "config/config.h"
#include "paths/paths.h"
#include "scenarios/scenario.h"
#include "sim/world.h"
#include "terrain/terrain.h"

namespace tandem {

/// One episode's task: the path (path[0] is the start), its level and duration, and the start pose.
struct EpisodeSpec {
  std::vector<Vec2> path;
  double path_length = 0.0;
  int level = 0;
  double duration_s = 40.0;
  SE2 start;                      ///< object frame at t = 0
  std::vector<MovingBox> moving;  ///< boxes that move during the episode (keyframe times from t = 0)
};

/// Draws the moving boxes of a curriculum episode on `path` (start pose `start`) at `level` of `num_levels`
/// (MovingBoxCurriculum): none below first_level or with probability 1 - prob, else 1..max_boxes, each a straight
/// course crossing the path, or along it against the system, timed to meet it at nominal_speed. With free_courses
/// and the static obstacles' `field`, a box whose course comes closer to them than its half-diagonal plus
/// course_clearance is redrawn (course_attempts in all, then left out). Deterministic given `rng`.
std::vector<MovingBox> draw_moving_boxes(const MovingBoxCurriculum& cfg, double H_obs, const std::vector<Vec2>& path,
                                         const SE2& start, int level, int num_levels, std::mt19937& rng,
                                         const DistanceField* field = nullptr);

/// A bucket grid over static boxes for "which boxes lie within r of p" queries.
class BoxIndex {
 public:
  BoxIndex() = default;
  BoxIndex(const std::vector<Box>& boxes, double cell);
  /// Indices of boxes whose footprint comes within `radius` of p, nearest first.
  void query(const Vec2& p, double radius, std::vector<std::pair<double, int>>& out) const;

 private:
  const std::vector<Box>* boxes_ = nullptr;
  double cell_ = 2.0, x0_ = 0.0, y0_ = 0.0;
  double max_half_diagonal_ = 0.0;
  int nx_ = 0, ny_ = 0;
  std::vector<std::vector<int>> buckets_;
};

/// The smallest gap [m] between the system's footprint (both bases as discs of their half-diagonal, the bar
/// as sampled points of its radius) and the terrain's obstacles, for an object pose with both bases aligned.
double system_clearance(const Terrain& terrain, const SE2& object, const SystemConfig& sys);

/// observation.goal_yaw's psi_fit at `waypoint`: of `samples` object yaws k pi / samples, the one of most
/// system_clearance, in [0, pi). nullopt where the waypoint constrains no yaw: more than `max_fit_fraction` of the
/// yaws fit (keep `fit_clearance`), or none does (no yaw is worth asking for).
std::optional<double> goal_fit_yaw(const Terrain& terrain, const Vec2& waypoint, const SystemConfig& sys, int samples,
                                   double fit_clearance, double max_fit_fraction);

/// A goal by an obstacle after a path's `last` waypoint (paths.tight_goal_*): a point 2 R_wp to tight_goal_reach
/// from it, with clearance in [tight_goal_clearance, d_s_wp), joined to it by a segment clear by tight_goal_clearance,
/// where the system fits at some yaw (system_clearance >= 0); with tight_goal_ahead_prob, that share of them also
/// loses at least half a metre of clearance one metre further on (the obstacle ahead: a goal before a wall).
/// nullopt when a bounded number of draws finds none.
std::optional<Vec2> draw_tight_goal(const Terrain& terrain, const Vec2& last, const PathConfig& cfg,
                                    const SystemConfig& sys, std::mt19937& rng);

/// Episode provider shared by every env.
class EpisodeSource {
 public:
  virtual ~EpisodeSource() = default;
  virtual const Terrain& terrain() const = 0;
  virtual const BoxIndex& box_index() const = 0;
  /// Obstacles that move with time (scenarios only).
  virtual const std::vector<MovingBox>& moving_obstacles() const { return no_moving_; }
  /// The most moving boxes an episode of this source holds (each needs a box slot of its own).
  virtual int max_moving_obstacles() const { return static_cast<int>(moving_obstacles().size()); }
  virtual int num_levels() const { return 1; }
  /// True for the curriculum: levels change with progress and leaving the terrain ends an episode.
  virtual bool uses_curriculum() const { return false; }
  /// Bar length this source asks for, or 0 for the config's L.
  virtual double bar_length() const { return 0.0; }
  /// The world every env of this source runs: the config's, with this source's bar length and no more
  /// box slots than it has boxes (each slot costs physics time even when parked).
  WorldSpec world_spec(const Config& cfg) const;
  /// Draws an episode of `level` (its start pose included).
  virtual EpisodeSpec sample(int level, std::mt19937& rng) const = 0;

 private:
  std::vector<MovingBox> no_moving_;
};

/// The training curriculum: terrain and path library generated from the config's seed.
class CurriculumSource final : public EpisodeSource {
 public:
  CurriculumSource(const Config& cfg, std::uint64_t seed);
  const Terrain& terrain() const override { return curriculum_.terrain; }
  const BoxIndex& box_index() const override { return index_; }
  int num_levels() const override { return curriculum_.levels; }
  bool uses_curriculum() const override { return true; }
  int max_moving_obstacles() const override {
    return cfg_.curriculum.moving.prob > 0.0 ? cfg_.curriculum.moving.max_boxes : 0;
  }
  EpisodeSpec sample(int level, std::mt19937& rng) const override;
  const CurriculumTerrain& curriculum() const { return curriculum_; }
  const PathLibrary& paths() const { return paths_; }
  const PathStats& path_stats() const { return stats_; }

 private:
  Config cfg_;
  CurriculumTerrain curriculum_;
  PathLibrary paths_;
  PathStats stats_;
  BoxIndex index_;
};

/// Everything that makes a scenario unusable with this config, one sentence each (empty when all is well): the
/// geometry at the start (scenario_geometry_problems), a bar the near field cannot cover, more moving boxes than
/// box slots. ScenarioSource refuses such a scenario; `tandem check` lists the problems.
std::vector<std::string> scenario_problems(const Config& cfg, const Scenario& scenario);

/// A fixed scenario: its boxes, moving boxes and waypoints; the start is jittered per episode.
class ScenarioSource final : public EpisodeSource {
 public:
  ScenarioSource(const Config& cfg, Scenario scenario);
  const Terrain& terrain() const override { return terrain_; }
  const BoxIndex& box_index() const override { return index_; }
  const std::vector<MovingBox>& moving_obstacles() const override { return scenario_.moving_obstacles; }
  double bar_length() const override { return scenario_.bar_length.value_or(0.0); }
  EpisodeSpec sample(int level, std::mt19937& rng) const override;
  const Scenario& scenario() const { return scenario_; }

 private:
  Config cfg_;
  Scenario scenario_;
  Terrain terrain_;
  BoxIndex index_;
};

}  // namespace tandem
