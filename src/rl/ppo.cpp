// The PPO algorithm of rl/ppo.h on libtorch, in the shape of rsl_rl's PPO: act (sample, log-prob, value into the
// rollout buffer), process_env_step (rewards, dones, the timeout bootstrap), compute_returns (GAE) and update
// (the clipped surrogate with rsl_rl's adaptive learning rate, value normalization and the mirror symmetry).
// The actor is centralized or shared by agents (MAPPO's). Its pieces: the MLP in rl/networks.cpp, the buffer and
// GAE in rl/storage.cpp, checkpoints in rl/checkpoint.cpp, the process-wide set-up in rl/runtime.cpp.
#include "rl/ppo.h"

#include <ATen/CPUGeneratorImpl.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "rl/checkpoint.h"
#include "rl/networks.h"
#include "rl/normalizer.h"
#include "rl/runtime.h"
#include "rl/storage.h"

namespace tandem {
namespace {

constexpr double kKlLogEps = 1e-5;       // rsl_rl's log(sigma / sigma_old + 1e-5) in the KL
constexpr double kAdaptiveKlHigh = 2.0;  // lr /= kLrFactor when kl > kAdaptiveKlHigh * desired_kl
constexpr double kAdaptiveKlLow = 0.5;   // lr *= kLrFactor when 0 < kl < kAdaptiveKlLow * desired_kl
constexpr double kLrFactor = 1.5;
const double kHalfLog2Pi = 0.5 * std::log(2.0 * M_PI);  // M_PI: C++17 under clang (CMakeLists.txt)

bool all_finite(const float* x, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

void validate_config(const PpoConfig& c) {
  const auto fail = [](const std::string& what) { throw UserError("ppo config: " + what); };
  if (c.num_steps_per_env < 1) fail("num_steps_per_env must be >= 1");
  if (c.num_learning_epochs < 1) fail("num_learning_epochs must be >= 1");
  if (c.num_mini_batches < 1) fail("num_mini_batches must be >= 1");
  if (!(c.clip_param > 0.0)) fail("clip_param must be > 0");
  if (!(c.gamma >= 0.0 && c.gamma <= 1.0)) fail("gamma must lie in [0, 1]");
  if (!(c.lam >= 0.0 && c.lam <= 1.0)) fail("lam must lie in [0, 1]");
  if (!(c.value_loss_coef >= 0.0)) fail("value_loss_coef must be >= 0");
  if (!std::isfinite(c.entropy_coef)) fail("entropy_coef must be finite");
  if (!(c.learning_rate > 0.0)) fail("learning_rate must be > 0");
  if (c.schedule != "adaptive" && c.schedule != "fixed") fail("schedule '" + c.schedule + "' is not adaptive or fixed");
  if (c.schedule == "adaptive" && !(c.desired_kl > 0.0)) fail("desired_kl must be > 0");
  if (!(c.lr_min > 0.0 && c.lr_min <= c.lr_max)) fail("need 0 < lr_min <= lr_max");
  if (!(c.max_grad_norm > 0.0)) fail("max_grad_norm must be > 0");
  if (c.action_distribution != "clipped" && c.action_distribution != "squashed")
    fail("action_distribution '" + c.action_distribution + "' is not clipped or squashed");
  if (!(c.init_noise_std > 0.0 && std::isfinite(c.init_noise_std))) fail("init_noise_std must be > 0");
  if (!(c.min_log_std < c.max_log_std)) fail("need min_log_std < max_log_std");
  if (!(c.value_normalization_beta > 0.0 && c.value_normalization_beta < 1.0))
    fail("value_normalization_beta must lie in (0, 1), got " + std::to_string(c.value_normalization_beta));
  for (int w : c.actor_hidden_dims)
    if (w < 1) fail("actor_hidden_dims must be positive");
  for (int w : c.critic_hidden_dims)
    if (w < 1) fail("critic_hidden_dims must be positive");
  parse_activation(c.activation);
  if (c.num_threads < 1) fail("num_threads must be >= 1");
}

/// Checks that `agents` describe a shared actor for `spec`: equal per-agent sizes, observation indices in
/// range, action indices covering 0..action_dim-1 once each. Broken specs are bugs of the caller.
void check_agents(const PolicySpec& spec) {
  if (spec.agents.empty()) return;
  const std::size_t d = spec.agents[0].obs_indices.size(), a = spec.agents[0].action_indices.size();
  TANDEM_CHECK(d > 0 && a > 0, "an agent needs observation and action indices");
  std::vector<int> covered(spec.action_dim, 0);
  for (std::size_t k = 0; k < spec.agents.size(); ++k) {
    const AgentSlice& s = spec.agents[k];
    TANDEM_CHECK(s.obs_indices.size() == d && s.action_indices.size() == a,
                 "agent " + std::to_string(k) + " has " + std::to_string(s.obs_indices.size()) + " observations and " +
                     std::to_string(s.action_indices.size()) + " actions, agent 0 " + std::to_string(d) + " and " +
                     std::to_string(a) + ": a shared actor needs equal sizes");
    for (int i : s.obs_indices)
      TANDEM_CHECK(i >= 0 && i < spec.obs_dim, "agent observation index " + std::to_string(i) + " out of range");
    for (int j : s.action_indices) {
      TANDEM_CHECK(j >= 0 && j < spec.action_dim, "agent action index " + std::to_string(j) + " out of range");
      ++covered[j];
    }
  }
  for (int j = 0; j < spec.action_dim; ++j)
    TANDEM_CHECK(covered[j] == 1, "joint action " + std::to_string(j) + " is output by " + std::to_string(covered[j]) +
                                      " agents, not exactly one");
}

/// log pi of one agent's actions: the sum over its joint-action entries `dims` of the per-entry Gaussian
/// log-density at the sample (minus the squash's log-Jacobian unless clipped), as gaussian_log_prob and
/// squashed_gaussian_log_prob compute it over all entries.
double agent_log_prob(const float* u, const float* mu, const float* log_std, const PolicySpec& spec,
                      const std::vector<int>& dims, bool clipped) {
  double logp = 0.0;
  for (int k : dims) {
    const double half_range = 0.5 * (static_cast<double>(spec.action_high[k]) - spec.action_low[k]);
    logp += action_entry_log_prob(u[k], mu[k], log_std[k], half_range, !clipped);
  }
  return logp;
}

}  // namespace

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
  std::vector<float> half_range;  // (high - low) / 2 per action

  // The decentralized actor (spec.agents); num_agents = 0 for the centralized one.
  int num_agents = 0;
  int64_t local_obs_dim = 0, local_action_dim = 0;  // per agent, without the one-hot
  torch::Tensor agent_obs_index;     // [agents * local_obs_dim] long: the agents' obs_indices, in agent order
  torch::Tensor agent_one_hot;       // [agents, agents] float identity: row k is agent k's index input
  torch::Tensor agent_action_index;  // [agents * local_action_dim] long: the agents' action_indices, in agent order
  torch::Tensor joint_from_agents;   // [action_dim] long: where joint action j sits in agent_action_index
  torch::Tensor log_std_of_joint;    // [action_dim] long: the shared log-std entry of joint action j
  std::vector<int> log_std_of_joint_v;

  RolloutStorage rollout;  // num_steps_per_env x num_envs transitions
  bool clipped;            // cfg.action_distribution == "clipped"

  // Mirror symmetry (cfg.symmetry_augmentation, cfg.mirror_loss_coef > 0): the mirrored observations of the
  // rollout (normalised as obs, in rollout.obs_mirror), and the action map as tensors.
  bool symmetric = false;
  std::vector<float> obs_scratch;
  torch::Tensor action_mirror_index, action_mirror_sign;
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

Ppo::Impl::Impl(const PpoConfig& c, const PolicySpec& s, int envs, std::uint64_t seed)
    : cfg(c),
      spec(s),
      num_envs(envs),
      gen(at::detail::createCPUGenerator(seed)),
      lr(c.learning_rate),
      normalizer(std::max(s.obs_dim, 1)),
      clipped(c.action_distribution == "clipped") {
  validate_config(cfg);
  TANDEM_CHECK(spec.obs_dim > 0 && spec.action_dim > 0, "policy spec needs obs_dim and action_dim");
  TANDEM_CHECK(static_cast<int>(spec.action_low.size()) == spec.action_dim &&
                   static_cast<int>(spec.action_high.size()) == spec.action_dim,
               "action_low/action_high must have action_dim entries");
  for (int k = 0; k < spec.action_dim; ++k) {
    TANDEM_CHECK(spec.action_low[k] < spec.action_high[k], "action_low must be below action_high");
    half_range.push_back(0.5f * (spec.action_high[k] - spec.action_low[k]));
  }
  TANDEM_CHECK(num_envs > 0, "Ppo needs at least one env");
  if (static_cast<int64_t>(cfg.num_steps_per_env) * num_envs < cfg.num_mini_batches)
    throw UserError("ppo config: num_mini_batches " + std::to_string(cfg.num_mini_batches) +
                    " exceeds the rollout's num_steps_per_env x num_envs transitions");
  configure_torch_runtime(cfg.num_threads);

  value_norm = ValueNormalizer(cfg.value_normalization_beta);
  check_agents(spec);
  num_agents = static_cast<int>(spec.agents.size());
  int actor_in = spec.obs_dim, actor_out = spec.action_dim;
  if (num_agents > 0) {
    local_obs_dim = static_cast<int64_t>(spec.agents[0].obs_indices.size());
    local_action_dim = static_cast<int64_t>(spec.agents[0].action_indices.size());
    actor_in = static_cast<int>(local_obs_dim) + num_agents;
    actor_out = static_cast<int>(local_action_dim);
    agent_obs_index = agents_tensor(spec.agents, &AgentSlice::obs_indices).flatten();
    agent_action_index = agents_tensor(spec.agents, &AgentSlice::action_indices).flatten();
    agent_one_hot = torch::eye(num_agents, torch::kFloat);
    std::vector<int64_t> joint_from(spec.action_dim);
    log_std_of_joint_v.resize(spec.action_dim);
    for (int k = 0; k < num_agents; ++k)
      for (int64_t i = 0; i < local_action_dim; ++i) {
        const int j = spec.agents[k].action_indices[i];
        joint_from[j] = k * local_action_dim + i;
        log_std_of_joint_v[j] = static_cast<int>(i);
      }
    joint_from_agents = vector_tensor(joint_from, torch::kLong);
    log_std_of_joint = vector_tensor(to_int64(log_std_of_joint_v), torch::kLong);
  }

  const Activation activation = parse_activation(cfg.activation);
  actor = Mlp(actor_in, cfg.actor_hidden_dims, actor_out, activation);
  critic = Mlp(spec.obs_dim, cfg.critic_hidden_dims, 1, activation);
  init_mlp(actor, kActorHeadGain, /*orthogonal_head=*/true, gen);
  init_mlp(critic, 0.0, /*orthogonal_head=*/false, gen);
  const double log_std0 = std::clamp(std::log(cfg.init_noise_std), cfg.min_log_std, cfg.max_log_std);
  log_std = torch::full({actor_out}, log_std0, torch::kFloat).requires_grad_(true);
  optimizer = std::make_unique<torch::optim::Adam>(parameters(), torch::optim::AdamOptions(lr));

  symmetric = cfg.symmetry_augmentation || cfg.mirror_loss_coef > 0.0;
  if (symmetric) {
    if (spec.obs_mirror.size() != spec.obs_dim || spec.action_mirror.size() != spec.action_dim)
      throw UserError("ppo config: symmetry_augmentation / mirror_loss_coef need the task's mirror maps, and " +
                      spec.layout_id + " has none of the right size");
    TANDEM_CHECK(spec.obs_mirror.is_involution() && spec.action_mirror.is_involution(), "mirror maps must be involutions");
    TANDEM_CHECK(num_agents == 0 || num_agents == 2, "mirror symmetry supports one or two agents");
    action_mirror_index = vector_tensor(to_int64(spec.action_mirror.index), torch::kLong);
    action_mirror_sign = vector_tensor(spec.action_mirror.sign, torch::kFloat);
  }
  rollout = RolloutStorage(cfg.num_steps_per_env, num_envs, spec.obs_dim, spec.action_dim, log_prob_groups(),
                           symmetric);
}

Ppo::Ppo(const PpoConfig& cfg, const PolicySpec& spec, int num_envs, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(cfg, spec, num_envs, seed)) {}

Ppo::~Ppo() = default;

void Ppo::act(const float* obs, float* actions) {
  Impl& m = *impl_;
  const int n = m.num_envs, d = m.spec.obs_dim, a = m.spec.action_dim;
  TANDEM_CHECK(!m.rollout.awaiting_env_step, "act called twice without process_env_step");
  TANDEM_CHECK(!m.rollout.returns_ready && m.rollout.step < m.cfg.num_steps_per_env,
               "rollout buffer full: act called more than num_steps_per_env times before update");
  TANDEM_CHECK(all_finite(obs, static_cast<std::size_t>(n) * d), "non-finite observation passed to Ppo::act");
  if (m.symmetric) {
    m.obs_scratch.resize(static_cast<std::size_t>(n) * d);
    m.spec.obs_mirror.apply(obs, m.obs_scratch.data(), n);
  }
  if (m.cfg.normalize_observations) {
    m.normalizer.update(obs, n);
    if (m.symmetric) m.normalizer.update(m.obs_scratch.data(), n);  // symmetric statistics
  }
  const std::size_t row = m.rollout.row();
  float* obs_n = m.rollout.obs.data() + row * d;
  m.normalize(obs, obs_n, n);
  if (m.symmetric) m.normalize(m.obs_scratch.data(), m.rollout.obs_mirror.data() + row * d, n);
  if (m.rollout.step == 0) m.rollout.sample_log_std = m.clamped_log_std();

  torch::InferenceMode inference;
  const torch::Tensor x = torch::from_blob(obs_n, {n, d}, torch::kFloat);
  const torch::Tensor mean = m.actor_forward(x).contiguous();
  const torch::Tensor v = m.critic->forward(x).contiguous();
  const torch::Tensor noise = torch::randn({n, a}, m.gen, torch::kFloat);
  const float* mean_p = mean.data_ptr<float>();
  const float* noise_p = noise.data_ptr<float>();
  const float* v_p = v.data_ptr<float>();
  float* u_p = m.rollout.u.data() + row * a;
  float* mu_p = m.rollout.mu.data() + row * a;
  // The Gaussian's mean: s(y) in action units (clipped) or y itself (squashed).
  if (m.clipped)
    squash_actions(mean_p, mu_p, n, m.spec);
  else
    std::memcpy(mu_p, mean_p, sizeof(float) * static_cast<std::size_t>(n) * a);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < a; ++k) {
      const std::size_t j = static_cast<std::size_t>(i) * a + k;
      u_p[j] = mu_p[j] + std::exp(m.rollout.sample_log_std[k]) * noise_p[j];
    }
    const std::size_t j = static_cast<std::size_t>(i) * a;
    if (m.num_agents == 0) {
      m.rollout.log_prob[row + i] = static_cast<float>(
          m.clipped ? gaussian_log_prob(u_p + j, mu_p + j, m.rollout.sample_log_std.data(), a)
                    : squashed_gaussian_log_prob(u_p + j, mu_p + j, m.rollout.sample_log_std.data(), m.spec));
    } else {
      for (int k = 0; k < m.num_agents; ++k)
        m.rollout.log_prob[(row + i) * m.num_agents + k] = static_cast<float>(agent_log_prob(
            u_p + j, mu_p + j, m.rollout.sample_log_std.data(), m.spec, m.spec.agents[k].action_indices, m.clipped));
    }
    m.rollout.value_pred[row + i] = v_p[i];
  }
  if (m.cfg.value_normalization)
    m.value_norm.denormalize(m.rollout.value_pred.data() + row, m.rollout.value.data() + row, n);
  else
    std::memcpy(m.rollout.value.data() + row, m.rollout.value_pred.data() + row, sizeof(float) * n);
  if (m.clipped)
    clip_actions(u_p, actions, n, m.spec);
  else
    squash_actions(u_p, actions, n, m.spec);
  m.rollout.awaiting_env_step = true;
}

void Ppo::process_env_step(const float* rewards, const std::uint8_t* dones, const std::uint8_t* time_outs) {
  Impl& m = *impl_;
  TANDEM_CHECK(m.rollout.awaiting_env_step, "process_env_step without a preceding act");
  TANDEM_CHECK(all_finite(rewards, m.num_envs), "non-finite reward passed to Ppo::process_env_step");
  const std::size_t row = m.rollout.row();
  for (int i = 0; i < m.num_envs; ++i) {
    float r = rewards[i];
    if (time_outs && time_outs[i]) r += static_cast<float>(m.cfg.gamma) * m.rollout.value[row + i];  // + gamma V(s_t)
    m.rollout.reward[row + i] = r;
    m.rollout.done[row + i] = dones[i] ? 1 : 0;
  }
  m.rollout.awaiting_env_step = false;
  ++m.rollout.step;
}

void Ppo::compute_returns(const float* last_obs) {
  Impl& m = *impl_;
  TANDEM_CHECK(m.rollout.step == m.cfg.num_steps_per_env && !m.rollout.awaiting_env_step && !m.rollout.returns_ready,
               "compute_returns needs a full rollout (num_steps_per_env act/process_env_step pairs)");
  TANDEM_CHECK(all_finite(last_obs, static_cast<std::size_t>(m.num_envs) * m.spec.obs_dim),
               "non-finite observation passed to Ppo::compute_returns");
  std::vector<float> last_values(m.num_envs);
  values(last_obs, last_values.data(), m.num_envs);
  m.rollout.compute_returns(last_values.data(), m.cfg.gamma, m.cfg.lam);
}

PpoUpdateStats Ppo::update() {
  Impl& m = *impl_;
  TANDEM_CHECK(m.rollout.returns_ready, "update needs compute_returns first");
  const int64_t batch = static_cast<int64_t>(m.rollout.transitions());
  const int64_t d = m.spec.obs_dim, a = m.spec.action_dim;
  const int64_t mini_batch = batch / m.cfg.num_mini_batches;  // a remainder is left out, as in rsl_rl
  const double clip = m.cfg.clip_param;
  const bool adaptive = m.cfg.schedule == "adaptive";

  const torch::Tensor obs_t = torch::from_blob(m.rollout.obs.data(), {batch, d}, torch::kFloat);
  const torch::Tensor u_t = torch::from_blob(m.rollout.u.data(), {batch, a}, torch::kFloat);
  const torch::Tensor mu_old_t = torch::from_blob(m.rollout.mu.data(), {batch, a}, torch::kFloat);
  // Old log-probs [batch] centralized, [batch, agents] decentralized (one ratio per agent and transition).
  const torch::Tensor logp_old_t =
      m.num_agents == 0
          ? torch::from_blob(m.rollout.log_prob.data(), {batch}, torch::kFloat)
          : torch::from_blob(m.rollout.log_prob.data(), {batch, static_cast<int64_t>(m.num_agents)}, torch::kFloat);
  // The critic's old outputs and its targets, both normalised under value normalization (the statistics take
  // this rollout's returns first).
  const torch::Tensor v_old_t = torch::from_blob(m.rollout.value_pred.data(), {batch}, torch::kFloat);
  const torch::Tensor adv_t = torch::from_blob(m.rollout.advantage.data(), {batch}, torch::kFloat);
  std::vector<float> ret_normalised;
  if (m.cfg.value_normalization) {
    m.value_norm.update(m.rollout.ret.data(), m.rollout.ret.size());
    ret_normalised.resize(m.rollout.ret.size());
    m.value_norm.normalize(m.rollout.ret.data(), ret_normalised.data(), m.rollout.ret.size());
  }
  const torch::Tensor ret_t = torch::from_blob(m.cfg.value_normalization ? ret_normalised.data() : m.rollout.ret.data(),
                                               {batch}, torch::kFloat);
  const torch::Tensor sigma_old = vector_tensor(m.rollout.sample_log_std, torch::kFloat).exp();
  const torch::Tensor half_range = vector_tensor(m.half_range, torch::kFloat);

  const torch::Tensor centre = vector_tensor(m.spec.action_low, torch::kFloat) + half_range;

  // Squashed: log |da/du| per stored sample, for log pi(a) = log N(u) - log |da/du|; it does not depend on the
  // parameters. Clipped: none (the log-prob is the Gaussian's at the unclipped sample).
  torch::Tensor log_jacobian;
  if (!m.clipped) {
    torch::NoGradGuard no_grad;
    const torch::Tensor t = torch::tanh(u_t);
    log_jacobian = m.per_agent_sum(torch::log(half_range * (1.0 - t * t) + kSquashJacobianEps));
  }
  const std::vector<torch::Tensor> params = m.parameters();
  const bool augment = m.cfg.symmetry_augmentation;
  const torch::Tensor obs_mirror_t =
      m.symmetric ? torch::from_blob(m.rollout.obs_mirror.data(), {batch, d}, torch::kFloat) : torch::Tensor();

  PpoUpdateStats stats;
  double value_sum = 0.0, surrogate_sum = 0.0, entropy_sum = 0.0, clip_sum = 0.0, kl_last_epoch = 0.0;
  double mirror_sum = 0.0;
  int updates = 0;
  for (int epoch = 0; epoch < m.cfg.num_learning_epochs; ++epoch) {
    const torch::Tensor perm = torch::randperm(batch, m.gen, torch::kLong);
    kl_last_epoch = 0.0;
    for (int b = 0; b < m.cfg.num_mini_batches; ++b) {
      const torch::Tensor idx = perm.slice(0, b * mini_batch, (b + 1) * mini_batch);
      torch::Tensor obs_b = obs_t.index_select(0, idx), u_b = u_t.index_select(0, idx);
      torch::Tensor mu_old_b = mu_old_t.index_select(0, idx);
      torch::Tensor adv_b = m.num_agents == 0 ? adv_t.index_select(0, idx)
                                              : adv_t.index_select(0, idx).unsqueeze(-1);  // shared by agents
      torch::Tensor v_old_b = v_old_t.index_select(0, idx), ret_b = ret_t.index_select(0, idx);
      torch::Tensor logp_old_b = logp_old_t.index_select(0, idx);
      torch::Tensor log_jacobian_b = m.clipped ? torch::Tensor() : log_jacobian.index_select(0, idx);
      if (augment) {
        // rsl_rl's symmetry augmentation: the mini-batch and its mirror image, which shares the advantages,
        // returns and old values; the mirrored sample's old log-prob is taken as the original's (exact for a
        // symmetric old policy).
        obs_b = torch::cat({obs_b, obs_mirror_t.index_select(0, idx)});
        u_b = torch::cat({u_b, m.mirror_actions(u_b)});
        mu_old_b = torch::cat({mu_old_b, m.mirror_actions(mu_old_b)});
        adv_b = torch::cat({adv_b, adv_b});
        v_old_b = torch::cat({v_old_b, v_old_b});
        ret_b = torch::cat({ret_b, ret_b});
        logp_old_b = torch::cat({logp_old_b, m.mirror_groups(logp_old_b)});
        if (!m.clipped) log_jacobian_b = torch::cat({log_jacobian_b, m.mirror_groups(log_jacobian_b)});
      }

      const torch::Tensor y = m.actor_forward(obs_b);
      const torch::Tensor mean = m.clipped ? centre + half_range * torch::tanh(y) : y;  // the Gaussian's mean
      const torch::Tensor log_std = m.joint_log_std(m.log_std.clamp(m.cfg.min_log_std, m.cfg.max_log_std));
      const torch::Tensor sigma = log_std.exp();

      // rsl_rl's adaptive schedule, on the KL(old || new) of the Gaussians (action units if clipped,
      // pre-squash if squashed) before this step.
      // Under augmentation only the original half: on the mirrored half the "old" mean is the mirrored old
      // mean, and the KL there would measure the old policy's asymmetry, not the step (rsl_rl does the same).
      double kl = 0.0;
      {
        torch::NoGradGuard no_grad;
        const torch::Tensor mean_orig = augment ? mean.slice(0, 0, mini_batch) : mean;
        const torch::Tensor mu_old_orig = augment ? mu_old_b.slice(0, 0, mini_batch) : mu_old_b;
        const torch::Tensor kl_per = (torch::log(sigma / sigma_old + kKlLogEps) +
                                      (sigma_old.square() + (mu_old_orig - mean_orig).square()) / (2.0 * sigma.square()) - 0.5)
                                         .sum(-1);
        kl = kl_per.mean().item<double>();
      }
      kl_last_epoch += kl;
      if (adaptive) {
        double new_lr = m.lr;
        if (kl > kAdaptiveKlHigh * m.cfg.desired_kl)
          new_lr = m.lr / kLrFactor;
        else if (kl < kAdaptiveKlLow * m.cfg.desired_kl && kl > 0.0)
          new_lr = m.lr * kLrFactor;
        m.set_lr(std::clamp(new_lr, m.cfg.lr_min, m.cfg.lr_max));
      }

      const torch::Tensor z = (u_b - mean) / sigma;
      torch::Tensor log_prob = m.per_agent_sum(-0.5 * z.square() - log_std - kHalfLog2Pi);  // [mb] or [mb, agents]
      torch::Tensor entropy = (0.5 + kHalfLog2Pi + log_std).sum();  // H of the Gaussian: exact if clipped
      if (!m.clipped) {
        log_prob = log_prob - log_jacobian_b;
        // H(a) = H(u) + E[log |da/du|], estimated on the rollout's noise eps = (u - mu_old) / sigma_old
        // reparameterised through the current policy, u' = mu + sigma eps (as SAC does). Its gradient pulls the
        // mean out of tanh saturation and stops sigma growing where a wider u no longer widens a.
        const torch::Tensor t = torch::tanh(mean + sigma * ((u_b - mu_old_b) / sigma_old));
        entropy = entropy + torch::log(half_range * (1.0 - t * t) + kSquashJacobianEps).sum(-1).mean();
      }
      const torch::Tensor value = m.critic->forward(obs_b).squeeze(-1);

      const torch::Tensor ratio = torch::exp(log_prob - logp_old_b);
      const torch::Tensor surrogate =
          torch::max(-adv_b * ratio, -adv_b * torch::clamp(ratio, 1.0 - clip, 1.0 + clip)).mean();
      torch::Tensor value_loss;
      if (m.cfg.use_clipped_value_loss) {
        const torch::Tensor value_clipped = v_old_b + (value - v_old_b).clamp(-clip, clip);
        value_loss = torch::max((value - ret_b).square(), (value_clipped - ret_b).square()).mean();
      } else {
        value_loss = (ret_b - value).square().mean();
      }
      torch::Tensor loss = surrogate + m.cfg.value_loss_coef * value_loss - m.cfg.entropy_coef * entropy;
      if (m.cfg.mirror_loss_coef > 0.0) {
        // Mirror loss: the mean at the mirrored observation should be the mirrored mean (target detached).
        const torch::Tensor mean_orig = augment ? mean.slice(0, 0, mini_batch) : mean;
        torch::Tensor mean_of_mirror;
        if (augment) {
          mean_of_mirror = mean.slice(0, mini_batch, 2 * mini_batch);
        } else {
          const torch::Tensor y_m = m.actor_forward(obs_mirror_t.index_select(0, idx));
          mean_of_mirror = m.clipped ? centre + half_range * torch::tanh(y_m) : y_m;
        }
        const torch::Tensor mirror_loss = (mean_of_mirror - m.mirror_actions(mean_orig.detach())).square().sum(-1).mean();
        loss = loss + m.cfg.mirror_loss_coef * mirror_loss;
        mirror_sum += mirror_loss.item<double>();
      }
      const double loss_value = loss.item<double>();
      TANDEM_CHECK(std::isfinite(loss_value), "non-finite PPO loss");

      m.optimizer->zero_grad();
      loss.backward();
      torch::nn::utils::clip_grad_norm_(params, m.cfg.max_grad_norm);
      m.optimizer->step();
      {
        torch::NoGradGuard no_grad;
        m.log_std.clamp_(m.cfg.min_log_std, m.cfg.max_log_std);  // keeps the gradient alive at the bounds
      }

      value_sum += value_loss.item<double>();
      surrogate_sum += surrogate.item<double>();
      entropy_sum += entropy.item<double>();
      clip_sum += ((ratio.detach() - 1.0).abs() > clip).to(torch::kFloat).mean().item<double>();
      ++updates;
    }
  }
  stats.value_loss = value_sum / updates;
  stats.surrogate_loss = surrogate_sum / updates;
  stats.entropy = entropy_sum / updates;
  stats.kl = kl_last_epoch / m.cfg.num_mini_batches;
  stats.learning_rate = m.lr;
  stats.clip_fraction = clip_sum / updates;
  stats.mirror_loss = mirror_sum / updates;
  double std_sum = 0.0;
  for (float x : m.clamped_log_std()) std_sum += std::exp(x);
  stats.mean_std = std_sum / a;
  m.rollout.clear();
  return stats;
}

void Ppo::act_deterministic(const float* obs, float* actions, int n) const {
  Impl& m = *impl_;
  m.frozen_forward([&](const torch::Tensor& x) { return m.actor_forward(x); }, obs, n,
                   [&](const float* mean) { squash_actions(mean, actions, n, m.spec); });
}

MlpPolicy Ppo::export_actor() const {
  const Impl& m = *impl_;
  if (m.num_agents != 0) throw UserError("export_actor: a decentralized (MAPPO) actor does not export");
  MlpPolicy p;
  export_layers(m.actor, p);
  const int d = m.spec.obs_dim;
  p.obs_mean = Eigen::VectorXf::Zero(d);
  p.obs_denom = Eigen::VectorXf::Ones(d);
  p.obs_clip = m.cfg.normalize_observations ? static_cast<float>(RunningNormalizer::kClip) : 1e30f;
  if (m.cfg.normalize_observations)
    for (int k = 0; k < d; ++k) {
      p.obs_mean[k] = static_cast<float>(m.normalizer.mean()[k]);
      p.obs_denom[k] = static_cast<float>(std::sqrt(m.normalizer.var()[k]) + RunningNormalizer::kEps);
    }
  p.action_low = Eigen::Map<const Eigen::VectorXf>(m.spec.action_low.data(), m.spec.action_dim);
  p.action_high = Eigen::Map<const Eigen::VectorXf>(m.spec.action_high.data(), m.spec.action_dim);
  p.layout_id = m.spec.layout_id;
  TANDEM_CHECK(p.inconsistency().empty(), "export_actor built an inconsistent policy: " + p.inconsistency());
  return p;
}

void Ppo::values(const float* obs, float* out, int n) const {
  Impl& m = *impl_;
  m.frozen_forward([&](const torch::Tensor& x) { return m.critic->forward(x); }, obs, n, [&](const float* v) {
    if (m.cfg.value_normalization)
      m.value_norm.denormalize(v, out, static_cast<std::size_t>(n));
    else
      std::memcpy(out, v, sizeof(float) * n);
  });
}

void Ppo::save(const std::string& path, int iteration) const {
  const Impl& m = *impl_;
  save_checkpoint(path, checkpoint_header(m.cfg, m.spec, m.value_norm), iteration, m.lr, {m.actor, m.critic, m.log_std},
                  m.normalizer, *m.optimizer, m.gen);
}

int Ppo::load(const std::string& path) {
  Impl& m = *impl_;
  LoadedCheckpoint c = read_checkpoint(path, checkpoint_header(m.cfg, m.spec, m.value_norm),
                                       {m.actor, m.critic, m.log_std}, m.parameters(), m.cfg.value_normalization_beta);
  {
    torch::NoGradGuard no_grad;
    for (auto& [dst, src] : c.copies) dst.copy_(src);
  }
  m.normalizer.set_state(std::move(c.obs_mean), std::move(c.obs_var), c.obs_count);
  m.cfg.action_distribution = c.action_distribution;
  m.clipped = c.action_distribution == "clipped";
  m.cfg.value_normalization = c.value_normalization;
  m.cfg.value_normalization_beta = c.value_norm.beta();
  m.value_norm = c.value_norm;
  m.optimizer = std::move(c.optimizer);
  m.set_lr(c.learning_rate);
  m.gen = c.gen;
  m.rollout.clear();
  return c.iteration;
}

const PpoConfig& Ppo::config() const { return impl_->cfg; }
const PolicySpec& Ppo::spec() const { return impl_->spec; }
double Ppo::learning_rate() const { return impl_->lr; }
int Ppo::num_envs() const { return impl_->num_envs; }

RolloutScalars Ppo::rollout_scalars() const { return impl_->rollout.scalars(); }

}  // namespace tandem
