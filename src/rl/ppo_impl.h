#pragma once
// Ppo's state (the PIMPL of rl/ppo.h) and its helpers, shared by ppo.cpp (construction, the rollout verbs, the
// deterministic actor, save/load) and ppo_update.cpp (update). Internal to src/rl: it includes torch.
#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <algorithm>
#include <cstring>
#include <memory>
#include <utility>
#include <vector>

#include "core/error.h"
#include "rl/distributed.h"
#include "rl/networks.h"
#include "rl/normalizer.h"
#include "rl/ppo.h"
#include "rl/storage.h"

namespace tandem {

struct Ppo::Impl {
  Impl(const PpoConfig& c, const PolicySpec& s, int envs, std::uint64_t seed);

  PpoConfig cfg;
  PolicySpec spec;
  int num_envs;
  at::Generator gen;
  Mlp actor{nullptr}, critic{nullptr};
  // [action_dim] centralized, [per-agent actions] shared by the agents; learned, clamped to [min_log_std,
  // max_log_std] after every step.
  torch::Tensor log_std;
  std::unique_ptr<torch::optim::Adam> optimizer;
  double lr;
  RunningNormalizer normalizer;
  ValueNormalizer value_norm{0.5};  // the returns' statistics; used under cfg.value_normalization
  std::vector<float> half_range;    // (high - low) / 2 per action

  // The decentralized actor (spec.agents); num_agents = 0 for the centralized one.
  int num_agents = 0;
  int64_t local_obs_dim = 0, local_action_dim = 0;  // per agent, without the one-hot
  torch::Tensor agent_obs_index;     // [agents * local_obs_dim] long: the agents' obs_indices, in agent order
  torch::Tensor agent_one_hot;       // [agents, agents] float identity: row k is agent k's index input
  torch::Tensor agent_action_index;  // [agents * local_action_dim] long: the agents' action_indices, in agent order
  torch::Tensor joint_from_agents;   // [action_dim] long: where joint action j sits in agent_action_index
  torch::Tensor log_std_of_joint;    // [action_dim] long: the shared log-std entry of joint action j
  std::vector<int> log_std_of_joint_v;

  RolloutStorage rollout;       // num_steps_per_env x num_envs transitions
  Distributed* comm = nullptr;  // a data-parallel run's group (Ppo::set_distributed); null: alone

  // The data-parallel steps (ppo_distributed.cpp).
  /// The normaliser's merge of every rank's `obs` (and then `mirror`, when not null) batch.
  void update_normalizer_distributed(const float* obs, const float* mirror);
  /// The gradients of `params` flattened (zeros where a gradient is undefined), and their inverse.
  std::vector<float> flat_gradients(const std::vector<torch::Tensor>& params) const;
  void set_gradients(const std::vector<torch::Tensor>& params, const std::vector<float>& flat) const;
  /// optimizer_step with the gradients and `kl` averaged over the ranks (one all-reduce) and the adaptive
  /// learning rate driven by the mean KL; returns that KL.
  double distributed_step(const torch::Tensor& loss, const std::vector<torch::Tensor>& params, double kl);
  /// Sums `n` doubles over the ranks in place (nothing when alone).
  void reduce_sum(double* x, std::size_t n) const {
    if (comm) comm->all_reduce_sum(x, n);
  }

  // Mirror symmetry (cfg.symmetry_augmentation, cfg.mirror_loss_coef > 0): the mirrored observations of the
  // rollout (normalised as obs, in rollout.obs_mirror), and the action map as tensors.
  bool symmetric = false;
  bool critic_only = false;  ///< set_critic_only: the update trains the critic alone
  std::vector<float> obs_scratch;
  torch::Tensor action_mirror_index, action_mirror_sign;

  // Construction steps (ppo.cpp), in the order the constructor takes them.
  /// Checks the spec's sizes and action range and the rollout's size against num_mini_batches; fills half_range.
  void check_spec();
  /// The decentralized actor's index tensors (nothing for a centralized one).
  void init_agents();
  /// The actor, the critic and the log-std, drawn from `gen` in that order, and Adam over them.
  void init_networks();
  /// The mirror maps as tensors, checked, under cfg.symmetry_augmentation or cfg.mirror_loss_coef > 0.
  void init_symmetry();

  // act's steps (ppo.cpp).
  /// Normalises `obs` (and its mirror image) into the rollout's row `row`, updating the normaliser first.
  void store_observations(const float* obs, std::size_t row);
  /// Writes the Gaussian's mean, the sample u = mean + sigma noise and its log-prob(s) at rollout row `row`, from
  /// the actor's outputs `y` and the standard normal `noise` (num_envs x action_dim each).
  void store_samples(std::size_t row, const float* y, const float* noise);

  // update's steps and their types (ppo_update.cpp, where each is described).
  struct RolloutTensors;
  struct MiniBatch;
  struct PolicyOutput;
  struct LossTerms;
  struct UpdateSums;
  RolloutTensors rollout_tensors();
  MiniBatch mini_batch(const RolloutTensors& r, const torch::Tensor& idx) const;
  torch::Tensor gaussian_mean(const torch::Tensor& y, const RolloutTensors& r) const;
  PolicyOutput policy(const MiniBatch& mb, const RolloutTensors& r);
  double policy_kl(const PolicyOutput& p, const MiniBatch& mb, const RolloutTensors& r) const;
  void adapt_learning_rate(double kl);
  std::pair<torch::Tensor, torch::Tensor> log_prob_and_entropy(const PolicyOutput& p, const MiniBatch& mb,
                                                               const RolloutTensors& r) const;
  torch::Tensor mirror_loss(const PolicyOutput& p, const MiniBatch& mb, const RolloutTensors& r);
  torch::Tensor distill_loss(const PolicyOutput& p, const MiniBatch& mb, const RolloutTensors& r) const;
  torch::Tensor bound_loss(const PolicyOutput& p) const;
  LossTerms losses(const PolicyOutput& p, const MiniBatch& mb, const RolloutTensors& r);
  void optimizer_step(const torch::Tensor& loss, const std::vector<torch::Tensor>& params);
  PpoUpdateStats update_stats(const UpdateSums& sums) const;

  /// The learning rate after loading a checkpoint that stored `stored`: the adaptive schedule continues from it, a
  /// fixed one is cfg.learning_rate throughout.
  double rate_after_load(double stored) const {
    return cfg.schedule == LrSchedule::kFixed ? cfg.learning_rate : stored;
  }
  /// Whether the actions are clipped (cfg.action_distribution), not squashed.
  bool clipped() const { return cfg.action_distribution == ActionDistribution::kClipped; }
  torch::Tensor mirror_actions(const torch::Tensor& a) const {
    return a.index_select(1, action_mirror_index) * action_mirror_sign;
  }
  /// Per-transition log-prob groups of the mirrored transitions: the same for a centralized actor, the agents'
  /// columns swapped for two agents (the mirror swaps them).
  torch::Tensor mirror_groups(const torch::Tensor& t) const { return num_agents == 2 ? t.flip({1}) : t; }

  std::vector<torch::Tensor> parameters() const {
    std::vector<torch::Tensor> p = actor->parameters();
    for (const auto& t : critic->parameters()) p.push_back(t);
    p.push_back(log_std);
    return p;
  }
  /// The clamped log-std per joint action.
  std::vector<float> clamped_log_std() const {
    std::vector<float> out = tensor_vector<float>(log_std.detach());
    for (float& x : out) x = std::clamp(x, static_cast<float>(cfg.min_log_std), static_cast<float>(cfg.max_log_std));
    if (num_agents == 0) return out;
    std::vector<float> joint(spec.action_dim);
    for (int j = 0; j < spec.action_dim; ++j) joint[j] = out[log_std_of_joint_v[j]];
    return joint;
  }
  /// Log-prob entries per transition: 1 centralized, one per agent otherwise.
  int log_prob_groups() const { return std::max(num_agents, 1); }
  /// The actor's output y(o) for normalised observations x [n, obs_dim], as a joint action [n, action_dim].
  /// Decentralized: the shared MLP on [x[obs_indices of agent k], onehot(k)] for every agent k at once,
  /// its outputs scattered to each agent's action_indices.
  torch::Tensor actor_forward(const torch::Tensor& x) {
    if (num_agents == 0) return actor->forward(x);
    const int64_t n = x.size(0);
    const torch::Tensor local = x.index_select(1, agent_obs_index).view({n, num_agents, local_obs_dim});
    const torch::Tensor input =
        torch::cat({local, agent_one_hot.unsqueeze(0).expand({n, num_agents, num_agents})}, /*dim=*/-1);
    return actor->forward(input).reshape({n, num_agents * local_action_dim}).index_select(1, joint_from_agents);
  }
  /// The (clamped) log-std as one entry per joint action.
  torch::Tensor joint_log_std(const torch::Tensor& log_std_own) const {
    return num_agents == 0 ? log_std_own : log_std_own.index_select(0, log_std_of_joint);
  }
  /// Sums per-action terms [n, action_dim] into log-prob terms: [n] centralized, [n, agents] over each agent's
  /// own actions.
  torch::Tensor per_agent_sum(const torch::Tensor& t) const {
    if (num_agents == 0) return t.sum(-1);
    return t.index_select(1, agent_action_index).view({t.size(0), num_agents, local_action_dim}).sum(-1);
  }
  void normalize(const float* x, float* y, int n) const {
    if (cfg.normalize_observations)
      normalizer.normalize(x, y, n);
    else
      std::memcpy(y, x, sizeof(float) * static_cast<std::size_t>(n) * spec.obs_dim);
  }
  void set_lr(double new_lr) {
    lr = new_lr;
    for (auto& group : optimizer->param_groups()) static_cast<torch::optim::AdamOptions&>(group.options()).lr(lr);
  }
  /// `forward` on `n` observations normalised with the frozen normaliser, under InferenceMode; `use` reads the
  /// contiguous output. torch's forward() is non-const, but the call changes no state.
  template <class Forward, class Use>
  void frozen_forward(Forward forward, const float* obs, int n, Use use) const {
    TANDEM_CHECK(n >= 0, "negative batch size");
    if (n == 0) return;
    std::vector<float> x(static_cast<std::size_t>(n) * spec.obs_dim);
    normalize(obs, x.data(), n);
    torch::InferenceMode inference;
    const torch::Tensor y = forward(torch::from_blob(x.data(), {n, spec.obs_dim}, torch::kFloat)).contiguous();
    use(y.data_ptr<float>());
  }
};

}  // namespace tandem
