#pragma once
// PPO section of the config (rsl_rl names): the learner and its networks; the locomotion task has its own.
// The struct holds no defaults: configs/paper.yaml does (every key is required), the reader below checks ranges.
#include <optional>
#include <string>
#include <vector>

namespace tandem {

class YamlMap;

/// The learning-rate schedule: rsl_rl's adaptive one (driven by the KL, within [lr_min, lr_max]) or a fixed rate.
enum class LrSchedule { kAdaptive, kFixed };
/// The policy's action head (PpoConfig::action_distribution): a clipped Gaussian or a squashed one.
enum class ActionDistribution { kClipped, kSquashed };
/// The nonlinearity between the hidden layers of the actor and the critic.
enum class Activation { kElu, kRelu, kTanh };

/// The YAML (and checkpoint header) spelling of a mode: "adaptive", "fixed"; "clipped", "squashed"; "elu",
/// "relu", "tanh".
const char* to_string(LrSchedule schedule);
const char* to_string(ActionDistribution distribution);
const char* to_string(Activation activation);

/// The mode that to_string spells `name`; nullopt for any other name.
std::optional<LrSchedule> parse_lr_schedule(const std::string& name);
std::optional<ActionDistribution> parse_action_distribution(const std::string& name);
std::optional<Activation> parse_activation(const std::string& name);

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
  LrSchedule schedule;  ///< YAML "adaptive" (KL-driven) or "fixed"
  double desired_kl;
  double lr_min, lr_max;
  double max_grad_norm;
  /// The first this many iterations of a run update the critic alone (the actor and its noise frozen, the learning
  /// rate not adapted): a fine-tune's critic learns the new rewards before its advantages move a trained actor.
  int critic_warmup_iterations;
  /// kClipped: a ~ N(low + (tanh(mu(o)) + 1)/2 (high - low), sigma) in action units, clipped to the range
  /// for the env (legged_gym's head); kSquashed: u ~ N(mu(o), sigma), a = the same map of u (SAC's head).
  ActionDistribution action_distribution;
  double init_noise_std;            ///< initial std of the Gaussian (action units if clipped, pre-squash if squashed)
  double min_log_std, max_log_std;  ///< clamp of the learned log-std
  std::vector<int> actor_hidden_dims;
  std::vector<int> critic_hidden_dims;
  Activation activation;        ///< YAML "elu", "relu" or "tanh"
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

/// Reads and range-checks the `ppo` section, the modes' names into their enums; a bad value is a UserError naming
/// file, line and key.
PpoConfig read_ppo(const YamlMap& m);

}  // namespace tandem
