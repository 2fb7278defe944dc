#include "sim/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/test_config.h"
#include "support/test_world.h"

namespace tandem {
namespace {

WorldSpec paper_spec() { return testing::world_spec(testing::paper_config()); }

TEST(WorldMjcf, CompilesWithThePaperDimensions) {
  const WorldSpec spec = paper_spec();
  const auto m = compile_world_model(spec);
  EXPECT_EQ(m->nq, 7);  // base 1 (x, y, yaw) + bar yaw + base 2 (x, y, yaw)
  EXPECT_EQ(m->nv, 7);
  EXPECT_EQ(m->nu, 6);
  EXPECT_EQ(m->neq, 1);
  EXPECT_EQ(m->nmocap, spec.box_slots);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.01);
  const std::string xml = build_world_mjcf(spec);
  EXPECT_NE(xml.find("fromto=\"0 0 0 0 2 0\""), std::string::npos) << "bar of length L";
}

TEST(WorldMjcf, ExportPlacesBoxesAndAStartKeyframe) {
  const std::vector<Box> boxes = {{3.0, 2.0, 1.5, 1.5, 1.0, 0.0}};
  const std::string xml = export_world_mjcf(paper_spec(), boxes, SE2{1.0, 2.0, 0.3});
  EXPECT_NE(xml.find("<key name=\"start\""), std::string::npos);
  EXPECT_NE(xml.find("pos=\"3 2 0.5\""), std::string::npos);
  EXPECT_NE(xml.find("size=\"0.75 0.75 0.5\""), std::string::npos);
}

TEST(World, ResetPlacesTheObjectFrameExactly) {
  const WorldSpec spec = paper_spec();
  World w(compile_world_model(spec), spec);
  const SE2 obj{1.5, -2.0, 0.7};
  w.reset(obj, 0.2, -0.3);
  const SE2 o = w.object_pose();
  EXPECT_NEAR(o.x, 1.5, 1e-12);
  EXPECT_NEAR(o.y, -2.0, 1e-12);
  EXPECT_NEAR(o.yaw, 0.7, 1e-12);
  // Base 1 at object (0, -L/2), base 2 at (0, +L/2), yawed by psi from the object.
  const Vec2 b1 = obj.inverse_transform(w.base_pose(0).position());
  const Vec2 b2 = obj.inverse_transform(w.base_pose(1).position());
  EXPECT_NEAR(b1.x(), 0.0, 1e-12);
  EXPECT_NEAR(b1.y(), -1.0, 1e-12);
  EXPECT_NEAR(b2.y(), 1.0, 1e-12);
  EXPECT_NEAR(wrap_angle(w.base_pose(0).yaw - obj.yaw), 0.2, 1e-12);
  EXPECT_NEAR(wrap_angle(w.base_pose(1).yaw - obj.yaw), -0.3, 1e-12);
  EXPECT_NEAR(w.base_height(0), spec.system.base_height, 1e-9);
  EXPECT_NEAR(w.base_tilt(0), 0.0, 1e-9);
}

TEST(World, ObjectTwistFollowsPaperEquations10And11) {
  const WorldSpec spec = paper_spec();
  World w(compile_world_model(spec), spec);
  w.reset(SE2{}, 0.0, 0.0);
  // Mounts at (0, -1) and (0, 1). Base velocities (0.5, 0) and (-0.3, 0): v_obj = (0.1, 0),
  // w_z = (v2 - v1) . (-r_y, r_x) / |r|^2 with r = (0, 2): (-0.8, 0) . (-2, 0) / 4 = 0.4.
  mjData* d = w.data();
  d->qvel[0] = 0.5;   // base1_x
  d->qvel[4] = -0.3;  // base2_x
  const Twist2 v = w.object_twist_in_world();
  EXPECT_NEAR(v.vx, 0.1, 1e-12);
  EXPECT_NEAR(v.vy, 0.0, 1e-12);
  EXPECT_NEAR(v.wz, 0.4, 1e-12);
}

TEST(World, VelocityActuatorsTrackATargetAndTheBarKeepsItsLength) {
  const WorldSpec spec = paper_spec();
  World w(compile_world_model(spec), spec);
  w.reset(SE2{}, 0.0, 0.0);
  for (int k = 0; k < 300; ++k) {
    w.set_base_velocity_target(0, {0.4, 0.0}, 0.0);
    w.set_base_velocity_target(1, {0.4, 0.0}, 0.0);
    w.step();
  }
  EXPECT_NEAR(w.base_twist_in_world(0).vx, 0.4, 0.01);
  EXPECT_NEAR(w.object_pose().x, 0.4 * 3.0, 0.1);
  EXPECT_NEAR((w.base_pose(1).position() - w.base_pose(0).position()).norm(), spec.system.L, 0.01);
  EXPECT_FALSE(w.diverged());
}

TEST(World, PullingApartLoadsTheBarJointButNotItsLength) {
  const WorldSpec spec = paper_spec();
  World w(compile_world_model(spec), spec);
  w.reset(SE2{}, 0.0, 0.0);
  for (int k = 0; k < 200; ++k) {
    w.set_base_velocity_target(0, {0.0, -0.8}, 0.0);
    w.set_base_velocity_target(1, {0.0, 0.8}, 0.0);
    w.step();
  }
  EXPECT_GT(w.bar_constraint_force(), 100.0);  // the force limits (300 N) push against each other
  EXPECT_NEAR((w.base_pose(1).position() - w.base_pose(0).position()).norm(), spec.system.L, 0.02);
}

TEST(World, ABoxStopsTheSystemAndReportsContact) {
  const WorldSpec spec = paper_spec();
  World w(compile_world_model(spec), spec);
  w.reset(SE2{}, 0.0, 0.0);
  // A wall 1.5 m ahead of both bases: the bases' front faces (x = 0.45) hit its face at x = 1.5.
  w.set_box(0, Box{2.0, 0.0, 1.0, 4.0, 1.0, 0.0});
  double max_force = 0.0;
  for (int k = 0; k < 400; ++k) {
    w.set_base_velocity_target(0, {0.5, 0.0}, 0.0);
    w.set_base_velocity_target(1, {0.5, 0.0}, 0.0);
    w.step();
    const World::ContactForces f = w.contact_forces_by_kind();
    max_force = std::max(max_force, f.total[kBase1]);
    EXPECT_DOUBLE_EQ(f.ground[kBase1], 0.0) << "a box is an obstacle, not the ground";
  }
  EXPECT_GT(max_force, 1.0);
  EXPECT_LT(w.base_pose(0).x, 1.5 - 0.45 + 0.02) << "no deep penetration";
  EXPECT_GT(w.base_pose(0).x, 1.5 - 0.45 - 0.05) << "it reached the wall";
  w.clear_box(0);
  for (int k = 0; k < 5; ++k) w.step();
  EXPECT_DOUBLE_EQ(w.contact_forces()[kBase1], 0.0);
}

TEST(World, DivergenceIsDetected) {
  const WorldSpec spec = paper_spec();
  World w(compile_world_model(spec), spec);
  w.reset(SE2{}, 0.0, 0.0);
  EXPECT_FALSE(w.diverged());
  w.data()->qvel[0] = std::nan("");
  EXPECT_TRUE(w.diverged());
  w.reset(SE2{}, 0.0, 0.0);
  EXPECT_FALSE(w.diverged());
}

}  // namespace
}  // namespace tandem

namespace tandem {
namespace {

WorldSpec full_body_spec() { return testing::world_spec(load_config(testing::repo_path("configs/full_body.yaml"))); }

/// Holds both robots' joints at the nominal stance with the PD controller for `seconds`.
void hold_stance(World& w, double seconds) {
  const QuadrupedConfig& q = w.spec().quadruped;
  const auto nominal = nominal_joint_angles(q);
  const int n = static_cast<int>(std::lround(seconds / w.model()->opt.timestep));
  for (int k = 0; k < n; ++k) {
    for (int i = 0; i < 2; ++i) {
      const RobotState s = read_robot_state(w.model(), w.data(), w.robot(i));
      for (int j = 0; j < kNumJoints; ++j)
        w.data()->ctrl[w.robot(i).actuator[j]] =
            std::clamp(q.kp * (nominal[j] - s.q[j]) - q.kd * s.qd[j], -q.torque_limit, q.torque_limit);
    }
    w.step();
  }
}

double joint_qpos(const World& w, const char* name) {
  return w.data()->qpos[w.model()->jnt_qposadr[mj_name2id(w.model(), mjOBJ_JOINT, name)]];
}

TEST(FullBodyWorld, CompilesTwoRobotsOnATreeWithoutEqualities) {
  const WorldSpec spec = full_body_spec();
  const auto m = compile_world_model(spec);
  // Robot 1's free joint (7) + 2 x 12 leg joints + mount 1 roll, pitch, bar yaw + mount 2 yaw, pitch, roll.
  EXPECT_EQ(m->nq, 7 + 24 + 6);
  EXPECT_EQ(m->nv, 6 + 24 + 6);
  EXPECT_EQ(m->nu, 24);
  EXPECT_EQ(m->neq, 0);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.005);
}

TEST(FullBodyWorld, ResetPlacesTheObjectFrameAndRelativeYaws) {
  const WorldSpec spec = full_body_spec();
  World w(compile_world_model(spec), spec);
  w.reset(SE2{1.0, 2.0, 0.4}, 0.3, -0.2);
  const SE2 o = w.object_pose();
  EXPECT_NEAR(o.x, 1.0, 1e-9);
  EXPECT_NEAR(o.y, 2.0, 1e-9);
  EXPECT_NEAR(o.yaw, 0.4, 1e-9);
  EXPECT_NEAR(w.base_pose(0).yaw, 0.7, 1e-9);
  EXPECT_NEAR(w.base_pose(1).yaw, 0.2, 1e-9);
  EXPECT_NEAR((w.base_pose(1).position() - w.base_pose(0).position()).norm(), spec.system.L, 1e-9);
  EXPECT_NEAR(w.base_height(0), spec.quadruped.stand_height, 1e-9);
  EXPECT_NEAR(w.base_height(1), spec.quadruped.stand_height, 1e-9);
  EXPECT_NEAR(w.base_tilt(1), 0.0, 1e-9);
}

TEST(FullBodyWorld, BothRobotsStandStillUnderPdAtTheNominalPose) {
  const WorldSpec spec = full_body_spec();
  World w(compile_world_model(spec), spec);
  w.reset(SE2{0.0, 0.0, 0.0}, 0.0, 0.0);
  hold_stance(w, 3.0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(w.base_height(i), spec.quadruped.stand_height, 0.05) << "robot " << i + 1;
    EXPECT_LT(w.base_tilt(i), 0.05);
    EXPECT_LT(w.base_twist_in_world(i).linear().norm(), 0.05) << "at rest up to the soft contacts' creep";
  }
  EXPECT_LT(w.object_pose().position().norm(), 0.15);
  const auto f = w.contact_forces();
  EXPECT_EQ(f[kBase1] + f[kBase2] + f[kBar], 0.0) << "feet on the floor are not undesired contacts";
  // Robot 2 stands on its own legs: the bar carries a fraction of its 47 kg.
  EXPECT_LT(w.bar_constraint_force(), 100.0);
}

TEST(FullBodyWorld, LegsInsideTheReliefAreGroundContacts) {
  WorldSpec spec = full_body_spec();
  // A 20 cm slab around robot 1's legs: its shanks and thighs stand inside it, robot 2 stands clear.
  spec.relief = {landing_slab({0.0, -1.0, 0.0, 0.8, 0.5, 0.2})};
  World w(compile_world_model(spec), spec);
  w.reset(SE2{0.0, 0.0, 0.0}, 0.0, 0.0);
  w.step();
  const World::ContactForces f = w.contact_forces_by_kind();
  EXPECT_GT(f.total[kBase1], 1.0);
  EXPECT_DOUBLE_EQ(f.ground[kBase1], f.total[kBase1]) << "every contact of robot 1 is with the relief";
  EXPECT_DOUBLE_EQ(f.total[kBase2], 0.0);
}

TEST(FullBodyWorld, ReliefIsGroundTheFeetWalkOn) {
  WorldSpec spec = full_body_spec();
  spec.relief = stairs_slabs({0.0, -3.0, 0.0, 3.0, 0.3, 0.12, 0.0, 3});  // three steps ahead of robot 1, along +x
  spec.relief.push_back(landing_slab({0.0, 3.0, 0.0, 2.0, 2.0, 0.2}));
  const auto m = compile_world_model(spec);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, "relief3"), 0);
  World w(m, spec);
  EXPECT_NEAR(w.ground_height(0.75, -3.0), 0.36, 1e-12);
  EXPECT_NEAR(w.ground_height(0.0, 3.5), 0.2, 1e-12);
  // The bar lies along y from (0, -1) to (0, 1); robot 2 stands at (0, 1) beside nothing, robot 1 at (0, -1).
  w.reset(SE2{0.0, 0.0, 0.0}, 0.0, 0.0);
  hold_stance(w, 1.0);
  EXPECT_NEAR(w.base_height(0), spec.quadruped.stand_height, 0.05);
  const auto f = w.contact_forces();
  EXPECT_EQ(f[kBase1] + f[kBase2] + f[kBar], 0.0);
  // Robot 2's base is over the floor, 2 m from the landing: its height is above the floor.
  const double z2 = w.data()->xpos[3 * w.robot(1).base_body + 2];
  EXPECT_NEAR(w.base_height(1), z2, 1e-12);
  // The planar reduced-order world holds no relief geoms (its bases do not climb) and reads the floor everywhere.
  WorldSpec planar = paper_spec();
  planar.relief = spec.relief;
  World p(compile_world_model(planar), planar);
  EXPECT_LT(mj_name2id(p.model(), mjOBJ_GEOM, "relief0"), 0);
  EXPECT_EQ(p.ground_height(0.75, -3.0), 0.0);
}

TEST(FullBodyWorld, TheSphericalJointsLimitRollAndPitch) {
  const WorldSpec spec = full_body_spec();
  World w(compile_world_model(spec), spec);
  w.reset(SE2{}, 0.0, 0.0);
  // Twist robot 2 hard about its roll and pitch axes while robot 1 stands: the mounts stop at their limits.
  const int base2 = mj_name2id(w.model(), mjOBJ_BODY, "base2");
  const double lim = spec.quadruped.mount_roll_pitch_limit;
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    mjtNum* t = w.data()->xfrc_applied + 6 * base2;
    t[3] = 150.0;
    t[4] = 150.0;
    hold_stance(w, w.model()->opt.timestep);
    for (const char* j : {"mount1_roll", "mount1_pitch", "mount2_roll", "mount2_pitch"})
      worst = std::max(worst, std::abs(joint_qpos(w, j)));
  }
  EXPECT_GT(worst, 0.8 * lim) << "the torque drives the joints to their limits";
  EXPECT_LT(worst, lim + 0.06) << "limited to " << lim << " rad (a stiff soft constraint: a few hundredths over)";
  // The yaw of the spherical joint stays free: it is not limited.
  EXPECT_FALSE(w.model()->jnt_limited[mj_name2id(w.model(), mjOBJ_JOINT, "bar_yaw")]);
  EXPECT_FALSE(w.model()->jnt_limited[mj_name2id(w.model(), mjOBJ_JOINT, "mount2_yaw")]);
}

}  // namespace
}  // namespace tandem
