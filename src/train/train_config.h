#pragma once
// Train section of the config: the loop around PPO.
// Each key is declared once, below (core/config_fields.h); configs/paper.yaml holds every value.
#include <vector>

#include "core/config_fields.h"

namespace tandem {

class YamlMap;

// clang-format off
/// The keys of the `train` section, one line each (core/config_fields.h).
#define TANDEM_TRAIN_KEYS(X)                                                                                     \
  X(integer, max_iterations, Bound::closed(1, 1000000), "PPO iterations of num_envs x num_steps_per_env transitions") \
  X(integer, save_interval, Bound::closed(1, 1000000), "checkpoint every this many iterations (and at the end)") \
  X(number, distributed_timeout_s, Bound::left_open(0.0, 3600.0), "a data-parallel run's limit of the rendezvous and of every collective [s]") \
  X(number, teacher_moving_radius, Bound::left_open(0.0, 100.0), "train --teacher-moving labels the transitions whose object lies within this distance of a moving box [m]")
// clang-format on

/// The training loop around PPO.
struct TrainConfig {
  TANDEM_TRAIN_KEYS(TANDEM_CONFIG_MEMBER)
};

/// Reads and range-checks the `train` section; a bad value is a UserError naming file, line and key.
TrainConfig read_train(const YamlMap& m);
/// The `train` keys, for `tandem check --keys`.
std::vector<ConfigKeyDoc> train_keys();

}  // namespace tandem
