#pragma once
// ONNX export of tandem's frozen policies (`tandem export --format onnx`, docs/onnx.md): one graph that maps a batch
// of raw observations to exactly the actions tandem's deterministic policy sends, the observation normaliser, its
// clip, the MLP, the scaled tanh and the env's clamp folded in, written as an ONNX ModelProto with Debian's ONNX
// and protobuf libraries (libonnx-dev, libprotobuf-dev). Torch-free: the actors come as core/MlpPolicy (Ppo's
// export_actor / export_agent_actors); the ONNX headers stay inside onnx_export.cpp.
#include <string>
#include <utility>
#include <vector>

#include "core/agent_slice.h"
#include "core/mlp.h"

namespace tandem {

/// The opset and IR version the graphs are written for (ONNX 1.12's checker, ONNX Runtime >= 1.13).
inline constexpr int kOnnxOpset = 17;
inline constexpr int kOnnxIrVersion = 8;
/// The graph's input and output names.
inline constexpr const char* kOnnxInput = "obs";
inline constexpr const char* kOnnxOutput = "actions";

/// What one exported graph computes for a batch of raw observations obs [batch, obs_dim]:
///   centralized (agents empty):   actions = clamp(actors[0](obs))
///   decentralized (one per agent): u_k = actors[k](obs[:, agents[k].obs_indices]), the u_k written to the joint
///                                  action's agents[k].action_indices, then clamp,
/// each actor the MlpPolicy::act of core/mlp.h (y = clip((x - mean) / denom, +-obs_clip), the layers, the scaled
/// tanh) and clamp(a)_j = min(max(a_j, clamp_low_j), clamp_high_j), the env's clamp of the action.
struct OnnxPolicy {
  int obs_dim = 0;
  int action_dim = 0;
  std::vector<MlpPolicy> actors;
  std::vector<AgentSlice> agents;
  std::vector<float> clamp_low, clamp_high;  ///< per joint action
  std::string name;                          ///< the graph's name
  std::string doc;                           ///< the model's doc_string
  /// The model's metadata_props, in order; keys must be unique and non-empty.
  std::vector<std::pair<std::string, std::string>> metadata;
};

/// What keeps `p` from exporting (sizes that do not match, indices out of range or not covering the joint action
/// once, bad clamp bounds, duplicate metadata keys, an inconsistent actor), or "" when nothing does.
std::string onnx_policy_problem(const OnnxPolicy& p);

/// The serialized ModelProto of `p` (IR kOnnxIrVersion, opset kOnnxOpset, input "obs" float [batch, obs_dim] with a
/// dynamic batch, output "actions" float [batch, action_dim]), checked by onnx::checker::check_model and strict
/// shape inference. A policy with a problem is a UserError.
std::string onnx_model_bytes(const OnnxPolicy& p);

/// Writes onnx_model_bytes(p) to `path` with core/io.h's write_file_atomic: an unwritable path is a UserError and
/// leaves no partial file.
void save_onnx_policy(const OnnxPolicy& p, const std::string& path);

/// The metadata of the serialized model `bytes` (metadata_props in order), the input's and output's names and
/// sizes: for tests and `tandem export`'s summary. Bytes that do not parse as a ModelProto are a UserError.
struct OnnxModelSummary {
  std::string input, output;
  long obs_dim = 0, action_dim = 0;  ///< the non-batch dimension of each
  std::string batch_dim;             ///< the symbolic batch dimension's name
  int opset = 0;
  long ir_version = 0;
  std::size_t nodes = 0, initializers = 0;
  std::vector<std::pair<std::string, std::string>> metadata;
};
OnnxModelSummary summarize_onnx_model(const std::string& bytes);

}  // namespace tandem
