#pragma once
// The low level behind one interface (DESIGN.md section 3): something that makes each base track a planar
// command (v_x, v_y, w_z) in its own base frame. The high level never knows which fidelity it drives.
#include <array>
#include <memory>
#include <random>
#include <string>

#include "core/config.h"
#include "core/geometry.h"
#include "sim/world.h"

namespace tandem {

/// A locomotion controller for both robots of a World.
class LocomotionModel {
 public:
  virtual ~LocomotionModel() = default;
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
  explicit ReducedOrderModel(const LocomotionConfig& cfg) : cfg_(cfg) {}
  void reset(World& world) override;
  void set_command(const std::array<Twist2, 2>& cmd_in_base, std::mt19937& rng) override;
  void pre_physics_step(World& world, double dt) override;
  Twist2 tracked_command(int i) const override { return tracked_[i]; }
  std::string name() const override { return "reduced_order"; }

 private:
  LocomotionConfig cfg_;
  std::array<Twist2, 2> target_{}, tracked_{};
};

/// The model named by `cfg.model`.
std::unique_ptr<LocomotionModel> make_locomotion_model(const LocomotionConfig& cfg);

/// One step of a first-order lag with a rate limit: x moves toward `target` by dt/tau of the gap, by at
/// most rate_limit * dt. tau == 0 means no lag (only the rate limit).
double lag_step(double x, double target, double tau, double rate_limit, double dt);

}  // namespace tandem
