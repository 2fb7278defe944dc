#include "sim/quadruped.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "terrain/relief.h"

namespace tandem {

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kPi = 3.141592653589793;
constexpr double kFootMass = 0.1;      // of shank_mass, in the foot sphere [kg]
constexpr double kHipRadius = 0.05;    // visual/inertial sphere of the hip drive [m]
constexpr double kReachMargin = 1e-4;  // keeps the IK's knee off the singular straight leg [m]
const char* kJointNames[3] = {"HAA", "HFE", "KFE"};

double wrap_phase(double phi) {
  phi = std::fmod(phi, kTwoPi);
  return phi < 0.0 ? phi + kTwoPi : phi;
}

}  // namespace

const char* leg_name(int leg) {
  static const char* names[kNumLegs] = {"LF", "RF", "LH", "RH"};
  TANDEM_CHECK(leg >= 0 && leg < kNumLegs, "leg index out of range");
  return names[leg];
}

Eigen::Vector3d leg_forward_kinematics(const QuadrupedConfig& cfg, int leg, const std::array<double, 3>& q) {
  const double l1 = cfg.thigh_length, l2 = cfg.shank_length;
  const double x = -l1 * std::sin(q[1]) - l2 * std::sin(q[1] + q[2]);
  const double z = -l1 * std::cos(q[1]) - l2 * std::cos(q[1] + q[2]);
  const double y = leg_side_sign(leg) * cfg.hip_offset;
  const double c = std::cos(q[0]), s = std::sin(q[0]);
  return {x, c * y - s * z, s * y + c * z};
}

bool leg_inverse_kinematics(const QuadrupedConfig& cfg, int leg, const Eigen::Vector3d& foot,
                            std::array<double, 3>& q) {
  const double l1 = cfg.thigh_length, l2 = cfg.shank_length;
  const double y_leg = leg_side_sign(leg) * cfg.hip_offset;
  bool reachable = true;
  // HAA: turns the leg plane so that the foot's (y, z) equals R_x(q0) (y_leg, z_sagittal).
  double r2 = foot.y() * foot.y() + foot.z() * foot.z();
  if (r2 < y_leg * y_leg) {
    r2 = y_leg * y_leg;
    reachable = false;
  }
  const double z_s = -std::sqrt(r2 - y_leg * y_leg);
  q[0] = std::atan2(foot.z(), foot.y()) - std::atan2(z_s, y_leg);
  q[0] = std::atan2(std::sin(q[0]), std::cos(q[0]));
  // HFE and KFE: the planar two-link problem in the leg plane, knee backward (q2 < 0).
  const double x = foot.x();
  double d = std::hypot(x, z_s);
  const double d_min = std::abs(l1 - l2) + kReachMargin, d_max = l1 + l2 - kReachMargin;
  if (d < d_min || d > d_max) reachable = false;
  d = std::clamp(d, d_min, d_max);
  const double cos_knee = std::clamp((d * d - l1 * l1 - l2 * l2) / (2.0 * l1 * l2), -1.0, 1.0);
  q[2] = -std::acos(cos_knee);
  const double phi = std::atan2(-x, -z_s);
  q[1] = phi - std::atan2(l2 * std::sin(q[2]), l1 + l2 * std::cos(q[2]));
  return reachable;
}

Eigen::Vector2d hip_in_base(const QuadrupedConfig& cfg, int leg) {
  return {leg_front_sign(leg) * cfg.hip_x, leg_side_sign(leg) * cfg.hip_y};
}

Eigen::Vector3d nominal_foot(const QuadrupedConfig& cfg, int leg) {
  return {0.0, leg_side_sign(leg) * cfg.hip_offset, -(cfg.stand_height - cfg.foot_radius)};
}

std::array<double, kNumJoints> nominal_joint_angles(const QuadrupedConfig& cfg) {
  std::array<double, kNumJoints> q{};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    std::array<double, 3> ql{};
    const bool ok = leg_inverse_kinematics(cfg, leg, nominal_foot(cfg, leg), ql);
    TANDEM_CHECK(ok, "the nominal stance is out of the legs' reach (validated config)");
    std::copy(ql.begin(), ql.end(), q.begin() + 3 * leg);
  }
  return q;
}

double swing_height(double phi, double h) {
  phi = wrap_phase(phi);
  if (phi < kPi) return 0.0;
  const double t = 2.0 * (phi - kPi) / kPi;
  if (t <= 1.0) return h * (-2.0 * t * t * t + 3.0 * t * t);
  return h * (2.0 * t * t * t - 9.0 * t * t + 12.0 * t - 4.0);
}

std::string quadruped_body_mjcf(const QuadrupedConfig& cfg, const SystemConfig& sys, const std::string& prefix,
                                const std::string& base_name, const std::string& pos, const std::string& base_joint,
                                const std::string& mount_children, int contype, int conaffinity) {
  const double hz = 0.5 * cfg.torso_size[2];
  const double mount_dz = sys.bar_height - cfg.stand_height;
  const double post = std::max(mount_dz - hz, 0.01);
  const std::string bits = fmt::format("contype=\"{}\" conaffinity=\"{}\"", contype, conaffinity);
  const std::string jdef =
      fmt::format("armature=\"{}\" damping=\"{}\" limited=\"true\"", cfg.armature, cfg.joint_damping);
  std::string x;
  x += fmt::format("<body name=\"{}\" pos=\"{}\">\n", base_name, pos);
  if (!base_joint.empty()) x += base_joint + "\n";
  x += fmt::format("<geom name=\"{}torso\" type=\"box\" size=\"{} {} {}\" mass=\"{}\" {} rgba=\"{}\"/>\n", prefix,
                   0.5 * cfg.torso_size[0], 0.5 * cfg.torso_size[1], hz, cfg.torso_mass, bits,
                   prefix == "r2_" ? "1.0 0.5 0.05 1" : "0.12 0.47 0.71 1");
  x += fmt::format(
      "<geom name=\"{}post\" type=\"cylinder\" size=\"0.04 {}\" pos=\"0 0 {}\" mass=\"{}\" contype=\"0\" "
      "conaffinity=\"0\" rgba=\".3 .3 .3 1\"/>\n",
      prefix, 0.5 * post, hz + 0.5 * post, cfg.mount_mass);
  x += fmt::format("<site name=\"{}mount\" pos=\"0 0 {}\" size=\"0.03\"/>\n", prefix, mount_dz);
  x += mount_children;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const std::string n = prefix + leg_name(leg);
    const double s = leg_side_sign(leg);
    x += fmt::format("<body name=\"{}_hip\" pos=\"{} {} 0\">\n", n, leg_front_sign(leg) * cfg.hip_x, s * cfg.hip_y);
    x += fmt::format("<joint name=\"{}_HAA\" type=\"hinge\" axis=\"1 0 0\" range=\"{} {}\" {}/>\n", n, -cfg.haa_range,
                     cfg.haa_range, jdef);
    x += fmt::format(
        "<geom type=\"sphere\" size=\"{}\" pos=\"0 {} 0\" mass=\"{}\" contype=\"0\" conaffinity=\"0\" rgba=\".4 .4 .4 "
        "1\"/>\n",
        kHipRadius, 0.5 * s * cfg.hip_offset, cfg.hip_mass);
    x += fmt::format("<body name=\"{}_thigh\" pos=\"0 {} 0\">\n", n, s * cfg.hip_offset);
    x += fmt::format("<joint name=\"{}_HFE\" type=\"hinge\" axis=\"0 1 0\" range=\"{} {}\" {}/>\n", n, cfg.hfe_range[0],
                     cfg.hfe_range[1], jdef);
    x += fmt::format(
        "<geom name=\"{}_thigh\" type=\"capsule\" fromto=\"0 0 0 0 0 {}\" size=\"{}\" mass=\"{}\" {} rgba=\".25 .25 "
        ".25 1\"/>\n",
        n, -cfg.thigh_length, cfg.link_radius, cfg.thigh_mass, bits);
    x += fmt::format("<body name=\"{}_shank\" pos=\"0 0 {}\">\n", n, -cfg.thigh_length);
    x += fmt::format("<joint name=\"{}_KFE\" type=\"hinge\" axis=\"0 1 0\" range=\"{} {}\" {}/>\n", n, cfg.kfe_range[0],
                     cfg.kfe_range[1], jdef);
    const double shank_end = cfg.shank_length - cfg.foot_radius - cfg.shank_radius;  // its cap meets the foot
    x += fmt::format(
        "<geom name=\"{}_shank\" type=\"capsule\" fromto=\"0 0 0 0 0 {}\" size=\"{}\" mass=\"{}\" {} rgba=\".35 .35 "
        ".35 1\"/>\n",
        n, -shank_end, cfg.shank_radius, std::max(cfg.shank_mass - kFootMass, 0.01), bits);
    x += fmt::format(
        "<geom name=\"{}_foot\" type=\"sphere\" size=\"{}\" pos=\"0 0 {}\" mass=\"{}\" friction=\"{} 0.005 0.0001\" {} "
        "rgba=\".1 .1 .1 1\"/>\n",
        n, cfg.foot_radius, -cfg.shank_length, kFootMass, cfg.foot_friction, bits);
    x += "</body>\n</body>\n</body>\n";
  }
  x += "</body>\n";
  return x;
}

std::string quadruped_actuators_mjcf(const QuadrupedConfig& cfg, const std::string& prefix) {
  std::string x;
  for (int leg = 0; leg < kNumLegs; ++leg)
    for (const char* j : kJointNames)
      x += fmt::format("<motor name=\"{0}{1}_{2}\" joint=\"{0}{1}_{2}\" ctrllimited=\"true\" ctrlrange=\"{3} {4}\"/>\n",
                       prefix, leg_name(leg), j, -cfg.torque_limit, cfg.torque_limit);
  return x;
}

std::string locomotion_task_mjcf(const QuadrupedConfig& cfg, const SystemConfig& sys, double dt, double payload,
                                 int relief_slots) {
  std::string x = "<mujoco model=\"tandem_locomotion_task\">\n<compiler angle=\"radian\"/>\n";
  x += fmt::format("<option timestep=\"{}\" integrator=\"Euler\" cone=\"pyramidal\" gravity=\"0 0 -9.81\"/>\n", dt);
  // Relief adds the contacts of feet and shanks on edges: twice the rows of flat ground.
  x += relief_slots > 0 ? "<size njmax=\"240\" nconmax=\"60\" nstack=\"90000\"/>\n<worldbody>\n"
                        : "<size njmax=\"120\" nconmax=\"30\" nstack=\"50000\"/>\n<worldbody>\n";
  x += "<light pos=\"0 0 10\" dir=\"0 0 -1\" directional=\"true\"/>\n";
  x += fmt::format(
      "<geom name=\"floor\" type=\"plane\" size=\"0 0 1\" contype=\"{}\" conaffinity=\"{}\" rgba=\".8 .8 .8 1\"/>\n",
      kEnvironmentContype, kEnvironmentConaffinity);
  const std::string payload_body = payload > 0.0
                                       ? fmt::format(
                                             "<body name=\"payload\" pos=\"0 0 {}\"><geom type=\"sphere\" "
                                             "size=\"0.05\" mass=\"{}\" contype=\"0\" conaffinity=\"0\"/></body>\n",
                                             sys.bar_height - cfg.stand_height, payload)
                                       : std::string();
  x += quadruped_body_mjcf(cfg, sys, "r1_", "base1", fmt::format("0 0 {}", cfg.stand_height),
                           "<freejoint name=\"base1_free\"/>", payload_body, kRobotContype, kRobotConaffinity);
  for (int k = 0; k < relief_slots; ++k)  // parked far below the floor until an episode places them
    x += fmt::format(
        "<body name=\"relief{0}\" mocap=\"true\" pos=\"{1} 0 -10\"><geom name=\"relief{0}\" type=\"box\" "
        "size=\"0.5 0.5 0.5\" contype=\"{2}\" conaffinity=\"{3}\" rgba=\".6 .6 .7 1\"/></body>\n",
        k, -1.0e4 - 10.0 * k, kEnvironmentContype, kEnvironmentConaffinity);
  x += "</worldbody>\n<actuator>\n" + quadruped_actuators_mjcf(cfg, "r1_") + "</actuator>\n</mujoco>\n";
  return x;
}

RobotIndex RobotIndex::find(const mjModel* m, const std::string& prefix, const std::string& base_name) {
  RobotIndex r;
  r.base_body = mj_name2id(m, mjOBJ_BODY, base_name.c_str());
  TANDEM_CHECK(r.base_body >= 0, "missing robot base body " + base_name);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    for (int j = 0; j < 3; ++j) {
      const std::string name = prefix + leg_name(leg) + "_" + kJointNames[j];
      const int jid = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      const int aid = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
      TANDEM_CHECK(jid >= 0 && aid >= 0, "missing robot joint or motor " + name);
      r.qpos[3 * leg + j] = m->jnt_qposadr[jid];
      r.dof[3 * leg + j] = m->jnt_dofadr[jid];
      r.actuator[3 * leg + j] = aid;
    }
    const std::string foot = prefix + leg_name(leg) + "_foot";
    r.foot_geom[leg] = mj_name2id(m, mjOBJ_GEOM, foot.c_str());
    TANDEM_CHECK(r.foot_geom[leg] >= 0, "missing foot geom " + foot);
  }
  r.torso_geom = mj_name2id(m, mjOBJ_GEOM, (prefix + "torso").c_str());
  TANDEM_CHECK(r.torso_geom >= 0, "missing torso geom of " + prefix);
  const int jnt = m->body_jntadr[r.base_body];
  if (jnt >= 0 && m->jnt_type[jnt] == mjJNT_FREE) {
    r.free_qpos = m->jnt_qposadr[jnt];
    r.free_dof = m->jnt_dofadr[jnt];
  }
  return r;
}

void place_robot(mjData* d, const RobotIndex& robot, double x, double y, double z, double yaw,
                 const std::array<double, kNumJoints>& q) {
  if (robot.free_qpos >= 0) {
    mjtNum* p = d->qpos + robot.free_qpos;
    p[0] = x;
    p[1] = y;
    p[2] = z;
    p[3] = std::cos(0.5 * yaw);
    p[4] = 0.0;
    p[5] = 0.0;
    p[6] = std::sin(0.5 * yaw);
    std::fill(d->qvel + robot.free_dof, d->qvel + robot.free_dof + 6, 0.0);
  }
  for (int j = 0; j < kNumJoints; ++j) {
    d->qpos[robot.qpos[j]] = q[j];
    d->qvel[robot.dof[j]] = 0.0;
  }
}

RobotState read_robot_state(const mjModel* m, const mjData* d, const RobotIndex& idx) {
  RobotState s;
  mjtNum vel[6];
  // mjOBJ_XBODY: the body frame (origin, axes); mjOBJ_BODY would give the inertial frame (CoM, principal axes).
  mj_objectVelocity(m, d, mjOBJ_XBODY, idx.base_body, vel, /*flg_local=*/1);
  s.w_base_in_base = {vel[0], vel[1], vel[2]};
  s.v_base_in_base = {vel[3], vel[4], vel[5]};
  const mjtNum* R = d->xmat + 9 * idx.base_body;  // base to world, row-major
  s.gravity_in_base = {-R[6], -R[7], -R[8]};      // R^T (0, 0, -1)
  s.yaw = std::atan2(R[3], R[0]);
  s.height = d->xpos[3 * idx.base_body + 2];
  s.xy = {d->xpos[3 * idx.base_body], d->xpos[3 * idx.base_body + 1]};
  for (int j = 0; j < kNumJoints; ++j) {
    s.q[j] = d->qpos[idx.qpos[j]];
    s.qd[j] = d->qvel[idx.dof[j]];
  }
  return s;
}

GaitController::GaitController(const QuadrupedConfig& robot, const GaitConfig& gait)
    : robot_(robot), gait_(gait), q_nominal_(nominal_joint_angles(robot)) {
  reset();
}

void GaitController::reset() {
  cmd_ = {};
  residual_ = {};
  last_action_ = {};
  feedback_.setZero();
  for (int k = 0; k < kNumLegs; ++k) {
    phase_[k] = wrap_phase(gait_.phase_offsets[k]);
    freq_[k] = gait_.frequency;
    landing_[k].setZero();
    apex_[k] = gait_.swing_height;
    foothold_[k] = aim_[k] = offset_[k] = 0.0;
  }
  ground_ref_ = 0.0;
  terrain_started_ = false;
  advance(0.0, RobotState{});
}

void GaitController::apply_action(const float* action) {
  for (int a = 0; a < LocomotionLayout::kActionDim; ++a) last_action_[a] = std::clamp(action[a], -1.0f, 1.0f);
  for (int j = 0; j < kNumJoints; ++j)
    residual_[j] = gait_.residual_scale * last_action_[LocomotionLayout::kResidual + j];
  for (int k = 0; k < kNumLegs; ++k)
    freq_[k] = std::max(0.0, gait_.frequency + gait_.frequency_scale * last_action_[LocomotionLayout::kFrequency + k]);
}

Eigen::Vector3d GaitController::foot_target(int leg, double phi) const {
  const double nx = leg_front_sign(leg) * robot_.hip_x, ny = leg_side_sign(leg) * (robot_.hip_y + robot_.hip_offset);
  const Eigen::Vector2d v_foot(cmd_.vx - cmd_.wz * ny, cmd_.vy + cmd_.wz * nx);
  const double t_stance = 0.5 / gait_.frequency;
  const Eigen::Vector2d step = gait_.step_gain * t_stance * v_foot;
  phi = wrap_phase(phi);
  double sweep;  // fraction of the step ahead of the nominal foot position
  if (phi < kPi) {
    sweep = 0.5 - phi / kPi;
  } else {
    const double s = (phi - kPi) / kPi;
    sweep = -0.5 + 0.5 * (1.0 - std::cos(kPi * s));
  }
  Eigen::Vector3d p = nominal_foot(robot_, leg);
  p.x() += sweep * step.x();
  p.y() += sweep * step.y();
  const double blend = 0.5 * (1.0 - std::cos(phi - kPi));
  const Eigen::Vector2d fb =
      phi < kPi ? landing_[leg] : Eigen::Vector2d((1.0 - blend) * landing_[leg] + blend * feedback_);
  p.x() += fb.x();
  p.y() += fb.y();
  p.z() += offset_[leg] + swing_height(phi, apex_[leg]);
  return p;
}

double GaitController::ground_at(const RobotState& s, const Eigen::Vector2d& v) const {
  if (relief_ == nullptr || relief_->empty()) return 0.0;
  const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
  return relief_height(*relief_, s.xy.x() + c * v.x() - sn * v.y(), s.xy.y() + sn * v.x() + c * v.y());
}

GaitController::SwingGround GaitController::swing_ground(int leg, const RobotState& s) const {
  if (relief_ == nullptr || relief_->empty()) return {};
  constexpr int kPathSamples = 8;  // points along the swing, ends included: a 30 cm run is sampled every 4-5 cm
  const double t_swing = 0.5 / gait_.frequency;
  const Eigen::Vector2d hip = hip_in_base(robot_, leg);
  const Eigen::Vector2d lift = hip + foot_target(leg, kPi).head<2>();
  const Eigen::Vector2d land =
      hip + foot_target(leg, kTwoPi - 1e-9).head<2>() + t_swing * Eigen::Vector2d(cmd_.vx, cmd_.vy);
  Eigen::Vector2d dir = land - lift;
  const double len = dir.norm();
  dir = len > 1e-9 ? Eigen::Vector2d(dir / len) : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector2d a = lift - robot_.foot_radius * dir, b = land + robot_.foot_radius * dir;
  SwingGround g;
  g.land = ground_at(s, land);
  g.path_max = g.land;
  for (int i = 0; i < kPathSamples; ++i)
    g.path_max = std::max(g.path_max, ground_at(s, a + (b - a) * (static_cast<double>(i) / (kPathSamples - 1))));
  return g;
}

void GaitController::follow_terrain(double dt, const RobotState& s, const std::array<bool, kNumLegs>& lifted,
                                    const std::array<bool, kNumLegs>& landed) {
  double hips = 0.0;
  for (int k = 0; k < kNumLegs; ++k) hips += ground_at(s, hip_in_base(robot_, k)) / static_cast<double>(kNumLegs);
  if (!terrain_started_) {  // the first step after reset(): every foot stands on the ground below it
    for (int k = 0; k < kNumLegs; ++k)
      foothold_[k] = aim_[k] = ground_at(s, hip_in_base(robot_, k) + foot_target(k, phase_[k]).head<2>());
    ground_ref_ = hips;
    terrain_started_ = true;
  }
  ground_ref_ += (1.0 - std::exp(-dt * 2.0 * gait_.frequency)) * (hips - ground_ref_);  // lag of 0.5 / f_0
  const double bound = gait_.terrain_offset_max;
  for (int k = 0; k < kNumLegs; ++k) {
    if (landed[k]) foothold_[k] = aim_[k];
    if (lifted[k]) {
      const SwingGround g = swing_ground(k, s);
      aim_[k] = g.land;
      apex_[k] = gait_.swing_height + std::min(std::max(g.path_max - std::max(foothold_[k], g.land), 0.0), bound);
    }
    double ground = foothold_[k];
    if (phase_[k] >= kPi) {  // swing: from the foothold to the aim along the foot's forward progress
      const double blend = 0.5 * (1.0 - std::cos(phase_[k] - kPi));
      ground = (1.0 - blend) * foothold_[k] + blend * aim_[k];
    }
    offset_[k] = std::clamp(ground - ground_ref_, -bound, bound);
  }
}

void GaitController::advance(double dt, const RobotState& s) {
  feedback_ = gait_.feedback_gain * Eigen::Vector2d(s.v_base_in_base.x() - cmd_.vx, s.v_base_in_base.y() - cmd_.vy);
  const double limit = gait_.feedback_limit;
  feedback_ = feedback_.cwiseMax(-limit).cwiseMin(limit);
  std::array<bool, kNumLegs> lifted{}, landed{};
  for (int k = 0; k < kNumLegs; ++k) {
    const double before = phase_[k];
    phase_[k] = wrap_phase(phase_[k] + kTwoPi * freq_[k] * dt);
    landed[k] = before >= kPi && phase_[k] < kPi;
    lifted[k] = before < kPi && phase_[k] >= kPi;
    if (landed[k]) landing_[k] = feedback_;  // touch-down
  }
  if (gait_.terrain_following && dt > 0.0) follow_terrain(dt, s, lifted, landed);
  for (int k = 0; k < kNumLegs; ++k) {
    std::array<double, 3> q{};
    leg_inverse_kinematics(robot_, k, foot_target(k, phase_[k]), q);
    for (int j = 0; j < 3; ++j) q_target_[3 * k + j] = q[j] + residual_[3 * k + j];
  }
}

void GaitController::torques(const RobotState& s, std::array<double, kNumJoints>& tau) const {
  for (int j = 0; j < kNumJoints; ++j)
    tau[j] = std::clamp(robot_.kp * (q_target_[j] - s.q[j]) - robot_.kd * s.qd[j], -robot_.torque_limit,
                        robot_.torque_limit);
}

std::array<double, kNumJoints> GaitController::drive(const RobotState& s, double dt, const RobotIndex& robot,
                                                     mjData* d) {
  advance(dt, s);
  std::array<double, kNumJoints> tau{};
  torques(s, tau);
  for (int j = 0; j < kNumJoints; ++j) d->ctrl[robot.actuator[j]] = tau[j];
  return tau;
}

void GaitController::observe(const RobotState& s, float* obs) const {
  using L = LocomotionLayout;
  obs[L::kCommand] = static_cast<float>(cmd_.vx);
  obs[L::kCommand + 1] = static_cast<float>(cmd_.vy);
  obs[L::kCommand + 2] = static_cast<float>(cmd_.wz);
  for (int a = 0; a < 3; ++a) {
    obs[L::kLinVel + a] = static_cast<float>(s.v_base_in_base[a]);
    obs[L::kAngVel + a] = static_cast<float>(s.w_base_in_base[a]);
    obs[L::kGravity + a] = static_cast<float>(s.gravity_in_base[a]);
  }
  for (int j = 0; j < kNumJoints; ++j) {
    obs[L::kJointPos + j] = static_cast<float>(s.q[j] - q_nominal_[j]);
    obs[L::kJointVel + j] = static_cast<float>(s.qd[j]);
  }
  for (int a = 0; a < L::kActionDim; ++a) obs[L::kLastAction + a] = last_action_[a];
  for (int k = 0; k < kNumLegs; ++k) {
    obs[L::kPhase + 2 * k] = static_cast<float>(std::cos(phase_[k]));
    obs[L::kPhase + 2 * k + 1] = static_cast<float>(std::sin(phase_[k]));
  }
}

std::string LocomotionLayout::id(const HeightScanConfig& scan) {
  if (!scan.enabled) return id();
  return fmt::format("locomotion-v2:obs{}:scan{}x{}:x{:g}..{:g}:y{:g}..{:g}:clip{:g}:scale{:g}:act{}", obs_dim(scan),
                     scan.nx, scan.ny, scan.x[0], scan.x[1], scan.y[0], scan.y[1], scan.clip, scan.scale, kActionDim);
}

void height_scan(const HeightScanConfig& scan, double stand_height, const RobotState& state,
                 const std::vector<Slab>& relief, float* out) {
  const double c = std::cos(state.yaw), s = std::sin(state.yaw);
  // Evenly spaced from the first to the last line (one line sits at the first).
  auto at = [](const double(&range)[2], int n, int i) {
    return n > 1 ? range[0] + (range[1] - range[0]) * i / (n - 1) : range[0];
  };
  int k = 0;
  for (int i = 0; i < scan.nx; ++i) {
    const double x = at(scan.x, scan.nx, i);
    for (int j = 0; j < scan.ny; ++j) {
      const double y = at(scan.y, scan.ny, j);
      const double ground = relief_height(relief, state.xy.x() + c * x - s * y, state.xy.y() + s * x + c * y);
      out[k++] =
          static_cast<float>(scan.scale * std::clamp(state.height - stand_height - ground, -scan.clip, scan.clip));
    }
  }
}

}  // namespace tandem
