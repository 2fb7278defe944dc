#include "env/observation.h"

#include <gtest/gtest.h>

#include <numbers>

#include "support/test_config.h"

namespace tandem {
namespace {

TEST(ObsLayout, PaperSizes) {
  const ObsLayout l = ObsLayout::from_config(testing::paper_config().observation);
  EXPECT_EQ(l.nx, 14);  // 4.0 m / 0.3 m -> 13 intervals, 14 points
  EXPECT_EQ(l.ny, 21);  // 6.0 m / 0.3 m -> 20 intervals, 21 points
  EXPECT_EQ(l.dim(), 19 + 14 * 21);
  EXPECT_EQ(static_cast<int>(l.names().size()), l.dim());
  EXPECT_EQ(l.names()[ObsLayout::kPsi2], "psi_obj_base2");
  EXPECT_EQ(l.names()[ObsLayout::kHeightMap + 21 + 2], "z[1,2]");
  // Centred and symmetric: first and last points mirror each other.
  EXPECT_NEAR(l.point_in_obj(0, 0).x(), -1.95, 1e-12);
  EXPECT_NEAR(l.point_in_obj(13, 20).x(), 1.95, 1e-12);
  EXPECT_NEAR(l.point_in_obj(0, 0).y(), -3.0, 1e-12);
  EXPECT_NEAR(l.point_in_obj(0, 10).y(), 0.0, 1e-12);
}

TEST(HeightMap, SeesABoxAheadAndTurnsWithTheObject) {
  const ObsLayout l = ObsLayout::from_config(testing::paper_config().observation);
  const Terrain t = make_terrain({Box{1.5, 0.0, 0.6, 0.6, 1.0, 0.0}}, Rect{-5, -5, 5, 5}, 0.1);
  std::vector<float> z(l.height_points());
  auto at = [&](const Vec2& p_obj) {
    // Index of the point nearest p_obj.
    const int i = static_cast<int>(std::lround(p_obj.x() / l.h_res + 0.5 * (l.nx - 1)));
    const int j = static_cast<int>(std::lround(p_obj.y() / l.h_res + 0.5 * (l.ny - 1)));
    return z[i * l.ny + j];
  };
  sample_height_map(l, SE2{0, 0, 0}, t, {}, z.data());
  EXPECT_FLOAT_EQ(at({1.35, 0.0}), 1.0f);  // the box centre is 1.5 m ahead along object x
  EXPECT_FLOAT_EQ(at({-1.35, 0.0}), 0.0f);
  // Turn the object by +90 degrees: world +x is now object -y.
  sample_height_map(l, SE2{0, 0, std::numbers::pi / 2}, t, {}, z.data());
  EXPECT_FLOAT_EQ(at({0.0, -1.5}), 1.0f);
  EXPECT_FLOAT_EQ(at({1.35, 0.0}), 0.0f);
  // A moving box counts as well.
  sample_height_map(l, SE2{0, 0, 0}, t, {Box{-1.5, 0.0, 0.6, 0.6, 0.7, 0.0}}, z.data());
  EXPECT_FLOAT_EQ(at({-1.35, 0.0}), 0.7f);
}

TEST(HeightMap, AugmentationIsOffWhenItsKnobsAreZeroAndShowsTheBarWhenCertain) {
  ObservationConfig cfg = testing::paper_config().observation;
  const ObsLayout l = ObsLayout::from_config(cfg);
  cfg.noise_height = 0.0;
  cfg.height_outlier_prob = 0.0;
  cfg.bar_artifact_prob = 0.0;
  std::vector<float> z(l.height_points(), 0.0f);
  std::mt19937 rng(1);
  augment_height_map(l, cfg, 1.0, 2.0, rng, z.data());
  for (float h : z) ASSERT_EQ(h, 0.0f);
  cfg.bar_artifact_prob = 1.0;
  augment_height_map(l, cfg, 1.0, 2.0, rng, z.data());
  int raised = 0;
  for (float h : z) raised += h > 0.0f;
  EXPECT_EQ(raised, 7);  // the cells with |y| <= L/2 = 1.0 m at 0.3 m spacing: y = -0.9 ... 0.9
}

}  // namespace
}  // namespace tandem
