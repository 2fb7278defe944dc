#pragma once
// The locomotion task (`tandem train --task locomotion`): one full-body robot on flat ground, or with
// locomotion_task.relief on a relief tile of its env's curriculum level (legged_gym's terrain curriculum: flat,
// rough, slope, stairs up, stairs down), with random planar commands in its base frame (or, with
// relief.heading_command_prob, one world heading out across the tile, as legged_gym commands), pushes, a random constant
// pull at the mount (the bar's), a payload, random foot friction and observation noise. The policy acts at gait.policy_dt through the GaitController (TG + PD);
// rewards are legged_gym's named terms, each weighted in `locomotion_task.rewards` and multiplied by the policy
// period, with per-term episode sums in the log.
#include <mujoco/mujoco.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "config/config.h"
#include "env/vec_env.h"
#include "sim/quadruped.h"
#include "terrain/relief.h"

namespace tandem {

/// Names of the locomotion reward terms, in the order of every per-term array.
const std::vector<std::string>& locomotion_term_names();
/// Their weights from the config, in the same order.
std::vector<double> locomotion_term_weights(const LocomotionRewardConfig& cfg);

/// A finished locomotion episode.
struct LocomotionEpisode {
  double episode_return = 0.0;
  double length_s = 0.0;
  bool fell = false;              ///< ended by tilt, height or torso contact (not by time)
  std::vector<double> term_sums;  ///< weighted, per term
  int level = 0;                  ///< relief curriculum level it ran at (0 on flat ground)
  ReliefTileType tile = ReliefTileType::kFlat;
  double mean_tracking = 0.0;  ///< mean raw tracking_lin_vel term over its steps
  bool heading = false;        ///< walked one world heading (relief.heading_command_prob), not random commands
  double heading_speed = 0.0;  ///< its commanded speed [m/s]
  double distance_out = 0.0;   ///< the base's final distance from the tile's centre [m]
};

/// The relief curriculum's next level after episode `e` (legged_gym's game): up on success, down on failure, and
/// past the last level anywhere (drawn from `rng`). A heading episode succeeds by reaching its tile's edge and fails by
/// a fall or by walking out less than heading_demote_fraction of its commanded way; any other by its mean tracking.
int relief_next_level(const LocomotionReliefConfig& r, const LocomotionEpisode& e, std::mt19937& rng);

/// A relief tile a benchmark holds instead of the curriculum's draws.
struct FixedReliefTile {
  ReliefTileType type = ReliefTileType::kFlat;
  ReliefTileParams params;
};

/// The relief mocap slots the locomotion task's world needs: the most slabs any tile of `r` holds (0 when off).
int locomotion_relief_slots(const LocomotionReliefConfig& r);
/// The locomotion task's MuJoCo prototype for `cfg`: one robot with its payload and the relief slots its curriculum
/// needs, compiled once and shared by every env of a batch.
std::shared_ptr<const mjModel> locomotion_task_model(const Config& cfg);
/// The tile parameters of curriculum `level` (each ranged value at level / (levels - 1); the tread depth drawn).
ReliefTileParams relief_tile_params(const LocomotionReliefConfig& r, int level, std::mt19937& rng);

/// One robot, its controller and its episode.
class LocomotionEnv {
 public:
  /// `prototype` is compile_mjcf_model(locomotion_task_mjcf(...)) shared by all envs; rng seeded seed + env_id.
  LocomotionEnv(const Config& cfg, std::shared_ptr<const mjModel> prototype, int env_id, std::uint64_t seed);
  ~LocomotionEnv();
  LocomotionEnv(const LocomotionEnv&) = delete;
  LocomotionEnv& operator=(const LocomotionEnv&) = delete;

  void reset(float* obs);
  /// One policy step with `action` (kActionDim values); a finished episode is logged and reset.
  StepResult step(const float* action, float* obs);

  /// Holds this command instead of random ones (benchmarks); std::nullopt goes back to random commands.
  void set_fixed_command(std::optional<Twist2> cmd);
  /// Off: no pushes and no pull (benchmarks measure tracking without disturbances).
  void set_disturbances(bool on) { disturbances_ = on; }
  /// Off: a finished episode stays finished until reset() (benchmarks count falls themselves).
  void set_auto_reset(bool on) { auto_reset_ = on; }
  /// Holds this relief tile from the next episode on, whatever the curriculum (benchmarks); nullopt: the curriculum.
  void set_fixed_tile(std::optional<FixedReliefTile> tile) { fixed_tile_ = std::move(tile); }
  /// The relief curriculum level of this env, and setting it (a resumed run's levels).
  int level() const { return level_; }
  void set_level(int level);
  /// The slabs of the episode's tile (empty on flat ground).
  const std::vector<Slab>& relief() const { return slabs_; }
  /// The ground's height under the robot: the mean of the relief's height below its four hips [m].
  double ground_height() const;
  std::optional<LocomotionEpisode> take_finished_episode();
  RobotState robot_state() const { return read_robot_state(m_, d_, robot_); }
  const GaitController& controller() const { return gait_; }
  double episode_time() const { return steps_ * policy_dt_; }
  int diverged_resets() const { return diverged_resets_; }
  /// Contacts of the robot's torso, thighs or shanks (anything but a foot) at the last physics step of the last
  /// step(): the collision term's count.
  int last_collisions() const { return last_collisions_; }
  /// LocomotionLayout::obs_dim of the config's quadruped.height_scan.
  int obs_dim() const { return LocomotionLayout::obs_dim(cfg_.quadruped.height_scan); }
  const mjModel* model() const { return m_; }
  const mjData* data() const { return d_; }

 private:
  void start_episode();
  void sample_command();
  void observe(float* obs);
  void finish(bool fell, float* obs, StepResult& r);
  void place_tile();
  /// A heading episode's command for the base's present yaw: heading_speed along the heading, turning to face it.
  void update_heading_command(const RobotState& s);

  Config cfg_;
  std::shared_ptr<const mjModel> prototype_;
  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  RobotIndex robot_;
  int mount_site_ = -1;
  GaitController gait_;
  std::mt19937 rng_;
  int decimation_ = 4;
  double policy_dt_ = 0.02;
  std::vector<double> weights_, term_sums_;
  bool disturbances_ = true, auto_reset_ = true;
  std::optional<Twist2> fixed_command_;
  std::optional<FixedReliefTile> fixed_tile_;
  std::vector<int> slot_geom_, slot_mocap_;  // relief slots
  std::vector<char> env_geom_;               // per geom: the floor or a relief slot
  std::vector<Slab> slabs_;
  int level_ = 0;
  ReliefTileType tile_ = ReliefTileType::kFlat;
  double tracking_sum_ = 0.0;                   // raw tracking_lin_vel terms of this episode
  bool heading_mode_ = false;                   // this episode walks one world heading out across its tile
  double heading_ = 0.0, heading_speed_ = 0.0;  // its heading in the world [rad] and speed [m/s]

  int steps_ = 0;
  double next_command_s_ = 0.0, next_push_s_ = 0.0;
  Eigen::Vector3d pull_ = Eigen::Vector3d::Zero();
  std::array<float, LocomotionLayout::kActionDim> last_action_{};
  std::array<double, kNumJoints> last_qd_{};
  double return_ = 0.0;
  std::optional<LocomotionEpisode> finished_;
  int diverged_resets_ = 0;
  int last_collisions_ = 0;
};

/// N locomotion envs stepped by a worker pool, with flat buffers for the learner.
class LocomotionVecEnv : public BatchedEnv<LocomotionEnv, LocomotionEpisode> {
 public:
  LocomotionVecEnv(const Config& cfg, int num_envs, int num_threads);
  static constexpr int action_dim() { return LocomotionLayout::kActionDim; }
};

}  // namespace tandem
