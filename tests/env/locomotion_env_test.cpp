#include "env/locomotion_env.h"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace tandem
