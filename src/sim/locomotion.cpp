#include "sim/locomotion.h"

#include <algorithm>

#include "core/error.h"

namespace tandem {

double lag_step(double x, double target, double tau, double rate_limit, double dt) {
  const double gain = tau > 0.0 ? std::min(1.0, dt / tau) : 1.0;
  const double max_delta = rate_limit * dt;
  return x + std::clamp(gain * (target - x), -max_delta, max_delta);
}

void ReducedOrderModel::reset(World& world) {
  target_ = {};
  tracked_ = {};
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
}

void ReducedOrderModel::pre_physics_step(World& world, double dt) {
  for (int i = 0; i < 2; ++i) {
    Twist2& c = tracked_[i];
    c.vx = lag_step(c.vx, target_[i].vx, cfg_.lag_tau_lin, cfg_.acc_limit_lin, dt);
    c.vy = lag_step(c.vy, target_[i].vy, cfg_.lag_tau_lin, cfg_.acc_limit_lin, dt);
    c.wz = lag_step(c.wz, target_[i].wz, cfg_.lag_tau_ang, cfg_.acc_limit_ang, dt);
    const double yaw = world.base_pose(i).yaw;
    world.set_base_velocity_target(i, rotate(c.linear(), yaw), c.wz);
  }
}

std::unique_ptr<LocomotionModel> make_locomotion_model(const LocomotionConfig& cfg) {
  if (cfg.model == "reduced_order") return std::make_unique<ReducedOrderModel>(cfg);
  panic("unknown locomotion model '" + cfg.model + "' passed config validation");
}

}  // namespace tandem
