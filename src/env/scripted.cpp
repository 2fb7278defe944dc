#include "env/scripted.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tandem {

std::array<double, 6> rigid_body_action(const Twist2& v, double L, double psi1, double psi2, double k_psi) {
  // Base i sits at (0, y_i) in the object frame: v_i = v + w_z x r_i = (v_x - w_z y_i, v_y).
  const double y1 = -0.5 * L, y2 = 0.5 * L;
  return {v.vx - v.wz * y1, v.vy, v.wz - k_psi * psi1, v.vx - v.wz * y2, v.vy, v.wz - k_psi * psi2};
}

ScriptedController::ScriptedController(const ScriptedConfig& cfg, const ObsLayout& layout, const ActionConfig& action,
                                       double L)
    : cfg_(cfg), layout_(layout), action_(action), L_(L) {}

std::array<float, 6> ScriptedController::act(const float* obs) const {
  const Vec2 c(obs[ObsLayout::kCommand], obs[ObsLayout::kCommand + 1]);
  Vec2 v = cfg_.speed * c;
  // Repulsion: every obstacle cell within reach of the object or a mount pushes the system away.
  const std::array<Vec2, 3> anchors = {Vec2(0.0, -0.5 * L_), Vec2(0.0, 0.0), Vec2(0.0, 0.5 * L_)};
  double torque = 0.0;
  for (int i = 0; i < layout_.nx; ++i)
    for (int j = 0; j < layout_.ny; ++j) {
      if (obs[ObsLayout::kHeightMap + i * layout_.ny + j] < cfg_.obstacle_height) continue;
      const Vec2 p = layout_.point_in_obj(i, j);
      for (const Vec2& a : anchors) {
        const Vec2 d = a - p;
        const double r = d.norm();
        if (r >= cfg_.influence_radius || r < 1e-6) continue;
        const Vec2 f = cfg_.repulsion_gain * (1.0 / r - 1.0 / cfg_.influence_radius) / (r * r) * d.normalized();
        v += f;
        torque += a.x() * f.y() - a.y() * f.x();
      }
    }
  if (v.norm() > cfg_.speed) v *= cfg_.speed / v.norm();
  double wz = torque;
  if (cfg_.align_bar) {
    const double theta = std::atan2(c.y(), c.x());
    const double target = (theta >= 0.0 ? 0.5 : -0.5) * std::numbers::pi;
    wz += -cfg_.k_align * (target - theta);
  }
  const auto a = rigid_body_action({v.x(), v.y(), wz}, L_, obs[ObsLayout::kPsi1], obs[ObsLayout::kPsi2], cfg_.k_psi);
  std::array<float, 6> out{};
  for (int k = 0; k < 6; ++k) out[k] = static_cast<float>(std::clamp(a[k], action_.v_min, action_.v_max));
  return out;
}

}  // namespace tandem
