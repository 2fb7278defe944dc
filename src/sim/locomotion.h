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
  virtual std::string name() const = 0;
};

/// Reduced-order model: the command, plus Gaussian tracking noise redrawn every high-level period, passes a
/// first-order lag (time constants lag_tau_*) with a rate limit (acc_limit_*); velocity actuators with
/// force/torque limits then push the planar base toward it, so constraint and contact forces act on it.
class ReducedOrderModel final : public LocomotionModel {
 public:
  explicit ReducedOrderModel(const LocomotionConfig& cfg) : cfg_(cfg), nominal_(cfg) {}
  void set_parameters(const LowLevelDraw& d) override;
  void reset(World& world) override;
  void set_command(const std::array<Twist2, 2>& cmd_in_base, std::mt19937& rng) override;
  void pre_physics_step(World& world, double dt) override;
  Twist2 tracked_command(int i) const override { return tracked_[i]; }
  std::string name() const override { return "reduced_order"; }

 private:
  LocomotionConfig cfg_;      // in force this episode
  LocomotionConfig nominal_;  // as configured (the noise scale applies to its cmd_noise_*)
  std::array<Twist2, 2> target_{}, tracked_{};
};

/// Full-body model: each robot's command passes a first-order lag with rate limits (locomotion.command_filter_*;
/// the high level's 20 Hz commands are bang-bang, the locomotion policy was trained on smooth ones); each
/// robot's frozen locomotion policy (an MlpPolicy of LocomotionLayout) runs every gait.policy_dt on the robot's
/// state and the filtered command, setting the GaitController's residuals and frequency offsets; the TG and the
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
  int decimation_ = 4;                           // physics steps per policy step
  int step_ = 0;                                 // physics steps since reset
};

/// The frozen locomotion policy at `path`, loaded once per process and shared; a missing or bad file, or one
/// for another observation layout, is a UserError.
std::shared_ptr<const MlpPolicy> load_locomotion_policy(const std::string& path);

/// The model named by `spec.locomotion.model` (full_body loads spec.locomotion.policy and runs it every
/// gait.policy_dt).
std::unique_ptr<LocomotionModel> make_locomotion_model(const WorldSpec& spec, const GaitConfig& gait);

/// One step of a first-order lag with a rate limit: x moves toward `target` by dt/tau of the gap, by at
/// most rate_limit * dt. tau == 0 means no lag (only the rate limit).
double lag_step(double x, double target, double tau, double rate_limit, double dt);

}  // namespace tandem
