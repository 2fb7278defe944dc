#pragma once
// Physics sections of the config: the carried system, the MuJoCo step, the low level (reduced-order or full-body) and the legged robot.
// Each key is declared once, below (core/config_fields.h); configs/paper.yaml holds every value.
#include <string>
#include <vector>

#include "core/config_fields.h"

namespace tandem {

class YamlMap;

/// The bar lengths a config, a scenario, `eval --bar-length` and the Python module accept [m].
inline constexpr double kMinBarLength = 0.5;
inline constexpr double kMaxBarLength = 10.0;

// clang-format off
/// The keys of `system`, one line each (core/config_fields.h).
#define TANDEM_SYSTEM_KEYS(X) \
  X(number, L, Bound::closed(kMinBarLength, kMaxBarLength), "bar length between the two spherical joints [m]") \
  X(number, bar_radius, Bound::closed(0.005, 0.2), "bar capsule radius [m]") \
  X(number, bar_mass, Bound::closed(0.1, 100.0), "[kg]") \
  X(number, bar_height, Bound::closed(0.2, 2.0), "height of the bar axis above ground [m]") \
  X(number, base_length, Bound::closed(0.2, 2.0), "robot footprint along base x [m]") \
  X(number, base_width, Bound::closed(0.1, 1.5), "robot footprint along base y [m]") \
  X(number, base_height, Bound::closed(0.1, 1.5), "height of the base centre above ground [m]") \
  X(number, base_thickness, Bound::closed(0.05, 1.0), "vertical size of the base collision box [m]") \
  X(number, base_mass, Bound::closed(1.0, 500.0), "[kg]")
// clang-format on

/// The carried system: bar length L and the robots' planar footprint and masses.
struct SystemConfig {
  TANDEM_SYSTEM_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `sim`, one line each (core/config_fields.h).
#define TANDEM_SIM_KEYS(X) \
  X(number, dt, Bound::closed(0.0005, 0.05), "physics step [s]") \
  X(number, hl_rate_hz, Bound::closed(1.0, 200.0), "high-level policy rate [Hz]") \
  X(integer, box_slots, Bound::closed(1, 256), "box geoms in each world, filled with the obstacles nearest the system") \
  X(number, near_field_radius, Bound::left_open(0.0, 50.0), "obstacles within this distance of the object get a slot [m]") \
  X(number, contact_friction, Bound::closed(0.0, 10.0), "sliding friction between the system and obstacles")
// clang-format on

/// Simulation: physics step, high-level rate, obstacle slots of the MuJoCo world.
struct SimConfig {
  TANDEM_SIM_KEYS(TANDEM_CONFIG_MEMBER)
  int decimation() const;  ///< physics steps per high-level step
};

// clang-format off
/// The keys of `quadruped`, one line each (core/config_fields.h).
#define TANDEM_QUADRUPED_KEYS(X) \
  X(number, stand_height, Bound::closed(0.1, 2.0), "nominal height of the base origin (HAA joints) above ground [m]") \
  X(number, torso_mass, Bound::closed(1.0, 500.0), "[kg]") \
  X(array, torso_size, 3, Bound::closed(0.05, 3.0), "torso box, full sizes along base x, y, z [m]") \
  X(number, hip_x, Bound::closed(0.01, 1.5), "HAA joint position in the base frame (+-) [m]") \
  X(number, hip_y, Bound::closed(0.01, 1.0), "HAA joint position in the base frame (+-) [m]") \
  X(number, hip_offset, Bound::closed(0.0, 0.5), "lateral offset of the HFE from the HAA, outward [m]") \
  X(number, thigh_length, Bound::closed(0.05, 1.5), "[m]") \
  X(number, shank_length, Bound::closed(0.05, 1.5), "[m]") \
  X(number, hip_mass, Bound::closed(0.01, 50.0), "per leg [kg] (the foot is in the shank)") \
  X(number, thigh_mass, Bound::closed(0.01, 50.0), "per leg [kg] (the foot is in the shank)") \
  X(number, shank_mass, Bound::closed(0.01, 50.0), "per leg [kg] (the foot is in the shank)") \
  X(number, link_radius, Bound::closed(0.005, 0.3), "thigh capsule radius [m]") \
  X(number, shank_radius, Bound::closed(0.005, 0.3), "shank capsule radius, down to the top of the foot sphere [m]") \
  X(number, foot_radius, Bound::closed(0.005, 0.3), "[m]") \
  X(number, foot_friction, Bound::closed(0.01, 10.0), "foot-ground sliding friction") \
  X(number, haa_range, Bound::left_open(0.0, 3.14159), "|HAA| limit [rad]") \
  X(array, hfe_range, 2, Bound::closed(-3.14159, 3.14159), "HFE limits [rad] (+: thigh back)") \
  X(array, kfe_range, 2, Bound::closed(-3.14159, 3.14159), "KFE limits [rad] (knees bend backward, always negative)") \
  X(number, armature, Bound::closed(0.0, 10.0), "reflected rotor inertia per joint [kg m^2]") \
  X(number, joint_damping, Bound::closed(0.0, 100.0), "passive joint damping [N m s/rad]") \
  X(number, kp, Bound::left_open(0.0, 100000.0), "PD gains [N m/rad, N m s/rad]") \
  X(number, kd, Bound::closed(0.0, 10000.0), "PD gains [N m/rad, N m s/rad]") \
  X(number, torque_limit, Bound::left_open(0.0, 10000.0), "|tau| per joint [N m]") \
  X(number, mount_mass, Bound::closed(0.01, 50.0), "the post on the torso [kg]") \
  X(number, mount_roll_pitch_limit, Bound::left_open(0.0, 1.5), "|roll|, |pitch| of the bar's spherical joint relative to the base [rad]") \
  X(number, mount_damping, Bound::closed(0.0, 100.0), "damping of the spherical joint's roll and pitch [N m s/rad]")
// clang-format on

// clang-format off
/// The keys of `quadruped.height_scan`, one line each (core/config_fields.h).
#define TANDEM_HEIGHT_SCAN_KEYS(X) \
  X(flag, enabled, "the locomotion policy reads the ground's height around its base (off: blind)") \
  X(array, x, 2, Bound::closed(-3.0, 3.0), "first and last scan line along the base heading [m]") \
  X(integer, nx, Bound::closed(1, 64), "scan lines along the heading, evenly from x[0] to x[1]") \
  X(array, y, 2, Bound::closed(-3.0, 3.0), "first and last scan column across the heading [m]") \
  X(integer, ny, Bound::closed(1, 64), "scan columns, evenly from y[0] to y[1]") \
  X(number, clip, Bound::left_open(0.0, 5.0), "each height is clipped to +-clip [m]") \
  X(number, scale, Bound::left_open(0.0, 100.0), "then multiplied by this (legged_gym's obs_scales.height_measurements: 5)")
// clang-format on

/// The locomotion policy's height scan (legged_gym's measured heights, ours): the ground under a grid of points
/// in the base's heading frame (yaw only), each read as scale x (base height - stand_height - ground), so flat
/// ground reads about 0 and a step up ahead reads minus scale times its rise.
struct HeightScanConfig {
  TANDEM_HEIGHT_SCAN_KEYS(TANDEM_CONFIG_MEMBER)
  /// The readings it adds to the locomotion observation: nx * ny, or 0 when off.
  int points() const { return enabled ? nx * ny : 0; }
};

/// The full-body robot (ours, ANYmal-class): a box torso, three-joint legs (HAA about base x, HFE and KFE
/// about the leg's y) with foot spheres, a post on the torso ending in the bar's spherical joint, and the
/// joint-space PD controller with torque limits that tracks joint position targets.
struct QuadrupedConfig {
  TANDEM_QUADRUPED_KEYS(TANDEM_CONFIG_MEMBER)
  HeightScanConfig height_scan;
};

// clang-format off
/// The keys of `gait`, one line each (core/config_fields.h).
#define TANDEM_GAIT_KEYS(X) \
  X(number, frequency, Bound::left_open(0.0, 10.0), "nominal stride frequency f_0 [Hz]") \
  X(number, swing_height, Bound::closed(0.0, 0.5), "apex of the swing-height curve [m]") \
  X(flag, terrain_following, "the TG's feet follow the relief: each aims at the ground under its landing point, relative to the ground under the hips, and a swing clears the highest ground on its path") \
  X(number, terrain_offset_max, Bound::closed(0.0, 0.5), "bound of a foot's terrain offset and of a swing's extra apex [m]") \
  X(array, phase_offsets, 4, Bound::closed(-6.3, 6.3), "LF, RF, LH, RH [rad] (trot)") \
  X(number, step_gain, Bound::closed(0.0, 5.0), "step length = step_gain * commanded foot velocity * stance time") \
  X(number, feedback_gain, Bound::closed(0.0, 5.0), "Raibert placement: a swing foot lands this x (v - v_cmd) further [s]") \
  X(number, feedback_limit, Bound::closed(0.0, 1.0), "bound of that offset per axis [m]") \
  X(number, residual_scale, Bound::closed(0.0, 3.0), "joint-position residual per unit action [rad]") \
  X(number, frequency_scale, Bound::closed(0.0, 10.0), "per-leg frequency offset per unit action [Hz]") \
  X(number, policy_dt, Bound::closed(0.001, 0.2), "locomotion policy period [s] (50 Hz); a whole number of physics steps")
// clang-format on

/// The foot-trajectory generator of the locomotion policy: a phase per leg advancing at the stride frequency
/// plus the policy's per-leg offset, trotting offsets, a cubic swing-height curve and a command-driven step.
struct GaitConfig {
  TANDEM_GAIT_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `locomotion.randomization`, one line each (core/config_fields.h).
#define TANDEM_LOW_LEVEL_RANDOMIZATION_KEYS(X) \
  X(flag, enabled, "draw the low level's lag, limits, noise scale and latency per episode") \
  X(range, lag_tau_lin, Bound::closed(0.0, 10.0), "[s]") \
  X(range, lag_tau_ang, Bound::closed(0.0, 10.0), "[s]") \
  X(range, acc_limit_lin, Bound::left_open(0.0, 100.0), "[m/s^2]") \
  X(range, acc_limit_ang, Bound::left_open(0.0, 100.0), "[rad/s^2]") \
  X(range, cmd_noise_scale, Bound::closed(0.0, 10.0), "multiplies cmd_noise_lin and cmd_noise_ang") \
  X(range, latency_s, Bound::closed(0.0, 1.0), "the command reaches the low level this late [s]")
// clang-format on

/// Per-episode randomization of the reduced-order low level and a command latency (ours): each episode draws
/// its lags, rate limits, a scale of the tracking noise and a latency uniformly from these ranges.
struct LowLevelRandomization {
  TANDEM_LOW_LEVEL_RANDOMIZATION_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `locomotion.relief`, one line each (core/config_fields.h). Pairs are [head-on, sideways], quads
/// [up head-on, up sideways, down head-on, down sideways]; `tandem sysid --relief` fits them to the full body.
#define TANDEM_LOW_LEVEL_RELIEF_KEYS(X) \
  X(flag, enabled, "reduced order: relief slows the bases and trips them, by kind, heading and direction") \
  X(number, probe, Bound::left_open(0.0, 2.0), "the ground is read along each base axis this far each way [m]") \
  X(number, riser_min, Bound::left_open(0.0, 1.0), "a jump between neighbouring ground cells above this is a stair riser [m]") \
  X(number, slope_min_deg, Bound::closed(0.0, 60.0), "riser-free ground steeper than this is a slope [deg]") \
  X(array, slope_gain, 2, Bound::closed(0.0, 2.0), "speed reached per speed commanded on slopes, [head-on, sideways]") \
  X(array, slope_fall_per_m, 2, Bound::closed(0.0, 100.0), "falls per metre of commanded travel on slopes, [head-on, sideways]") \
  X(array, stairs_gain, 4, Bound::closed(0.0, 2.0), "speed reached per speed commanded on stairs, [up head-on, up sideways, down head-on, down sideways]") \
  X(array, stairs_fall_per_m, 4, Bound::closed(0.0, 100.0), "falls per metre of commanded travel on stairs, the same four")
// clang-format on

/// What relief does to the reduced-order bases (ours): each base reads the ground under it, as flat, a slope or
/// stairs, with its uphill direction; its tracked speed is scaled by the kind's gain and it falls at the kind's
/// rate per metre, each blended between head-on and sideways by sin^2 of the angle between base x and uphill.
struct LowLevelRelief {
  TANDEM_LOW_LEVEL_RELIEF_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `locomotion.governor`, one line each (core/config_fields.h). Triples are [|v_x|, |v_y|, |w_z|].
#define TANDEM_RELIEF_GOVERNOR_KEYS(X) \
  X(flag, enabled, "both fidelities: clip each base's command to the ground's envelope below before the low level") \
  X(array, slope_command_max, 3, Bound::closed(0.0, 5.0), "largest |v_x|, |v_y| [m/s], |w_z| [rad/s] a base standing on a slope is sent") \
  X(array, stairs_command_max, 3, Bound::closed(0.0, 5.0), "the same on stairs") \
  X(flag, coupled, "both bases get the tighter of their two envelopes: the bar couples them, so the one on flat ground does not push the one on stairs") \
  X(number, align_gain, Bound::closed(0.0, 20.0), "on stairs a base's w_z is this x its yaw error to the nearer of uphill and downhill, not the high level's (0: off) [1/s]")
// clang-format on

/// The relief governor (ours): a deterministic stage of the command path, in both fidelities, that clips each
/// base's command to the envelope its locomotion tolerates on the ground under it (ground_under_base with
/// `locomotion.relief`'s probe, riser_min and slope_min_deg); flat ground passes unchanged.
struct ReliefGovernor {
  TANDEM_RELIEF_GOVERNOR_KEYS(TANDEM_CONFIG_MEMBER)
};

/// Which low level moves the bases: planar bases with tracking dynamics, or two simulated legged robots.
enum class LocomotionFidelity { kReducedOrder, kFullBody };
inline constexpr ChoiceNames<LocomotionFidelity, 2> kLocomotionFidelityNames = {
    {{LocomotionFidelity::kReducedOrder, "reduced_order"}, {LocomotionFidelity::kFullBody, "full_body"}}};
/// The YAML name of a fidelity: "reduced_order" or "full_body".
const char* to_string(LocomotionFidelity f);

// clang-format off
/// The keys of `locomotion`, one line each (core/config_fields.h).
#define TANDEM_LOCOMOTION_KEYS(X) \
  X(choice, model, LocomotionFidelity, kLocomotionFidelityNames, "reduced_order: planar bases with tracking dynamics; full_body: two legged robots") \
  X(text, policy, "frozen locomotion actor of the full-body model (.mlp)") \
  X(number, command_filter_tau, Bound::closed(0.0, 10.0), "full_body: first-order lag of the high level's commands before the locomotion policy, s") \
  X(number, command_filter_acc_lin, Bound::left_open(0.0, 100.0), "[m/s^2, rad/s^2]") \
  X(number, command_filter_acc_ang, Bound::left_open(0.0, 100.0), "[m/s^2, rad/s^2]") \
  X(number, lag_tau_lin, Bound::closed(0.0, 10.0), "first-order command lag [s]") \
  X(number, lag_tau_ang, Bound::closed(0.0, 10.0), "first-order command lag [s]") \
  X(number, acc_limit_lin, Bound::left_open(0.0, 100.0), "limit on the tracked command's rate [m/s^2, rad/s^2]") \
  X(number, acc_limit_ang, Bound::left_open(0.0, 100.0), "limit on the tracked command's rate [m/s^2, rad/s^2]") \
  X(number, kv_lin, Bound::left_open(0.0, 1000000.0), "velocity-tracking gains [N/(m/s), N m/(rad/s)]") \
  X(number, kv_ang, Bound::left_open(0.0, 1000000.0), "velocity-tracking gains [N/(m/s), N m/(rad/s)]") \
  X(number, force_limit, Bound::left_open(0.0, 100000.0), "[N, N m]") \
  X(number, torque_limit, Bound::left_open(0.0, 100000.0), "[N, N m]") \
  X(number, cmd_noise_lin, Bound::closed(0.0, 5.0), "std of tracking noise per high-level step") \
  X(number, cmd_noise_ang, Bound::closed(0.0, 5.0), "std of tracking noise per high-level step")
// clang-format on

/// The low level (docs/design.md): "reduced_order" (planar bases) or "full_body" (two legged robots
/// driven by the frozen locomotion policy `policy`).
struct LocomotionConfig {
  /// Full body: the high level's commands pass this first-order lag [s] and rate limits before the locomotion
  /// policy (0: none); the high level changes commands at 20 Hz, the locomotion policy was trained on smooth ones.
  TANDEM_LOCOMOTION_KEYS(TANDEM_CONFIG_MEMBER)
  LowLevelRandomization randomization;
  LowLevelRelief relief;
  ReliefGovernor governor;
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
/// The keys of `system`, `sim`, `locomotion` (`randomization.` and `relief.` before their own), `quadruped`
/// (`height_scan.` before its own) and `gait`, for
/// `tandem check --keys`.
std::vector<ConfigKeyDoc> system_keys();
std::vector<ConfigKeyDoc> sim_keys();
std::vector<ConfigKeyDoc> locomotion_keys();
std::vector<ConfigKeyDoc> quadruped_keys();
std::vector<ConfigKeyDoc> gait_keys();

}  // namespace tandem
