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
  teachers.label(obs.data(), d, {inf, 3.9, 4.1}, labels.data());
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
