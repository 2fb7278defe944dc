#pragma once
// The teachers of a distillation run (`tandem train --teacher`, `--teacher-moving`): frozen centralized policies
// whose deterministic actions label the student's transitions for ppo.distill_coef's term (DAgger: the student acts,
// the teachers say what they would have done; Ross et al. 2011). Two teachers split the states by what the
// simulator knows: the moving teacher labels every transition whose object lies within
// train.teacher_moving_radius of a moving box, the other teacher the rest (policy distillation of two experts
// into one network, Rusu et al. 2016).
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "config/config.h"
#include "rl/ppo.h"

namespace tandem {

/// One frozen teacher: its actor and the length of the observation prefix it reads.
struct Teacher {
  std::string path;
  std::unique_ptr<Ppo> policy;
  int obs_dim = 0;  ///< the first obs_dim entries of the student's observation (observation_prefixes)
};

/// Loads the centralized carry policy at `path` as a teacher for a student of config `cfg`: it observes the
/// student's observation or one of its prefixes (observation_prefixes: without the goal yaw, d_wp, the motion
/// channel). Its networks must have the student's sizes (cfg.ppo). A file that loads as none is a UserError naming
/// the path and every reason.
Teacher load_teacher(const Config& cfg, const std::string& path);

/// The teachers of a run and the rule that picks one per transition.
class Teachers {
 public:
  /// `teacher` labels every transition, unless `teacher_moving` is non-empty: then that one labels those whose
  /// object lies within cfg.train.teacher_moving_radius of a moving box. `num_envs` fixes the batch.
  Teachers(const Config& cfg, const std::string& teacher, const std::string& teacher_moving, int num_envs);
  /// Writes each env's teacher action (num_envs x action_dim) for the observations `obs` (num_envs x obs_dim of
  /// the student), given each env's distance from its object to the nearest moving box (infinity: none) and its
  /// system's to the nearest obstacle (min of d_min over base1, base2, object), and whether it is labelled
  /// (`labelled`, num_envs): every env, unless cfg.train.teacher_near_obstacles_only leaves those farther than
  /// teacher_obstacle_radius (and no nearer a moving box than teacher_moving_radius) to the rewards.
  /// With cfg.train.teacher_goal_radius > 0, an env whose object lies that near its episode's last waypoint
  /// (`goal_distance`) is never labelled; with teacher_goal_yaw_off, nor one whose goal yaw is asked for
  /// (`goal_yaw_weight`, observation.goal_yaw's a, > 0).
  void label(const float* obs, int obs_dim, const std::vector<double>& moving_box_distance,
             const std::vector<double>& obstacle_distance, const std::vector<double>& goal_distance,
             const std::vector<double>& goal_yaw_weight, float* actions, std::uint8_t* labelled);
  /// Transitions labelled by the moving teacher since the last call, and all labelled (for the log).
  std::pair<long, long> take_counts();

 private:
  std::vector<Teacher> teachers_;  // [0] the default teacher, [1] the moving one (optional)
  double moving_radius_ = 0.0;
  bool near_obstacles_only_ = false;
  double obstacle_radius_ = 0.0;
  double goal_radius_ = 0.0;
  bool goal_yaw_off_ = false;
  int num_envs_ = 0;
  std::vector<int> rows_;
  std::vector<float> in_, out_;
  long moving_labels_ = 0, labels_ = 0;
};

}  // namespace tandem
