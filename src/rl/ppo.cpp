// The PPO learner of rl/ppo.h on libtorch: actor and critic MLPs (the actor centralized or shared by agents, as
// MAPPO's), the rollout buffer, GAE, the clipped-surrogate update with rsl_rl's adaptive learning rate, value
// normalization, checkpoints, and the policy timing helper. This is the one translation unit of the tree that
// includes torch.
#include "rl/ppo.h"

#include <ATen/CPUGeneratorImpl.h>
#include <dlfcn.h>
#include <malloc.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "core/error.h"
#include "core/stats.h"
#include "rl/normalizer.h"

namespace tandem {
namespace {

constexpr double kActorHeadGain = 0.01;  // orthogonal gain of the actor's output layer: mu(o) ~ 0 at the start
constexpr double kKlLogEps = 1e-5;       // rsl_rl's log(sigma / sigma_old + 1e-5) in the KL
constexpr double kAdaptiveKlHigh = 2.0;  // lr /= kLrFactor when kl > kAdaptiveKlHigh * desired_kl
constexpr double kAdaptiveKlLow = 0.5;   // lr *= kLrFactor when 0 < kl < kAdaptiveKlLow * desired_kl
constexpr double kLrFactor = 1.5;
constexpr double kAdvantageEps = 1e-8;   // advantages are (A - mean) / (std + eps)
constexpr int kTimingWarmup = 20;        // untimed calls before each timed figure ...
constexpr double kTimingWarmupUs = 5e4;  // ... and at least this long untimed [us]
constexpr int kTimingBatch = 512;        // the large batch of time_policy
constexpr int kTimingActChunk = 16;      // rollout length of the Ppo that times act (a fresh one per chunk)
const char* const kCheckpointFormat = "tandem-ppo-v1";
const double kHalfLog2Pi = 0.5 * std::log(2.0 * std::numbers::pi);

enum class Activation { kElu, kRelu, kTanh };

Activation parse_activation(const std::string& name) {
  if (name == "elu") return Activation::kElu;
  if (name == "relu") return Activation::kRelu;
  if (name == "tanh") return Activation::kTanh;
  throw UserError("ppo config: activation '" + name + "' is not one of elu, relu, tanh");
}

/// A fully connected net in -> hidden... -> out with the activation between layers and none after the last.
struct MlpImpl : torch::nn::Module {
  MlpImpl(int in, const std::vector<int>& hidden, int out, Activation activation) : activation_(activation) {
    int width_in = in;
    for (std::size_t i = 0; i <= hidden.size(); ++i) {
      const int width_out = i < hidden.size() ? hidden[i] : out;
      layers.push_back(register_module("linear" + std::to_string(i), torch::nn::Linear(width_in, width_out)));
      width_in = width_out;
    }
  }

  torch::Tensor forward(torch::Tensor x) {
    for (std::size_t i = 0; i < layers.size(); ++i) {
      x = layers[i]->forward(x);
      if (i + 1 < layers.size()) x = activate(x);
    }
    return x;
  }

  std::vector<torch::nn::Linear> layers;

 private:
  torch::Tensor activate(const torch::Tensor& x) const {
    switch (activation_) {
      case Activation::kElu: return torch::elu(x);
      case Activation::kRelu: return torch::relu(x);
      case Activation::kTanh: return torch::tanh(x);
    }
    panic("unknown activation");
  }
  Activation activation_;
};
TORCH_MODULE(Mlp);

/// PyTorch's default nn.Linear init (kaiming_uniform with a = sqrt(5)): weights and bias ~ U(+-1/sqrt(fan_in)),
/// drawn from `gen` so that the nets depend on the seed only.
void init_linear_default(torch::nn::Linear& layer, at::Generator& gen) {
  const double bound = 1.0 / std::sqrt(static_cast<double>(layer->weight.size(1)));
  layer->weight.uniform_(-bound, bound, gen);
  layer->bias.uniform_(-bound, bound, gen);
}

/// Orthogonal weights scaled by `gain` (torch.nn.init.orthogonal_), zero bias.
void init_linear_orthogonal(torch::nn::Linear& layer, double gain, at::Generator& gen) {
  const int64_t rows = layer->weight.size(0), cols = layer->weight.size(1);
  const torch::Tensor flat = torch::randn({std::max(rows, cols), std::min(rows, cols)}, gen, torch::kFloat);
  auto [q, r] = torch::linalg_qr(flat);
  q = q * torch::sign(torch::diagonal(r)).unsqueeze(0);
  if (rows < cols) q = q.t();
  layer->weight.copy_(q * gain);
  layer->bias.zero_();
}

void init_mlp(Mlp& net, double head_gain, bool orthogonal_head, at::Generator& gen) {
  torch::NoGradGuard no_grad;
  for (std::size_t i = 0; i < net->layers.size(); ++i) {
    if (orthogonal_head && i + 1 == net->layers.size())
      init_linear_orthogonal(net->layers[i], head_gain, gen);
    else
      init_linear_default(net->layers[i], gen);
  }
}

/// Debian's libtorch runs its element-wise ops on its OpenMP pool and its GEMMs in OpenBLAS, whose pthreads
/// pool defaults to one thread per core: the two pools together oversubscribe the cores (measured on 2 cores:
/// 512 x 24 updates 1.6-2x slower and erratic). OpenBLAS is made single-threaded, process-wide, so the
/// torch pool (cfg.num_threads) is the only one. Looked up at run time: absent with another BLAS.
void make_blas_single_threaded() {
  using SetThreads = void (*)(int);
  static const auto set_threads = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (set_threads) set_threads(1);
}

/// torch allocates every intermediate tensor with malloc. Under glibc's dynamic thresholds, tensors of
/// 0.25-4 MB are mmapped, or trimmed off the top of the heap when freed, and so page-faulted anew on every
/// call (measured on 2 cores: one 512 x 24 update on one thread 2.2 s -> 0.85 s, the actor forward at batch
/// 512 2.9 -> 1.1 ms with fixed thresholds). Fixed thresholds keep that memory on the heap. Process-wide.
void keep_tensor_memory_on_heap() {
  constexpr int kMmapThreshold = 32 << 20;   // glibc's largest allowed M_MMAP_THRESHOLD on 64-bit
  constexpr int kTrimThreshold = 256 << 20;  // free heap top kept before returning memory to the system
  static const bool done = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) && mallopt(M_TRIM_THRESHOLD, kTrimThreshold);
  (void)done;
}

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

std::string dims_text(const std::vector<int64_t>& d) {
  std::ostringstream s;
  s << '[';
  for (std::size_t i = 0; i < d.size(); ++i) s << (i ? "," : "") << d[i];
  s << ']';
  return s.str();
}

std::vector<int64_t> to_int64(const std::vector<int>& v) { return {v.begin(), v.end()}; }

/// "centralized", or the agent count and the per-agent sizes of a decentralized actor, for load errors.
std::string agents_text(const std::vector<AgentSlice>& agents) {
  if (agents.empty()) return "centralized";
  return "decentralized: " + std::to_string(agents.size()) + " agents of " +
         std::to_string(agents[0].obs_indices.size()) + " observations and " +
         std::to_string(agents[0].action_indices.size()) + " actions";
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

/// A 1-D tensor that owns a copy of `v`.
template <typename T>
torch::Tensor vector_tensor(const std::vector<T>& v, torch::Dtype dtype) {
  return torch::from_blob(const_cast<T*>(v.data()), {static_cast<int64_t>(v.size())}, dtype).clone();
}

template <typename T>
std::vector<T> tensor_vector(const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous();
  return {c.data_ptr<T>(), c.data_ptr<T>() + c.numel()};
}

/// The agents' index lists as a [agents, per-agent size] long tensor (obs_indices or action_indices).
torch::Tensor agents_tensor(const std::vector<AgentSlice>& agents, std::vector<int> AgentSlice::*field) {
  std::vector<int64_t> flat;
  for (const AgentSlice& s : agents) flat.insert(flat.end(), (s.*field).begin(), (s.*field).end());
  const auto k = static_cast<int64_t>(agents.size());
  return vector_tensor(flat, torch::kLong).view({k, k ? static_cast<int64_t>(flat.size()) / k : 0});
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

/// Median microseconds of `repeats` calls of fn after a warm-up.
template <typename Fn>
double time_us(int repeats, Fn&& fn) {
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kTimingWarmup ||
                  std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count() <
                      kTimingWarmupUs;
       ++i)
    fn();
  std::vector<double> us(repeats);
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    fn();
    us[i] = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
  }
  return median(std::move(us));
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

  // Rollout buffer, num_steps_per_env x num_envs transitions, row-major by step.
  int step = 0;                  // transitions completed per env
  bool awaiting_env_step = false;  // act() done, process_env_step() pending
  bool returns_ready = false;
  std::vector<float> obs;        // normalised with the normaliser of the act() call
  bool clipped;                  // cfg.action_distribution == "clipped"
  std::vector<float> u, mu;      // Gaussian sample (unclipped or pre-squash) and the Gaussian's mean
  std::vector<float> log_prob;   // per transition, or per transition and agent (agent fastest)
  std::vector<float> value;      // V(s), de-normalised
  std::vector<float> value_pred; // the critic's output (normalised under value normalization)
  std::vector<float> reward, advantage, ret;
  std::vector<std::uint8_t> done;
  std::vector<float> rollout_log_std;  // the clamped log-std the rollout was sampled with

  // Mirror symmetry (cfg.symmetry_augmentation, cfg.mirror_loss_coef > 0): the mirrored observations of the
  // rollout (normalised as obs), and the action map as tensors.
  bool symmetric = false;
  std::vector<float> obs_mirror, obs_scratch;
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
  void clear_rollout() {
    step = 0;
    awaiting_env_step = returns_ready = false;
  }
  std::size_t transitions() const { return static_cast<std::size_t>(cfg.num_steps_per_env) * num_envs; }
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
  torch::set_num_threads(cfg.num_threads);
  make_blas_single_threaded();
  keep_tensor_memory_on_heap();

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
  const std::size_t n = transitions();
  obs.resize(n * spec.obs_dim);
  if (symmetric) obs_mirror.resize(n * spec.obs_dim);
  u.resize(n * spec.action_dim);
  mu.resize(n * spec.action_dim);
  log_prob.resize(n * log_prob_groups());
  for (auto* v : {&value, &value_pred, &reward, &advantage, &ret}) v->resize(n);
  done.resize(n);
}

Ppo::Ppo(const PpoConfig& cfg, const PolicySpec& spec, int num_envs, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(cfg, spec, num_envs, seed)) {}

Ppo::~Ppo() = default;

void Ppo::act(const float* obs, float* actions) {
  Impl& m = *impl_;
  const int n = m.num_envs, d = m.spec.obs_dim, a = m.spec.action_dim;
  TANDEM_CHECK(!m.awaiting_env_step, "act called twice without process_env_step");
  TANDEM_CHECK(!m.returns_ready && m.step < m.cfg.num_steps_per_env,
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
  const std::size_t row = static_cast<std::size_t>(m.step) * n;
  float* obs_n = m.obs.data() + row * d;
  m.normalize(obs, obs_n, n);
  if (m.symmetric) m.normalize(m.obs_scratch.data(), m.obs_mirror.data() + row * d, n);
  if (m.step == 0) m.rollout_log_std = m.clamped_log_std();

  torch::InferenceMode inference;
  const torch::Tensor x = torch::from_blob(obs_n, {n, d}, torch::kFloat);
  const torch::Tensor mean = m.actor_forward(x).contiguous();
  const torch::Tensor v = m.critic->forward(x).contiguous();
  const torch::Tensor noise = torch::randn({n, a}, m.gen, torch::kFloat);
  const float* mean_p = mean.data_ptr<float>();
  const float* noise_p = noise.data_ptr<float>();
  const float* v_p = v.data_ptr<float>();
  float* u_p = m.u.data() + row * a;
  float* mu_p = m.mu.data() + row * a;
  // The Gaussian's mean: s(y) in action units (clipped) or y itself (squashed).
  if (m.clipped)
    squash_actions(mean_p, mu_p, n, m.spec);
  else
    std::memcpy(mu_p, mean_p, sizeof(float) * static_cast<std::size_t>(n) * a);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < a; ++k) {
      const std::size_t j = static_cast<std::size_t>(i) * a + k;
      u_p[j] = mu_p[j] + std::exp(m.rollout_log_std[k]) * noise_p[j];
    }
    const std::size_t j = static_cast<std::size_t>(i) * a;
    if (m.num_agents == 0) {
      m.log_prob[row + i] = static_cast<float>(
          m.clipped ? gaussian_log_prob(u_p + j, mu_p + j, m.rollout_log_std.data(), a)
                    : squashed_gaussian_log_prob(u_p + j, mu_p + j, m.rollout_log_std.data(), m.spec));
    } else {
      for (int k = 0; k < m.num_agents; ++k)
        m.log_prob[(row + i) * m.num_agents + k] = static_cast<float>(agent_log_prob(
            u_p + j, mu_p + j, m.rollout_log_std.data(), m.spec, m.spec.agents[k].action_indices, m.clipped));
    }
    m.value_pred[row + i] = v_p[i];
  }
  if (m.cfg.value_normalization)
    m.value_norm.denormalize(m.value_pred.data() + row, m.value.data() + row, n);
  else
    std::memcpy(m.value.data() + row, m.value_pred.data() + row, sizeof(float) * n);
  if (m.clipped)
    clip_actions(u_p, actions, n, m.spec);
  else
    squash_actions(u_p, actions, n, m.spec);
  m.awaiting_env_step = true;
}

void Ppo::process_env_step(const float* rewards, const std::uint8_t* dones, const std::uint8_t* time_outs) {
  Impl& m = *impl_;
  TANDEM_CHECK(m.awaiting_env_step, "process_env_step without a preceding act");
  TANDEM_CHECK(all_finite(rewards, m.num_envs), "non-finite reward passed to Ppo::process_env_step");
  const std::size_t row = static_cast<std::size_t>(m.step) * m.num_envs;
  for (int i = 0; i < m.num_envs; ++i) {
    float r = rewards[i];
    if (time_outs && time_outs[i]) r += static_cast<float>(m.cfg.gamma) * m.value[row + i];  // r += gamma V(s_t)
    m.reward[row + i] = r;
    m.done[row + i] = dones[i] ? 1 : 0;
  }
  m.awaiting_env_step = false;
  ++m.step;
}

void Ppo::compute_returns(const float* last_obs) {
  Impl& m = *impl_;
  TANDEM_CHECK(m.step == m.cfg.num_steps_per_env && !m.awaiting_env_step && !m.returns_ready,
               "compute_returns needs a full rollout (num_steps_per_env act/process_env_step pairs)");
  TANDEM_CHECK(all_finite(last_obs, static_cast<std::size_t>(m.num_envs) * m.spec.obs_dim),
               "non-finite observation passed to Ppo::compute_returns");
  std::vector<float> last_values(m.num_envs);
  values(last_obs, last_values.data(), m.num_envs);
  compute_gae(m.reward.data(), m.value.data(), m.done.data(), last_values.data(), m.cfg.num_steps_per_env,
              m.num_envs, m.cfg.gamma, m.cfg.lam, m.advantage.data(), m.ret.data());

  // Advantages normalised over the whole rollout: A <- (A - mean) / (std + eps), std unbiased (as torch.std).
  const std::size_t n = m.transitions();
  if (n > 1) {
    double mean = 0.0, sq = 0.0;
    for (float x : m.advantage) mean += x;
    mean /= static_cast<double>(n);
    for (float x : m.advantage) sq += (x - mean) * (x - mean);
    const double denom = std::sqrt(sq / static_cast<double>(n - 1)) + kAdvantageEps;
    for (float& x : m.advantage) x = static_cast<float>((x - mean) / denom);
  }
  m.returns_ready = true;
}

PpoUpdateStats Ppo::update() {
  Impl& m = *impl_;
  TANDEM_CHECK(m.returns_ready, "update needs compute_returns first");
  const int64_t batch = static_cast<int64_t>(m.transitions());
  const int64_t d = m.spec.obs_dim, a = m.spec.action_dim;
  const int64_t mini_batch = batch / m.cfg.num_mini_batches;  // a remainder is left out, as in rsl_rl
  const double clip = m.cfg.clip_param;
  const bool adaptive = m.cfg.schedule == "adaptive";

  const torch::Tensor obs_t = torch::from_blob(m.obs.data(), {batch, d}, torch::kFloat);
  const torch::Tensor u_t = torch::from_blob(m.u.data(), {batch, a}, torch::kFloat);
  const torch::Tensor mu_old_t = torch::from_blob(m.mu.data(), {batch, a}, torch::kFloat);
  // Old log-probs [batch] centralized, [batch, agents] decentralized (one ratio per agent and transition).
  const torch::Tensor logp_old_t =
      m.num_agents == 0
          ? torch::from_blob(m.log_prob.data(), {batch}, torch::kFloat)
          : torch::from_blob(m.log_prob.data(), {batch, static_cast<int64_t>(m.num_agents)}, torch::kFloat);
  // The critic's old outputs and its targets, both normalised under value normalization (the statistics take
  // this rollout's returns first).
  const torch::Tensor v_old_t = torch::from_blob(m.value_pred.data(), {batch}, torch::kFloat);
  const torch::Tensor adv_t = torch::from_blob(m.advantage.data(), {batch}, torch::kFloat);
  std::vector<float> ret_normalised;
  if (m.cfg.value_normalization) {
    m.value_norm.update(m.ret.data(), m.ret.size());
    ret_normalised.resize(m.ret.size());
    m.value_norm.normalize(m.ret.data(), ret_normalised.data(), m.ret.size());
  }
  const torch::Tensor ret_t = torch::from_blob(m.cfg.value_normalization ? ret_normalised.data() : m.ret.data(),
                                               {batch}, torch::kFloat);
  const torch::Tensor sigma_old = vector_tensor(m.rollout_log_std, torch::kFloat).exp();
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
      m.symmetric ? torch::from_blob(m.obs_mirror.data(), {batch, d}, torch::kFloat) : torch::Tensor();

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
  m.clear_rollout();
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
  const Activation a = parse_activation(m.cfg.activation);
  p.activation = a == Activation::kElu ? MlpPolicy::Activation::kElu
                 : a == Activation::kRelu ? MlpPolicy::Activation::kRelu
                                          : MlpPolicy::Activation::kTanh;
  for (const auto& layer : m.actor->layers) {
    const torch::Tensor w = layer->weight.detach().to(torch::kFloat).contiguous();
    const torch::Tensor b = layer->bias.detach().to(torch::kFloat).contiguous();
    p.weights.emplace_back(Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        w.data_ptr<float>(), w.size(0), w.size(1)));
    p.biases.emplace_back(Eigen::Map<const Eigen::VectorXf>(b.data_ptr<float>(), b.size(0)));
  }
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
  using c10::IValue;
  torch::serialize::OutputArchive ar;
  ar.write("format", IValue(std::string(kCheckpointFormat)));
  ar.write("iteration", IValue(static_cast<int64_t>(iteration)));
  ar.write("learning_rate", IValue(m.lr));
  ar.write("spec.obs_dim", IValue(static_cast<int64_t>(m.spec.obs_dim)));
  ar.write("spec.action_dim", IValue(static_cast<int64_t>(m.spec.action_dim)));
  ar.write("spec.layout_id", IValue(m.spec.layout_id));
  ar.write("spec.action_low", vector_tensor(m.spec.action_low, torch::kFloat));
  ar.write("spec.action_high", vector_tensor(m.spec.action_high, torch::kFloat));
  ar.write("spec.num_agents", IValue(static_cast<int64_t>(m.num_agents)));
  if (m.num_agents > 0) {
    ar.write("spec.agents.obs_indices", agents_tensor(m.spec.agents, &AgentSlice::obs_indices));
    ar.write("spec.agents.action_indices", agents_tensor(m.spec.agents, &AgentSlice::action_indices));
  }
  ar.write("config.actor_hidden_dims", vector_tensor(to_int64(m.cfg.actor_hidden_dims), torch::kLong));
  ar.write("config.critic_hidden_dims", vector_tensor(to_int64(m.cfg.critic_hidden_dims), torch::kLong));
  ar.write("config.activation", IValue(m.cfg.activation));
  ar.write("config.normalize_observations", IValue(m.cfg.normalize_observations));
  ar.write("config.action_distribution", IValue(m.cfg.action_distribution));
  ar.write("config.value_normalization", IValue(m.cfg.value_normalization));
  ar.write("value_norm.beta", IValue(m.value_norm.beta()));
  ar.write("value_norm.running_mean", IValue(m.value_norm.running_mean()));
  ar.write("value_norm.running_mean_sq", IValue(m.value_norm.running_mean_sq()));
  ar.write("value_norm.debiasing_term", IValue(m.value_norm.debiasing_term()));
  for (const auto& p : m.actor->named_parameters()) ar.write("actor." + p.key(), p.value().detach());
  for (const auto& p : m.critic->named_parameters()) ar.write("critic." + p.key(), p.value().detach());
  ar.write("log_std", m.log_std.detach());
  ar.write("normalizer.mean", vector_tensor(m.normalizer.mean(), torch::kDouble));
  ar.write("normalizer.var", vector_tensor(m.normalizer.var(), torch::kDouble));
  ar.write("normalizer.count", IValue(m.normalizer.count()));
  torch::serialize::OutputArchive optimizer_ar;
  m.optimizer->save(optimizer_ar);
  ar.write("optimizer", optimizer_ar);
  ar.write("rng_state", m.gen.get_state());

  const std::string tmp = path + ".tmp";
  try {
    ar.save_to(tmp);
  } catch (const c10::Error& e) {
    throw UserError("cannot write checkpoint '" + tmp + "': " + e.what_without_backtrace());
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw UserError("cannot move checkpoint '" + tmp + "' to '" + path + "': " + ec.message());
}

int Ppo::load(const std::string& path) {
  Impl& m = *impl_;
  const std::string where = "checkpoint '" + path + "'";
  if (!std::filesystem::is_regular_file(path)) throw UserError(where + " does not exist or is not a file");
  try {
    torch::serialize::InputArchive ar;
    ar.load_from(path);
    const auto read_value = [&](const std::string& key) {
      c10::IValue v;
      ar.read(key, v);
      return v;
    };
    const auto read_tensor = [&](const std::string& key) {
      torch::Tensor t;
      ar.read(key, t);
      return t;
    };
    if (read_value("format").toStringRef() != kCheckpointFormat)
      throw UserError(where + " is not a " + kCheckpointFormat + " checkpoint");

    std::vector<std::string> differs;
    const auto compare = [&](const std::string& what, const std::string& stored, const std::string& ours) {
      if (stored != ours) differs.push_back(what + " " + stored + " (this policy: " + ours + ")");
    };
    compare("layout_id", read_value("spec.layout_id").toStringRef(), m.spec.layout_id);
    compare("obs_dim", std::to_string(read_value("spec.obs_dim").toInt()), std::to_string(m.spec.obs_dim));
    compare("action_dim", std::to_string(read_value("spec.action_dim").toInt()), std::to_string(m.spec.action_dim));
    compare("actor_hidden_dims", dims_text(tensor_vector<int64_t>(read_tensor("config.actor_hidden_dims"))),
            dims_text(to_int64(m.cfg.actor_hidden_dims)));
    compare("critic_hidden_dims", dims_text(tensor_vector<int64_t>(read_tensor("config.critic_hidden_dims"))),
            dims_text(to_int64(m.cfg.critic_hidden_dims)));
    compare("activation", read_value("config.activation").toStringRef(), m.cfg.activation);
    compare("normalize_observations", read_value("config.normalize_observations").toBool() ? "true" : "false",
            m.cfg.normalize_observations ? "true" : "false");
    // The actor's structure; checkpoints written before the key existed hold a centralized actor.
    std::vector<AgentSlice> stored_agents;
    c10::IValue agents_value;
    if (ar.try_read("spec.num_agents", agents_value) && agents_value.toInt() > 0) {
      const int64_t k = agents_value.toInt();
      const torch::Tensor obs_idx = read_tensor("spec.agents.obs_indices").to(torch::kLong);
      const torch::Tensor act_idx = read_tensor("spec.agents.action_indices").to(torch::kLong);
      if (obs_idx.dim() != 2 || act_idx.dim() != 2 || obs_idx.size(0) != k || act_idx.size(0) != k)
        throw UserError(where + " is corrupt: agent index lists of the wrong shape");
      for (int64_t i = 0; i < k; ++i) {
        AgentSlice s;
        for (int64_t x : tensor_vector<int64_t>(obs_idx[i])) s.obs_indices.push_back(static_cast<int>(x));
        for (int64_t x : tensor_vector<int64_t>(act_idx[i])) s.action_indices.push_back(static_cast<int>(x));
        stored_agents.push_back(std::move(s));
      }
    }
    compare("actor", agents_text(stored_agents), agents_text(m.spec.agents));
    if (agents_text(stored_agents) == agents_text(m.spec.agents))
      for (std::size_t k = 0; k < stored_agents.size(); ++k) {
        if (stored_agents[k].obs_indices != m.spec.agents[k].obs_indices)
          differs.push_back("agent " + std::to_string(k + 1) + " obs_indices (other observation entries)");
        if (stored_agents[k].action_indices != m.spec.agents[k].action_indices)
          differs.push_back("agent " + std::to_string(k + 1) + " action_indices (other joint-action entries)");
      }
    if (differs.empty()) {
      if (tensor_vector<float>(read_tensor("spec.action_low")) != m.spec.action_low ||
          tensor_vector<float>(read_tensor("spec.action_high")) != m.spec.action_high)
        differs.push_back("action range");
    }
    if (!differs.empty()) {
      std::string msg = where + " does not fit this policy:";
      for (const auto& d : differs) msg += " " + d + ";";
      throw UserError(msg);
    }

    // Read everything before touching the policy, so that a failed load leaves it as it was.
    std::vector<std::pair<torch::Tensor, torch::Tensor>> copies;  // (destination, stored)
    const auto stage = [&](const std::string& key, const torch::Tensor& dst) {
      torch::Tensor t = read_tensor(key);
      if (t.sizes() != dst.sizes() || t.scalar_type() != dst.scalar_type() || !torch::isfinite(t).all().item<bool>())
        throw UserError(where + " is corrupt: '" + key + "' has the wrong shape or non-finite values");
      copies.emplace_back(dst, t);
    };
    for (const auto& p : m.actor->named_parameters()) stage("actor." + p.key(), p.value());
    for (const auto& p : m.critic->named_parameters()) stage("critic." + p.key(), p.value());
    stage("log_std", m.log_std);
    std::vector<double> mean = tensor_vector<double>(read_tensor("normalizer.mean").to(torch::kDouble));
    std::vector<double> var = tensor_vector<double>(read_tensor("normalizer.var").to(torch::kDouble));
    const double count = read_value("normalizer.count").toDouble();
    const bool stats_ok = static_cast<int>(mean.size()) == m.spec.obs_dim &&
                          static_cast<int>(var.size()) == m.spec.obs_dim && std::isfinite(count) && count >= 0.0 &&
                          std::all_of(mean.begin(), mean.end(), [](double x) { return std::isfinite(x); }) &&
                          std::all_of(var.begin(), var.end(), [](double x) { return std::isfinite(x) && x >= 0.0; });
    if (!stats_ok) throw UserError(where + " is corrupt: bad normaliser statistics");
    const double lr = read_value("learning_rate").toDouble();
    if (!(lr > 0.0 && std::isfinite(lr))) throw UserError(where + " is corrupt: bad learning rate");
    const int64_t iteration = read_value("iteration").toInt();
    // The checkpoint's action distribution is adopted: its log-std means nothing under the other one.
    // Checkpoints written before the key existed hold a squashed policy.
    c10::IValue distribution_value;
    const std::string distribution = ar.try_read("config.action_distribution", distribution_value)
                                         ? distribution_value.toStringRef()
                                         : std::string("squashed");
    if (distribution != "clipped" && distribution != "squashed")
      throw UserError(where + " is corrupt: action_distribution '" + distribution + "'");
    // Value normalization is adopted too, with its statistics (the critic's outputs mean nothing without
    // them). Checkpoints written before the key existed have none.
    c10::IValue value_norm_value;
    const bool value_normalization =
        ar.try_read("config.value_normalization", value_norm_value) && value_norm_value.toBool();
    ValueNormalizer value_norm(m.cfg.value_normalization_beta);
    if (value_normalization) {
      const double beta = read_value("value_norm.beta").toDouble();
      const double running_mean = read_value("value_norm.running_mean").toDouble();
      const double running_mean_sq = read_value("value_norm.running_mean_sq").toDouble();
      const double debiasing_term = read_value("value_norm.debiasing_term").toDouble();
      if (!(beta > 0.0 && beta < 1.0 && std::isfinite(running_mean) && std::isfinite(running_mean_sq) &&
            debiasing_term >= 0.0 && debiasing_term <= 1.0))
        throw UserError(where + " is corrupt: bad value normalization statistics");
      value_norm.set_state(beta, running_mean, running_mean_sq, debiasing_term);
    }
    auto optimizer = std::make_unique<torch::optim::Adam>(m.parameters(), torch::optim::AdamOptions(lr));
    torch::serialize::InputArchive optimizer_ar;
    ar.read("optimizer", optimizer_ar);
    optimizer->load(optimizer_ar);
    at::Generator gen = at::detail::createCPUGenerator();
    gen.set_state(read_tensor("rng_state"));

    {
      torch::NoGradGuard no_grad;
      for (auto& [dst, src] : copies) dst.copy_(src);
    }
    m.normalizer.set_state(std::move(mean), std::move(var), count);
    m.cfg.action_distribution = distribution;
    m.clipped = distribution == "clipped";
    m.cfg.value_normalization = value_normalization;
    m.cfg.value_normalization_beta = value_norm.beta();
    m.value_norm = value_norm;
    m.optimizer = std::move(optimizer);
    m.set_lr(lr);
    m.gen = gen;
    m.clear_rollout();
    return static_cast<int>(iteration);
  } catch (const UserError&) {
    throw;
  } catch (const c10::Error& e) {
    throw UserError(where + " is unreadable or corrupt: " + e.what_without_backtrace());
  } catch (const std::exception& e) {
    throw UserError(where + " is unreadable or corrupt: " + e.what());
  }
}

const PpoConfig& Ppo::config() const { return impl_->cfg; }
const PolicySpec& Ppo::spec() const { return impl_->spec; }
double Ppo::learning_rate() const { return impl_->lr; }
int Ppo::num_envs() const { return impl_->num_envs; }

RolloutScalars Ppo::rollout_scalars() const {
  const Impl& m = *impl_;
  RolloutScalars r;
  r.steps = m.step;
  r.envs = m.num_envs;
  const std::size_t n = static_cast<std::size_t>(m.step) * m.num_envs;
  r.rewards.assign(m.reward.begin(), m.reward.begin() + n);
  r.values.assign(m.value.begin(), m.value.begin() + n);
  r.dones.assign(m.done.begin(), m.done.begin() + n);
  if (m.returns_ready) {
    r.returns.assign(m.ret.begin(), m.ret.begin() + n);
    r.advantages.assign(m.advantage.begin(), m.advantage.begin() + n);
  }
  return r;
}

PolicyTiming time_policy(int obs_dim, int action_dim, const PpoConfig& cfg, int repeats) {
  TANDEM_CHECK(obs_dim > 0 && action_dim > 0 && repeats > 0, "time_policy needs positive sizes and repeats");
  PolicySpec spec;
  spec.obs_dim = obs_dim;
  spec.action_dim = action_dim;
  spec.action_low.assign(action_dim, -1.0f);
  spec.action_high.assign(action_dim, 1.0f);
  spec.layout_id = "timing";
  PolicyTiming t;

  PpoConfig one_cfg = cfg;
  one_cfg.num_mini_batches = 1;  // a one-env rollout may be shorter than cfg's mini-batch count
  Ppo one(one_cfg, spec, 1, /*seed=*/0);  // also validates cfg and sets the thread count
  {
    at::Generator gen = at::detail::createCPUGenerator(0);
    Mlp raw(obs_dim, cfg.actor_hidden_dims, action_dim, parse_activation(cfg.activation));
    init_mlp(raw, kActorHeadGain, true, gen);
    torch::InferenceMode inference;
    const torch::Tensor x1 = torch::randn({1, obs_dim}, gen, torch::kFloat);
    const torch::Tensor xb = torch::randn({kTimingBatch, obs_dim}, gen, torch::kFloat);
    t.raw_forward_us_b1 = time_us(repeats, [&] { raw->forward(x1); });
    t.raw_forward_us_b512 = time_us(repeats, [&] { raw->forward(xb); });
  }
  std::vector<float> obs(static_cast<std::size_t>(kTimingBatch) * obs_dim), actions(kTimingBatch * action_dim);
  for (std::size_t i = 0; i < obs.size(); ++i) obs[i] = static_cast<float>(std::sin(0.1 * static_cast<double>(i)));
  t.act_deterministic_us_b1 = time_us(repeats, [&] { one.act_deterministic(obs.data(), actions.data(), 1); });

  PpoConfig rollout_cfg = cfg;
  rollout_cfg.num_steps_per_env = kTimingActChunk;
  std::vector<double> us;
  std::vector<float> rewards(kTimingBatch, 0.0f);
  std::vector<std::uint8_t> dones(kTimingBatch, 0);
  while (static_cast<int>(us.size()) < repeats) {
    Ppo batch(rollout_cfg, spec, kTimingBatch, /*seed=*/us.size());
    for (int s = 0; s < kTimingActChunk && static_cast<int>(us.size()) < repeats; ++s) {
      const auto t0 = std::chrono::steady_clock::now();
      batch.act(obs.data(), actions.data());
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
      batch.process_env_step(rewards.data(), dones.data(), nullptr);
    }
  }
  t.act_us_b512 = median(std::move(us));
  return t;
}

}  // namespace tandem
