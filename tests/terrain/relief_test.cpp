#include "terrain/relief.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "terrain/terrain.h"

namespace tandem {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(Slab, LevelBlockTopCoversItsFootprintOnly) {
  Slab s;
  s.centre = {1.0, 2.0, 0.25};
  s.half = {0.5, 0.25, 0.25};
  ASSERT_TRUE(s.top_height(1.4, 2.2).has_value());
  EXPECT_NEAR(*s.top_height(1.4, 2.2), 0.5, 1e-12);
  EXPECT_FALSE(s.top_height(1.6, 2.0).has_value());
  EXPECT_FALSE(s.top_height(1.0, 2.3).has_value());
}

TEST(Slab, YawTurnsTheFootprint) {
  Slab s;
  s.centre = {0.0, 0.0, 0.1};
  s.half = {1.0, 0.1, 0.1};
  s.yaw = 0.5 * kPi;  // long side along world y
  EXPECT_TRUE(s.top_height(0.0, 0.9).has_value());
  EXPECT_FALSE(s.top_height(0.9, 0.0).has_value());
}

TEST(Slab, QuaternionOfYawAndPitch) {
  Slab s;
  s.yaw = 0.5 * kPi;
  const Eigen::Vector4d q = s.quaternion();  // a quarter turn about z: (cos 45, 0, 0, sin 45)
  EXPECT_NEAR(q[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(q[3], std::sqrt(0.5), 1e-12);
  s.yaw = 0.0;
  s.pitch = 0.3;  // +x end raised: the slab's x axis points up at 0.3 rad
  const Eigen::Vector3d x = s.rotation().col(0);
  EXPECT_NEAR(x.z(), std::sin(0.3), 1e-12);
  EXPECT_NEAR(x.x(), std::cos(0.3), 1e-12);
}

TEST(Ramp, TopFaceRisesLinearlyFromItsLowEdge) {
  const RampSpec r{1.0, 0.0, 0.0, 2.0, 1.0, 0.0, 0.5};  // from x = 1 to 3, 0 -> 0.5 m
  const Slab s = ramp_slab(r);
  EXPECT_NEAR(s.pitch, std::atan2(0.5, 2.0), 1e-12);
  for (double x : {1.05, 1.5, 2.0, 2.95}) {
    ASSERT_TRUE(s.top_height(x, 0.3).has_value()) << x;
    EXPECT_NEAR(*s.top_height(x, 0.3), 0.25 * (x - 1.0), 1e-9) << x;
  }
  EXPECT_FALSE(s.top_height(0.9, 0.0).has_value());
  EXPECT_FALSE(s.top_height(2.0, 0.6).has_value());
  // The high edge's underside reaches kRampUnderside below the floor.
  const Eigen::Vector3d high_bottom = s.centre + s.rotation() * Eigen::Vector3d(s.half.x(), 0.0, -s.half.z());
  EXPECT_NEAR(high_bottom.z(), -kRampUnderside, 1e-9);
}

TEST(Ramp, DescendingRampAlongMinusY) {
  const RampSpec r{0.0, 0.0, -0.5 * kPi, 2.0, 1.0, 0.4, 0.0};  // walking -y from a 0.4 m platform down to 0
  const std::vector<Slab> slabs = {ramp_slab(r)};
  EXPECT_NEAR(relief_height(slabs, 0.0, -0.5), 0.3, 1e-9);
  EXPECT_NEAR(relief_height(slabs, 0.0, -1.5), 0.1, 1e-9);
  EXPECT_NEAR(relief_height(slabs, 0.0, 0.5), 0.0, 1e-12);  // behind its start: the floor
}

TEST(Stairs, TreadsStepUpByTheirRise) {
  const StairsSpec st{0.0, 0.0, 0.0, 1.2, 0.3, 0.12, 0.0, 6};
  const std::vector<Slab> slabs = stairs_slabs(st);
  ASSERT_EQ(slabs.size(), 6u);
  EXPECT_NEAR(relief_height(slabs, -0.1, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(relief_height(slabs, 0.15, 0.0), 0.12, 1e-12);
  EXPECT_NEAR(relief_height(slabs, 0.45, 0.0), 0.24, 1e-12);
  EXPECT_NEAR(relief_height(slabs, 1.75, 0.5), 0.72, 1e-12);
  EXPECT_NEAR(relief_height(slabs, 1.85, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(relief_height(slabs, 0.45, 0.7), 0.0, 1e-12);  // beside the flight
}

TEST(Stairs, DownFromAPlatformLeavesOutTheFloorTread) {
  const StairsSpec st{0.0, 0.0, 0.0, 1.0, 0.3, -0.12, 0.36, 3};  // 0.24, 0.12, then the floor
  const std::vector<Slab> slabs = stairs_slabs(st);
  ASSERT_EQ(slabs.size(), 2u);
  EXPECT_NEAR(relief_height(slabs, 0.15, 0.0), 0.24, 1e-12);
  EXPECT_NEAR(relief_height(slabs, 0.45, 0.0), 0.12, 1e-12);
  EXPECT_NEAR(relief_height(slabs, 0.75, 0.0), 0.0, 1e-12);
}

TEST(Landing, IsASolidBlockTurnedByItsYaw) {
  const Slab s = landing_slab({2.0, 1.0, 0.25 * kPi, 2.0, 1.0, 0.6});
  const std::vector<Slab> slabs = {s};
  EXPECT_NEAR(relief_height(slabs, 2.0, 1.0), 0.6, 1e-12);
  EXPECT_NEAR(relief_height(slabs, 2.0 + 0.9 * std::cos(0.25 * kPi), 1.0 + 0.9 * std::sin(0.25 * kPi)), 0.6, 1e-12);
  EXPECT_NEAR(relief_height(slabs, 2.9, 1.0), 0.0, 1e-12);
}

TEST(Ridge, StairRidgeClimbsAsManyRisersAsItDescends) {
  // 3 risers of 0.1 each way: treads [-1.1, -0.8] 0.1, [-0.8, -0.5] 0.2, landing [-0.5, 0.5] 0.3, then 0.2, 0.1.
  const std::vector<Slab> slabs = stair_ridge(Vec2::Zero(), 0.0, 3, 0.1, 0.3, 1.0, 2.0);
  ASSERT_EQ(slabs.size(), 5u);
  const double xs[] = {-1.2, -0.95, -0.65, 0.0, 0.65, 0.95, 1.2};
  const double zs[] = {0.0, 0.1, 0.2, 0.3, 0.2, 0.1, 0.0};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(relief_height(slabs, xs[i], 0.0), zs[i], 1e-12) << "x = " << xs[i];
  EXPECT_NEAR(relief_height(slabs, 0.0, 1.05), 0.0, 1e-12);  // beyond its width: the floor
  // Turned by 90 deg it runs along y.
  EXPECT_NEAR(relief_height(stair_ridge(Vec2(1.0, 2.0), 0.5 * kPi, 3, 0.1, 0.3, 1.0, 2.0), 1.0, 2.65), 0.2, 1e-12);
}

TEST(Ridge, OneRiserIsALandingAlone) {
  const std::vector<Slab> slabs = stair_ridge(Vec2::Zero(), 0.0, 1, 0.15, 0.3, 1.0, 2.0);
  ASSERT_EQ(slabs.size(), 1u);
  EXPECT_NEAR(relief_height(slabs, 0.4, 0.0), 0.15, 1e-12);
  EXPECT_NEAR(relief_height(slabs, 0.6, 0.0), 0.0, 1e-12);
}

TEST(Ridge, RampRidgeRisesToItsPlatformAndBack) {
  const std::vector<Slab> slabs = ramp_ridge(Vec2::Zero(), 0.0, 2.0, 1.0, 3.0, 0.4);
  EXPECT_NEAR(relief_height(slabs, -1.5, 0.0), 0.2, 1e-9);  // half way up the 2 m ramp from x = -2.5
  EXPECT_NEAR(relief_height(slabs, 0.0, 0.0), 0.4, 1e-9);
  EXPECT_NEAR(relief_height(slabs, 2.0, 0.0), 0.1, 1e-9);  // three quarters down
  EXPECT_NEAR(relief_height(slabs, 0.0, 1.6), 0.0, 1e-12);
}

TEST(Relief, GroundIsLevelOnALandingAndNotOnItsStairs) {
  HeightGrid ground(Rect{-2.0, -2.0, 4.0, 2.0}, 0.05);
  rasterize_relief(stairs_slabs({0.0, 0.0, 0.0, 2.0, 0.3, 0.1, 0.0, 3}), ground);  // treads to x = 0.9
  rasterize_relief({landing_slab({2.0, 0.0, 0.0, 2.2, 2.0, 0.3})}, ground);        // its top x in [0.9, 3.1]
  EXPECT_TRUE(ground_level_at(ground, SE2{-1.0, 0.0, 0.0}, 0.45, 0.03));           // the floor before the stairs
  EXPECT_FALSE(ground_level_at(ground, SE2{0.45, 0.0, 0.0}, 0.45, 0.03));          // on the treads
  EXPECT_TRUE(ground_level_at(ground, SE2{2.0, 0.0, 0.0}, 0.45, 0.03));            // on the landing
  // Turned across the flight, the probes to its sides straddle the risers: not level.
  EXPECT_FALSE(ground_level_at(ground, SE2{0.45, 0.0, 0.5 * kPi}, 0.45, 0.03));
  EXPECT_TRUE(ground_level_at(ground, SE2{0.45, 0.0, 0.0}, 0.45, 0.25)) << "a tolerance above two risers";
}

TEST(Relief, RasterizeRaisesCellsToTheEnvelope) {
  HeightGrid grid(Rect{0.0, -1.0, 2.0, 1.0}, 0.1);
  grid.rasterize({Box{1.75, 0.0, 0.5, 0.5, 1.0, 0.0}});  // a box on the last treads: it stays the higher
  rasterize_relief(stairs_slabs({0.0, 0.0, 0.0, 1.0, 0.5, 0.1, 0.0, 4}), grid);
  EXPECT_FLOAT_EQ(grid.sample(0.25, 0.0), 0.1f);
  EXPECT_FLOAT_EQ(grid.sample(1.25, 0.0), 0.3f);
  EXPECT_FLOAT_EQ(grid.sample(1.75, 0.0), 1.0f);
  EXPECT_FLOAT_EQ(grid.sample(0.25, 0.8), 0.0f);
}

TEST(ReliefTile, SlopeIsABowlAtItsSlope) {
  ReliefTileParams p;
  p.slope_deg = 20.0;
  std::mt19937 rng(1);
  const std::vector<Slab> slabs = relief_tile(ReliefTileType::kSlope, p, rng);
  ASSERT_EQ(slabs.size(), 4u);
  const double s = std::tan(20.0 * kPi / 180.0);
  EXPECT_NEAR(relief_height(slabs, 0.0, 0.0), 0.0, 1e-9);
  EXPECT_NEAR(relief_height(slabs, 2.0, 0.5), 2.0 * s, 1e-9);
  EXPECT_NEAR(relief_height(slabs, -1.0, -3.0), 3.0 * s, 1e-9);
  EXPECT_NEAR(relief_height(slabs, 2.5, -2.5), 2.5 * s, 1e-9);
}

TEST(ReliefTile, StairsUpIsAPitAndStairsDownAMound) {
  ReliefTileParams p;
  p.stair_rise = 0.1;
  p.stair_run = 0.3;
  p.stair_steps = 5;
  std::mt19937 rng(1);
  const std::vector<Slab> pit = relief_tile(ReliefTileType::kStairsUp, p, rng);
  EXPECT_EQ(pit.size(), 20u);
  EXPECT_NEAR(relief_height(pit, 0.5, 0.5), 0.0, 1e-12);     // the centre's 2 m square
  EXPECT_NEAR(relief_height(pit, 1.15, 0.0), 0.1, 1e-12);    // ring 1 from 1.0 to 1.3 m
  EXPECT_NEAR(relief_height(pit, -0.2, -1.45), 0.2, 1e-12);  // ring 2 from 1.3 to 1.6 m
  EXPECT_NEAR(relief_height(pit, 1.95, 1.95), 0.4, 1e-12);   // ring 4 along both axes
  EXPECT_NEAR(relief_height(pit, 3.9, 0.0), 0.5, 1e-12);     // the last ring runs to the edge
  const std::vector<Slab> mound = relief_tile(ReliefTileType::kStairsDown, p, rng);
  EXPECT_EQ(mound.size(), 5u);
  EXPECT_NEAR(relief_height(mound, 0.0, 0.0), 0.5, 1e-12);
  EXPECT_NEAR(relief_height(mound, 1.15, 0.0), 0.4, 1e-12);
  EXPECT_NEAR(relief_height(mound, 0.0, -2.15), 0.1, 1e-12);
  EXPECT_NEAR(relief_height(mound, 2.5, 0.0), 0.0, 1e-12);
}

TEST(ReliefTile, RoughBlocksStayOnTheTileBelowTheirHeight) {
  ReliefTileParams p;
  p.rough_height = 0.06;
  p.rough_blocks = 30;
  std::mt19937 rng(7);
  const std::vector<Slab> blocks = relief_tile(ReliefTileType::kRough, p, rng);
  ASSERT_EQ(blocks.size(), 30u);
  for (const Slab& b : blocks) {
    EXPECT_LE(2.0 * b.half.z(), 0.06 + 1e-12);
    EXPECT_GE(2.0 * b.half.z(), 0.25 * 0.06 - 1e-12);
    EXPECT_LE(std::abs(b.centre.x()) + b.half.x(), 4.0 + 1e-9);
    EXPECT_LE(std::abs(b.centre.y()) + b.half.y(), 4.0 + 1e-9);
  }
  std::mt19937 again(7);
  EXPECT_EQ(relief_tile(ReliefTileType::kRough, p, again)[3].centre, blocks[3].centre);
  EXPECT_TRUE(relief_tile(ReliefTileType::kFlat, p, again).empty());
}

}  // namespace
}  // namespace tandem
