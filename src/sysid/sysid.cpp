// The reduced-order model's fit of sysid/sysid.h.
#include "sysid/sysid.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "sim/locomotion.h"

namespace tandem {

std::vector<double> centred_moving_average(const std::vector<double>& x, int window) {
  const int n = static_cast<int>(x.size()), h = std::max(window, 1) / 2;
  std::vector<double> y(x.size());
  for (int i = 0; i < n; ++i) {
    const int a = std::max(0, i - h), b = std::min(n - 1, i + h);
    double s = 0.0;
    for (int k = a; k <= b; ++k) s += x[k];
    y[i] = s / (b - a + 1);
  }
  return y;
}

SysIdResult fit_reduced_order(const std::vector<StepResponse>& raw_steps, double dt, int window) {
  SysIdResult out;
  std::vector<StepResponse> steps = raw_steps;
  for (StepResponse& s : steps) s.measured = centred_moving_average(s.measured, window);
  for (const bool angular : {false, true}) {
    double gain_sum = 0.0, noise_sq = 0.0, stride_sq = 0.0;
    int gain_n = 0, noise_n = 0;
    std::vector<double> acc;
    std::vector<const StepResponse*> mine;
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const StepResponse& s = steps[k];
      if ((s.axis == "w_z") != angular || s.t.empty()) continue;
      mine.push_back(&s);
      double mean = 0.0;
      int n = 0;
      for (std::size_t i = 0; i < s.t.size(); ++i)
        if (s.t[i] > 0.5 * s.t.back()) mean += raw_steps[k].measured[i], ++n;
      mean /= std::max(n, 1);
      for (std::size_t i = 0; i < s.t.size(); ++i)
        if (s.t[i] > 0.5 * s.t.back()) stride_sq += std::pow(raw_steps[k].measured[i] - mean, 2) / std::max(n, 1);
    }
    if (mine.empty()) continue;
    (angular ? out.stride_std_ang : out.stride_std_lin) = std::sqrt(stride_sq / mine.size());
    // Steady-state gain and noise from each response's second half after the step.
    for (const StepResponse* s : mine) {
      std::vector<double> tail;
      for (std::size_t k = 0; k < s->t.size(); ++k)
        if (s->t[k] > 0.5 * s->t.back()) tail.push_back(s->measured[k]);
      if (tail.empty()) continue;
      double mean = 0.0;
      for (double v : tail) mean += v;
      mean /= tail.size();
      gain_sum += mean / s->magnitude;
      ++gain_n;
      for (double v : tail) noise_sq += (v - mean) * (v - mean);
      noise_n += static_cast<int>(tail.size());
      for (std::size_t k = 1; k < s->t.size(); ++k)
        if (s->t[k] > 0.0) acc.push_back(std::abs(s->measured[k] - s->measured[k - 1]) / dt);
    }
    const double gain = gain_n > 0 ? gain_sum / gain_n : 1.0;
    std::sort(acc.begin(), acc.end());
    const double acc95 = acc.empty() ? 0.0 : acc[static_cast<std::size_t>(0.95 * (acc.size() - 1))];
    // Time constant: least squares of the lagged, rate-limited step against the measured responses.
    double best_tau = 0.0, best = 1e300;
    for (double tau = 0.01; tau <= 1.5; tau += 0.01) {
      double sq = 0.0;
      int n = 0;
      for (const StepResponse* s : mine) {
        double x = 0.0;
        for (std::size_t k = 0; k < s->t.size(); ++k) {
          if (s->t[k] <= 0.0) continue;
          x = lag_step(x, gain * s->magnitude, tau, acc95 > 0.0 ? acc95 : 1e9, dt);
          sq += (x - s->measured[k]) * (x - s->measured[k]);
          ++n;
        }
      }
      if (n > 0 && sq / n < best) {
        best = sq / n;
        best_tau = tau;
      }
    }
    (angular ? out.lag_tau_ang : out.lag_tau_lin) = best_tau;
    (angular ? out.acc_limit_ang : out.acc_limit_lin) = acc95;
    (angular ? out.cmd_noise_ang : out.cmd_noise_lin) = noise_n > 0 ? std::sqrt(noise_sq / noise_n) : 0.0;
    (angular ? out.gain_ang : out.gain_lin) = gain;
    (angular ? out.fit_rms_ang : out.fit_rms_lin) = std::sqrt(best);
  }
  return out;
}

LowLevelRelief fit_relief_limits(const std::vector<ReliefWalk>& walks, const LowLevelRelief& base) {
  LowLevelRelief out = base;
  double flat[2] = {0.0, 0.0};
  for (const ReliefWalk& w : walks)
    if (w.kind == GroundKind::kFlat && w.walked_s > 0.0) flat[w.sideways ? 1 : 0] = w.mean_speed;
  if (flat[0] <= 0.0 || flat[1] <= 0.0)
    throw UserError(
        fmt::format("sysid --relief needs flat walks head-on and sideways with a forward speed, got "
                    "{:.3f} and {:.3f} m/s",
                    flat[0], flat[1]));
  for (const ReliefWalk& w : walks) {
    if (w.kind == GroundKind::kFlat || w.walked_s <= 0.0) continue;
    const int h = w.sideways ? 1 : 0;
    const double gain = std::clamp(w.mean_speed / flat[h], 0.0, 2.0);
    const double per_m = w.falls_per_m();
    if (w.kind == GroundKind::kSlope) {
      out.slope_gain[h] = gain;
      out.slope_fall_per_m[h] = per_m;
    } else {
      const int at = (w.up ? 0 : 2) + h;
      out.stairs_gain[at] = gain;
      out.stairs_fall_per_m[at] = per_m;
    }
  }
  return out;
}

}  // namespace tandem
