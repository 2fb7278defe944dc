#include "scenarios/scenario.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>

#include "core/error.h"

namespace tandem {
namespace {

const std::filesystem::path kScenarioDir = std::filesystem::path(TANDEM_SOURCE_DIR) / "configs" / "scenarios";

/// Loads `text` as "bad.yaml" and expects a UserError whose message holds every one of `parts`.
void expect_error(const std::string& text, const std::vector<std::string>& parts) {
  try {
    load_scenario_from_string(text, "bad.yaml");
    ADD_FAILURE() << "no UserError for:\n" << text;
  } catch (const UserError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
  }
}

/// A valid scenario head (lines 1-4) that the malformed cases extend from line 5 on.
const std::string kHead =
    "name: bad\n"
    "duration_s: 70\n"
    "start: {x: 0.0, y: 0.0, yaw_deg: 0.0}\n"
    "waypoints: [[3.0, 0.0]]\n";

double footprint_distance(const Box& b, const Vec2& p) {
  const double dx = std::max(std::abs(p.x() - b.x) - 0.5 * b.size_x, 0.0);
  const double dy = std::max(std::abs(p.y() - b.y) - 0.5 * b.size_y, 0.0);
  return std::hypot(dx, dy);
}

double total_area(const std::vector<Box>& boxes) {
  double a = 0.0;
  for (const Box& b : boxes) a += b.size_x * b.size_y;
  return a;
}

struct Counts {
  std::size_t waypoints, static_boxes, moving_boxes;
  bool random;
};

TEST(Scenario, EveryShippedFileLoadsWithExpectedCounts) {
  const std::map<std::string, Counts> expected = {
      {"boxes", {2, 3, 0, false}},        {"empty", {2, 0, 0, false}},        {"corridor", {1, 2, 0, false}},
      {"corridor_3p0", {1, 2, 0, false}}, {"corridor_2p5", {1, 2, 0, false}}, {"corridor_2p0", {1, 2, 0, false}},
      {"dynamic", {2, 2, 1, false}},      {"random", {2, 0, 0, true}},
  };
  std::map<std::string, Scenario> seen;
  for (const auto& entry : std::filesystem::directory_iterator(kScenarioDir)) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = load_scenario(entry.path().string());
    EXPECT_EQ(s.name, entry.path().stem().string()) << entry.path();
    EXPECT_EQ(s.source, entry.path().string());
    EXPECT_FALSE(s.description.empty()) << entry.path();
    EXPECT_DOUBLE_EQ(s.duration_s, 70.0) << entry.path();
    EXPECT_FALSE(s.bar_length.has_value()) << entry.path();
    seen[s.name] = s;
  }
  for (const auto& [name, c] : expected) {
    ASSERT_TRUE(seen.count(name)) << name << ".yaml missing from " << kScenarioDir;
    const Scenario& s = seen[name];
    EXPECT_EQ(s.waypoints.size(), c.waypoints) << name;
    EXPECT_EQ(s.moving_obstacles.size(), c.moving_boxes) << name;
    EXPECT_EQ(s.random_obstacles.has_value(), c.random) << name;
    if (c.random)
      EXPECT_GT(s.obstacles.size(), 0u) << name;
    else
      EXPECT_EQ(s.obstacles.size(), c.static_boxes) << name;
  }
}

TEST(Scenario, EveryScenarioFileInTheRepositoryLoadsUnderItsOwnName) {
  // Every folder of configs/ holds scenarios (benchmarks, validation, probes); reports key their rows by name.
  std::map<std::string, std::string> names;
  for (const auto& dir : std::filesystem::directory_iterator(std::filesystem::path(TANDEM_SOURCE_DIR) / "configs")) {
    if (!dir.is_directory()) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir.path())) {
      if (entry.path().extension() != ".yaml") continue;
      Scenario s;
      ASSERT_NO_THROW(s = load_scenario(entry.path().string())) << entry.path();
      const auto [it, fresh] = names.emplace(s.name, entry.path().string());
      EXPECT_TRUE(fresh) << s.name << " names both " << it->second << " and " << entry.path();
    }
  }
  EXPECT_GE(names.size(), 100u);
}

TEST(Scenario, CorridorFilesHaveTheirInnerGap) {
  const std::map<std::string, double> gap = {
      {"corridor", 2.0}, {"corridor_3p0", 3.0}, {"corridor_2p5", 2.5}, {"corridor_2p0", 2.0}};
  for (const auto& [name, width] : gap) {
    const Scenario s = load_scenario((kScenarioDir / (name + ".yaml")).string());
    ASSERT_EQ(s.obstacles.size(), 2u);
    const Box& a = s.obstacles[0];
    const Box& b = s.obstacles[1];
    EXPECT_NEAR(std::abs(a.y - b.y) - 0.5 * (a.size_y + b.size_y), width, 1e-12) << name;
    EXPECT_DOUBLE_EQ(a.x, 3.0) << name;
    EXPECT_DOUBLE_EQ(a.y, -b.y) << name;
    EXPECT_DOUBLE_EQ(s.waypoints.back().x(), 7.0) << name;
    EXPECT_DOUBLE_EQ(s.waypoints.back().y(), 0.0) << name;
  }
}

TEST(Scenario, BoxesFileValuesExactly) {
  const Scenario s = load_scenario((kScenarioDir / "boxes.yaml").string());
  EXPECT_EQ(s.name, "boxes");
  EXPECT_DOUBLE_EQ(s.duration_s, 70.0);
  EXPECT_FALSE(s.bar_length.has_value());
  EXPECT_DOUBLE_EQ(s.start.x, 0.0);
  EXPECT_DOUBLE_EQ(s.start.y, 0.0);
  EXPECT_DOUBLE_EQ(s.start.yaw, 0.0);
  ASSERT_EQ(s.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(s.waypoints[0].x(), 3.0);
  EXPECT_DOUBLE_EQ(s.waypoints[0].y(), 0.0);
  EXPECT_DOUBLE_EQ(s.waypoints[1].x(), 6.89);
  EXPECT_DOUBLE_EQ(s.waypoints[1].y(), 3.89);
  EXPECT_NEAR((s.waypoints[1] - s.waypoints[0]).norm(), 5.5, 0.01);
  const double centres[3][2] = {{3.0, 2.0}, {3.0, -2.0}, {7.0, 1.0}};
  ASSERT_EQ(s.obstacles.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const Box& b = s.obstacles[i];
    EXPECT_DOUBLE_EQ(b.x, centres[i][0]);
    EXPECT_DOUBLE_EQ(b.y, centres[i][1]);
    EXPECT_DOUBLE_EQ(b.size_x, 1.5);
    EXPECT_DOUBLE_EQ(b.size_y, 1.5);
    EXPECT_DOUBLE_EQ(b.height, 1.0);
    EXPECT_DOUBLE_EQ(b.yaw, 0.0);
  }
  EXPECT_TRUE(s.moving_obstacles.empty());
  EXPECT_FALSE(s.random_obstacles.has_value());
}

TEST(Scenario, DynamicFileMovesLeftToRight) {
  const Scenario s = load_scenario((kScenarioDir / "dynamic.yaml").string());
  ASSERT_EQ(s.moving_obstacles.size(), 1u);
  const MovingBox& m = s.moving_obstacles[0];
  EXPECT_DOUBLE_EQ(m.at(0.0).y, 3.0);
  EXPECT_DOUBLE_EQ(m.at(30.0).y, -1.0);
  EXPECT_DOUBLE_EQ(m.at(70.0).y, -1.0);
  EXPECT_DOUBLE_EQ(m.at(15.0).x, 7.0);
  EXPECT_DOUBLE_EQ(s.waypoints[1].y(), -3.89);
}

TEST(Scenario, OptionalKeysAndUnits) {
  const Scenario s = load_scenario_from_string(
      "name: opt\n"
      "description: a test\n"
      "duration_s: 12.5\n"
      "bar_length: 3.0\n"
      "start: {x: 1.0, y: -2.0, yaw_deg: 90}\n"
      "waypoints: [[5, 5]]\n"
      "obstacles:\n"
      "  - {x: 2, y: 3, size_x: 1, size_y: 2, height: 0.5, yaw_deg: -45}\n",
      "opt.yaml");
  EXPECT_EQ(s.description, "a test");
  EXPECT_DOUBLE_EQ(s.duration_s, 12.5);
  ASSERT_TRUE(s.bar_length.has_value());
  EXPECT_DOUBLE_EQ(*s.bar_length, 3.0);
  EXPECT_DOUBLE_EQ(s.start.yaw, std::numbers::pi / 2);
  ASSERT_EQ(s.obstacles.size(), 1u);
  EXPECT_DOUBLE_EQ(s.obstacles[0].yaw, -std::numbers::pi / 4);
  EXPECT_EQ(s.source, "opt.yaml");

  const Scenario bare = load_scenario_from_string(kHead, "bare.yaml");
  EXPECT_TRUE(bare.obstacles.empty());
  EXPECT_TRUE(bare.moving_obstacles.empty());
  EXPECT_TRUE(bare.description.empty());
  EXPECT_FALSE(bare.bar_length.has_value());
}

TEST(ScenarioErrors, UnknownKeys) {
  expect_error(kHead + "colour: red\n", {"bad.yaml:5:", "unknown key 'colour'"});
  expect_error("name: bad\nduration_s: 70\nstart: {x: 0, y: 0, z: 1}\nwaypoints: [[3, 0]]\n",
               {"bad.yaml:3:", "start.z"});
  expect_error(kHead + "obstacles:\n  - {x: 1, y: 1, size_x: 1, size_y: 1, height: 1, colour: 2}\n",
               {"bad.yaml:6:", "obstacles[0].colour"});
  expect_error(kHead +
                   "moving_obstacles:\n"
                   "  - size_x: 1\n"
                   "    size_y: 1\n"
                   "    height: 1\n"
                   "    keyframes: [{t: 0, x: 0, y: 5, z: 1}]\n",
               {"bad.yaml:9:", "moving_obstacles[0].keyframes[0].z"});
  expect_error(kHead +
                   "random_obstacles: {density: 0.1, seed: 1, region: [0, 0, 5, 5], size: [1, 1], height: 1, "
                   "n: 3}\n",
               {"bad.yaml:5:", "random_obstacles.n"});
}

TEST(ScenarioErrors, AMisspeltRequiredKeyIsNamedUnknownNotMissing) {
  // "waypoint" for "waypoints": the file is wrong at the misspelt key, not short of the real one.
  expect_error("name: bad\nduration_s: 70\nstart: {x: 0, y: 0}\nwaypoint: [[3, 0]]\n",
               {"bad.yaml:4:", "unknown key 'waypoint' (did you mean 'waypoints'?)"});
  expect_error("name: bad\nduraton_s: 70\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n",
               {"bad.yaml:2:", "unknown key 'duraton_s' (did you mean 'duration_s'?)"});
  expect_error(kHead + "obstacles:\n  - {x: 1, y: 1, size_xx: 1, size_y: 1, height: 1}\n",
               {"bad.yaml:6:", "unknown key 'obstacles[0].size_xx' (did you mean 'size_x'?)"});
  expect_error(kHead + "goall: [3, 0]\n", {"bad.yaml:5:", "unknown key 'goall'", "the keys of a scenario are name"});
}

TEST(ScenarioErrors, WrongTypes) {
  expect_error("name: bad\nduration_s: abc\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n",
               {"bad.yaml:2:", "duration_s", "must be a number", "'abc'"});
  expect_error(kHead + "obstacles:\n  - {x: abc, y: 1, size_x: 1, size_y: 1, height: 1}\n",
               {"bad.yaml:6:", "obstacles[0].x", "'abc'"});
  expect_error("name: bad\nduration_s: 70\nstart: {x: 0, y: 0}\nwaypoints: [[3, abc]]\n",
               {"bad.yaml:4:", "waypoints", "'abc'"});
  expect_error("name: bad\nduration_s: 70\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0, 1]]\n",
               {"bad.yaml:4:", "waypoints[0]"});
}

TEST(ScenarioErrors, OutOfRangeValues) {
  expect_error(kHead + "obstacles:\n  - {x: 1, y: 1, size_x: -1, size_y: 1, height: 1}\n",
               {"bad.yaml:6:", "obstacles[0].size_x", "must be in [0.05, 50]", "-1"});
  expect_error(kHead + "obstacles:\n  - {x: 1, y: 1, size_x: 1, size_y: 1, height: 0}\n",
               {"bad.yaml:6:", "obstacles[0].height"});
  expect_error("name: bad\nduration_s: 0\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n",
               {"bad.yaml:2:", "duration_s", "must be in [1, 1800]"});
  expect_error(kHead + "bar_length: -2\n", {"bad.yaml:5:", "bar_length", "must be in [0.5, 10]"});
  expect_error("name: ''\nduration_s: 70\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n",
               {"bad.yaml:1:", "name", "must not be empty"});
  expect_error(kHead + "random_obstacles: {density: 0.7, seed: 1, region: [0, 0, 5, 5], size: [1, 1], height: 1}\n",
               {"bad.yaml:5:", "random_obstacles.density", "[0, 0.6]"});
}

TEST(ScenarioErrors, PhysicalLowerBounds) {
  // A box finer than the height grid and the physics' tolerances, and a trial of no decision, mean nothing.
  expect_error(kHead + "obstacles:\n  - {x: 5, y: 5, size_x: 1e-300, size_y: 1, height: 1}\n",
               {"bad.yaml:6:", "obstacles[0].size_x must be in [0.05, 50], got 1e-300"});
  expect_error(kHead + "obstacles:\n  - {x: 5, y: 5, size_x: 1, size_y: 0.01, height: 1}\n",
               {"obstacles[0].size_y must be in [0.05, 50]"});
  expect_error(kHead + "obstacles:\n  - {x: 5, y: 5, size_x: 1, size_y: 1, height: 1e-300}\n",
               {"obstacles[0].height must be in [0.05, 10], got 1e-300"});
  expect_error(
      kHead + "moving_obstacles:\n  - {size_x: 0.001, size_y: 1, height: 1, keyframes: [{t: 0, x: 5, y: 5}]}\n",
      {"moving_obstacles[0].size_x must be in [0.05, 50]"});
  expect_error(kHead + "random_obstacles: {density: 0.1, seed: 1, region: [2, -5, 10, 5], size: [1, 1], height: 0}\n",
               {"random_obstacles.height must be in [0.05, 10]"});
  expect_error("name: bad\nduration_s: 1e-9\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n",
               {"bad.yaml:2:", "duration_s must be in [1, 1800], got 1e-9"});
  const Scenario at_bounds = load_scenario_from_string(
      "name: b\nduration_s: 1\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\nobstacles:\n"
      "  - {x: 5, y: 5, size_x: 0.05, size_y: 0.05, height: 0.05}\n",
      "ok.yaml");
  EXPECT_DOUBLE_EQ(at_bounds.duration_s, kMinScenarioDuration);
  EXPECT_DOUBLE_EQ(at_bounds.obstacles.at(0).size_x, kMinBoxSide);
  EXPECT_DOUBLE_EQ(at_bounds.obstacles.at(0).height, kMinBoxHeight);
}

TEST(ScenarioErrors, DuplicateKeysAreRefused) {
  expect_error("name: a\nname: b\nduration_s: 10\nstart: {x: 0, y: 0}\nwaypoints: [[3, 0]]\n",
               {"bad.yaml:2:", "duplicate key 'name'"});
  expect_error(kHead + "obstacles:\n  - {x: 5, y: 5, size_x: 1, size_x: 2, size_y: 1, height: 1}\n",
               {"bad.yaml:6:", "duplicate key 'obstacles[0].size_x'"});
}

TEST(ScenarioErrors, MissingWaypoints) {
  expect_error("name: bad\nduration_s: 70\nstart: {x: 0, y: 0}\n", {"bad.yaml:1:", "waypoints", "missing"});
  expect_error("name: bad\nduration_s: 70\nstart: {x: 0, y: 0}\nwaypoints: []\n",
               {"bad.yaml:4:", "waypoints", "at least one"});
}

TEST(ScenarioErrors, NonIncreasingKeyframes) {
  const std::string moving =
      "moving_obstacles:\n"
      "  - size_x: 1\n"
      "    size_y: 1\n"
      "    height: 1\n"
      "    keyframes:\n"
      "      - {t: 0, x: 0, y: 5}\n"
      "      - {t: 10, x: 0, y: 0}\n"
      "      - {t: 10, x: 0, y: -5}\n";
  expect_error(kHead + moving, {"bad.yaml:12:", "moving_obstacles[0].keyframes[2].t", "strictly greater"});
  expect_error(kHead + "moving_obstacles:\n  - {size_x: 1, size_y: 1, height: 1, keyframes: []}\n",
               {"bad.yaml:6:", "moving_obstacles[0].keyframes", "at least one"});
}

TEST(ScenarioErrors, YamlSyntax) {
  expect_error("name: bad\nduration_s: 70\n  oops: 3\n", {"bad.yaml:3:", "YAML syntax error"});
}

TEST(ScenarioErrors, BadRandomSpec) {
  expect_error(kHead + "random_obstacles: {density: 0.1, seed: 1, region: [5, 0, 1, 4], size: [1, 1.5], height: 1}\n",
               {"bad.yaml:5:", "random_obstacles.region", "min_x < max_x"});
  expect_error(kHead + "random_obstacles: {density: 0.1, seed: 1, region: [0, 0, 5], size: [1, 1.5], height: 1}\n",
               {"bad.yaml:5:", "random_obstacles.region", "4 numbers"});
  expect_error(kHead + "random_obstacles: {density: 0.1, seed: 1, region: [0, 0, 5, 5], size: [2, 1], height: 1}\n",
               {"bad.yaml:5:", "random_obstacles.size", "min <= max"});
  expect_error(kHead + "random_obstacles: {density: 0.1, seed: -1, region: [0, 0, 5, 5], size: [1, 1], height: 1}\n",
               {"bad.yaml:5:", "random_obstacles.seed"});
  // Every box of a 3 x 3 m region around the start comes within 1.5 m of it: the density cannot be met.
  expect_error(
      "name: bad\nduration_s: 70\nstart: {x: 1.5, y: 1.5}\nwaypoints: [[9, 0]]\n"
      "random_obstacles: {density: 0.1, seed: 1, region: [0, 0, 3, 3], size: [1, 1], height: 1}\n",
      {"bad.yaml:5:", "random_obstacles.density", "cannot be reached"});
}

TEST(MovingBox, InterpolatesAndHolds) {
  MovingBox m;
  m.size_x = 2.0;
  m.size_y = 0.5;
  m.height = 0.8;
  m.keyframes = {{0.0, 0.0, 0.0, 0.0}, {10.0, 10.0, -5.0, std::numbers::pi / 2}, {20.0, 10.0, 5.0, 0.0}};
  const Box before = m.at(-3.0);
  EXPECT_DOUBLE_EQ(before.x, 0.0);
  EXPECT_DOUBLE_EQ(before.y, 0.0);
  EXPECT_DOUBLE_EQ(before.size_x, 2.0);
  EXPECT_DOUBLE_EQ(before.size_y, 0.5);
  EXPECT_DOUBLE_EQ(before.height, 0.8);
  const Box a = m.at(5.0);
  EXPECT_DOUBLE_EQ(a.x, 5.0);
  EXPECT_DOUBLE_EQ(a.y, -2.5);
  EXPECT_DOUBLE_EQ(a.yaw, std::numbers::pi / 4);
  const Box knot = m.at(10.0);
  EXPECT_DOUBLE_EQ(knot.x, 10.0);
  EXPECT_DOUBLE_EQ(knot.y, -5.0);
  const Box b = m.at(17.5);
  EXPECT_DOUBLE_EQ(b.x, 10.0);
  EXPECT_DOUBLE_EQ(b.y, 2.5);
  EXPECT_DOUBLE_EQ(b.yaw, std::numbers::pi / 8);
  const Box after = m.at(100.0);
  EXPECT_DOUBLE_EQ(after.x, 10.0);
  EXPECT_DOUBLE_EQ(after.y, 5.0);
  EXPECT_DOUBLE_EQ(after.yaw, 0.0);

  MovingBox still;
  still.keyframes = {{4.0, 1.0, 2.0, 0.3}};
  EXPECT_DOUBLE_EQ(still.at(0.0).x, 1.0);
  EXPECT_DOUBLE_EQ(still.at(9.0).y, 2.0);
  EXPECT_DOUBLE_EQ(still.at(9.0).yaw, 0.3);
}

TEST(RandomObstacles, DeterministicAreaAndInsideRegion) {
  RandomObstacles spec;
  spec.density = 0.1;
  spec.seed = 7;
  spec.region = {-2.0, -3.0, 10.0, 5.0};
  spec.size_min = 1.0;
  spec.size_max = 1.5;
  spec.height = 1.0;
  const std::vector<Box> a = expand_random_obstacles(spec);
  const std::vector<Box> b = expand_random_obstacles(spec);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].size_x, b[i].size_x);
    EXPECT_EQ(a[i].size_y, b[i].size_y);
  }
  const double target = spec.density * spec.region.width() * spec.region.height();
  EXPECT_GE(total_area(a), target);
  EXPECT_LT(total_area(a), target + spec.size_max * spec.size_max);
  for (const Box& box : a) {
    EXPECT_GE(box.size_x, spec.size_min);
    EXPECT_LE(box.size_x, spec.size_max);
    EXPECT_GE(box.size_y, spec.size_min);
    EXPECT_LE(box.size_y, spec.size_max);
    EXPECT_DOUBLE_EQ(box.height, 1.0);
    EXPECT_DOUBLE_EQ(box.yaw, 0.0);
    EXPECT_GE(box.x - 0.5 * box.size_x, spec.region.min_x);
    EXPECT_LE(box.x + 0.5 * box.size_x, spec.region.max_x);
    EXPECT_GE(box.y - 0.5 * box.size_y, spec.region.min_y);
    EXPECT_LE(box.y + 0.5 * box.size_y, spec.region.max_y);
  }
  spec.seed = 8;
  const std::vector<Box> c = expand_random_obstacles(spec);
  ASSERT_FALSE(c.empty());
  EXPECT_NE(c[0].x, a[0].x);

  spec.density = 0.0;
  EXPECT_TRUE(expand_random_obstacles(spec).empty());
}

TEST(RandomObstacles, KeepClearOfStartAndWaypoints) {
  RandomObstacles spec;
  spec.density = 0.3;
  spec.seed = 11;
  spec.region = {-6.0, -6.0, 6.0, 6.0};
  const Vec2 start(0.0, 0.0);
  const std::vector<Vec2> waypoints = {{3.0, 3.0}, {-4.0, 2.0}, {5.0, -5.0}};
  const std::vector<Box> boxes = expand_random_obstacles(spec, start, waypoints);
  const double target = spec.density * spec.region.width() * spec.region.height();
  EXPECT_GE(total_area(boxes), target);
  EXPECT_LT(total_area(boxes), target + spec.size_max * spec.size_max);
  for (const Box& b : boxes) {
    EXPECT_GE(footprint_distance(b, start), kRandomStartClearance);
    EXPECT_GE(b.distance(start), kRandomStartClearance - 1e-9);
    for (const Vec2& w : waypoints) EXPECT_GE(footprint_distance(b, w), kRandomWaypointClearance);
  }
}

TEST(RandomObstacles, LoaderAppendsExpansionAfterStaticBoxes) {
  const std::string text = kHead +
                           "obstacles:\n  - {x: -5, y: -5, size_x: 1, size_y: 1, height: 1}\n"
                           "random_obstacles: {density: 0.05, seed: 3, region: [4, -6, 16, 6], size: [1.0, 1.5], "
                           "height: 0.7}\n";
  const Scenario s = load_scenario_from_string(text, "r.yaml");
  ASSERT_TRUE(s.random_obstacles.has_value());
  const RandomObstacles& spec = *s.random_obstacles;
  EXPECT_DOUBLE_EQ(spec.density, 0.05);
  EXPECT_EQ(spec.seed, 3u);
  EXPECT_DOUBLE_EQ(spec.region.min_x, 4.0);
  EXPECT_DOUBLE_EQ(spec.region.max_y, 6.0);
  EXPECT_DOUBLE_EQ(spec.size_min, 1.0);
  EXPECT_DOUBLE_EQ(spec.size_max, 1.5);
  ASSERT_GE(s.obstacles.size(), 2u);
  EXPECT_DOUBLE_EQ(s.obstacles[0].x, -5.0);
  const std::vector<Box> expected = expand_random_obstacles(spec, s.start.position(), s.waypoints);
  ASSERT_EQ(s.obstacles.size(), expected.size() + 1);
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(s.obstacles[i + 1].x, expected[i].x);
    EXPECT_DOUBLE_EQ(s.obstacles[i + 1].height, 0.7);
  }
}

TEST(ScenarioTerrain, BoundsContainEverything) {
  const double margin = 1.0;
  for (const char* file : {"boxes.yaml", "dynamic.yaml", "random.yaml", "empty.yaml"}) {
    const Scenario s = load_scenario((kScenarioDir / file).string());
    const Terrain t = scenario_terrain(s, 0.1, margin, 0.2);
    EXPECT_EQ(t.boxes.size(), s.obstacles.size()) << file;
    Rect inner = t.bounds;
    inner.min_x += margin - 1e-9;
    inner.min_y += margin - 1e-9;
    inner.max_x -= margin - 1e-9;
    inner.max_y -= margin - 1e-9;
    EXPECT_TRUE(inner.contains(s.start.position())) << file;
    for (const Vec2& w : s.waypoints) EXPECT_TRUE(inner.contains(w)) << file;
    for (const Box& b : s.obstacles) {
      for (double sx : {-0.5, 0.5})
        for (double sy : {-0.5, 0.5}) EXPECT_TRUE(inner.contains({b.x + sx * b.size_x, b.y + sy * b.size_y})) << file;
      EXPECT_NEAR(t.height.sample(b.x, b.y), b.height, 1e-6) << file;
    }
    for (const MovingBox& m : s.moving_obstacles)
      for (const Keyframe& k : m.keyframes) EXPECT_TRUE(inner.contains({k.x, k.y})) << file;
  }
}

TEST(ScenarioTerrain, RotatedBoxCornersAreInside) {
  Scenario s;
  s.waypoints = {{1.0, 0.0}};
  s.obstacles = {Box{5.0, 0.0, 4.0, 0.2, 1.0, std::numbers::pi / 2}};
  const Terrain t = scenario_terrain(s, 0.1, 0.0, 0.2);
  EXPECT_NEAR(t.bounds.max_y, 2.0, 1e-9);
  EXPECT_NEAR(t.bounds.min_y, -2.0, 1e-9);
  EXPECT_NEAR(t.bounds.max_x, 5.1, 1e-9);
  EXPECT_NEAR(t.bounds.min_x, 0.0, 1e-9);
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST(ScenarioGeometry, NamesABoxOnARobotOrTheBarAndAWaypointInsideABox) {
  const char* text = R"(
name: bad
duration_s: 10
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[3.0, 0.0], [6.0, 0.0]]
obstacles:
  - {x: 0.2, y: 1.1, size_x: 0.6, size_y: 0.6, height: 1.0}
  - {x: 6.0, y: 0.0, size_x: 1.0, size_y: 1.0, height: 1.0}
  - {x: 0.0, y: 0.0, size_x: 0.3, size_y: 0.3, height: 1.0}
)";
  const Scenario sc = load_scenario_from_string(text, "bad.yaml");
  const auto problems = scenario_geometry_problems(sc, 0.9, 0.5, 2.0);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_NE(problems[0].find("obstacles[0] (at 0.20, 1.10) overlaps robot 2"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("obstacles[0] (at 0.20, 1.10) overlaps the bar"), std::string::npos) << problems[1];
  EXPECT_NE(problems[2].find("obstacles[2] (at 0.00, 0.00) overlaps the bar"), std::string::npos) << problems[2];
  EXPECT_NE(problems[3].find("waypoints[1] (6.00, 0.00) lies inside obstacles[1]"), std::string::npos) << problems[3];
  // 5 cm of clearance is no problem.
  const char* fine = R"(
name: fine
duration_s: 10
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[3.0, 0.0]]
obstacles:
  - {x: 0.0, y: 1.8, size_x: 0.5, size_y: 0.5, height: 1.0}
)";
  EXPECT_TRUE(scenario_geometry_problems(load_scenario_from_string(fine, "fine.yaml"), 0.9, 0.5, 2.0).empty());
}

TEST(Scenario, ReliefElementsExpandIntoSlabs) {
  const Scenario s = load_scenario_from_string(kHead + R"(relief:
  - {type: ramp, x: 3.0, y: 0.0, length: 2.0, width: 4.0, to: 0.5}
  - {type: landing, x: 6.0, y: 0.0, size_x: 4.0, size_y: 4.0, height: 0.5}
  - {type: stairs, x: 8.0, y: 0.0, yaw_deg: 0, width: 4.0, steps: 5, rise: -0.1, run: 0.3, from: 0.5}
)",
                                               "relief.yaml");
  ASSERT_EQ(s.relief.size(), 1u + 1u + 4u);  // the last tread is the floor
  EXPECT_NEAR(relief_height(s.relief, 3.8, 1.0), 0.2, 1e-9);
  EXPECT_NEAR(relief_height(s.relief, 6.5, -1.5), 0.5, 1e-12);
  EXPECT_NEAR(relief_height(s.relief, 8.15, 0.0), 0.4, 1e-12);
  EXPECT_NEAR(relief_height(s.relief, 9.45, 0.0), 0.0, 1e-12);
}

TEST(Scenario, BadReliefIsAUserErrorNamingTheElement) {
  expect_error(kHead + "relief:\n  - {type: pyramid, x: 1, y: 1}\n", {"bad.yaml:6:", "relief[0].type", "pyramid"});
  expect_error(kHead + "relief:\n  - {type: ramp, x: 1, y: 1, length: 0.5, width: 2, to: 0.6}\n",
               {"relief[0].to", "slope of 50.2 deg", "steeper than 45"});
  expect_error(kHead + "relief:\n  - {type: stairs, x: 1, y: 1, width: 2, steps: 4, rise: 0, run: 0.3}\n",
               {"relief[0].rise", "must not be 0"});
  expect_error(kHead + "relief:\n  - {type: stairs, x: 1, y: 1, width: 2, steps: 4, rise: -0.2, run: 0.3, from: 0.5}\n",
               {"relief[0].steps", "0.5 + 4 x -0.2 = -0.300"});
  expect_error(kHead + "relief:\n  - {type: landing, x: 1, y: 1, size_x: 2, size_y: 2, heigth: 0.3}\n",
               {"unknown key 'relief[0].heigth'", "did you mean 'height'"});
}

TEST(Scenario, AStartOnReliefIsAGeometryProblem) {
  const Scenario s = load_scenario_from_string(
      kHead + "relief:\n  - {type: landing, x: 0.0, y: 1.0, size_x: 1.0, size_y: 1.0, height: 0.2}\n", "on.yaml");
  const auto problems = scenario_geometry_problems(s, 0.9, 0.5, 2.0);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("robot 2 at the start pose (0.00, 1.00) stands on relief"), std::string::npos)
      << problems[0];
}

TEST(ScenarioTerrain, StairsAreWalkedOnAndTheirCliffsAreObstacles) {
  // Four steps of 12 cm up along +x, 2 m wide (y in [-1, 1]): the risers are steps, the flight's sides cliffs.
  const Scenario s = load_scenario_from_string(
      kHead + "relief:\n  - {type: stairs, x: 1.0, y: 0.0, width: 2.0, steps: 4, rise: 0.12, run: 0.5}\n",
      "stairs.yaml");
  const Terrain t = scenario_terrain(s, 0.1, 2.0, 0.2);
  EXPECT_FLOAT_EQ(t.ground.sample(1.25, 0.0), 0.12f);
  EXPECT_FLOAT_EQ(t.height.sample(1.25, 0.0), 0.0f) << "the boxes' grid holds no relief";
  EXPECT_FLOAT_EQ(t.ground.sample(2.75, 0.5), 0.48f);
  EXPECT_GT(t.distance.query(1.75, 0.0), 0.8) << "the middle of the flight is a metre from its cliffs";
  EXPECT_LT(t.distance.query(2.75, 0.95), 0.1) << "the side of the 48 cm tread is a cliff";
  EXPECT_GT(t.distance.query(1.25, 0.95), 0.05) << "the 12 cm tread's side is a step, not a cliff";
  const Terrain lower = scenario_terrain(s, 0.1, 2.0, 0.1);
  EXPECT_LT(lower.distance.query(1.5, 0.0), 0.1) << "with max_step 0.1 m every riser is a cliff";
}

}  // namespace
}  // namespace tandem
