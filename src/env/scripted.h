#pragma once
// A scripted controller for demos and smoke tests, reading only the policy's observation: the object
// heads for the command at a set speed, turns the bar along it, and is pushed away from the obstacles it
// sees in the height map by a potential field. It is a baseline to look at, not the paper's policy.
#include <array>

#include "config/config.h"
#include "core/geometry.h"
#include "env/observation.h"

namespace tandem {

/// Base velocities (object frame, the action layout) that move the system as one rigid body with object
/// twist `v_obj_in_obj`, each base yawing at w_z - k_psi * psi_obj_base_i to face object +x.
std::array<double, 6> rigid_body_action(const Twist2& v_obj_in_obj, double L, double psi_obj_base1,
                                        double psi_obj_base2, double k_psi);

/// The scripted controller.
class ScriptedController {
 public:
  ScriptedController(const ScriptedConfig& cfg, const ObsLayout& layout, const ActionConfig& action, double L);
  /// The action for one observation, clamped to [v_min, v_max].
  std::array<float, 6> act(const float* obs) const;

 private:
  ScriptedConfig cfg_;
  ObsLayout layout_;
  ActionConfig action_;
  double L_;
};

}  // namespace tandem
