#include "train/teachers.h"

#include <fmt/format.h>

#include <algorithm>

#include "core/error.h"
#include "env/observation.h"
#include "train/trainer.h"

namespace tandem {

Teacher load_teacher(const Config& cfg, const std::string& path) {
  // The student's own observation first, then its prefixes (observation_prefixes).
  std::vector<Config> layouts = {cfg};
  for (Config& c : observation_prefixes(cfg)) layouts.push_back(std::move(c));
  std::string reasons;
  if (auto p = load_as_first_layout(layouts, "ppo", path, reasons))
    return {path, std::move(p->policy), p->spec.obs_dim};
  throw UserError(fmt::format("teacher '{}' is no centralized carry policy of this observation:{}", path, reasons));
}

Teachers::Teachers(const Config& cfg, const std::string& teacher, const std::string& teacher_moving, int num_envs)
    : moving_radius_(cfg.train.teacher_moving_radius),
      near_obstacles_only_(cfg.train.teacher_near_obstacles_only),
      obstacle_radius_(cfg.train.teacher_obstacle_radius),
      goal_radius_(cfg.train.teacher_goal_radius),
      goal_yaw_off_(cfg.train.teacher_goal_yaw_off),
      num_envs_(num_envs) {
  teachers_.push_back(load_teacher(cfg, teacher));
  if (!teacher_moving.empty()) teachers_.push_back(load_teacher(cfg, teacher_moving));
  rows_.reserve(num_envs);
}

void Teachers::label(const float* obs, int obs_dim, const std::vector<double>& moving_box_distance,
                     const std::vector<double>& obstacle_distance, const std::vector<double>& goal_distance,
                     const std::vector<double>& goal_yaw_weight, float* actions, std::uint8_t* labelled) {
  TANDEM_CHECK(static_cast<int>(moving_box_distance.size()) == num_envs_, "one moving-box distance per env");
  TANDEM_CHECK(static_cast<int>(obstacle_distance.size()) == num_envs_, "one obstacle distance per env");
  TANDEM_CHECK(static_cast<int>(goal_distance.size()) == num_envs_, "one goal distance per env");
  TANDEM_CHECK(static_cast<int>(goal_yaw_weight.size()) == num_envs_, "one goal-yaw weight per env");
  const int a = ObsLayout::kActionDim;
  for (int i = 0; i < num_envs_; ++i)
    labelled[i] = (!near_obstacles_only_ || obstacle_distance[i] <= obstacle_radius_ ||
                   moving_box_distance[i] <= moving_radius_) &&
                  !(goal_radius_ > 0.0 && goal_distance[i] <= goal_radius_) &&
                  !(goal_yaw_off_ && goal_yaw_weight[i] > 0.0);
  for (std::size_t k = 0; k < teachers_.size(); ++k) {
    Teacher& t = teachers_[k];
    TANDEM_CHECK(t.obs_dim <= obs_dim, "a teacher reads a prefix of the student's observation");
    rows_.clear();
    for (int i = 0; i < num_envs_; ++i) {
      const bool moving = teachers_.size() > 1 && moving_box_distance[i] <= moving_radius_;
      if (labelled[i] && moving == (k == 1)) rows_.push_back(i);
    }
    if (rows_.empty()) continue;
    const int n = static_cast<int>(rows_.size());
    in_.resize(static_cast<std::size_t>(n) * t.obs_dim);
    out_.resize(static_cast<std::size_t>(n) * a);
    for (int r = 0; r < n; ++r)
      std::copy_n(obs + static_cast<std::size_t>(rows_[r]) * obs_dim, t.obs_dim,
                  in_.begin() + static_cast<std::ptrdiff_t>(r) * t.obs_dim);
    t.policy->act_deterministic(in_.data(), out_.data(), n);
    for (int r = 0; r < n; ++r)
      std::copy_n(out_.begin() + static_cast<std::ptrdiff_t>(r) * a, a,
                  actions + static_cast<std::size_t>(rows_[r]) * a);
    if (k == 1) moving_labels_ += n;
    labels_ += n;
  }
}

std::pair<long, long> Teachers::take_counts() {
  const std::pair<long, long> c = {moving_labels_, labels_};
  moving_labels_ = labels_ = 0;
  return c;
}

}  // namespace tandem
