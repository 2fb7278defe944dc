#pragma once
// Task sections of the config (paper III-C..G): observation, action, rewards, terminations, curriculum, spawn, the scripted controller, and the locomotion task.
// The struct holds no defaults: configs/paper.yaml does (every key is required), the reader below checks ranges.
#include "rl/ppo_config.h"

namespace tandem {

class YamlMap;

/// Observation (paper III-D) and its noise augmentation.
struct ObservationConfig {
  double H, W;  ///< height-map extent along object x and object y [m]
  double h_res;
  double noise_lin_vel;        ///< std of additive noise on linear velocities [m/s]
  double noise_ang_vel;        ///< [rad/s]
  double noise_yaw;            ///< on relative yaws [rad]
  double noise_height;         ///< per-cell height noise std [m]
  double height_outlier_prob;  ///< chance a cell reads a random height in [0, H_obs]
  double bar_artifact_prob;    ///< chance per step that the bar shows up in the height map
  double bar_artifact_height;  ///< height the bar artefact reads [m]
  /// Motion channel (ours): a second map dz = z(t) - z(t - motion_delay_s), both sampled at the current object
  /// frame's points from world-fixed maps, so static obstacles cancel and a moving box leaves a +/- band.
  bool motion;
  double motion_delay_s;
};

/// Action (paper III-D): six base velocities in the object frame, squashed by a scaled tanh.
struct ActionConfig {
  double v_min, v_max;
};

/// How undesired_contacts counts: bodies above the threshold (Isaac Lab), or the sum of their forces [N].
enum class ContactMode { kCount, kForce };

/// Where d_min of the object is measured: at the object frame's origin (paper), or the nearest point of the
/// bar between the two mounts (ours: the bar hits boxes along its length, not at its centre).
enum class ObjectDistance { kCentre, kBar };

/// Reward terms (paper III-F). Sign convention: positive weights pay, negative weights charge.
struct RewardConfig {
  double w_1, w_2, w_3, w_4, w_5, w_6, w_7, w_8, w_9;  ///< the paper's weights, Table I
  double w_action_rate_sq;                             ///< ours: |a_t-1 - a_t|^2 (0 in the paper's recipe)
  double w_action_l2;                                  ///< ours: |a_t|^2 (0 in the paper's recipe)
  ObjectDistance d_min_obj;
  double alpha;
  double d_s_base, d_s_obj;
  /// Each body's distance penalty exp(-alpha (d_min - d_s)) saturates at this: past contact the contact term
  /// charges instead (ours; the paper's term tops out at exp(alpha d_s) when a box reaches a body's centre).
  double distance_penalty_cap;
  double delta;
  double beta;
  int T_stand;
  double tau;
  double contact_threshold;  ///< |F| above which a body counts as in contact [N]
  ContactMode contact_mode;
  double tracking_min_speed;  ///< below this speed the velocity is normalised by it [m/s]
  bool scale_by_dt;           ///< multiply every term by the high-level step, as Isaac Lab does
};

/// Terminations (paper III-G).
struct TerminationConfig {
  double gamma;
  double T_h;
  double episode_length_s;
};

/// Moving boxes on training paths (ours): from `first_level` on, an episode holds 1..max_boxes boxes with
/// probability `prob`, each timed to cross the path (or come head-on along it) where the system should be
/// when it gets there at `nominal_speed`; their top speed grows linearly from speed[0] at first_level to
/// speed[1] at the last level.
struct MovingBoxCurriculum {
  int first_level;
  double prob;
  int max_boxes;
  double speed[2];            ///< [m/s]
  double size[2];             ///< box side range [m]
  double head_on_prob;        ///< chance a box comes along the path against the system instead of across it
  double head_on_speed_max;   ///< a head-on box moves at most this fast: the height map sees only H/2 ahead [m/s]
  double crossing_angle_deg;  ///< a crossing box's course within +-this of the path normal
  double path_fraction[2];    ///< where on the path (fraction of its length) the box meets it
  double nominal_speed;       ///< the system's expected speed for the meeting time [m/s]
  double start_clearance;     ///< a box starts at least this far from the object's start [m]
  double approach_max;        ///< a box starts at most this far before the meeting point, waiting there [m]
  bool free_courses;          ///< a box's whole course keeps course_clearance from the static boxes (redrawn if not)
  double course_clearance;    ///< free space beside a moving box's footprint along its course [m]
  int course_attempts;        ///< draws per box before it is left out of the episode
};

/// Curriculum rules (paper III-C).
struct CurriculumConfig {
  int init_max_level;  ///< envs start uniformly on levels [0, init_max_level]
  double promote_fraction;
  double demote_fraction;
  MovingBoxCurriculum moving;
};

/// Episode start: the object sits at the path start with a random yaw that keeps the system clear.
struct SpawnConfig {
  double yaw_range_deg;  ///< object yaw drawn from +-this around the first path segment
  int attempts;
  double pos_jitter;      ///< scenario start jitter [m]
  double yaw_jitter_deg;  ///< scenario start jitter [deg]
};

/// The scripted demo controller (not the paper's policy): command following with potential-field avoidance.
struct ScriptedConfig {
  double speed;             ///< object speed toward the waypoint [m/s]
  double k_align;           ///< yaw-rate gain turning the bar along the command [1/s]
  bool align_bar;           ///< turn the bar along the command (what R_a pays for)
  double k_psi;             ///< gain turning each base back to face object +x [1/s]
  double repulsion_gain;    ///< potential-field gain [m^2/s]
  double influence_radius;  ///< cells closer than this to a base or the object repel it [m]
  double obstacle_height;   ///< a height-map cell above this is an obstacle [m]
};

/// Reward weights of the locomotion task (legged_gym names; each term is multiplied by the policy period).
struct LocomotionRewardConfig {
  double tracking_lin_vel, tracking_ang_vel, tracking_sigma;
  double lin_vel_z, ang_vel_xy, orientation, base_height;
  double torques, dof_acc, action_rate, collision, termination;
  /// legged_gym's only_positive_rewards: the step's sum of the other terms is clipped at 0 before the termination
  /// term is added, so that ending an episode early never pays.
  bool only_positive_rewards;
};

/// Training the locomotion policy (`tandem train --task locomotion`): one robot on flat ground with random
/// commands, pushes, a random constant pull at the mount (the bar), observation noise and its own PPO.
struct LocomotionTaskConfig {
  double physics_dt;  ///< [s] (200 Hz)
  double episode_length_s;
  double command_resample_s;
  double command_max[3];     ///< |v_x|, |v_y| [m/s], |w_z| [rad/s] of sampled commands
  double zero_command_prob;  ///< chance a resampled command is zero (standing)
  double push_interval_s;
  double push_velocity;   ///< largest horizontal base velocity kick [m/s]
  double pull_force_max;  ///< largest horizontal pull at the mount, redrawn with each command [N]
  double payload;         ///< mass carried at the mount: the bar's share [kg]
  double friction_range[2];
  double noise_lin_vel, noise_ang_vel, noise_gravity, noise_dof_pos, noise_dof_vel;  ///< observation noise std
  LocomotionRewardConfig rewards;
  PpoConfig ppo;  ///< the task's own learner (actor/critic sizes, noise, rollout)
  int num_envs;
  int max_iterations;
  int save_interval;
};

/// Reads and range-checks the `observation` section; a bad value is a UserError naming file, line and key.
ObservationConfig read_observation(const YamlMap& m);
/// Reads and range-checks the `action` section; a bad value is a UserError naming file, line and key.
ActionConfig read_action(const YamlMap& m);
/// Reads and range-checks the `rewards` section; a bad value is a UserError naming file, line and key.
RewardConfig read_rewards(const YamlMap& m);
/// Reads and range-checks the `terminations` section; a bad value is a UserError naming file, line and key.
TerminationConfig read_terminations(const YamlMap& m);
/// Reads and range-checks the `curriculum` section; a bad value is a UserError naming file, line and key.
CurriculumConfig read_curriculum(const YamlMap& m, int N_C);
/// Reads and range-checks the `spawn` section; a bad value is a UserError naming file, line and key.
SpawnConfig read_spawn(const YamlMap& m);
/// Reads and range-checks the `scripted` section; a bad value is a UserError naming file, line and key.
ScriptedConfig read_scripted(const YamlMap& m);
/// Reads and range-checks the `locomotion_task` section; a bad value is a UserError naming file, line and key.
LocomotionTaskConfig read_locomotion_task(const YamlMap& m, double gait_policy_dt);

}  // namespace tandem
