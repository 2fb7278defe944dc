#pragma once
// The learner's networks on libtorch: the fully connected MLP that serves as actor and as critic, its
// activations (rl/ppo_config.h's Activation) and its initialisation (PyTorch's default uniform init, an
// orthogonal actor head). Internal to src/rl: this header includes torch, and only src/rl's .cpp files (and
// tests/rl) include it; rl/ppo.h keeps torch out of the rest of the tree.
#include <torch/torch.h>

#include <string>
#include <vector>

#include "core/agent_slice.h"
#include "core/mlp.h"
#include "rl/ppo_config.h"  // Activation

namespace tandem {

/// Orthogonal gain of the actor's output layer: mu(o) ~ 0 at the start.
inline constexpr double kActorHeadGain = 0.01;

/// A fully connected net in -> hidden... -> out with the activation between layers and none after the last.
struct MlpImpl : torch::nn::Module {
  MlpImpl(int in, const std::vector<int>& hidden, int out, Activation activation);

  torch::Tensor forward(torch::Tensor x);
  Activation activation() const { return activation_; }

  std::vector<torch::nn::Linear> layers;

 private:
  torch::Tensor activate(const torch::Tensor& x) const;
  Activation activation_;
};
TORCH_MODULE(Mlp);

/// PyTorch's default nn.Linear init (kaiming_uniform with a = sqrt(5)): weights and bias ~ U(+-1/sqrt(fan_in)),
/// drawn from `gen` so that the nets depend on the seed only.
void init_linear_default(torch::nn::Linear& layer, at::Generator& gen);

/// Orthogonal weights scaled by `gain` (torch.nn.init.orthogonal_), zero bias.
void init_linear_orthogonal(torch::nn::Linear& layer, double gain, at::Generator& gen);

/// Initialises every layer of `net` from `gen`, in order: the default init, or (orthogonal_head) the last layer
/// orthogonal with `head_gain`.
void init_mlp(Mlp& net, double head_gain, bool orthogonal_head, at::Generator& gen);

/// Writes the net's activation and layers (as float weights and biases) into `p`, replacing its layers.
void export_layers(const Mlp& net, MlpPolicy& p);

// Conversions between std::vector and tensors, shared by the learner and its checkpoints.

/// A 1-D tensor that owns a copy of `v`.
template <typename T>
torch::Tensor vector_tensor(const std::vector<T>& v, torch::Dtype dtype) {
  return torch::from_blob(const_cast<T*>(v.data()), {static_cast<int64_t>(v.size())}, dtype).clone();
}

/// The entries of `t` (of element type T), in memory order of its contiguous copy.
template <typename T>
std::vector<T> tensor_vector(const torch::Tensor& t) {
  const torch::Tensor c = t.contiguous();
  return {c.data_ptr<T>(), c.data_ptr<T>() + c.numel()};
}

inline std::vector<int64_t> to_int64(const std::vector<int>& v) { return {v.begin(), v.end()}; }

/// The agents' index lists as a [agents, per-agent size] long tensor (obs_indices or action_indices).
torch::Tensor agents_tensor(const std::vector<AgentSlice>& agents, std::vector<int> AgentSlice::*field);

}  // namespace tandem
