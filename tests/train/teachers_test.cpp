#include "train/teachers.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <limits>
#include <random>

#include "core/error.h"
#include "env/observation.h"
#include "support/test_config.h"
#include "train/trainer.h"

namespace fs = std::filesystem;

namespace tandem {
namespace {

/// A fresh policy of `cfg`'s carry observation, saved at a temp path named `name`.
std::string saved_policy(const Config& cfg, std::uint64_t seed, const std::string& name) {
  Ppo p(cfg.ppo, carry_policy_spec(cfg, "ppo"), 1, seed);
  const std::string path = (fs::temp_directory_path() / ("tandem_teachers_test_" + name + ".pt")).string();
  p.save(path, 0);
  return path;
}

Config motion_config() {
  Config c = testing::paper_config();
  c.ppo.num_threads = 1;
  c.observation.motion = true;
  return c;
}

TEST(Teachers, ATeacherWithoutTheMotionChannelReadsThePrefix) {
  const Config with = motion_config();
  Config without = with;
  without.observation.motion = false;
  const Teacher t = load_teacher(with, saved_policy(without, 1, "prefix"));
  EXPECT_EQ(t.obs_dim, carry_policy_spec(without, "ppo").obs_dim);
  EXPECT_LT(t.obs_dim, carry_policy_spec(with, "ppo").obs_dim);
  EXPECT_EQ(load_teacher(with, saved_policy(with, 2, "same")).obs_dim, carry_policy_spec(with, "ppo").obs_dim);
}

TEST(Teachers, TheMovingTeacherLabelsTheStatesNearAMovingBox) {
  Config cfg = motion_config();
  cfg.train.teacher_moving_radius = 4.0;
  const std::string a = saved_policy(cfg, 3, "default"), b = saved_policy(cfg, 4, "moving");
  Teachers teachers(cfg, a, b, 3);
  const int d = carry_policy_spec(cfg, "ppo").obs_dim, k = ObsLayout::kActionDim;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<float> obs(static_cast<std::size_t>(3) * d);
  for (float& x : obs) x = u(rng);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<float> labels(3 * k);
  std::vector<std::uint8_t> labelled(3);
  teachers.label(obs.data(), d, {inf, 3.9, 4.1}, {inf, inf, inf}, {inf, inf, inf}, {0.0, 0.0, 0.0}, labels.data(),
                 labelled.data());
  EXPECT_EQ(labelled, std::vector<std::uint8_t>({1, 1, 1})) << "every state is labelled by default";
  const auto own = [&](const std::string& path, int row) {
    const Teacher t = load_teacher(cfg, path);
    std::vector<float> out(k);
    t.policy->act_deterministic(obs.data() + static_cast<std::size_t>(row) * d, out.data(), 1);
    return out;
  };
  const auto row = [&](int i) { return std::vector<float>(labels.begin() + i * k, labels.begin() + (i + 1) * k); };
  EXPECT_EQ(row(0), own(a, 0));
  EXPECT_EQ(row(1), own(b, 1)) << "3.9 m from a moving box: the moving teacher";
  EXPECT_EQ(row(2), own(a, 2));
  EXPECT_NE(own(a, 1), own(b, 1)) << "the teachers differ, so the rows above tell them apart";
  EXPECT_EQ(teachers.take_counts(), std::make_pair(1L, 3L));
  EXPECT_EQ(teachers.take_counts(), std::make_pair(0L, 0L));
}

TEST(Teachers, NearObstaclesOnlyLeavesTheOpenToTheRewards) {
  Config cfg = motion_config();
  cfg.train.teacher_moving_radius = 4.0;
  cfg.train.teacher_near_obstacles_only = true;
  cfg.train.teacher_obstacle_radius = 2.5;
  const std::string a = saved_policy(cfg, 5, "near_default"), b = saved_policy(cfg, 6, "near_moving");
  Teachers teachers(cfg, a, b, 4);
  const int d = carry_policy_spec(cfg, "ppo").obs_dim, k = ObsLayout::kActionDim;
  const std::vector<float> obs(static_cast<std::size_t>(4) * d, 0.5f);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<float> labels(4 * k, -7.0f);
  std::vector<std::uint8_t> labelled(4, 9);
  // An obstacle 2.4 m away (labelled), 2.6 m (not), a moving box 3.9 m away in the open (labelled, by the moving
  // teacher), nothing near (not).
  teachers.label(obs.data(), d, {inf, inf, 3.9, inf}, {2.4, 2.6, 8.0, inf}, {inf, inf, inf, inf}, {0.0, 0.0, 0.0, 0.0},
                 labels.data(), labelled.data());
  EXPECT_EQ(labelled, std::vector<std::uint8_t>({1, 0, 1, 0}));
  EXPECT_NE(labels[0], -7.0f);
  EXPECT_EQ(labels[k], -7.0f) << "an unlabelled row is left as it was";
  EXPECT_EQ(labels[3 * k], -7.0f);
  EXPECT_EQ(teachers.take_counts(), std::make_pair(1L, 2L));
}

TEST(Teachers, TheGoalRadiusLeavesTheLastWaypointToTheRewards) {
  Config cfg = motion_config();
  cfg.train.teacher_goal_radius = 1.5;
  Teachers teachers(cfg, saved_policy(cfg, 7, "goal"), "", 3);
  const int d = carry_policy_spec(cfg, "ppo").obs_dim;
  const std::vector<float> obs(static_cast<std::size_t>(3) * d, 0.5f);
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<float> labels(3 * ObsLayout::kActionDim);
  std::vector<std::uint8_t> labelled(3, 9);
  // The goal 1.4 m away (not labelled), 1.6 m (labelled), 1.5 m (on the radius: not labelled).
  teachers.label(obs.data(), d, {inf, inf, inf}, {0.3, 0.3, 0.3}, {1.4, 1.6, 1.5}, {0.0, 0.0, 0.0}, labels.data(),
                 labelled.data());
  EXPECT_EQ(labelled, std::vector<std::uint8_t>({0, 1, 0}));
  EXPECT_EQ(teachers.take_counts(), std::make_pair(0L, 1L));
}

TEST(Teachers, GoalYawOffLeavesTheAskedYawToTheRewards) {
  Config cfg = motion_config();
  cfg.observation.goal_yaw = true;
  const double inf = std::numeric_limits<double>::infinity();
  const int d = carry_policy_spec(cfg, "ppo").obs_dim;
  const std::vector<float> obs(static_cast<std::size_t>(3) * d, 0.5f);
  std::vector<float> labels(3 * ObsLayout::kActionDim);
  std::vector<std::uint8_t> labelled(3, 9);
  const std::string path = saved_policy(cfg, 11, "goal_yaw");
  // a = 0 (no yaw asked for), 0.01 (the ramp's first centimetres), 1 (the yaw asked for in full).
  Teachers on(cfg, path, "", 3);
  on.label(obs.data(), d, {inf, inf, inf}, {0.3, 0.3, 0.3}, {inf, inf, inf}, {0.0, 0.01, 1.0}, labels.data(),
           labelled.data());
  EXPECT_EQ(labelled, std::vector<std::uint8_t>({1, 1, 1})) << "off by default: the goal yaw changes nothing";
  cfg.train.teacher_goal_yaw_off = true;
  Teachers off(cfg, path, "", 3);
  off.label(obs.data(), d, {inf, inf, inf}, {0.3, 0.3, 0.3}, {inf, inf, inf}, {0.0, 0.01, 1.0}, labels.data(),
            labelled.data());
  EXPECT_EQ(labelled, std::vector<std::uint8_t>({1, 0, 0}));
  EXPECT_EQ(off.take_counts(), std::make_pair(0L, 1L));
}

TEST(Teachers, AStudentWithTheWaypointDistanceReadsEachPrefix) {
  Config both = motion_config();
  both.observation.waypoint_distance = true;
  Config motion_only = both;
  motion_only.observation.waypoint_distance = false;
  Config neither = motion_only;
  neither.observation.motion = false;
  const int full = carry_policy_spec(both, "ppo").obs_dim;
  EXPECT_EQ(full, carry_policy_spec(motion_only, "ppo").obs_dim + 1) << "d_wp is one entry";
  EXPECT_EQ(load_teacher(both, saved_policy(both, 8, "dwp_both")).obs_dim, full);
  EXPECT_EQ(load_teacher(both, saved_policy(motion_only, 9, "dwp_motion")).obs_dim, full - 1);
  EXPECT_EQ(load_teacher(both, saved_policy(neither, 10, "dwp_neither")).obs_dim,
            carry_policy_spec(neither, "ppo").obs_dim);
}

TEST(Teachers, AFileThatIsNoCarryPolicyIsAUserError) {
  const Config cfg = motion_config();
  PolicySpec spec;
  spec.obs_dim = 4;
  spec.action_dim = 2;
  spec.action_low.assign(2, -1.0f);
  spec.action_high.assign(2, 1.0f);
  spec.layout_id = "test-v1";
  Ppo other(cfg.ppo, spec, 1, 0);
  const std::string path = (fs::temp_directory_path() / "tandem_teachers_test_other.pt").string();
  other.save(path, 0);
  try {
    load_teacher(cfg, path);
    ADD_FAILURE() << "a policy of another task was taken as a teacher";
  } catch (const UserError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("is no centralized carry policy"), std::string::npos) << what;
    EXPECT_NE(what.find(carry_layout_id(cfg)), std::string::npos) << "names the layouts it tried: " << what;
  }
}

}  // namespace
}  // namespace tandem
