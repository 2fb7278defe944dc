#include "planner/prm.h"

#include <gtest/gtest.h>

#include "support/test_config.h"

namespace tandem {
namespace {

struct PrmTest : ::testing::Test {
  Config cfg = testing::paper_config();
  SystemGeometry geometry = SystemGeometry::from_config(cfg.system, cfg.system.L, cfg.planner.margin);
  /// The system at the origin facing +x, heading for (5, 0) in a 9 x 6 m region around the way.
  PlanRequest open_request() const {
    PlanRequest r;
    r.target = {5.0, 0.0};
    r.goal_radius = cfg.paths.R_wp;
    r.region = OrientedRect{{2.5, 0.0}, 4.5, 3.0, 0.0};
    return r;
  }
  void expect_valid_path(const Plan& p, const ConfigurationPlanner& planner, const std::vector<Box>& boxes) const {
    ASSERT_FALSE(p.path.empty());
    const SystemGeometry exact = SystemGeometry::from_config(cfg.system, cfg.system.L, 0.0);
    for (std::size_t k = 0; k < p.path.size(); ++k) {
      EXPECT_FALSE(system_collides(p.path[k], exact, boxes)) << "configuration " << k;
      if (k > 0) {
        EXPECT_LE(planner.distance(p.path[k - 1], p.path[k]), cfg.planner.max_step + 1e-9) << k;
      }
    }
  }
};

TEST_F(PrmTest, ReachesTheGoalOnAnOpenMap) {
  ConfigurationPlanner planner(cfg.planner, geometry, 300, 1);
  const Plan p = planner.plan(open_request());
  EXPECT_EQ(p.status, PlanStatus::kReachedGoal);
  EXPECT_TRUE(p.start_valid);
  EXPECT_LE(p.distance_to_target, cfg.paths.R_wp + 1e-9);
  EXPECT_GE(p.milestones, 300);
  EXPECT_GT(p.edges, 0);
  expect_valid_path(p, planner, {});
  EXPECT_EQ(planner.last_roadmap().vertices.size(), static_cast<std::size_t>(p.milestones));
}

TEST_F(PrmTest, GoesAroundABoxInTheWay) {
  const std::vector<Box> boxes = {{2.5, 0.0, 1.5, 1.5, 1.0, 0.0}};
  PlanRequest r = open_request();
  r.obstacles = boxes;
  ConfigurationPlanner planner(cfg.planner, geometry, 1500, 2);
  const Plan p = planner.plan(r);
  ASSERT_EQ(p.status, PlanStatus::kReachedGoal);
  expect_valid_path(p, planner, boxes);
}

TEST_F(PrmTest, ReportsNoPathOnABlockedMapWithoutCrashing) {
  PlanRequest r = open_request();
  r.obstacles = {{2.5, 0.0, 0.5, 7.0, 1.0, 0.0}};  // a wall across the whole region
  ConfigurationPlanner planner(cfg.planner, geometry, 500, 3);
  const Plan p = planner.plan(r);
  EXPECT_EQ(p.status, PlanStatus::kNoPath);
  EXPECT_TRUE(p.path.empty());
  EXPECT_DOUBLE_EQ(p.distance_to_target, 5.0);
  r.best_effort = true;  // the local planner goes as near as it can: up to the wall
  const Plan local = planner.plan(r);
  EXPECT_EQ(local.status, PlanStatus::kProgress);
  EXPECT_LT(local.distance_to_target, 5.0 - cfg.planner.min_progress);
  EXPECT_GT(local.distance_to_target, 2.5);
  expect_valid_path(local, planner, r.obstacles);
}

TEST_F(PrmTest, BestEffortHeadsForATargetOutsideTheRegion) {
  PlanRequest r = open_request();
  r.target = {20.0, 0.0};
  r.region = OrientedRect{{0.0, 0.0}, 2.0, 3.0, 0.0};  // the height map's area
  r.best_effort = true;
  ConfigurationPlanner planner(cfg.planner, geometry, 300, 4);
  const Plan p = planner.plan(r);
  EXPECT_EQ(p.status, PlanStatus::kProgress);
  EXPECT_GT(p.path.back().object.x, 1.2);  // near the region's far edge (x = 2)
  for (const SystemConfiguration& q : p.path) EXPECT_LE(q.object.x, 2.0 + 1e-9);
}

TEST_F(PrmTest, SameSeedSamePlan) {
  ConfigurationPlanner a(cfg.planner, geometry, 200, 7), b(cfg.planner, geometry, 200, 7);
  const Plan pa = a.plan(open_request()), pb = b.plan(open_request());
  ASSERT_EQ(pa.path.size(), pb.path.size());
  for (std::size_t k = 0; k < pa.path.size(); ++k) {
    EXPECT_EQ(pa.path[k].object.x, pb.path[k].object.x);
    EXPECT_EQ(pa.path[k].psi_obj_base2, pb.path[k].psi_obj_base2);
  }
}

TEST_F(PrmTest, APlanSamplesWithinItsTimeBudget) {
  // A million samples cannot be drawn in 0.5 s: the roadmap stops short, goals and shortcuts still come, and the
  // plan ends within the budget (plus the time one last milestone or shortcut takes).
  PlannerConfig pc = cfg.planner;
  pc.plan_timeout_s = 0.5;
  pc.shortcut_iterations = 100000;
  ConfigurationPlanner planner(pc, geometry, 1000000, 5);
  const Plan p = planner.plan(open_request());
  EXPECT_LT(p.plan_s, pc.plan_timeout_s + 0.5);
  EXPECT_LT(p.milestones, 1000000);
  EXPECT_EQ(p.status, PlanStatus::kReachedGoal);
}

TEST_F(PrmTest, BareOmplReferenceRuns) { EXPECT_GT(time_bare_prm(cfg.planner, open_request().region, 200), 0.0); }

}  // namespace
}  // namespace tandem
