// The torch-free parts of rl/ppo.h: the squash and clip maps, the Gaussian and squashed-Gaussian log-densities
// and the squashed entropy estimate (GAE is in rl/storage.cpp).
#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.h"
#include "rl/ppo.h"

namespace tandem {
namespace {

const double kHalfLog2Pi = 0.5 * std::log(2.0 * M_PI);  // M_PI: C++17 under clang (CMakeLists.txt)

void check_spec_range(const PolicySpec& spec) {
  TANDEM_CHECK(spec.action_dim > 0, "policy spec without actions");
  TANDEM_CHECK(static_cast<int>(spec.action_low.size()) == spec.action_dim &&
                   static_cast<int>(spec.action_high.size()) == spec.action_dim,
               "action_low/action_high must have action_dim entries");
}

}  // namespace

void squash_actions(const float* u, float* a, int n, const PolicySpec& spec) {
  check_spec_range(spec);
  const int d = spec.action_dim;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < d; ++k) {
      const std::size_t j = static_cast<std::size_t>(i) * d + k;
      const float lo = spec.action_low[k], hi = spec.action_high[k];
      a[j] = lo + (std::tanh(u[j]) + 1.0f) * 0.5f * (hi - lo);
    }
}

double action_entry_log_prob(double u, double mu, double log_std, double half_range, bool squashed) {
  const double z = (u - mu) / std::exp(log_std);
  double logp = -0.5 * z * z - log_std - kHalfLog2Pi;
  if (squashed) {
    const double t = std::tanh(u);
    logp -= std::log(half_range * (1.0 - t * t) + kSquashJacobianEps);
  }
  return logp;
}

double gaussian_log_prob(const float* x, const float* mean, const float* log_std, int dim) {
  double logp = 0.0;
  for (int k = 0; k < dim; ++k) logp += action_entry_log_prob(x[k], mean[k], log_std[k], 1.0, false);
  return logp;
}

void clip_actions(const float* x, float* a, int n, const PolicySpec& spec) {
  check_spec_range(spec);
  const int d = spec.action_dim;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < d; ++k) {
      const std::size_t j = static_cast<std::size_t>(i) * d + k;
      a[j] = std::clamp(x[j], spec.action_low[k], spec.action_high[k]);
    }
}

double squashed_gaussian_log_prob(const float* u, const float* mu, const float* log_std, const PolicySpec& spec) {
  check_spec_range(spec);
  double logp = 0.0;
  for (int k = 0; k < spec.action_dim; ++k) {
    const double half_range = 0.5 * (static_cast<double>(spec.action_high[k]) - spec.action_low[k]);
    logp += action_entry_log_prob(u[k], mu[k], log_std[k], half_range, true);
  }
  return logp;
}

double squashed_gaussian_entropy_estimate(const float* mu, const float* log_std, const PolicySpec& spec, int samples,
                                          std::uint64_t seed) {
  check_spec_range(spec);
  TANDEM_CHECK(samples > 0, "entropy estimate needs samples");
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<float> u(spec.action_dim);
  double sum = 0.0;
  for (int s = 0; s < samples; ++s) {
    for (int k = 0; k < spec.action_dim; ++k)
      u[k] = static_cast<float>(mu[k] + std::exp(static_cast<double>(log_std[k])) * normal(rng));
    sum += squashed_gaussian_log_prob(u.data(), mu, log_std, spec);
  }
  return -sum / samples;
}

}  // namespace tandem
