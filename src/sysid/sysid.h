#pragma once
// System identification of the reduced-order locomotion model (sim/locomotion.h): its first-order lag, rate
// limits and tracking noise fitted to step responses of the full-body robot, each averaged over one stride
// first. `tandem sysid` measures the responses (bench/locomotion_bench.h) and prints this fit; its values are
// the reduced-order defaults (`locomotion:` of configs/paper.yaml and LocomotionConfig in sim/sim_config.h).
#include <string>
#include <vector>

#include "sim/locomotion.h"

namespace tandem {

/// One recorded step response: time, the command and the measured base twist, per policy step.
struct StepResponse {
  std::string axis;  ///< "v_x", "v_y" or "w_z"
  double magnitude = 0.0;
  std::vector<double> t, command, measured;
};

/// The reduced-order model's parameters fitted to step responses.
struct SysIdResult {
  double lag_tau_lin = 0.0, lag_tau_ang = 0.0;        ///< first-order time constants [s]
  double acc_limit_lin = 0.0, acc_limit_ang = 0.0;    ///< 95th percentile of |dv/dt| during the steps
  double cmd_noise_lin = 0.0, cmd_noise_ang = 0.0;    ///< std of the steady-state deviation from the mean
  double gain_lin = 0.0, gain_ang = 0.0;              ///< steady-state measured / commanded
  double fit_rms_lin = 0.0, fit_rms_ang = 0.0;        ///< RMS residual of the fitted (averaged) responses
  double stride_std_lin = 0.0, stride_std_ang = 0.0;  ///< std of the raw second halves: the within-stride swing
};

/// Fits lag_step's model (lag, rate limit, noise) to step responses of `tandem bench locomotion` (v_x and v_y
/// give the linear values, w_z the angular ones), each first averaged over a centred window of `window` samples
/// (one gait cycle: the trot makes the base velocity swing within every stride, which the reduced-order model
/// does not have): the time constant by least squares over a grid (with the measured steady-state gain), the
/// rate limit as the 95th percentile of the averaged acceleration, the noise as the std of the averaged second
/// half of each response. Samples at t <= 0 (before the step) are left out of the lag and the acceleration.
SysIdResult fit_reduced_order(const std::vector<StepResponse>& steps, double dt, int window);

/// One walk of `tandem sysid --relief`: the full-body robot at one speed on one tile (bench/locomotion_bench.h's
/// relief walk), head-on (commanded along base x) or sideways (along base y).
struct ReliefWalk {
  GroundKind kind = GroundKind::kFlat;
  bool up = true;           ///< stairs: a pit walked out of (up) or a mound walked off (down); slopes: climbed
  bool sideways = false;    ///< commanded along base y
  double speed = 0.5;       ///< commanded [m/s]
  double walked_s = 0.0;    ///< simulated seconds of walking
  double mean_speed = 0.0;  ///< mean base velocity along the command [m/s]
  int falls = 0;
  /// Falls per metre of commanded travel: falls / (speed x walked seconds); 0 before any walking.
  double falls_per_m() const { return walked_s > 0.0 ? falls / (speed * walked_s) : 0.0; }
};

/// locomotion.relief's gains and fall rates fitted to `walks`, the rest of `base` kept. A kind's gain at a heading
/// is its mean speed over the flat walk's at the same heading (the reduced order tracks flat ground as commanded),
/// clamped to [0, 2]; its falls per metre are falls / (speed x walked seconds). Slopes take their climbs for both
/// directions. A kind or heading without a walk keeps base's value; UserError without flat walks at both headings.
LowLevelRelief fit_relief_limits(const std::vector<ReliefWalk>& walks, const LowLevelRelief& base);

/// Centred moving average over `window` samples (shorter at the ends).
std::vector<double> centred_moving_average(const std::vector<double>& x, int window);

}  // namespace tandem
