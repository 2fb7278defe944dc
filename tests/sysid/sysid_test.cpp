#include "sysid/sysid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/error.h"
#include "sim/locomotion.h"

namespace tandem {
namespace {

constexpr double kDt = 0.02;  // the policy step of `tandem sysid`

/// The reduced-order model's own response to a step of `magnitude` at t = 0, as `tandem bench locomotion`
/// records it (1 s standing, then step_s seconds; t = (k + 1 - before) dt): lag_step toward gain * magnitude
/// with `tau` and `rate_limit`, plus white measurement noise of std `noise`.
StepResponse model_step(const std::string& axis, double magnitude, double gain, double tau, double rate_limit,
                        double noise, std::mt19937& rng, double step_s = 4.0) {
  std::normal_distribution<double> n(0.0, noise);
  StepResponse s;
  s.axis = axis;
  s.magnitude = magnitude;
  const int before = static_cast<int>(std::lround(1.0 / kDt)), after = static_cast<int>(std::lround(step_s / kDt));
  double x = 0.0;
  for (int k = 0; k < before + after; ++k) {
    if (k >= before) x = lag_step(x, gain * magnitude, tau, rate_limit, kDt);
    s.t.push_back((k + 1 - before) * kDt);
    s.command.push_back(k >= before ? magnitude : 0.0);
    s.measured.push_back(x + (noise > 0.0 ? n(rng) : 0.0));
  }
  return s;
}

struct Truth {
  double tau_lin, tau_ang, rate_lin, rate_ang, gain_lin, gain_ang, noise;
};

/// The six responses of `tandem sysid`: v_x, v_y and w_z, each at 0.4 and 0.8.
std::vector<StepResponse> model_steps(const Truth& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<StepResponse> steps;
  for (const char* axis : {"v_x", "v_y", "w_z"})
    for (double mag : {0.4, 0.8}) {
      const bool ang = std::string(axis) == "w_z";
      steps.push_back(model_step(axis, mag, ang ? m.gain_ang : m.gain_lin, ang ? m.tau_ang : m.tau_lin,
                                 ang ? m.rate_ang : m.rate_lin, m.noise, rng));
    }
  return steps;
}

TEST(SysId, RecoversLagRateLimitAndGainOfTheReducedOrderModel) {
  // Rate limits that bind on the first 0.1-0.7 s of the steps (6-12 % of the samples, so that the 95th
  // percentile of |dv/dt| is the limit itself), gains off 1, and a little measurement noise (0.2 mm/s: with
  // window 1 the rate limit comes from raw differences, which amplify the noise by 1 / dt).
  for (const double tau_lin : {0.07, 0.3}) {
    const Truth m{tau_lin, 0.3, 1.0, 1.0, 0.9, 1.05, 0.0002};
    const SysIdResult r = fit_reduced_order(model_steps(m, 1), kDt, /*window=*/1);
    EXPECT_NEAR(r.lag_tau_lin, tau_lin, 0.0051) << tau_lin;  // the grid's step is 0.01 s
    EXPECT_NEAR(r.lag_tau_ang, 0.3, 0.0051) << tau_lin;
    EXPECT_NEAR(r.acc_limit_lin, 1.0, 0.02) << tau_lin;
    EXPECT_NEAR(r.acc_limit_ang, 1.0, 0.02) << tau_lin;
    // The gain is the mean of each response's second half, where tau = 0.3 s has not quite settled.
    EXPECT_NEAR(r.gain_lin, 0.9, 0.001) << tau_lin;
    EXPECT_NEAR(r.gain_ang, 1.05, 0.001) << tau_lin;
    EXPECT_NEAR(r.cmd_noise_lin, 0.0002, 0.00015) << tau_lin;
    EXPECT_NEAR(r.cmd_noise_ang, 0.0002, 0.00025) << tau_lin;
    EXPECT_LT(r.fit_rms_lin, 0.0015) << tau_lin;
    EXPECT_LT(r.fit_rms_ang, 0.0015) << tau_lin;
  }
}

TEST(SysId, NoiselessResponsesAreFitToTheGridStep) {
  const Truth m{0.07, 0.3, 1.0, 1.0, 1.0, 1.0, 0.0};
  const SysIdResult r = fit_reduced_order(model_steps(m, 1), kDt, /*window=*/1);
  EXPECT_NEAR(r.lag_tau_lin, 0.07, 1e-9);
  EXPECT_NEAR(r.lag_tau_ang, 0.30, 1e-9);
  EXPECT_NEAR(r.acc_limit_lin, 1.0, 1e-9);
  EXPECT_NEAR(r.acc_limit_ang, 1.0, 1e-9);
  EXPECT_NEAR(r.gain_lin, 1.0, 1e-6);
  EXPECT_NEAR(r.gain_ang, 1.0, 5e-4);
  EXPECT_NEAR(r.cmd_noise_lin, 0.0, 1e-9);
  EXPECT_LT(r.fit_rms_lin, 1e-6);
  EXPECT_LT(r.fit_rms_ang, 5e-4);
}

TEST(SysId, StrideAveragingRemovesTheWithinStrideSwing) {
  // A trot-like swing on top of the model's response, of the period the averaging spans (window 20 averages
  // 21 samples: 10 either side), leaves the fit of the averaged responses as it is; the raw swing shows up as
  // stride_std only.
  const Truth m{0.07, 0.3, 1.0, 1.0, 1.0, 1.0, 0.0};
  const std::vector<StepResponse> clean = model_steps(m, 2);
  std::vector<StepResponse> swinging = clean;
  for (StepResponse& s : swinging)
    for (std::size_t k = 0; k < s.t.size(); ++k)
      s.measured[k] += 0.05 * std::sin(2.0 * std::numbers::pi * static_cast<double>(k) / 21.0);
  const SysIdResult a = fit_reduced_order(clean, kDt, /*window=*/20), b = fit_reduced_order(swinging, kDt, 20);
  EXPECT_NEAR(b.lag_tau_lin, a.lag_tau_lin, 0.0051);
  EXPECT_NEAR(b.lag_tau_ang, a.lag_tau_ang, 0.0051);
  EXPECT_NEAR(b.acc_limit_lin, a.acc_limit_lin, 0.01);
  EXPECT_NEAR(b.acc_limit_ang, a.acc_limit_ang, 0.01);
  EXPECT_NEAR(b.gain_lin, a.gain_lin, 0.002);
  EXPECT_NEAR(b.gain_ang, a.gain_ang, 0.002);
  EXPECT_NEAR(a.stride_std_lin, 0.0, 1e-3);
  EXPECT_NEAR(b.stride_std_lin, 0.05 / std::sqrt(2.0), 0.002);
  EXPECT_NEAR(b.stride_std_ang, 0.05 / std::sqrt(2.0), 0.002);
}

TEST(SysId, CentredMovingAverageShortensAtTheEnds) {
  const std::vector<double> y = centred_moving_average({1.0, 2.0, 3.0, 4.0, 5.0}, 3);
  const std::vector<double> want = {1.5, 2.0, 3.0, 4.0, 4.5};
  ASSERT_EQ(y.size(), want.size());
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_DOUBLE_EQ(y[i], want[i]) << i;
  EXPECT_EQ(centred_moving_average({1.0, 4.0}, 1), (std::vector<double>{1.0, 4.0}));
}

TEST(FitReliefLimits, GainsOverFlatAndFallsPerMetre) {
  const LowLevelRelief base{};
  std::vector<ReliefWalk> walks;
  const auto walk = [&](GroundKind kind, bool up, bool sideways, double walked_s, double mean_speed, int falls) {
    ReliefWalk w;
    w.kind = kind;
    w.up = up;
    w.sideways = sideways;
    w.speed = 0.5;
    w.walked_s = walked_s;
    w.mean_speed = mean_speed;
    w.falls = falls;
    walks.push_back(w);
  };
  walk(GroundKind::kFlat, true, false, 300.0, 0.48, 0);
  walk(GroundKind::kFlat, true, true, 300.0, 0.40, 0);
  walk(GroundKind::kSlope, true, false, 300.0, 0.36, 0);
  walk(GroundKind::kSlope, true, true, 300.0, 0.30, 3);
  walk(GroundKind::kStairs, true, false, 200.0, 0.24, 2);
  walk(GroundKind::kStairs, true, true, 100.0, 0.10, 25);
  walk(GroundKind::kStairs, false, false, 300.0, 0.60, 0);
  const LowLevelRelief fit = fit_relief_limits(walks, base);
  EXPECT_NEAR(fit.slope_gain[0], 0.36 / 0.48, 1e-12);
  EXPECT_NEAR(fit.slope_gain[1], 0.30 / 0.40, 1e-12);
  EXPECT_NEAR(fit.slope_fall_per_m[1], 3.0 / (0.5 * 300.0), 1e-12);
  EXPECT_NEAR(fit.stairs_gain[0], 0.5, 1e-12);
  EXPECT_NEAR(fit.stairs_fall_per_m[0], 2.0 / 100.0, 1e-12);
  EXPECT_NEAR(fit.stairs_gain[1], 0.25, 1e-12);
  EXPECT_NEAR(fit.stairs_fall_per_m[1], 25.0 / 50.0, 1e-12);
  EXPECT_NEAR(fit.stairs_gain[2], 1.25, 1e-12) << "down may be faster than flat";
  EXPECT_EQ(fit.stairs_gain[3], base.stairs_gain[3]) << "no walk: kept";
  EXPECT_EQ(fit.stairs_fall_per_m[3], base.stairs_fall_per_m[3]);
  walks.erase(walks.begin() + 1);
  EXPECT_THROW(fit_relief_limits(walks, base), UserError) << "no flat sideways walk to compare with";
}

}  // namespace
}  // namespace tandem
