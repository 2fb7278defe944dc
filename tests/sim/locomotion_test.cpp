#include "sim/locomotion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/test_config.h"
#include "terrain/relief.h"
#include "terrain/terrain.h"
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

// --- the reduced order on relief (locomotion.relief) -----------------------------------------------------------

LowLevelRelief relief_limits() {
  LowLevelRelief r = testing::paper_config().locomotion.relief;
  r.enabled = true;
  r.slope_gain[0] = 0.9;
  r.slope_gain[1] = 0.7;
  r.slope_fall_per_m[0] = 0.0;
  r.slope_fall_per_m[1] = 0.1;
  const double gains[4] = {0.6, 0.2, 0.8, 0.4}, falls[4] = {0.01, 0.5, 0.02, 0.3};
  for (int k = 0; k < 4; ++k) {
    r.stairs_gain[k] = gains[k];
    r.stairs_fall_per_m[k] = falls[k];
  }
  return r;
}

TEST(GroundUnderBase, FlatRampAndStairs) {
  const LowLevelRelief cfg = relief_limits();
  HeightGrid flat(Rect{-3.0, -3.0, 3.0, 3.0}, 0.1);
  EXPECT_EQ(ground_under_base(flat, SE2{0.0, 0.0, 0.3}, cfg).kind, GroundKind::kFlat);
  // A 15 deg ramp climbing along +y; a base facing +x stands across it: uphill along its own y, sideways 1.
  HeightGrid ramp(Rect{-3.0, -3.0, 3.0, 3.0}, 0.1);
  rasterize_relief({ramp_slab({0.0, -2.0, M_PI_2, 4.0, 4.0, 0.0, 4.0 * std::tan(15.0 * M_PI / 180.0)})}, ramp);
  const GroundUnderBase across = ground_under_base(ramp, SE2{0.0, 0.0, 0.0}, cfg);
  EXPECT_EQ(across.kind, GroundKind::kSlope);
  EXPECT_NEAR(across.grade, std::tan(15.0 * M_PI / 180.0), 0.03);  // cells quantise the four ends
  EXPECT_NEAR(across.uphill.y(), 1.0, 1e-9);
  EXPECT_NEAR(across.sideways, 1.0, 1e-9);
  const GroundUnderBase head_on = ground_under_base(ramp, SE2{0.0, 0.0, M_PI_2}, cfg);
  EXPECT_NEAR(head_on.sideways, 0.0, 1e-9);
  // 12 cm stairs, 30 cm treads, climbing along +x from x = -1.5: risers between level treads.
  HeightGrid stairs(Rect{-3.0, -3.0, 3.0, 3.0}, 0.1);
  rasterize_relief(stairs_slabs({-1.5, 0.0, 0.0, 3.0, 0.3, 0.12, 0.0, 8}), stairs);
  const GroundUnderBase on = ground_under_base(stairs, SE2{0.05, 0.0, M_PI_4}, cfg);
  EXPECT_EQ(on.kind, GroundKind::kStairs);
  EXPECT_NEAR(on.uphill.x(), 1.0, 1e-9);
  EXPECT_NEAR(on.sideways, 0.5, 1e-9) << "base x at 45 deg to uphill: sin^2 = 1/2";
  // Below slope_min_deg the ground is flat: a 3 deg ramp.
  HeightGrid gentle(Rect{-3.0, -3.0, 3.0, 3.0}, 0.1);
  rasterize_relief({ramp_slab({-2.0, 0.0, 0.0, 4.0, 4.0, 0.0, 4.0 * std::tan(3.0 * M_PI / 180.0)})}, gentle);
  EXPECT_EQ(ground_under_base(gentle, SE2{}, cfg).kind, GroundKind::kFlat);
}

TEST(ReliefEffect, BlendsHeadOnAndSidewaysAndTellsUpFromDown) {
  const LowLevelRelief cfg = relief_limits();
  GroundUnderBase g;
  g.kind = GroundKind::kStairs;
  g.uphill = {1.0, 0.0};
  g.sideways = 0.25;
  const ReliefEffect up = relief_effect(g, {0.4, 0.1}, cfg);
  EXPECT_NEAR(up.gain, 0.75 * 0.6 + 0.25 * 0.2, 1e-12);
  EXPECT_NEAR(up.fall_per_m, 0.75 * 0.01 + 0.25 * 0.5, 1e-12);
  const ReliefEffect down = relief_effect(g, {-0.4, 0.1}, cfg);
  EXPECT_NEAR(down.gain, 0.75 * 0.8 + 0.25 * 0.4, 1e-12);
  EXPECT_NEAR(down.fall_per_m, 0.75 * 0.02 + 0.25 * 0.3, 1e-12);
  g.kind = GroundKind::kSlope;
  EXPECT_NEAR(relief_effect(g, {-0.4, 0.0}, cfg).gain, 0.75 * 0.9 + 0.25 * 0.7, 1e-12) << "slopes: one pair";
  g.kind = GroundKind::kFlat;
  EXPECT_EQ(relief_effect(g, {0.4, 0.0}, cfg).gain, 1.0);
  EXPECT_EQ(relief_effect(g, {0.4, 0.0}, cfg).fall_per_m, 0.0);
}

TEST(ReducedOrderModel, ReliefSlowsTheBasesAndTripsThem) {
  Config cfg = testing::paper_config();
  cfg.locomotion.cmd_noise_lin = cfg.locomotion.cmd_noise_ang = 0.0;
  cfg.locomotion.relief = relief_limits();
  for (double& f : cfg.locomotion.relief.stairs_fall_per_m) f = 0.0;
  const WorldSpec spec = testing::world_spec(cfg);
  // Stairs under both bases, climbing along world +y: the system (object yaw 0, bar along y) walks up head-on
  // when its bases face +y.
  HeightGrid stairs(Rect{-6.0, -6.0, 6.0, 6.0}, 0.1);
  rasterize_relief(stairs_slabs({0.0, -5.0, M_PI_2, 12.0, 0.3, 0.12, 0.0, 30}), stairs);
  const auto speed_after = [&](const LocomotionConfig& lc, const HeightGrid* ground) {
    World w(compile_world_model(spec), spec);
    w.reset(SE2{}, M_PI_2, M_PI_2);
    ReducedOrderModel lo(lc);
    lo.set_ground(ground);
    lo.reset(w);
    std::mt19937 rng(3);
    for (int k = 0; k < 200; ++k) {
      if (k % 5 == 0) lo.set_command({Twist2{0.5, 0.0, 0.0}, Twist2{0.5, 0.0, 0.0}}, rng);
      lo.pre_physics_step(w, cfg.sim.dt);
      w.step();
    }
    EXPECT_FALSE(lo.fallen());
    return w.base_twist_in_world(0).linear().norm();
  };
  EXPECT_NEAR(speed_after(cfg.locomotion, nullptr), 0.5, 0.01) << "no ground: flat";
  EXPECT_NEAR(speed_after(cfg.locomotion, &stairs), 0.6 * 0.5, 0.01) << "up head-on: stairs_gain[0]";
  LocomotionConfig off = cfg.locomotion;
  off.relief.enabled = false;
  EXPECT_NEAR(speed_after(off, &stairs), 0.5, 0.01) << "disabled: flat";

  // Falls: 0.5 per metre sideways, the bases walking 0.5 m/s along their own y (up the flight).
  LocomotionConfig trips = cfg.locomotion;
  for (double& f : trips.relief.stairs_fall_per_m) f = 0.0;
  trips.relief.stairs_fall_per_m[1] = 0.5;
  int fell = 0;
  for (unsigned seed = 0; seed < 40; ++seed) {
    World w(compile_world_model(spec), spec);
    w.reset(SE2{}, 0.0, 0.0);
    ReducedOrderModel lo(trips);
    lo.set_ground(&stairs);
    lo.reset(w);
    std::mt19937 rng(seed);
    for (int k = 0; k < 400 && !lo.fallen(); ++k) {
      if (k % 5 == 0) lo.set_command({Twist2{0.0, 0.5, 0.0}, Twist2{0.0, 0.5, 0.0}}, rng);
      lo.pre_physics_step(w, cfg.sim.dt);
      w.step();
    }
    fell += lo.fallen() ? 1 : 0;
  }
  // Two bases at a hazard of 0.5 per commanded metre each over at most 2 m: P(fall) = 1 - exp(-2) = 0.86 per
  // episode (a little less: the lag's first steps command less).
  EXPECT_GT(fell, 26);
  EXPECT_LT(fell, 40);
}

TEST(GovernCommand, ClipsToTheGroundsEnvelopeAndPassesFlatGround) {
  ReliefGovernor cfg;
  cfg.enabled = true;
  const double slope[3] = {0.8, 0.4, 0.6}, stairs[3] = {0.5, 0.1, 0.2};
  std::copy(slope, slope + 3, cfg.slope_command_max);
  std::copy(stairs, stairs + 3, cfg.stairs_command_max);
  GroundUnderBase g;
  const auto govern = [&](const Twist2& c, const GroundUnderBase& on) {
    return govern_command(c, governor_envelope(on, cfg));
  };
  const Twist2 cmd{-0.9, 0.3, -0.7};
  const Twist2 flat = govern(cmd, g);
  EXPECT_EQ(flat.vx, -0.9);
  EXPECT_EQ(flat.vy, 0.3);
  EXPECT_EQ(flat.wz, -0.7);
  g.kind = GroundKind::kSlope;
  const Twist2 on_slope = govern(cmd, g);
  EXPECT_EQ(on_slope.vx, -0.8);
  EXPECT_EQ(on_slope.vy, 0.3) << "inside the envelope: unchanged";
  EXPECT_EQ(on_slope.wz, -0.6);
  g.kind = GroundKind::kStairs;
  const Twist2 on_stairs = govern(cmd, g);
  EXPECT_EQ(on_stairs.vx, -0.5);
  EXPECT_EQ(on_stairs.vy, 0.1);
  EXPECT_EQ(on_stairs.wz, -0.2);
}

TEST(StairsAlignRate, TurnsTheBaseHeadOnUpOrDownWhicheverIsNearer) {
  ReliefGovernor cfg;
  cfg.align_gain = 2.0;
  GroundUnderBase g;
  g.kind = GroundKind::kStairs;
  g.uphill = {0.0, 1.0};  // uphill along world +y
  EXPECT_NEAR(stairs_align_rate(g, M_PI_2, cfg), 0.0, 1e-12) << "facing uphill";
  EXPECT_NEAR(stairs_align_rate(g, -M_PI_2, cfg), 0.0, 1e-12) << "facing downhill: head-on too";
  EXPECT_NEAR(stairs_align_rate(g, M_PI_4, cfg), 2.0 * M_PI_4, 1e-12) << "45 deg right of uphill: turn left";
  EXPECT_NEAR(stairs_align_rate(g, M_PI_2 + 0.3, cfg), -0.6, 1e-12);
  EXPECT_NEAR(stairs_align_rate(g, -M_PI_2 - 0.2, cfg), 0.4, 1e-12) << "0.2 rad past downhill, across the wrap";
  EXPECT_NEAR(stairs_align_rate(g, 0.1, cfg), 2.0 * (M_PI_2 - 0.1), 1e-12) << "nearer uphill than downhill";
  EXPECT_NEAR(stairs_align_rate(g, -0.1, cfg), 2.0 * (-M_PI_2 + 0.1), 1e-12) << "nearer downhill";
}

TEST(ReducedOrderModel, TheGovernorClipsCommandsOnStairsWithoutTheReliefModel) {
  Config cfg = testing::paper_config();
  cfg.locomotion.cmd_noise_lin = cfg.locomotion.cmd_noise_ang = 0.0;
  cfg.locomotion.relief = relief_limits();
  cfg.locomotion.relief.enabled = false;  // the governor reads the ground on its own
  cfg.locomotion.governor.enabled = true;
  const double stairs_max[3] = {0.4, 0.1, 0.2};
  std::copy(stairs_max, stairs_max + 3, cfg.locomotion.governor.stairs_command_max);
  const WorldSpec spec = testing::world_spec(cfg);
  HeightGrid stairs(Rect{-6.0, -6.0, 6.0, 6.0}, 0.1);
  rasterize_relief(stairs_slabs({0.0, -5.0, M_PI_2, 12.0, 0.3, 0.12, 0.0, 30}), stairs);
  // The bases face +x on stairs climbing along +y and are sent 0.5 m/s along their own y: sideways, up the flight.
  const auto speed_after = [&](const LocomotionConfig& lc, const HeightGrid* ground) {
    World w(compile_world_model(spec), spec);
    w.reset(SE2{}, 0.0, 0.0);
    ReducedOrderModel lo(lc);
    lo.set_ground(ground);
    lo.reset(w);
    std::mt19937 rng(3);
    for (int k = 0; k < 200; ++k) {
      if (k % 5 == 0) lo.set_command({Twist2{0.0, 0.5, 0.0}, Twist2{0.0, 0.5, 0.0}}, rng);
      lo.pre_physics_step(w, cfg.sim.dt);
      w.step();
    }
    EXPECT_NEAR(lo.tracked_command(0).vy, ground != nullptr && lc.governor.enabled ? 0.1 : 0.5, 1e-9);
    return w.base_twist_in_world(0).linear().norm();
  };
  EXPECT_NEAR(speed_after(cfg.locomotion, &stairs), 0.1, 0.01) << "stairs_command_max[1]";
  EXPECT_NEAR(speed_after(cfg.locomotion, nullptr), 0.5, 0.01) << "no ground: nothing to govern";
  LocomotionConfig off = cfg.locomotion;
  off.governor.enabled = false;
  EXPECT_NEAR(speed_after(off, &stairs), 0.5, 0.01) << "disabled";
}

TEST(ReducedOrderModel, ACoupledGovernorGivesBothBasesTheTighterEnvelope) {
  Config cfg = testing::paper_config();
  cfg.locomotion.cmd_noise_lin = cfg.locomotion.cmd_noise_ang = 0.0;
  cfg.locomotion.relief = relief_limits();
  cfg.locomotion.governor.enabled = true;
  const double stairs_max[3] = {0.3, 0.1, 0.2};
  std::copy(stairs_max, stairs_max + 3, cfg.locomotion.governor.stairs_command_max);
  const WorldSpec spec = testing::world_spec(cfg);
  // Stairs climbing along +x from x = 0: of two bases 2 m apart along x, one stands on them, one on the floor.
  HeightGrid stairs(Rect{-6.0, -6.0, 6.0, 6.0}, 0.1);
  rasterize_relief(stairs_slabs({-0.2, 0.0, 0.0, 12.0, 0.3, 0.12, 0.0, 20}), stairs);
  const auto tracked_vx = [&](bool coupled) {
    LocomotionConfig lc = cfg.locomotion;
    lc.governor.coupled = coupled;
    World w(compile_world_model(spec), spec);
    w.reset(SE2{0.0, 0.0, M_PI_2}, 0.0, 0.0);  // the bar along world x
    EXPECT_EQ(ground_under_base(stairs, w.base_pose(0), lc.relief).kind == GroundKind::kStairs,
              ground_under_base(stairs, w.base_pose(1), lc.relief).kind == GroundKind::kFlat);
    ReducedOrderModel lo(lc);
    lo.set_ground(&stairs);
    lo.reset(w);
    std::mt19937 rng(3);
    lo.set_command({Twist2{0.5, 0.0, 0.0}, Twist2{0.5, 0.0, 0.0}}, rng);
    for (int k = 0; k < 200; ++k) lo.pre_physics_step(w, cfg.sim.dt);
    return std::array<double, 2>{lo.tracked_command(0).vx, lo.tracked_command(1).vx};
  };
  const std::array<double, 2> apart = tracked_vx(false), coupled = tracked_vx(true);
  EXPECT_NEAR(std::min(apart[0], apart[1]), 0.3, 1e-6) << "the base on the stairs";
  EXPECT_NEAR(std::max(apart[0], apart[1]), 0.5, 1e-6) << "the base on the floor";
  EXPECT_NEAR(coupled[0], 0.3, 1e-6);
  EXPECT_NEAR(coupled[1], 0.3, 1e-6);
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

TEST_F(FullBodyModelTest, TheGovernorClipsWhatReachesTheLocomotionPolicyOnStairs) {
  Config cfg = testing::full_body_config("unused");
  cfg.locomotion.governor.enabled = true;
  const double stairs_max[3] = {0.2, 0.1, 0.15};
  std::copy(stairs_max, stairs_max + 3, cfg.locomotion.governor.stairs_command_max);
  const WorldSpec spec = testing::world_spec(cfg);
  HeightGrid stairs(Rect{-6.0, -6.0, 6.0, 6.0}, 0.1);
  rasterize_relief(stairs_slabs({-5.0, 0.0, 0.0, 12.0, 0.3, 0.12, 0.0, 30}), stairs);
  World w(compile_world_model(spec), spec);
  FullBodyModel lo(spec, cfg.gait, std::make_shared<const MlpPolicy>(testing::zero_locomotion_policy()));
  lo.set_ground(&stairs);
  lo.reset(w);
  std::mt19937 rng(1);
  lo.set_command({Twist2{0.6, -0.5, 0.5}, Twist2{0.1, 0.05, -0.1}}, rng);
  for (int k = 0; k < 1200; ++k) lo.pre_physics_step(w, cfg.sim.dt);  // the filter settles (no physics needed)
  EXPECT_NEAR(lo.tracked_command(0).vx, 0.2, 1e-6);
  EXPECT_NEAR(lo.tracked_command(0).vy, -0.1, 1e-6);
  EXPECT_NEAR(lo.tracked_command(0).wz, 0.15, 1e-6);
  EXPECT_NEAR(lo.tracked_command(1).vx, 0.1, 1e-6) << "inside the envelope: unchanged";
  EXPECT_NEAR(lo.tracked_command(1).wz, -0.1, 1e-6);
  EXPECT_NEAR(lo.gait(0).command().vy, -0.1, 1e-6) << "the policy is sent the governed command";
  // With align_gain the high level's w_z gives way to the turn toward the flight: on stairs climbing along +y, a
  // base facing +x turns left, at the envelope's 0.15 rad/s; on this flight (along +x) it is aligned and holds.
  Config aligned = cfg;
  aligned.locomotion.governor.align_gain = 1.0;
  const WorldSpec aligned_spec = testing::world_spec(aligned);
  HeightGrid across(Rect{-6.0, -6.0, 6.0, 6.0}, 0.1);
  rasterize_relief(stairs_slabs({0.0, -5.0, M_PI_2, 12.0, 0.3, 0.12, 0.0, 30}), across);
  const auto settled_wz = [&](const HeightGrid& ground) {
    FullBodyModel m(aligned_spec, aligned.gait, std::make_shared<const MlpPolicy>(testing::zero_locomotion_policy()));
    m.set_ground(&ground);
    m.reset(w);
    m.set_command({Twist2{0.0, 0.0, -0.1}, Twist2{}}, rng);
    for (int k = 0; k < 1200; ++k) m.pre_physics_step(w, cfg.sim.dt);
    return m.tracked_command(0).wz;
  };
  ASSERT_NEAR(w.base_pose(0).yaw, 0.0, 1e-6) << "the reset pose faces +x";
  EXPECT_NEAR(settled_wz(across), 0.15, 1e-6);
  EXPECT_NEAR(settled_wz(stairs), 0.0, 1e-6);
  lo.set_ground(nullptr);
  lo.set_command({Twist2{0.6, -0.5, 0.5}, Twist2{}}, rng);
  for (int k = 0; k < 1200; ++k) lo.pre_physics_step(w, cfg.sim.dt);
  EXPECT_NEAR(lo.tracked_command(0).vx, 0.6, 1e-6) << "no ground: flat";
}

TEST_F(FullBodyModelTest, PoliciesForAnotherLayoutAreRefused) {
  MlpPolicy p = testing::zero_locomotion_policy();
  p.layout_id = "carry-v1:obs313:act6";
  p.save(file("other.mlp"));
  EXPECT_THROW(load_locomotion_policy(file("other.mlp"), HeightScanConfig{}), UserError);
  EXPECT_THROW(load_locomotion_policy(file("missing.mlp"), HeightScanConfig{}), UserError);
  Config cfg = testing::full_body_config(file("missing.mlp"));
  EXPECT_THROW(make_locomotion_model(testing::world_spec(cfg), cfg.gait), UserError);
}

TEST_F(FullBodyModelTest, APolicyRunsOnlyWithTheHeightScanItWasTrainedWith) {
  Config cfg = testing::full_body_config(file("blind.mlp"));
  testing::zero_locomotion_policy().save(file("blind.mlp"));
  HeightScanConfig scan = cfg.quadruped.height_scan;
  scan.enabled = true;
  MlpPolicy seeing = testing::zero_locomotion_policy();
  const int n = LocomotionLayout::obs_dim(scan);
  seeing.weights[0] = Eigen::MatrixXf::Zero(LocomotionLayout::kActionDim, n);
  seeing.obs_mean = Eigen::VectorXf::Zero(n);
  seeing.obs_denom = Eigen::VectorXf::Ones(n);
  seeing.layout_id = LocomotionLayout::id(scan);
  seeing.save(file("seeing.mlp"));
  // Each policy under the other's config is refused, naming the config's key.
  try {
    load_locomotion_policy(file("seeing.mlp"), cfg.quadruped.height_scan);
    ADD_FAILURE() << "a seeing policy ran blind";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("height_scan"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_locomotion_policy(file("blind.mlp"), scan), UserError);
  // Under its own, the full-body model feeds it the scan. One point 1.5 m ahead of each base, over a 10 cm slab
  // ahead of robot 0: a policy whose LF frequency offset is that reading steps slower by about tanh(0.5) there.
  scan.x[0] = scan.x[1] = 1.5;
  scan.y[0] = scan.y[1] = 0.0;
  scan.nx = scan.ny = 1;
  cfg.quadruped.height_scan = scan;
  seeing.weights[0] = Eigen::MatrixXf::Zero(LocomotionLayout::kActionDim, LocomotionLayout::kObsDim + 1);
  seeing.weights[0](LocomotionLayout::kFrequency, LocomotionLayout::kScan) = 1.0f;
  seeing.obs_mean = Eigen::VectorXf::Zero(LocomotionLayout::kObsDim + 1);
  seeing.obs_denom = Eigen::VectorXf::Ones(LocomotionLayout::kObsDim + 1);
  seeing.layout_id = LocomotionLayout::id(scan);
  WorldSpec spec = testing::world_spec(cfg);
  {
    World flat(compile_world_model(spec), spec);
    const mjtNum* p0 = flat.data()->xpos + 3 * flat.robot(0).base_body;
    const double yaw = read_robot_state(flat.model(), flat.data(), flat.robot(0)).yaw;
    Slab ahead;
    ahead.centre = {p0[0] + 1.5 * std::cos(yaw), p0[1] + 1.5 * std::sin(yaw), 0.05};
    ahead.half = {0.2, 0.2, 0.05};
    spec.relief = {ahead};
  }
  World w(compile_world_model(spec), spec);
  FullBodyModel lo(spec, cfg.gait, std::make_shared<const MlpPolicy>(seeing));
  lo.reset(w);
  std::mt19937 rng(1);
  lo.set_command({Twist2{}, Twist2{}}, rng);
  lo.pre_physics_step(w, cfg.sim.dt);
  const double base_z = w.data()->xpos[3 * w.robot(0).base_body + 2];
  const double reading = scan.scale * (base_z - cfg.quadruped.stand_height - 0.1);
  EXPECT_LT(reading, -0.3);
  // The frozen actor's output is squashed (tanh) into the action range.
  EXPECT_NEAR(lo.gait(0).frequencies()[kLF], cfg.gait.frequency + cfg.gait.frequency_scale * std::tanh(reading), 1e-4);
  const double base_z1 = w.data()->xpos[3 * w.robot(1).base_body + 2];
  const double reading1 = scan.scale * (base_z1 - cfg.quadruped.stand_height);
  EXPECT_NEAR(lo.gait(1).frequencies()[kLF], cfg.gait.frequency + cfg.gait.frequency_scale * std::tanh(reading1), 1e-4)
      << "robot 1 has flat ground ahead";
}

}  // namespace
}  // namespace tandem
