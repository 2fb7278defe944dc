#include "env/locomotion_env.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "sim/world.h"
#include "support/test_config.h"

namespace tandem {
namespace {

std::shared_ptr<const mjModel> task_model(const Config& c) {
  return compile_mjcf_model(
      locomotion_task_mjcf(c.quadruped, c.system, c.locomotion_task.physics_dt, c.locomotion_task.payload));
}

TEST(LocomotionEnv, TermsHaveNamesAndConfiguredWeights) {
  const Config c = testing::paper_config();
  ASSERT_EQ(locomotion_term_names().size(), locomotion_term_weights(c.locomotion_task.rewards).size());
  EXPECT_EQ(locomotion_term_names().front(), "tracking_lin_vel");
  EXPECT_DOUBLE_EQ(locomotion_term_weights(c.locomotion_task.rewards).front(),
                   c.locomotion_task.rewards.tracking_lin_vel);
}

TEST(LocomotionEnv, SameSeedSameObservationsOtherSeedOther) {
  const Config c = testing::paper_config();
  const auto m = task_model(c);
  LocomotionEnv a(c, m, 0, 5), b(c, m, 0, 5), other(c, m, 1, 5);
  std::vector<float> oa(LocomotionLayout::kObsDim), ob(oa.size()), oc(oa.size());
  a.reset(oa.data());
  b.reset(ob.data());
  other.reset(oc.data());
  const std::vector<float> act(LocomotionLayout::kActionDim, 0.1f);
  for (int k = 0; k < 20; ++k) {
    a.step(act.data(), oa.data());
    b.step(act.data(), ob.data());
    other.step(act.data(), oc.data());
  }
  EXPECT_EQ(oa, ob);
  EXPECT_NE(oa, oc);
}

TEST(LocomotionEnv, TheHeightScanFollowsTheProprioceptionWhenOn) {
  Config c = testing::paper_config();
  c.quadruped.height_scan.enabled = true;
  c.locomotion_task.noise_height_scan = 0.0;
  const HeightScanConfig& scan = c.quadruped.height_scan;
  LocomotionEnv env(c, task_model(c), 0, 3);
  ASSERT_EQ(env.obs_dim(), LocomotionLayout::kObsDim + scan.nx * scan.ny);
  std::vector<float> obs(static_cast<std::size_t>(env.obs_dim()), -9.0f);
  env.reset(obs.data());
  const std::vector<float> act(LocomotionLayout::kActionDim, 0.0f);
  for (int k = 0; k < 10; ++k) env.step(act.data(), obs.data());
  // Flat ground: every reading is scale x (base height - stand height); RobotState's height is the base's z.
  const double base_z = env.robot_state().height;
  for (int k = LocomotionLayout::kScan; k < env.obs_dim(); ++k)
    EXPECT_NEAR(obs[k], scan.scale * (base_z - c.quadruped.stand_height), 1e-5) << k;
  // With its noise, the readings scatter by at most scale x noise.
  c.locomotion_task.noise_height_scan = 0.02;
  LocomotionEnv noisy(c, task_model(c), 0, 3);
  std::vector<float> o2(obs.size());
  noisy.reset(o2.data());
  for (int k = 0; k < 10; ++k) noisy.step(act.data(), o2.data());
  double spread = 0.0;
  const double z2 = noisy.robot_state().height;
  for (int k = LocomotionLayout::kScan; k < noisy.obs_dim(); ++k) {
    const double e = o2[k] - scan.scale * (z2 - c.quadruped.stand_height);
    EXPECT_LE(std::abs(e), scan.scale * 0.02 + 1e-5);
    spread = std::max(spread, std::abs(e));
  }
  EXPECT_GT(spread, 0.02) << "the noise is on";
}

TEST(LocomotionEnv, ATippedRobotFallsAndPaysTheTerminationTerm) {
  const Config c = testing::paper_config();
  LocomotionEnv env(c, task_model(c), 0, 1);
  env.set_auto_reset(false);
  std::vector<float> obs(LocomotionLayout::kObsDim), act(LocomotionLayout::kActionDim, 0.0f);
  env.reset(obs.data());
  // Roll the robot past gamma: a free-joint quaternion about base x.
  mjData* d = const_cast<mjData*>(env.data());
  const double roll = c.terminations.gamma + 0.3;
  d->qpos[3] = std::cos(0.5 * roll);
  d->qpos[4] = std::sin(0.5 * roll);
  d->qpos[5] = d->qpos[6] = 0.0;
  mj_forward(env.model(), d);
  const StepResult r = env.step(act.data(), obs.data());
  EXPECT_TRUE(r.terminated);
  EXPECT_FALSE(r.time_out);
  const auto ep = env.take_finished_episode();
  ASSERT_TRUE(ep.has_value());
  EXPECT_TRUE(ep->fell);
  // only_positive_rewards: the step pays at least the termination term (the rest is clipped at 0).
  const double term = c.locomotion_task.rewards.termination * c.gait.policy_dt;
  EXPECT_GE(r.reward, term - 1e-12);
  EXPECT_LE(r.reward, term + 1.0);
}

TEST(LocomotionEnv, RandomActionsAreFiniteAndBounded) {
  const Config c = testing::paper_config();
  LocomotionVecEnv venv(c, 4, 1);
  venv.reset();
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> a(4 * LocomotionLayout::kActionDim);
  for (int s = 0; s < 100; ++s) {
    for (float& x : a) x = u(rng);
    venv.step(a.data());
    for (int i = 0; i < 4 * LocomotionLayout::kObsDim; ++i) ASSERT_TRUE(std::isfinite(venv.observations()[i]));
  }
  EXPECT_EQ(venv.diverged_resets(), 0);
}

Config relief_config() {
  Config c = testing::paper_config();
  c.locomotion_task.relief.enabled = true;
  return c;
}

std::shared_ptr<const mjModel> relief_model(const Config& c) {
  const LocomotionTaskConfig& t = c.locomotion_task;
  return compile_mjcf_model(
      locomotion_task_mjcf(c.quadruped, c.system, t.physics_dt, t.payload, locomotion_relief_slots(t.relief)));
}

TEST(LocomotionRelief, TileParametersRunFromTheFirstToTheLastLevel) {
  const LocomotionReliefConfig& r = relief_config().locomotion_task.relief;
  std::mt19937 rng(3);
  const ReliefTileParams first = relief_tile_params(r, 0, rng), last = relief_tile_params(r, r.levels - 1, rng);
  EXPECT_DOUBLE_EQ(first.slope_deg, r.slope_deg[0]);
  EXPECT_DOUBLE_EQ(last.slope_deg, r.slope_deg[1]);
  EXPECT_DOUBLE_EQ(first.stair_rise, r.stair_rise[0]);
  EXPECT_DOUBLE_EQ(last.stair_rise, r.stair_rise[1]);
  EXPECT_DOUBLE_EQ(
      relief_tile_params(r, (r.levels - 1) / 3, rng).rough_height,
      r.rough_height[0] + ((r.levels - 1) / 3) / double(r.levels - 1) * (r.rough_height[1] - r.rough_height[0]));
  EXPECT_GE(first.stair_run, r.stair_run[0]);
  EXPECT_LE(first.stair_run, r.stair_run[1]);
  EXPECT_EQ(locomotion_relief_slots(r), std::max(4 * r.stair_steps, r.rough_blocks));
  EXPECT_EQ(locomotion_relief_slots(testing::paper_config().locomotion_task.relief), 0) << "flat: no slots";
}

TEST(LocomotionRelief, AFixedMoundStartsTheRobotOnItsTop) {
  const Config c = relief_config();
  LocomotionEnv env(c, relief_model(c), 0, 9);
  FixedReliefTile tile;
  tile.type = ReliefTileType::kStairsDown;
  tile.params.stair_rise = 0.1;
  tile.params.stair_steps = 4;
  env.set_fixed_tile(tile);
  std::vector<float> obs(LocomotionLayout::kObsDim);
  env.reset(obs.data());
  ASSERT_EQ(env.relief().size(), 4u);
  EXPECT_NEAR(env.ground_height(), 0.4, 1e-9) << "the top of four 10 cm steps";
  EXPECT_NEAR(env.robot_state().height - env.ground_height(), c.quadruped.stand_height, 0.03);
  // Standing still with zero actions for a second, the robot stays on the mound and does not fall.
  env.set_fixed_command(Twist2{});
  env.set_disturbances(false);
  const std::vector<float> zero(LocomotionLayout::kActionDim, 0.0f);
  for (int k = 0; k < 50; ++k) {
    EXPECT_FALSE(env.step(zero.data(), obs.data()).terminated) << k;
    EXPECT_EQ(env.last_collisions(), 0) << "standing on its feet, step " << k;
  }
  EXPECT_NEAR(env.robot_state().height - env.ground_height(), c.quadruped.stand_height, 0.05);
  // Lowered onto its torso (the box's bottom 2 cm into the mound's top), the torso counts as a contact.
  mjData* d = const_cast<mjData*>(env.data());
  d->qpos[2] = env.ground_height() + 0.5 * c.quadruped.torso_size[2] - 0.02;
  mj_forward(env.model(), d);
  env.step(zero.data(), obs.data());
  EXPECT_GE(env.last_collisions(), 1);
}

TEST(LocomotionRelief, TheCurriculumDemotesAfterAFallAndClampsItsLevels) {
  Config c = relief_config();
  c.locomotion_task.relief.init_level_max = 0;
  LocomotionEnv env(c, relief_model(c), 0, 4);
  EXPECT_EQ(env.level(), 0);
  env.set_level(5);
  EXPECT_EQ(env.level(), 5);
  env.set_level(1000);
  EXPECT_EQ(env.level(), c.locomotion_task.relief.levels - 1);
  env.set_level(3);
  // Full residuals on every joint throw the robot over: a fall, and a level down.
  std::vector<float> obs(LocomotionLayout::kObsDim);
  env.reset(obs.data());
  const std::vector<float> wild(LocomotionLayout::kActionDim, 1.0f);
  bool fell = false;
  for (int k = 0; k < 500 && !fell; ++k) fell = env.step(wild.data(), obs.data()).terminated;
  ASSERT_TRUE(fell);
  const auto episode = env.take_finished_episode();
  ASSERT_TRUE(episode.has_value());
  EXPECT_EQ(episode->level, 3);
  EXPECT_EQ(env.level(), 2);
}

TEST(LocomotionRelief, AHeadingEpisodeWalksOneWorldDirectionTurningToFaceIt) {
  Config c = relief_config();
  LocomotionReliefConfig& r = c.locomotion_task.relief;
  r.heading_command_prob = 1.0;
  r.heading_speed[0] = 0.4;
  r.heading_speed[1] = 0.6;
  r.heading_gain = 2.0;
  LocomotionEnv env(c, relief_model(c), 0, 11);
  std::vector<float> obs(LocomotionLayout::kObsDim);
  env.reset(obs.data());
  const std::vector<float> zero(LocomotionLayout::kActionDim, 0.0f);
  std::optional<double> heading;
  for (int k = 0; k < 120; ++k) {  // past two command resamples (command_resample_s 1 s)
    const RobotState s = env.robot_state();
    const Twist2& cmd = env.controller().command();
    const Vec2 v_world = rotate(cmd.linear(), s.yaw);
    const double speed = v_world.norm(), direction = std::atan2(v_world.y(), v_world.x());
    EXPECT_GE(speed, 0.4 - 1e-9) << k;
    EXPECT_LE(speed, 0.6 + 1e-9) << k;
    if (!heading) heading = direction;
    EXPECT_NEAR(wrap_angle(direction - *heading), 0.0, 1e-9) << "the heading is the world's, step " << k;
    EXPECT_NEAR(cmd.wz, std::clamp(2.0 * wrap_angle(*heading - s.yaw), -1.0, 1.0), 1e-9) << k;
    if (env.step(zero.data(), obs.data()).terminated) break;
  }
  // Observations carry the command: the first three entries are the base-frame command.
  EXPECT_FLOAT_EQ(obs[LocomotionLayout::kCommand + 2], static_cast<float>(env.controller().command().wz));
}

TEST(LocomotionRelief, HeadingEpisodesMoveUpAtTheEdgeAndDownWhenTheyStall) {
  LocomotionReliefConfig r = relief_config().locomotion_task.relief;
  r.levels = 10;
  r.tile_size = 8.0;  // the episode ends 3 m out (half the tile less the 1 m margin)
  r.heading_demote_fraction = 0.5;
  std::mt19937 rng(1);
  LocomotionEpisode e;
  e.heading = true;
  e.level = 4;
  e.heading_speed = 0.5;
  e.length_s = 7.0;
  e.distance_out = 3.0;
  EXPECT_EQ(relief_next_level(r, e, rng), 5) << "the edge reached";
  e.fell = true;
  EXPECT_EQ(relief_next_level(r, e, rng), 3) << "a fall";
  e.fell = false;
  e.length_s = 20.0;  // commanded 10 m, capped at the 3 m to the edge: down below 1.5 m
  e.distance_out = 1.49;
  EXPECT_EQ(relief_next_level(r, e, rng), 3) << "stalled";
  e.distance_out = 1.51;
  EXPECT_EQ(relief_next_level(r, e, rng), 4) << "half way: the level holds";
  e.length_s = 2.0;  // commanded 1 m: 0.51 m walked in 2 s holds it
  e.distance_out = 0.51;
  EXPECT_EQ(relief_next_level(r, e, rng), 4);
  e.distance_out = 0.49;
  EXPECT_EQ(relief_next_level(r, e, rng), 3);
  e.level = 0;
  EXPECT_EQ(relief_next_level(r, e, rng), 0) << "level 0 is the floor";
  e.level = 9;
  e.distance_out = 3.2;
  const int past = relief_next_level(r, e, rng);
  EXPECT_GE(past, 0);
  EXPECT_LT(past, 10) << "solved: anywhere";
  // A random-command episode keeps the tracking rule, whatever its distance.
  e = LocomotionEpisode{};
  e.level = 4;
  e.distance_out = 3.0;
  e.mean_tracking = 0.4;  // between demote_tracking 0.25 and promote_tracking 0.5
  EXPECT_EQ(relief_next_level(r, e, rng), 4);
  e.mean_tracking = 0.5;
  EXPECT_EQ(relief_next_level(r, e, rng), 5);
  e.mean_tracking = 0.2;
  EXPECT_EQ(relief_next_level(r, e, rng), 3);
}

}  // namespace
}  // namespace tandem
