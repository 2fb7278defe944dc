#pragma once
// The low level behind one interface (docs/design.md, "The two fidelities"): something that makes each base track a planar
// command (v_x, v_y, w_z) in its own base frame. The high level never knows which fidelity it drives.
#include <array>
#include <memory>
#include <random>
#include <string>

#include "sim/sim_config.h"
#include "core/geometry.h"
#include "core/mlp.h"
#include "sim/quadruped.h"
#include "sim/world.h"

namespace tandem {

class HeightGrid;

/// The ground a base stands on, as the reduced-order relief model reads it (LowLevelRelief).
enum class GroundKind { kFlat, kSlope, kStairs };

/// The ground under one base (ground_under_base).
struct GroundUnderBase {
  GroundKind kind = GroundKind::kFlat;
  Vec2 uphill = Vec2::Zero();  ///< unit world direction of steepest ascent (zero on flat ground)
  double grade = 0.0;          ///< rise per run along `uphill`
  double sideways = 0.0;       ///< sin^2 of the angle between base x and uphill: 0 head-on, 1 sideways
};

/// Reads `ground` (the relief's heights, nearest cell) at the base's centre and `cfg.probe` along each base axis:
/// the gradient from the four ends; flat below slope_min_deg; along uphill, cells every grid resolution from
/// -probe to +probe: stairs when the largest jump exceeds riser_min and twice the mean jump (a ramp's jumps are
/// even, a flight's are a few risers between level treads), a slope otherwise.
GroundUnderBase ground_under_base(const HeightGrid& ground, const SE2& base, const LowLevelRelief& cfg);

/// What the ground does to a base walking along world direction `v_world`.
struct ReliefEffect {
  double gain = 1.0;        ///< its tracked speed is scaled by this
  double fall_per_m = 0.0;  ///< its falls per metre of commanded travel
};
/// The kind's gain and fall rate, [head-on, sideways] blended by g.sideways; on stairs, up when v_world points
/// uphill (v . uphill >= 0) and down otherwise. Flat ground: gain 1, no falls.
ReliefEffect relief_effect(const GroundUnderBase& g, const Vec2& v_world, const LowLevelRelief& cfg);

/// The relief governor's envelope [|v_x|, |v_y|, |w_z|] for a base on ground `g`: slope_command_max or
/// stairs_command_max; flat ground has none (infinite).
std::array<double, 3> governor_envelope(const GroundUnderBase& g, const ReliefGovernor& cfg);
/// The governor's yaw rate for a base of heading `yaw` on stairs `g`: align_gain x the signed angle from base x to
/// the nearer of uphill and downhill, so that the base climbs or descends head-on (the high level's w_z is replaced).
double stairs_align_rate(const GroundUnderBase& g, double yaw, const ReliefGovernor& cfg);
/// One base's command `cmd` (its base frame) with each component clipped to +-`envelope`.
Twist2 govern_command(const Twist2& cmd, const std::array<double, 3>& envelope);

/// One episode's draw of the low level's parameters (LowLevelRandomization).
struct LowLevelDraw {
  double lag_tau_lin = 0.0, lag_tau_ang = 0.0;
  double acc_limit_lin = 1.0, acc_limit_ang = 1.0;
  double cmd_noise_scale = 1.0;
  double latency_s = 0.0;  ///< applied by the env, which delivers the commands
};

/// Draws an episode's low-level parameters uniformly from the ranges of `r`.
LowLevelDraw draw_low_level(const LowLevelRandomization& r, std::mt19937& rng);

/// A locomotion controller for both robots of a World.
class LocomotionModel {
 public:
  virtual ~LocomotionModel() = default;
  /// Replaces the model's own parameters for the coming episode (domain randomization); models without such
  /// parameters (the full body, whose physics is the robot's) ignore it.
  virtual void set_parameters(const LowLevelDraw&) {}
  /// Clears internal state at an episode start (the world is already reset).
  virtual void reset(World& world) = 0;
  /// Sets each base's SE(2) command in its base frame, held until the next call (one high-level period).
  virtual void set_command(const std::array<Twist2, 2>& cmd_in_base, std::mt19937& rng) = 0;
  /// Writes the controls for the next physics step of `dt` seconds; the caller then steps the world.
  virtual void pre_physics_step(World& world, double dt) = 0;
  /// The velocity each base is currently asked to track, in its base frame (after lag and noise).
  virtual Twist2 tracked_command(int i) const = 0;
  /// The relief's heights under the bases (terrain/terrain.h's Terrain::ground, outliving the model), or nullptr
  /// for flat ground: the relief governor reads it in both fidelities, the reduced order's relief model too.
  void set_ground(const HeightGrid* ground) { ground_ = ground; }
  /// True once the model has tripped a base this episode (the reduced order's relief falls; the full body falls
  /// through its physics and reports none here).
  virtual bool fallen() const { return false; }
  virtual std::string name() const = 0;

 protected:
  /// The ground under each base at its pose in `world` (ground_under_base); needs set_ground's heights.
  std::array<GroundUnderBase, 2> ground_under_bases(const World& world, const LowLevelRelief& cfg) const;
  /// The relief governor (locomotion.governor, on): clips each base's command in `cmd` (base frames) to the
  /// governor_envelope of the ground `g` under it, or, with cfg.coupled, to the tighter of the two; on stairs
  /// with align_gain > 0 its w_z is first stairs_align_rate at its yaw in `world`.
  static void govern(const World& world, const ReliefGovernor& cfg, const std::array<GroundUnderBase, 2>& g,
                     std::array<Twist2, 2>& cmd);
  const HeightGrid* ground_ = nullptr;  ///< set_ground's heights, or nullptr
};

/// Reduced-order model: the command, plus Gaussian tracking noise redrawn every high-level period, passes a
/// first-order lag (time constants lag_tau_*) with a rate limit (acc_limit_*), after the relief governor;
/// velocity actuators with force/torque limits then push the planar base toward it, so constraint and contact
/// forces act on it. With
/// locomotion.relief enabled and a ground set, each base's linear target is scaled by relief_effect's gain (the
/// ground read once per high-level period) and its hazard (fall_per_m x commanded metres) accumulates against an
/// Exp(1) draw of the episode: a base falls when the hazard passes it (a Poisson process's first arrival).
class ReducedOrderModel final : public LocomotionModel {
 public:
  explicit ReducedOrderModel(const LocomotionConfig& cfg) : cfg_(cfg), nominal_(cfg) {}
  void set_parameters(const LowLevelDraw& d) override;
  void reset(World& world) override;
  void set_command(const std::array<Twist2, 2>& cmd_in_base, std::mt19937& rng) override;
  void pre_physics_step(World& world, double dt) override;
  Twist2 tracked_command(int i) const override { return tracked_[i]; }
  std::string name() const override { return "reduced_order"; }
  bool fallen() const override { return fallen_; }

 private:
  bool relief_on() const { return ground_ != nullptr && cfg_.relief.enabled; }
  LocomotionConfig cfg_;      // in force this episode
  LocomotionConfig nominal_;  // as configured (the noise scale applies to its cmd_noise_*)
  std::array<Twist2, 2> target_{}, tracked_{};
  std::array<ReliefEffect, 2> effect_{};
  bool ground_stale_ = true;      // read the ground at the next physics step (once per command)
  bool threshold_drawn_ = false;  // this episode's Exp(1) fall threshold is drawn at its first command
  double fall_threshold_ = 0.0, hazard_ = 0.0;
  bool fallen_ = false;
};

/// Full-body model: each robot's command passes the relief governor (locomotion.governor), then a first-order
/// lag with rate limits (locomotion.command_filter_*; the high level's 20 Hz commands are bang-bang, the
/// locomotion policy was trained on smooth ones); each
/// robot's frozen locomotion policy (an MlpPolicy of LocomotionLayout) runs every gait.policy_dt on the robot's
/// state, the filtered command and, with quadruped.height_scan on, the relief's heights around it, setting the GaitController's residuals and frequency offsets; the TG and the
/// PD controller run at every physics step and write the 24 joint torques.
class FullBodyModel final : public LocomotionModel {
 public:
  /// The world's locomotion, quadruped and physics step, and the gait's timing.
  FullBodyModel(const WorldSpec& spec, const GaitConfig& gait, std::shared_ptr<const MlpPolicy> policy);
  void reset(World& world) override;
  void set_command(const std::array<Twist2, 2>& cmd_in_base, std::mt19937& rng) override;
  void pre_physics_step(World& world, double dt) override;
  Twist2 tracked_command(int i) const override { return filtered_[i]; }
  std::string name() const override { return "full_body"; }
  const GaitController& gait(int i) const { return gait_[i]; }

 private:
  std::shared_ptr<const MlpPolicy> policy_;
  LocomotionConfig cfg_;
  std::array<GaitController, 2> gait_;
  std::array<Twist2, 2> target_{}, filtered_{};  // the high level's command and its filtered value
  bool governed_ = false;                        // target_ has passed the relief governor
  int decimation_ = 4;                           // physics steps per policy step
  int step_ = 0;                                 // physics steps since reset
  HeightScanConfig scan_;                        // the policy's height scan (quadruped.height_scan)
  double stand_height_ = 0.0;
  std::vector<float> obs_;  // one robot's policy observation
};

/// The frozen locomotion policy at `path`, loaded once per process and shared; a missing or bad file, or one
/// for another observation layout than LocomotionLayout::id(scan), is a UserError.
std::shared_ptr<const MlpPolicy> load_locomotion_policy(const std::string& path, const HeightScanConfig& scan);

/// The model named by `spec.locomotion.model` (full_body loads spec.locomotion.policy and runs it every
/// gait.policy_dt).
std::unique_ptr<LocomotionModel> make_locomotion_model(const WorldSpec& spec, const GaitConfig& gait);

/// One step of a first-order lag with a rate limit: x moves toward `target` by dt/tau of the gap, by at
/// most rate_limit * dt. tau == 0 means no lag (only the rate limit).
double lag_step(double x, double target, double tau, double rate_limit, double dt);

}  // namespace tandem
