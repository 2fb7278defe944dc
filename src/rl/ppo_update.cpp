// Ppo::update of rl/ppo.h, rsl_rl's PPO update: num_learning_epochs passes over the rollout in num_mini_batches
// random mini-batches, each one step of Adam on
//   L = L_surrogate + value_loss_coef L_value - entropy_coef H (+ mirror_loss_coef L_mirror)
//       (+ distill_coef L_distill; under distill_only L = value_loss_coef L_value + distill_coef L_distill)
//       (+ bound_loss_coef L_bound),
// with gradient-norm clipping, the learned log-std clamped after the step, and rsl_rl's adaptive learning rate
// driven by the KL of every mini-batch. On the state of rl/ppo_impl.h.
#include "rl/ppo.h"

#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include "core/error.h"
#include "rl/ppo_impl.h"

namespace tandem {
namespace {

constexpr double kKlLogEps = 1e-5;       // rsl_rl's log(sigma / sigma_old + 1e-5) in the KL
constexpr double kAdaptiveKlHigh = 2.0;  // lr /= kLrFactor when kl > kAdaptiveKlHigh * desired_kl
constexpr double kAdaptiveKlLow = 0.5;   // lr *= kLrFactor when 0 < kl < kAdaptiveKlLow * desired_kl
constexpr double kLrFactor = 1.5;
const double kHalfLog2Pi = 0.5 * std::log(2.0 * M_PI);  // M_PI: C++17 under clang (CMakeLists.txt)

/// The clipped surrogate, with r = pi(a|o) / pi_old(a|o) and the advantage A:
///   L_surrogate = mean(max(-A r, -A clamp(r, 1 - clip, 1 + clip))).
torch::Tensor surrogate_loss(const torch::Tensor& ratio, const torch::Tensor& adv, double clip) {
  return torch::max(-adv * ratio, -adv * torch::clamp(ratio, 1.0 - clip, 1.0 + clip)).mean();
}

/// The value loss on the returns R: mean((V - R)^2), or (clipped) with V_clip = V_old + clamp(V - V_old, +-clip),
///   L_value = mean(max((V - R)^2, (V_clip - R)^2)).
torch::Tensor value_loss(const torch::Tensor& value, const torch::Tensor& v_old, const torch::Tensor& ret, double clip,
                         bool clipped_loss) {
  if (!clipped_loss) return (ret - value).square().mean();
  const torch::Tensor value_clipped = v_old + (value - v_old).clamp(-clip, clip);
  return torch::max((value - ret).square(), (value_clipped - ret).square()).mean();
}

}  // namespace

/// The rollout as tensors for one update: views of the buffer, the returns normalised under value normalization,
/// and the terms that do not depend on the parameters.
struct Ppo::Impl::RolloutTensors {
  int64_t batch = 0, mini_batch = 0;  // transitions; per mini-batch (a remainder is left out, as in rsl_rl)
  torch::Tensor obs, u, mu_old, v_old, adv, ret;
  torch::Tensor logp_old;            // [batch] centralized, [batch, agents] decentralized (one ratio per agent)
  torch::Tensor obs_mirror;          // defined under mirror symmetry
  torch::Tensor sigma_old;           // the sampling std per joint action
  torch::Tensor half_range, centre;  // of the action range, for s(y) = centre + half_range tanh(y)
  torch::Tensor log_jacobian;        // squashed: log |da/du| per stored sample and log-prob group
  torch::Tensor teacher, labelled;   // distillation: the teachers' actions [batch, a] and 0/1 labels [batch]
};

/// One mini-batch of the rollout; under symmetry augmentation, its mirror image appended.
struct Ppo::Impl::MiniBatch {
  torch::Tensor idx;  // the rollout rows
  bool augmented = false;
  torch::Tensor obs, u, mu_old, adv, v_old, ret, logp_old, log_jacobian, teacher, labelled;
  /// The rows of the original transitions: the first half under augmentation, all otherwise.
  torch::Tensor original(const torch::Tensor& t) const { return augmented ? t.slice(0, 0, idx.size(0)) : t; }
};

/// The current policy on a mini-batch: the Gaussian's mean (s(y) if clipped, y if squashed) and the clamped
/// log-std and std per joint action.
struct Ppo::Impl::PolicyOutput {
  torch::Tensor y, mean, log_std, sigma;  ///< y: the actor's outputs (pre-tanh if clipped, pre-squash if squashed)
};

/// One mini-batch's loss terms (with their graphs) and the ratios of its surrogate.
struct Ppo::Impl::LossTerms {
  torch::Tensor surrogate, value, entropy, mirror, distill, bound, ratio, loss;
};

/// Sums over the update's mini-batches (the KL over the last epoch's), for PpoUpdateStats.
struct Ppo::Impl::UpdateSums {
  double value = 0.0, surrogate = 0.0, entropy = 0.0, clip = 0.0, mirror = 0.0, distill = 0.0, bound = 0.0;
  double kl_last_epoch = 0.0;
  int updates = 0;
};

/// The rollout's tensors; under value normalization the returns' statistics take this rollout's returns first.
Ppo::Impl::RolloutTensors Ppo::Impl::rollout_tensors() {
  RolloutTensors r;
  r.batch = static_cast<int64_t>(rollout.transitions());
  r.mini_batch = r.batch / cfg.num_mini_batches;
  const int64_t batch = r.batch, d = spec.obs_dim, a = spec.action_dim;
  r.obs = torch::from_blob(rollout.obs.data(), {batch, d}, torch::kFloat);
  r.u = torch::from_blob(rollout.u.data(), {batch, a}, torch::kFloat);
  r.mu_old = torch::from_blob(rollout.mu.data(), {batch, a}, torch::kFloat);
  r.logp_old = num_agents == 0 ? torch::from_blob(rollout.log_prob.data(), {batch}, torch::kFloat)
                               : torch::from_blob(rollout.log_prob.data(), {batch, int64_t{num_agents}}, torch::kFloat);
  // The critic's old outputs and its targets, both normalised under value normalization.
  r.v_old = torch::from_blob(rollout.value_pred.data(), {batch}, torch::kFloat);
  r.adv = torch::from_blob(rollout.advantage.data(), {batch}, torch::kFloat);
  if (cfg.value_normalization && comm) {
    double sums[3] = {0.0, 0.0, static_cast<double>(rollout.ret.size())};  // sum, sum of squares, count
    for (float x : rollout.ret) {
      sums[0] += x;
      sums[1] += static_cast<double>(x) * x;
    }
    reduce_sum(sums, 3);
    value_norm.update_moments(sums[0] / sums[2], sums[1] / sums[2]);
  } else if (cfg.value_normalization) {
    value_norm.update(rollout.ret.data(), rollout.ret.size());
  }
  if (cfg.value_normalization) {
    r.ret = torch::empty({batch}, torch::kFloat);
    value_norm.normalize(rollout.ret.data(), r.ret.data_ptr<float>(), rollout.ret.size());
  } else {
    r.ret = torch::from_blob(rollout.ret.data(), {batch}, torch::kFloat);
  }
  r.sigma_old = vector_tensor(rollout.sample_log_std, torch::kFloat).exp();
  r.half_range = vector_tensor(half_range, torch::kFloat);
  r.centre = vector_tensor(spec.action_low, torch::kFloat) + r.half_range;
  // Squashed: log |da/du| per stored sample, for log pi(a) = log N(u) - log |da/du|; it does not depend on the
  // parameters. Clipped: none (the log-prob is the Gaussian's at the unclipped sample).
  if (!clipped()) {
    torch::NoGradGuard no_grad;
    const torch::Tensor t = torch::tanh(r.u);
    r.log_jacobian = per_agent_sum(torch::log(r.half_range * (1.0 - t * t) + kSquashJacobianEps));
  }
  if (symmetric) r.obs_mirror = torch::from_blob(rollout.obs_mirror.data(), {batch, d}, torch::kFloat);
  if (cfg.distill_coef > 0.0) {
    r.teacher = torch::from_blob(rollout.teacher_action.data(), {batch, a}, torch::kFloat);
    r.labelled = torch::from_blob(rollout.teacher_mask.data(), {batch}, torch::kUInt8).to(torch::kFloat);
  }
  return r;
}

/// The rollout rows `idx`, and under symmetry augmentation (rsl_rl's) their mirror images, which share the
/// advantages, returns and old values; a mirrored sample's old log-prob is taken as the original's (exact for a
/// symmetric old policy).
Ppo::Impl::MiniBatch Ppo::Impl::mini_batch(const RolloutTensors& r, const torch::Tensor& idx) const {
  MiniBatch mb;
  mb.idx = idx;
  mb.obs = r.obs.index_select(0, idx);
  mb.u = r.u.index_select(0, idx);
  mb.mu_old = r.mu_old.index_select(0, idx);
  mb.adv = num_agents == 0 ? r.adv.index_select(0, idx) : r.adv.index_select(0, idx).unsqueeze(-1);  // per agent
  mb.v_old = r.v_old.index_select(0, idx);
  mb.ret = r.ret.index_select(0, idx);
  mb.logp_old = r.logp_old.index_select(0, idx);
  if (!clipped()) mb.log_jacobian = r.log_jacobian.index_select(0, idx);
  if (cfg.distill_coef > 0.0) {
    mb.teacher = r.teacher.index_select(0, idx);
    mb.labelled = r.labelled.index_select(0, idx);
  }
  mb.augmented = cfg.symmetry_augmentation;
  if (!mb.augmented) return mb;
  mb.obs = torch::cat({mb.obs, r.obs_mirror.index_select(0, idx)});
  mb.u = torch::cat({mb.u, mirror_actions(mb.u)});
  mb.mu_old = torch::cat({mb.mu_old, mirror_actions(mb.mu_old)});
  mb.adv = torch::cat({mb.adv, mb.adv});
  mb.v_old = torch::cat({mb.v_old, mb.v_old});
  mb.ret = torch::cat({mb.ret, mb.ret});
  mb.logp_old = torch::cat({mb.logp_old, mirror_groups(mb.logp_old)});
  if (!clipped()) mb.log_jacobian = torch::cat({mb.log_jacobian, mirror_groups(mb.log_jacobian)});
  if (cfg.distill_coef > 0.0) {
    mb.teacher = torch::cat({mb.teacher, mirror_actions(mb.teacher)});
    mb.labelled = torch::cat({mb.labelled, mb.labelled});
  }
  return mb;
}

/// The Gaussian's mean for actor outputs `y`: s(y) = centre + half_range tanh(y) if clipped, y if squashed.
torch::Tensor Ppo::Impl::gaussian_mean(const torch::Tensor& y, const RolloutTensors& r) const {
  return clipped() ? r.centre + r.half_range * torch::tanh(y) : y;
}

/// The actor's forward pass on the mini-batch, and its clamped log-std.
Ppo::Impl::PolicyOutput Ppo::Impl::policy(const MiniBatch& mb, const RolloutTensors& r) {
  PolicyOutput p;
  p.y = actor_forward(mb.obs);
  p.mean = gaussian_mean(p.y, r);
  p.log_std = joint_log_std(log_std.clamp(cfg.min_log_std, cfg.max_log_std));
  p.sigma = p.log_std.exp();
  return p;
}

/// rsl_rl's KL(old || new) of the Gaussians before this step (action units if clipped, pre-squash if squashed),
/// summed over the action entries and averaged over the transitions:
///   KL = sum_k [log(sigma_k / sigma_old_k + 1e-5) + (sigma_old_k^2 + (mu_old_k - mu_k)^2) / (2 sigma_k^2) - 1/2].
/// Under augmentation only the original half: on the mirrored half the "old" mean is the mirrored old mean, and
/// the KL there would measure the old policy's asymmetry, not the step (rsl_rl does the same).
double Ppo::Impl::policy_kl(const PolicyOutput& p, const MiniBatch& mb, const RolloutTensors& r) const {
  torch::NoGradGuard no_grad;
  const torch::Tensor mean = mb.original(p.mean), mu_old = mb.original(mb.mu_old);
  const torch::Tensor& sigma = p.sigma;
  const torch::Tensor& sigma_old = r.sigma_old;
  const torch::Tensor kl_per = (torch::log(sigma / sigma_old + kKlLogEps) +
                                (sigma_old.square() + (mu_old - mean).square()) / (2.0 * sigma.square()) - 0.5)
                                   .sum(-1);
  return kl_per.mean().item<double>();
}

/// rsl_rl's adaptive schedule: lr / 1.5 when kl > 2 desired_kl, lr x 1.5 when 0 < kl < desired_kl / 2, clamped to
/// [lr_min, lr_max].
void Ppo::Impl::adapt_learning_rate(double kl) {
  double new_lr = lr;
  if (kl > kAdaptiveKlHigh * cfg.desired_kl)
    new_lr = lr / kLrFactor;
  else if (kl < kAdaptiveKlLow * cfg.desired_kl && kl > 0.0)
    new_lr = lr * kLrFactor;
  set_lr(std::clamp(new_lr, cfg.lr_min, cfg.lr_max));
}

/// log pi of the mini-batch's samples ([mb] centralized, [mb, agents] per agent) and the entropy H:
///   log N(u; mu, sigma) = sum_k [-z_k^2 / 2 - log sigma_k - log(2 pi) / 2],  z = (u - mu) / sigma,
///   H(u) = sum_k [1/2 + log(2 pi) / 2 + log sigma_k]  (exact for the clipped distribution).
/// Squashed: log pi(a) = log N(u) - log |da/du|, and H(a) = H(u) + E[log |da/du|], estimated on the rollout's
/// noise eps = (u - mu_old) / sigma_old reparameterised through the current policy, u' = mu + sigma eps (as SAC
/// does). Its gradient pulls the mean out of tanh saturation and stops sigma growing where a wider u no longer
/// widens a.
std::pair<torch::Tensor, torch::Tensor> Ppo::Impl::log_prob_and_entropy(const PolicyOutput& p, const MiniBatch& mb,
                                                                        const RolloutTensors& r) const {
  const torch::Tensor z = (mb.u - p.mean) / p.sigma;
  torch::Tensor log_prob = per_agent_sum(-0.5 * z.square() - p.log_std - kHalfLog2Pi);
  torch::Tensor entropy = (0.5 + kHalfLog2Pi + p.log_std).sum();
  if (!clipped()) {
    log_prob = log_prob - mb.log_jacobian;
    const torch::Tensor t = torch::tanh(p.mean + p.sigma * ((mb.u - mb.mu_old) / r.sigma_old));
    entropy = entropy + torch::log(r.half_range * (1.0 - t * t) + kSquashJacobianEps).sum(-1).mean();
  }
  return {log_prob, entropy};
}

/// The mirror loss (Mittal et al. 2024): the mean at the mirrored observation should be the mirrored mean (the
/// target detached), L_mirror = mean(|mu(M_o o) - M_a mu(o)|^2).
torch::Tensor Ppo::Impl::mirror_loss(const PolicyOutput& p, const MiniBatch& mb, const RolloutTensors& r) {
  const torch::Tensor mean_orig = mb.original(p.mean);
  const int64_t n = mb.idx.size(0);
  const torch::Tensor mean_of_mirror =
      mb.augmented ? p.mean.slice(0, n, 2 * n) : gaussian_mean(actor_forward(r.obs_mirror.index_select(0, mb.idx)), r);
  return (mean_of_mirror - mirror_actions(mean_orig.detach())).square().sum(-1).mean();
}

/// The distillation term (Ppo::set_teacher_actions): the deterministic action s(y) against the teacher's, in units of
/// the half range, over the labelled rows only,
///   L_distill = sum_j m_j sum_k ((s(y_jk) - a_teacher_jk) / half_range_k)^2 / max(sum_j m_j, 1).
/// Under symmetry augmentation the mirrored rows carry the mirrored labels (the action mirror is a signed
/// permutation of entries whose ranges are symmetric where it negates).
torch::Tensor Ppo::Impl::distill_loss(const PolicyOutput& p, const MiniBatch& mb, const RolloutTensors& r) const {
  const torch::Tensor action = clipped() ? p.mean : r.centre + r.half_range * torch::tanh(p.mean);
  const torch::Tensor err = ((action - mb.teacher) / r.half_range).square().sum(-1);
  return (err * mb.labelled).sum() / mb.labelled.sum().clamp_min(1.0);
}

/// The mini-batch's loss terms and L, in the order their graphs are built.
Ppo::Impl::LossTerms Ppo::Impl::losses(const PolicyOutput& p, const MiniBatch& mb, const RolloutTensors& r) {
  LossTerms t;
  torch::Tensor log_prob;
  std::tie(log_prob, t.entropy) = log_prob_and_entropy(p, mb, r);
  const torch::Tensor value = critic->forward(mb.obs).squeeze(-1);
  t.ratio = torch::exp(log_prob - mb.logp_old);
  t.surrogate = surrogate_loss(t.ratio, mb.adv, cfg.clip_param);
  t.value = value_loss(value, mb.v_old, mb.ret, cfg.clip_param, cfg.use_clipped_value_loss);
  t.loss = t.surrogate + cfg.value_loss_coef * t.value - cfg.entropy_coef * t.entropy;
  if (cfg.distill_only) t.loss = cfg.value_loss_coef * t.value;
  if (cfg.mirror_loss_coef > 0.0) {
    t.mirror = mirror_loss(p, mb, r);
    t.loss = t.loss + cfg.mirror_loss_coef * t.mirror;
  }
  if (cfg.distill_coef > 0.0) {
    t.distill = distill_loss(p, mb, r);
    t.loss = t.loss + cfg.distill_coef * t.distill;
  }
  if (cfg.bound_loss_coef > 0.0) {
    t.bound = bound_loss(p);
    t.loss = t.loss + cfg.bound_loss_coef * t.bound;
  }
  return t;
}

/// The bound loss (rl_games' bounds loss): the actor's outputs beyond +-bound_loss_limit, squared,
///   L_bound = mean_j sum_k max(|y_jk| - bound_loss_limit, 0)^2.
/// In saturation tanh'(y) ~ 0: no advantage moves the mean there, so a penalty on the action (w_9 on the yaw rate)
/// cannot bring a saturated command back; this term pulls y back to where it can.
torch::Tensor Ppo::Impl::bound_loss(const PolicyOutput& p) const {
  return (p.y.abs() - cfg.bound_loss_limit).clamp_min(0.0).square().sum(-1).mean();
}

/// One step of Adam on `loss`, the gradient's norm over `params` clipped to max_grad_norm, then the log-std
/// clamped (in place, which keeps its gradient alive at the bounds).
void Ppo::Impl::optimizer_step(const torch::Tensor& loss, const std::vector<torch::Tensor>& params) {
  const double loss_value = loss.item<double>();
  TANDEM_CHECK(std::isfinite(loss_value), "non-finite PPO loss");
  optimizer->zero_grad();
  loss.backward();
  torch::nn::utils::clip_grad_norm_(params, cfg.max_grad_norm);
  optimizer->step();
  torch::NoGradGuard no_grad;
  log_std.clamp_(cfg.min_log_std, cfg.max_log_std);
}

/// The update's figures: the mini-batch means, the last epoch's mean KL, the learning rate and the mean std.
PpoUpdateStats Ppo::Impl::update_stats(const UpdateSums& s) const {
  PpoUpdateStats stats;
  stats.value_loss = s.value / s.updates;
  stats.surrogate_loss = s.surrogate / s.updates;
  stats.entropy = s.entropy / s.updates;
  stats.kl = s.kl_last_epoch / cfg.num_mini_batches;
  stats.learning_rate = lr;
  stats.clip_fraction = s.clip / s.updates;
  stats.mirror_loss = s.mirror / s.updates;
  stats.distill_loss = s.distill / s.updates;
  stats.bound_loss = s.bound / s.updates;
  double std_sum = 0.0;
  for (float x : clamped_log_std()) std_sum += std::exp(x);
  stats.mean_std = std_sum / spec.action_dim;
  return stats;
}

void Ppo::set_critic_only(bool on) {
  Impl& m = *impl_;
  m.critic_only = on;
  if (!on) return;
  // Undefined gradients: Adam skips the actor and the log-std (a zero gradient would still move them by momentum).
  for (auto& p : m.actor->parameters()) p.mutable_grad() = torch::Tensor();
  m.log_std.mutable_grad() = torch::Tensor();
}

PpoUpdateStats Ppo::update() {
  Impl& m = *impl_;
  TANDEM_CHECK(m.rollout.returns_ready, "update needs compute_returns first");
  const Impl::RolloutTensors r = m.rollout_tensors();
  const std::vector<torch::Tensor> params = m.parameters();
  const double clip = m.cfg.clip_param;
  Impl::UpdateSums sums;
  for (int epoch = 0; epoch < m.cfg.num_learning_epochs; ++epoch) {
    const torch::Tensor perm = torch::randperm(r.batch, m.gen, torch::kLong);
    sums.kl_last_epoch = 0.0;
    for (int b = 0; b < m.cfg.num_mini_batches; ++b) {
      const Impl::MiniBatch mb = m.mini_batch(r, perm.slice(0, b * r.mini_batch, (b + 1) * r.mini_batch));
      const Impl::PolicyOutput p = m.policy(mb, r);
      double kl = m.policy_kl(p, mb, r);
      if (!m.comm && !m.critic_only && !m.cfg.distill_only && m.cfg.schedule == LrSchedule::kAdaptive)
        m.adapt_learning_rate(kl);
      const Impl::LossTerms t = m.losses(p, mb, r);
      if (m.cfg.mirror_loss_coef > 0.0) sums.mirror += t.mirror.item<double>();
      if (m.cfg.distill_coef > 0.0) sums.distill += t.distill.item<double>();
      if (m.cfg.bound_loss_coef > 0.0) sums.bound += t.bound.item<double>();
      const torch::Tensor loss = m.critic_only ? m.cfg.value_loss_coef * t.value : t.loss;
      if (m.comm)
        kl = m.distributed_step(loss, params, kl);  // the lr adapts there, to the ranks' mean KL
      else
        m.optimizer_step(loss, params);
      sums.kl_last_epoch += kl;
      sums.value += t.value.item<double>();
      sums.surrogate += t.surrogate.item<double>();
      sums.entropy += t.entropy.item<double>();
      sums.clip += ((t.ratio.detach() - 1.0).abs() > clip).to(torch::kFloat).mean().item<double>();
      ++sums.updates;
    }
  }
  if (m.comm) {  // the logged figures: means over the ranks (the KL already is)
    double s[7] = {sums.value, sums.surrogate, sums.entropy, sums.clip, sums.mirror, sums.distill, sums.bound};
    m.reduce_sum(s, 7);
    const double w = m.comm->world_size();
    sums.value = s[0] / w, sums.surrogate = s[1] / w, sums.entropy = s[2] / w, sums.clip = s[3] / w,
    sums.mirror = s[4] / w, sums.distill = s[5] / w, sums.bound = s[6] / w;
  }
  const PpoUpdateStats stats = m.update_stats(sums);
  m.rollout.clear();
  return stats;
}

std::vector<float> Ppo::rollout_gradient() {
  Impl& m = *impl_;
  TANDEM_CHECK(m.rollout.returns_ready, "rollout_gradient needs compute_returns first");
  const Impl::RolloutTensors r = m.rollout_tensors();
  const std::vector<torch::Tensor> params = m.parameters();
  const Impl::MiniBatch mb = m.mini_batch(r, torch::arange(r.batch, torch::kLong));
  const Impl::PolicyOutput p = m.policy(mb, r);
  const Impl::LossTerms t = m.losses(p, mb, r);
  m.optimizer->zero_grad();
  t.loss.backward();
  std::vector<float> g = m.flat_gradients(params);
  if (m.comm) m.comm->all_reduce_mean(g.data(), g.size());
  m.optimizer->zero_grad();
  return g;
}

}  // namespace tandem
