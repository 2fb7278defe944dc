#include "sim/locomotion.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>

#include "core/error.h"
#include "terrain/terrain.h"

namespace tandem {

double lag_step(double x, double target, double tau, double rate_limit, double dt) {
  const double gain = tau > 0.0 ? std::min(1.0, dt / tau) : 1.0;
  const double max_delta = rate_limit * dt;
  return x + std::clamp(gain * (target - x), -max_delta, max_delta);
}

GroundUnderBase ground_under_base(const HeightGrid& ground, const SE2& base, const LowLevelRelief& cfg) {
  GroundUnderBase g;
  const double p = cfg.probe;
  const Vec2 c = base.position(), ax = rotate({1.0, 0.0}, base.yaw), ay = rotate({0.0, 1.0}, base.yaw);
  const auto h = [&](const Vec2& q) { return static_cast<double>(ground.sample(q.x(), q.y())); };
  // The gradient in the base frame from the probe's four ends.
  const double gx = (h(c + p * ax) - h(c - p * ax)) / (2.0 * p), gy = (h(c + p * ay) - h(c - p * ay)) / (2.0 * p);
  g.grade = std::hypot(gx, gy);
  if (g.grade <= std::tan(cfg.slope_min_deg * M_PI / 180.0) || g.grade == 0.0) return GroundUnderBase{};
  g.uphill = (gx * ax + gy * ay) / g.grade;
  g.sideways = gy * gy / (g.grade * g.grade);
  const int n = std::max(2, static_cast<int>(std::ceil(2.0 * p / ground.resolution())));
  double largest = 0.0, sum = 0.0, prev = h(c - p * g.uphill);
  for (int k = 1; k <= n; ++k) {
    const double z = h(c + (-p + 2.0 * p * k / n) * g.uphill), jump = std::abs(z - prev);
    largest = std::max(largest, jump);
    sum += jump;
    prev = z;
  }
  g.kind = largest > cfg.riser_min && largest > 2.0 * sum / n ? GroundKind::kStairs : GroundKind::kSlope;
  return g;
}

ReliefEffect relief_effect(const GroundUnderBase& g, const Vec2& v_world, const LowLevelRelief& cfg) {
  const auto blend = [&](const double* pair) { return (1.0 - g.sideways) * pair[0] + g.sideways * pair[1]; };
  switch (g.kind) {
    case GroundKind::kFlat: return {};
    case GroundKind::kSlope: return {blend(cfg.slope_gain), blend(cfg.slope_fall_per_m)};
    case GroundKind::kStairs: {
      const int at = v_world.dot(g.uphill) >= 0.0 ? 0 : 2;
      return {blend(cfg.stairs_gain + at), blend(cfg.stairs_fall_per_m + at)};
    }
  }
  panic("relief_effect: unknown ground kind");
}

std::array<double, 3> governor_envelope(const GroundUnderBase& g, const ReliefGovernor& cfg) {
  constexpr double kNone = std::numeric_limits<double>::infinity();
  if (g.kind == GroundKind::kFlat) return {kNone, kNone, kNone};
  const double* m = g.kind == GroundKind::kSlope ? cfg.slope_command_max : cfg.stairs_command_max;
  return {m[0], m[1], m[2]};
}

double stairs_align_rate(const GroundUnderBase& g, double yaw, const ReliefGovernor& cfg) {
  const double up = std::atan2(g.uphill.y(), g.uphill.x());
  const double to_up = wrap_angle(up - yaw), to_down = wrap_angle(up + M_PI - yaw);
  return cfg.align_gain * (std::abs(to_up) <= std::abs(to_down) ? to_up : to_down);
}

Twist2 govern_command(const Twist2& cmd, const std::array<double, 3>& e) {
  return {std::clamp(cmd.vx, -e[0], e[0]), std::clamp(cmd.vy, -e[1], e[1]), std::clamp(cmd.wz, -e[2], e[2])};
}

std::array<GroundUnderBase, 2> LocomotionModel::ground_under_bases(const World& world,
                                                                   const LowLevelRelief& cfg) const {
  TANDEM_CHECK(ground_ != nullptr, "ground_under_bases needs a ground");
  return {ground_under_base(*ground_, world.base_pose(0), cfg), ground_under_base(*ground_, world.base_pose(1), cfg)};
}

void LocomotionModel::govern(const World& world, const ReliefGovernor& cfg, const std::array<GroundUnderBase, 2>& g,
                             std::array<Twist2, 2>& cmd) {
  std::array<std::array<double, 3>, 2> e;
  for (int i = 0; i < 2; ++i) {
    e[i] = governor_envelope(g[i], cfg);
    if (g[i].kind == GroundKind::kStairs && cfg.align_gain > 0.0)
      cmd[i].wz = stairs_align_rate(g[i], world.base_pose(i).yaw, cfg);
  }
  if (cfg.coupled)
    for (int k = 0; k < 3; ++k) e[0][k] = e[1][k] = std::min(e[0][k], e[1][k]);
  for (int i = 0; i < 2; ++i) cmd[i] = govern_command(cmd[i], e[i]);
}

LowLevelDraw draw_low_level(const LowLevelRandomization& r, std::mt19937& rng) {
  const auto uniform = [&](const double(&range)[2]) {
    return std::uniform_real_distribution<double>(range[0], std::nextafter(range[1], range[1] + 1.0))(rng);
  };
  LowLevelDraw d;
  d.lag_tau_lin = uniform(r.lag_tau_lin);
  d.lag_tau_ang = uniform(r.lag_tau_ang);
  d.acc_limit_lin = uniform(r.acc_limit_lin);
  d.acc_limit_ang = uniform(r.acc_limit_ang);
  d.cmd_noise_scale = uniform(r.cmd_noise_scale);
  d.latency_s = uniform(r.latency_s);
  return d;
}

void ReducedOrderModel::set_parameters(const LowLevelDraw& d) {
  cfg_.lag_tau_lin = d.lag_tau_lin;
  cfg_.lag_tau_ang = d.lag_tau_ang;
  cfg_.acc_limit_lin = d.acc_limit_lin;
  cfg_.acc_limit_ang = d.acc_limit_ang;
  cfg_.cmd_noise_lin = d.cmd_noise_scale * nominal_.cmd_noise_lin;
  cfg_.cmd_noise_ang = d.cmd_noise_scale * nominal_.cmd_noise_ang;
}

void ReducedOrderModel::reset(World& world) {
  target_ = {};
  tracked_ = {};
  effect_ = {};
  ground_stale_ = true;
  threshold_drawn_ = false;
  hazard_ = 0.0;
  fallen_ = false;
  for (int i = 0; i < 2; ++i) world.set_base_velocity_target(i, Vec2::Zero(), 0.0);
}

void ReducedOrderModel::set_command(const std::array<Twist2, 2>& cmd_in_base, std::mt19937& rng) {
  std::normal_distribution<double> n_lin(0.0, 1.0);
  for (int i = 0; i < 2; ++i) {
    target_[i] = cmd_in_base[i];
    target_[i].vx += cfg_.cmd_noise_lin * n_lin(rng);
    target_[i].vy += cfg_.cmd_noise_lin * n_lin(rng);
    target_[i].wz += cfg_.cmd_noise_ang * n_lin(rng);
  }
  if (relief_on() && !threshold_drawn_) {
    fall_threshold_ = std::exponential_distribution<double>(1.0)(rng);
    threshold_drawn_ = true;
  }
  ground_stale_ = true;
}

void ReducedOrderModel::pre_physics_step(World& world, double dt) {
  // The ground under the bases, read once per command for both the governor and the relief model.
  std::array<GroundUnderBase, 2> g{};
  if (ground_stale_ && ground_ != nullptr && (cfg_.relief.enabled || cfg_.governor.enabled)) {
    g = ground_under_bases(world, cfg_.relief);
    if (cfg_.governor.enabled) govern(world, cfg_.governor, g, target_);
  }
  for (int i = 0; i < 2; ++i) {
    Twist2& c = tracked_[i];
    c.vx = lag_step(c.vx, target_[i].vx, cfg_.lag_tau_lin, cfg_.acc_limit_lin, dt);
    c.vy = lag_step(c.vy, target_[i].vy, cfg_.lag_tau_lin, cfg_.acc_limit_lin, dt);
    c.wz = lag_step(c.wz, target_[i].wz, cfg_.lag_tau_ang, cfg_.acc_limit_ang, dt);
    const SE2 pose = world.base_pose(i);
    const Vec2 v_world = rotate(c.linear(), pose.yaw);
    if (relief_on() && ground_stale_) effect_[i] = relief_effect(g[i], v_world, cfg_.relief);
    hazard_ += effect_[i].fall_per_m * v_world.norm() * dt;
    world.set_base_velocity_target(i, effect_[i].gain * v_world, c.wz);
  }
  ground_stale_ = false;
  if (threshold_drawn_ && hazard_ > fall_threshold_) fallen_ = true;
}

FullBodyModel::FullBodyModel(const WorldSpec& spec, const GaitConfig& gait, std::shared_ptr<const MlpPolicy> policy)
    : policy_(std::move(policy)),
      cfg_(spec.locomotion),
      gait_{GaitController(spec.quadruped, gait), GaitController(spec.quadruped, gait)},
      decimation_(static_cast<int>(std::lround(gait.policy_dt / spec.dt))),
      scan_(spec.quadruped.height_scan),
      stand_height_(spec.quadruped.stand_height) {
  TANDEM_CHECK(policy_ != nullptr, "a full-body model needs a locomotion policy");
  TANDEM_CHECK(policy_->obs_dim() == LocomotionLayout::obs_dim(scan_), "the locomotion policy's layout was checked");
  obs_.assign(static_cast<std::size_t>(policy_->obs_dim()), 0.0f);
  TANDEM_CHECK(decimation_ >= 1, "gait.policy_dt below sim.dt passed validation");
}

void FullBodyModel::reset(World& world) {
  TANDEM_CHECK(world.full_body(), "FullBodyModel drives the full-body world only");
  for (GaitController& g : gait_) g.reset();
  target_ = {};
  filtered_ = {};
  step_ = 0;
}

void FullBodyModel::set_command(const std::array<Twist2, 2>& cmd_in_base, std::mt19937& /*rng*/) {
  target_ = cmd_in_base;
  governed_ = false;
}

void FullBodyModel::pre_physics_step(World& world, double dt) {
  const mjModel* m = world.model();
  mjData* d = world.data();
  if (!governed_ && ground_ != nullptr && cfg_.governor.enabled)
    govern(world, cfg_.governor, ground_under_bases(world, cfg_.relief), target_);
  governed_ = true;
  std::array<float, LocomotionLayout::kActionDim> action{};
  for (int i = 0; i < 2; ++i) {
    Twist2& c = filtered_[i];
    c.vx = lag_step(c.vx, target_[i].vx, cfg_.command_filter_tau, cfg_.command_filter_acc_lin, dt);
    c.vy = lag_step(c.vy, target_[i].vy, cfg_.command_filter_tau, cfg_.command_filter_acc_lin, dt);
    c.wz = lag_step(c.wz, target_[i].wz, cfg_.command_filter_tau, cfg_.command_filter_acc_ang, dt);
    const RobotIndex& r = world.robot(i);
    const RobotState s = read_robot_state(m, d, r);
    if (step_ % decimation_ == 0) {
      gait_[i].set_command(c);
      gait_[i].observe(s, obs_.data());
      if (scan_.enabled)
        height_scan(scan_, stand_height_, s, world.spec().relief, obs_.data() + LocomotionLayout::kScan);
      policy_->act(obs_.data(), action.data());
      gait_[i].apply_action(action.data());
    }
    gait_[i].set_relief(&world.spec().relief);
    gait_[i].drive(s, dt, r, d);
  }
  ++step_;
}

std::shared_ptr<const MlpPolicy> load_locomotion_policy(const std::string& path, const HeightScanConfig& scan) {
  static std::mutex mu;
  static std::map<std::string, std::shared_ptr<const MlpPolicy>> cache;
  std::lock_guard<std::mutex> lock(mu);
  auto it = cache.find(path);
  std::shared_ptr<const MlpPolicy> p =
      it != cache.end() ? it->second : std::make_shared<const MlpPolicy>(MlpPolicy::load(path));
  const std::string want = LocomotionLayout::id(scan);
  if (p->layout_id != want || p->obs_dim() != LocomotionLayout::obs_dim(scan) ||
      p->action_dim() != LocomotionLayout::kActionDim) {
    const bool other_scan = p->layout_id.rfind("locomotion-", 0) == 0;
    throw UserError(fmt::format("{}: a policy for '{}' ({} -> {}), not the locomotion layout '{}'{}", path,
                                p->layout_id, p->obs_dim(), p->action_dim(), want,
                                other_scan ? " of this config's quadruped.height_scan (pass the config it was trained "
                                             "with: a blind policy wants height_scan.enabled false)"
                                           : ""));
  }
  cache.emplace(path, p);
  return p;
}

std::unique_ptr<LocomotionModel> make_locomotion_model(const WorldSpec& spec, const GaitConfig& gait) {
  switch (spec.locomotion.model) {
    case LocomotionFidelity::kReducedOrder: return std::make_unique<ReducedOrderModel>(spec.locomotion);
    case LocomotionFidelity::kFullBody:
      return std::make_unique<FullBodyModel>(
          spec, gait, load_locomotion_policy(spec.locomotion.policy, spec.quadruped.height_scan));
  }
  panic("unknown locomotion fidelity");
}

}  // namespace tandem
