#include "sim/quadruped.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/quadruped.h"
#include "sim/world.h"
#include "support/test_config.h"
#include "terrain/relief.h"

namespace tandem {
namespace {

constexpr double kPi = 3.141592653589793;

TEST(LegKinematics, ForwardKinematicsAgainstHandValues) {
  const QuadrupedConfig q = testing::paper_config().quadruped;
  // Straight leg: the foot hangs thigh + shank below the HFE, hip_offset outboard.
  Eigen::Vector3d p = leg_forward_kinematics(q, kLF, {0.0, 0.0, 0.0});
  EXPECT_NEAR(p.x(), 0.0, 1e-12);
  EXPECT_NEAR(p.y(), q.hip_offset, 1e-12);
  EXPECT_NEAR(p.z(), -(q.thigh_length + q.shank_length), 1e-12);
  // Thigh back by 90 deg, knee straight: the leg points to -x; right legs sit at -hip_offset.
  p = leg_forward_kinematics(q, kRH, {0.0, kPi / 2, 0.0});
  EXPECT_NEAR(p.x(), -(q.thigh_length + q.shank_length), 1e-12);
  EXPECT_NEAR(p.y(), -q.hip_offset, 1e-12);
  EXPECT_NEAR(p.z(), 0.0, 1e-12);
  // HAA by 90 deg turns the hanging leg to +y (about base x): (0, y, z) -> (0, -z, y).
  p = leg_forward_kinematics(q, kLF, {kPi / 2, 0.0, 0.0});
  EXPECT_NEAR(p.y(), q.thigh_length + q.shank_length, 1e-12);
  EXPECT_NEAR(p.z(), q.hip_offset, 1e-12);
}

TEST(LegKinematics, InverseKinematicsInvertsForwardKinematics) {
  const QuadrupedConfig q = testing::paper_config().quadruped;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (const Eigen::Vector3d target :
         {Eigen::Vector3d(0.1, 0.05, -0.45), Eigen::Vector3d(-0.15, 0.0, -0.4), Eigen::Vector3d(0.0, -0.1, -0.5)}) {
      std::array<double, 3> ang{};
      ASSERT_TRUE(leg_inverse_kinematics(q, leg, target, ang));
      EXPECT_LT(ang[2], 0.0) << "the knee bends backward";
      EXPECT_LT((leg_forward_kinematics(q, leg, ang) - target).norm(), 1e-9) << leg_name(leg);
    }
  std::array<double, 3> ang{};
  EXPECT_FALSE(leg_inverse_kinematics(q, kLF, {0.0, 0.0, -2.0}, ang)) << "out of reach is reported";
}

TEST(SwingHeight, CubicCurveAgainstHandValues) {
  const double h = 0.08;
  EXPECT_DOUBLE_EQ(swing_height(0.0, h), 0.0);
  EXPECT_DOUBLE_EQ(swing_height(0.5 * kPi, h), 0.0);  // stance
  // t = 2 (phi - pi) / pi: t = 0.5 -> h (-2/8 + 3/4) = 0.5 h; t = 1 -> h; t = 1.5 -> h (6.75 - 20.25 + 18 - 4) = 0.5 h.
  EXPECT_NEAR(swing_height(1.25 * kPi, h), 0.5 * h, 1e-12);
  EXPECT_NEAR(swing_height(1.5 * kPi, h), h, 1e-12);
  EXPECT_NEAR(swing_height(1.75 * kPi, h), 0.5 * h, 1e-12);
  EXPECT_NEAR(swing_height(2.0 * kPi - 1e-9, h), 0.0, 1e-6);
  // t = 0.25: h (-2/64 + 3/16) = 0.15625 h.
  EXPECT_NEAR(swing_height(1.125 * kPi, h), 0.15625 * h, 1e-12);
}

TEST(GaitController, TrotPhasesAdvanceAtTheStrideFrequency) {
  const Config cfg = testing::paper_config();
  GaitController g(cfg.quadruped, cfg.gait);
  // Trot: diagonal pairs LF/RH and RF/LH share a phase, half a cycle apart.
  EXPECT_DOUBLE_EQ(g.phases()[kLF], 0.0);
  EXPECT_DOUBLE_EQ(g.phases()[kRH], 0.0);
  EXPECT_NEAR(g.phases()[kRF], kPi, 1e-12);
  EXPECT_NEAR(g.phases()[kLH], kPi, 1e-12);
  // 0.1 s at f_0: 0.1 f_0 of a cycle (0.25 at 2.5 Hz).
  for (int k = 0; k < 20; ++k) g.advance(0.005, RobotState{});
  const double cycle = 0.1 * cfg.gait.frequency;
  EXPECT_NEAR(g.phases()[kLF], 2 * kPi * cycle, 1e-9);
  EXPECT_NEAR(g.phases()[kRF], kPi + 2 * kPi * cycle, 1e-9);
  // Policy frequency offsets: +1 -> f0 + frequency_scale, -1 -> f0 - scale (not below zero).
  float a[LocomotionLayout::kActionDim] = {};
  a[LocomotionLayout::kFrequency + kLF] = 1.0f;
  a[LocomotionLayout::kFrequency + kRF] = -1.0f;
  a[LocomotionLayout::kFrequency + kLH] = -5.0f;  // clamped to -1
  g.apply_action(a);
  EXPECT_NEAR(g.frequencies()[kLF], cfg.gait.frequency + cfg.gait.frequency_scale, 1e-6);
  EXPECT_NEAR(g.frequencies()[kRF], std::max(0.0, cfg.gait.frequency - cfg.gait.frequency_scale), 1e-6);
  EXPECT_NEAR(g.frequencies()[kLH], g.frequencies()[kRF], 1e-9);
}

/// A 10 cm block from x = `riser` to riser + 1 m, 4 m wide, on the floor.
std::vector<Slab> block_from(double riser) {
  Slab b;
  b.centre = {riser + 0.5, 0.0, 0.05};
  b.half = {0.5, 2.0, 0.05};
  return {b};
}

TEST(GaitController, TerrainFollowingAimsEachFootAtItsGroundAboveTheHipsGround) {
  Config cfg = testing::paper_config();
  const std::vector<Slab> block = block_from(0.2);  // under the front hips (x = 0.3), not the hind ones (-0.3)
  for (const bool on : {false, true}) {
    cfg.gait.terrain_following = on;
    GaitController g(cfg.quadruped, cfg.gait);
    g.set_relief(&block);
    g.advance(0.005, RobotState{});
    // The hips' ground: (2 x 0.1 + 2 x 0) / 4 = 0.05; the front feet stand on the block, the hind on the floor.
    const double front = on ? 0.05 : 0.0;
    EXPECT_NEAR(g.reference_ground(), on ? 0.05 : 0.0, 1e-12);
    EXPECT_NEAR(g.terrain_offsets()[kLF], front, 1e-12);
    EXPECT_NEAR(g.terrain_offsets()[kRF], front, 1e-12);
    EXPECT_NEAR(g.terrain_offsets()[kLH], -front, 1e-12);
    EXPECT_NEAR(g.terrain_offsets()[kRH], -front, 1e-12);
    // LF is in stance (phase 0.08 rad): its target is the nominal foot raised by its offset.
    EXPECT_NEAR(g.foot_target(kLF, g.phases()[kLF]).z(), nominal_foot(cfg.quadruped, kLF).z() + front, 1e-12);
  }
  cfg.gait.terrain_following = true;
  GaitController flat(cfg.quadruped, cfg.gait);
  flat.advance(0.005, RobotState{});
  for (int k = 0; k < kNumLegs; ++k) EXPECT_EQ(flat.terrain_offsets()[k], 0.0) << "no relief, leg " << k;
}

TEST(GaitController, ASwingClearsTheHighestGroundOnItsPathAndAimsAtItsLanding) {
  Config cfg = testing::paper_config();
  cfg.gait.terrain_following = true;
  RobotState s;
  s.v_base_in_base.x() = 0.5;  // on command: no placement feedback
  // LF at 0.5 m/s (2.5 Hz: a 0.2 s stance and swing): step 0.1 m, so the TG lifts off at x = 0.30 - 0.05 = 0.25
  // and lands at 0.30 + 0.05 + 0.2 x 0.5 = 0.45; the path with the foot's radius runs from 0.22 to 0.48.
  struct Case {
    double riser, land, path_max;
  };
  for (const Case c : {Case{0.40, 0.1, 0.1}, Case{0.46, 0.0, 0.1}, Case{0.50, 0.0, 0.0}}) {
    const std::vector<Slab> block = block_from(c.riser);
    GaitController g(cfg.quadruped, cfg.gait);
    g.set_relief(&block);
    g.set_command({0.5, 0.0, 0.0});
    const GaitController::SwingGround ground = g.swing_ground(kLF, s);
    EXPECT_NEAR(ground.land, c.land, 1e-12) << "riser at " << c.riser;
    EXPECT_NEAR(ground.path_max, c.path_max, 1e-12) << "riser at " << c.riser;
    // Through LF's lift-off (phase pi after 0.2 s) the apex latches: swing_height plus the path's ground above
    // both ends (the foothold it left, on the floor, and its landing).
    for (int k = 0; k < 41; ++k) g.advance(0.005, s);
    ASSERT_GE(g.phases()[kLF], kPi);
    EXPECT_NEAR(g.swing_apex()[kLF], cfg.gait.swing_height + c.path_max - c.land, 1e-12) << "riser at " << c.riser;
  }
}

TEST(GaitController, StanceFootSweepsBackAtTheCommandedVelocity) {
  const Config cfg = testing::paper_config();
  GaitController g(cfg.quadruped, cfg.gait);
  g.set_command({0.6, 0.0, 0.0});
  const double t_stance = 0.5 / cfg.gait.frequency;
  const double step = cfg.gait.step_gain * 0.6 * t_stance;
  // Touch-down half a step ahead, lift-off half a step behind, on the ground throughout.
  const Eigen::Vector3d nominal = nominal_foot(cfg.quadruped, kLF);
  EXPECT_NEAR(g.foot_target(kLF, 0.0).x() - nominal.x(), 0.5 * step, 1e-12);
  EXPECT_NEAR(g.foot_target(kLF, 0.5 * kPi).x() - nominal.x(), 0.0, 1e-12);
  EXPECT_NEAR(g.foot_target(kLF, kPi - 1e-12).x() - nominal.x(), -0.5 * step, 1e-9);
  EXPECT_NEAR(g.foot_target(kLF, 0.5 * kPi).z(), nominal.z(), 1e-12);
  // Mid-swing: back over the nominal point at the apex.
  EXPECT_NEAR(g.foot_target(kLF, 1.5 * kPi).x() - nominal.x(), 0.0, 1e-12);
  EXPECT_NEAR(g.foot_target(kLF, 1.5 * kPi).z() - nominal.z(), cfg.gait.swing_height, 1e-12);
  // A yaw command moves the left front foot (ahead and left of the centre) toward -x... and +y: w x r.
  g.set_command({0.0, 0.0, 1.0});
  const double ny = cfg.quadruped.hip_y + cfg.quadruped.hip_offset;
  EXPECT_NEAR(g.foot_target(kLF, 0.0).x() - nominal.x(), 0.5 * t_stance * (-ny), 1e-12);
  EXPECT_NEAR(g.foot_target(kLF, 0.0).y() - nominal.y(), 0.5 * t_stance * cfg.quadruped.hip_x, 1e-12);
}

/// A locomotion-task world with its robot at the nominal stance.
struct Standing {
  Config cfg = testing::paper_config();
  std::shared_ptr<const mjModel> model =
      compile_mjcf_model(locomotion_task_mjcf(cfg.quadruped, cfg.system, cfg.locomotion_task.physics_dt, 0.0));
  mjData* d = mj_makeData(model.get());
  RobotIndex robot = RobotIndex::find(model.get(), "r1_", "base1");
  GaitController gait{cfg.quadruped, cfg.gait};
  Standing() {
    place_robot(d, robot, 0.0, 0.0, cfg.quadruped.stand_height, 0.3, gait.nominal());
    mj_forward(model.get(), d);
  }
  ~Standing() { mj_deleteData(d); }
  /// `seconds` of PD on the nominal joint angles (no gait).
  void hold(double seconds) {
    std::array<double, kNumJoints> tau{};
    const int n = static_cast<int>(std::lround(seconds / model->opt.timestep));
    for (int k = 0; k < n; ++k) {
      RobotState s = read_robot_state(model.get(), d, robot);
      for (int j = 0; j < kNumJoints; ++j)
        tau[j] = std::clamp(cfg.quadruped.kp * (gait.nominal()[j] - s.q[j]) - cfg.quadruped.kd * s.qd[j],
                            -cfg.quadruped.torque_limit, cfg.quadruped.torque_limit);
      for (int j = 0; j < kNumJoints; ++j) d->ctrl[robot.actuator[j]] = tau[j];
      mj_step(model.get(), d);
    }
  }
};

TEST(HeightScan, ReadsTheGroundAroundTheBaseInItsHeadingFrame) {
  HeightScanConfig scan = testing::paper_config().quadruped.height_scan;
  scan.enabled = true;
  scan.x[0] = -0.45, scan.x[1] = 0.75, scan.nx = 9;  // lines every 0.15 m
  scan.y[0] = -0.3, scan.y[1] = 0.3, scan.ny = 5;    // columns every 0.15 m
  scan.clip = 1.0, scan.scale = 5.0;
  const double stand = 0.56;
  std::vector<float> out(45);
  // A base at world (x, y, z) heading yaw, as read_robot_state gives it.
  auto at = [](double x, double y, double z, double yaw) {
    RobotState st;
    st.xy = {x, y};
    st.height = z;
    st.yaw = yaw;
    return st;
  };
  // Flat ground, the base 2 cm above its stand height: every reading 5 x 0.02.
  height_scan(scan, stand, at(3.0, -1.0, stand + 0.02, 0.7), {}, out.data());
  for (float v : out) EXPECT_NEAR(v, 0.1, 1e-6);
  // A 12 cm step whose edge lies at world x = 0.2: heading +x, the lines at x = 0.3 .. 0.75 (5 to 8) read -0.6.
  Slab step;
  step.centre = {1.2, 0.0, 0.06};
  step.half = {1.0, 2.0, 0.06};
  const std::vector<Slab> relief{step};
  height_scan(scan, stand, at(0.0, 0.0, stand, 0.0), relief, out.data());
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 5; ++j) EXPECT_NEAR(out[5 * i + j], i >= 5 ? -0.6 : 0.0, 1e-6) << i << "," << j;
  // Heading +y: a point (x, y) of the scan lies at world (-y, x), so only the column y = -0.3 (world x = 0.3) is on it.
  height_scan(scan, stand, at(0.0, 0.0, stand, kPi / 2), relief, out.data());
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 5; ++j) EXPECT_NEAR(out[5 * i + j], j == 0 ? -0.6 : 0.0, 1e-6) << i << "," << j;
  // Clipped at +-clip before the scale.
  height_scan(scan, stand, at(0.0, 0.0, stand + 3.0, 0.0), {}, out.data());
  for (float v : out) EXPECT_NEAR(v, 5.0, 1e-6);
  // One line and one column sit at x[0], y[0].
  scan.nx = scan.ny = 1;
  height_scan(scan, stand, at(-0.1, 0.0, stand, 0.0), relief, out.data());  // (0.65, -0.3): on the step
  EXPECT_NEAR(out[0], 0.0, 1e-6);
  scan.x[0] = 0.45;
  height_scan(scan, stand, at(-0.1, 0.0, stand, 0.0), relief, out.data());  // world x = 0.35: on it
  EXPECT_NEAR(out[0], -0.6, 1e-6);
}

TEST(HeightScan, TheLayoutNamesTheScanItReads) {
  HeightScanConfig scan = testing::paper_config().quadruped.height_scan;
  scan.enabled = false;
  EXPECT_EQ(LocomotionLayout::id(scan), LocomotionLayout::id());
  EXPECT_EQ(LocomotionLayout::obs_dim(scan), LocomotionLayout::kObsDim);
  scan.enabled = true;
  EXPECT_EQ(LocomotionLayout::obs_dim(scan), LocomotionLayout::kObsDim + scan.nx * scan.ny);
  const std::string on = LocomotionLayout::id(scan);
  EXPECT_NE(on.find(fmt::format("scan{}x{}", scan.nx, scan.ny)), std::string::npos) << on;
  scan.y[1] += 0.1;  // another grid of the same size is another layout
  EXPECT_NE(LocomotionLayout::id(scan), on);
}

TEST(Quadruped, ModelCompilesWithTheStatedMass) {
  Standing s;
  double mass = 0.0;
  for (int b = 0; b < s.model->nbody; ++b) mass += s.model->body_mass[b];
  // 30 torso + 1 mount + 4 x (2.0 + 1.6 + 0.5): 47.4 kg, ANYmal-class.
  EXPECT_NEAR(mass, 47.4, 1e-6);
  EXPECT_EQ(s.model->nu, kNumJoints);
  EXPECT_EQ(s.model->nv, 6 + kNumJoints);
}

TEST(Quadruped, TheShankCapsuleHasItsRadiusAndMeetsTheFootSphere) {
  for (const double r : {0.03, 0.018}) {
    Config cfg = testing::paper_config();
    cfg.quadruped.shank_radius = r;
    const auto model =
        compile_mjcf_model(locomotion_task_mjcf(cfg.quadruped, cfg.system, cfg.locomotion_task.physics_dt, 0.0));
    const int shank = mj_name2id(model.get(), mjOBJ_GEOM, "r1_LF_shank");
    const int foot = mj_name2id(model.get(), mjOBJ_GEOM, "r1_LF_foot");
    ASSERT_GE(shank, 0);
    ASSERT_GE(foot, 0);
    EXPECT_NEAR(model->geom_size[3 * shank], r, 1e-12);
    EXPECT_NEAR(model->geom_size[3 * foot], cfg.quadruped.foot_radius, 1e-12);
    // Along the shank (its body's z): the capsule's lowest point (centre - half length - radius) is the foot
    // sphere's top (its centre at -shank_length, plus foot_radius): 0.30 m below the knee for either radius.
    const double capsule_bottom = model->geom_pos[3 * shank + 2] - model->geom_size[3 * shank + 1] - r;
    const double foot_top = model->geom_pos[3 * foot + 2] + cfg.quadruped.foot_radius;
    EXPECT_NEAR(capsule_bottom, foot_top, 1e-9) << "radius " << r;
    EXPECT_NEAR(foot_top, -0.30, 1e-9);
  }
}

TEST(Quadruped, StandsStillUnderPdAtTheNominalPose) {
  Standing s;
  s.hold(3.0);
  const RobotState st = read_robot_state(s.model.get(), s.d, s.robot);
  // Settles a few cm below the nominal height under its weight (PD sag), level, at rest where it stood (up to
  // the creep of MuJoCo's soft contacts under the legs' shear: ~1 cm/s).
  EXPECT_NEAR(st.height, s.cfg.quadruped.stand_height, 0.05);
  EXPECT_GT(-st.gravity_in_base.z(), std::cos(0.02));
  EXPECT_LT(st.v_base_in_base.norm(), 0.03);
  EXPECT_LT(std::hypot(s.d->qpos[s.robot.free_qpos], s.d->qpos[s.robot.free_qpos + 1]), 0.1);
  EXPECT_NEAR(st.yaw, 0.3, 0.01);
  EXPECT_DOUBLE_EQ(st.xy.x(), s.d->xpos[3 * s.robot.base_body]);  // the base origin in the world
  EXPECT_DOUBLE_EQ(st.xy.y(), s.d->xpos[3 * s.robot.base_body + 1]);
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

TEST(RobotState, VelocitiesAreThoseOfTheBaseFrameNotTheInertialFrame) {
  const Config cfg = testing::paper_config();
  const auto model = compile_mjcf_model(locomotion_task_mjcf(cfg.quadruped, cfg.system, 0.005, 2.5));
  mjData* d = mj_makeData(model.get());
  const RobotIndex robot = RobotIndex::find(model.get(), "r1_", "base1");
  place_robot(d, robot, 0.0, 0.0, 1.0, 0.7, nominal_joint_angles(cfg.quadruped));
  // Free-joint velocity: linear (world frame, body origin) and angular (body frame).
  double* v = d->qvel + robot.free_dof;
  v[0] = 0.3;
  v[1] = -0.2;
  v[2] = 0.1;
  v[3] = 0.0;
  v[4] = 0.0;
  v[5] = 0.5;
  mj_forward(model.get(), d);
  const RobotState s = read_robot_state(model.get(), d, robot);
  // Base frame = world yawed by 0.7: v_base = R_z(-0.7) v_world.
  const double c = std::cos(0.7), sn = std::sin(0.7);
  EXPECT_NEAR(s.v_base_in_base.x(), c * 0.3 + sn * -0.2, 1e-9);
  EXPECT_NEAR(s.v_base_in_base.y(), -sn * 0.3 + c * -0.2, 1e-9);
  EXPECT_NEAR(s.v_base_in_base.z(), 0.1, 1e-9);
  EXPECT_NEAR(s.w_base_in_base.z(), 0.5, 1e-9);
  EXPECT_NEAR(s.yaw, 0.7, 1e-9);
  EXPECT_NEAR(s.gravity_in_base.z(), -1.0, 1e-12);
  mj_deleteData(d);
}

}  // namespace
}  // namespace tandem
