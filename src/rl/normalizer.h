#pragma once
// Running mean/variance observation normaliser in the shape of rsl_rl's EmpiricalNormalization: batched
// updates that merge a batch's exact moments into the running ones (Chan et al.), and
// y = clip((x - mean) / (std + eps), -clip, clip); and MAPPO's ValueNorm for the critic's targets. Plain C++,
// no torch.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tandem {

/// Per-dimension running statistics of observation vectors, and the normalisation they define.
class RunningNormalizer {
 public:
  static constexpr double kEps = 1e-8;  ///< added to the std before dividing
  static constexpr double kClip = 5.0;  ///< bound of the normalised value

  /// Starts at mean 0, variance 1, count 0 (the identity map up to the clip), as rsl_rl does.
  explicit RunningNormalizer(int dim);

  /// Merges a batch of `n` row-major vectors: with rate = n / (count + n),
  ///   mean += rate * (mean_x - mean),  var += rate * (var_x - var + d * (mean_x - mean_new)),  d = mean_x - mean_old.
  void update(const float* x, int n);
  /// The same merge from a batch's moments: `n` vectors of mean `mean_x` and (population) variance `var_x`, e.g.
  /// the moments of the union of every rank's batch in a data-parallel run.
  void update_moments(double n, const double* mean_x, const double* var_x);
  /// Writes the normalised `n` vectors of `x` to `y` (which may equal x).
  void normalize(const float* x, float* y, int n) const;

  int dim() const { return static_cast<int>(mean_.size()); }
  double count() const { return count_; }
  const std::vector<double>& mean() const { return mean_; }
  const std::vector<double>& var() const { return var_; }
  /// Replaces the statistics (from a checkpoint); sizes must equal dim() and var must be non-negative.
  void set_state(std::vector<double> mean, std::vector<double> var, double count);

 private:
  void refresh();
  std::vector<double> mean_, var_;
  double count_ = 0.0;
  std::vector<float> mean_f_, denom_f_;  // float copies of mean and std + eps used by normalize()
};

/// Running statistics of the value targets (returns) in the shape of MAPPO's ValueNorm (Yu et al. 2022): debiased
/// exponential moving averages of the batch mean and mean square, one step per update() call,
///   m <- beta m + (1 - beta) mean(x),   q <- beta q + (1 - beta) mean(x^2),   b <- beta b + (1 - beta),
///   mu = m / max(b, kDebiasEps),   var = max(q / max(b, kDebiasEps) - mu^2, kMinVar);
/// normalize(x) = (x - mu) / sqrt(var), denormalize(y) = y sqrt(var) + mu. Starts at m = q = b = 0.
class ValueNormalizer {
 public:
  static constexpr double kDebiasEps = 1e-5;  ///< MAPPO's epsilon: lower clamp of the debiasing term b
  static constexpr double kMinVar = 1e-2;     ///< MAPPO's lower clamp of the variance

  /// `beta` in (0, 1): the weight of the past per update (MAPPO: 0.99999).
  explicit ValueNormalizer(double beta);

  /// One EMA step with the mean and mean square of the `n` values of `x` (nothing when n = 0).
  void update(const float* x, std::size_t n);
  /// The same EMA step from a batch's mean and mean square (e.g. over every rank's values).
  void update_moments(double mean_x, double mean_sq_x);
  /// (x - mu) / sqrt(var), for `n` values; `y` may equal `x`.
  void normalize(const float* x, float* y, std::size_t n) const;
  /// y sqrt(var) + mu, for `n` values; `x` may equal `y`.
  void denormalize(const float* y, float* x, std::size_t n) const;

  double beta() const { return beta_; }
  double mean() const;  ///< mu, debiased
  double var() const;   ///< var, debiased and clamped
  double running_mean() const { return m_; }
  double running_mean_sq() const { return q_; }
  double debiasing_term() const { return b_; }
  /// Replaces the statistics (from a checkpoint); beta in (0, 1), b in [0, 1] and all finite.
  void set_state(double beta, double running_mean, double running_mean_sq, double debiasing_term);

 private:
  double beta_;
  double m_ = 0.0, q_ = 0.0, b_ = 0.0;
};

}  // namespace tandem
