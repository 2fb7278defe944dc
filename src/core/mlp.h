#pragma once
// A frozen actor for deployment inside the simulation: the observation normaliser, a fully connected ELU /
// ReLU / tanh net and the scaled tanh of the actor head, a = low + (tanh(y) + 1) / 2 (high - low) — the
// deterministic action of rl/ppo.h's policy, evaluated with Eigen instead of libtorch. `Ppo::export_actor`
// writes it; the full-body low level loads `locomotion.policy` with it.
#include <Eigen/Dense>

#include <string>
#include <vector>

namespace tandem {

/// Plain weights of a deterministic actor and its input normaliser.
struct MlpPolicy {
  enum class Activation { kElu = 0, kRelu = 1, kTanh = 2 };
  std::vector<Eigen::MatrixXf> weights;  ///< layer k: out_k x in_k
  std::vector<Eigen::VectorXf> biases;
  Activation activation = Activation::kElu;
  Eigen::VectorXf obs_mean, obs_denom;  ///< y = clip((x - mean) / denom, -obs_clip, obs_clip)
  float obs_clip = 5.0f;
  Eigen::VectorXf action_low, action_high;
  std::string layout_id;  ///< what the observation means (checked by users)

  int obs_dim() const { return static_cast<int>(obs_mean.size()); }
  int action_dim() const { return static_cast<int>(action_low.size()); }
  /// The deterministic action for one observation.
  void act(const float* obs, float* action) const;

  /// Writes the binary file (magic "TANDEMLP", version 1, the fields, then core/digest.h's SHA-256 trailer) with
  /// core/io.h's write_file_atomic; an unwritable path is a UserError.
  void save(const std::string& path) const;
  /// Reads a file written by save(); a missing, truncated, corrupted (digest mismatch), undigested (older) or
  /// inconsistent file is a UserError naming it.
  static MlpPolicy load(const std::string& path);
  /// What is inconsistent (layer sizes that do not chain or do not match the normaliser or the action range, a
  /// non-positive normaliser std), or "" when nothing is.
  std::string inconsistency() const;
};

/// Writes the frozen policy at `in` to `out` with a payload digest, the payload byte for byte: the upgrade of a file
/// written before digests (which MlpPolicy::load refuses). A file that does not parse is a UserError.
void resave_mlp_policy(const std::string& in, const std::string& out);

}  // namespace tandem
