// The PPO algorithm of rl/ppo.h on libtorch, in the shape of rsl_rl's PPO: act (sample, log-prob, value into the
// rollout buffer), process_env_step (rewards, dones, the timeout bootstrap), compute_returns (GAE) here, and update
// (the clipped surrogate with rsl_rl's adaptive learning rate, value normalization and the mirror symmetry) in
// rl/ppo_update.cpp, both on the state of rl/ppo_impl.h. The actor is centralized or shared by agents (MAPPO's).
// Its pieces: the MLP in rl/networks.cpp, the buffer and GAE in rl/storage.cpp, checkpoints in rl/checkpoint.cpp,
// the process-wide set-up in rl/runtime.cpp.
#include "rl/ppo.h"

#include <ATen/CPUGeneratorImpl.h>
#include <fmt/format.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "rl/checkpoint.h"
#include "rl/networks.h"
#include "rl/normalizer.h"
#include "rl/ppo_impl.h"
#include "rl/runtime.h"
#include "rl/storage.h"

namespace tandem {
namespace {

bool all_finite(const float* x, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

/// The ranges read_ppo checks, for configs built in code (the modes are enums, valid by construction).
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
  if (c.schedule == LrSchedule::kAdaptive && !(c.desired_kl > 0.0)) fail("desired_kl must be > 0");
  if (!(c.lr_min > 0.0 && c.lr_min <= c.lr_max)) fail("need 0 < lr_min <= lr_max");
  if (!(c.max_grad_norm > 0.0)) fail("max_grad_norm must be > 0");
  if (!(c.init_noise_std > 0.0 && std::isfinite(c.init_noise_std))) fail("init_noise_std must be > 0");
  if (!(c.min_log_std < c.max_log_std)) fail("need min_log_std < max_log_std");
  if (!(c.value_normalization_beta > 0.0 && c.value_normalization_beta < 1.0))
    fail("value_normalization_beta must lie in (0, 1), got " + std::to_string(c.value_normalization_beta));
  for (int w : c.actor_hidden_dims)
    if (w < 1) fail("actor_hidden_dims must be positive");
  for (int w : c.critic_hidden_dims)
    if (w < 1) fail("critic_hidden_dims must be positive");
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

Ppo::Impl::Impl(const PpoConfig& c, const PolicySpec& s, int envs, std::uint64_t seed)
    : cfg(c),
      spec(s),
      num_envs(envs),
      gen(at::detail::createCPUGenerator(seed)),
      lr(c.learning_rate),
      normalizer(std::max(s.obs_dim, 1)) {
  validate_config(cfg);
  check_spec();
  configure_torch_runtime(cfg.num_threads);
  value_norm = ValueNormalizer(cfg.value_normalization_beta);
  init_agents();
  init_networks();
  init_symmetry();
  rollout =
      RolloutStorage(cfg.num_steps_per_env, num_envs, spec.obs_dim, spec.action_dim, log_prob_groups(), symmetric);
}

void Ppo::Impl::check_spec() {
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
}

void Ppo::Impl::init_agents() {
  check_agents(spec);
  num_agents = static_cast<int>(spec.agents.size());
  if (num_agents == 0) return;
  local_obs_dim = static_cast<int64_t>(spec.agents[0].obs_indices.size());
  local_action_dim = static_cast<int64_t>(spec.agents[0].action_indices.size());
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

void Ppo::Impl::init_networks() {
  // Decentralized: the shared actor sees an agent's observations and its one-hot, and outputs its actions.
  const int actor_in = num_agents == 0 ? spec.obs_dim : static_cast<int>(local_obs_dim) + num_agents;
  const int actor_out = num_agents == 0 ? spec.action_dim : static_cast<int>(local_action_dim);
  actor = Mlp(actor_in, cfg.actor_hidden_dims, actor_out, cfg.activation);
  critic = Mlp(spec.obs_dim, cfg.critic_hidden_dims, 1, cfg.activation);
  init_mlp(actor, kActorHeadGain, /*orthogonal_head=*/true, gen);
  init_mlp(critic, 0.0, /*orthogonal_head=*/false, gen);
  const double log_std0 = std::clamp(std::log(cfg.init_noise_std), cfg.min_log_std, cfg.max_log_std);
  log_std = torch::full({actor_out}, log_std0, torch::kFloat).requires_grad_(true);
  optimizer = std::make_unique<torch::optim::Adam>(parameters(), torch::optim::AdamOptions(lr));
}

void Ppo::Impl::init_symmetry() {
  symmetric = cfg.symmetry_augmentation || cfg.mirror_loss_coef > 0.0;
  if (!symmetric) return;
  if (spec.obs_mirror.size() != spec.obs_dim || spec.action_mirror.size() != spec.action_dim)
    throw UserError("ppo config: symmetry_augmentation / mirror_loss_coef need the task's mirror maps, and " +
                    spec.layout_id + " has none of the right size");
  TANDEM_CHECK(spec.obs_mirror.is_involution() && spec.action_mirror.is_involution(),
               "mirror maps must be involutions");
  TANDEM_CHECK(num_agents == 0 || num_agents == 2, "mirror symmetry supports one or two agents");
  action_mirror_index = vector_tensor(to_int64(spec.action_mirror.index), torch::kLong);
  action_mirror_sign = vector_tensor(spec.action_mirror.sign, torch::kFloat);
}

Ppo::Ppo(const PpoConfig& cfg, const PolicySpec& spec, int num_envs, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(cfg, spec, num_envs, seed)) {}

Ppo::~Ppo() = default;

void Ppo::Impl::store_observations(const float* obs, std::size_t row) {
  const int n = num_envs, d = spec.obs_dim;
  if (symmetric) {
    obs_scratch.resize(static_cast<std::size_t>(n) * d);
    spec.obs_mirror.apply(obs, obs_scratch.data(), n);
  }
  if (cfg.normalize_observations && comm) {
    update_normalizer_distributed(obs, symmetric ? obs_scratch.data() : nullptr);
  } else if (cfg.normalize_observations) {
    normalizer.update(obs, n);
    if (symmetric) normalizer.update(obs_scratch.data(), n);  // symmetric statistics
  }
  normalize(obs, rollout.obs.data() + row * d, n);
  if (symmetric) normalize(obs_scratch.data(), rollout.obs_mirror.data() + row * d, n);
}

void Ppo::Impl::store_samples(std::size_t row, const float* y, const float* noise) {
  const int n = num_envs, a = spec.action_dim;
  const float* sample_log_std = rollout.sample_log_std.data();
  float* u_p = rollout.u.data() + row * a;
  float* mu_p = rollout.mu.data() + row * a;
  // The Gaussian's mean: s(y) in action units (clipped) or y itself (squashed).
  if (clipped())
    squash_actions(y, mu_p, n, spec);
  else
    std::memcpy(mu_p, y, sizeof(float) * static_cast<std::size_t>(n) * a);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < a; ++k) {
      const std::size_t j = static_cast<std::size_t>(i) * a + k;
      u_p[j] = mu_p[j] + std::exp(rollout.sample_log_std[k]) * noise[j];
    }
    const std::size_t j = static_cast<std::size_t>(i) * a;
    if (num_agents == 0) {
      rollout.log_prob[row + i] =
          static_cast<float>(clipped() ? gaussian_log_prob(u_p + j, mu_p + j, sample_log_std, a)
                                       : squashed_gaussian_log_prob(u_p + j, mu_p + j, sample_log_std, spec));
    } else {
      for (int k = 0; k < num_agents; ++k)
        rollout.log_prob[(row + i) * num_agents + k] = static_cast<float>(
            agent_log_prob(u_p + j, mu_p + j, sample_log_std, spec, spec.agents[k].action_indices, clipped()));
    }
  }
}

void Ppo::act(const float* obs, float* actions) {
  Impl& m = *impl_;
  const int n = m.num_envs, d = m.spec.obs_dim, a = m.spec.action_dim;
  TANDEM_CHECK(!m.rollout.awaiting_env_step, "act called twice without process_env_step");
  TANDEM_CHECK(!m.rollout.returns_ready && m.rollout.step < m.cfg.num_steps_per_env,
               "rollout buffer full: act called more than num_steps_per_env times before update");
  TANDEM_CHECK(all_finite(obs, static_cast<std::size_t>(n) * d), "non-finite observation passed to Ppo::act");
  const std::size_t row = m.rollout.row();
  m.store_observations(obs, row);
  if (m.rollout.step == 0) m.rollout.sample_log_std = m.clamped_log_std();

  torch::InferenceMode inference;
  const torch::Tensor x = torch::from_blob(m.rollout.obs.data() + row * d, {n, d}, torch::kFloat);
  const torch::Tensor mean = m.actor_forward(x).contiguous();
  const torch::Tensor v = m.critic->forward(x).contiguous();
  // Distributed: this rank's rows of one draw for all ranks' envs, the noise of one learner with all of them.
  const torch::Tensor noise = m.comm ? torch::randn({int64_t{m.comm->world_size()} * n, a}, m.gen, torch::kFloat)
                                           .slice(0, int64_t{m.comm->rank()} * n, int64_t{m.comm->rank() + 1} * n)
                                           .contiguous()
                                     : torch::randn({n, a}, m.gen, torch::kFloat);
  m.store_samples(row, mean.data_ptr<float>(), noise.data_ptr<float>());
  std::memcpy(m.rollout.value_pred.data() + row, v.data_ptr<float>(), sizeof(float) * n);
  if (m.cfg.value_normalization)
    m.value_norm.denormalize(m.rollout.value_pred.data() + row, m.rollout.value.data() + row, n);
  else
    std::memcpy(m.rollout.value.data() + row, m.rollout.value_pred.data() + row, sizeof(float) * n);
  const float* u_p = m.rollout.u.data() + row * a;
  if (m.clipped())
    clip_actions(u_p, actions, n, m.spec);
  else
    squash_actions(u_p, actions, n, m.spec);
  std::fill_n(m.rollout.teacher_mask.begin() + static_cast<std::ptrdiff_t>(row), n, std::uint8_t{0});
  m.rollout.awaiting_env_step = true;
}

void Ppo::set_teacher_actions(const float* teacher_actions, const std::uint8_t* labelled) {
  Impl& m = *impl_;
  TANDEM_CHECK(m.rollout.awaiting_env_step, "set_teacher_actions needs a preceding act, before process_env_step");
  const int n = m.num_envs, a = m.spec.action_dim;
  const std::size_t row = m.rollout.row();
  for (int i = 0; i < n; ++i) {
    if (labelled && !labelled[i]) continue;
    const float* t = teacher_actions + static_cast<std::size_t>(i) * a;
    TANDEM_CHECK(all_finite(t, a), "non-finite teacher action passed to Ppo::set_teacher_actions");
    std::copy(t, t + a, m.rollout.teacher_action.begin() + static_cast<std::ptrdiff_t>((row + i) * a));
    m.rollout.teacher_mask[row + i] = 1;
  }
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
  if (m.comm)
    m.rollout.compute_returns(last_values.data(), m.cfg.gamma, m.cfg.lam,
                              [&m](double* x, std::size_t k) { m.reduce_sum(x, k); });
  else
    m.rollout.compute_returns(last_values.data(), m.cfg.gamma, m.cfg.lam);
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

std::vector<MlpPolicy> Ppo::export_agent_actors() const {
  const Impl& m = *impl_;
  if (m.num_agents == 0) throw UserError("export_agent_actors: a centralized actor exports with export_actor");
  MlpPolicy shared;
  export_layers(m.actor, shared);
  const auto local = static_cast<int>(m.local_obs_dim);
  std::vector<MlpPolicy> out;
  for (int k = 0; k < m.num_agents; ++k) {
    const AgentSlice& s = m.spec.agents[k];
    MlpPolicy p = shared;
    // The one-hot input of agent k is a constant 1 at column local + k: its weights join the first bias.
    p.weights[0] = shared.weights[0].leftCols(local);
    p.biases[0] = shared.biases[0] + shared.weights[0].col(local + k);
    p.obs_mean = Eigen::VectorXf::Zero(local);
    p.obs_denom = Eigen::VectorXf::Ones(local);
    p.obs_clip = m.cfg.normalize_observations ? static_cast<float>(RunningNormalizer::kClip) : 1e30f;
    if (m.cfg.normalize_observations)
      for (int i = 0; i < local; ++i) {
        const int j = s.obs_indices[i];
        p.obs_mean[i] = static_cast<float>(m.normalizer.mean()[j]);
        p.obs_denom[i] = static_cast<float>(std::sqrt(m.normalizer.var()[j]) + RunningNormalizer::kEps);
      }
    const auto a = static_cast<int>(s.action_indices.size());
    p.action_low.resize(a);
    p.action_high.resize(a);
    for (int i = 0; i < a; ++i) {
      p.action_low[i] = m.spec.action_low[s.action_indices[i]];
      p.action_high[i] = m.spec.action_high[s.action_indices[i]];
    }
    p.layout_id = m.spec.layout_id;
    TANDEM_CHECK(p.inconsistency().empty(), "export_agent_actors built an inconsistent policy: " + p.inconsistency());
    out.push_back(std::move(p));
  }
  return out;
}

void Ppo::values(const float* obs, float* out, int n) const {
  Impl& m = *impl_;
  m.frozen_forward([&](const torch::Tensor& x) { return m.critic->forward(x); }, obs, n,
                   [&](const float* v) {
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
  m.cfg.value_normalization = c.value_normalization;
  m.cfg.value_normalization_beta = c.value_norm.beta();
  m.value_norm = c.value_norm;
  m.optimizer = std::move(c.optimizer);
  m.set_lr(m.rate_after_load(c.learning_rate));
  m.gen = c.gen;
  m.rollout.clear();
  return c.iteration;
}

namespace {

/// Where each input column of a stored decentralized actor goes in the widened one: an agent's local entries by the
/// observation entry they read (the widened agent reads those and more), then the agents' one-hots, last in both. A
/// widened agent that no longer reads a stored entry, or reads it for a different agent than before, is a
/// UserError. Empty for a centralized actor.
std::vector<int64_t> widened_actor_columns(const PolicySpec& stored, const PolicySpec& widened) {
  std::vector<int64_t> columns;
  if (stored.agents.empty()) return columns;
  const std::vector<int>& from = stored.agents[0].obs_indices;
  const std::vector<int>& to = widened.agents[0].obs_indices;
  for (std::size_t j = 0; j < from.size(); ++j) {
    const auto col = std::find(to.begin(), to.end(), from[j]) - to.begin();
    for (std::size_t a = 0; a < stored.agents.size(); ++a)
      if (col == static_cast<std::ptrdiff_t>(to.size()) ||
          widened.agents[a].obs_indices[static_cast<std::size_t>(col)] != stored.agents[a].obs_indices[j])
        throw UserError(
            fmt::format("agent {} of the stored actor reads observation entry {} at its input {}, and "
                        "the widened actor does not read it there",
                        a + 1, stored.agents[a].obs_indices[j], j));
    columns.push_back(col);
  }
  for (std::size_t a = 0; a < stored.agents.size(); ++a) columns.push_back(static_cast<int64_t>(to.size() + a));
  return columns;
}

}  // namespace

int Ppo::load_widened(const std::string& path, const PolicySpec& stored) {
  Impl& m = *impl_;
  if (m.spec.agents.size() != stored.agents.size())
    throw UserError(fmt::format("checkpoint '{}': a policy of {} agents cannot be widened to one of {}", path,
                                stored.agents.size(), m.spec.agents.size()));
  if (stored.obs_dim >= m.spec.obs_dim || stored.action_dim != m.spec.action_dim)
    throw UserError(fmt::format("checkpoint '{}': a policy of {} observations cannot be widened to {}", path,
                                stored.obs_dim, m.spec.obs_dim));
  const std::vector<int64_t> actor_columns = widened_actor_columns(stored, m.spec);
  Ppo old(m.cfg, stored, 1, 0);
  const int iteration = old.load(path);
  const Impl& o = *old.impl_;
  {
    torch::NoGradGuard no_grad;
    std::vector<torch::Tensor> dst = m.parameters();
    const std::vector<torch::Tensor> src = o.parameters();
    TANDEM_CHECK(dst.size() == src.size(), "a widened policy has the stored one's parameter list");
    for (std::size_t k = 0; k < dst.size(); ++k) {
      if (dst[k].sizes() == src[k].sizes()) {
        dst[k].copy_(src[k]);
        continue;
      }
      TANDEM_CHECK(dst[k].dim() == 2 && src[k].dim() == 2 && dst[k].size(0) == src[k].size(0),
                   "only the first layers' input columns differ between a widened policy and the stored one");
      dst[k].zero_();
      if (k == 0 && !stored.agents.empty()) {  // parameters()[0]: the shared actor's first weights, columns by entry
        TANDEM_CHECK(src[k].size(1) == static_cast<int64_t>(actor_columns.size()), "the stored actor's inputs");
        dst[k].index_copy_(1, vector_tensor(actor_columns, torch::kLong), src[k]);
      } else {  // a centralized first layer: the stored observation is the new one's prefix
        TANDEM_CHECK(dst[k].size(1) == m.spec.obs_dim && src[k].size(1) == stored.obs_dim,
                     "a centralized first layer reads the whole observation");
        dst[k].narrow(1, 0, stored.obs_dim).copy_(src[k]);
      }
    }
  }
  std::vector<double> mean = o.normalizer.mean(), var = o.normalizer.var();
  mean.resize(static_cast<std::size_t>(m.spec.obs_dim), 0.0);
  var.resize(static_cast<std::size_t>(m.spec.obs_dim), 1.0);
  m.normalizer.set_state(std::move(mean), std::move(var), o.normalizer.count());
  m.cfg.action_distribution = o.cfg.action_distribution;
  m.cfg.value_normalization = o.cfg.value_normalization;
  m.value_norm = o.value_norm;
  m.set_lr(m.rate_after_load(o.lr));
  m.rollout.clear();
  return iteration;
}

const PpoConfig& Ppo::config() const { return impl_->cfg; }
const PolicySpec& Ppo::spec() const { return impl_->spec; }
double Ppo::learning_rate() const { return impl_->lr; }
int Ppo::num_envs() const { return impl_->num_envs; }

RolloutScalars Ppo::rollout_scalars() const { return impl_->rollout.scalars(); }

}  // namespace tandem
