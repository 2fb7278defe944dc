#pragma once
// Checkpoints of rl/ppo.h's learner: one libtorch archive holding the format tag, the iteration and the adaptive
// learning rate, one header record (what a policy must match to load the file, and the settings it adopts from
// it), and the learner's state (networks, log-std, observation normaliser, Adam, sampler), then the archive's
// SHA-256 (core/digest.h's trailer). Ppo::save and Ppo::load are the interface; this header is internal to src/rl
// (it includes torch through rl/networks.h).
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "rl/networks.h"
#include "rl/normalizer.h"
#include "rl/ppo.h"

namespace tandem {

/// The header record, written by save_checkpoint and read and checked by read_checkpoint, each in one place;
/// one layout, every key required (the shipped models were re-saved in it). The modes are stored by their names
/// (rl/ppo_config.h's to_string), as in the file.
struct CheckpointHeader {
  // What the loading policy must match (a UserError naming every difference otherwise).
  std::string layout_id;
  int64_t obs_dim = 0, action_dim = 0;
  std::vector<float> action_low, action_high;
  std::vector<AgentSlice> agents;  ///< empty: a centralized actor
  std::vector<int64_t> actor_hidden_dims, critic_hidden_dims;
  std::string activation;
  bool normalize_observations = true;
  // What the loading policy adopts: its log-std means nothing under the other distribution, and the critic's
  // outputs nothing without the value statistics.
  std::string action_distribution = "squashed";
  bool value_normalization = false;
  /// The ValueNormalizer's state (always written and read; adopted under value_normalization only).
  double value_norm_beta = 0.0, value_norm_running_mean = 0.0, value_norm_running_mean_sq = 0.0,
         value_norm_debiasing_term = 0.0;
};

/// The header record of a policy with config `cfg`, spec `spec` and value statistics `value_norm`.
CheckpointHeader checkpoint_header(const PpoConfig& cfg, const PolicySpec& spec, const ValueNormalizer& value_norm);

/// The learner's networks, as a checkpoint stores them: actor.<param>, critic.<param> and log_std.
struct CheckpointNets {
  const Mlp& actor;
  const Mlp& critic;
  const torch::Tensor& log_std;
};

/// Writes the checkpoint: the archive, serialized in memory, and its SHA-256 trailer (core/digest.h), through
/// core/io.h's write_file_atomic (a temporary file, then rename); a failed write is a UserError naming the path.
void save_checkpoint(const std::string& path, const CheckpointHeader& header, int iteration, double learning_rate,
                     const CheckpointNets& nets, const RunningNormalizer& normalizer,
                     const torch::optim::Adam& optimizer, const at::Generator& gen);

/// Everything a checkpoint restores, read and checked, with nothing of the policy changed yet.
struct LoadedCheckpoint {
  int iteration = 0;
  double learning_rate = 0.0;
  ActionDistribution action_distribution = ActionDistribution::kSquashed;
  bool value_normalization = false;
  ValueNormalizer value_norm{0.5};  ///< the stored statistics, or fresh ones (the config's beta) when off
  std::vector<double> obs_mean, obs_var;
  double obs_count = 0.0;
  std::vector<std::pair<torch::Tensor, torch::Tensor>> copies;  ///< (the policy's parameter, its stored value)
  std::unique_ptr<torch::optim::Adam> optimizer;                ///< over `parameters`, with the stored state
  at::Generator gen;
};

/// Reads the checkpoint at `path` for a policy whose header record is `ours`, networks `nets` (their shapes are
/// checked) and parameter list `parameters` (the restored Adam's). A missing, corrupt or incompatible file is a
/// UserError ("checkpoint '<path>' ..."), as is one whose archive does not match its digest ("is corrupted") or one
/// without a digest (written before digests: resave_checkpoint). `value_norm_beta` is the beta of the fresh
/// statistics of a checkpoint without value normalization.
LoadedCheckpoint read_checkpoint(const std::string& path, const CheckpointHeader& ours, const CheckpointNets& nets,
                                 const std::vector<torch::Tensor>& parameters, double value_norm_beta);

/// Writes the checkpoint at `in` to `out` with a payload digest, its archive byte for byte: the upgrade of a file
/// written before digests (which read_checkpoint refuses). A file whose archive is not a checkpoint with a
/// readable header record is a UserError.
void resave_checkpoint(const std::string& in, const std::string& out);

}  // namespace tandem
