#include "env/curriculum.h"

#include <gtest/gtest.h>

#include <set>

namespace tandem {
namespace {

TEST(PathProgress, ArcLengthPlusProjection) {
  // An L-shaped path: 4 m along x, then 4 m along y (total 8 m).
  const std::vector<Vec2> path = {{0, 0}, {4, 0}, {4, 4}};
  EXPECT_NEAR(path_progress(path, 1, {0, 0}), 0.0, 1e-12);
  EXPECT_NEAR(path_progress(path, 1, {2, 1}), 2.0 / 8.0, 1e-12);
  EXPECT_NEAR(path_progress(path, 1, {-3, 0}), 0.0, 1e-12) << "behind the start projects to 0";
  EXPECT_NEAR(path_progress(path, 2, {4.3, 1}), 5.0 / 8.0, 1e-12);
  EXPECT_NEAR(path_progress(path, 3, {0, 0}), 1.0, 1e-12) << "past the last waypoint";
}

TEST(NextLevel, PromoteDemoteStay) {
  const CurriculumConfig cfg{4, 0.5, 0.25};
  std::mt19937 rng(0);
  EXPECT_EQ(next_level(3, 0.6, 10, cfg, rng), 4);
  EXPECT_EQ(next_level(3, 0.5, 10, cfg, rng), 3) << "exactly half is not 'more than half'";
  EXPECT_EQ(next_level(3, 0.3, 10, cfg, rng), 3);
  EXPECT_EQ(next_level(3, 0.2, 10, cfg, rng), 2);
  EXPECT_EQ(next_level(0, 0.0, 10, cfg, rng), 0);
}

TEST(NextLevel, ATopLevelSystemGoesToARandomLevel) {
  const CurriculumConfig cfg{4, 0.5, 0.25};
  std::mt19937 rng(3);
  std::set<int> seen;
  for (int k = 0; k < 200; ++k) {
    const int l = next_level(9, 1.0, 10, cfg, rng);
    ASSERT_GE(l, 0);
    ASSERT_LT(l, 10);
    seen.insert(l);
  }
  EXPECT_GE(seen.size(), 8u) << "spread over the levels";
}

}  // namespace
}  // namespace tandem
