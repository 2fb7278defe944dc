#pragma once
// Train section of the config: the loop around PPO.
// Each key is declared once, below (core/config_fields.h); configs/paper.yaml holds every value.
#include <array>
#include <cstddef>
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
  X(number, teacher_moving_radius, Bound::left_open(0.0, 100.0), "train --teacher-moving labels the transitions whose object lies within this distance of a moving box [m]") \
  X(flag, teacher_near_obstacles_only, "train --teacher labels only the transitions within teacher_obstacle_radius of an obstacle; the others learn from the rewards alone") \
  X(number, teacher_obstacle_radius, Bound::left_open(0.0, 100.0), "with teacher_near_obstacles_only: the largest of d_min_base1, d_min_base2, d_min_obj that is still labelled [m]") \
  X(number, teacher_goal_radius, Bound::closed(0.0, 100.0), "train --teacher never labels a transition whose object lies within this of its episode's last waypoint: there the rewards alone teach (0: off) [m]") \
  X(flag, teacher_goal_yaw_off, "train --teacher never labels a transition where observation.goal_yaw asks for a yaw (its a > 0): the teachers never saw it")
// clang-format on

/// log.csv's columns before the reward terms' term_<name> columns, in order (tandem train writes them, tandem plot
/// reads them).
inline constexpr std::array<const char*, 6> kTrainLogHeadColumns = {
    "iteration", "mean_return", "mean_episode_length_s", "success_rate", "mean_level", "episodes"};
/// log.csv's columns after the reward terms, in order. The last kTrainLogLaterColumns came after the first shipped
/// logs (the distillation's), so a reader does not require them.
inline constexpr std::array<const char*, 16> kTrainLogTailColumns = {"value_loss",
                                                                     "surrogate_loss",
                                                                     "entropy",
                                                                     "kl",
                                                                     "learning_rate",
                                                                     "mean_std",
                                                                     "env_steps_per_s",
                                                                     "collect_s",
                                                                     "update_s",
                                                                     "elapsed_s",
                                                                     "eta_s",
                                                                     "peak_rss_mib",
                                                                     "invalid_action_resets",
                                                                     "diverged_resets",
                                                                     "distill_loss",
                                                                     "moving_teacher_share"};
inline constexpr std::size_t kTrainLogLaterColumns = 2;

/// The training loop around PPO.
struct TrainConfig {
  TANDEM_TRAIN_KEYS(TANDEM_CONFIG_MEMBER)
};

/// Reads and range-checks the `train` section; a bad value is a UserError naming file, line and key.
TrainConfig read_train(const YamlMap& m);
/// The `train` keys, for `tandem check --keys`.
std::vector<ConfigKeyDoc> train_keys();

}  // namespace tandem
