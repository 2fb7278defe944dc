#include "env/episode_source.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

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

TEST(GoalFitYaw, IsTheYawOfMostClearanceWhereFewYawsFit) {
  const SystemConfig sys = testing::paper_config().system;
  const double r_base = 0.5 * std::hypot(sys.base_length, sys.base_width);
  // A wall along y whose face is at x = 1. A waypoint 0.6 m + the base disc before it keeps 0.6 m with the bar along y
  // (object yaw 0); turned by theta a base is sin(theta) nearer the face, so 0.05 m is kept up to 33 deg either way:
  // 13 of 36 yaws fit, fewer than half, and yaw 0 is asked for.
  const Terrain wall = make_terrain({Box{1.5, 0.0, 1.0, 8.0, 1.0, 0.0}}, Rect{-6, -6, 4, 6}, 0.05);
  const std::optional<double> yaw = goal_fit_yaw(wall, {1.0 - 0.6 - r_base, 0.0}, sys, 36, 0.05, 0.5);
  ASSERT_TRUE(yaw);
  EXPECT_NEAR(*yaw, 0.0, 1e-12);
  // 1.3 m from the face, up to 56 deg fits: 23 of 36 yaws, more than half, so none is asked for; nor far from it,
  // nor where no yaw fits (the bar's centre 0.1 m from the face).
  EXPECT_FALSE(goal_fit_yaw(wall, {1.0 - 1.3, 0.0}, sys, 36, 0.05, 0.5));
  EXPECT_TRUE(goal_fit_yaw(wall, {1.0 - 1.3, 0.0}, sys, 36, 0.05, 0.7)) << "a looser share asks again";
  EXPECT_FALSE(goal_fit_yaw(wall, {-4.0, 0.0}, sys, 36, 0.05, 0.5));
  EXPECT_FALSE(goal_fit_yaw(wall, {0.9, 0.0}, sys, 36, 0.05, 0.5));
  // A bay 3.2 m wide along x (walls at y = +-1.6) with its back at x = 1: the bar must lie across it, along y...
  const Terrain bay = make_terrain(
      {Box{1.5, 0.0, 1.0, 8.0, 1.0, 0.0}, Box{0.0, 2.1, 2.0, 1.0, 1.0, 0.0}, Box{0.0, -2.1, 2.0, 1.0, 1.0, 0.0}},
      Rect{-6, -6, 4, 6}, 0.05);
  const std::optional<double> in_bay = goal_fit_yaw(bay, {0.3, 0.0}, sys, 36, 0.05, 0.5);
  ASSERT_TRUE(in_bay);
  EXPECT_LT(std::min(*in_bay, std::numbers::pi - *in_bay), 0.2) << "within a few samples of yaw 0 (mod pi)";
  // ... and in a 1.2 m corridor along x, along it (yaw pi / 2: object y along world -x).
  const Terrain corridor =
      make_terrain({Box{0.0, 1.1, 8.0, 1.0, 1.0, 0.0}, Box{0.0, -1.1, 8.0, 1.0, 1.0, 0.0}}, Rect{-6, -6, 6, 6}, 0.05);
  const std::optional<double> along = goal_fit_yaw(corridor, {0.0, 0.0}, sys, 36, 0.05, 0.5);
  ASSERT_TRUE(along);
  EXPECT_NEAR(*along, std::numbers::pi / 2, 1e-12);
}

TEST(TightGoal, LiesByAnObstacleWithinReachWhereTheSystemFits) {
  const Config cfg = testing::paper_config();  // tight_goal_clearance 0.3, d_s_wp 0.75, reach 3, R_wp 0.5
  // A 2 x 2 m box with its near face at x = 3; the path ends at (1, 0), 2 m from it.
  const Terrain t = make_terrain({Box{4.0, 0.0, 2.0, 2.0, 1.0, 0.0}}, Rect{-6, -6, 10, 6}, 0.05);
  const Vec2 last(1.0, 0.0);
  std::mt19937 rng(3);
  int found = 0;
  for (int k = 0; k < 40; ++k) {
    const auto q = draw_tight_goal(t, last, cfg.paths, cfg.system, rng);
    if (!q) continue;
    ++found;
    const double c = t.distance.query(q->x(), q->y());
    EXPECT_GE(c, cfg.paths.tight_goal_clearance);
    EXPECT_LT(c, cfg.paths.d_s_wp);
    const double r = (*q - last).norm();
    EXPECT_GE(r, 2.0 * cfg.paths.R_wp);
    EXPECT_LE(r, cfg.paths.tight_goal_reach);
    EXPECT_GE(segment_clearance(t.distance, last, *q, 0.025), cfg.paths.tight_goal_clearance - 0.08);
    double fit = -1.0;
    for (int y = 0; y < 16; ++y)
      fit = std::max(fit, system_clearance(t, SE2{q->x(), q->y(), std::numbers::pi * y / 16}, cfg.system));
    EXPECT_GE(fit, 0.0) << "the system fits at the goal at some yaw";
  }
  EXPECT_GE(found, 30) << "a box face 2 m away leaves room for tight goals";
  // With the obstacle ahead, a metre further along the approach loses at least half a metre of clearance.
  PathConfig ahead = cfg.paths;
  ahead.tight_goal_ahead_prob = 1.0;
  int before_wall = 0;
  for (int k = 0; k < 40; ++k) {
    const auto q = draw_tight_goal(t, last, ahead, cfg.system, rng);
    if (!q) continue;
    ++before_wall;
    const Vec2 on = *q + (*q - last).normalized();
    EXPECT_LE(t.distance.query(on.x(), on.y()), t.distance.query(q->x(), q->y()) - 0.5);
  }
  EXPECT_GE(before_wall, 20) << "the box's face lies across many approaches from (1, 0)";
  // Nothing within reach of the path's end: no tight goal.
  const Terrain far = make_terrain({Box{12.0, 0.0, 1.0, 1.0, 1.0, 0.0}}, Rect{-6, -6, 14, 6}, 0.05);
  EXPECT_FALSE(draw_tight_goal(far, last, cfg.paths, cfg.system, rng));
}

TEST(CurriculumSource, TightGoalsEndTheirShareOfThePathsByAnObstacle) {
  Config cfg = testing::small_config();
  const auto tight_share = [&](double prob) {
    cfg.paths.tight_goal_prob = prob;
    const CurriculumSource src(cfg, cfg.seed);
    std::mt19937 rng(4);
    int tight = 0;
    for (int k = 0; k < 100; ++k) {
      const EpisodeSpec e = src.sample(k % cfg.terrain.N_C, rng);
      tight += src.terrain().distance.query(e.path.back().x(), e.path.back().y()) < cfg.paths.d_s_wp;
    }
    return tight;
  };
  EXPECT_EQ(tight_share(0.0), 0) << "every path's waypoints keep d_s_wp";
  // Started by the goal: two waypoints, the start on the first, the goal within reach of it.
  cfg.paths.tight_goal_prob = 1.0;
  cfg.paths.tight_goal_start_prob = 1.0;
  const CurriculumSource by_goal(cfg, cfg.seed);
  std::mt19937 rng(5);
  int short_episodes = 0;
  for (int k = 0; k < 40; ++k) {
    const EpisodeSpec e = by_goal.sample(k % cfg.terrain.N_C, rng);
    if (e.path.size() != 2u) continue;
    ++short_episodes;
    EXPECT_NEAR((e.start.position() - e.path[0]).norm(), 0.0, 1e-12);
    EXPECT_LE(e.path_length, cfg.paths.tight_goal_reach + 1e-9);
    EXPECT_LT(by_goal.terrain().distance.query(e.path[1].x(), e.path[1].y()), cfg.paths.d_s_wp);
  }
  EXPECT_GE(short_episodes, 12);
  cfg.paths.tight_goal_start_prob = 0.0;
  EXPECT_GE(tight_share(1.0), 30) << "most goals find an obstacle within reach on the curriculum's levels";
}

/// small_config with passages and a bay in every sub-terrain from level 1 on.
Config bay_config() {
  Config cfg = testing::small_config();
  cfg.terrain.layout = TerrainLayout::kPassages;
  cfg.terrain.passages.first_level = 1;
  cfg.terrain.passages.bay_prob = 1.0;
  cfg.terrain.passages.bay_first_level = 1;
  return cfg;
}

TEST(Bays, EachGoalFitsThePairAbreastOnlyAndAsksForThatYaw) {
  const Config cfg = bay_config();
  const CurriculumSource src(cfg, cfg.seed);
  const PassageConfig& pc = cfg.terrain.passages;
  int bays = 0, lanes = 0;
  for (const Passage& p : src.curriculum().passages) {
    if (!p.bay) continue;
    ++bays;
    EXPECT_GE(p.level, pc.bay_first_level);
    EXPECT_GE(p.gap, pc.bay_width[0]);
    EXPECT_LE(p.gap, pc.bay_width[1]);
    const Vec2 mouth = 0.5 * (p.a + p.b), across = (p.a - p.b).normalized();
    for (const auto& lane : p.lanes) {
      ASSERT_EQ(lane.size(), 2u) << "a bay lane runs from its start to the goal";
      const Vec2& goal = lane.back();
      ++lanes;
      // The goal lies on the bay's centre line, inside the mouth; the start outside it, on the other side.
      const Vec2 in = goal - mouth;
      EXPECT_NEAR(in.dot(across), 0.0, 1e-9);
      EXPECT_GT(in.norm(), pc.bay_depth[0] - pc.bay_goal_depth[1] - 1e-9);
      EXPECT_LT((lane.front() - mouth).dot(in), 0.0);
      EXPECT_GE((lane.front() - mouth).norm(), pc.bay_approach[0] - pc.lateral_offset);
      // Abreast (the bar, the object's y-axis, across the bay) the system fits; in single file (the bar along
      // the bay's axis) it does not.
      const double yaw_abreast = std::atan2(across.y(), across.x()) - 0.5 * std::numbers::pi;
      EXPECT_GT(system_clearance(src.terrain(), SE2{goal.x(), goal.y(), yaw_abreast}, cfg.system), 0.0);
      EXPECT_LT(
          system_clearance(src.terrain(), SE2{goal.x(), goal.y(), yaw_abreast + 0.5 * std::numbers::pi}, cfg.system),
          0.0);
      // So observation.goal_yaw asks for the bar across the bay.
      const ObservationConfig& nc = cfg.observation;
      const auto psi = goal_fit_yaw(src.terrain(), goal, cfg.system, nc.goal_yaw_samples, nc.goal_yaw_fit_clearance,
                                    nc.goal_yaw_max_fit_fraction);
      ASSERT_TRUE(psi);
      // Nearer abreast than single file by far: in a bay barely wider than the pair abreast the yaw of most
      // clearance tilts the bar, which takes the bases off the side walls (15 deg in a 3.13 m bay, clang's draws).
      EXPECT_LT(std::abs(std::sin(*psi - yaw_abreast)), std::sin(std::numbers::pi / 6.0))
          << "psi_fit is near the abreast yaw, modulo pi: a bay " << p.gap << " m wide, the goal " << in.norm()
          << " m inside its mouth, psi_fit off abreast by " << std::asin(std::abs(std::sin(*psi - yaw_abreast)));
    }
  }
  EXPECT_GE(bays, 8) << "one bay in each of the 10 sub-terrains from level 1, unless its walls found no room";
  EXPECT_GE(src.path_stats().bay_paths, bays * pc.lanes_per_gate / 2);
  EXPECT_LE(src.path_stats().bay_paths, lanes);
}

TEST(Bays, TheirShareOfTheEpisodesWalksABayLaneAndNoTightGoal) {
  Config cfg = bay_config();
  cfg.paths.tight_goal_prob = 1.0;
  const CurriculumSource without(cfg, cfg.seed);
  cfg.paths.bay_path_prob = 0.5;
  const CurriculumSource with(cfg, cfg.seed);
  const auto in_bay = [](const CurriculumSource& src, const EpisodeSpec& e) {
    for (const Passage& p : src.curriculum().passages)
      for (const auto& lane : p.lanes)
        if (p.bay && (lane.back() - e.path.back()).norm() < 1e-9) return true;
    return false;
  };
  std::mt19937 rng(8);
  int bay_episodes = 0, none_without = 0;
  for (int k = 0; k < 200; ++k) {
    const int level = 1 + k % (cfg.terrain.N_C - 1);
    const EpisodeSpec e = with.sample(level, rng);
    if (in_bay(with, e)) {
      ++bay_episodes;
      EXPECT_EQ(e.path.size(), 2u) << "no tight goal after a bay's goal";
      EXPECT_LE(std::abs(e.level - level), PathLibrary::kBayLevelReach);
    }
    none_without += in_bay(without, without.sample(level, rng));
  }
  EXPECT_EQ(none_without, 0) << "bay_path_prob 0: bay lanes are filed apart and never drawn";
  EXPECT_GT(bay_episodes, 70);
  EXPECT_LT(bay_episodes, 130);
  const Path* borrowed = with.paths().sample_bay(0, rng);
  ASSERT_NE(borrowed, nullptr) << "level 0 holds no bay: it borrows one from a level within reach";
  EXPECT_LE(borrowed->level, PathLibrary::kBayLevelReach);
  cfg.terrain.passages.bay_first_level = 4;
  cfg.paths.tight_goal_prob = 0.0;
  const CurriculumSource late(cfg, cfg.seed);
  EXPECT_EQ(late.paths().sample_bay(1, rng), nullptr) << "no bay within two levels of level 1";
  const Path* near = late.paths().sample_bay(2, rng);
  ASSERT_NE(near, nullptr);
  EXPECT_GE(near->level, 4);
}

TEST(Bays, StartedByTheirGoalTheBarLiesAcrossTheLane) {
  Config cfg = bay_config();
  cfg.paths.bay_path_prob = 1.0;
  cfg.paths.bay_start_prob = 1.0;
  const CurriculumSource src(cfg, cfg.seed);
  const PathConfig& pc = cfg.paths;
  std::mt19937 rng(3);
  for (int k = 0; k < 40; ++k) {
    const EpisodeSpec e = src.sample(1 + k % (cfg.terrain.N_C - 1), rng);
    ASSERT_EQ(e.path.size(), 2u);
    EXPECT_GE(e.path_length, pc.bay_start_reach[0] - 1e-9);
    EXPECT_LE(e.path_length, pc.bay_start_reach[1] + 1e-9);
    EXPECT_NEAR((e.path[1] - e.path[0]).norm(), e.path_length, 1e-9);
    // The object's x-axis within bay_start_yaw_deg of the way to the goal: the bar, its y-axis, across it.
    const Vec2 d = e.path[1] - e.path[0];
    const double off = wrap_angle(e.start.yaw - std::atan2(d.y(), d.x()));
    EXPECT_LE(std::abs(off), pc.bay_start_yaw_deg * std::numbers::pi / 180.0 + 1e-9);
  }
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

MovingBoxCurriculum moving_boxes_on() {
  MovingBoxCurriculum m = testing::paper_config().curriculum.moving;
  m.prob = 1.0;
  m.first_level = 2;
  return m;
}

TEST(MovingBoxes, NoneBelowTheFirstLevelOrWithoutProbability) {
  const std::vector<Vec2> path = {{0.0, 0.0}, {10.0, 0.0}};
  std::mt19937 rng(1);
  EXPECT_TRUE(draw_moving_boxes(moving_boxes_on(), 1.0, path, SE2{0, 0, 0}, 1, 10, rng).empty());
  MovingBoxCurriculum off = moving_boxes_on();
  off.prob = 0.0;
  EXPECT_TRUE(draw_moving_boxes(off, 1.0, path, SE2{0, 0, 0}, 9, 10, rng).empty());
}

TEST(MovingBoxes, MeetThePathWhereTheSystemShouldBeAndStartClearOfIt) {
  const MovingBoxCurriculum cfg = moving_boxes_on();
  const std::vector<Vec2> path = {{0.0, 0.0}, {6.0, 0.0}, {6.0, 6.0}};
  std::mt19937 rng(7), again(7);
  int boxes = 0, head_on = 0;
  for (int e = 0; e < 200; ++e) {
    const auto drawn = draw_moving_boxes(cfg, 1.0, path, SE2{0, 0, 0}, 9, 10, rng);
    const auto same = draw_moving_boxes(cfg, 1.0, path, SE2{0, 0, 0}, 9, 10, again);
    ASSERT_EQ(drawn.size(), same.size());
    ASSERT_LE(static_cast<int>(drawn.size()), cfg.max_boxes);
    for (std::size_t b = 0; b < drawn.size(); ++b) {
      const MovingBox& m = drawn[b];
      EXPECT_EQ(m.keyframes.front().x, same[b].keyframes.front().x);
      ASSERT_EQ(m.keyframes.size(), 2u);
      ++boxes;
      const Box start = m.at(0.0);
      EXPECT_GE(std::hypot(start.x, start.y), cfg.start_clearance);
      // A straight course at a speed within the level's range (the last level: speed[1]).
      const Keyframe &a = m.keyframes[0], &c = m.keyframes[1];
      const double speed = std::hypot(c.x - a.x, c.y - a.y) / (c.t - a.t);
      EXPECT_GE(speed, cfg.speed[0] - 1e-9);
      EXPECT_LE(speed, cfg.speed[1] + 1e-9);
      // It passes through the path: some point of its course lies on one of the two legs.
      double closest = 1e9;
      for (int k = 0; k <= 400; ++k) {
        const Box at = m.at(a.t + (c.t - a.t) * k / 400.0);
        closest = std::min(closest, std::min(point_segment_distance({at.x, at.y}, path[0], path[1]),
                                             point_segment_distance({at.x, at.y}, path[1], path[2])));
      }
      EXPECT_LT(closest, 0.05);
      if (std::abs(std::abs(std::atan2(c.y - a.y, c.x - a.x)) - std::numbers::pi) < 1e-6 ||
          std::abs(std::atan2(c.y - a.y, c.x - a.x) + 0.5 * std::numbers::pi) < 1e-6)
        ++head_on;  // against the first leg (-x) or the second (-y)
    }
  }
  EXPECT_GT(boxes, 150);
  EXPECT_GT(head_on, 0);
}

TEST(MovingBoxes, FreeCoursesNeverDriveThroughAWallAndKeepRoomBesideTheLane) {
  // A wall across the path at x = 5, 1 m thick, from y = -20 to 20: a head-on course that meets the path behind
  // it drives through it, a crossing one that meets the path at 7.6-9.6 m must keep off its face at 5.5.
  const Terrain terrain = make_terrain({{5.0, 0.0, 1.0, 40.0, 1.0, 0.0}}, Rect{-20.0, -25.0, 30.0, 25.0}, 0.1);
  MovingBoxCurriculum cfg = moving_boxes_on();
  cfg.free_courses = true;
  cfg.course_clearance = 1.0;
  const std::vector<Vec2> path = {{0.0, 0.0}, {12.0, 0.0}};
  std::mt19937 rng(11);
  int boxes = 0, past_the_wall = 0;
  for (int e = 0; e < 300; ++e)
    for (const MovingBox& m : draw_moving_boxes(cfg, 1.0, path, SE2{0, 0, 0}, 9, 10, rng, &terrain.distance)) {
      ++boxes;
      const Vec2 from(m.keyframes.front().x, m.keyframes.front().y), to(m.keyframes.back().x, m.keyframes.back().y);
      // Hand oracle: the wall's faces are x = 4.5 and 5.5; a course keeps half a diagonal plus 1 m off it.
      const double needed = 0.5 * std::hypot(m.size_x, m.size_y) + cfg.course_clearance;
      for (const Vec2& p : {from, to}) EXPECT_GE(std::abs(p.x() - 5.0) - 0.5, needed - 0.05);
      EXPECT_EQ(from.x() < 5.0, to.x() < 5.0);  // never from one side of the wall to the other
      past_the_wall += from.x() > 5.0 ? 1 : 0;
    }
  EXPECT_GT(boxes, 100);
  EXPECT_GT(past_the_wall, 0);  // crossing courses behind the wall are drawn, only far enough from it
  // One draw per box still checks it: a blocked course is left out, not kept.
  cfg.course_attempts = 1;
  for (int e = 0; e < 300; ++e)
    for (const MovingBox& m : draw_moving_boxes(cfg, 1.0, path, SE2{0, 0, 0}, 9, 10, rng, &terrain.distance))
      EXPECT_EQ(m.keyframes.front().x < 5.0, m.keyframes.back().x < 5.0);
  // Without free courses the same draws drive through the wall.
  cfg.free_courses = false;
  int through = 0;
  for (int e = 0; e < 300; ++e)
    for (const MovingBox& m : draw_moving_boxes(cfg, 1.0, path, SE2{0, 0, 0}, 9, 10, rng, &terrain.distance))
      through += (m.keyframes.front().x < 5.0) != (m.keyframes.back().x < 5.0) ? 1 : 0;
  EXPECT_GT(through, 0);
}

TEST(CurriculumSource, EpisodesCarryTheirMovingBoxesIntoTheEnvsSlots) {
  Config cfg = testing::small_config();
  cfg.curriculum.moving = moving_boxes_on();
  cfg.curriculum.init_max_level = 5;
  const auto source = std::make_shared<const CurriculumSource>(cfg, 3);
  EXPECT_EQ(source->max_moving_obstacles(), cfg.curriculum.moving.max_boxes);
  std::mt19937 rng(2);
  int with_boxes = 0;
  for (int e = 0; e < 30; ++e) with_boxes += source->sample(5, rng).moving.empty() ? 0 : 1;
  EXPECT_GT(with_boxes, 20);
}

TEST(CurriculumSource, TheGeneralityRecipesFreeCoursesKeepMostMovingBoxEpisodes) {
  // On the real training terrain (configs/generality.yaml), with moving boxes in every episode from first_level:
  // how many episodes still get at least one box once courses through static boxes are redrawn.
  Config cfg = load_config(testing::repo_path("configs/generality.yaml"));
  ASSERT_TRUE(cfg.curriculum.moving.free_courses);
  cfg.curriculum.moving.prob = 1.0;
  const CurriculumSource source(cfg, 1);
  std::mt19937 rng(5);
  int episodes = 0, with_boxes = 0;
  for (int level = cfg.curriculum.moving.first_level; level < source.num_levels(); level += 3)
    for (int e = 0; e < 20; ++e, ++episodes) with_boxes += source.sample(level, rng).moving.empty() ? 0 : 1;
  // 167 of 280 when written (course_clearance 0.5 m; 97 with 1.0 m): the narrowest gates get the fewest.
  EXPECT_GT(with_boxes, episodes / 2);
}

}  // namespace
}  // namespace tandem
