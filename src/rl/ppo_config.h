#pragma once
// PPO section of the config (rsl_rl names): the learner and its networks; the locomotion task has its own.
// Each key is declared once, below (core/config_fields.h); configs/paper.yaml holds every value.
#include <optional>
#include <string>
#include <vector>

#include "core/config_fields.h"

namespace tandem {

class YamlMap;

/// The learning-rate schedule: rsl_rl's adaptive one (driven by the KL, within [lr_min, lr_max]) or a fixed rate.
enum class LrSchedule { kAdaptive, kFixed };
/// The policy's action head (PpoConfig::action_distribution): a clipped Gaussian or a squashed one.
enum class ActionDistribution { kClipped, kSquashed };
/// The nonlinearity between the hidden layers of the actor and the critic.
enum class Activation { kElu, kRelu, kTanh };

/// The YAML (and checkpoint header) spellings of the modes, in the order error messages list them.
inline constexpr ChoiceNames<LrSchedule, 2> kLrScheduleNames = {
    {{LrSchedule::kAdaptive, "adaptive"}, {LrSchedule::kFixed, "fixed"}}};
inline constexpr ChoiceNames<ActionDistribution, 2> kActionDistributionNames = {
    {{ActionDistribution::kClipped, "clipped"}, {ActionDistribution::kSquashed, "squashed"}}};
inline constexpr ChoiceNames<Activation, 3> kActivationNames = {
    {{Activation::kElu, "elu"}, {Activation::kRelu, "relu"}, {Activation::kTanh, "tanh"}}};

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

// clang-format off
/// The keys of `ppo`, one line each (core/config_fields.h).
#define TANDEM_PPO_KEYS(X) \
  X(integer, num_steps_per_env, Bound::closed(1, 10000), "rollout length per env and iteration") \
  X(integer, num_learning_epochs, Bound::closed(1, 1000), "passes over each rollout") \
  X(integer, num_mini_batches, Bound::closed(1, 10000), "mini-batches per epoch") \
  X(number, clip_param, Bound::left_open(0.0, 10.0), "PPO's ratio clip epsilon") \
  X(number, gamma, Bound::closed(0.0, 1.0), "discount factor") \
  X(number, lam, Bound::closed(0.0, 1.0), "GAE lambda") \
  X(number, value_loss_coef, Bound::closed(0.0, 1000.0), "weight of the value loss") \
  X(flag, use_clipped_value_loss, "clip the value update around the old value, as the ratio") \
  X(number, entropy_coef, Bound::closed(0.0, 1000.0), "weight of the entropy bonus") \
  X(number, learning_rate, Bound::left_open(0.0, 1.0), "Adam\'s step size (the adaptive schedule\'s start)") \
  X(number, desired_kl, Bound::left_open(0.0, 10.0), "target KL of the adaptive schedule") \
  X(number, lr_min, Bound::left_open(0.0, 1.0), "adaptive schedule's lowest learning rate") \
  X(number, lr_max, Bound::left_open(0.0, 1.0), "adaptive schedule's highest learning rate") \
  X(number, max_grad_norm, Bound::left_open(0.0, 1000000.0), "global gradient-norm clip") \
  X(integer, critic_warmup_iterations, Bound::closed(0, 1000000), "the first this many iterations train the critic alone, the actor frozen") \
  X(number, init_noise_std, Bound::left_open(0.0, 100.0), "initial std of the Gaussian (action units if clipped, pre-squash if squashed)") \
  X(number, min_log_std, Bound::closed(-20.0, 5.0), "clamp of the learned log-std") \
  X(number, max_log_std, Bound::closed(-20.0, 5.0), "clamp of the learned log-std") \
  X(flag, normalize_observations, "running mean/std normaliser, stored in checkpoints") \
  X(flag, value_normalization, "MAPPO's ValueNorm of the critic's targets") \
  X(number, value_normalization_beta, Bound::open(0.0, 1.0), "ValueNorm's EMA weight of the past per update, in (0, 1)") \
  X(flag, symmetry_augmentation, "the locomotion task has no reflection maps") \
  X(number, mirror_loss_coef, Bound::closed(0.0, 1000.0), "weight of |mu(M_o o) - M_a mu(o)|^2 (0: off)") \
  X(number, distill_coef, Bound::closed(0.0, 1000.0), "weight of the teachers' action loss sum_k ((s(y_k) - a_teacher_k) / half_range_k)^2 (0: off; train --teacher)") \
  X(number, bound_loss_coef, Bound::closed(0.0, 1000.0), "weight of the bound loss sum_k relu(|y_k| - bound_loss_limit)^2 on the actor's pre-tanh outputs y (rl_games' bounds loss; 0: off)") \
  X(number, bound_loss_limit, Bound::closed(0.1, 20.0), "|y| beyond which the bound loss acts: tanh(2) = 0.96 of the half range") \
  X(flag, distill_only, "the actor learns from the teachers alone (DAgger: no surrogate, no entropy bonus, the learning rate held); the critic still learns") \
  X(integer, num_threads, Bound::closed(1, 256), "torch intra-op threads (set explicitly)") \
  X(choice, schedule, LrSchedule, kLrScheduleNames, "adaptive: KL-driven within [lr_min, lr_max] (rsl_rl); fixed: learning_rate throughout") \
  X(choice, action_distribution, ActionDistribution, kActionDistributionNames, "clipped: Gaussian around the scaled-tanh mean, clipped for the env (legged_gym); squashed: tanh of a Gaussian (SAC)") \
  X(choice, activation, Activation, kActivationNames, "nonlinearity between the hidden layers")
// clang-format on

/// PPO and network hyper-parameters (rsl_rl names and defaults; the values in use live in the YAML config).
struct PpoConfig {
  TANDEM_PPO_KEYS(TANDEM_CONFIG_MEMBER)
  /// The first this many iterations of a run update the critic alone (the actor and its noise frozen, the learning
  /// rate not adapted): a fine-tune's critic learns the new rewards before its advantages move a trained actor.
  /// kClipped: a ~ N(low + (tanh(mu(o)) + 1)/2 (high - low), sigma) in action units, clipped to the range
  /// for the env (legged_gym's head); kSquashed: u ~ N(mu(o), sigma), a = the same map of u (SAC's head).
  std::vector<int> actor_hidden_dims;
  std::vector<int> critic_hidden_dims;
  /// MAPPO's ValueNorm: the critic predicts values normalised by a running mean/std of the returns (stored in
  /// checkpoints). `tandem train --method mappo` turns it on whatever this says.
  /// Mirror symmetry (Mittal et al. 2024, as rsl_rl): every mini-batch is doubled with its mirror image (the
  /// task's observation and action reflections, PolicySpec::symmetry), and/or a mirror loss
  /// |mu(M_o o) - M_a mu(o)|^2 is added with this coefficient.
};

/// Reads and range-checks the `ppo` section, the modes' names into their enums; a bad value is a UserError naming
/// file, line and key.
PpoConfig read_ppo(const YamlMap& m);
/// The `ppo` keys, for `tandem check --keys`.
std::vector<ConfigKeyDoc> ppo_keys();

}  // namespace tandem
