#pragma once
// Physics sections of the config: the carried system, the MuJoCo step, the low level (reduced-order or full-body) and the legged robot.
// The struct holds no defaults: configs/paper.yaml does (every key is required), the reader below checks ranges.
#include <string>

namespace tandem {

class YamlMap;

/// The carried system: bar length L and the robots' planar footprint and masses.
struct SystemConfig {
  double L;               ///< bar length between the two spherical joints [m]
  double bar_radius;      ///< bar capsule radius [m]
  double bar_mass;        ///< [kg]
  double bar_height;      ///< height of the bar axis above ground [m]
  double base_length;     ///< robot footprint along base x [m]
  double base_width;      ///< robot footprint along base y [m]
  double base_height;     ///< height of the base centre above ground [m]
  double base_thickness;  ///< vertical size of the base collision box [m]
  double base_mass;       ///< [kg]
};

/// Simulation: physics step, high-level rate, obstacle slots of the MuJoCo world.
struct SimConfig {
  double dt;                 ///< physics step [s]
  double hl_rate_hz;         ///< high-level policy rate [Hz]
  int box_slots;             ///< box geoms in each world, filled with the obstacles nearest the system
  double near_field_radius;  ///< obstacles within this distance of the object get a slot [m]
  double contact_friction;   ///< sliding friction between the system and obstacles
  int decimation() const;    ///< physics steps per high-level step
};

/// The full-body robot (ours, ANYmal-class): a box torso, three-joint legs (HAA about base x, HFE and KFE
/// about the leg's y) with foot spheres, a post on the torso ending in the bar's spherical joint, and the
/// joint-space PD controller with torque limits that tracks joint position targets.
struct QuadrupedConfig {
  double stand_height;                      ///< nominal height of the base origin (HAA joints) above ground [m]
  double torso_mass;                        ///< [kg]
  double torso_size[3];                     ///< torso box, full sizes along base x, y, z [m]
  double hip_x, hip_y;                      ///< HAA joint position in the base frame (+-) [m]
  double hip_offset;                        ///< lateral offset of the HFE from the HAA, outward [m]
  double thigh_length, shank_length;        ///< [m]
  double hip_mass, thigh_mass, shank_mass;  ///< per leg [kg] (the foot is in the shank)
  double link_radius;                       ///< thigh and shank capsule radius [m]
  double foot_radius;                       ///< [m]
  double foot_friction;                     ///< foot-ground sliding friction
  double haa_range;                         ///< |HAA| limit [rad]
  double hfe_range[2];                      ///< HFE limits [rad] (+: thigh back)
  double kfe_range[2];                      ///< KFE limits [rad] (knees bend backward, always negative)
  double armature;                          ///< reflected rotor inertia per joint [kg m^2]
  double joint_damping;                     ///< passive joint damping [N m s/rad]
  double kp, kd;                            ///< PD gains [N m/rad, N m s/rad]
  double torque_limit;                      ///< |tau| per joint [N m]
  double mount_mass;                        ///< the post on the torso [kg]
  double mount_roll_pitch_limit;            ///< |roll|, |pitch| of the bar's spherical joint relative to the base [rad]
  double mount_damping;                     ///< damping of the spherical joint's roll and pitch [N m s/rad]
};

/// The foot-trajectory generator of the locomotion policy: a phase per leg advancing at the stride frequency
/// plus the policy's per-leg offset, trotting offsets, a cubic swing-height curve and a command-driven step.
struct GaitConfig {
  double frequency;         ///< nominal stride frequency f_0 [Hz]
  double swing_height;      ///< apex of the swing-height curve [m]
  double phase_offsets[4];  ///< LF, RF, LH, RH [rad] (trot)
  double step_gain;         ///< step length = step_gain * commanded foot velocity * stance time
  double feedback_gain;     ///< Raibert placement: a swing foot lands this x (v - v_cmd) further [s]
  double feedback_limit;    ///< bound of that offset per axis [m]
  double residual_scale;    ///< joint-position residual per unit action [rad]
  double frequency_scale;   ///< per-leg frequency offset per unit action [Hz]
  double policy_dt;         ///< locomotion policy period [s] (50 Hz); a whole number of physics steps
};

/// Per-episode randomization of the reduced-order low level and a command latency (ours): each episode draws
/// its lags, rate limits, a scale of the tracking noise and a latency uniformly from these ranges.
struct LowLevelRandomization {
  bool enabled;
  double lag_tau_lin[2], lag_tau_ang[2];      ///< [s]
  double acc_limit_lin[2], acc_limit_ang[2];  ///< [m/s^2, rad/s^2]
  double cmd_noise_scale[2];                  ///< multiplies cmd_noise_lin and cmd_noise_ang
  double latency_s[2];                        ///< the command reaches the low level this late [s]
};

/// Which low level moves the bases: planar bases with tracking dynamics, or two simulated legged robots.
enum class LocomotionFidelity { kReducedOrder, kFullBody };
/// The YAML name of a fidelity: "reduced_order" or "full_body".
const char* to_string(LocomotionFidelity f);

/// The low level (docs/design.md): "reduced_order" (planar bases) or "full_body" (two legged robots
/// driven by the frozen locomotion policy `policy`).
struct LocomotionConfig {
  LocomotionFidelity model;
  std::string policy;  ///< frozen locomotion actor of the full-body model
  /// Full body: the high level's commands pass this first-order lag [s] and rate limits before the locomotion
  /// policy (0: none); the high level changes commands at 20 Hz, the locomotion policy was trained on smooth ones.
  double command_filter_tau;
  double command_filter_acc_lin, command_filter_acc_ang;  ///< [m/s^2, rad/s^2]
  double lag_tau_lin, lag_tau_ang;                        ///< first-order command lag [s]
  double acc_limit_lin, acc_limit_ang;                    ///< limit on the tracked command's rate [m/s^2, rad/s^2]
  double kv_lin, kv_ang;                                  ///< velocity-tracking gains [N/(m/s), N m/(rad/s)]
  double force_limit, torque_limit;                       ///< [N, N m]
  double cmd_noise_lin, cmd_noise_ang;                    ///< std of tracking noise per high-level step
  LowLevelRandomization randomization;
};

/// Reads and range-checks the `system` section; a bad value is a UserError naming file, line and key.
SystemConfig read_system(const YamlMap& m);
/// Reads and range-checks the `sim` section; a bad value is a UserError naming file, line and key.
SimConfig read_sim(const YamlMap& m);
/// Reads and range-checks the `locomotion` section; a bad value is a UserError naming file, line and key.
LocomotionConfig read_locomotion(const YamlMap& m);
/// Reads and range-checks the `quadruped` section; a bad value is a UserError naming file, line and key.
QuadrupedConfig read_quadruped(const YamlMap& m);
/// Reads and range-checks the `gait` section; a bad value is a UserError naming file, line and key.
GaitConfig read_gait(const YamlMap& m);

}  // namespace tandem
