#pragma once
// Train section of the config: the loop around PPO.
// The struct holds no defaults: configs/paper.yaml does (every key is required), the reader below checks ranges.

namespace tandem {

class YamlMap;

/// The training loop around PPO.
struct TrainConfig {
  int max_iterations;            ///< PPO iterations of num_envs x num_steps_per_env transitions
  int save_interval;             ///< checkpoint every this many iterations (and at the end)
  double distributed_timeout_s;  ///< a data-parallel run's limit of the rendezvous and of every collective [s]
};

/// Reads and range-checks the `train` section; a bad value is a UserError naming file, line and key.
TrainConfig read_train(const YamlMap& m);

}  // namespace tandem
