#pragma once
// The reward terms of paper III-F as a table of named pure functions, each paired with its weight from the
// config (the way manager-based environments declare them). A term returns its magnitude; the weight's sign
// makes it a reward (> 0) or a penalty (< 0). All quantities are in the object frame unless named otherwise.
#include <array>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/geometry.h"

namespace tandem {

/// Everything the reward terms read at one high-level step.
struct RewardState {
  Vec2 c_obj{1.0, 0.0};                         ///< command: unit direction to the next waypoint, object frame
  Twist2 v_obj_in_obj;                          ///< object twist now
  Twist2 v_obj_in_obj_prev;                     ///< object twist one high-level step earlier
  double dt_hl = 0.05;                          ///< high-level step [s]
  std::array<double, 3> d_min{};                ///< distance to the nearest obstacle of base1, base2, object [m]
  std::array<double, 6> action{};               ///< a^t: (vx, vy, wz) of base 1 then base 2, object frame
  std::array<double, 6> last_action{};          ///< a^{t-1}
  std::array<double, 3> contact_force{};        ///< per body (base1, base2, bar) [N]
  bool stand_history_full = false;              ///< T_stand increments recorded
  double stand_dx = 0.0, stand_dy = 0.0;        ///< accumulated |increments| of the object along x, y [m]
  double w_base1_z = 0.0, w_base2_z = 0.0;      ///< base yaw rates [rad/s]
  double speed_base1 = 0.0, speed_base2 = 0.0;  ///< |v_xy| of each base [m/s]
  std::array<double, 2> sideways_speed{};       ///< each base's velocity along its own y axis [m/s]
  std::array<bool, 2> on_relief{};              ///< the ground under each base is not level (relief_level_tol)
  bool goal_reached = false;                    ///< this step reached the episode's last waypoint
  double goal_distance = 0.0;                   ///< from the object to the episode's last waypoint [m]
  double goal_yaw_weight = 0.0;                 ///< observation.goal_yaw's a in [0, 1] (0 without it)
  double goal_yaw_error = 0.0;                  ///< its dpsi = psi_fit - psi_obj [rad]
  double base_safety_shrink = 0.0;  ///< d_s_base is lowered by this for w_3 (rewards.goal_yaw_safety_shrink) [m]
};

/// R_t = c . v_obj_xy / max(|v_obj_xy|, tracking_min_speed)  (w_1).
double tracking_command(const RewardState& s, const RewardConfig& cfg);
/// R_a = (|atan2(c_y, c_x)| - pi/2)^2: zero when the bar (object y) lies along the command  (w_2).
double align_object_to_command(const RewardState& s, const RewardConfig& cfg);
/// P_dist = sum over base1, base2, object of exp(-alpha (d_min_i - d_s_i)) where d_min_i < delta  (w_3); each base's
/// d_s_i is d_s_base - base_safety_shrink.
double distance_from_obstacles(const RewardState& s, const RewardConfig& cfg);
/// P_int = exp(|a_2 - a_5| - 1): the two bases pulling apart along the bar  (w_4).
double internal_forces(const RewardState& s, const RewardConfig& cfg);
/// P_C: bodies whose contact force exceeds the threshold (count) or the sum of those forces (force)  (w_5).
double undesired_contacts(const RewardState& s, const RewardConfig& cfg);
/// P_stand = exp(-beta sqrt(Dx^2 + Dy^2)) when Dx < tau and Dy < tau over the last T_stand steps  (w_6).
double stand_in_place(const RewardState& s, const RewardConfig& cfg);
/// P_obj_acc = |dv_obj/dt|^2 over (v_x, v_y, w_z)  (w_7).
double object_acceleration(const RewardState& s, const RewardConfig& cfg);
/// P_a_rate = |a^{t-1} - a^t|  (w_8).
double action_rate(const RewardState& s, const RewardConfig& cfg);
/// P_ang_vel = w_base1_z^2 + w_base2_z^2  (w_9).
double base_angular_velocity(const RewardState& s, const RewardConfig& cfg);
/// Ours: the squared action rate |a_t-1 - a_t|^2 (smooth commands), and |a_t|^2 (commands off the bounds).
double action_rate_sq(const RewardState& s, const RewardConfig& cfg);
double action_l2(const RewardState& s, const RewardConfig& cfg);
/// Ours: P_walk = max(0, (|v_base1_xy| + |v_base2_xy|) / 2 - |v_obj_xy|): the robots walking more than the object
/// (turning the bar in place, swinging it): the rate at which the agents' mean path outgrows the object's.
double agent_walk(const RewardState& s, const RewardConfig& cfg);
/// Ours: P_sideways = sum over the bases whose ground is not level of v_y,base_i^2: stairs and ramps taken sideways,
/// which the reduced-order bases do as easily as head-on and the legged robots fall on.
double relief_sideways(const RewardState& s, const RewardConfig& cfg);
/// Ours: R_goal = 1 on the step that reaches the last waypoint, else 0 (a one-off bonus: w_goal x dt_hl with
/// scale_by_dt). Without it the paper's rewards pay nothing for ending an episode at its goal.
double goal_reached(const RewardState& s, const RewardConfig& cfg);
/// Ours: P_abreast = min(|theta|, pi - |theta|)^2, theta = atan2(c_y, c_x), with the object within
/// abreast_goal_radius of its last waypoint, else 0: near the goal the bar should lie across the command (abreast),
/// the pose in which the object gets nearest a wall ahead; the paper's w_2 pays the opposite (single file).
double abreast_near_goal(const RewardState& s, const RewardConfig& cfg);
/// Ours: P_goal_yaw = a (1 - cos 2 dpsi) / 2 (observation.goal_yaw's a and dpsi): 0 with the bar at the yaw the next
/// waypoint leaves room for or turned by pi, a across it; nothing where the waypoint constrains no yaw (a = 0).
double goal_yaw_alignment(const RewardState& s, const RewardConfig& cfg);

/// One row of the reward table.
struct RewardTerm {
  std::string name;    ///< e.g. "tracking_command"
  std::string symbol;  ///< the paper's weight, e.g. "w_1"
  double weight = 0.0;
  double (*fn)(const RewardState&, const RewardConfig&) = nullptr;
};

/// The paper's nine terms with their weights from `cfg`, in the paper's order.
std::vector<RewardTerm> make_reward_terms(const RewardConfig& cfg);

/// Evaluates every term: writes weight * value (times dt_hl when cfg.scale_by_dt) into `out` (one per
/// term) and returns their sum.
double evaluate_rewards(const std::vector<RewardTerm>& terms, const RewardState& s, const RewardConfig& cfg,
                        double* out);

}  // namespace tandem
