#pragma once
// Proximal Policy Optimization (Schulman et al. 2017) in the shape of rsl_rl: four verbs, `act`,
// `process_env_step`, `compute_returns`, `update`, over a rollout buffer of num_envs x num_steps_per_env
// transitions. Task-independent: it sees flat float observations and actions and nothing of the carrying
// task, so the locomotion policy of a later issue trains with the same code. libtorch stays behind this
// header (PIMPL): including it does not pull torch/torch.h into the rest of the tree.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace tandem {

/// PPO and network hyper-parameters (rsl_rl names and defaults; the values in use live in the YAML config).
struct PpoConfig {
  int num_steps_per_env = 24;      ///< rollout length per env and iteration
  int num_learning_epochs = 5;
  int num_mini_batches = 4;
  double clip_param = 0.2;
  double gamma = 0.99;
  double lam = 0.95;
  double value_loss_coef = 1.0;
  bool use_clipped_value_loss = true;
  double entropy_coef = 0.005;
  double learning_rate = 1e-3;
  std::string schedule = "adaptive";  ///< "adaptive" (KL-driven) or "fixed"
  double desired_kl = 0.01;
  double lr_min = 1e-5, lr_max = 1e-2;
  double max_grad_norm = 1.0;
  double init_noise_std = 1.0;     ///< initial std of the Gaussian before the tanh squash
  double min_log_std = -5.0, max_log_std = 1.0;  ///< clamp of the learned log-std
  std::vector<int> actor_hidden_dims = {128, 128, 128};
  std::vector<int> critic_hidden_dims = {128, 128, 128};
  std::string activation = "elu";  ///< "elu", "relu" or "tanh"
  bool normalize_observations = true;  ///< running mean/std normaliser, stored in checkpoints
  int num_threads = 2;             ///< torch intra-op threads (set explicitly)
};

/// What the policy is for: sizes, the action range of the scaled tanh, and an id of the observation layout
/// (a checkpoint for another layout is refused).
struct PolicySpec {
  int obs_dim = 0;
  int action_dim = 0;
  std::vector<float> action_low, action_high;  ///< per action; a = low + (tanh(u) + 1) / 2 (high - low)
  std::string layout_id;                       ///< e.g. "carry-v1:obs313:act6"
};

/// Figures of one update, for the progress line and the CSV log.
struct PpoUpdateStats {
  double value_loss = 0.0;
  double surrogate_loss = 0.0;
  double entropy = 0.0;       ///< mean entropy estimate of the squashed policy [nats]
  double kl = 0.0;            ///< mean KL(old || new) over the last epoch's mini-batches
  double learning_rate = 0.0; ///< after the adaptive schedule
  double mean_std = 0.0;      ///< mean Gaussian std (pre-squash)
  double clip_fraction = 0.0;
};

/// The policy and its learner. The actor is an MLP with a tanh-squashed Gaussian head: u ~ N(mu(o), sigma),
/// a = low + (tanh(u) + 1)/2 (high - low); sigma is a learned, state-independent, clamped log-std.
class Ppo {
 public:
  Ppo(const PpoConfig& cfg, const PolicySpec& spec, int num_envs, std::uint64_t seed);
  ~Ppo();
  Ppo(const Ppo&) = delete;
  Ppo& operator=(const Ppo&) = delete;

  /// Samples an action per env for `obs` (num_envs x obs_dim) into `actions` (num_envs x action_dim),
  /// updates the observation normaliser, and stores the transition's observation, pre-squash action,
  /// log-prob and value in the rollout buffer.
  void act(const float* obs, float* actions);
  /// Stores the step's rewards and done flags. Timeouts are bootstrapped: r += gamma * V(s) for envs whose
  /// episode ran out of time (rsl_rl's convention), so the value does not learn a false terminal.
  void process_env_step(const float* rewards, const std::uint8_t* dones, const std::uint8_t* time_outs);
  /// GAE over the full buffer with V(last_obs) as the bootstrap:
  ///   delta_t = r_t + gamma * V(s_{t+1}) * (1 - done_t) - V(s_t)
  ///   A_t     = delta_t + gamma * lambda * (1 - done_t) * A_{t+1},   R_t = A_t + V(s_t);
  /// advantages are then normalised over the whole rollout.
  void compute_returns(const float* last_obs);
  /// num_learning_epochs x num_mini_batches steps of Adam on the clipped surrogate, the (clipped) value loss
  /// and the entropy bonus, with gradient-norm clipping and the adaptive learning rate; clears the buffer.
  PpoUpdateStats update();

  /// Deterministic actions (the squashed mean) for `n` observations, with the normaliser frozen.
  void act_deterministic(const float* obs, float* actions, int n) const;
  /// Value estimates for `n` observations.
  void values(const float* obs, float* out, int n) const;

  /// Writes the networks, log-std, normaliser, optimiser state, spec, config and `iteration` atomically
  /// (a temporary file, then rename).
  void save(const std::string& path, int iteration) const;
  /// Loads a checkpoint; a missing, corrupt or incompatible file (other layout_id or sizes) is a UserError.
  /// Returns the iteration stored in it.
  int load(const std::string& path);

  const PpoConfig& config() const;
  const PolicySpec& spec() const;
  double learning_rate() const;
  int num_envs() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Squashes pre-tanh actions into [low, high] (the same map the actor uses), for tests and tools.
void squash_actions(const float* u, float* a, int n, const PolicySpec& spec);

/// log pi(a) of the squashed Gaussian at pre-squash sample u (one action vector of size spec.action_dim):
/// sum_k [log N(u_k; mu_k, sigma_k) - log((high_k - low_k)/2 (1 - tanh(u_k)^2))].
double squashed_gaussian_log_prob(const float* u, const float* mu, const float* log_std, const PolicySpec& spec);

}  // namespace tandem
