#include "deploy/pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "support/test_config.h"

namespace tandem {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// A pipeline with both robots at rest at stamp `t` on the paper's alignment, a flat direct map and a waypoint list.
struct Fixture {
  Fixture() : cfg(testing::paper_config()), pipe(cfg, paper_odometry_alignment(cfg.system.L)) {
    pipe.set_waypoints(0.0, {{0.0, 1.0}, {5.0, 1.0}});
    feed(0.0);
    EXPECT_FALSE(pipe.set_height_map(0.0, std::vector<float>(pipe.layout().height_points(), 0.0f)).has_value());
  }
  void feed(double t) {
    EXPECT_FALSE(pipe.set_robot(0, {t, {0, 0, 0}, {0.1, 0, 0}}).has_value());
    EXPECT_FALSE(pipe.set_robot(1, {t, {0, 0, 0}, {0.1, 0, 0}}).has_value());
  }
  Config cfg;
  DeployPipeline pipe;
};

const DeployPolicy kConstant = [](const float*, float* a) {
  for (int k = 0; k < 6; ++k) a[k] = 0.5f * (k + 1);  // 0.5 .. 3.0: clamped to 0.8 from the second entry on
};

TEST(DeployPipeline, DecidesClampsAndRotatesIntoTheBaseFrames) {
  Fixture f;
  const DeployDecision d = f.pipe.decide(0.05, kConstant);
  ASSERT_FALSE(d.stopped);
  EXPECT_DOUBLE_EQ(d.action_in_obj[0], 0.5);
  for (int k = 1; k < 6; ++k) EXPECT_DOUBLE_EQ(d.action_in_obj[k], 0.8);
  // Both bases yawed like the object (psi = 0): base commands equal the object-frame ones.
  EXPECT_NEAR(d.cmd_in_base[0].vx, 0.5, 1e-12);
  EXPECT_NEAR(d.cmd_in_base[1].wz, 0.8, 1e-12);
  EXPECT_NEAR(d.ages.robot[0], 0.05, 1e-12);
  // The observation: command toward (5, 1) from the object at (0, 1) = +x; last action = the clamped one.
  std::vector<float> obs(f.pipe.layout().dim());
  ASSERT_TRUE(f.pipe.observe(0.05, obs.data()));
  EXPECT_FLOAT_EQ(obs[ObsLayout::kCommand], 1.0f);
  EXPECT_FLOAT_EQ(obs[ObsLayout::kCommand + 1], 0.0f);
  EXPECT_FLOAT_EQ(obs[ObsLayout::kLastAction], 0.5f);
  EXPECT_FLOAT_EQ(obs[ObsLayout::kLastAction + 5], 0.8f);
  EXPECT_NEAR(obs[ObsLayout::kObjTwist], 0.1f, 1e-7);
}

TEST(DeployPipeline, WatchdogStopsWhenAnInputIsTooOld) {
  Fixture f;
  // Poses: 0.15 s allowed (watchdog_max_age_s); at 0.149 s old the loop runs, at 0.151 s it commands zero.
  EXPECT_FALSE(f.pipe.decide(0.149, kConstant).stopped);
  const DeployDecision late = f.pipe.decide(0.151, kConstant);
  EXPECT_TRUE(late.stopped);
  for (const double a : late.action_in_obj) EXPECT_EQ(a, 0.0);
  EXPECT_EQ(late.cmd_in_base[0].vx, 0.0);
  EXPECT_EQ(f.pipe.diagnostics().watchdog_stops, 1);
  // Fresh poses again: the map (stamp 0) may be 0.5 s old (watchdog_max_map_age_s), not more.
  f.feed(0.45);
  EXPECT_FALSE(f.pipe.decide(0.5, kConstant).stopped);
  f.feed(0.5);
  EXPECT_TRUE(f.pipe.decide(0.501, kConstant).stopped);
  // Every decision logged every input's age.
  const std::vector<InputAges> log = f.pipe.take_age_log();
  ASSERT_EQ(log.size(), 4u);
  EXPECT_NEAR(log[1].robot[1], 0.151, 1e-12);
  EXPECT_NEAR(log[3].map[0], 0.501, 1e-12);
  EXPECT_EQ(log[3].command, 0.0);  // a waypoint list does not expire
  EXPECT_TRUE(f.pipe.take_age_log().empty());
}

TEST(DeployPipeline, LatencyAllowanceWidensBothAgeLimits) {
  // Allowance 0.1 s on the paper's 0.15 s (poses) and 0.5 s (maps): poses aged 0.15 + 0.05 = 0.2 s and a map aged
  // 0.5 + 0.05 = 0.55 s pass with it (limits 0.25 and 0.6 s) and stop without it (0.15 and 0.5 s).
  Fixture without;
  ASSERT_EQ(without.cfg.deploy.watchdog_latency_allowance_s, 0.0);  // paper.yaml: today's limits unchanged
  Config cfg = testing::paper_config();
  cfg.deploy.watchdog_latency_allowance_s = 0.1;
  DeployPipeline allowed(cfg, paper_odometry_alignment(cfg.system.L));
  allowed.set_waypoints(0.0, {{0.0, 1.0}, {5.0, 1.0}});
  ASSERT_FALSE(allowed.set_height_map(0.0, std::vector<float>(allowed.layout().height_points(), 0.0f)).has_value());
  for (int i = 0; i < 2; ++i) ASSERT_FALSE(allowed.set_robot(i, {0.0, {0, 0, 0}, {0.1, 0, 0}}).has_value());
  EXPECT_FALSE(allowed.decide(0.2, kConstant).stopped);
  EXPECT_TRUE(without.pipe.decide(0.2, kConstant).stopped);
  EXPECT_TRUE(allowed.decide(0.26, kConstant).stopped);  // beyond 0.15 + 0.1
  // The ages logged are the measured ones, not reduced by the allowance.
  EXPECT_NEAR(allowed.take_age_log()[0].robot[0], 0.2, 1e-12);
  // Maps: fresh poses, the map (stamp 0) 0.55 s old.
  for (int i = 0; i < 2; ++i) ASSERT_FALSE(allowed.set_robot(i, {0.5, {0, 0, 0}, {0.1, 0, 0}}).has_value());
  without.feed(0.5);
  EXPECT_FALSE(allowed.decide(0.55, kConstant).stopped);
  EXPECT_TRUE(without.pipe.decide(0.55, kConstant).stopped);
  EXPECT_TRUE(allowed.decide(0.61, kConstant).stopped);  // beyond 0.5 + 0.1
  EXPECT_EQ(allowed.diagnostics().watchdog_stops, 2);
  EXPECT_EQ(without.pipe.diagnostics().watchdog_stops, 2);
}

TEST(DeployPipeline, LatencyCompensationFormsTheObjectFrameAtTheDecisionTime) {
  // Both robots drive +x at 0.1 m/s, sensed at t = 0; deciding at t = 0.1 the object is 0.01 m further on with
  // compensation and where it was sensed without.
  Config cfg = testing::paper_config();
  ASSERT_TRUE(cfg.deploy.latency_compensation);  // paper.yaml
  DeployPipeline comp(cfg, paper_odometry_alignment(cfg.system.L));
  Fixture without;
  without.cfg.deploy.latency_compensation = false;
  without.pipe = DeployPipeline(without.cfg, paper_odometry_alignment(cfg.system.L));
  without.pipe.set_waypoints(0.0, {{0.0, 1.0}, {5.0, 1.0}});
  without.feed(0.0);
  ASSERT_FALSE(without.pipe.set_height_map(0.0, std::vector<float>(comp.layout().height_points(), 0.0f)).has_value());
  comp.set_waypoints(0.0, {{0.0, 1.0}, {5.0, 1.0}});
  ASSERT_FALSE(comp.set_height_map(0.0, std::vector<float>(comp.layout().height_points(), 0.0f)).has_value());
  for (int i = 0; i < 2; ++i) ASSERT_FALSE(comp.set_robot(i, {0.0, {0, 0, 0}, {0.1, 0, 0}}).has_value());
  std::vector<float> obs(comp.layout().dim());
  ASSERT_TRUE(comp.observe(0.1, obs.data()));
  ASSERT_TRUE(without.pipe.observe(0.1, obs.data()));
  EXPECT_NEAR(comp.object_state_now().object.x, 0.01, 1e-12);
  EXPECT_NEAR(comp.object_state_now().object.y, 1.0, 1e-12);
  EXPECT_NEAR(without.pipe.object_state_now().object.x, 0.0, 1e-12);
  EXPECT_NEAR(comp.object_state_now().v_obj_in_obj.vx, 0.1, 1e-12);  // the twist is kept
}

TEST(DeployPipeline, NothingReceivedMeansStop) {
  const Config cfg = testing::paper_config();
  DeployPipeline pipe(cfg, paper_odometry_alignment(cfg.system.L));
  const DeployDecision d = pipe.decide(0.0, kConstant);
  EXPECT_TRUE(d.stopped);
  EXPECT_TRUE(std::isinf(d.ages.robot[0]));
}

TEST(DeployPipeline, BadInputIsRejectedAndCountedNeverANaNCommand) {
  Fixture f;
  EXPECT_TRUE(f.pipe.set_robot(0, {0.01, {NAN, 0, 0}, {}}).has_value());
  EXPECT_TRUE(f.pipe.set_robot(1, {NAN, {0, 0, 0}, {}}).has_value());
  EXPECT_EQ(f.pipe.diagnostics().rejected_non_finite, 2);
  EXPECT_TRUE(f.pipe.set_robot(0, {-0.01, {0, 0, 0}, {}}).has_value());  // older than the last (0)
  EXPECT_TRUE(f.pipe.set_height_map(-1.0, std::vector<float>(f.pipe.layout().height_points(), 0.0f)).has_value());
  EXPECT_TRUE(f.pipe.add_scan(0, 1.0, {}).has_value() == false);
  EXPECT_TRUE(f.pipe.add_scan(0, 0.5, {}).has_value());  // out of order after 1.0
  EXPECT_EQ(f.pipe.diagnostics().rejected_out_of_order, 3);
  EXPECT_TRUE(f.pipe.set_height_map(0.1, std::vector<float>(293, 0.0f)).has_value());
  EXPECT_TRUE(f.pipe.set_height_map(0.1, std::vector<float>(295, 0.0f)).has_value());
  EXPECT_EQ(f.pipe.diagnostics().rejected_map_size, 2);
  EXPECT_TRUE(f.pipe.add_scan(1, 0.2, {{0.0, 0.0, kNaN}}).has_value());
  EXPECT_EQ(f.pipe.diagnostics().rejected_non_finite, 3);
  EXPECT_TRUE(f.pipe.set_joystick(0.0, 1.2, 0.0).has_value());
  EXPECT_TRUE(f.pipe.set_joystick(0.0, 0.0, -1.01).has_value());
  EXPECT_EQ(f.pipe.diagnostics().rejected_joystick, 2);
  EXPECT_TRUE(f.pipe.set_robot(2, {0.0, {}, {}}).has_value());
  EXPECT_EQ(f.pipe.diagnostics().rejected_robot_index, 1);
  EXPECT_FALSE(f.pipe.diagnostics().last_reason.empty());
  // The direct map (stamp 0) still stands; a policy answering NaN gives a zero command, counted.
  f.pipe.set_height_map(0.0, std::vector<float>(f.pipe.layout().height_points(), 0.0f));
  const DeployDecision d = f.pipe.decide(0.05, [](const float*, float* a) {
    for (int k = 0; k < 6; ++k) a[k] = k == 2 ? kNaN : 0.3f;
  });
  EXPECT_TRUE(d.stopped);
  EXPECT_EQ(f.pipe.diagnostics().invalid_actions, 1);
  for (const Twist2& c : d.cmd_in_base) {
    EXPECT_EQ(c.vx, 0.0);
    EXPECT_EQ(c.vy, 0.0);
    EXPECT_EQ(c.wz, 0.0);
  }
  // A NaN clock stops as well.
  EXPECT_TRUE(f.pipe.decide(NAN, kConstant).stopped);
}

TEST(DeployPipeline, JoystickCommandsAndExpires) {
  Fixture f;
  ASSERT_FALSE(f.pipe.set_joystick(0.0, 0.0, 1.0).has_value());
  std::vector<float> obs(f.pipe.layout().dim());
  ASSERT_TRUE(f.pipe.observe(0.1, obs.data()));
  EXPECT_FLOAT_EQ(obs[ObsLayout::kCommand], 0.0f);
  EXPECT_FLOAT_EQ(obs[ObsLayout::kCommand + 1], 1.0f);
  f.feed(0.2);
  EXPECT_TRUE(f.pipe.decide(0.2, kConstant).stopped);  // the stick last spoke 0.2 s ago
  EXPECT_NEAR(f.pipe.take_age_log().back().command, 0.2, 1e-12);
}

TEST(DeployPipeline, ARouteSteersTheWaypointCommandButNeverPastTheNextWaypoint) {
  Fixture f;  // the object at (0, 1), yaw 0; waypoints (0, 1) then (5, 1)
  std::vector<float> obs(f.pipe.layout().dim());
  // (0.5, 1.5) is 0.71 m away, (1, 3) 2.24 m: the first at least 1.5 m out.
  ASSERT_FALSE(f.pipe.set_route({{0.5, 1.5}, {1.0, 3.0}, {5.0, 1.0}}, 1.5).has_value());
  ASSERT_TRUE(f.pipe.observe(0.05, obs.data()));  // the object carried 5 mm forward by latency compensation
  EXPECT_NEAR(obs[ObsLayout::kCommand], 1.0 / std::sqrt(5.0), 5e-3);
  EXPECT_NEAR(obs[ObsLayout::kCommand + 1], 2.0 / std::sqrt(5.0), 5e-3);
  // A look-ahead beyond the next waypoint stops at it.
  ASSERT_FALSE(f.pipe.set_route({{2.0, 2.0}, {5.0, 1.0}, {9.0, 1.0}}, 20.0).has_value());
  ASSERT_TRUE(f.pipe.observe(0.05, obs.data()));
  EXPECT_NEAR(obs[ObsLayout::kCommand], 1.0, 1e-6);
  // Bad routes are rejected and leave the last one; new waypoints drop it.
  EXPECT_TRUE(f.pipe.set_route({{kNaN, 0.0}}, 1.5).has_value());
  EXPECT_TRUE(f.pipe.set_route({{1.0, 3.0}}, -1.0).has_value());
  EXPECT_EQ(f.pipe.diagnostics().rejected_non_finite, 2);
  ASSERT_FALSE(f.pipe.set_route({{1.0, 3.0}, {5.0, 1.0}}, 1.5).has_value());
  f.pipe.set_waypoints(0.05, {{0.0, 1.0}, {0.0, 6.0}});
  ASSERT_TRUE(f.pipe.observe(0.05, obs.data()));
  EXPECT_NEAR(obs[ObsLayout::kCommand + 1], 1.0, 1e-6);
}

TEST(DeployPipeline, TheWaypointDistanceIsTheWayLeftAndTheStickReadsItsMax) {
  Config cfg = testing::paper_config();
  cfg.observation.waypoint_distance = true;
  cfg.observation.waypoint_distance_max = 10.0;
  DeployPipeline pipe(cfg, paper_odometry_alignment(cfg.system.L));
  const int at = pipe.layout().waypoint_distance_index();
  ASSERT_EQ(pipe.layout().dim(), at + 1);
  pipe.set_waypoints(0.0, {{0.0, 1.0}, {5.0, 1.0}});  // the object at (0, 1): 5 m to the target waypoint
  for (int i = 0; i < 2; ++i) ASSERT_FALSE(pipe.set_robot(i, {0.0, {0, 0, 0}, {0.1, 0, 0}}).has_value());
  ASSERT_FALSE(pipe.set_height_map(0.0, std::vector<float>(pipe.layout().height_points(), 0.0f)).has_value());
  std::vector<float> obs(pipe.layout().dim());
  ASSERT_TRUE(pipe.observe(0.05, obs.data()));
  EXPECT_NEAR(obs[at], 5.0, 0.01) << "latency compensation carries the object 5 mm forward";
  ASSERT_FALSE(pipe.set_joystick(0.05, 1.0, 0.0).has_value());
  ASSERT_TRUE(pipe.observe(0.05, obs.data()));
  EXPECT_FLOAT_EQ(obs[at], 10.0f) << "the stick names no goal";
}

TEST(DeployPipeline, RefusesTheGoalYawWhichReadsAKnownMap) {
  Config cfg = testing::paper_config();
  cfg.observation.goal_yaw = true;
  try {
    DeployPipeline pipe(cfg, paper_odometry_alignment(cfg.system.L));
    FAIL() << "the pipeline took observation.goal_yaw";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("observation.goal_yaw"), std::string::npos) << e.what();
  }
}

TEST(DeployPipeline, WithTheTurnAGoalBehindIsSeenAheadAndTheActionTurnedBack) {
  Config cfg = testing::paper_config();
  cfg.observation.turn = true;
  DeployPipeline pipe(cfg, paper_odometry_alignment(cfg.system.L));
  pipe.set_waypoints(0.0, {{0.0, 1.0}, {-5.0, 1.0}});  // the object at (0, 1), yaw 0: the goal straight behind
  for (int i = 0; i < 2; ++i) ASSERT_FALSE(pipe.set_robot(i, {0.0, {0, 0, 0}, {0.1, 0, 0}}).has_value());
  ASSERT_FALSE(pipe.set_height_map(0.0, std::vector<float>(pipe.layout().height_points(), 0.0f)).has_value());
  std::vector<float> seen;
  const DeployDecision d = pipe.decide(0.05, [&](const float* o, float* a) {
    seen.assign(o, o + pipe.layout().dim());
    for (int k = 0; k < 6; ++k) a[k] = 0.1f * (k + 1);
  });
  ASSERT_FALSE(d.stopped);
  // Turned: the command reads ahead, the object's v_x (0.1 forward) backward, and base 1's relative yaw is base 2's
  // minus pi.
  EXPECT_FLOAT_EQ(seen[ObsLayout::kCommand], 1.0f);
  EXPECT_NEAR(seen[ObsLayout::kObjTwist], -0.1f, 1e-6);
  EXPECT_NEAR(std::abs(seen[ObsLayout::kPsi1]), std::numbers::pi, 1e-6);
  // The action (0.1 .. 0.6) turned back: base 1 = (-a3, -a4, a5), base 2 = (-a0, -a1, a2).
  const std::array<double, 6> plain = {-0.4, -0.5, 0.6, -0.1, -0.2, 0.3};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(d.action_in_obj[k], plain[k], 1e-6) << "entry " << k;
}

TEST(DeployPipeline, WithTheMotionChannelADirectMapCarriesDzAfterZ) {
  Config cfg = testing::paper_config();
  cfg.observation.motion = true;
  DeployPipeline pipe(cfg, paper_odometry_alignment(cfg.system.L));
  const int n = pipe.layout().height_points();
  ASSERT_EQ(pipe.layout().maps(), 2);
  pipe.set_waypoints(0.0, {{0.0, 1.0}, {5.0, 1.0}});
  for (int i = 0; i < 2; ++i) ASSERT_FALSE(pipe.set_robot(i, {0.0, {0, 0, 0}, {0.1, 0, 0}}).has_value());
  const auto z_only = pipe.set_height_map(0.0, std::vector<float>(n, 0.0f));
  ASSERT_TRUE(z_only.has_value());
  EXPECT_NE(z_only->find("motion channel"), std::string::npos) << *z_only;
  std::vector<float> maps(2 * n, 0.0f);
  maps[n + 7] = 0.5f;
  ASSERT_FALSE(pipe.set_height_map(0.0, maps).has_value());
  std::vector<float> obs(pipe.layout().dim());
  ASSERT_TRUE(pipe.observe(0.05, obs.data()));
  EXPECT_FLOAT_EQ(obs[pipe.layout().motion_offset() + 7], 0.5f);
  EXPECT_FLOAT_EQ(obs[pipe.layout().motion_offset() + 6], 0.0f);
}

}  // namespace
}  // namespace tandem
