#include "paths/paths.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <limits>
#include <set>

#include "config/config.h"
#include "support/test_config.h"

namespace tandem {
namespace {

/// Error of the distance field against the exact box distance: 1.5 cells (see terrain_test's
/// DistanceField.MatchesAnalyticBoxDistance for where it comes from).
double field_tolerance(double resolution) { return 1.5 * resolution; }

double nearest_box_distance(const std::vector<Box>& boxes, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Box& b : boxes) d = std::min(d, b.distance(p));
  return d;
}

TerrainConfig small_terrain() {
  TerrainConfig c = testing::paper_config().terrain;
  c.N_C = 6;
  c.rows = 2;
  c.sub_terrain_size = 10.0;
  return c;
}

/// small_terrain() with `levels` levels of the passage layout, gates from level 2 on.
TerrainConfig passage_terrain(int levels) {
  TerrainConfig c = small_terrain();
  c.N_C = levels;
  c.layout = TerrainLayout::kPassages;
  c.passages.first_level = 2;
  return c;
}

PathConfig small_paths() {
  PathConfig c = testing::paper_config().paths;
  c.n_p = 400;  // 60 m x 20 m of sub-terrains: ~6 neighbours per point within connect_radius
  c.N_P = 200;
  return c;
}

TEST(SegmentClearance, MinimumOverSamplesIncludingEnds) {
  const Terrain t = make_terrain({{5.0, 5.0, 1.0, 1.0, 1.0, 0.0}}, {0.0, 0.0, 10.0, 10.0}, 0.1);
  const double tol = field_tolerance(0.1);
  // Parallel to the box's top face at 2 m: the minimum is the face distance.
  EXPECT_NEAR(segment_clearance(t.distance, {3.0, 7.5}, {7.0, 7.5}, 0.05), 2.0, tol);
  // Pointing away from the box: the minimum sits at the first end.
  const double c = segment_clearance(t.distance, {5.0, 6.0}, {5.0, 9.0}, 0.7);
  EXPECT_DOUBLE_EQ(c, t.distance.query(5.0, 6.0));
  // Through the box: zero.
  EXPECT_DOUBLE_EQ(segment_clearance(t.distance, {2.0, 5.0}, {8.0, 5.0}, 0.05), 0.0);
  // A degenerate segment is its point.
  EXPECT_DOUBLE_EQ(segment_clearance(t.distance, {1.0, 1.0}, {1.0, 1.0}, 0.1), t.distance.query(1.0, 1.0));
}

TEST(PathLibrary, InvariantsOnSmallTerrain) {
  std::mt19937_64 rng(3);
  const CurriculumTerrain ct = generate_curriculum_terrain(small_terrain(), rng);
  const PathConfig cfg = small_paths();
  PathStats stats;
  const PathLibrary lib = build_path_library(ct, cfg, rng, &stats);
  const double r = ct.terrain.height.resolution();
  const double tol = field_tolerance(r);
  const DistanceField& field = ct.terrain.distance;

  EXPECT_EQ(stats.free_points, cfg.n_p);
  EXPECT_GT(stats.edges, 0);
  ASSERT_EQ(static_cast<int>(lib.paths.size()), cfg.N_P);
  EXPECT_EQ(stats.paths, cfg.N_P);
  ASSERT_EQ(static_cast<int>(lib.by_level.size()), ct.levels);

  double min_len = 1e9, max_len = 0.0, sum_len = 0.0, min_clear = 1e9;
  for (const Path& p : lib.paths) {
    ASSERT_GE(p.waypoints.size(), 2u);
    EXPECT_GE(p.length, cfg.l_min);
    EXPECT_LE(p.length, cfg.l_max);
    double len = 0.0;
    for (std::size_t w = 1; w < p.waypoints.size(); ++w) {
      const Vec2 &a = p.waypoints[w - 1], &b = p.waypoints[w];
      len += (b - a).norm();
      EXPECT_LT((b - a).norm(), cfg.connect_radius);
      // The build's own check, at half a cell: exact.
      const double c = segment_clearance(field, a, b, 0.5 * r);
      EXPECT_GE(c, cfg.d_s_wp);
      min_clear = std::min(min_clear, c);
      // Finer sampling of the field, and the exact box distance: within the field's tolerance.
      EXPECT_GE(segment_clearance(field, a, b, 0.01), cfg.d_s_wp - tol);
      for (int k = 0; k <= 50; ++k)
        EXPECT_GE(nearest_box_distance(ct.terrain.boxes, a + (b - a) * (k / 50.0)), cfg.d_s_wp - tol);
    }
    EXPECT_NEAR(p.length, len, 1e-9);
    for (const Vec2& w : p.waypoints) {
      EXPECT_GE(field.query(w.x(), w.y()), cfg.d_s_wp);
      EXPECT_TRUE(ct.terrain.bounds.contains(w));
    }
    EXPECT_EQ(p.level, ct.level_at(p.waypoints.front()));
    min_len = std::min(min_len, p.length);
    max_len = std::max(max_len, p.length);
    sum_len += p.length;
  }
  EXPECT_DOUBLE_EQ(stats.min_length, min_len);
  EXPECT_DOUBLE_EQ(stats.max_length, max_len);
  EXPECT_NEAR(stats.mean_length, sum_len / lib.paths.size(), 1e-9);
  EXPECT_DOUBLE_EQ(stats.min_clearance, min_clear);

  std::set<int> seen;
  for (int l = 0; l < ct.levels; ++l)
    for (const int i : lib.by_level[l]) {
      ASSERT_GE(i, 0);
      ASSERT_LT(i, static_cast<int>(lib.paths.size()));
      EXPECT_EQ(lib.paths[i].level, l);
      EXPECT_TRUE(seen.insert(i).second) << "path " << i << " indexed twice";
    }
  EXPECT_EQ(seen.size(), lib.paths.size());
}

TEST(PathLibrary, DeterministicGivenTheSeed) {
  auto build = [](std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    const CurriculumTerrain ct = generate_curriculum_terrain(small_terrain(), rng);
    return build_path_library(ct, small_paths(), rng);
  };
  const PathLibrary a = build(9), b = build(9);
  ASSERT_EQ(a.paths.size(), b.paths.size());
  for (std::size_t i = 0; i < a.paths.size(); ++i) {
    EXPECT_EQ(a.paths[i].waypoints, b.paths[i].waypoints);
    EXPECT_EQ(a.paths[i].level, b.paths[i].level);
  }
}

TEST(PathLibrary, FewerPointsWhenFreeSpaceRunsOut) {
  std::mt19937_64 rng(4);
  const CurriculumTerrain ct = generate_curriculum_terrain(small_terrain(), rng);
  PathConfig cfg = small_paths();
  cfg.d_s_wp = 100.0;  // nowhere is that far from every box
  PathStats stats;
  const PathLibrary lib = build_path_library(ct, cfg, rng, &stats);
  EXPECT_EQ(stats.free_points, 0);
  EXPECT_TRUE(lib.paths.empty());
  EXPECT_EQ(static_cast<int>(lib.by_level.size()), ct.levels);
}

PathLibrary library_with_levels(int levels, const std::vector<int>& path_levels) {
  PathLibrary lib;
  lib.by_level.resize(levels);
  for (const int l : path_levels) {
    lib.by_level[l].push_back(static_cast<int>(lib.paths.size()));
    lib.paths.push_back({{Vec2(l, 0.0), Vec2(l, 1.0)}, 1.0, l});
  }
  return lib;
}

TEST(PathLibrary, SampleFallsBackToTheNearestLevel) {
  const PathLibrary lib = library_with_levels(7, {1, 3, 3, 6});
  std::mt19937 rng(0);
  EXPECT_EQ(lib.sample(3, rng).level, 3);
  EXPECT_EQ(lib.sample(0, rng).level, 1);
  EXPECT_EQ(lib.sample(2, rng).level, 1);  // 1 and 3 are both one away: lower first
  EXPECT_EQ(lib.sample(4, rng).level, 3);
  EXPECT_EQ(lib.sample(5, rng).level, 6);
  EXPECT_EQ(lib.sample(99, rng).level, 6);  // clamped to the last level
  EXPECT_EQ(lib.sample(-4, rng).level, 1);
  std::set<const Path*> drawn;
  for (int k = 0; k < 64; ++k) drawn.insert(&lib.sample(3, rng));
  EXPECT_EQ(drawn.size(), 2u) << "both level-3 paths are drawn";
}

TEST(PathLibraryDeathTest, SampleFromEmptyLibraryAborts) {
  const PathLibrary lib = library_with_levels(3, {});
  std::mt19937 rng(0);
  EXPECT_DEATH(lib.sample(0, rng), "empty path library");
}

// The build's wall time is printed, not asserted: a timed test fails on a loaded machine (under ASan beside a
// build it took 3.7 s). `tandem terrain` reports it as a measurement.
TEST(PathLibrary, PaperConfigBuildsAValidLibrary) {
  const Config cfg = load_config(std::string(TANDEM_SOURCE_DIR) + "/configs/paper.yaml");
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  std::mt19937_64 rng(cfg.seed);
  const CurriculumTerrain ct = generate_curriculum_terrain(cfg.terrain, rng);
  const auto t1 = Clock::now();
  PathStats stats;
  const PathLibrary lib = build_path_library(ct, cfg.paths, rng, &stats);
  const auto t2 = Clock::now();
  const double terrain_ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  const double paths_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();

  double worst_occupancy_error = 0.0;
  for (int l = 0; l < ct.levels; ++l)
    worst_occupancy_error =
        std::max(worst_occupancy_error, std::abs(ct.measured_occupancy[l] - ct.target_occupancy[l]));
  int levels_with_paths = 0;
  for (const auto& ids : lib.by_level) levels_with_paths += ids.empty() ? 0 : 1;
  std::printf(
      "paper config: terrain %.1f ms (%zu boxes, %d x %d cells), paths %.1f ms; worst |occupancy - D_l| %.4f; "
      "%d free points, %d edges, %d paths, length [%.2f, %.2f] mean %.2f m, min clearance %.3f m, %d/%d levels "
      "with paths\n",
      terrain_ms, ct.terrain.boxes.size(), ct.terrain.height.nx(), ct.terrain.height.ny(), paths_ms,
      worst_occupancy_error, stats.free_points, stats.edges, stats.paths, stats.min_length, stats.max_length,
      stats.mean_length, stats.min_clearance, levels_with_paths, ct.levels);

  EXPECT_EQ(ct.levels, cfg.terrain.N_C);
  const double S = cfg.terrain.sub_terrain_size;
  EXPECT_LE(worst_occupancy_error, cfg.terrain.s_max * cfg.terrain.s_max / (S * S) + cfg.terrain.grid_resolution / S);
  EXPECT_EQ(stats.free_points, cfg.paths.n_p);
  EXPECT_GT(stats.paths, 0);
  EXPECT_GE(stats.min_length, cfg.paths.l_min);
  EXPECT_LE(stats.max_length, cfg.paths.l_max);
  EXPECT_GE(stats.min_clearance, cfg.paths.d_s_wp);
  EXPECT_EQ(levels_with_paths, ct.levels);
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST(NarrowGaps, CrossingsOfHandBuiltPassages) {
  // Two passages: a 2.0 m opening on x = 0 (y in [-1, 1]) and a 3.0 m one on x = 5 (y in [1.5, 4.5]).
  std::vector<Passage> passages(2);
  passages[0].a = {0.0, -1.0}, passages[0].b = {0.0, 1.0}, passages[0].gap = 2.0;
  passages[1].a = {5.0, 1.5}, passages[1].b = {5.0, 4.5}, passages[1].gap = 3.0;
  EXPECT_EQ(narrowest_crossed_gap({{-2.0, 0.0}, {2.0, 0.5}}, passages), 2.0);              // through the first
  EXPECT_EQ(narrowest_crossed_gap({{-2.0, 0.0}, {3.0, 0.0}, {6.0, 3.0}}, passages), 2.0);  // through both
  EXPECT_EQ(narrowest_crossed_gap({{3.0, 0.0}, {6.0, 3.0}}, passages), 3.0);
  EXPECT_TRUE(std::isinf(narrowest_crossed_gap({{-2.0, 2.0}, {2.0, 2.0}}, passages)));   // past the opening
  EXPECT_TRUE(std::isinf(narrowest_crossed_gap({{-2.0, 0.0}, {-0.5, 0.0}}, passages)));  // stops short
}

TEST(NarrowGaps, PassageTerrainGatesFaceEachOtherAndLanesCrossThem) {
  TerrainConfig tc = passage_terrain(12);
  std::mt19937_64 rng(4);
  const CurriculumTerrain ct = generate_curriculum_terrain(tc, rng);
  ASSERT_EQ(ct.passages.size(), static_cast<std::size_t>((tc.N_C - tc.passages.first_level) * tc.rows));
  for (const Passage& p : ct.passages) {
    EXPECT_NEAR((p.b - p.a).norm(), p.gap, 1e-9);
    EXPECT_GE(p.gap, tc.passages.gap_min - 1e-9);
    EXPECT_LE(p.gap, tc.passages.gap_max + 1e-9);
    // The opening's ends touch the two gate boxes: the distance field is 0 there and the centre is gap/2 clear.
    EXPECT_LT(ct.terrain.distance.query(p.a.x(), p.a.y()), 0.15);
    const Vec2 c = 0.5 * (p.a + p.b);
    EXPECT_NEAR(ct.terrain.distance.query(c.x(), c.y()), 0.5 * p.gap, 0.15);
  }
  // Gaps narrow with the level: the last level's is gap_min, the first passage level's gap_max.
  EXPECT_NEAR(ct.passages.back().gap, tc.passages.gap_min, 1e-9);
  EXPECT_NEAR(ct.passages.front().gap, tc.passages.gap_max, 1e-9);
  PathStats st;
  const PathLibrary lib = build_path_library(ct, small_paths(), rng, &st);
  EXPECT_GT(st.passage_paths, 0);
  int lanes = 0;
  for (const Path& path : lib.paths) {
    const double g = narrowest_crossed_gap(path.waypoints, ct.passages);
    if (std::isfinite(g)) ++lanes;
  }
  EXPECT_GE(lanes, st.passage_paths);  // every lane crosses its gate (Dijkstra paths may cross one too)
  EXPECT_GE(st.narrow_gap_fraction_upper, 0.3);
  ASSERT_EQ(st.narrow_gap_fraction.size(), static_cast<std::size_t>(tc.N_C));
  EXPECT_EQ(st.narrow_gap_fraction[0], 0.0);  // no passage below first_level, and no path crosses one
}

TEST(NarrowGaps, ChainedGatesStandBehindEachOtherAndEveryLanePassesBoth) {
  TerrainConfig tc = passage_terrain(8);
  tc.passages.chain_prob = 1.0;
  tc.passages.chain_first_level = 4;
  std::mt19937_64 rng(5);
  const CurriculumTerrain ct = generate_curriculum_terrain(tc, rng);
  // Levels 2-3 hold one gate per sub-terrain, levels 4-7 two (a chain that found no room falls back to none).
  int lanes = 0, chained = 0;
  for (std::size_t k = 0; k < ct.passages.size(); ++k) {
    const Passage& p = ct.passages[k];
    if (p.level < tc.passages.chain_first_level || p.lanes.empty()) continue;
    ++chained;
    ASSERT_LT(k + 1, ct.passages.size());
    const Passage& q = ct.passages[k + 1];  // the chain's second gate: no lanes of its own
    EXPECT_TRUE(q.lanes.empty());
    const Vec2 c1 = 0.5 * (p.a + p.b), c2 = 0.5 * (q.a + q.b);
    const double spacing = (c2 - c1).norm();
    EXPECT_GE(spacing, tc.passages.chain_spacing[0] - 1e-9);
    EXPECT_LE(spacing, std::hypot(tc.passages.chain_spacing[1], tc.passages.chain_offset[1]) + 1e-9);
    for (const auto& lane : p.lanes) {
      ++lanes;
      // Both centres are waypoints of the lane, and the lane crosses both openings.
      EXPECT_TRUE(std::find(lane.begin(), lane.end(), c1) != lane.end());
      EXPECT_TRUE(std::find(lane.begin(), lane.end(), c2) != lane.end());
      EXPECT_TRUE(std::isfinite(narrowest_crossed_gap(lane, {p})));
      EXPECT_TRUE(std::isfinite(narrowest_crossed_gap(lane, {q})));
    }
  }
  EXPECT_GE(chained, 4);
  EXPECT_GT(lanes, 0);
}

TEST(NarrowGaps, NarrowGatesTakeTheirGapFromNarrowGapFromTheirFirstLevelOn) {
  TerrainConfig tc = passage_terrain(10);
  tc.passages.narrow_prob = 1.0;
  tc.passages.narrow_first_level = 6;
  tc.passages.narrow_gap[0] = 1.7;
  tc.passages.narrow_gap[1] = 1.9;
  std::mt19937_64 rng(7);
  const CurriculumTerrain ct = generate_curriculum_terrain(tc, rng);
  int narrow = 0;
  for (const Passage& p : ct.passages) {
    EXPECT_EQ(p.narrow, p.level >= 6) << "level " << p.level;
    EXPECT_NEAR((p.b - p.a).norm(), p.gap, 1e-9);
    if (p.narrow) {
      ++narrow;
      EXPECT_GE(p.gap, 1.7 - 1e-9);
      EXPECT_LE(p.gap, 1.9 + 1e-9);
    } else {
      EXPECT_GE(p.gap, tc.passages.gap_min + (tc.passages.gap_max - tc.passages.gap_min) * 4.0 / 7.0 - 1e-9);
    }
  }
  EXPECT_EQ(narrow, 4 * tc.rows);
  // Their lanes come at up to narrow_approach_angle_deg to the normal (plus the start's lateral offset, at most
  // atan(lateral_offset / approach[0]) more); the wider gates' within approach_angle_deg.
  const auto widest_approach = [](const CurriculumTerrain& t, bool narrow_gates) {
    double widest = 0.0;
    for (const Passage& p : t.passages) {
      if (p.narrow != narrow_gates) continue;
      const Vec2 along = (p.a - p.b).normalized(), centre = 0.5 * (p.a + p.b);
      for (const auto& lane : p.lanes) {
        const Vec2 d = (centre - lane.front()).normalized();
        widest = std::max(widest, std::acos(std::min(1.0, std::abs(d.x() * along.y() - d.y() * along.x()))));
      }
    }
    return widest * 180.0 / std::numbers::pi;
  };
  const double slack = std::atan(tc.passages.lateral_offset / tc.passages.approach[0]) * 180.0 / std::numbers::pi;
  tc.passages.narrow_approach_angle_deg = 60.0;
  std::mt19937_64 rng_wide(7);
  const CurriculumTerrain wide = generate_curriculum_terrain(tc, rng_wide);
  EXPECT_GT(widest_approach(wide, true), tc.passages.approach_angle_deg + slack);
  EXPECT_LE(widest_approach(wide, true), 60.0 + slack + 1e-9);
  EXPECT_LE(widest_approach(wide, false), tc.passages.approach_angle_deg + slack + 1e-9);
  // A level's label is its own gap: level 4's is 2/7 of the way from gap_max to gap_min; level 7 holds only
  // narrow gates and has none.
  EXPECT_NEAR(ct.passage_gap(4), tc.passages.gap_max - (tc.passages.gap_max - tc.passages.gap_min) * 2.0 / 7.0, 1e-9);
  EXPECT_EQ(ct.passage_gap(7), 0.0);
  tc.passages.narrow_prob = 0.0;
  std::mt19937_64 rng_off(7);
  for (const Passage& p : generate_curriculum_terrain(tc, rng_off).passages) EXPECT_FALSE(p.narrow);
}

TEST(NarrowGaps, ElbowCorridorsBendAtAWaypointBetweenFourWalls) {
  TerrainConfig tc = passage_terrain(8);
  tc.passages.elbow_prob = 1.0;
  tc.passages.elbow_first_level = 5;
  std::mt19937_64 rng(6);
  const CurriculumTerrain ct = generate_curriculum_terrain(tc, rng);
  const PassageConfig& pc = tc.passages;
  int elbows = 0, lanes = 0;
  for (const Passage& p : ct.passages) {
    EXPECT_EQ(p.elbow, p.level >= pc.elbow_first_level) << "level " << p.level;
    if (!p.elbow) continue;
    ++elbows;
    const double h = 0.5 * p.gap;
    EXPECT_GE(p.gap, pc.elbow_width[0] - 1e-9);
    EXPECT_LE(p.gap, pc.elbow_width[1] + 1e-9);
    // a-b is the bend's diagonal: inner corner to outer corner, both on a wall; the bend point between them has
    // the two outer walls at h and the inner corner at h sqrt(2).
    EXPECT_NEAR((p.b - p.a).norm(), std::sqrt(2.0) * p.gap, 1e-9);
    EXPECT_LT(ct.terrain.distance.query(p.a.x(), p.a.y()), 0.15);
    EXPECT_LT(ct.terrain.distance.query(p.b.x(), p.b.y()), 0.15);
    const Vec2 c = 0.5 * (p.a + p.b);
    EXPECT_NEAR(ct.terrain.distance.query(c.x(), c.y()), h, 0.15);
    for (const auto& lane : p.lanes) {
      ++lanes;
      ASSERT_EQ(lane.size(), 3u);
      EXPECT_LT((lane[1] - c).norm(), 1e-9);  // the bend point is the lane's waypoint
      const Vec2 in = lane[0] - c, out = lane[2] - c;
      EXPECT_GE(in.norm(), std::min(pc.elbow_start_min, pc.elbow_leg[0]) - 1e-9);
      EXPECT_LE(in.norm(), std::hypot(pc.elbow_leg[1], pc.elbow_lateral_offset) + 1e-9);
      // The legs meet at a right angle: the start is off the outgoing leg's line by at most the lateral offset.
      EXPECT_LE(std::abs(in.dot(out.normalized())), pc.elbow_lateral_offset + 1e-9);
      // The start is inside the incoming leg, between its walls.
      EXPECT_NEAR(ct.terrain.distance.query(lane[0].x(), lane[0].y()), h, pc.elbow_lateral_offset + 0.15);
    }
  }
  EXPECT_GE(elbows, 6);  // levels 5-7, two rows: an elbow that finds no room in its sub-terrain is left out
  EXPECT_GT(lanes, 0);
  EXPECT_EQ(ct.passage_gap(7), 0.0);  // the gate gap of a level of elbows alone: none
  EXPECT_NEAR(ct.passage_gap(2), pc.gap_max, 1e-9);
  PathStats st;
  const PathLibrary lib = build_path_library(ct, small_paths(), rng, &st);
  int bent = 0;  // elbow lanes kept by the library's clearance check
  for (const Path& path : lib.paths)
    for (const Passage& p : ct.passages)
      if (p.elbow && path.waypoints.size() == 3 && (path.waypoints[1] - 0.5 * (p.a + p.b)).norm() < 1e-9) ++bent;
  EXPECT_GE(bent, lanes / 2);
}

TEST(NarrowGaps, ElbowsOffLeaveTheTerrainAsItWas) {
  TerrainConfig off = small_terrain(), far = small_terrain();
  off.layout = far.layout = TerrainLayout::kPassages;
  off.passages.first_level = far.passages.first_level = 2;
  far.passages.elbow_first_level = off.N_C;  // on, but never reached: no draw either
  off.passages.elbow_prob = 0.0;
  far.passages.elbow_prob = 1.0;
  std::mt19937_64 a(9), b(9);
  const CurriculumTerrain ta = generate_curriculum_terrain(off, a), tb = generate_curriculum_terrain(far, b);
  ASSERT_EQ(ta.terrain.boxes.size(), tb.terrain.boxes.size());
  for (std::size_t i = 0; i < ta.terrain.boxes.size(); ++i) EXPECT_EQ(ta.terrain.boxes[i].x, tb.terrain.boxes[i].x);
}

TEST(Bays, ThreeWallsRoundAGoalTheLibraryFilesApart) {
  TerrainConfig tc = passage_terrain(8);
  tc.passages.bay_prob = 1.0;
  tc.passages.bay_first_level = 5;
  std::mt19937_64 rng(6);
  const CurriculumTerrain ct = generate_curriculum_terrain(tc, rng);
  const PassageConfig& pc = tc.passages;
  int bays = 0, lanes = 0;
  for (const Passage& p : ct.passages) {
    EXPECT_EQ(p.bay, p.level >= pc.bay_first_level) << "level " << p.level;
    EXPECT_FALSE(p.bay && (p.narrow || p.elbow));
    if (!p.bay) continue;
    ++bays;
    // a-b spans the mouth between the side walls' inner faces.
    EXPECT_NEAR((p.b - p.a).norm(), p.gap, 1e-9);
    EXPECT_LT(ct.terrain.distance.query(p.a.x(), p.a.y()), 0.15);
    EXPECT_LT(ct.terrain.distance.query(p.b.x(), p.b.y()), 0.15);
    for (const auto& lane : p.lanes) {
      ++lanes;
      const Vec2& goal = lane.back();
      // The goal is bay_goal_depth from the back wall, and at least half the width from each side wall.
      const double c = ct.terrain.distance.query(goal.x(), goal.y());
      EXPECT_GE(c, std::min(pc.bay_goal_depth[0], 0.5 * p.gap) - 0.15);
      EXPECT_LE(c, pc.bay_goal_depth[1] + 0.15);
    }
  }
  EXPECT_GE(bays, 5);  // levels 5-7, two rows: a bay that finds no room in its sub-terrain is left out
  EXPECT_EQ(ct.passage_gap(7), 0.0) << "a level of bays alone has no gate gap";
  PathStats st;
  const PathLibrary lib = build_path_library(ct, small_paths(), rng, &st);
  EXPECT_GE(st.bay_paths, lanes / 2) << "the goal's own clearance takes d_s_wp's place";
  EXPECT_LE(st.bay_paths, lanes);
  int filed = 0;
  for (int l = 0; l < ct.levels; ++l) {
    for (const int id : lib.bay_by_level[static_cast<std::size_t>(l)]) {
      ++filed;
      EXPECT_EQ(lib.paths[static_cast<std::size_t>(id)].level, l);
      EXPECT_GE(l, pc.bay_first_level);
    }
    for (const int id : lib.by_level[static_cast<std::size_t>(l)]) {
      const Vec2& end = lib.paths[static_cast<std::size_t>(id)].waypoints.back();
      EXPECT_GE(ct.terrain.distance.query(end.x(), end.y()), small_paths().d_s_wp - 1e-9)
          << "no bay lane among the level's own paths";
    }
  }
  EXPECT_EQ(filed, st.bay_paths);
}

TEST(Bays, OffLeaveTheTerrainAsItWas) {
  TerrainConfig off = passage_terrain(6), far = passage_terrain(6);
  far.passages.bay_prob = 1.0;
  far.passages.bay_first_level = far.N_C;  // on, but never reached: no draw either
  std::mt19937_64 a(9), b(9);
  const CurriculumTerrain ta = generate_curriculum_terrain(off, a), tb = generate_curriculum_terrain(far, b);
  ASSERT_EQ(ta.terrain.boxes.size(), tb.terrain.boxes.size());
  for (std::size_t i = 0; i < ta.terrain.boxes.size(); ++i) EXPECT_EQ(ta.terrain.boxes[i].x, tb.terrain.boxes[i].x);
}

}  // namespace
}  // namespace tandem
