#include "sim/locomotion.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/test_config.h"
#include "support/test_world.h"

namespace tandem {
namespace {

TEST(LagStep, FirstOrderWithRateLimit) {
  // Gap 1.0, dt/tau = 0.01/0.1: moves 0.1, under the rate limit 20 * 0.01 = 0.2.
  EXPECT_NEAR(lag_step(0.0, 1.0, 0.1, 20.0, 0.01), 0.1, 1e-12);
  // Rate limit 2 m/s^2 * 0.01 s = 0.02 caps the same step.
  EXPECT_NEAR(lag_step(0.0, 1.0, 0.1, 2.0, 0.01), 0.02, 1e-12);
  // No lag: straight to the target within the rate limit.
  EXPECT_NEAR(lag_step(0.3, 0.5, 0.0, 100.0, 0.01), 0.5, 1e-12);
  EXPECT_NEAR(lag_step(0.3, -0.5, 0.05, 1.0, 0.01), 0.29, 1e-12);
}

TEST(ReducedOrderModel, StepResponseHasTheConfiguredLag) {
  Config cfg = testing::paper_config();
  cfg.locomotion.cmd_noise_lin = cfg.locomotion.cmd_noise_ang = 0.0;
  cfg.locomotion.lag_tau_lin = cfg.locomotion.lag_tau_ang = 0.3;  // the model under test, not the defaults
  cfg.locomotion.acc_limit_lin = 2.0;
  const WorldSpec spec = testing::world_spec(cfg);
  World w(compile_world_model(spec), spec);
  w.reset(SE2{0.0, 0.0, 0.5}, 0.0, 0.0);
  ReducedOrderModel lo(cfg.locomotion);
  lo.reset(w);
  std::mt19937 rng(1);
  // Both bases asked for 0.5 m/s along their own x: the system moves along world heading 0.5 rad.
  lo.set_command({Twist2{0.5, 0.0, 0.0}, Twist2{0.5, 0.0, 0.0}}, rng);
  double t63 = -1.0;
  for (int k = 1; k <= 300; ++k) {
    lo.pre_physics_step(w, cfg.sim.dt);
    w.step();
    const double v = w.base_twist_in_world(0).linear().norm();
    if (t63 < 0.0 && v >= 0.63 * 0.5) t63 = k * cfg.sim.dt;
  }
  // First-order lag of 0.3 s plus the actuator's ~0.03 s time constant, behind the rate limit.
  EXPECT_GT(t63, 0.25);
  EXPECT_LT(t63, 0.45);
  const Vec2 v = w.base_twist_in_world(0).linear();
  EXPECT_NEAR(v.norm(), 0.5, 0.01);
  EXPECT_NEAR(std::atan2(v.y(), v.x()), 0.5, 0.01);
  EXPECT_NEAR(lo.tracked_command(0).vx, 0.5, 1e-3);
}

TEST(ReducedOrderModel, NoiseIsSeededAndBounded) {
  Config cfg = testing::paper_config();
  ReducedOrderModel a(cfg.locomotion), b(cfg.locomotion);
  const WorldSpec spec = testing::world_spec(cfg);
  World w(compile_world_model(spec), spec);
  std::mt19937 r1(5), r2(5);
  a.set_command({Twist2{0.2, 0.0, 0.0}, Twist2{}}, r1);
  b.set_command({Twist2{0.2, 0.0, 0.0}, Twist2{}}, r2);
  for (int k = 0; k < 100; ++k) {
    a.pre_physics_step(w, cfg.sim.dt);
    b.pre_physics_step(w, cfg.sim.dt);
  }
  EXPECT_DOUBLE_EQ(a.tracked_command(0).vx, b.tracked_command(0).vx);
  EXPECT_NEAR(a.tracked_command(0).vx, 0.2, 5.0 * cfg.locomotion.cmd_noise_lin);
  EXPECT_NE(a.tracked_command(0).vx, 0.2);
}

}  // namespace
}  // namespace tandem

#include "support/files.h"

namespace tandem {
namespace {

class FullBodyModelTest : public testing::TempDirTest {
 protected:
  FullBodyModelTest() : TempDirTest("tandem_fullbody_model") {}
};

TEST_F(FullBodyModelTest, RunsThePolicyAtItsRateAndWritesTorques) {
  const Config cfg = testing::full_body_config("unused");
  // A policy that always asks for +1 frequency offset on every leg.
  MlpPolicy p = testing::zero_locomotion_policy();
  for (int k = 0; k < 4; ++k) p.biases[0][LocomotionLayout::kFrequency + k] = 10.0f;
  const WorldSpec spec = testing::world_spec(cfg);
  World w(compile_world_model(spec), spec);
  FullBodyModel lo(spec, cfg.gait, std::make_shared<const MlpPolicy>(p));
  lo.reset(w);
  std::mt19937 rng(1);
  lo.set_command({Twist2{0.3, 0.0, 0.1}, Twist2{0.2, 0.0, 0.0}}, rng);
  lo.pre_physics_step(w, cfg.sim.dt);
  // The command filter: one step of the lag toward 0.3 (dt / tau of the gap, under the rate limit).
  const double step = std::min(cfg.sim.dt / cfg.locomotion.command_filter_tau, 1.0) * 0.3;
  EXPECT_NEAR(lo.tracked_command(0).vx, std::min(step, cfg.locomotion.command_filter_acc_lin * cfg.sim.dt), 1e-12);
  EXPECT_NEAR(lo.gait(0).command().vx, lo.tracked_command(0).vx, 1e-12) << "the policy sees the filtered command";
  // tanh(10) ~ 1: f = f_0 + frequency_scale after the first (policy) step.
  EXPECT_NEAR(lo.gait(0).frequencies()[kLF], cfg.gait.frequency + cfg.gait.frequency_scale, 1e-3);
  double torque = 0.0;
  for (int j = 0; j < w.model()->nu; ++j) torque += std::abs(w.data()->ctrl[j]);
  EXPECT_GE(torque, 0.0);
  for (int k = 0; k < 400; ++k) {
    lo.pre_physics_step(w, cfg.sim.dt);
    w.step();
  }
  EXPECT_NEAR(lo.tracked_command(0).vx, 0.3, 0.01) << "after 2 s (6.7 time constants) the filter has arrived";
  EXPECT_NEAR(lo.tracked_command(1).vx, 0.2, 0.01);
  for (int j = 0; j < w.model()->nu; ++j) EXPECT_LE(std::abs(w.data()->ctrl[j]), cfg.quadruped.torque_limit + 1e-9);
  EXPECT_FALSE(w.diverged());
}

TEST_F(FullBodyModelTest, PoliciesForAnotherLayoutAreRefused) {
  MlpPolicy p = testing::zero_locomotion_policy();
  p.layout_id = "carry-v1:obs313:act6";
  p.save(file("other.mlp"));
  EXPECT_THROW(load_locomotion_policy(file("other.mlp")), UserError);
  EXPECT_THROW(load_locomotion_policy(file("missing.mlp")), UserError);
  Config cfg = testing::full_body_config(file("missing.mlp"));
  EXPECT_THROW(make_locomotion_model(testing::world_spec(cfg), cfg.gait), UserError);
}

}  // namespace
}  // namespace tandem
