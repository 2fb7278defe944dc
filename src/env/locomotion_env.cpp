#include "env/locomotion_env.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/geometry.h"
#include "env/memory_budget.h"
#include "sim/world.h"

namespace tandem {

namespace {
enum Term {
  kTrackLin,
  kTrackAng,
  kLinVelZ,
  kAngVelXY,
  kOrientation,
  kBaseHeight,
  kTorques,
  kDofAcc,
  kActionRate,
  kCollision,
  kTermination,
  kNumTerms
};
constexpr double kSpawnClearance = 0.02;  // the robot is dropped from this far above its nominal height [m]
constexpr double kTileEdgeMargin = 1.0;   // a relief episode ends (a time-out) this near its tile's edge [m]
constexpr double kParkDistance = 1.0e4;   // an unused relief slot waits this far away, below the floor [m]
constexpr double kParkDepth = -10.0;

/// How far from a tile's centre its episode ends as a time-out, along either axis [m].
double tile_reach(double tile_size) { return 0.5 * tile_size - kTileEdgeMargin; }
}  // namespace

int locomotion_relief_slots(const LocomotionReliefConfig& r) {
  if (!r.enabled) return 0;
  return std::max({4, 4 * r.stair_steps, r.rough_blocks});  // slope: 4 ramps; stairs up: 4 blocks a ring
}

ReliefTileParams relief_tile_params(const LocomotionReliefConfig& r, int level, std::mt19937& rng) {
  const double f = std::clamp(static_cast<double>(level) / (r.levels - 1), 0.0, 1.0);
  const auto at = [f](const double* range) { return range[0] + f * (range[1] - range[0]); };
  ReliefTileParams p;
  p.tile_size = r.tile_size;
  p.slope_deg = at(r.slope_deg);
  p.stair_rise = at(r.stair_rise);
  p.stair_run = std::uniform_real_distribution<double>(r.stair_run[0], r.stair_run[1])(rng);
  p.stair_steps = r.stair_steps;
  p.rough_height = at(r.rough_height);
  p.rough_blocks = r.rough_blocks;
  p.rough_block_size = r.rough_block_size;
  return p;
}

int relief_next_level(const LocomotionReliefConfig& r, const LocomotionEpisode& e, std::mt19937& rng) {
  bool up = false, down = false;
  if (e.heading) {
    const double edge = tile_reach(r.tile_size);
    up = !e.fell && e.distance_out >= edge;
    down = e.fell || e.distance_out < r.heading_demote_fraction * std::min(edge, e.heading_speed * e.length_s);
  } else {
    down = e.fell || e.mean_tracking < r.demote_tracking;
    up = !down && e.mean_tracking >= r.promote_tracking;
  }
  if (down) return std::max(0, e.level - 1);
  if (!up) return e.level;
  return e.level + 1 < r.levels ? e.level + 1 : std::uniform_int_distribution<int>(0, r.levels - 1)(rng);
}

const std::vector<std::string>& locomotion_term_names() {
  static const std::vector<std::string> names = {"tracking_lin_vel", "tracking_ang_vel", "lin_vel_z",  "ang_vel_xy",
                                                 "orientation",      "base_height",      "torques",    "dof_acc",
                                                 "action_rate",      "collision",        "termination"};
  return names;
}

std::vector<double> locomotion_term_weights(const LocomotionRewardConfig& c) {
  return {c.tracking_lin_vel, c.tracking_ang_vel, c.lin_vel_z,   c.ang_vel_xy, c.orientation, c.base_height,
          c.torques,          c.dof_acc,          c.action_rate, c.collision,  c.termination};
}

LocomotionEnv::LocomotionEnv(const Config& cfg, std::shared_ptr<const mjModel> prototype, int env_id,
                             std::uint64_t seed)
    : cfg_(cfg),
      prototype_(std::move(prototype)),
      gait_(cfg.quadruped, cfg.gait),
      rng_(static_cast<std::mt19937::result_type>(seed + static_cast<std::uint64_t>(env_id))),
      weights_(locomotion_term_weights(cfg.locomotion_task.rewards)) {
  m_ = mj_copyModel(nullptr, prototype_.get());
  d_ = mj_makeData(m_);
  TANDEM_CHECK(m_ && d_, "out of memory building a locomotion env");
  TANDEM_CHECK(std::abs(m_->opt.timestep - cfg.locomotion_task.physics_dt) < 1e-12, "prototype built for another dt");
  robot_ = RobotIndex::find(m_, "r1_", "base1");
  TANDEM_CHECK(robot_.free_qpos >= 0, "the locomotion task's robot needs a free joint");
  mount_site_ = mj_name2id(m_, mjOBJ_SITE, "r1_mount");
  TANDEM_CHECK(mount_site_ >= 0, "missing mount site");
  decimation_ = static_cast<int>(std::lround(cfg.gait.policy_dt / cfg.locomotion_task.physics_dt));
  policy_dt_ = decimation_ * cfg.locomotion_task.physics_dt;
  term_sums_.assign(kNumTerms, 0.0);
  env_geom_.assign(m_->ngeom, 0);
  env_geom_[mj_name2id(m_, mjOBJ_GEOM, "floor")] = 1;
  for (int k = 0;; ++k) {
    const std::string name = fmt::format("relief{}", k);
    const int g = mj_name2id(m_, mjOBJ_GEOM, name.c_str()), b = mj_name2id(m_, mjOBJ_BODY, name.c_str());
    if (g < 0 || b < 0) break;
    slot_geom_.push_back(g);
    slot_mocap_.push_back(m_->body_mocapid[b]);
    env_geom_[g] = 1;
  }
  const LocomotionReliefConfig& relief = cfg.locomotion_task.relief;
  TANDEM_CHECK(static_cast<int>(slot_geom_.size()) >= locomotion_relief_slots(relief),
               "prototype built with too few relief slots");
  if (relief.enabled) level_ = std::uniform_int_distribution<int>(0, relief.init_level_max)(rng_);
  start_episode();
}

void LocomotionEnv::set_level(int level) { level_ = std::clamp(level, 0, cfg_.locomotion_task.relief.levels - 1); }

double LocomotionEnv::ground_height() const {
  if (slabs_.empty()) return 0.0;
  const mjtNum* p = d_->xpos + 3 * robot_.base_body;
  const mjtNum* R = d_->xmat + 9 * robot_.base_body;
  double h = 0.0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    const Eigen::Vector2d hip = hip_in_base(cfg_.quadruped, leg);
    const double hx = hip.x(), hy = hip.y();
    h += relief_height(slabs_, p[0] + R[0] * hx + R[1] * hy, p[1] + R[3] * hx + R[4] * hy) /
         static_cast<double>(kNumLegs);
  }
  return h;
}

void LocomotionEnv::place_tile() {
  const LocomotionReliefConfig& r = cfg_.locomotion_task.relief;
  slabs_.clear();
  if (fixed_tile_) {
    tile_ = fixed_tile_->type;
    slabs_ = relief_tile(tile_, fixed_tile_->params, rng_);
  } else if (r.enabled) {
    std::discrete_distribution<int> type(std::begin(r.type_weights), std::end(r.type_weights));
    tile_ = static_cast<ReliefTileType>(type(rng_));
    slabs_ = relief_tile(tile_, relief_tile_params(r, level_, rng_), rng_);
  } else {
    tile_ = ReliefTileType::kFlat;
  }
  TANDEM_CHECK(slabs_.size() <= slot_geom_.size(), "a relief tile holds more slabs than the world has slots");
  for (std::size_t k = 0; k < slot_geom_.size(); ++k) {
    mjtNum* pos = d_->mocap_pos + 3 * slot_mocap_[k];
    mjtNum* quat = d_->mocap_quat + 4 * slot_mocap_[k];
    if (k >= slabs_.size()) {
      pos[0] = -kParkDistance - 10.0 * static_cast<double>(k);
      pos[1] = 0.0;
      pos[2] = kParkDepth;
      continue;
    }
    const Slab& sl = slabs_[k];
    const int g = slot_geom_[k];
    for (int a = 0; a < 3; ++a) {
      m_->geom_size[3 * g + a] = sl.half[a];
      pos[a] = sl.centre[a];
    }
    m_->geom_rbound[g] = sl.half.norm();
    const Eigen::Vector4d q = sl.quaternion();
    for (int a = 0; a < 4; ++a) quat[a] = q[a];
  }
}

LocomotionEnv::~LocomotionEnv() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void LocomotionEnv::set_fixed_command(std::optional<Twist2> cmd) {
  fixed_command_ = cmd;
  if (cmd) gait_.set_command(*cmd);
}

std::optional<LocomotionEpisode> LocomotionEnv::take_finished_episode() {
  std::optional<LocomotionEpisode> out;
  out.swap(finished_);
  return out;
}

void LocomotionEnv::sample_command() {
  const LocomotionTaskConfig& t = cfg_.locomotion_task;
  if (fixed_command_) {
    gait_.set_command(*fixed_command_);
  } else if (heading_mode_) {
    update_heading_command(robot_state());
  } else if (std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < t.zero_command_prob) {
    gait_.set_command({});
  } else {
    auto u = [&](double a) { return std::uniform_real_distribution<double>(-a, a)(rng_); };
    gait_.set_command({u(t.command_max[0]), u(t.command_max[1]), u(t.command_max[2])});
  }
  std::uniform_real_distribution<double> pull(-t.pull_force_max, t.pull_force_max);
  pull_ = disturbances_ ? Eigen::Vector3d(pull(rng_), pull(rng_), 0.0) : Eigen::Vector3d::Zero();
  next_command_s_ += t.command_resample_s;
}

void LocomotionEnv::start_episode() {
  const LocomotionTaskConfig& t = cfg_.locomotion_task;
  mj_resetData(m_, d_);
  const double mu = std::uniform_real_distribution<double>(t.friction_range[0], t.friction_range[1])(rng_);
  for (int leg = 0; leg < kNumLegs; ++leg) m_->geom_friction[3 * robot_.foot_geom[leg]] = mu;
  const double yaw = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng_);
  if (!slot_geom_.empty()) place_tile();
  place_robot(d_, robot_, 0.0, 0.0, relief_height(slabs_, 0.0, 0.0) + cfg_.quadruped.stand_height + kSpawnClearance,
              yaw, gait_.nominal());
  mj_forward(m_, d_);
  gait_.reset();
  const LocomotionReliefConfig& relief = t.relief;
  heading_mode_ = false;
  if (!fixed_command_ && !fixed_tile_ && relief.enabled && relief.heading_command_prob > 0.0) {
    heading_mode_ = std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < relief.heading_command_prob;
    if (heading_mode_) {
      heading_ = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng_);
      heading_speed_ = std::uniform_real_distribution<double>(relief.heading_speed[0], relief.heading_speed[1])(rng_);
    }
  }
  steps_ = 0;
  next_command_s_ = 0.0;
  next_push_s_ = t.push_interval_s;
  sample_command();
  last_action_ = {};
  last_qd_ = {};
  return_ = 0.0;
  tracking_sum_ = 0.0;
  std::fill(term_sums_.begin(), term_sums_.end(), 0.0);
}

void LocomotionEnv::update_heading_command(const RobotState& s) {
  const LocomotionTaskConfig& t = cfg_.locomotion_task;
  const double error = wrap_angle(heading_ - s.yaw);
  const double wz = std::clamp(t.relief.heading_gain * error, -t.command_max[2], t.command_max[2]);
  gait_.set_command(
      Twist2{heading_speed_ * std::cos(heading_), heading_speed_ * std::sin(heading_), wz}.expressed_in_rotated(s.yaw));
}

void LocomotionEnv::reset(float* obs) {
  start_episode();
  observe(obs);
}

void LocomotionEnv::observe(float* obs) {
  using L = LocomotionLayout;
  const LocomotionTaskConfig& t = cfg_.locomotion_task;
  const RobotState s = robot_state();
  gait_.observe(s, obs);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto noise = [&](int at, int n, double scale) {
    for (int k = 0; k < n; ++k) obs[at + k] += static_cast<float>(scale * u(rng_));
  };
  noise(L::kLinVel, 3, t.noise_lin_vel);
  noise(L::kAngVel, 3, t.noise_ang_vel);
  noise(L::kGravity, 3, t.noise_gravity);
  noise(L::kJointPos, kNumJoints, t.noise_dof_pos);
  noise(L::kJointVel, kNumJoints, t.noise_dof_vel);
  const HeightScanConfig& scan = cfg_.quadruped.height_scan;
  if (scan.enabled) {
    height_scan(scan, cfg_.quadruped.stand_height, s, slabs_, obs + L::kScan);
    noise(L::kScan, scan.points(), t.noise_height_scan * scan.scale);  // the noise is in metres
  }
}

StepResult LocomotionEnv::step(const float* action, float* obs) {
  const LocomotionTaskConfig& t = cfg_.locomotion_task;
  StepResult r;
  std::array<float, LocomotionLayout::kActionDim> a{};
  for (int k = 0; k < LocomotionLayout::kActionDim; ++k)
    a[k] = std::isfinite(action[k]) ? std::clamp(action[k], -1.0f, 1.0f) : 0.0f;
  gait_.apply_action(a.data());
  gait_.set_relief(&slabs_);  // here, not at construction: the env may have moved since

  double torque_sq = 0.0;
  int collisions = 0;
  bool torso_contact = false;
  for (int k = 0; k < decimation_; ++k) {
    const std::array<double, kNumJoints> tau = gait_.drive(robot_state(), t.physics_dt, robot_, d_);
    for (double x : tau) torque_sq += x * x / decimation_;
    mju_zero(d_->qfrc_applied, m_->nv);
    if (pull_.squaredNorm() > 0.0) {
      mjtNum f[3] = {pull_.x(), pull_.y(), pull_.z()}, zero[3] = {0.0, 0.0, 0.0};
      mj_applyFT(m_, d_, f, zero, d_->site_xpos + 3 * mount_site_, robot_.base_body, d_->qfrc_applied);
    }
    mj_step(m_, d_);
  }
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    const int g = env_geom_[con.geom1] ? con.geom2 : con.geom1;  // the robot's geom
    if (g == robot_.torso_geom) torso_contact = true;
    if (std::find(robot_.foot_geom.begin(), robot_.foot_geom.end(), g) == robot_.foot_geom.end()) ++collisions;
  }
  last_collisions_ = collisions;
  if (state_diverged(m_, d_)) {
    ++diverged_resets_;
    finish(true, obs, r);
    r.reward = 0.0;
    return r;
  }
  ++steps_;
  const double time = episode_time();
  if (disturbances_ && time >= next_push_s_) {
    std::uniform_real_distribution<double> kick(-t.push_velocity, t.push_velocity);
    d_->qvel[robot_.free_dof] += kick(rng_);
    d_->qvel[robot_.free_dof + 1] += kick(rng_);
    next_push_s_ += t.push_interval_s;
  }

  const RobotState s = robot_state();
  const Twist2& cmd = gait_.command();
  const LocomotionRewardConfig& w = t.rewards;
  std::array<double, kNumTerms> raw{};
  const double e_lin = std::pow(cmd.vx - s.v_base_in_base.x(), 2) + std::pow(cmd.vy - s.v_base_in_base.y(), 2);
  raw[kTrackLin] = std::exp(-e_lin / w.tracking_sigma);
  raw[kTrackAng] = std::exp(-std::pow(cmd.wz - s.w_base_in_base.z(), 2) / w.tracking_sigma);
  raw[kLinVelZ] = s.v_base_in_base.z() * s.v_base_in_base.z();
  raw[kAngVelXY] = s.w_base_in_base.head<2>().squaredNorm();
  raw[kOrientation] = s.gravity_in_base.head<2>().squaredNorm();
  const double height = s.height - ground_height();  // above the ground under the hips
  raw[kBaseHeight] = std::pow(height - cfg_.quadruped.stand_height, 2);
  raw[kTorques] = torque_sq;
  for (int j = 0; j < kNumJoints; ++j) {
    raw[kDofAcc] += std::pow((s.qd[j] - last_qd_[j]) / policy_dt_, 2);
    raw[kActionRate] += std::pow(a[j] - last_action_[j], 2);
  }
  for (int k = kNumJoints; k < LocomotionLayout::kActionDim; ++k)
    raw[kActionRate] += std::pow(a[k] - last_action_[k], 2);
  raw[kCollision] = collisions;
  const bool fell = torso_contact ||
                    std::acos(std::clamp(-s.gravity_in_base.z(), -1.0, 1.0)) > cfg_.terminations.gamma ||
                    height < cfg_.terminations.T_h;
  tracking_sum_ += raw[kTrackLin];
  raw[kTermination] = fell ? 1.0 : 0.0;
  for (int k = 0; k < kNumTerms; ++k) {
    const double term = weights_[k] * raw[k] * policy_dt_;
    term_sums_[k] += term;
    if (k != kTermination) r.reward += term;
  }
  if (w.only_positive_rewards) r.reward = std::max(r.reward, 0.0);
  r.reward += weights_[kTermination] * raw[kTermination] * policy_dt_;
  return_ += r.reward;
  last_action_ = a;
  last_qd_ = s.qd;
  if (time >= next_command_s_ - 1e-9)
    sample_command();
  else if (heading_mode_)
    update_heading_command(s);

  const double reach = tile_reach(fixed_tile_ ? fixed_tile_->params.tile_size : t.relief.tile_size);
  const bool off_tile = (fixed_tile_ || t.relief.enabled) && s.xy.cwiseAbs().maxCoeff() > reach;
  if (fell || off_tile || time >= t.episode_length_s - 1e-9) {
    finish(fell, obs, r);
  } else {
    observe(obs);
  }
  return r;
}

void LocomotionEnv::finish(bool fell, float* obs, StepResult& r) {
  LocomotionEpisode e;
  e.episode_return = return_;
  e.length_s = episode_time();
  e.fell = fell;
  e.term_sums = term_sums_;
  e.level = level_;
  e.tile = tile_;
  e.mean_tracking = steps_ > 0 ? tracking_sum_ / steps_ : 0.0;
  e.heading = heading_mode_;
  e.heading_speed = heading_mode_ ? heading_speed_ : 0.0;
  e.distance_out = robot_state().xy.norm();
  finished_ = e;
  if (cfg_.locomotion_task.relief.enabled && !fixed_tile_)
    level_ = relief_next_level(cfg_.locomotion_task.relief, e, rng_);
  r.terminated = fell;
  r.time_out = !fell;
  if (auto_reset_) start_episode();
  observe(obs);
}

std::shared_ptr<const mjModel> locomotion_task_model(const Config& cfg) {
  const LocomotionTaskConfig& t = cfg.locomotion_task;
  return compile_mjcf_model(
      locomotion_task_mjcf(cfg.quadruped, cfg.system, t.physics_dt, t.payload, locomotion_relief_slots(t.relief)));
}

namespace {
std::vector<std::unique_ptr<LocomotionEnv>> make_locomotion_envs(const Config& cfg, int num_envs) {
  TANDEM_CHECK(num_envs >= 1, "a LocomotionVecEnv needs at least one env");
  const auto prototype = locomotion_task_model(cfg);
  require_memory(locomotion_env_bytes(prototype.get()) * static_cast<std::size_t>(num_envs),
                 fmt::format("a batch of {} locomotion envs", num_envs));
  std::vector<std::unique_ptr<LocomotionEnv>> envs;
  for (int i = 0; i < num_envs; ++i) envs.push_back(std::make_unique<LocomotionEnv>(cfg, prototype, i, cfg.seed));
  return envs;
}
}  // namespace

LocomotionVecEnv::LocomotionVecEnv(const Config& cfg, int num_envs, int num_threads)
    : BatchedEnv(make_locomotion_envs(cfg, num_envs), LocomotionLayout::kActionDim, num_threads) {}

}  // namespace tandem
