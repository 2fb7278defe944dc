// The data-parallel side of Ppo (rl/ppo.h, set_distributed): the initial broadcast, the normaliser's merge of
// every rank's batch, the averaged gradients and KL of each optimiser step, and the test hook flat_parameters
// (rollout_gradient, which needs the update's types, is in rl/ppo_update.cpp). On the state of rl/ppo_impl.h; the collectives are rl/distributed.h's.
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/error.h"
#include "rl/distributed.h"
#include "rl/ppo.h"
#include "rl/ppo_impl.h"

namespace tandem {

void Ppo::set_distributed(Distributed* comm) {
  Impl& m = *impl_;
  m.comm = comm;
  if (comm == nullptr) return;
  std::vector<float> flat = flat_parameters();
  comm->broadcast(flat.data(), flat.size());
  torch::NoGradGuard no_grad;
  std::size_t at = 0;
  for (const torch::Tensor& p : m.parameters()) {
    const auto n = static_cast<std::size_t>(p.numel());
    p.copy_(torch::from_blob(flat.data() + at, p.sizes(), torch::kFloat));
    at += n;
  }
}

std::vector<float> Ppo::flat_parameters() const {
  std::vector<float> out;
  for (const torch::Tensor& p : impl_->parameters()) {
    const torch::Tensor c = p.detach().contiguous();
    out.insert(out.end(), c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
  }
  return out;
}

void Ppo::Impl::update_normalizer_distributed(const float* obs, const float* mirror) {
  const int n = num_envs, d = spec.obs_dim;
  const std::size_t block = 1 + 2 * static_cast<std::size_t>(d);  // count, sums, sums of squares
  const int blocks = mirror ? 2 : 1;
  std::vector<double> buf(blocks * block, 0.0);
  for (int b = 0; b < blocks; ++b) {
    const float* x = b == 0 ? obs : mirror;
    double* s = buf.data() + b * block;
    s[0] = n;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < d; ++k) {
        const double v = x[static_cast<std::size_t>(i) * d + k];
        s[1 + k] += v;
        s[1 + d + k] += v * v;
      }
  }
  comm->all_reduce_sum(buf.data(), buf.size());
  std::vector<double> mean(d), var(d);
  for (int b = 0; b < blocks; ++b) {
    const double* s = buf.data() + b * block;
    for (int k = 0; k < d; ++k) {
      mean[k] = s[1 + k] / s[0];
      var[k] = std::max(s[1 + d + k] / s[0] - mean[k] * mean[k], 0.0);
    }
    normalizer.update_moments(s[0], mean.data(), var.data());
  }
}

std::vector<float> Ppo::Impl::flat_gradients(const std::vector<torch::Tensor>& params) const {
  std::vector<float> out;
  for (const torch::Tensor& p : params) {
    const auto n = static_cast<std::size_t>(p.numel());
    if (!p.grad().defined()) {
      out.insert(out.end(), n, 0.0f);
      continue;
    }
    const torch::Tensor g = p.grad().contiguous();
    out.insert(out.end(), g.data_ptr<float>(), g.data_ptr<float>() + n);
  }
  return out;
}

void Ppo::Impl::set_gradients(const std::vector<torch::Tensor>& params, const std::vector<float>& flat) const {
  std::size_t at = 0;
  for (const torch::Tensor& p : params) {
    const torch::Tensor g = torch::from_blob(const_cast<float*>(flat.data()) + at, p.sizes(), torch::kFloat).clone();
    if (p.grad().defined())
      p.mutable_grad().copy_(g);
    else
      p.mutable_grad() = g;
    at += static_cast<std::size_t>(p.numel());
  }
  TANDEM_CHECK(at <= flat.size(), "gradient buffer too small");
}

double Ppo::Impl::distributed_step(const torch::Tensor& loss, const std::vector<torch::Tensor>& params, double kl) {
  const double loss_value = loss.item<double>();
  TANDEM_CHECK(std::isfinite(loss_value), "non-finite PPO loss");
  optimizer->zero_grad();
  loss.backward();
  std::vector<float> buf = flat_gradients(params);
  buf.push_back(static_cast<float>(kl));  // the KL rides with the gradients: one all-reduce per step
  comm->all_reduce_mean(buf.data(), buf.size());
  set_gradients(params, buf);
  const double mean_kl = buf.back();
  if (!critic_only && !cfg.distill_only && cfg.schedule == LrSchedule::kAdaptive) adapt_learning_rate(mean_kl);
  torch::nn::utils::clip_grad_norm_(params, cfg.max_grad_norm);
  optimizer->step();
  torch::NoGradGuard no_grad;
  log_std.clamp_(cfg.min_log_std, cfg.max_log_std);
  return mean_kl;
}

}  // namespace tandem
