#pragma once
// Proximal Policy Optimization (Schulman et al. 2017) in the shape of rsl_rl: four verbs, `act`,
// `process_env_step`, `compute_returns`, `update`, over a rollout buffer of num_envs x num_steps_per_env
// transitions. Task-independent: it sees flat float observations and actions and nothing of the carrying
// task, so the full-body robot's locomotion policy (train --task locomotion) trains with the same code. libtorch
// stays behind this header (PIMPL): including it does not pull torch/torch.h into the rest of the tree.
// The pieces, in src/rl: ppo.cpp the algorithm's construction and act, process_env_step, compute_returns,
// ppo_update.cpp update (its loss terms and learning-rate schedule), ppo_impl.h their shared state,
// ppo_config.{h,cpp} the hyper-parameters and their modes, networks.{h,cpp} the MLP and its init, storage.{h,cpp}
// the rollout buffer and GAE, checkpoint.{h,cpp} save/load, runtime.{h,cpp} the process-wide set-up, ppo_math.cpp
// the torch-free distribution maths below, timing.cpp time_policy, normalizer.{h,cpp}.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/agent_slice.h"
#include "rl/ppo_config.h"
#include "core/mlp.h"
#include "core/symmetry.h"
#include "rl/storage.h"  // RolloutScalars, compute_gae

namespace tandem {

class Distributed;

// PpoConfig (the hyper-parameters, rsl_rl names) is the rl module's config section, rl/ppo_config.h.

/// What the policy is for: sizes, the action range of the scaled tanh, an id of the observation layout (a
/// checkpoint for another layout is refused) and the actor's structure.
struct PolicySpec {
  int obs_dim = 0;
  int action_dim = 0;
  std::vector<float> action_low, action_high;  ///< per action; a = low + (tanh(u) + 1) / 2 (high - low)
  std::string layout_id;                       ///< e.g. "carry-v1:obs313:act6"
  /// Empty: one centralized actor on the whole observation. Otherwise a decentralized actor (MAPPO's shared
  /// policy): one MLP, its parameters and log-std shared by all agents, applied to each agent's local
  /// observation (its obs_indices of the normalised observation) followed by a one-hot of the agent's index; its
  /// outputs fill the agent's action_indices of the joint action. All agents need the same numbers of
  /// observation and action indices, and the action indices must cover 0..action_dim-1 once each. The critic
  /// always sees the whole observation.
  std::vector<AgentSlice> agents;
  /// The task's mirror maps (empty: none); required by ppo.symmetry_augmentation and ppo.mirror_loss_coef.
  SignedPermutation obs_mirror, action_mirror;
};

/// Figures of one update, for the progress line and the CSV log.
struct PpoUpdateStats {
  double value_loss = 0.0;
  double surrogate_loss = 0.0;
  double entropy = 0.0;        ///< mean entropy of the action distribution [nats] (estimated if squashed)
  double kl = 0.0;             ///< mean KL(old || new) over the last epoch's mini-batches
  double learning_rate = 0.0;  ///< after the adaptive schedule
  double mean_std = 0.0;       ///< mean Gaussian std (action units if clipped, pre-squash if squashed)
  double clip_fraction = 0.0;
  double mirror_loss = 0.0;   ///< mean |mu(M_o o) - M_a mu(o)|^2 (0 unless mirror_loss_coef > 0)
  double distill_loss = 0.0;  ///< mean distillation term over the labelled transitions (0 unless distill_coef > 0)
  double bound_loss = 0.0;    ///< mean bound loss on the actor's outputs (0 unless bound_loss_coef > 0)
};

/// The policy and its learner. The actor (centralized, or one shared MLP per agent: PolicySpec::agents) has an
/// output y(o) that becomes, through the scaled tanh
/// s(y) = low + (tanh(y) + 1)/2 (high - low), either (cfg.action_distribution) the mean of a Gaussian in
/// action units, a ~ N(s(y), sigma), clipped to [low, high] for the env (kClipped), or a squashed Gaussian,
/// u ~ N(y, sigma), a = s(u) (kSquashed). sigma is a learned, state-independent, clamped log-std; the
/// deterministic action is s(y) in both.
/// With agents, each agent's log-prob is the sum over its own action entries and the surrogate takes one ratio
/// and one clip per agent and transition (MAPPO's per-agent samples), all with the transition's advantage; the
/// KL and the entropy are summed over all action entries, as for the centralized actor.
/// With cfg.value_normalization the critic predicts values normalised by a ValueNormalizer of the returns
/// (updated once per update() with the rollout's returns, before its epochs); the value loss is on normalised
/// returns, and the buffer, GAE, the timeout bootstrap and values() use de-normalised values.
/// Construction sets process-wide knobs: torch's thread count (cfg.num_threads), a single-threaded OpenBLAS
/// (so that its pool and torch's do not oversubscribe the cores) and fixed glibc malloc thresholds (so that
/// tensor memory is not page-faulted anew on every call): configure_torch_runtime of rl/runtime.h.
class Ppo {
 public:
  Ppo(const PpoConfig& cfg, const PolicySpec& spec, int num_envs, std::uint64_t seed);
  ~Ppo();
  Ppo(const Ppo&) = delete;
  Ppo& operator=(const Ppo&) = delete;

  /// Samples an action per env for `obs` (num_envs x obs_dim) into `actions` (num_envs x action_dim, inside
  /// the range), updates the observation normaliser, and stores the transition's observation, Gaussian sample
  /// (unclipped, or pre-squash), log-prob and value in the rollout buffer (the observation as normalised at this step, as rsl_rl does).
  /// More than num_steps_per_env calls before update(), or two without process_env_step(), is a bug.
  void act(const float* obs, float* actions);
  /// Stores the step's rewards and done flags. Timeouts are bootstrapped: r += gamma * V(s) for envs whose
  /// episode ran out of time (rsl_rl's convention), so the value does not learn a false terminal.
  /// `time_outs` may be null (no timeouts); an env that timed out should also be flagged done.
  void process_env_step(const float* rewards, const std::uint8_t* dones, const std::uint8_t* time_outs);
  /// Labels the transitions of the last act() with a teacher's deterministic actions (num_envs x action_dim, in
  /// action units) where `labelled[i]` is 1 (null: every env), for the distillation term of update() (cfg.distill_coef):
  ///   L_distill = mean over labelled transitions of sum_k ((s(y_k(o)) - a_teacher_k) / half_range_k)^2,
  /// s the scaled tanh of the actor head (under symmetry augmentation the mirrored half with the mirrored labels).
  /// Between act() and process_env_step() only; unlabelled transitions add nothing.
  void set_teacher_actions(const float* teacher_actions, const std::uint8_t* labelled);
  /// GAE over the full buffer with V(last_obs) as the bootstrap:
  ///   delta_t = r_t + gamma * V(s_{t+1}) * (1 - done_t) - V(s_t)
  ///   A_t     = delta_t + gamma * lambda * (1 - done_t) * A_{t+1},   R_t = A_t + V(s_t);
  /// advantages are then normalised over the whole rollout.
  void compute_returns(const float* last_obs);
  /// num_learning_epochs x num_mini_batches steps of Adam on the clipped surrogate, the (clipped) value loss
  /// and the entropy bonus, with gradient-norm clipping and the adaptive learning rate; clears the buffer.
  PpoUpdateStats update();
  /// With `on`, update() trains the critic alone: the loss is the value loss, the actor's and log-std's gradients
  /// are left undefined (so Adam leaves them, momentum included), and the adaptive learning rate holds (a frozen
  /// actor's KL is ~0 and would raise it). The trainer sets it for ppo.critic_warmup_iterations.
  void set_critic_only(bool on);

  /// Deterministic actions s(y(o)) for `n` observations, with the normaliser frozen.
  void act_deterministic(const float* obs, float* actions, int n) const;
  /// The deterministic actor as plain weights (normaliser, layers, scaled tanh) for deployment without torch;
  /// MlpPolicy::act equals act_deterministic up to float rounding. Only a centralized actor exports.
  MlpPolicy export_actor() const;
  /// The decentralized actor as one frozen policy per agent k = spec().agents[k]: it takes the agent's local
  /// observation (its obs_indices of the raw observation, in order) with the normaliser's entries of those
  /// indices, holds the shared MLP with the agent's one-hot input folded into the first layer's bias
  /// (b + W[:, local_dim + k]), and writes the agent's action_indices of the joint action (their range). Running
  /// each on its slice and scattering the outputs equals act_deterministic up to float rounding. Only a
  /// decentralized actor exports so.
  std::vector<MlpPolicy> export_agent_actors() const;
  /// Value estimates for `n` observations, with the normaliser frozen (de-normalised under value normalization).
  void values(const float* obs, float* out, int n) const;

  /// Writes the networks, log-std, normalisers, optimiser state, spec (agents too), config and `iteration` atomically
  /// (a temporary file, then rename).
  void save(const std::string& path, int iteration) const;
  /// Loads a checkpoint; a missing, corrupt or incompatible file (other layout_id, sizes or agent structure) is
  /// a UserError naming the difference. Restores the adaptive learning rate and the sampler state too, so
  /// training resumes where it stopped (under the fixed schedule the rate is the config's learning_rate). The checkpoint's action_distribution (older checkpoints: squashed) and
  /// value normalization with its statistics (older checkpoints: off) replace the config's. Returns the
  /// iteration stored in it. A rollout in progress is discarded.
  int load(const std::string& path);
  /// Loads a checkpoint of a policy that observed only the first `stored.obs_dim` entries of this policy's
  /// observation (`stored` its spec, e.g. trained without observation.motion; a decentralized actor's agents read
  /// their stored entries among more): every parameter is copied, the first layers' weights of the new entries
  /// start at zero (the policy acts exactly as the stored one), their normaliser at mean 0 and variance 1, and
  /// Adam starts afresh. Returns the stored iteration.
  int load_widened(const std::string& path, const PolicySpec& stored);

  /// Makes this learner one rank of a data-parallel run over `comm` (not owned, outlives this; null: alone).
  /// Rank 0's parameters are broadcast now. From then on every rank samples its slice of one noise draw for
  /// world_size x num_envs envs, the observation normaliser merges every rank's batch, the advantages and the
  /// returns' statistics are normalised over every rank's rollout, and every optimiser step averages the
  /// gradients and the KL of the adaptive learning rate over the ranks: all ranks step identically, as one
  /// learner with world_size x num_envs envs would (up to the order of float sums).
  void set_distributed(Distributed* comm);
  /// The parameters (actor, critic, log-std) flattened in that order, for checks that ranks agree.
  std::vector<float> flat_parameters() const;
  /// The gradient of the PPO loss over the whole rollout as one mini-batch at the current parameters (averaged
  /// over the ranks when distributed), flattened as flat_parameters; needs compute_returns and steps nothing
  /// (under value normalization the returns' statistics take the rollout, as update() would). For tests.
  std::vector<float> rollout_gradient();

  const PpoConfig& config() const;
  const PolicySpec& spec() const;
  double learning_rate() const;
  int num_envs() const;
  /// A copy of the rollout's per-transition scalars as stored so far, for tests and logs.
  RolloutScalars rollout_scalars() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Squashes pre-tanh actions into [low, high] (the same map the actor uses), for tests and tools.
void squash_actions(const float* u, float* a, int n, const PolicySpec& spec);

/// Added inside the log of the squash Jacobian, so that log pi stays finite where tanh saturates.
inline constexpr double kSquashJacobianEps = 1e-6;

/// One action entry's log pi: log N(u; mu, exp(log_std)), minus log(half_range (1 - tanh(u)^2) +
/// kSquashJacobianEps) when `squashed`. The sums below, and each agent's log-prob of a decentralized actor, add
/// these up.
double action_entry_log_prob(double u, double mu, double log_std, double half_range, bool squashed);

/// log N(x; mean, exp(log_std)) of one `dim`-vector with a diagonal covariance: the log-prob of the clipped
/// distribution at its unclipped sample (clipping happens in the env, as in rsl_rl). log_std used as given.
double gaussian_log_prob(const float* x, const float* mean, const float* log_std, int dim);

/// Clips sampled actions into [low, high] per action, what the env receives under the clipped distribution.
void clip_actions(const float* x, float* a, int n, const PolicySpec& spec);

/// log pi(a) of the squashed Gaussian at pre-squash sample u (one action vector of size spec.action_dim):
/// sum_k [log N(u_k; mu_k, sigma_k) - log((high_k - low_k)/2 (1 - tanh(u_k)^2) + kSquashJacobianEps)].
/// log_std is used as given (no clamp).
double squashed_gaussian_log_prob(const float* u, const float* mu, const float* log_std, const PolicySpec& spec);

/// Monte Carlo entropy of the squashed Gaussian, -E[log pi(a)], over `samples` draws u ~ N(mu, exp(log_std))
/// from a generator seeded with `seed`. For tests of the entropy figure.
double squashed_gaussian_entropy_estimate(const float* mu, const float* log_std, const PolicySpec& spec, int samples,
                                          std::uint64_t seed);

/// Median wall-clock cost of policy evaluation [microseconds], for `tandem bench policy`: a raw libtorch forward
/// of an actor MLP (cfg.actor_hidden_dims) at batch 1 and 512, Ppo::act_deterministic at batch 1 and Ppo::act
/// (sampling, critic, normaliser update, buffer write) at batch 512.
struct PolicyTiming {
  double raw_forward_us_b1 = 0.0;
  double act_deterministic_us_b1 = 0.0;
  double raw_forward_us_b512 = 0.0;
  double act_us_b512 = 0.0;
};

/// Measures PolicyTiming with `repeats` timed calls per figure (after a warm-up), on cfg.num_threads threads.
/// In rl/timing.cpp: the raw forward needs torch, which stays inside src/rl.
PolicyTiming time_policy(int obs_dim, int action_dim, const PpoConfig& cfg, int repeats);

}  // namespace tandem
