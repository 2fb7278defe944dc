#include "terrain/terrain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include "support/test_config.h"

namespace tandem {
namespace {

constexpr double kPi = std::numbers::pi;

double nearest_box_distance(const std::vector<Box>& boxes, const Vec2& p) {
  double d = std::numeric_limits<double>::infinity();
  for (const Box& b : boxes) d = std::min(d, b.distance(p));
  return d;
}

TEST(Box, AxisAlignedContainsAndDistance) {
  const Box b{1.0, 2.0, 2.0, 1.0, 1.0, 0.0};  // x in [0, 2], y in [1.5, 2.5]
  EXPECT_TRUE(b.contains({1.0, 2.0}));
  EXPECT_TRUE(b.contains({1.9, 2.4}));
  EXPECT_FALSE(b.contains({2.1, 2.0}));
  EXPECT_DOUBLE_EQ(b.distance({1.5, 2.2}), 0.0);
  EXPECT_DOUBLE_EQ(b.distance({4.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(b.distance({1.0, 0.5}), 1.0);
  EXPECT_DOUBLE_EQ(b.distance({5.0, 6.5}), 5.0);  // to the corner (2, 2.5): hypot(3, 4)
}

TEST(Box, RotatedQuarterTurnSwapsSides) {
  const Box b{1.0, 2.0, 2.0, 1.0, 1.0, kPi / 2};  // footprint x in [0.5, 1.5], y in [1, 3]
  EXPECT_TRUE(b.contains({1.4, 2.9}));
  EXPECT_FALSE(b.contains({1.6, 2.0}));
  EXPECT_FALSE(b.contains({1.0, 3.1}));
  EXPECT_NEAR(b.distance({3.0, 2.0}), 1.5, 1e-12);
  EXPECT_NEAR(b.distance({1.0, 4.0}), 1.0, 1e-12);
  EXPECT_NEAR(b.distance({2.5, 4.0}), std::sqrt(2.0), 1e-12);  // nearest point is the corner (1.5, 3)
}

TEST(Box, RotatedDiamond) {
  const Box b{0.0, 0.0, 2.0, 2.0, 1.0, kPi / 4};  // a 2 x 2 square turned 45 deg: vertices at distance sqrt 2
  EXPECT_TRUE(b.contains({1.3, 0.0}));            // local |x| = |y| = 1.3 / sqrt 2 = 0.92 < 1
  EXPECT_FALSE(b.contains({1.5, 0.0}));           // 1.06 > 1
  EXPECT_NEAR(b.distance({3.0, 0.0}), 3.0 - std::sqrt(2.0), 1e-12);        // to the vertex (sqrt 2, 0)
  EXPECT_NEAR(b.distance({2.0, 2.0}), 2.0 * std::sqrt(2.0) - 1.0, 1e-12);  // along the face normal
  EXPECT_DOUBLE_EQ(b.distance({0.2, -0.3}), 0.0);
}

TEST(HeightGrid, CellCountIsCeilOfExtent) {
  const HeightGrid g({0.0, 0.0, 10.0, 3.0}, 0.1);
  EXPECT_EQ(g.nx(), 100);  // 10 / 0.1 is 100.00000000000001 in floating point: still 100 cells
  EXPECT_EQ(g.ny(), 30);
  const HeightGrid h({0.0, 0.0, 10.05, 2.96}, 0.1);
  EXPECT_EQ(h.nx(), 101);
  EXPECT_EQ(h.ny(), 30);
}

TEST(HeightGrid, RasterizeKnownBoxesExactCellCount) {
  HeightGrid g({0.0, 0.0, 10.0, 10.0}, 0.1);
  // x in [4.5, 5.5]: centres 4.55 .. 5.45 = 10 cells; y in [4.7, 5.3]: centres 4.75 .. 5.25 = 6 cells.
  const Box a{5.0, 5.0, 1.0, 0.6, 0.8, 0.0};
  // Quarter turn of the same box at (2, 2): 6 cells along x, 10 along y.
  const Box b{2.0, 2.0, 1.0, 0.6, 0.5, kPi / 2};
  // Overlaps `a` on x in [5.2, 5.5], y in [4.7, 5.3] (3 x 6 cells) and extends to x = 6.2 (7 more columns).
  const Box c{5.7, 5.0, 1.0, 0.6, 1.2, 0.0};
  g.rasterize({a, b, c});
  int n_a = 0, n_b = 0, n_c = 0;
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix) {
      const float h = g.at(ix, iy);
      n_a += h == 0.8f;
      n_b += h == 0.5f;
      n_c += h == 1.2f;
    }
  EXPECT_EQ(n_a, 60 - 18);  // the taller box c wins on the overlap
  EXPECT_EQ(n_b, 60);
  EXPECT_EQ(n_c, 60);
  EXPECT_FLOAT_EQ(g.sample(4.6, 5.0), 0.8f);
  EXPECT_FLOAT_EQ(g.sample(5.3, 5.0), 1.2f);
  EXPECT_FLOAT_EQ(g.sample(4.4, 5.0), 0.0f);
  EXPECT_FLOAT_EQ(g.sample(-1.0, 5.0), 0.0f);
  EXPECT_FLOAT_EQ(g.sample(5.0, 10.5), 0.0f);
  // [4, 6] x [4, 6] holds 20 x 20 centres; a and c cover x in [4.5, 6.2] clipped to 6 -> 15 columns x 6 rows.
  EXPECT_DOUBLE_EQ(g.occupancy({4.0, 4.0, 6.0, 6.0}), 90.0 / 400.0);
  // Above 1 m only c counts: its columns 5.25 .. 5.95 inside the rectangle, 8 x 6 cells.
  EXPECT_DOUBLE_EQ(g.occupancy({4.0, 4.0, 6.0, 6.0}, 1.0f), 48.0 / 400.0);
}

TEST(DistanceField, ExactAtCellCentresAgainstBruteForce) {
  // The Felzenszwalb-Huttenlocher transform is exact: compare it with the brute-force distance between cell
  // centres on a small grid with scattered occupied cells (float storage: 1e-5 m).
  const double r = 0.25;
  HeightGrid g({0.0, 0.0, 10.0, 7.5}, r);  // 40 x 30 cells
  std::mt19937_64 rng(7);
  std::vector<Box> boxes;
  std::uniform_real_distribution<double> ux(0.0, 10.0), uy(0.0, 7.5);
  for (int k = 0; k < 12; ++k) boxes.push_back({ux(rng), uy(rng), 0.2, 0.2, 1.0, 0.0});
  g.rasterize(boxes);
  std::vector<std::pair<int, int>> occupied;
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix)
      if (g.at(ix, iy) > 0.0f) occupied.emplace_back(ix, iy);
  ASSERT_FALSE(occupied.empty());
  const DistanceField f(g);
  double max_field = 0.0;
  for (int iy = 0; iy < g.ny(); ++iy)
    for (int ix = 0; ix < g.nx(); ++ix) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [ox, oy] : occupied) best = std::min(best, std::hypot(ix - ox, iy - oy) * r);
      EXPECT_NEAR(f.query((ix + 0.5) * r, (iy + 0.5) * r), best, 1e-5) << ix << "," << iy;
      max_field = std::max(max_field, best);
    }
  EXPECT_NEAR(f.max_value(), max_field, 1e-5);
}

TEST(DistanceField, MatchesAnalyticBoxDistance) {
  // Tolerance: 1.5 cells, 0.15 m at r = 0.1. The field measures the distance to occupied cell centres, which
  // sit up to one cell inside a box edge (up to a cell diagonal, 0.14 m, behind a corner), so it overestimates
  // by that much; bilinear interpolation between centres adds a little near corners and lets it underestimate
  // by under half a cell. The worst error seen over 800 random layouts of this kind was 0.148 m.
  const double r = 0.1;
  const double tol = 1.5 * r;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> pos(3.0, 17.0), side(0.5, 2.0), yaw(-kPi, kPi);
  std::vector<Box> boxes;
  for (int k = 0; k < 8; ++k) boxes.push_back({pos(rng), pos(rng), side(rng), side(rng), 1.0, yaw(rng)});
  const Terrain t = make_terrain(boxes, {0.0, 0.0, 20.0, 20.0}, r);
  std::uniform_real_distribution<double> anywhere(0.0, 20.0);
  double max_err = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const Vec2 p(anywhere(rng), anywhere(rng));
    const double err = std::abs(t.distance.query(p.x(), p.y()) - nearest_box_distance(boxes, p));
    max_err = std::max(max_err, err);
    EXPECT_LE(err, tol) << p.transpose();
  }
  RecordProperty("max_abs_error_m", std::to_string(max_err));
}

TEST(DistanceField, OutsideTheGridAddsTheDistanceToTheEdge) {
  const Terrain t = make_terrain({{5.0, 5.0, 1.0, 1.0, 1.0, 0.0}}, {0.0, 0.0, 10.0, 10.0}, 0.1);
  EXPECT_NEAR(t.distance.query(-2.0, 5.0), t.distance.query(0.0, 5.0) + 2.0, 1e-9);
  EXPECT_NEAR(t.distance.query(13.0, 14.0), t.distance.query(10.0, 10.0) + 5.0, 1e-9);
  EXPECT_DOUBLE_EQ(t.distance.query(5.0, 5.0), 0.0);
}

TEST(DistanceField, NoObstacleIsTheLargeFiniteValue) {
  const Terrain t = make_terrain({}, {0.0, 0.0, 4.0, 3.0}, 0.1);
  EXPECT_DOUBLE_EQ(t.distance.query(1.0, 1.0), kNoObstacleDistance);
  EXPECT_DOUBLE_EQ(t.distance.max_value(), kNoObstacleDistance);
  EXPECT_DOUBLE_EQ(DistanceField().query(0.0, 0.0), kNoObstacleDistance);
}

TerrainConfig small_config() {
  TerrainConfig c = testing::paper_config().terrain;
  c.N_C = 6;
  c.rows = 2;
  c.sub_terrain_size = 10.0;
  return c;
}

TEST(CurriculumTerrain, LayoutLevelsAndBounds) {
  const TerrainConfig cfg = small_config();
  std::mt19937_64 rng(1);
  const CurriculumTerrain ct = generate_curriculum_terrain(cfg, rng);
  EXPECT_EQ(ct.levels, 6);
  EXPECT_EQ(ct.rows, 2);
  EXPECT_DOUBLE_EQ(ct.terrain.bounds.max_x, 2 * 3.0 + 6 * 10.0);
  EXPECT_DOUBLE_EQ(ct.terrain.bounds.max_y, 2 * 3.0 + 2 * 10.0);
  const Rect s = ct.sub_terrain(2, 1);
  EXPECT_DOUBLE_EQ(s.min_x, 23.0);
  EXPECT_DOUBLE_EQ(s.max_x, 33.0);
  EXPECT_DOUBLE_EQ(s.min_y, 13.0);
  EXPECT_DOUBLE_EQ(s.max_y, 23.0);
  EXPECT_EQ(ct.level_at({0.5, 5.0}), 0);  // the border belongs to the nearest level
  EXPECT_EQ(ct.level_at({12.9, 5.0}), 0);
  EXPECT_EQ(ct.level_at({13.1, 5.0}), 1);
  EXPECT_EQ(ct.level_at({65.0, 5.0}), 5);
  for (const Box& b : ct.terrain.boxes) {
    const int l = ct.level_at({b.x, b.y});
    EXPECT_GT(l, 0) << "level 0 must stay empty";
    const int row = b.y < 13.0 ? 0 : 1;
    const Rect sub = ct.sub_terrain(l, row);
    EXPECT_GE(b.x - 0.5 * b.size_x, sub.min_x);
    EXPECT_LE(b.x + 0.5 * b.size_x, sub.max_x);
    EXPECT_GE(b.y - 0.5 * b.size_y, sub.min_y);
    EXPECT_LE(b.y + 0.5 * b.size_y, sub.max_y);
    EXPECT_GE(std::min(b.size_x, b.size_y), cfg.s_min);
    EXPECT_LE(std::max(b.size_x, b.size_y), cfg.s_max);
    EXPECT_DOUBLE_EQ(b.height, cfg.H_obs);
    EXPECT_DOUBLE_EQ(b.yaw, 0.0);
  }
}

TEST(CurriculumTerrain, OccupancyPerLevelNearTarget) {
  const TerrainConfig cfg = small_config();
  // Stopping at the box closest to the target leaves at most half a box off; a box of side s_max covers
  // at most (s_max + r)^2 raster area. Bound: one full s_max^2 box plus one raster row of the sub-terrain,
  // as fractions of the sub-terrain area: 1.5^2 / 100 + 0.1 * 10 / 100 = 0.0325.
  const double S = cfg.sub_terrain_size;
  const double tol = cfg.s_max * cfg.s_max / (S * S) + cfg.grid_resolution * S / (S * S);
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    const CurriculumTerrain ct = generate_curriculum_terrain(cfg, rng);
    ASSERT_EQ(ct.target_occupancy.size(), 6u);
    ASSERT_EQ(ct.measured_occupancy.size(), 6u);
    for (int l = 0; l < ct.levels; ++l) {
      EXPECT_NEAR(ct.target_occupancy[l], cfg.D_max * l / 5.0, 1e-12);
      EXPECT_NEAR(ct.measured_occupancy[l], ct.target_occupancy[l], tol) << "level " << l;
      double mean = 0.0;
      for (int row = 0; row < ct.rows; ++row) mean += ct.terrain.height.occupancy(ct.sub_terrain(l, row));
      EXPECT_DOUBLE_EQ(ct.measured_occupancy[l], mean / ct.rows);
    }
    EXPECT_DOUBLE_EQ(ct.measured_occupancy[0], 0.0);
  }
}

TEST(CurriculumTerrain, DenseSubTerrainsFillToTheirDrawnOccupancyFromTheirFirstLevelOn) {
  TerrainConfig cfg = small_config();
  cfg.dense_prob = 1.0;
  cfg.dense_first_level = 3;
  cfg.dense_D[0] = 0.2;
  cfg.dense_D[1] = 0.25;
  const double S = cfg.sub_terrain_size;
  const double tol = cfg.s_max * cfg.s_max / (S * S) + cfg.grid_resolution * S / (S * S);
  std::mt19937_64 rng(3);
  const CurriculumTerrain ct = generate_curriculum_terrain(cfg, rng);
  for (int l = 0; l < ct.levels; ++l) {
    // The level's nominal D_l stays its target; its sub-terrains are filled denser from level 3 on.
    EXPECT_NEAR(ct.target_occupancy[l], cfg.D_max * l / 5.0, 1e-12);
    for (int row = 0; row < ct.rows; ++row) {
      const double occ = ct.terrain.height.occupancy(ct.sub_terrain(l, row));
      if (l < cfg.dense_first_level) {
        EXPECT_NEAR(occ, ct.target_occupancy[l], tol) << "level " << l;
      } else {
        EXPECT_GE(occ, 0.2 - tol) << "level " << l;
        EXPECT_LE(occ, 0.25 + tol) << "level " << l;
      }
    }
  }
}

TEST(CurriculumTerrain, SingleLevelUsesDmax) {
  TerrainConfig cfg = small_config();
  cfg.N_C = 1;
  std::mt19937_64 rng(5);
  const CurriculumTerrain ct = generate_curriculum_terrain(cfg, rng);
  EXPECT_DOUBLE_EQ(ct.target_occupancy.at(0), cfg.D_max);
  EXPECT_GT(ct.measured_occupancy.at(0), 0.0);
}

TEST(CurriculumTerrain, DeterministicGivenTheSeed) {
  const TerrainConfig cfg = small_config();
  std::mt19937_64 a(11), b(11), c(12);
  const CurriculumTerrain ta = generate_curriculum_terrain(cfg, a);
  const CurriculumTerrain tb = generate_curriculum_terrain(cfg, b);
  const CurriculumTerrain tc = generate_curriculum_terrain(cfg, c);
  ASSERT_EQ(ta.terrain.boxes.size(), tb.terrain.boxes.size());
  for (std::size_t i = 0; i < ta.terrain.boxes.size(); ++i) {
    const Box &p = ta.terrain.boxes[i], &q = tb.terrain.boxes[i];
    EXPECT_EQ(p.x, q.x);
    EXPECT_EQ(p.y, q.y);
    EXPECT_EQ(p.size_x, q.size_x);
    EXPECT_EQ(p.size_y, q.size_y);
  }
  EXPECT_EQ(ta.measured_occupancy, tb.measured_occupancy);
  const bool same = ta.terrain.boxes.size() == tc.terrain.boxes.size() &&
                    std::equal(ta.terrain.boxes.begin(), ta.terrain.boxes.end(), tc.terrain.boxes.begin(),
                               [](const Box& p, const Box& q) { return p.x == q.x && p.y == q.y; });
  EXPECT_FALSE(same);
}

TEST(CurriculumTerrain, ReliefPatchesKeepTheBoxesOffAndOnlyTheirCliffsAreObstacles) {
  TerrainConfig cfg = small_config();
  std::mt19937_64 flat_rng(5);
  EXPECT_TRUE(generate_curriculum_terrain(cfg, flat_rng).terrain.relief.empty()) << "prob 0: no relief";
  cfg.relief.prob = 1.0;
  cfg.relief.first_level = 0;
  std::mt19937_64 rng(5);
  const CurriculumTerrain ct = generate_curriculum_terrain(cfg, rng);
  const Terrain& t = ct.terrain;
  ASSERT_FALSE(t.relief.empty());
  int patches = 0;
  for (int l = 0; l < ct.levels; ++l)
    for (int row = 0; row < ct.rows; ++row) {
      const Rect sub = ct.sub_terrain(l, row);
      bool any = false;
      for (double x = sub.min_x + 0.05; x < sub.max_x && !any; x += 0.1)
        for (double y = sub.min_y + 0.05; y < sub.max_y && !any; y += 0.1) any = t.ground.sample(x, y) > 0.0f;
      patches += any ? 1 : 0;
    }
  EXPECT_GE(patches, ct.levels * ct.rows * 3 / 4) << "nearly every sub-terrain holds a patch";
  for (const Box& b : t.boxes) EXPECT_EQ(t.ground.sample(b.x, b.y), 0.0f) << "box at " << b.x << ", " << b.y;
  // Where relief meets relief at most max_step apart (a riser, a ramp) the distance field sees no obstacle.
  int walkable = 0;
  for (const Slab& s : t.relief) {
    const double h = t.ground.sample(s.centre.x(), s.centre.y());
    if (h > cfg.relief.max_step && t.height.sample(s.centre.x(), s.centre.y()) == 0.0f &&
        t.distance.query(s.centre.x(), s.centre.y()) > 0.0)
      ++walkable;
  }
  EXPECT_GT(walkable, 0) << "the top of a patch above max_step is no obstacle";
}

TEST(CurriculumTerrain, StairRidgesInPlaceOfGatesHaveLanesUpOverTheirPlatformAndDown) {
  TerrainConfig cfg = small_config();
  cfg.layout = TerrainLayout::kPassages;
  cfg.passages.first_level = 0;
  cfg.relief.first_level = 0;
  cfg.relief.mound_prob = 0.0;
  cfg.relief.flight_prob = 1.0;
  cfg.relief.replace_gate_prob = 1.0;
  std::mt19937_64 rng(7);
  const CurriculumTerrain ct = generate_curriculum_terrain(cfg, rng);
  int ridges = 0, lanes = 0, on_floor = 0;
  for (const Passage& p : ct.passages) {
    if (!p.relief) continue;
    ++ridges;
    EXPECT_GE(p.gap, cfg.relief.width[0]);
    EXPECT_LE(p.gap, cfg.relief.width[1]);
    for (const auto& lane : p.lanes) {
      ++lanes;
      ASSERT_GE(lane.size(), 3u);
      // Its middle waypoint on the platform, no obstacle; its ends off the ridge (on the floor unless a
      // neighbouring sub-terrain's patch reaches there).
      on_floor += ct.terrain.ground.sample(lane.front().x(), lane.front().y()) == 0.0f &&
                  ct.terrain.ground.sample(lane[2].x(), lane[2].y()) == 0.0f;
      EXPECT_GE(ct.terrain.ground.sample(lane[1].x(), lane[1].y()), cfg.relief.rise[0] - 1e-6);
      EXPECT_GT(ct.terrain.distance.query(lane[1].x(), lane[1].y()), 0.0) << "the platform is no obstacle";
    }
  }
  EXPECT_GE(ridges, ct.levels * ct.rows / 2) << "most sub-terrains hold a ridge with lanes";
  EXPECT_EQ(ct.relief_stair_ridges, ridges);
  EXPECT_EQ(ct.relief_mounds + ct.relief_ramp_ridges, 0);
  EXPECT_GE(lanes, ridges * cfg.passages.lanes_per_gate / 2);
  EXPECT_GE(on_floor, lanes * 3 / 4);
  for (int l = 0; l < ct.levels; ++l) EXPECT_EQ(ct.passage_gap(l), 0.0) << "a ridge is no gate, and no gate is left";
  // Without patches in place of the gates every sub-terrain holds a gate and no passage is a ridge.
  cfg.relief.replace_gate_prob = 0.0;
  std::mt19937_64 rng2(7);
  const CurriculumTerrain gated = generate_curriculum_terrain(cfg, rng2);
  EXPECT_GE(static_cast<int>(gated.passages.size()), ct.levels * ct.rows);
  for (const Passage& p : gated.passages) EXPECT_FALSE(p.relief);
}

TEST(CurriculumTerrain, LevelScaledReliefStartsAtTheRangesLowerEnds) {
  TerrainConfig cfg = small_config();
  cfg.relief.prob = 1.0;
  cfg.relief.first_level = 0;
  cfg.relief.mound_prob = 1.0;
  cfg.relief.level_scaled = true;
  std::mt19937_64 rng(3);
  const CurriculumTerrain ct = generate_curriculum_terrain(cfg, rng);
  const auto highest = [&](int level) {
    float top = 0.0f;
    for (int row = 0; row < ct.rows; ++row) {
      const Rect sub = ct.sub_terrain(level, row);
      for (double x = sub.min_x + 0.05; x < sub.max_x; x += 0.1)
        for (double y = sub.min_y + 0.05; y < sub.max_y; y += 0.1) top = std::max(top, ct.terrain.ground.sample(x, y));
    }
    return top;
  };
  // Level 0: the fewest steps of the lowest rise; the last level draws from the whole ranges.
  const double lowest_mound = std::lround(cfg.relief.steps[0]) * cfg.relief.rise[0];
  EXPECT_GT(highest(0), 0.0f);
  EXPECT_LE(highest(0), lowest_mound + 1e-6);
  EXPECT_GT(highest(ct.levels - 1), lowest_mound + 0.05);
}

}  // namespace
}  // namespace tandem
