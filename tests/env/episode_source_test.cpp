#include "env/episode_source.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "support/test_config.h"

namespace tandem {
namespace {

TEST(BoxIndex, FindsExactlyTheBoxesInRangeNearestFirst) {
  const std::vector<Box> boxes = {{0, 0, 1, 1, 1, 0}, {5, 0, 1, 1, 1, 0}, {2, 0, 1, 1, 1, 0}, {0, 9, 2, 2, 1, 0}};
  const BoxIndex index(boxes, 1.5);
  std::vector<std::pair<double, int>> out;
  index.query({0.0, 0.0}, 2.0, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].second, 0);
  EXPECT_EQ(out[1].second, 2);
  EXPECT_NEAR(out[1].first, 1.5, 1e-12);
  index.query({0.0, 7.5}, 0.5, out);  // the 2 m box's face is at y = 8: 0.5 away
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].second, 3);
}

TEST(SystemClearance, MeasuresTheNearestPartOfTheSystem) {
  const SystemConfig sys = testing::paper_config().system;
  const Terrain t = make_terrain({Box{3.0, 0.0, 1.0, 1.0, 1.0, 0.0}}, Rect{-5, -5, 8, 5}, 0.05);
  // Bar along world y through the origin, the box face at x = 2.5 for |y| <= 0.5: the bar is 2.47 m
  // clear (2.5 minus its radius), the bases at (0, +-1) hypot(2.5, 0.5) minus their half-diagonal (0.515 m).
  // Tolerance: the distance field's 1.5-cell error at 0.05 m cells.
  const double r_base = 0.5 * std::hypot(sys.base_length, sys.base_width);
  EXPECT_NEAR(system_clearance(t, SE2{0, 0, 0}, sys), std::hypot(2.5, 0.5) - r_base, 0.08);
  // Turned +90 degrees, object y is world -x: base 1 sits at (1, 0), 1.5 m from the face.
  EXPECT_NEAR(system_clearance(t, SE2{0, 0, std::numbers::pi / 2}, sys), 1.5 - r_base, 0.08);
}

TEST(CurriculumSource, EpisodesStartOnTheirLevelAndClearOfBoxes) {
  const Config cfg = testing::small_config();
  const CurriculumSource src(cfg, cfg.seed);
  EXPECT_EQ(src.num_levels(), cfg.terrain.N_C);
  std::mt19937 rng(2);
  int clear = 0;
  for (int k = 0; k < 60; ++k) {
    const int level = k % cfg.terrain.N_C;
    const EpisodeSpec e = src.sample(level, rng);
    ASSERT_GE(e.path.size(), 2u);
    EXPECT_GE(e.path_length, cfg.paths.l_min);
    EXPECT_LE(e.path_length, cfg.paths.l_max);
    EXPECT_EQ(src.curriculum().level_at(e.path[0]), e.level);
    EXPECT_NEAR((e.start.position() - e.path[0]).norm(), 0.0, 1e-12);
    clear += system_clearance(src.terrain(), e.start, cfg.system) > 0.0;
  }
  EXPECT_GE(clear, 55) << "the spawn yaw search keeps the whole system clear almost always";
}

TEST(ScenarioSource, JittersTheStartWithinBounds) {
  const Config cfg = testing::paper_config();
  const ScenarioSource src(cfg, load_scenario(testing::repo_path("configs/scenarios/boxes.yaml")));
  std::mt19937 rng(9);
  for (int k = 0; k < 50; ++k) {
    const EpisodeSpec e = src.sample(0, rng);
    EXPECT_LE(std::abs(e.start.x), cfg.spawn.pos_jitter + 1e-12);
    EXPECT_LE(std::abs(e.start.y), cfg.spawn.pos_jitter + 1e-12);
    EXPECT_LE(std::abs(e.start.yaw), cfg.spawn.yaw_jitter_deg * std::numbers::pi / 180.0 + 1e-12);
    ASSERT_EQ(e.path.size(), 3u);
    EXPECT_DOUBLE_EQ(e.duration_s, 70.0);
  }
  EXPECT_EQ(src.terrain().boxes.size(), 3u);
}

TEST(ScenarioSource, TooManyMovingBoxesForTheSlotsIsAUserError) {
  Config cfg = testing::paper_config();
  cfg.sim.box_slots = 0;
  const Scenario dynamic = load_scenario(testing::repo_path("configs/scenarios/dynamic.yaml"));
  EXPECT_THROW(ScenarioSource(cfg, dynamic), UserError);
}

}  // namespace
}  // namespace tandem
