#include "rl/normalizer.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace tandem {

RunningNormalizer::RunningNormalizer(int dim) : mean_(dim, 0.0), var_(dim, 1.0) {
  TANDEM_CHECK(dim > 0, "normaliser dimension must be positive");
  refresh();
}

void RunningNormalizer::update(const float* x, int n) {
  if (n <= 0) return;
  const int d = dim();
  std::vector<double> mean_x(d, 0.0), var_x(d, 0.0);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < d; ++k) mean_x[k] += x[static_cast<std::size_t>(i) * d + k];
  for (double& m : mean_x) m /= n;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < d; ++k) {
      const double e = x[static_cast<std::size_t>(i) * d + k] - mean_x[k];
      var_x[k] += e * e;
    }
  for (double& v : var_x) v /= n;
  update_moments(n, mean_x.data(), var_x.data());
}

void RunningNormalizer::update_moments(double n, const double* mean_x, const double* var_x) {
  if (n <= 0) return;
  count_ += n;
  const double rate = n / count_;
  for (int k = 0; k < dim(); ++k) {
    const double delta = mean_x[k] - mean_[k];
    mean_[k] += rate * delta;
    var_[k] += rate * (var_x[k] - var_[k] + delta * (mean_x[k] - mean_[k]));
    var_[k] = std::max(var_[k], 0.0);
  }
  refresh();
}

void RunningNormalizer::normalize(const float* x, float* y, int n) const {
  const int d = dim();
  const auto clip = static_cast<float>(kClip);
  for (int i = 0; i < n; ++i) {
    const float* xi = x + static_cast<std::size_t>(i) * d;
    float* yi = y + static_cast<std::size_t>(i) * d;
    for (int k = 0; k < d; ++k) yi[k] = std::clamp((xi[k] - mean_f_[k]) / denom_f_[k], -clip, clip);
  }
}

void RunningNormalizer::set_state(std::vector<double> mean, std::vector<double> var, double count) {
  TANDEM_CHECK(static_cast<int>(mean.size()) == dim() && static_cast<int>(var.size()) == dim(),
               "normaliser state of the wrong size");
  mean_ = std::move(mean);
  var_ = std::move(var);
  count_ = count;
  refresh();
}

void RunningNormalizer::refresh() {
  const int d = dim();
  mean_f_.resize(d);
  denom_f_.resize(d);
  for (int k = 0; k < d; ++k) {
    mean_f_[k] = static_cast<float>(mean_[k]);
    denom_f_[k] = static_cast<float>(std::sqrt(var_[k]) + kEps);
  }
}

ValueNormalizer::ValueNormalizer(double beta) : beta_(beta) {
  TANDEM_CHECK(beta > 0.0 && beta < 1.0, "value normaliser beta must lie in (0, 1)");
}

void ValueNormalizer::update(const float* x, std::size_t n) {
  if (n == 0) return;
  double sum = 0.0, sum_sq = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    sum += x[i];
    sum_sq += static_cast<double>(x[i]) * x[i];
  }
  update_moments(sum / static_cast<double>(n), sum_sq / static_cast<double>(n));
}

void ValueNormalizer::update_moments(double mean_x, double mean_sq_x) {
  const double w = beta_;
  m_ = w * m_ + (1.0 - w) * mean_x;
  q_ = w * q_ + (1.0 - w) * mean_sq_x;
  b_ = w * b_ + (1.0 - w);
}

double ValueNormalizer::mean() const { return m_ / std::max(b_, kDebiasEps); }

double ValueNormalizer::var() const {
  const double mu = mean();
  return std::max(q_ / std::max(b_, kDebiasEps) - mu * mu, kMinVar);
}

void ValueNormalizer::normalize(const float* x, float* y, std::size_t n) const {
  const double mu = mean(), sd = std::sqrt(var());
  for (std::size_t i = 0; i < n; ++i) y[i] = static_cast<float>((x[i] - mu) / sd);
}

void ValueNormalizer::denormalize(const float* y, float* x, std::size_t n) const {
  const double mu = mean(), sd = std::sqrt(var());
  for (std::size_t i = 0; i < n; ++i) x[i] = static_cast<float>(y[i] * sd + mu);
}

void ValueNormalizer::set_state(double beta, double running_mean, double running_mean_sq, double debiasing_term) {
  TANDEM_CHECK(beta > 0.0 && beta < 1.0 && std::isfinite(running_mean) && std::isfinite(running_mean_sq) &&
                   debiasing_term >= 0.0 && debiasing_term <= 1.0,
               "bad value normaliser state");
  beta_ = beta;
  m_ = running_mean;
  q_ = running_mean_sq;
  b_ = debiasing_term;
}

}  // namespace tandem
