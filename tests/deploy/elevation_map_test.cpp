#include "deploy/elevation_map.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace tandem {
namespace {

TEST(ElevationMap, StartsEmptyAndTakesTheScansHighestSample) {
  ElevationMap m(1.0, 0.1);  // 11 x 11 cells (odd), origin (-0.55, -0.55)
  EXPECT_EQ(m.cells_per_side(), 11);
  EXPECT_NEAR(m.origin().x(), -0.55, 1e-12);
  EXPECT_TRUE(std::isnan(m.height_at({0.0, 0.0})));
  EXPECT_EQ(m.integrate({{0.01, 0.01, 0.3f}, {0.02, -0.02, 0.5f}, {9.0, 0.0, 1.0f}, {0.2, 0.2, NAN}}), 2);
  EXPECT_FLOAT_EQ(m.height_at({0.0, 0.0}), 0.5f);  // both samples share the centre cell: the max
  // A later scan replaces older data, even when lower (a box that moved away).
  m.integrate({{0.0, 0.0, 0.1f}});
  EXPECT_FLOAT_EQ(m.height_at({0.0, 0.0}), 0.1f);
}

TEST(ElevationMap, MaxFilterFillsEmptyCellsFromTheirNeighbours) {
  ElevationMap m(1.0, 0.1);
  // Measured: centre cell (5, 5) at 0.2, cell (7, 5) at 0.9. Cell (6, 5) is empty: within 0.1 m both are at
  // distance 1 cell -> the highest, 0.9. Cell (5, 7) (2 cells from the centre, sqrt(8) from (7, 5)) with radius 0.2:
  // only the centre cell (distance 2) counts -> 0.2. Cell (0, 0) with radius 0.2: nothing -> NaN.
  m.integrate({{0.0, 0.0, 0.2f}, {0.2, 0.0, 0.9f}});
  EXPECT_FLOAT_EQ(m.filtered_height_at({0.1, 0.0}, 0.1), 0.9f);
  EXPECT_FLOAT_EQ(m.filtered_height_at({0.0, 0.2}, 0.2), 0.2f);
  EXPECT_TRUE(std::isnan(m.filtered_height_at({-0.5, -0.5}, 0.2)));
  // A measured cell keeps its own value, even next to a higher one.
  EXPECT_FLOAT_EQ(m.filtered_height_at({0.0, 0.0}, 0.5), 0.2f);
  // The whole-map filter agrees with the point query everywhere.
  const ElevationMap f = m.max_filtered(0.2);
  for (int iy = 0; iy < 11; ++iy)
    for (int ix = 0; ix < 11; ++ix) {
      const Vec2 c = m.origin() + Vec2((ix + 0.5) * 0.1, (iy + 0.5) * 0.1);
      const float a = f.at(ix, iy), b = m.filtered_height_at(c, 0.2);
      EXPECT_TRUE((std::isnan(a) && std::isnan(b)) || a == b) << ix << "," << iy;
    }
}

TEST(ElevationMap, RecentreShiftsByWholeCellsAndDropsWhatLeaves) {
  ElevationMap m(1.0, 0.1);
  m.integrate({{0.0, 0.0, 0.4f}, {-0.5, 0.0, 0.7f}});
  m.recentre({0.32, 0.0});  // the centre cell moves by 3 cells along x
  EXPECT_NEAR(m.origin().x(), -0.25, 1e-12);
  EXPECT_FLOAT_EQ(m.height_at({0.0, 0.0}), 0.4f);     // kept, same world cell
  EXPECT_TRUE(std::isnan(m.height_at({-0.5, 0.0})));  // left the map
  EXPECT_TRUE(std::isnan(m.height_at({0.8, 0.0})));   // entered empty
}

TEST(ElevationMap, MergedSubmapReadsEachRobotsOwnSide) {
  // A 3 x 3 submap at 1 m (points at x, y in {-1, 0, 1}), object at the origin, yaw 0. Agent 1's map says 0.1
  // everywhere, agent 2's 0.3 except 0.6 at (0, 0); agent 2's odometry frame is shifted by (0, 1) in world.
  ObsLayout layout;
  layout.nx = 3;
  layout.ny = 3;
  layout.h_res = 1.0;
  ElevationMap a(4.0, 0.5), b(4.0, 0.5);
  std::vector<HeightSample> sa, sb;
  for (double x = -1.75; x < 2.0; x += 0.5)
    for (double y = -1.75; y < 2.0; y += 0.5) {
      sa.push_back({x, y, 0.1f});
      sb.push_back({x, y, 0.3f});
    }
  sb.push_back({0.0, -1.0, 0.6f});  // world (0, 0) in agent 2's odometry frame; the later sample in the scan wins
  a.integrate(sa);
  b.integrate(sb);
  std::vector<float> z(9);
  const int unknown =
      merged_submap(layout, {0, 0, 0}, {PlacedMap{&a, {0, 0, 0}}, PlacedMap{&b, {0, 1, 0}}}, 0.0, -1.0f, z.data());
  EXPECT_EQ(unknown, 0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_FLOAT_EQ(z[i * 3 + 0], 0.1f) << i;  // y = -1: agent 1's side
    EXPECT_FLOAT_EQ(z[i * 3 + 2], 0.3f) << i;  // y = +1: agent 2's side
  }
  EXPECT_FLOAT_EQ(z[1 * 3 + 1], 0.6f);  // the bar's line: the higher of both
  EXPECT_FLOAT_EQ(z[0 * 3 + 1], 0.3f);
  // Rotated by pi/2, the object's y-axis points along world -x: (i, j) = (1, 0) (object y = -1) is world (1, 0).
  std::vector<float> r(9);
  ElevationMap c(4.0, 0.5);
  c.integrate({{1.0, 0.0, 0.8f}});
  merged_submap(layout, {0, 0, std::numbers::pi / 2}, {PlacedMap{&c, {0, 0, 0}}, PlacedMap{&b, {0, 1, 0}}}, 0.0, -1.0f,
                r.data());
  EXPECT_FLOAT_EQ(r[1 * 3 + 0], 0.8f);
  EXPECT_FLOAT_EQ(r[0 * 3 + 0], -1.0f);  // empty in agent 1's map: unknown
}

}  // namespace
}  // namespace tandem
