#pragma once
// Running mean/variance observation normaliser in the shape of rsl_rl's EmpiricalNormalization: batched
// updates that merge a batch's exact moments into the running ones (Chan et al.), and
// y = clip((x - mean) / (std + eps), -clip, clip). Plain C++, no torch.
#include <cstdint>
#include <vector>

namespace tandem {

/// Per-dimension running statistics of observation vectors, and the normalisation they define.
class RunningNormalizer {
 public:
  static constexpr double kEps = 1e-8;   ///< added to the std before dividing
  static constexpr double kClip = 5.0;   ///< bound of the normalised value

  /// Starts at mean 0, variance 1, count 0 (the identity map up to the clip), as rsl_rl does.
  explicit RunningNormalizer(int dim);

  /// Merges a batch of `n` row-major vectors: with rate = n / (count + n),
  ///   mean += rate * (mean_x - mean),  var += rate * (var_x - var + d * (mean_x - mean_new)),  d = mean_x - mean_old.
  void update(const float* x, int n);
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

}  // namespace tandem
