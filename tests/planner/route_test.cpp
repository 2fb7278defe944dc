#include "planner/route.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <numbers>
#include <random>
#include <thread>
#include <vector>

#include "core/error.h"

namespace tandem {
namespace {

constexpr double kPi = std::numbers::pi;

/// The paper's system (SystemGeometry's defaults): L = 2, bases 0.9 x 0.5 at object y = -+1, no margin.
SystemGeometry paper_geometry() { return SystemGeometry{}; }

/// The same grown by the route's clearance: what every state of a route is checked against.
SystemGeometry grown(const RouteOptions& o) {
  SystemGeometry g = paper_geometry();
  g.margin += o.clearance;
  return g;
}

bool collides(const SE2& q, const SystemGeometry& g, const std::vector<Box>& boxes) {
  return system_collides(SystemConfiguration{q, 0.0, 0.0}, g, boxes);
}

/// A row of unit boxes along world y at x, centres from y0 + 0.5 to y1 - 0.5 (covers [y0, y1]).
void add_wall_y(std::vector<Box>& boxes, double x, double y0, double y1) {
  for (double y = y0 + 0.5; y <= y1 - 0.5 + 1e-9; y += 1.0) boxes.push_back({x, y, 1.0, 1.0, 1.0, 0.0});
}

/// Every grid pose of the dense route is free under the grown geometry (the start under the nominal one), and the
/// simplified route, sampled every 2 cm with yaws interpolated, is free for the real (ungrown) system.
void expect_collision_free(const Route& r, const std::vector<Box>& boxes, const RouteOptions& o) {
  ASSERT_TRUE(r.found);
  ASSERT_FALSE(r.dense.empty());
  EXPECT_FALSE(collides(r.dense[0], paper_geometry(), boxes));
  for (std::size_t i = 1; i < r.dense.size(); ++i)
    EXPECT_FALSE(collides(r.dense[i], grown(o), boxes))
        << "dense pose " << i << " at " << r.dense[i].x << ", " << r.dense[i].y;
  ASSERT_EQ(r.points.size(), r.yaws.size());
  constexpr double kStep = 0.02;
  for (std::size_t i = 0; i + 1 < r.points.size(); ++i) {
    const double len = (r.points[i + 1] - r.points[i]).norm();
    const int n = std::max(1, static_cast<int>(std::ceil(std::max(len, std::abs(r.yaws[i + 1] - r.yaws[i])) / kStep)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const Vec2 p = r.points[i] + t * (r.points[i + 1] - r.points[i]);
      const SE2 q{p.x(), p.y(), r.yaws[i] + t * (r.yaws[i + 1] - r.yaws[i])};
      ASSERT_FALSE(collides(q, paper_geometry(), boxes)) << "segment " << i << " at t = " << t;
    }
  }
}

/// The route's polyline length, recomputed.
double polyline_length(const std::vector<Vec2>& pts) {
  double l = 0.0;
  for (std::size_t i = 0; i + 1 < pts.size(); ++i) l += (pts[i + 1] - pts[i]).norm();
  return l;
}

TEST(Route, EmptyWorldIsTheStraightLine) {
  const RouteOptions o;
  const SE2 start{0.0, 0.0, 0.3};
  const Vec2 goal(10.0, 4.0);
  const Route r = plan_route({}, paper_geometry(), start, {goal}, o);
  ASSERT_TRUE(r.found);
  EXPECT_NEAR(r.length, std::hypot(10.0, 4.0), o.cell);
  EXPECT_GE(r.length, std::hypot(10.0, 4.0) - 1e-9);
  EXPECT_EQ(r.points.size(), 2u);  // start and goal: the shortcut removes every grid point
  EXPECT_EQ(r.points.front(), start.position());
  EXPECT_NEAR((r.points.back() - goal).norm(), 0.0, 1e-12);  // the goal itself, not its grid neighbour
  EXPECT_DOUBLE_EQ(r.yaws.front(), 0.3);
  EXPECT_NEAR(r.yaws.back(), 0.3, 1e-12);  // turning costs, so it does not turn
  ASSERT_EQ(r.waypoint_index.size(), 1u);
  EXPECT_EQ(r.waypoint_index[0], 1);
  EXPECT_NEAR(polyline_length(r.points), r.length, 1e-12);
  EXPECT_NEAR(shortest_route_length({}, paper_geometry(), start, {goal}, o), r.length, 1e-12);
}

TEST(Route, WallWithAGapAtOneEndIsPassedThroughTheGap) {
  // A wall at x = 5 (x in [4.5, 5.5]) across the straight line (0, 0) -> (10, 0), with a 3.5 m gap for
  // y in [2, 5.5] near its upper end.
  std::vector<Box> boxes;
  add_wall_y(boxes, 5.0, -8.0, 2.0);
  add_wall_y(boxes, 5.0, 5.5, 8.0);
  const RouteOptions o;
  const Route r = plan_route(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {{10.0, 0.0}}, o);
  expect_collision_free(r, boxes, o);
  EXPECT_GT(r.length, 10.0 + 1.0);
  // Where the route crosses the wall's line it is inside the gap.
  bool crossed = false;
  for (std::size_t i = 0; i + 1 < r.dense.size(); ++i)
    if (r.dense[i].x < 5.0 && r.dense[i + 1].x >= 5.0) {
      crossed = true;
      EXPECT_GT(r.dense[i + 1].y, 2.0);
      EXPECT_LT(r.dense[i + 1].y, 5.5);
    }
  EXPECT_TRUE(crossed);
  EXPECT_LE(r.points.size(), 6u);  // a few waypoints, not the hundreds of the grid path
}

TEST(Route, UShapedPocketInFrontOfTheStartIsGoneAround) {
  // The pocket: a back wall x in [4, 5], y in [-3.5, 3.5], and side walls x in [1, 4], |y| in [3, 3.5]; open
  // toward the start at x = 1. The goal is behind the back wall.
  std::vector<Box> boxes;
  add_wall_y(boxes, 4.5, -3.5, 3.5);
  for (double x = 1.5; x <= 3.5; x += 1.0) {
    boxes.push_back({x, 3.25, 1.0, 0.5, 1.0, 0.0});
    boxes.push_back({x, -3.25, 1.0, 0.5, 1.0, 0.0});
  }
  const RouteOptions o;
  const Route r = plan_route(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {{8.0, 0.0}}, o);
  expect_collision_free(r, boxes, o);
  double max_abs_y = 0.0;
  for (const SE2& q : r.dense) max_abs_y = std::max(max_abs_y, std::abs(q.y));
  EXPECT_GT(max_abs_y, 3.5 + 0.45);  // beyond the side walls by at least half a base
  EXPECT_GT(r.length, 8.0 + 2.0);
  EXPECT_LE(r.points.size(), 8u);  // 7 today, of 52 grid poses: the turns of the bar need a few more
  EXPECT_GT(r.dense.size(), 4 * r.points.size());
}

TEST(Route, EnclosedGoalIsNotFound) {
  // A closed ring of boxes around the goal (5, 0): walls 0.5 m thick around [3, 7] x [-2, 2].
  std::vector<Box> boxes{{5.0, 1.75, 4.0, 0.5, 1.0, 0.0},
                         {5.0, -1.75, 4.0, 0.5, 1.0, 0.0},
                         {3.25, 0.0, 0.5, 4.0, 1.0, 0.0},
                         {6.75, 0.0, 0.5, 4.0, 1.0, 0.0}};
  const Route r = plan_route(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {{5.0, 0.0}});
  EXPECT_FALSE(r.found);
  EXPECT_TRUE(r.points.empty());
  EXPECT_GT(r.expanded, 0);
  EXPECT_TRUE(std::isnan(shortest_route_length(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {{5.0, 0.0}})));
}

TEST(Route, WaypointWithNoFreeStateNearIsNotFoundWithoutASearch) {
  // The goal in the middle of a 3 m box: no state within a cell of it is free, so nothing is expanded.
  const std::vector<Box> boxes{{6.0, 0.0, 3.0, 3.0, 1.0, 0.0}};
  const Route r = plan_route(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {{6.0, 0.0}});
  EXPECT_FALSE(r.found);
  EXPECT_EQ(r.expanded, 0);
}

TEST(Route, AGoalByACornerIsPassedWithinTheWaypointReach) {
  // Walls with faces at x = 10 and y = 3; the goal (8.9, 1.9) is 1.1 m from both, where no yaw fits the 2.5 m-wide
  // system within one cell under the clearance. Within 0.45 m it fits.
  const std::vector<Box> boxes{{10.5, 0.0, 1.0, 8.0, 1.0, 0.0}, {6.5, 3.5, 7.0, 1.0, 1.0, 0.0}};
  const Vec2 goal(8.9, 1.9);
  RouteOptions o;
  o.waypoint_reach = 0.0;
  const Route off = plan_route(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {goal}, o);
  EXPECT_FALSE(off.found);
  EXPECT_EQ(off.expanded, 0) << "no state within a cell of the goal is free";
  o.waypoint_reach = 0.45;
  const Route on = plan_route(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {goal}, o);
  expect_collision_free(on, boxes, o);
  EXPECT_LE((on.points.back() - goal).norm(), 0.45 + 1e-9);
  EXPECT_GT((on.points.back() - goal).norm(), o.cell) << "it ends where the system fits, not on the goal";
  const RouteField field(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {goal}, o);
  EXPECT_TRUE(field.reachable());
  o.waypoint_reach = 0.0;
  EXPECT_FALSE(RouteField(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {goal}, o).reachable());
}

TEST(Route, OneAndTwoYawBinsStillPlan) {
  // One bin: the bar never turns; two: it turns only by 90 deg. Both find the straight line in an empty world.
  for (const int bins : {1, 2}) {
    RouteOptions o;
    o.yaw_bins = bins;
    const Route r = plan_route({}, paper_geometry(), {1.0, -2.0, 2.5}, {{-3.0, 4.0}}, o);
    ASSERT_TRUE(r.found) << bins;
    EXPECT_NEAR(r.length, std::hypot(4.0, 6.0), 1e-9) << bins;
    EXPECT_NEAR(r.yaws.back(), 2.5, 1e-12) << bins;
  }
}

TEST(Route, NarrowGapIsPassedWithTheBarTurned) {
  // A 1.8 m gap (y in [-0.9, 0.9]) in a long wall at x = 5: narrower than the pair abreast (L + base width = 2.5 m,
  // 2.8 m with the clearance) but wider than a base length (0.9 m, 1.2 m with it). Around the wall is 24 m longer.
  std::vector<Box> boxes;
  add_wall_y(boxes, 5.0, -12.9, -0.9);
  add_wall_y(boxes, 5.0, 0.9, 12.9);
  const RouteOptions o;
  const Route r = plan_route(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {{10.0, 0.0}}, o);
  expect_collision_free(r, boxes, o);
  EXPECT_LT(r.length, 10.5);  // through the gap
  // In the gap the bar points along the travel direction (+x): object yaw = -90 deg or +90 deg, pi/2 modulo pi.
  bool in_gap = false;
  for (const SE2& q : r.dense)
    if (std::abs(q.x - 5.0) < 0.25) {
      in_gap = true;
      EXPECT_LT(std::abs(std::remainder(q.yaw - 0.5 * kPi, kPi)), 15.0 * kPi / 180.0) << "yaw " << q.yaw;
    }
  EXPECT_TRUE(in_gap);
}

TEST(Route, RoomyClearanceIsKeptWhereADetourIsCheapAndGivenUpWhereItIsNot) {
  // A box 0.2 m beside the footprint of the straight line (0, 0) -> (10, 0): the pair abreast reaches y = 1.25,
  // the box starts at y = 1.45. Free under the clearance (0.15), not under a roomy clearance of 0.4.
  const std::vector<Box> box{{5.0, 1.95, 1.0, 1.0, 1.0, 0.0}};
  RouteOptions plain;
  RouteOptions roomy = plain;
  roomy.roomy_clearance = 0.4;
  roomy.tight_weight = 3.0;
  const SE2 start{0.0, 0.0, 0.0};
  const Route straight = plan_route(box, paper_geometry(), start, {{10.0, 0.0}}, plain);
  const Route wide = plan_route(box, paper_geometry(), start, {{10.0, 0.0}}, roomy);
  expect_collision_free(wide, box, roomy);
  EXPECT_NEAR(straight.length, 10.0, 1e-9);
  EXPECT_GT(wide.length, straight.length);
  EXPECT_LT(wide.length, straight.length + 0.5) << "a small bend, not a detour";
  // The simplified route keeps the roomy clearance (sampled every 2 cm; the checks sample every half cell).
  SystemGeometry kept = paper_geometry();
  kept.margin = roomy.roomy_clearance - 0.05;
  for (std::size_t i = 0; i + 1 < wide.points.size(); ++i)
    for (int k = 0; k <= 100; ++k) {
      const double t = k / 100.0;
      const Vec2 p = wide.points[i] + t * (wide.points[i + 1] - wide.points[i]);
      EXPECT_FALSE(collides({p.x(), p.y(), wide.yaws[i] + t * (wide.yaws[i + 1] - wide.yaws[i])}, kept, box))
          << "segment " << i << " at t = " << t;
    }
  // SPL's shortest ignores the preference.
  EXPECT_NEAR(shortest_route_length(box, paper_geometry(), start, {{10.0, 0.0}}, roomy), straight.length, 1e-9);
  // The route field has the A*'s optimum under the same costs.
  const RouteField field(box, paper_geometry(), start, {{10.0, 0.0}}, roomy);
  const Route f = field.route_from(start, 0);
  ASSERT_TRUE(f.found);
  EXPECT_NEAR(f.cost, wide.cost, 1e-6 * wide.cost);

  // A 1.8 m gap in a long wall: the pair passes single file, 0.5 m wide, never roomy at 0.8 m (2.1 m). Around the
  // wall is 24 m longer, more than the tight stretch's extra cost: the route still takes the gap.
  std::vector<Box> wall;
  add_wall_y(wall, 5.0, -12.9, -0.9);
  add_wall_y(wall, 5.0, 0.9, 12.9);
  roomy.roomy_clearance = 0.8;
  const Route gap = plan_route(wall, paper_geometry(), start, {{10.0, 0.0}}, roomy);
  expect_collision_free(gap, wall, roomy);
  EXPECT_LT(gap.length, 10.5);
  EXPECT_GT(gap.cost, plan_route(wall, paper_geometry(), start, {{10.0, 0.0}}, plain).cost) << "the gap costs more";
}

TEST(Route, WaypointsArePassedInOrder) {
  // The far waypoint first, then back to the near one: a search to the nearest would stop at (2, 0).
  const RouteOptions o;
  const std::vector<Vec2> wps{{8.0, 0.0}, {2.0, 0.0}};
  const Route r = plan_route({}, paper_geometry(), {0.0, 0.0, 0.0}, wps, o);
  ASSERT_TRUE(r.found);
  ASSERT_EQ(r.waypoint_index.size(), 2u);
  EXPECT_LT(r.waypoint_index[0], r.waypoint_index[1]);
  EXPECT_EQ(r.waypoint_index[1], static_cast<int>(r.points.size()) - 1);
  for (std::size_t k = 0; k < wps.size(); ++k) EXPECT_LE((r.points[r.waypoint_index[k]] - wps[k]).norm(), o.cell);
  EXPECT_NEAR(r.length, 8.0 + 6.0, 2.0 * o.cell);

  // A square tour around a box in the middle: every waypoint, in order, each kept in the simplified route.
  const std::vector<Box> boxes{{3.0, 3.0, 1.5, 1.5, 1.0, 0.0}};
  const std::vector<Vec2> tour{{6.0, 0.0}, {6.0, 6.0}, {0.0, 6.0}, {0.0, 0.5}};
  const Route t = plan_route(boxes, paper_geometry(), {0.0, 0.0, 0.0}, tour, o);
  expect_collision_free(t, boxes, o);
  ASSERT_EQ(t.waypoint_index.size(), tour.size());
  for (std::size_t k = 0; k < tour.size(); ++k) {
    if (k > 0) {
      EXPECT_LT(t.waypoint_index[k - 1], t.waypoint_index[k]);
    }
    EXPECT_LE((t.points[t.waypoint_index[k]] - tour[k]).norm(), o.cell) << "waypoint " << k;
  }
  EXPECT_GE(t.length, 6.0 + 6.0 + 6.0 + 5.5 - 4.0 * o.cell);
}

TEST(Route, StartTooCloseForTheClearanceMovesOffToAFreeState) {
  // Base 1 covers y in [-1.25, -0.75]; a box 0.1 m below it: free for the system, not with the 0.15 m clearance.
  const std::vector<Box> boxes{{0.0, -1.85, 2.0, 1.0, 1.0, 0.0}};
  const SE2 start{0.0, 0.0, 0.0};
  const RouteOptions o;
  ASSERT_FALSE(collides(start, paper_geometry(), boxes));
  ASSERT_TRUE(collides(start, grown(o), boxes));
  const Route r = plan_route(boxes, paper_geometry(), start, {{0.0, 5.0}}, o);
  expect_collision_free(r, boxes, o);
  EXPECT_EQ(r.points.front(), start.position());
  EXPECT_NEAR(r.length, 5.0, 2.0 * o.cell);
}

TEST(Route, BadInputIsAUserErrorAndAnExhaustedBudgetIsNotFound) {
  EXPECT_THROW(plan_route({}, paper_geometry(), {}, {}), UserError);
  RouteOptions bad;
  bad.cell = 0.0;
  EXPECT_THROW(plan_route({}, paper_geometry(), {}, {{1.0, 0.0}}, bad), UserError);
  bad = RouteOptions{};
  bad.yaw_bins = 0;
  EXPECT_THROW(plan_route({}, paper_geometry(), {}, {{1.0, 0.0}}, bad), UserError);
  EXPECT_THROW(plan_route({}, paper_geometry(), {std::nan(""), 0.0, 0.0}, {{1.0, 0.0}}), UserError);
  RouteOptions tiny;
  tiny.max_states = 1000;  // the grid alone has more states
  EXPECT_FALSE(plan_route({}, paper_geometry(), {}, {{10.0, 0.0}}, tiny).found);
}

TEST(Route, PaperScenariosAndARandom30mWorldPlanFast) {
  const RouteOptions o;
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  // Corridor (configs/scenarios/corridor.yaml): a 2 m gap, goal 7 m ahead: through it with the bar turned.
  const std::vector<Box> corridor{{3.0, 1.75, 1.5, 1.5, 1.0, 0.0}, {3.0, -1.75, 1.5, 1.5, 1.0, 0.0}};
  Clock::time_point t0 = Clock::now();
  const Route c = plan_route(corridor, paper_geometry(), {0.0, 0.0, 0.0}, {{7.0, 0.0}}, o);
  const double corridor_s = seconds(t0);
  expect_collision_free(c, corridor, o);
  EXPECT_LT(c.length, 7.5);
  // Boxes (configs/scenarios/boxes.yaml): two waypoints through two corridors.
  const std::vector<Box> boxes{
      {3.0, 2.0, 1.5, 1.5, 1.0, 0.0}, {3.0, -2.0, 1.5, 1.5, 1.0, 0.0}, {7.0, 1.0, 1.5, 1.5, 1.0, 0.0}};
  t0 = Clock::now();
  const Route b = plan_route(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {{3.0, 0.0}, {6.89, 3.89}}, o);
  const double boxes_s = seconds(t0);
  expect_collision_free(b, boxes, o);

  // 20 random boxes (sides 1-1.5 m, any yaw) over a 30 x 30 m world, start and goal at opposite corners.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(3.0, 27.0), side(1.0, 1.5), yaw(0.0, kPi);
  std::vector<Box> world;
  while (world.size() < 20) world.push_back({pos(rng), pos(rng), side(rng), side(rng), 1.0, yaw(rng)});
  t0 = Clock::now();
  const Route w = plan_route(world, paper_geometry(), {0.0, 0.0, 0.0}, {{30.0, 30.0}}, o);
  const double world_s = seconds(t0);
  expect_collision_free(w, world, o);
  EXPECT_GE(w.length, std::hypot(30.0, 30.0) - 1e-9);
  // Measured (RelWithDebInfo -O2, one core of the 2-core dev machine): the random 30 m world 32-42 ms (14,759 states
  // expanded, 43.35 m, 8 points), Corridor 1.6-1.9 ms (319 states), Boxes 4-8 ms (1,351 states); 50-95 ms, 6-22 ms and
  // 13-25 ms with both cores busy with a training run (load 6.5). A timed assertion would be flaky, so there is none.
  std::cout << "route timing: corridor " << corridor_s * 1e3 << " ms (" << c.expanded << " states, length " << c.length
            << " m), boxes " << boxes_s * 1e3 << " ms (" << b.expanded << " states, length " << b.length
            << " m), random 30 m " << world_s * 1e3 << " ms (" << w.expanded << " states, length " << w.length << " m, "
            << w.points.size() << " points)\n";
}

// --- RouteField ---------------------------------------------------------------------------------------------------

/// The Corridor scenario (configs/scenarios/corridor.yaml): a 2 m gap between two boxes, the goal 7 m ahead.
std::vector<Box> corridor_world() { return {{3.0, 1.75, 1.5, 1.5, 1.0, 0.0}, {3.0, -1.75, 1.5, 1.5, 1.0, 0.0}}; }

/// A dead end in front of the start: the U-shaped pocket of UShapedPocketInFrontOfTheStartIsGoneAround.
std::vector<Box> pocket_world() {
  std::vector<Box> boxes;
  add_wall_y(boxes, 4.5, -3.5, 3.5);
  for (double x = 1.5; x <= 3.5; x += 1.0) {
    boxes.push_back({x, 3.25, 1.0, 0.5, 1.0, 0.0});
    boxes.push_back({x, -3.25, 1.0, 0.5, 1.0, 0.0});
  }
  return boxes;
}

/// The 20 random boxes over 30 x 30 m of PaperScenariosAndARandom30mWorldPlanFast.
std::vector<Box> random_world() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(3.0, 27.0), side(1.0, 1.5), yaw(0.0, kPi);
  std::vector<Box> world;
  while (world.size() < 20) world.push_back({pos(rng), pos(rng), side(rng), side(rng), 1.0, yaw(rng)});
  return world;
}

TEST(RouteField, FromTheAnchorMatchesPlanRoute) {
  // The same grid (anchored at the start) and the same optimum: the route from the anchor has plan_route's grid
  // cost. Its length is that of the shortcut of one of the many grid paths of that cost (a turn in place then a step
  // costs what the step turning does), which the descent and the A* choose differently: 13.35 vs 13.43 m in the
  // pocket, 8.518 vs 8.523 m for Boxes, equal for Corridor and the wall; so the length is compared within 2 %.
  const RouteOptions o;
  struct World {
    const char* name;
    std::vector<Box> boxes;
    SE2 start;
    std::vector<Vec2> waypoints;
  };
  std::vector<Box> wall;
  add_wall_y(wall, 5.0, -8.0, 2.0);
  add_wall_y(wall, 5.0, 5.5, 8.0);
  const std::vector<World> worlds{
      {"corridor", corridor_world(), {0.0, 0.0, 0.0}, {{7.0, 0.0}}},
      {"pocket (dead end)", pocket_world(), {0.0, 0.0, 0.0}, {{8.0, 0.0}}},
      {"wall with a gap", wall, {0.0, 0.0, 0.0}, {{10.0, 0.0}}},
      {"boxes, two waypoints",
       {{3.0, 2.0, 1.5, 1.5, 1.0, 0.0}, {3.0, -2.0, 1.5, 1.5, 1.0, 0.0}, {7.0, 1.0, 1.5, 1.5, 1.0, 0.0}},
       {0.0, 0.0, 0.0},
       {{3.0, 0.0}, {6.89, 3.89}}},
  };
  for (const World& w : worlds) {
    const Route a = plan_route(w.boxes, paper_geometry(), w.start, w.waypoints, o);
    const RouteField field(w.boxes, paper_geometry(), w.start, w.waypoints, o);
    EXPECT_TRUE(field.reachable()) << w.name;
    const Route f = field.route_from(w.start, 0);
    expect_collision_free(f, w.boxes, o);
    ASSERT_TRUE(a.found) << w.name;
    EXPECT_NEAR(f.cost, a.cost, 1e-6 * a.cost) << w.name;
    EXPECT_NEAR(f.length, a.length, 0.02 * a.length) << w.name;
    EXPECT_GE(f.cost, f.length - 1e-9) << w.name;
    EXPECT_EQ(f.points.front(), w.start.position()) << w.name;
    EXPECT_DOUBLE_EQ(f.yaws.front(), w.start.yaw) << w.name;
    ASSERT_EQ(f.waypoint_index.size(), w.waypoints.size()) << w.name;
    EXPECT_EQ(f.waypoint_index.back(), static_cast<int>(f.points.size()) - 1) << w.name;
    EXPECT_NEAR(polyline_length(f.points), f.length, 1e-12) << w.name;
    std::cout << "route field vs plan_route (" << w.name << "): length " << f.length << " / " << a.length
              << " m, dense " << f.dense.size() << " / " << a.dense.size() << ", grid cost " << f.cost << " / "
              << a.cost << "\n";
  }
}

TEST(RouteField, FromOffGridPosesIsFoundAndCollisionFree) {
  const RouteOptions o;
  const std::vector<Box> world = random_world();
  const SE2 anchor{0.0, 0.0, 0.0};
  const std::vector<Vec2> goal{{30.0, 30.0}};
  const RouteField field(world, paper_geometry(), anchor, goal, o);
  ASSERT_TRUE(field.reachable());
  const double deg = kPi / 180.0;
  // 0.37 m and 7 deg off the anchor, then poses across the world off the grid in x, y and yaw (any that the real
  // system has free), one of them half a turn around (the footprint repeats) and one outside the grid's box.
  const std::vector<SE2> poses{{0.37, 0.0, 7.0 * deg},     {0.37, -0.37, -7.0 * deg}, {12.37, 5.81, 33.0 * deg},
                               {20.13, 17.9, -71.0 * deg}, {7.77, 24.4, 187.0 * deg}, {27.1, 26.3, 95.0 * deg},
                               {-2.6, 14.2, 12.0 * deg}};
  int found = 0;
  for (const SE2& q : poses) {
    if (collides(q, paper_geometry(), world)) continue;
    const Route r = field.route_from(q, 0);
    expect_collision_free(r, world, o);
    ++found;
    EXPECT_EQ(r.points.front(), q.position());
    EXPECT_DOUBLE_EQ(r.yaws.front(), q.yaw);
    EXPECT_NEAR((r.points.back() - goal[0]).norm(), 0.0, o.cell);
    EXPECT_GE(r.length, (goal[0] - q.position()).norm() - o.cell);
    // Near plan_route from the same pose (its own grid, anchored there): within a few cells.
    const Route a = plan_route(world, paper_geometry(), q, goal, o);
    ASSERT_TRUE(a.found);
    EXPECT_NEAR(r.length, a.length, 4.0 * o.cell) << q.x << ", " << q.y;
  }
  EXPECT_GE(found, 5);
  // Far outside the grid there is no state to join.
  EXPECT_FALSE(field.route_from({-100.0, 0.0, 0.0}, 0).found);
}

TEST(RouteField, FromALaterWaypointPassesTheRestInOrder) {
  const RouteOptions o;
  const std::vector<Box> boxes{{3.0, 3.0, 1.5, 1.5, 1.0, 0.0}};
  const std::vector<Vec2> tour{{6.0, 0.0}, {6.0, 6.0}, {0.0, 6.0}, {0.0, 0.5}};
  const RouteField field(boxes, paper_geometry(), {0.0, 0.0, 0.0}, tour, o);
  ASSERT_TRUE(field.reachable());
  // Halfway along the second leg, heading for waypoint 1 (index 1): then waypoints 2 and 3.
  const SE2 q{6.11, 2.93, 0.2};
  for (int first = 0; first < static_cast<int>(tour.size()); ++first) {
    const Route r = field.route_from(q, first);
    expect_collision_free(r, boxes, o);
    const std::vector<Vec2> rest(tour.begin() + first, tour.end());
    ASSERT_EQ(r.waypoint_index.size(), rest.size()) << first;
    for (std::size_t k = 0; k < rest.size(); ++k) {
      if (k > 0) {
        EXPECT_LT(r.waypoint_index[k - 1], r.waypoint_index[k]) << first;
      }
      EXPECT_LE((r.points[r.waypoint_index[k]] - rest[k]).norm(), o.cell) << "first " << first << ", waypoint " << k;
    }
    const Route a = plan_route(boxes, paper_geometry(), q, rest, o);
    ASSERT_TRUE(a.found);
    EXPECT_NEAR(r.length, a.length, 4.0 * o.cell) << first;
  }
  EXPECT_NEAR(field.route_from(q, 1).length, (tour[1] - q.position()).norm() + 6.0 + 5.5, 4.0 * o.cell);
}

TEST(RouteField, UnreachableGoalsAndTooBigGridsAreNotFoundAndBadInputIsAUserError) {
  // The goal enclosed by a ring of boxes, and a goal inside a 3 m box.
  const std::vector<Box> ring{{5.0, 1.75, 4.0, 0.5, 1.0, 0.0},
                              {5.0, -1.75, 4.0, 0.5, 1.0, 0.0},
                              {3.25, 0.0, 0.5, 4.0, 1.0, 0.0},
                              {6.75, 0.0, 0.5, 4.0, 1.0, 0.0}};
  const RouteField enclosed(ring, paper_geometry(), {0.0, 0.0, 0.0}, {{5.0, 0.0}});
  EXPECT_FALSE(enclosed.reachable());
  EXPECT_FALSE(enclosed.route_from({0.0, 0.0, 0.0}, 0).found);
  EXPECT_TRUE(enclosed.route_from({0.3, -0.6, 1.0}, 0).points.empty());
  const RouteField inside({{6.0, 0.0, 3.0, 3.0, 1.0, 0.0}}, paper_geometry(), {0.0, 0.0, 0.0}, {{6.0, 0.0}});
  EXPECT_FALSE(inside.reachable());
  // An unreachable later waypoint makes every earlier leg unreachable too; from past it the rest is fine.
  const RouteField later(ring, paper_geometry(), {0.0, 0.0, 0.0}, {{5.0, 0.0}, {0.0, 5.0}});
  EXPECT_FALSE(later.reachable());
  EXPECT_TRUE(later.route_from({0.0, 0.0, 0.0}, 1).found);

  RouteOptions tiny;
  tiny.max_states = 1000;  // the grid alone has more states
  const RouteField big({}, paper_geometry(), {}, {{10.0, 0.0}}, tiny);
  EXPECT_FALSE(big.reachable());
  EXPECT_FALSE(big.route_from({}, 0).found);

  EXPECT_THROW(RouteField({}, paper_geometry(), {}, {}), UserError);
  RouteOptions bad;
  bad.yaw_bins = 0;
  EXPECT_THROW(RouteField({}, paper_geometry(), {}, {{1.0, 0.0}}, bad), UserError);
  const RouteField ok({}, paper_geometry(), {}, {{1.0, 0.0}});
  EXPECT_THROW(ok.route_from({std::nan(""), 0.0, 0.0}, 0), UserError);
  EXPECT_THROW(ok.route_from({}, 1), UserError);
  EXPECT_THROW(ok.route_from({}, -1), UserError);
}

TEST(RouteField, FewYawBinsAndAZeroYawWeightStillDescend) {
  // One and two bins; and turning for free (turns in place then leave the cost-to-go flat, which the descent
  // must still cross): through the narrow gap, which needs the bar turned.
  std::vector<Box> boxes;
  add_wall_y(boxes, 5.0, -12.9, -0.9);
  add_wall_y(boxes, 5.0, 0.9, 12.9);
  for (const int bins : {1, 2}) {
    RouteOptions o;
    o.yaw_bins = bins;
    const RouteField field({}, paper_geometry(), {1.0, -2.0, 2.5}, {{-3.0, 4.0}}, o);
    const Route r = field.route_from({1.0, -2.0, 2.5}, 0);
    ASSERT_TRUE(r.found) << bins;
    EXPECT_NEAR(r.length, std::hypot(4.0, 6.0), 1e-9) << bins;
  }
  RouteOptions o;
  o.yaw_weight = 0.0;
  const RouteField field(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {{10.0, 0.0}}, o);
  ASSERT_TRUE(field.reachable());
  const Route r = field.route_from({0.0, 0.0, 0.0}, 0);
  expect_collision_free(r, boxes, o);
  EXPECT_LT(r.length, 10.5);
  const Route a = plan_route(boxes, paper_geometry(), {0.0, 0.0, 0.0}, {{10.0, 0.0}}, o);
  EXPECT_NEAR(r.length, a.length, 2.0 * o.cell);
  expect_collision_free(field.route_from({0.37, 0.21, 0.4}, 0), boxes, o);
}

TEST(RouteField, ConcurrentCallsMatchSerialOnes) {
  const RouteOptions o;
  const std::vector<Box> world = random_world();
  const RouteField field(world, paper_geometry(), {0.0, 0.0, 0.0}, {{15.0, 15.0}, {30.0, 30.0}}, o);
  ASSERT_TRUE(field.reachable());
  std::vector<std::pair<SE2, int>> queries;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(0.0, 30.0), yaw(-kPi, kPi);
  while (queries.size() < 24) {
    const SE2 q{pos(rng), pos(rng), yaw(rng)};
    if (!collides(q, paper_geometry(), world)) queries.push_back({q, static_cast<int>(queries.size() % 2)});
  }
  std::vector<Route> serial;
  for (const auto& [q, first] : queries) serial.push_back(field.route_from(q, first));
  constexpr int kThreads = 4, kRepeats = 3;
  std::vector<std::vector<Route>> results(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      for (int rep = 0; rep < kRepeats; ++rep)
        for (std::size_t i = 0; i < queries.size(); ++i) {
          const std::size_t j = (i + static_cast<std::size_t>(t) * 5) % queries.size();  // each its own order
          const Route r = field.route_from(queries[j].first, queries[j].second);
          if (rep == kRepeats - 1) {
            results[t].resize(queries.size());
            results[t][j] = r;
          }
        }
    });
  for (std::thread& th : threads) th.join();
  int found = 0;
  for (std::size_t j = 0; j < queries.size(); ++j) {
    found += serial[j].found;
    for (int t = 0; t < kThreads; ++t) {
      const Route& r = results[t][j];
      EXPECT_EQ(r.found, serial[j].found) << j;
      EXPECT_EQ(r.points, serial[j].points) << j;
      EXPECT_EQ(r.yaws, serial[j].yaws) << j;
      EXPECT_EQ(r.waypoint_index, serial[j].waypoint_index) << j;
      EXPECT_EQ(r.length, serial[j].length) << j;
      EXPECT_EQ(r.dense.size(), serial[j].dense.size()) << j;
    }
  }
  EXPECT_GE(found, 20);
}

TEST(RouteField, BuildsOnceAndAnswersFastOnTheRandom30mWorld) {
  const RouteOptions o;
  using Clock = std::chrono::steady_clock;
  const auto seconds = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  const std::vector<Box> world = random_world();
  const SE2 anchor{0.0, 0.0, 0.0};
  const std::vector<Vec2> goal{{30.0, 30.0}};
  Clock::time_point t0 = Clock::now();
  const RouteField field(world, paper_geometry(), anchor, goal, o);
  const double build_s = seconds(t0);
  ASSERT_TRUE(field.reachable());
  constexpr int kCalls = 50;
  std::vector<SE2> poses;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(0.0, 30.0), yaw(-kPi, kPi);
  while (poses.size() < kCalls) {
    const SE2 q{pos(rng), pos(rng), yaw(rng)};
    if (!collides(q, paper_geometry(), world)) poses.push_back(q);
  }
  t0 = Clock::now();
  const Route a = field.route_from(anchor, 0);
  const double anchor_s = seconds(t0);
  expect_collision_free(a, world, o);
  const Route planned = plan_route(world, paper_geometry(), anchor, goal, o);
  EXPECT_NEAR(a.cost, planned.cost, 1e-6 * planned.cost);
  t0 = Clock::now();
  double total_length = 0.0;
  for (const SE2& q : poses) total_length += field.route_from(q, 0).length;
  const double call_s = seconds(t0) / kCalls;
  EXPECT_GT(total_length, 0.0);
  // Measured (RelWithDebInfo -O2, one core of the 2-core dev machine, both busy with training runs, load ~4):
  // build 240-350 ms (374,544 states: ~80 ms of collision flags, ~230 ms of Dijkstra); route_from the anchor
  // 1.0-1.4 ms (131 states, 43.36 m; plan_route: 25-42 ms, 43.35 m), 0.35-0.47 ms on average over the random poses
  // (0.01-1.8 ms each). The descent itself takes 7-100 us; the rest is plan_route's shortcut (simplify). A timed
  // assertion would be flaky, so there is none.
  std::cout << "route field timing (random 30 m world): build " << build_s * 1e3 << " ms, route_from the anchor "
            << anchor_s * 1e3 << " ms (" << a.expanded << " states, length " << a.length << " m), mean of " << kCalls
            << " random poses " << call_s * 1e3 << " ms\n";
}

}  // namespace
}  // namespace tandem
