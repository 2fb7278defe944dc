#pragma once
// PPO section of the config (rsl_rl names): the learner and its networks; the locomotion task has its own.
// The struct holds no defaults: configs/paper.yaml does (every key is required), the reader below checks ranges.
#include <string>
#include <vector>


namespace tandem {

class YamlMap;

/// Network size budget: hidden layers per network and units per layer.
inline constexpr int kMaxHiddenLayers = 8;
inline constexpr int kMaxLayerWidth = 2048;
/// Rollout storage budget: num_envs x num_steps_per_env transitions per iteration (about 0.4 GB of observations).
inline constexpr int kMaxRolloutTransitions = 1 << 18;

/// PPO and network hyper-parameters (rsl_rl names and defaults; the values in use live in the YAML config).
struct PpoConfig {
  int num_steps_per_env;  ///< rollout length per env and iteration
  int num_learning_epochs;
  int num_mini_batches;
  double clip_param;
  double gamma;
  double lam;
  double value_loss_coef;
  bool use_clipped_value_loss;
  double entropy_coef;
  double learning_rate;
  std::string schedule;  ///< "adaptive" (KL-driven) or "fixed"
  double desired_kl;
  double lr_min, lr_max;
  double max_grad_norm;
  /// "clipped": a ~ N(low + (tanh(mu(o)) + 1)/2 (high - low), sigma) in action units, clipped to the range
  /// for the env (legged_gym's head); "squashed": u ~ N(mu(o), sigma), a = the same map of u (SAC's head).
  std::string action_distribution;
  double init_noise_std;  ///< initial std of the Gaussian (action units if clipped, pre-squash if squashed)
  double min_log_std, max_log_std;  ///< clamp of the learned log-std
  std::vector<int> actor_hidden_dims;
  std::vector<int> critic_hidden_dims;
  std::string activation;  ///< "elu", "relu" or "tanh"
  bool normalize_observations;  ///< running mean/std normaliser, stored in checkpoints
  /// MAPPO's ValueNorm: the critic predicts values normalised by a running mean/std of the returns (stored in
  /// checkpoints). `tandem train --method mappo` turns it on whatever this says.
  bool value_normalization;
  double value_normalization_beta;  ///< ValueNorm's EMA weight of the past per update, in (0, 1)
  /// Mirror symmetry (Mittal et al. 2024, as rsl_rl): every mini-batch is doubled with its mirror image (the
  /// task's observation and action reflections, PolicySpec::symmetry), and/or a mirror loss
  /// |mu(M_o o) - M_a mu(o)|^2 is added with this coefficient.
  bool symmetry_augmentation;
  double mirror_loss_coef;
  int num_threads;  ///< torch intra-op threads (set explicitly)
};

/// Reads and range-checks the `ppo` section; a bad value is a UserError naming file, line and key.
PpoConfig read_ppo(const YamlMap& m);

}  // namespace tandem
