#pragma once
// The rollout buffer of rl/ppo.h in the shape of rsl_rl's RolloutStorage: num_steps_per_env x num_envs
// transitions, each per-transition array row-major by step (transition j = step * num_envs + env), and GAE
// over it. Plain C++, no torch.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace tandem {

/// Per-transition scalars of the rollout buffer, steps x envs, row-major by step. `rewards` include the
/// timeout bootstrap; `returns` and `advantages` (normalised) are filled by compute_returns.
struct RolloutScalars {
  int steps = 0;  ///< transitions stored per env so far
  int envs = 0;
  std::vector<float> rewards, values, returns, advantages;
  std::vector<std::uint8_t> dones;
};

/// Generalised advantage estimation over steps x envs arrays (row-major by step, dones 0/1), with
/// V(s_T) = last_values (one per env):
///   delta_t = r_t + gamma * V(s_{t+1}) * (1 - done_t) - V(s_t)
///   A_t     = delta_t + gamma * lambda * (1 - done_t) * A_{t+1},   A_T = 0,   R_t = A_t + V(s_t).
/// Writes the raw (not normalised) advantages and the returns. RolloutStorage::compute_returns uses it.
void compute_gae(const float* rewards, const float* values, const std::uint8_t* dones, const float* last_values,
                 int steps, int envs, double gamma, double lam, float* advantages, float* returns);

/// The transitions of one rollout. Ppo::act writes a step's observations, samples, means, log-probs and values,
/// Ppo::process_env_step its rewards and dones (and advances `step`); compute_returns fills returns and
/// advantages once the buffer is full; Ppo::update reads it all and clears it.
struct RolloutStorage {
  static constexpr double kAdvantageEps = 1e-8;  ///< advantages are (A - mean) / (std + eps)

  RolloutStorage() = default;
  /// Room for steps_per_env x envs transitions of `obs_dim` observations and `action_dim` actions, with
  /// `log_prob_groups` log-probs per transition (1, or one per agent) and, when `mirrored`, the mirrored
  /// observations too.
  RolloutStorage(int steps_per_env, int envs, int obs_dim, int action_dim, int log_prob_groups, bool mirrored);

  int steps_per_env = 0, envs = 0;
  int step = 0;                    ///< transitions completed per env
  bool awaiting_env_step = false;  ///< act() done, process_env_step() pending
  bool returns_ready = false;      ///< compute_returns() done, update() pending

  std::vector<float> obs;         ///< normalised with the normaliser of the act() call
  std::vector<float> obs_mirror;  ///< the mirrored observations, normalised as obs (mirror symmetry only)
  std::vector<float> u, mu;       ///< Gaussian sample (unclipped or pre-squash) and the Gaussian's mean
  std::vector<float> log_prob;    ///< per transition, or per transition and agent (agent fastest)
  std::vector<float> value;       ///< V(s), de-normalised
  std::vector<float> value_pred;  ///< the critic's output (normalised under value normalization)
  std::vector<float> reward, advantage, ret;
  std::vector<std::uint8_t> done;
  std::vector<float> sample_log_std;  ///< the clamped log-std the rollout was sampled with (per joint action)
  /// Distillation (Ppo::set_teacher_actions): a teacher's deterministic action per transition, in action units,
  /// and 1 where a teacher labelled the transition (0 elsewhere: act() clears its row).
  std::vector<float> teacher_action;
  std::vector<std::uint8_t> teacher_mask;

  /// steps_per_env x envs: the buffer's capacity in transitions.
  std::size_t transitions() const { return static_cast<std::size_t>(steps_per_env) * envs; }
  /// Index of the current step's first transition.
  std::size_t row() const { return static_cast<std::size_t>(step) * envs; }
  /// Starts a new rollout (the arrays keep their size; their contents are overwritten).
  void clear();
  /// GAE (compute_gae) over the full buffer with V(s_T) = last_values (one per env), then the advantages
  /// normalised over the whole rollout, A <- (A - mean) / (std + kAdvantageEps), std unbiased (as torch.std).
  /// With `reduce_sum` (a data-parallel run: sums its doubles over every rank in place), the mean and std are
  /// those of every rank's advantages together.
  void compute_returns(const float* last_values, double gamma, double lam,
                       const std::function<void(double*, std::size_t)>& reduce_sum = {});
  /// A copy of the per-transition scalars stored so far (returns and advantages once computed).
  RolloutScalars scalars() const;
};

}  // namespace tandem
