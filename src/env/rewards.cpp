#include "env/rewards.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tandem {

double tracking_command(const RewardState& s, const RewardConfig& cfg) {
  const Vec2 v = s.v_obj_in_obj.linear();
  return s.c_obj.dot(v) / std::max(v.norm(), cfg.tracking_min_speed);
}

double align_object_to_command(const RewardState& s, const RewardConfig&) {
  const double e = std::abs(std::atan2(s.c_obj.y(), s.c_obj.x())) - 0.5 * std::numbers::pi;
  return e * e;
}

double distance_from_obstacles(const RewardState& s, const RewardConfig& cfg) {
  const double d_s_base = cfg.d_s_base - s.base_safety_shrink;
  const std::array<double, 3> d_s = {d_s_base, d_s_base, cfg.d_s_obj};
  double p = 0.0;
  for (int i = 0; i < 3; ++i)
    if (s.d_min[i] < cfg.delta) p += std::min(std::exp(-cfg.alpha * (s.d_min[i] - d_s[i])), cfg.distance_penalty_cap);
  return p;
}

double internal_forces(const RewardState& s, const RewardConfig&) {
  // The paper's a_2 and a_5 (1-based): the object-frame y velocities of base 1 and base 2.
  return std::exp(std::abs(s.action[1] - s.action[4]) - 1.0);
}

double undesired_contacts(const RewardState& s, const RewardConfig& cfg) {
  double p = 0.0;
  for (double f : s.contact_force)
    if (f > cfg.contact_threshold) p += cfg.contact_mode == ContactMode::kCount ? 1.0 : f;
  return p;
}

double stand_in_place(const RewardState& s, const RewardConfig& cfg) {
  if (!s.stand_history_full || s.stand_dx >= cfg.tau || s.stand_dy >= cfg.tau) return 0.0;
  return std::exp(-cfg.beta * std::hypot(s.stand_dx, s.stand_dy));
}

double object_acceleration(const RewardState& s, const RewardConfig&) {
  const double ax = (s.v_obj_in_obj.vx - s.v_obj_in_obj_prev.vx) / s.dt_hl;
  const double ay = (s.v_obj_in_obj.vy - s.v_obj_in_obj_prev.vy) / s.dt_hl;
  const double aw = (s.v_obj_in_obj.wz - s.v_obj_in_obj_prev.wz) / s.dt_hl;
  return ax * ax + ay * ay + aw * aw;
}

double action_rate(const RewardState& s, const RewardConfig&) {
  double sq = 0.0;
  for (int k = 0; k < 6; ++k) sq += (s.last_action[k] - s.action[k]) * (s.last_action[k] - s.action[k]);
  return std::sqrt(sq);
}

double action_rate_sq(const RewardState& s, const RewardConfig&) {
  double sq = 0.0;
  for (int k = 0; k < 6; ++k) sq += (s.last_action[k] - s.action[k]) * (s.last_action[k] - s.action[k]);
  return sq;
}

double action_l2(const RewardState& s, const RewardConfig&) {
  double sq = 0.0;
  for (int k = 0; k < 6; ++k) sq += s.action[k] * s.action[k];
  return sq;
}

double goal_reached(const RewardState& s, const RewardConfig&) { return s.goal_reached ? 1.0 : 0.0; }

double abreast_near_goal(const RewardState& s, const RewardConfig& cfg) {
  if (s.goal_distance > cfg.abreast_goal_radius) return 0.0;
  const double t = std::abs(std::atan2(s.c_obj.y(), s.c_obj.x()));
  const double e = std::min(t, std::numbers::pi - t);
  return e * e;
}

double goal_yaw_alignment(const RewardState& s, const RewardConfig&) {
  return s.goal_yaw_weight * 0.5 * (1.0 - std::cos(2.0 * s.goal_yaw_error));
}

double agent_walk(const RewardState& s, const RewardConfig&) {
  const double v_obj = std::hypot(s.v_obj_in_obj.vx, s.v_obj_in_obj.vy);
  return std::max(0.0, 0.5 * (s.speed_base1 + s.speed_base2) - v_obj);
}

double relief_sideways(const RewardState& s, const RewardConfig&) {
  double sum = 0.0;
  for (int i = 0; i < 2; ++i) sum += s.on_relief[i] ? s.sideways_speed[i] * s.sideways_speed[i] : 0.0;
  return sum;
}

double base_angular_velocity(const RewardState& s, const RewardConfig&) {
  return s.w_base1_z * s.w_base1_z + s.w_base2_z * s.w_base2_z;
}

std::vector<RewardTerm> make_reward_terms(const RewardConfig& c) {
  return {
      {"tracking_command", "w_1", c.w_1, &tracking_command},
      {"align_object_to_command", "w_2", c.w_2, &align_object_to_command},
      {"distance_from_obstacles", "w_3", c.w_3, &distance_from_obstacles},
      {"internal_forces", "w_4", c.w_4, &internal_forces},
      {"undesired_contacts", "w_5", c.w_5, &undesired_contacts},
      {"stand_in_place", "w_6", c.w_6, &stand_in_place},
      {"object_acceleration", "w_7", c.w_7, &object_acceleration},
      {"action_rate", "w_8", c.w_8, &action_rate},
      {"base_angular_velocity", "w_9", c.w_9, &base_angular_velocity},
      {"action_rate_sq", "w_action_rate_sq", c.w_action_rate_sq, &action_rate_sq},
      {"action_l2", "w_action_l2", c.w_action_l2, &action_l2},
      {"agent_walk", "w_walk", c.w_walk, &agent_walk},
      {"relief_sideways", "w_relief_sideways", c.w_relief_sideways, &relief_sideways},
      {"goal_reached", "w_goal", c.w_goal, &goal_reached},
      {"abreast_near_goal", "w_abreast", c.w_abreast, &abreast_near_goal},
      {"goal_yaw_alignment", "w_goal_yaw", c.w_goal_yaw, &goal_yaw_alignment},
  };
}

double evaluate_rewards(const std::vector<RewardTerm>& terms, const RewardState& s, const RewardConfig& cfg,
                        double* out) {
  const double scale = cfg.scale_by_dt ? s.dt_hl : 1.0;
  double total = 0.0;
  for (std::size_t k = 0; k < terms.size(); ++k) {
    out[k] = terms[k].weight * terms[k].fn(s, cfg) * scale;
    total += out[k];
  }
  return total;
}

}  // namespace tandem
