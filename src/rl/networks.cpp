// The MLP module of rl/networks.h, its activations and initialisation.
#include "rl/networks.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace tandem {

MlpImpl::MlpImpl(int in, const std::vector<int>& hidden, int out, Activation activation) : activation_(activation) {
  int width_in = in;
  for (std::size_t i = 0; i <= hidden.size(); ++i) {
    const int width_out = i < hidden.size() ? hidden[i] : out;
    layers.push_back(register_module("linear" + std::to_string(i), torch::nn::Linear(width_in, width_out)));
    width_in = width_out;
  }
}

torch::Tensor MlpImpl::forward(torch::Tensor x) {
  for (std::size_t i = 0; i < layers.size(); ++i) {
    x = layers[i]->forward(x);
    if (i + 1 < layers.size()) x = activate(x);
  }
  return x;
}

torch::Tensor MlpImpl::activate(const torch::Tensor& x) const {
  switch (activation_) {
    case Activation::kElu: return torch::elu(x);
    case Activation::kRelu: return torch::relu(x);
    case Activation::kTanh: return torch::tanh(x);
  }
  panic("unknown activation");
}

void init_linear_default(torch::nn::Linear& layer, at::Generator& gen) {
  const double bound = 1.0 / std::sqrt(static_cast<double>(layer->weight.size(1)));
  layer->weight.uniform_(-bound, bound, gen);
  layer->bias.uniform_(-bound, bound, gen);
}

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

void export_layers(const Mlp& net, MlpPolicy& p) {
  const Activation a = net->activation();
  p.activation = a == Activation::kElu    ? MlpPolicy::Activation::kElu
                 : a == Activation::kRelu ? MlpPolicy::Activation::kRelu
                                          : MlpPolicy::Activation::kTanh;
  p.weights.clear();
  p.biases.clear();
  for (const auto& layer : net->layers) {
    const torch::Tensor w = layer->weight.detach().to(torch::kFloat).contiguous();
    const torch::Tensor b = layer->bias.detach().to(torch::kFloat).contiguous();
    p.weights.emplace_back(Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(
        w.data_ptr<float>(), w.size(0), w.size(1)));
    p.biases.emplace_back(Eigen::Map<const Eigen::VectorXf>(b.data_ptr<float>(), b.size(0)));
  }
}

torch::Tensor agents_tensor(const std::vector<AgentSlice>& agents, std::vector<int> AgentSlice::*field) {
  std::vector<int64_t> flat;
  for (const AgentSlice& s : agents) flat.insert(flat.end(), (s.*field).begin(), (s.*field).end());
  const auto k = static_cast<int64_t>(agents.size());
  return vector_tensor(flat, torch::kLong).view({k, k ? static_cast<int64_t>(flat.size()) / k : 0});
}

}  // namespace tandem
