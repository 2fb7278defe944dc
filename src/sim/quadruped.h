#pragma once
// The full-body robot (ours, ANYmal-class) and its locomotion controller, shared by the locomotion training
// task and the full-body world: the MJCF of one robot, leg kinematics (forward and analytic inverse), the
// periodic foot-trajectory generator (TG) whose per-leg frequency offsets and joint residuals come from the
// learned policy, the policy's observation, and the joint-space PD controller with torque limits.
//
// Leg frames: leg k's HAA joint sits at (f_k hip_x, s_k hip_y, 0) in the base frame (f = +1 front, s = +1
// left); HAA turns about base x, HFE and KFE about the leg's y. At zero angles the thigh and shank hang
// straight down; HFE > 0 swings the thigh back, KFE < 0 bends the knee backward.
#include <mujoco/mujoco.h>

#include <Eigen/Dense>

#include <array>
#include <string>
#include <vector>

#include "sim/sim_config.h"
#include "core/geometry.h"

namespace tandem {

struct Slab;

/// Legs in the order of every per-leg array: left front, right front, left hind, right hind.
enum Leg : int { kLF = 0, kRF = 1, kLH = 2, kRH = 3, kNumLegs = 4 };
inline constexpr int kNumJoints = 12;  ///< HAA, HFE, KFE per leg, leg-major
/// +1 for front legs, -1 for hind legs.
inline double leg_front_sign(int leg) { return leg < 2 ? 1.0 : -1.0; }
/// +1 for left legs, -1 for right legs.
inline double leg_side_sign(int leg) { return leg % 2 == 0 ? 1.0 : -1.0; }
/// "LF", "RF", "LH", "RH".
const char* leg_name(int leg);

/// Foot centre of `leg` relative to its HAA joint, in the base frame, at joint angles q = (HAA, HFE, KFE).
Eigen::Vector3d leg_forward_kinematics(const QuadrupedConfig& cfg, int leg, const std::array<double, 3>& q);
/// Joint angles that put the foot centre at `foot` (relative to the HAA joint, base frame), knee backward.
/// Points out of reach are pulled onto the workspace boundary; returns false when that happened.
bool leg_inverse_kinematics(const QuadrupedConfig& cfg, int leg, const Eigen::Vector3d& foot, std::array<double, 3>& q);

/// The HAA joint of `leg` in the base frame's (x, y) [m].
Eigen::Vector2d hip_in_base(const QuadrupedConfig& cfg, int leg);
/// The foot centre's nominal position relative to the HAA joint: under the HFE, base at cfg.stand_height.
Eigen::Vector3d nominal_foot(const QuadrupedConfig& cfg, int leg);
/// Joint angles of the nominal stance (every foot at nominal_foot), leg-major.
std::array<double, kNumJoints> nominal_joint_angles(const QuadrupedConfig& cfg);

/// The swing-height curve of the TG (Lee et al. 2020), phase phi in [0, 2 pi): 0 in stance (phi < pi); with
/// t = 2 (phi - pi) / pi, h (-2 t^3 + 3 t^2) for t <= 1 and h (2 t^3 - 9 t^2 + 12 t - 4) for t > 1.
double swing_height(double phi, double h);

/// MJCF of one robot's body tree: a body `base_name` (torso, post to the mount site `mount_site`) at `pos`,
/// with `base_joint` inside it (e.g. "<freejoint/>" or nothing) and `mount_children` (e.g. the bar) inside the
/// post's top body. Joint, actuator and geom names start with `prefix` ("r1_LF_HAA"). `contype`/`conaffinity`
/// are the robot geoms' collision bits.
std::string quadruped_body_mjcf(const QuadrupedConfig& cfg, const SystemConfig& sys, const std::string& prefix,
                                const std::string& base_name, const std::string& pos, const std::string& base_joint,
                                const std::string& mount_children, int contype, int conaffinity);
/// MJCF of the robot's 12 torque motors (ctrlrange = torque limit), named like its joints.
std::string quadruped_actuators_mjcf(const QuadrupedConfig& cfg, const std::string& prefix);

/// Collision bits of robot geoms and of the environment (floor, boxes): robots touch the environment, never
/// themselves or each other; the environment never touches itself.
inline constexpr int kRobotContype = 1, kRobotConaffinity = 2;
inline constexpr int kEnvironmentContype = 2, kEnvironmentConaffinity = 1;

/// MJCF of the locomotion task's world: a floor and one robot "r1_" on a free joint with `payload` kg at the
/// mount (standing for the bar), physics step `dt`, and `relief_slots` mocap box bodies "relief0".. (parked) that an
/// episode turns into its relief tile.
std::string locomotion_task_mjcf(const QuadrupedConfig& cfg, const SystemConfig& sys, double dt, double payload,
                                 int relief_slots = 0);

/// Where one robot lives in a compiled model.
struct RobotIndex {
  int base_body = -1;
  std::array<int, kNumJoints> qpos{}, dof{}, actuator{};
  std::array<int, kNumLegs> foot_geom{};
  int torso_geom = -1;
  int free_qpos = -1, free_dof = -1;  ///< the base's free joint, or -1 when the base hangs from the bar
  /// Looks up the robot whose names start with `prefix` and whose base body is `base_name`; missing names abort.
  static RobotIndex find(const mjModel* m, const std::string& prefix, const std::string& base_name);
};

/// Sets a robot at rest: the free joint (if any) at (x, y, z) with heading `yaw`, joints at `q`.
void place_robot(mjData* d, const RobotIndex& robot, double x, double y, double z, double yaw,
                 const std::array<double, kNumJoints>& q);

/// What the locomotion policy and the PD controller read of one robot, in its base frame.
struct RobotState {
  Eigen::Vector3d v_base_in_base = Eigen::Vector3d::Zero();  ///< base origin's linear velocity [m/s]
  Eigen::Vector3d w_base_in_base = Eigen::Vector3d::Zero();  ///< [rad/s]
  Eigen::Vector3d gravity_in_base{0.0, 0.0, -1.0};           ///< unit gravity direction
  std::array<double, kNumJoints> q{}, qd{};
  double height = 0.0;                           ///< base origin above the ground [m]
  double yaw = 0.0;                              ///< base heading in the world [rad]
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();  ///< base origin in the world [m]
};
/// Reads a robot's state from `d` (positions and velocities of the last mj_forward / mj_step).
RobotState read_robot_state(const mjModel* m, const mjData* d, const RobotIndex& idx);

/// The locomotion policy's interface: observation size and layout, action size.
struct LocomotionLayout {
  static constexpr int kCommand = 0;    ///< (v_x, v_y, w_z) command in the base frame
  static constexpr int kLinVel = 3;     ///< base linear velocity
  static constexpr int kAngVel = 6;     ///< base angular velocity
  static constexpr int kGravity = 9;    ///< projected gravity
  static constexpr int kJointPos = 12;  ///< q - q_nominal
  static constexpr int kJointVel = 24;
  static constexpr int kLastAction = 36;
  static constexpr int kPhase = 52;  ///< cos, sin of each leg's phase
  static constexpr int kObsDim = 60;
  static constexpr int kResidual = 0;  ///< action: 12 joint residuals, then 4 frequency offsets, in [-1, 1]
  static constexpr int kFrequency = 12;
  static constexpr int kActionDim = 16;
  static constexpr int kScan = 60;  ///< with quadruped.height_scan on, its readings follow (x-major)
  /// Stored in checkpoints and frozen policies: the blind policy's layout.
  static const char* id() { return "locomotion-v1:obs60:act16"; }
  /// The layout of a policy that reads `scan`: id() when off, else one naming the scan's grid, so that a policy
  /// is never run with a scan of another shape.
  static std::string id(const HeightScanConfig& scan);
  /// Its observation size: kObsDim plus the scan's readings.
  static int obs_dim(const HeightScanConfig& scan) { return kObsDim + scan.points(); }
};

/// The height scan of a robot in state `s` (its base origin at (s.xy, s.height), heading s.yaw) over `relief`
/// (terrain/relief.h's slabs, ground at 0 elsewhere): scan.points() readings into `out`, x-major (the nx lines
/// from x[0] to x[1], each the ny columns from y[0] to y[1], in the heading frame), each
/// scan.scale x clip(s.height - stand_height - ground, +-scan.clip).
void height_scan(const HeightScanConfig& scan, double stand_height, const RobotState& s,
                 const std::vector<Slab>& relief, float* out);

/// The TG and PD controller of one robot. Per policy period: set_command(), apply_action(); per physics step:
/// advance(dt), then torques().
class GaitController {
 public:
  GaitController(const QuadrupedConfig& robot, const GaitConfig& gait);
  /// Phases back to the trot offsets, no residuals, no last action, zero command.
  void reset();
  void set_command(const Twist2& cmd_in_base) { cmd_ = cmd_in_base; }
  /// The relief the robot walks on (nullptr or empty: flat ground), read by the terrain-following TG
  /// (gait.terrain_following); it must outlive the controller or the next call.
  void set_relief(const std::vector<Slab>* relief) { relief_ = relief; }
  const Twist2& command() const { return cmd_; }
  /// Takes a policy action (kActionDim values, clamped to [-1, 1]): joint residuals and frequency offsets.
  void apply_action(const float* action);
  /// Advances each leg's phase by 2 pi f_k dt (f_k = f_0 + offset_k, never below 0) and recomputes the joint
  /// targets: IK of the TG's foot positions plus the residuals. `s` gives the measured base velocity for the
  /// TG's foot-placement feedback.
  void advance(double dt, const RobotState& s);
  /// PD torques tau = kp (q* - q) - kd qd, clamped to the torque limit.
  void torques(const RobotState& s, std::array<double, kNumJoints>& tau) const;
  /// One physics step's control of the robot `robot` in state `s`: advance(dt, s), then the PD torques written
  /// to its motors in `d` (and returned). The locomotion task and the full-body world both drive robots so.
  std::array<double, kNumJoints> drive(const RobotState& s, double dt, const RobotIndex& robot, mjData* d);
  /// The policy observation (noise-free) of state `s`.
  void observe(const RobotState& s, float* obs) const;

  const std::array<double, kNumLegs>& phases() const { return phase_; }
  /// Each leg's swing apex above the line from its lift-off to its landing height [m]: swing_height, raised at
  /// lift-off by the terrain-following TG where the path's ground stands above both ends.
  const std::array<double, kNumLegs>& swing_apex() const { return apex_; }
  /// Each leg's terrain offset [m]: the height its TG foot target is raised by (0 with terrain_following off or
  /// on flat ground). Stance: its foothold's ground less the reference; swing: from the ground it left to the
  /// ground it aims at, along the foot's forward progress.
  const std::array<double, kNumLegs>& terrain_offsets() const { return offset_; }
  /// The reference ground [m]: the mean ground under the four hips through a first-order lag of one stance
  /// time (0.5 / f_0), so that a hip crossing a nosing does not jolt the stance feet.
  double reference_ground() const { return ground_ref_; }
  const std::array<double, kNumLegs>& frequencies() const { return freq_; }
  const std::array<double, kNumJoints>& joint_targets() const { return q_target_; }
  const std::array<double, kNumJoints>& nominal() const { return q_nominal_; }
  /// The TG's foot target of `leg` relative to its HAA joint at phase `phi`, for the current command (stance:
  /// the foot sweeps back at the commanded foot velocity; swing: forward and lifted) and the current placement
  /// feedback: a swing foot lands feedback_gain (v - v_cmd) further along the velocity error (Raibert's
  /// stepping rule), an offset the stance then sweeps back out.
  Eigen::Vector3d foot_target(int leg, double phi) const;
  /// The ground of the swing `leg` starts now from the robot in state `s`, read from the relief: at the TG's
  /// landing point (carried one swing time along the command) and the highest on the path from its lift-off
  /// point, both ends widened by the foot radius. {0, 0} on flat ground.
  struct SwingGround {
    double land = 0.0, path_max = 0.0;
  };
  SwingGround swing_ground(int leg, const RobotState& s) const;

 private:
  QuadrupedConfig robot_;
  GaitConfig gait_;
  Twist2 cmd_;
  std::array<double, kNumLegs> phase_{}, freq_{};
  Eigen::Vector2d feedback_ = Eigen::Vector2d::Zero();  // feedback_gain (v - v_cmd), base frame
  std::array<Eigen::Vector2d, kNumLegs> landing_{};     // feedback each leg touched down with
  std::array<double, kNumJoints> residual_{}, q_target_{}, q_nominal_{};
  std::array<float, LocomotionLayout::kActionDim> last_action_{};
  /// Reads the relief at world (x, y) of the robot at `s` from the base-frame point `v`; 0 on flat ground.
  double ground_at(const RobotState& s, const Eigen::Vector2d& v) const;
  /// The terrain offsets, reference ground, footholds and swing apexes for one step of `dt` (leg k lifted off
  /// or touched down where `lifted[k]` / `landed[k]`).
  void follow_terrain(double dt, const RobotState& s, const std::array<bool, kNumLegs>& lifted,
                      const std::array<bool, kNumLegs>& landed);

  std::array<double, kNumLegs> apex_{};        // swing apex per leg, latched at lift-off [m]
  std::array<double, kNumLegs> foothold_{};    // ground under each stance foot (the one a swing left) [m]
  std::array<double, kNumLegs> aim_{};         // ground each swing aims at, latched at lift-off [m]
  std::array<double, kNumLegs> offset_{};      // terrain offset of each foot target [m]
  double ground_ref_ = 0.0;                    // lagged mean ground under the hips [m]
  bool terrain_started_ = false;               // footholds and reference read since reset()
  const std::vector<Slab>* relief_ = nullptr;  // not owned
};

}  // namespace tandem
