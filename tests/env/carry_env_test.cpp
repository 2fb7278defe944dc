#include "env/carry_env.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "scenarios/scenario.h"
#include "support/scenarios.h"
#include "support/test_config.h"

namespace tandem {
namespace {

std::shared_ptr<const EpisodeSource> scenario_source(const Config& cfg, const std::string& yaml) {
  return std::make_shared<const ScenarioSource>(cfg, load_scenario_from_string(yaml, "test.yaml"));
}

const char* kStraight = R"(
name: straight
duration_s: 20
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[3.0, 0.0], [6.0, 0.0]]
)";

struct EnvFixture {
  explicit EnvFixture(const Config& c, const std::string& yaml = kStraight, std::uint64_t seed = 1)
      : cfg(c),
        source(scenario_source(cfg, yaml)),
        env(cfg, source, compile_world_model(source->world_spec(cfg)), 0, seed),
        obs(env.obs_dim()) {
    env.reset(obs.data());
  }
  StepResult step(const std::array<float, 6>& a) { return env.step(a.data(), obs.data()); }
  Config cfg;
  std::shared_ptr<const EpisodeSource> source;
  CarryEnv env;
  std::vector<float> obs;
};

TEST(CarryEnv, FirstObservationHoldsTheCommandAndRelativeYaws) {
  EnvFixture f(testing::small_config());
  ASSERT_EQ(f.env.obs_dim(), 19 + 14 * 21);
  EXPECT_NEAR(f.obs[ObsLayout::kCommand], 1.0, 1e-6);  // waypoint (3, 0) straight ahead along object x
  EXPECT_NEAR(f.obs[ObsLayout::kCommand + 1], 0.0, 1e-6);
  EXPECT_NEAR(f.obs[ObsLayout::kPsi1], 0.0, 1e-6);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(f.obs[ObsLayout::kLastAction + k], 0.0f);
}

TEST(CarryEnv, CommandIsExpressedInTheObjectFrame) {
  const char* yawed = R"(
name: yawed
duration_s: 20
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[3.0, 0.0]]
)";
  EnvFixture f(testing::small_config(), yawed);
  // Object x points along world +y, so world +x is object -y.
  EXPECT_NEAR(f.obs[ObsLayout::kCommand], 0.0, 1e-6);
  EXPECT_NEAR(f.obs[ObsLayout::kCommand + 1], -1.0, 1e-6);
}

TEST(CarryEnv, ActionsAreObjectFrameBaseVelocities) {
  const char* yawed = R"(
name: yawed
duration_s: 20
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[0.0, 30.0]]
)";
  EnvFixture f(testing::small_config(), yawed);
  for (int k = 0; k < 60; ++k) f.step({0.5f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f});
  // 0.5 m/s along object x = world +y for 3 s, behind a 0.3 s lag.
  const SE2 o = f.env.world().object_pose();
  EXPECT_NEAR(o.x, 0.0, 0.05);
  EXPECT_GT(o.y, 1.2);
  EXPECT_LT(o.y, 1.5);
  EXPECT_NEAR(f.obs[ObsLayout::kObjTwist], 0.5, 0.02);  // noise off: exact object-frame v_x
  EXPECT_NEAR(f.obs[ObsLayout::kLastAction], 0.5, 1e-6);
}

TEST(CarryEnv, SameSeedSameObservationsOtherSeedOther) {
  const Config cfg = testing::small_config(/*noise=*/true);
  EnvFixture a(cfg, kStraight, 11), b(cfg, kStraight, 11), c(cfg, kStraight, 12);
  for (int k = 0; k < 30; ++k) {
    const std::array<float, 6> act = {0.3f, 0.1f * (k % 3), 0.0f, 0.3f, -0.1f, 0.05f};
    a.step(act);
    b.step(act);
    c.step(act);
  }
  EXPECT_EQ(a.obs, b.obs);
  EXPECT_NE(a.obs, c.obs);
}

TEST(CarryEnv, NanActionIsCountedAndTheEnvReset) {
  EnvFixture f(testing::small_config());
  for (int k = 0; k < 5; ++k) f.step({0.3f, 0, 0, 0.3f, 0, 0});
  const StepResult r = f.step({std::nanf(""), 0, 0, 0, 0, 0});
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.time_out);
  EXPECT_EQ(f.env.invalid_action_resets(), 1);
  EXPECT_EQ(f.env.episode_time(), 0.0) << "auto-reset started a new episode";
  const auto log = f.env.take_finished_episode();
  ASSERT_TRUE(log.has_value());
  EXPECT_EQ(log->reason, EndReason::kInvalidAction);
  for (float x : f.obs) ASSERT_TRUE(std::isfinite(x));
}

TEST(CarryEnv, ABlownUpWorldIsCountedAndReset) {
  EnvFixture f(testing::small_config());
  f.env.mutable_world().data()->qvel[0] = std::numeric_limits<double>::infinity();
  const StepResult r = f.step({0.3f, 0, 0, 0.3f, 0, 0});
  EXPECT_TRUE(r.terminated);
  EXPECT_EQ(f.env.diverged_resets(), 1);
  EXPECT_EQ(f.env.take_finished_episode()->reason, EndReason::kDiverged);
  EXPECT_FALSE(f.env.world().diverged());
  for (float x : f.obs) ASSERT_TRUE(std::isfinite(x));
}

TEST(CarryEnv, OutOfRangeActionsAreClamped) {
  EnvFixture f(testing::small_config());
  f.step({5.0f, -5.0f, 0.0f, 0.0f, 0.0f, 0.0f});
  EXPECT_FLOAT_EQ(f.obs[ObsLayout::kLastAction], 0.8f);
  EXPECT_FLOAT_EQ(f.obs[ObsLayout::kLastAction + 1], -0.8f);
}

TEST(CarryEnv, ReachingTheWaypointsEndsWithSuccess) {
  EnvFixture f(testing::small_config());
  f.env.set_auto_reset(false);
  StepResult r;
  int steps = 0;
  do {
    r = f.step({0.6f, 0, 0, 0.6f, 0, 0});
    ++steps;
  } while (!r.done() && steps < 1000);
  EXPECT_TRUE(r.terminated);
  const auto log = f.env.take_finished_episode();
  EXPECT_EQ(log->reason, EndReason::kGoal);
  EXPECT_TRUE(log->success);
  EXPECT_DOUBLE_EQ(log->progress, 1.0);
  // 5.5 m (to within R_wp of (6, 0)) at 0.6 m/s after a 0.3 s lag: about 9.5 s, 190 steps.
  EXPECT_NEAR(steps, 190, 15);
  // Per-term sums add up to the return.
  double sum = 0.0;
  for (double t : log->term_sums) sum += t;
  EXPECT_NEAR(sum, log->episode_return, 1e-9);
  EXPECT_GT(log->term_sums[0], 0.0) << "tracking paid";
}

TEST(CarryEnv, RunningOutOfTimeIsATimeOut) {
  const char* short_one = R"(
name: short
duration_s: 1.0
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[30.0, 0.0]]
)";
  EnvFixture f(testing::small_config(), short_one);
  StepResult r;
  for (int k = 0; k < 20; ++k) {
    r = f.step({0.0f, 0, 0, 0.0f, 0, 0});
    if (k < 19) {
      ASSERT_FALSE(r.done()) << k;
    }
  }
  EXPECT_TRUE(r.time_out);
  EXPECT_FALSE(r.terminated);
  const auto log = f.env.take_finished_episode();
  EXPECT_EQ(log->reason, EndReason::kTimeOut);
  EXPECT_LT(log->term_sums[5], 0.0) << "standing still is charged";
}

TEST(CarryEnv, DrivingIntoABoxIsChargedForContactAndDistance) {
  const char* wall = R"(
name: wall
duration_s: 10
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[6.0, 0.0]]
obstacles:
  - {x: 2.0, y: 0.0, size_x: 1.0, size_y: 4.0, height: 1.0}
)";
  EnvFixture f(testing::small_config(), wall);
  f.env.set_auto_reset(false);
  for (int k = 0; k < 80; ++k) f.step({0.5f, 0, 0, 0.5f, 0, 0});
  EXPECT_GT(f.env.contact_forces()[0] + f.env.contact_forces()[1] + f.env.contact_forces()[2], 1.0);
  EXPECT_LT(f.env.d_min()[0], 0.6);
  EXPECT_LT(f.env.last_terms()[2], 0.0) << "distance penalty";
  EXPECT_LT(f.env.last_terms()[4], 0.0) << "contact penalty";
  // The height map sees the wall's centre line (world x = 2.0) ahead and free ground behind.
  const ObsLayout& l = f.env.layout();
  const double ahead = 2.0 - f.env.world().object_pose().x;
  const int i = static_cast<int>(std::lround(ahead / l.h_res + 0.5 * (l.nx - 1)));
  EXPECT_GT(f.obs[ObsLayout::kHeightMap + i * l.ny + l.ny / 2], 0.9f);
  EXPECT_LT(f.obs[ObsLayout::kHeightMap + 0 * l.ny + l.ny / 2], 0.1f);
}

TEST(CarryEnv, MovingObstaclesFollowTheirKeyframes) {
  EnvFixture f(testing::small_config(), testing::kCrossingBox);
  const ObsLayout& l = f.env.layout();
  const int ahead = ObsLayout::kHeightMap + 11 * l.ny + l.ny / 2;  // object-frame point (1.35, 0)
  EXPECT_FLOAT_EQ(f.obs[ahead], 0.0f);
  const double far = f.env.moving_box_distance();
  EXPECT_GT(far, 1.5);
  EXPECT_TRUE(std::isfinite(far));
  for (int k = 0; k < 40; ++k) f.step({0, 0, 0, 0, 0, 0});  // t = 2 s: the box crosses y = 0
  EXPECT_FLOAT_EQ(f.obs[ahead], 1.0f);
  EXPECT_NEAR(f.env.d_min()[2], 1.0, 0.05);  // object (0, 0) to the box face at x = 1.0
  EXPECT_NEAR(f.env.moving_box_distance(), 1.0, 0.05);
  EnvFixture still(testing::small_config());  // no moving box
  EXPECT_EQ(still.env.moving_box_distance(), std::numeric_limits<double>::infinity());
}

TEST(CarryEnv, ARouteSteersTheCommandButNeverPastTheNextWaypoint) {
  EnvFixture f(testing::small_config());  // kStraight: waypoints (3, 0), (6, 0); the object at (0, 0), yaw 0
  EXPECT_FALSE(f.env.route_target());
  // A detour to the left: the first point at least 1.5 m away is (1, 2) (|(1, 2)| = 2.24; (0.5, 0.5) is closer).
  f.env.set_route({{0.5, 0.5}, {1.0, 2.0}, {3.0, 0.0}, {6.0, 0.0}}, 1.5);
  ASSERT_TRUE(f.env.route_target());
  EXPECT_EQ(*f.env.route_target(), Vec2(1.0, 2.0));
  f.step({0, 0, 0, 0, 0, 0});
  // The command in the object frame points at (1, 2) from about the origin.
  EXPECT_NEAR(f.obs[ObsLayout::kCommand], 1.0 / std::sqrt(5.0), 0.02);
  EXPECT_NEAR(f.obs[ObsLayout::kCommand + 1], 2.0 / std::sqrt(5.0), 0.02);
  // A look-ahead beyond the next waypoint stops at it.
  f.env.set_route({{0.5, 0.0}, {3.0, 0.0}, {6.0, 0.0}}, 5.0);
  EXPECT_EQ(*f.env.route_target(), Vec2(3.0, 0.0));
  f.env.set_route({}, 1.5);  // back to the waypoints
  EXPECT_FALSE(f.env.route_target());
}

TEST(CarryEnv, TheWaypointDistanceIsTheWayLeftSaturatedAtItsMax) {
  Config cfg = testing::small_config();
  cfg.observation.waypoint_distance = true;
  cfg.observation.waypoint_distance_max = 4.0;
  EnvFixture f(cfg);  // kStraight: waypoints (3, 0), (6, 0); the object at the origin
  const int at = ObsLayout::from_config(cfg.observation).waypoint_distance_index();
  ASSERT_EQ(f.env.obs_dim(), at + 1);
  EXPECT_NEAR(f.obs[at], 3.0, 1e-5) << "straight to (3, 0)";
  // Along a route the way left is the route's: (0, 0) -> (0, 2) -> (3, 2) -> (3, 0), 2 + 3 + 2 = 7, read as 4.
  f.env.set_route({{0.0, 2.0}, {3.0, 2.0}, {3.0, 0.0}}, 1.5);
  f.step({0, 0, 0, 0, 0, 0});
  EXPECT_NEAR(f.obs[at], 4.0, 1e-6);
  cfg.observation.waypoint_distance_max = 10.0;
  EnvFixture g(cfg);
  g.env.set_route({{0.0, 2.0}, {3.0, 2.0}, {3.0, 0.0}}, 1.5);
  g.step({0, 0, 0, 0, 0, 0});
  EXPECT_NEAR(g.obs[at], 7.0, 0.02) << "the object barely moved under zero commands";
}

TEST(CarryEnv, TheGoalYawAsksForTheBarAlongAWallNearAGoalBeforeIt) {
  // The goal 0.6 m before a wall across the way, at x = 6; the pair starts at yaw 30 deg, 6 m or 4 m from it.
  const auto wall_ahead = [](double start_x) {
    return fmt::format(R"(
name: wall_ahead
duration_s: 30
start: {{x: {}, y: 0.0, yaw_deg: 30.0}}
waypoints: [[6.0, 0.0]]
obstacles:
  - {{x: 7.1, y: 0.0, size_x: 1.0, size_y: 8.0, height: 1.0}}
)",
                       start_x);
  };
  Config cfg = testing::small_config();
  cfg.spawn.yaw_jitter_deg = 0.0;
  cfg.spawn.pos_jitter = 0.0;
  cfg.observation.goal_yaw = true;
  cfg.observation.goal_yaw_radius = 3.0;
  cfg.observation.goal_yaw_ramp = 2.0;
  cfg.observation.goal_yaw_samples = 36;
  cfg.observation.goal_yaw_fit_clearance = 0.05;
  cfg.observation.goal_yaw_max_fit_fraction = 0.5;
  cfg.rewards.w_goal_yaw = -1.0;
  EnvFixture far(cfg, wall_ahead(0.0));
  const int g = far.env.layout().goal_yaw_index();
  ASSERT_EQ(far.env.obs_dim(), g + 2);
  // d_wp = 6 m: a = (3 + 2 - 6) / 2 < 0, so nothing yet.
  EXPECT_FLOAT_EQ(far.obs[g], 0.0f);
  EXPECT_FLOAT_EQ(far.obs[g + 1], 0.0f);
  // 4 m from the goal at yaw 30 deg: a = 1/2, psi_fit = 0, dpsi = -30 deg: (cos -60 deg, sin -60 deg) / 2.
  EnvFixture near(cfg, wall_ahead(2.0));
  EXPECT_NEAR(near.obs[g], 0.5 * std::cos(-std::numbers::pi / 3), 0.01);
  EXPECT_NEAR(near.obs[g + 1], 0.5 * std::sin(-std::numbers::pi / 3), 0.01);
  // The reward charges it: a (1 - cos 2 dpsi) / 2 = 1/2 x 1/4, times w_goal_yaw = -1 and dt = 0.05.
  near.step({0, 0, 0, 0, 0, 0});
  const std::vector<RewardTerm> terms = make_reward_terms(cfg.rewards);
  const auto at =
      std::find_if(terms.begin(), terms.end(), [](const RewardTerm& t) { return t.name == "goal_yaw_alignment"; }) -
      terms.begin();
  ASSERT_LT(at, static_cast<long>(terms.size()));
  EXPECT_NEAR(near.env.last_terms()[at], -0.125 * 0.05, 0.002);
}

TEST(CarryEnv, TheMotionChannelShowsWhereAMovingBoxArrivedAndWhereItLeft) {
  Config cfg = testing::small_config();
  cfg.observation.motion = true;
  cfg.observation.motion_delay_s = 1.0;
  EnvFixture f(cfg, testing::kCrossingBox);
  const ObsLayout& l = f.env.layout();
  ASSERT_TRUE(l.motion);
  const int ahead = l.motion_offset() + 11 * l.ny + l.ny / 2;  // object-frame point (1.35, 0)
  const int right = ahead - 5;                                 // (1.35, -1.5)
  EXPECT_FLOAT_EQ(f.obs[ahead], 0.0f);
  for (int k = 0; k < 40; ++k) f.step({0, 0, 0, 0, 0, 0});  // t = 2 s: the box at y = 0, at t = 1 s at y = -1.5
  EXPECT_FLOAT_EQ(f.obs[ahead], 1.0f);
  EXPECT_FLOAT_EQ(f.obs[right], -1.0f);
  EXPECT_FLOAT_EQ(f.obs[ObsLayout::kHeightMap + 11 * l.ny + l.ny / 2], 1.0f);  // the height map as without motion
  // Static obstacles cancel: no box, no motion.
  EnvFixture still(cfg);
  for (int k = 0; k < 30; ++k) still.step({0.3f, 0, 0, 0.3f, 0, 0});
  for (int k = l.motion_offset(); k < l.dim(); ++k) ASSERT_EQ(still.obs[k], 0.0f);
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST(CarryEnv, EveryBoxNearTheSystemHoldsASlot) {
  const char* scattered = R"(
name: scattered
duration_s: 30
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[24.0, 0.0]]
random_obstacles: {density: 0.15, seed: 5, region: [2.0, -6.0, 22.0, 6.0], size: [1.0, 1.5], height: 1.0}
)";
  Config cfg = testing::small_config();
  cfg.sim.box_slots = 8;
  cfg.sim.near_field_radius = 3.0;
  EnvFixture f(cfg, scattered);
  ASSERT_GT(f.source->terrain().boxes.size(), 16u);
  ASSERT_EQ(f.env.world().num_box_slots(), 8);
  f.env.set_auto_reset(false);
  int checked = 0;
  for (int k = 0; k < 300; ++k) {
    if (f.step({0.4f, 0.05f, 0.0f, 0.4f, 0.05f, 0.0f}).done()) break;
    // Slots are refreshed at the start of a step; check the boxes in range of the pose they were chosen at.
    const mjData* d = f.env.world().data();
    for (const Box& b : f.source->terrain().boxes) {
      if (b.distance(f.env.world().object_pose().position()) > cfg.sim.near_field_radius - 0.1) continue;
      bool found = false;
      for (int s = 0; s < 8; ++s)
        found |= std::abs(d->mocap_pos[3 * s] - b.x) < 1e-9 && std::abs(d->mocap_pos[3 * s + 1] - b.y) < 1e-9;
      ASSERT_TRUE(found) << "box at (" << b.x << ", " << b.y << ") within range has no slot, step " << k;
      ++checked;
    }
  }
  EXPECT_GT(checked, 50);
  EXPECT_EQ(f.env.slot_overflows(), 0);
}

}  // namespace
}  // namespace tandem

#include "support/files.h"

namespace tandem {
namespace {

/// The full-body world behind a CarryEnv, driven by the bare TG (a zero locomotion policy).
class FullBodyEnvTest : public testing::TempDirTest {
 protected:
  FullBodyEnvTest() : TempDirTest("tandem_fullbody_env") {}
  Config config() {
    testing::zero_locomotion_policy().save(file("zero.mlp"));
    return testing::full_body_config(file("zero.mlp"));
  }
  /// Rolls robot 1 (the floating base) by `roll` and lowers it to `height`, then takes one step.
  EndReason tip_and_step(Config cfg, double roll, double height) {
    EnvFixture f(cfg);
    f.env.set_auto_reset(false);
    World& w = f.env.mutable_world();
    mjData* d = w.data();
    const int q = w.robot(0).free_qpos;
    const double yaw = w.base_pose(0).yaw;
    // q = q_yaw * q_roll: roll about the base's own x axis.
    d->qpos[q + 2] = height;
    d->qpos[q + 3] = std::cos(0.5 * yaw) * std::cos(0.5 * roll);
    d->qpos[q + 4] = std::cos(0.5 * yaw) * std::sin(0.5 * roll);
    d->qpos[q + 5] = std::sin(0.5 * yaw) * std::sin(0.5 * roll);
    d->qpos[q + 6] = std::sin(0.5 * yaw) * std::cos(0.5 * roll);
    mj_forward(w.model(), d);
    f.step({0, 0, 0, 0, 0, 0});
    const auto log = f.env.take_finished_episode();
    last_log = log.value_or(EpisodeLog{});
    return log ? log->reason : EndReason::kNone;
  }
  EpisodeLog last_log;  ///< tip_and_step's finished episode (empty when none finished)
};

TEST_F(FullBodyEnvTest, StandingSystemRunsWithoutTerminating) {
  EnvFixture f(config());
  for (int k = 0; k < 20; ++k) {
    const StepResult r = f.step({0, 0, 0, 0, 0, 0});
    ASSERT_FALSE(r.done()) << "step " << k;
  }
  EXPECT_LT(f.env.world().base_tilt(0), f.cfg.terminations.gamma);
  EXPECT_GT(f.env.world().base_height(1), f.cfg.terminations.T_h);
}

TEST_F(FullBodyEnvTest, TiltTerminationFiresOnATippedRobot) {
  const Config cfg = config();
  EXPECT_EQ(tip_and_step(cfg, cfg.terminations.gamma + 0.4, cfg.quadruped.stand_height), EndReason::kTilt);
}

TEST_F(FullBodyEnvTest, HeightTerminationFiresOnARobotOnTheGround) {
  Config cfg = config();
  cfg.terminations.gamma = 3.0;  // tilt off, so the height is what ends it
  cfg.terminations.T_h = 0.3;    // a robot on its side has its base origin ~0.15-0.2 m over the ground
  EXPECT_EQ(tip_and_step(cfg, 1.5, 0.2), EndReason::kHeight);
  EXPECT_EQ(last_log.contact_steps, 1) << "the robot lies on the floor";
  EXPECT_EQ(last_log.ground_contact_steps, 1) << "that contact is the ground's";
  EXPECT_EQ(last_log.obstacle_contact_steps, 0);
  EXPECT_EQ(tip_and_step(cfg, 0.0, cfg.quadruped.stand_height), EndReason::kNone) << "standing is not low";
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

// The env is equivariant under the mirror maps: stepping the mirrored world (boxes and waypoints reflected
// about the object's x-axis) with the mirrored actions gives the mirrored observations, up to the solver's
// asymmetry (the bar hangs from base 1 and closes on base 2).
TEST(CarryEnv, IsEquivariantUnderTheMirrorMaps) {
  const char* world = R"(
name: mirror_a
duration_s: 20
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[6.0, 1.0]]
obstacles:
  - {x: 3.0, y: 2.2, size_x: 1.2, size_y: 1.0, height: 1.0}
  - {x: 2.5, y: -2.9, size_x: 1.0, size_y: 1.4, height: 1.0}
)";
  const char* mirrored = R"(
name: mirror_b
duration_s: 20
start: {x: 0.0, y: 0.0, yaw_deg: 0.0}
waypoints: [[6.0, -1.0]]
obstacles:
  - {x: 3.0, y: -2.2, size_x: 1.2, size_y: 1.0, height: 1.0}
  - {x: 2.5, y: 2.9, size_x: 1.0, size_y: 1.4, height: 1.0}
)";
  const Config cfg = testing::small_config();
  EnvFixture a(cfg, world), b(cfg, mirrored);
  const ObsLayout& layout = a.env.layout();
  const SignedPermutation M_o = mirror_observation_map(layout), M_a = mirror_action_map();
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-0.8f, 0.8f);
  std::vector<float> expected(a.obs.size());
  double worst = 0.0;
  for (int t = 0; t < 40; ++t) {
    std::array<float, 6> act{}, act_m{};
    for (float& x : act) x = u(rng);
    act[1] = act[4] = 0.3f * act[1];  // keep the bar's internal force moderate
    M_a.apply(act.data(), act_m.data());
    a.step(act);
    b.step(act_m);
    M_o.apply(a.obs.data(), expected.data());
    for (std::size_t i = 0; i < expected.size(); ++i) worst = std::max(worst, double(std::abs(expected[i] - b.obs[i])));
  }
  EXPECT_LT(worst, 0.02) << "mirrored env diverges from the mirrored observation";
  // And the check has teeth: the unmirrored actions in the mirrored world do not match.
  EnvFixture c(cfg, mirrored);
  std::mt19937 rng2(7);
  double worst_wrong = 0.0;
  EnvFixture d(cfg, world);
  for (int t = 0; t < 40; ++t) {
    std::array<float, 6> act{};
    for (float& x : act) x = u(rng2);
    act[1] = act[4] = 0.3f * act[1];
    d.step(act);
    c.step(act);
    M_o.apply(d.obs.data(), expected.data());
    for (std::size_t i = 0; i < expected.size(); ++i)
      worst_wrong = std::max(worst_wrong, double(std::abs(expected[i] - c.obs[i])));
  }
  EXPECT_GT(worst_wrong, 0.2);
}

TEST(CarryEnv, WithTheTurnAGoalBehindIsSeenAheadAndTheActionTurnedBack) {
  // The goal lies behind the object frame (start yaw 180, goal at +x): with observation.turn the policy sees the
  // turned image of the plain observation, command ahead, and its actions are turned back before they are applied.
  Config plain = testing::small_config();
  Config turn = plain;
  turn.observation.turn = true;
  EnvFixture a(plain, testing::kGoalBehind), b(turn, testing::kGoalBehind);
  const ObsLayout& layout = a.env.layout();
  const SignedPermutation T_o = turn_observation_map(layout), T_a = turn_action_map();
  EXPECT_FALSE(a.env.turned());
  EXPECT_TRUE(b.env.turned());
  EXPECT_LT(a.obs[ObsLayout::kCommand], -0.9f);
  EXPECT_GT(b.obs[ObsLayout::kCommand], 0.9f);
  std::vector<float> expected(a.obs.size());
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-0.8f, 0.8f);
  double worst = 0.0;
  for (int t = 0; t < 30; ++t) {
    std::array<float, 6> act{}, act_turned{};
    for (float& x : act) x = u(rng);
    T_a.apply(act.data(), act_turned.data());
    a.step(act);
    b.step(act_turned);  // the turned frame's image of the same action
    for (int k = 0; k < 6; ++k) EXPECT_FLOAT_EQ(b.env.applied_action()[k], a.env.applied_action()[k]);
    ASSERT_TRUE(b.env.turned());  // the goal stays behind the plain frame (c_x < -0.3) in these 1.5 s
    turn_observation(layout, T_o, a.obs.data(), expected.data());
    for (std::size_t i = 0; i < expected.size(); ++i) worst = std::max(worst, double(std::abs(expected[i] - b.obs[i])));
  }
  EXPECT_LT(worst, 1e-5) << "the same world, its observation turned";
  EXPECT_NEAR(b.env.world().object_pose().x, a.env.world().object_pose().x, 1e-9);
}

TEST(CarryEnv, TheTurnKeepsItsFrameWhileTheCommandLiesAlongTheBar) {
  // Start yaw 90: the goal along object -y (single file), c_x = 0 within the hysteresis: not turned.
  const char* along = R"(
name: along
duration_s: 20
start: {x: 0.0, y: 0.0, yaw_deg: 90.0}
waypoints: [[6.0, 0.0]]
)";
  Config cfg = testing::small_config();
  cfg.observation.turn = true;
  EnvFixture f(cfg, along);
  EXPECT_FALSE(f.env.turned());
  EXPECT_NEAR(f.obs[ObsLayout::kCommand + 1], -1.0f, 1e-6);
  cfg.action.v_min = -0.5;  // the turned action must fit the same bounds
  EXPECT_THROW(EnvFixture(cfg, along), UserError);
}

}  // namespace
}  // namespace tandem
