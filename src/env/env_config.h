#pragma once
// Task sections of the config (paper III-C..G): observation, action, rewards, terminations, curriculum, spawn, the scripted controller, and the locomotion task.
// Each key is declared once, below (core/config_fields.h); configs/paper.yaml holds every value.
#include <vector>

#include "core/config_fields.h"
#include "rl/ppo_config.h"

namespace tandem {

class YamlMap;

/// The episode lengths a training config accepts (the carrying and the locomotion task) [s].
inline constexpr double kMinEpisodeS = 1.0;
inline constexpr double kMaxEpisodeS = 3600.0;

// clang-format off
/// The keys of `observation`, one line each (core/config_fields.h).
#define TANDEM_OBSERVATION_KEYS(X) \
  X(number, h_res, Bound::closed(0.02, 5.0), "height-map resolution: 14 x 21 points (paper: h_res)") \
  X(choice, relief, ReliefView, kReliefViewNames, "what the height map reads of relief: heights (beside the boxes, relative to the ground under the object), cliffs (the relief's cliffs as obstacles, walkable relief as floor: what the distance field sees) or none (the boxes alone, an ablation)")


/// The keys of `observation.noise` (kept in ObservationConfig as noise_*).
#define TANDEM_OBSERVATION_NOISE_KEYS(X) \
  X(number_at, noise_lin_vel, "lin_vel", Bound::closed(0.0, 5.0), "std of additive noise on linear velocities [m/s]") \
  X(number_at, noise_ang_vel, "ang_vel", Bound::closed(0.0, 5.0), "... on angular velocities [rad/s]") \
  X(number_at, noise_yaw, "yaw", Bound::closed(0.0, 3.14159), "... on relative yaws [rad]") \
  X(number_at, noise_height, "height", Bound::closed(0.0, 5.0), "per-cell height noise std [m]") \
  X(number_at, height_outlier_prob, "height_outlier_prob", Bound::closed(0.0, 1.0), "chance a cell reads a random height in [0, H_obs]") \
  X(number_at, bar_artifact_prob, "bar_artifact_prob", Bound::closed(0.0, 1.0), "chance per step that the bar shows up in the height map") \
  X(number_at, bar_artifact_height, "bar_artifact_height", Bound::closed(0.0, 5.0), "height the bar artefact reads [m]")

/// The keys of `observation.motion`. The motion channel (ours): a second map dz = z(t) - z(t - motion_delay_s),
/// both sampled at the current object frame's points from world-fixed maps, so static obstacles cancel and a
/// moving box leaves a +/- band.
#define TANDEM_OBSERVATION_MOTION_KEYS(X) \
  X(flag_at, motion, "enabled", "observe the motion channel (doubles the height map's entries)") \
  X(number_at, motion_delay_s, "delay_s", Bound::left_open(0.0, 10.0), "dz spans this much time [s]")

/// The keys of `observation.waypoint_distance` (ours): d_wp, the object's distance to its next waypoint, one entry
/// after the maps. The paper's command is a unit direction, so a goal just before a wall and one beyond it look alike.
#define TANDEM_OBSERVATION_WAYPOINT_KEYS(X) \
  X(flag_at, waypoint_distance, "enabled", "observe d_wp, the distance from the object frame to the next waypoint (one entry after the maps)") \
  X(number_at, waypoint_distance_max, "max", Bound::left_open(0.0, 100.0), "d_wp reads min(distance, this) [m]")

/// The keys of `observation.goal_yaw` (ours): the object yaw the next waypoint leaves room for, two entries after d_wp.
/// A waypoint by a wall or in a bay takes the system at a few yaws only; a local map shows the wall but not which
/// yaw the goal needs before the pair is there. Read from the known map (the terrain's distance field).
#define TANDEM_OBSERVATION_GOAL_YAW_KEYS(X) \
  X(flag_at, goal_yaw, "enabled", "observe (a cos 2 dpsi, a sin 2 dpsi), dpsi = psi_fit - psi_obj: the yaw of most clearance at the next waypoint, where few yaws fit there (two entries after d_wp)") \
  X(number_at, goal_yaw_radius, "radius", Bound::closed(0.0, 100.0), "a = 1 with the object within this of the waypoint along the command (d_wp) [m]") \
  X(number_at, goal_yaw_ramp, "ramp", Bound::left_open(0.0, 100.0), "... falling linearly to a = 0 this much farther out [m]") \
  X(number_at, goal_yaw_fit_clearance, "fit_clearance", Bound::closed(0.0, 10.0), "a yaw fits at the waypoint when the system keeps this clearance there [m]") \
  X(number_at, goal_yaw_max_fit_fraction, "max_fit_fraction", Bound::left_open(0.0, 1.0), "the waypoint constrains the yaw when at most this share of the yaws fits (and one does); else a = 0") \
  X(integer_at, goal_yaw_samples, "yaw_samples", Bound::closed(2, 720), "object yaws tried over [0, pi)")

/// The keys of `observation.turn` (ours): the policy sees the task turned by pi with the agents swapped (an exact
/// symmetry of the pair) whenever that puts the command ahead of the object frame's x-axis, not behind it.
#define TANDEM_OBSERVATION_TURN_KEYS(X) \
  X(flag_at, turn, "enabled", "observe and act in the turned frame while the command lies behind the object frame (c_x < 0)") \
  X(number_at, turn_hysteresis, "hysteresis", Bound::closed(0.0, 1.0), "the frame turns once c_x < -this and turns back once c_x > this: a command along the bar keeps the frame it has")
// clang-format on

/// What the height map reads of relief (observation.relief).
enum class ReliefView { kNone, kHeights, kCliffs };
inline constexpr ChoiceNames<ReliefView, 3> kReliefViewNames = {
    {{ReliefView::kNone, "none"}, {ReliefView::kHeights, "heights"}, {ReliefView::kCliffs, "cliffs"}}};

/// Observation (paper III-D) and its noise augmentation.
struct ObservationConfig {
  double H, W;  ///< height-map extent along object x and object y [m]
  TANDEM_OBSERVATION_KEYS(TANDEM_CONFIG_MEMBER)
  TANDEM_OBSERVATION_NOISE_KEYS(TANDEM_CONFIG_MEMBER)
  TANDEM_OBSERVATION_MOTION_KEYS(TANDEM_CONFIG_MEMBER)
  TANDEM_OBSERVATION_WAYPOINT_KEYS(TANDEM_CONFIG_MEMBER)
  TANDEM_OBSERVATION_TURN_KEYS(TANDEM_CONFIG_MEMBER)
  TANDEM_OBSERVATION_GOAL_YAW_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `action`, one line each (core/config_fields.h).
#define TANDEM_ACTION_KEYS(X) \
  X(number, v_min, Bound::closed(-5.0, 5.0), "scaled-tanh lower bound, m/s and rad/s (paper: v_min)") \
  X(number, v_max, Bound::closed(-5.0, 5.0), "scaled-tanh upper bound (paper: v_max)")
// clang-format on

/// Action (paper III-D): six base velocities in the object frame, squashed by a scaled tanh.
struct ActionConfig {
  TANDEM_ACTION_KEYS(TANDEM_CONFIG_MEMBER)
};

/// How undesired_contacts counts: bodies above the threshold (Isaac Lab), or the sum of their forces [N].
enum class ContactMode { kCount, kForce };
inline constexpr ChoiceNames<ContactMode, 2> kContactModeNames = {
    {{ContactMode::kCount, "count"}, {ContactMode::kForce, "force"}}};

/// Where d_min of the object is measured: at the object frame's origin (paper), or the nearest point of the
/// bar between the two mounts (ours: the bar hits boxes along its length, not at its centre).
enum class ObjectDistance { kCentre, kBar };
inline constexpr ChoiceNames<ObjectDistance, 2> kObjectDistanceNames = {
    {{ObjectDistance::kCentre, "centre"}, {ObjectDistance::kBar, "bar"}}};

// clang-format off
/// The keys of `rewards`, one line each (core/config_fields.h).
#define TANDEM_REWARD_KEYS(X) \
  X(number, w_1, Bound::closed(-10000.0, 10000.0), "the paper's weights, Table I") \
  X(number, w_2, Bound::closed(-10000.0, 10000.0), "the paper's weights, Table I") \
  X(number, w_3, Bound::closed(-10000.0, 10000.0), "the paper's weights, Table I") \
  X(number, w_4, Bound::closed(-10000.0, 10000.0), "the paper's weights, Table I") \
  X(number, w_5, Bound::closed(-10000.0, 10000.0), "the paper's weights, Table I") \
  X(number, w_6, Bound::closed(-10000.0, 10000.0), "the paper's weights, Table I") \
  X(number, w_7, Bound::closed(-10000.0, 10000.0), "the paper's weights, Table I") \
  X(number, w_8, Bound::closed(-10000.0, 10000.0), "the paper's weights, Table I") \
  X(number, w_9, Bound::closed(-10000.0, 10000.0), "the paper's weights, Table I") \
  X(number, w_action_rate_sq, Bound::closed(-10000.0, 10000.0), "ours: |a_t-1 - a_t|^2 (0 in the paper's recipe)") \
  X(number, w_action_l2, Bound::closed(-10000.0, 10000.0), "ours: |a_t|^2 (0 in the paper's recipe)") \
  X(number, w_walk, Bound::closed(-10000.0, 10000.0), "ours: the bases' mean speed above the object's [m/s] (0 in the paper's recipe)") \
  X(number, w_relief_sideways, Bound::closed(-10000.0, 10000.0), "ours: each base's squared sideways speed where the ground under it is not level [m^2/s^2] (0 in the paper's recipe)") \
  X(number, w_goal, Bound::closed(-10000.0, 10000.0), "ours: paid once, on the step that reaches the last waypoint (0 in the paper's recipe)") \
  X(number, w_abreast, Bound::closed(-10000.0, 10000.0), "ours: the bar's squared angle off across the command, near the goal [rad^2] (0 in the paper's recipe)") \
  X(number, abreast_goal_radius, Bound::closed(0.0, 100.0), "w_abreast charges with the object this near its last waypoint [m]") \
  X(number, w_goal_yaw, Bound::closed(-10000.0, 10000.0), "ours: a (1 - cos 2 dpsi) / 2, the bar off the yaw the next waypoint leaves room for (observation.goal_yaw's a and dpsi; 0 in the paper's recipe)") \
  X(number, goal_yaw_safety_shrink, Bound::closed(0.0, 10.0), "ours: w_3's d_s_base is lowered by observation.goal_yaw's a times this, near a waypoint that admits few yaws and so lies near obstacles [m] (0 in the paper's recipe)") \
  X(number, relief_level_tol, Bound::left_open(0.0, 5.0), "ground is not level under a base when its height within relief_probe of the base's centre spans more than this [m]") \
  X(number, relief_probe, Bound::left_open(0.0, 5.0), "the ground is sampled this far ahead, behind and to each side of a base's centre [m]") \
  X(number, alpha, Bound::closed(0.0, 1000.0), "distance penalty decay (paper: alpha)") \
  X(number, d_s_base, Bound::closed(0.0, 10.0), "safety radius of each base (paper: d_s_base_i)") \
  X(number, d_s_obj, Bound::closed(0.0, 10.0), "safety radius of the object frame (paper: d_s_obj)") \
  X(number, distance_penalty_cap, Bound::left_open(0.0, 1e12), "each body's distance penalty saturates here (ours; the paper's term never exceeds exp(alpha d_s) = 403)") \
  X(number, delta, Bound::left_open(0.0, 100.0), "distance threshold (paper: delta)") \
  X(number, beta, Bound::closed(0.0, 1000.0), "stand-in-place decay (paper: beta)") \
  X(integer, T_stand, Bound::closed(1, 10000), "history length of stand-in-place, in high-level steps (paper: T_stand)") \
  X(number, tau, Bound::left_open(0.0, 10.0), "stand-in-place displacement threshold (paper: tau)") \
  X(number, contact_threshold, Bound::closed(0.0, 100000.0), "|F| above which a body counts as in contact [N]") \
  X(number, tracking_min_speed, Bound::left_open(0.0, 5.0), "below this speed the velocity is normalised by it [m/s]") \
  X(flag, scale_by_dt, "multiply every term by the high-level step, as Isaac Lab does") \
  X(choice, d_min_obj, ObjectDistance, kObjectDistanceNames, "centre: d_min of the object at its frame's origin (paper); bar: along the bar (ours)") \
  X(choice, contact_mode, ContactMode, kContactModeNames, "count: bodies above contact_threshold (Isaac Lab); force: the sum of their forces [N]")
// clang-format on

/// Reward terms (paper III-F). Sign convention: positive weights pay, negative weights charge.
struct RewardConfig {
  TANDEM_REWARD_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `terminations`, one line each (core/config_fields.h).
#define TANDEM_TERMINATION_KEYS(X) \
  X(number, gamma, Bound::left_open(0.0, 3.14159265358979), "base tilt limit (paper: gamma); never fires on the planar reduced-order model") \
  X(number, T_h, Bound::closed(0.0, 10.0), "base height limit (paper: T_h); never fires on the planar reduced-order model") \
  X(number, episode_length_s, Bound::closed(kMinEpisodeS, kMaxEpisodeS), "training episode length [s] (ours; scenarios set their own duration)")
// clang-format on

/// Terminations (paper III-G).
struct TerminationConfig {
  TANDEM_TERMINATION_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `curriculum.moving_boxes`, one line each (core/config_fields.h).
#define TANDEM_MOVING_BOX_CURRICULUM_KEYS(X) \
  X(integer, first_level, Bound::closed(0, kMaxLevels), "levels below have none") \
  X(number, prob, Bound::closed(0.0, 1.0), "chance an episode from first_level on holds moving boxes") \
  X(integer, max_boxes, Bound::closed(1, 8), "1..this per such episode (each takes a box slot: below sim.box_slots)") \
  X(range, speed, Bound::closed(0.0, 2.0), "[m/s]") \
  X(range, size, Bound::closed(0.2, 5.0), "box side range [m]") \
  X(number, head_on_prob, Bound::closed(0.0, 1.0), "chance a box comes along the path against the system instead of across it") \
  X(number, head_on_speed_max, Bound::closed(0.0, 2.0), "a head-on box moves at most this fast: the height map sees only H/2 ahead [m/s]") \
  X(number, crossing_angle_deg, Bound::closed(0.0, 80.0), "a crossing box's course within +-this of the path normal") \
  X(range, path_fraction, Bound::closed(0.0, 1.0), "where on the path (fraction of its length) the box meets it") \
  X(number, nominal_speed, Bound::left_open(0.0, 2.0), "the system's expected speed for the meeting time [m/s]") \
  X(number, start_clearance, Bound::closed(0.0, 20.0), "a box starts at least this far from the object's start [m]") \
  X(number, approach_max, Bound::left_open(0.0, 1000.0), "a box starts at most this far before the meeting point, waiting there [m]") \
  X(flag, free_courses, "a box's whole course keeps course_clearance from the static boxes (redrawn if not)") \
  X(number, course_clearance, Bound::closed(0.0, 10.0), "free space beside a moving box's footprint along its course [m]") \
  X(integer, course_attempts, Bound::closed(1, 1000), "draws per box before it is left out of the episode")
// clang-format on

/// Moving boxes on training paths (ours): from `first_level` on, an episode holds 1..max_boxes boxes with
/// probability `prob`, each timed to cross the path (or come head-on along it) where the system should be
/// when it gets there at `nominal_speed`; their top speed grows linearly from speed[0] at first_level to
/// speed[1] at the last level.
struct MovingBoxCurriculum {
  TANDEM_MOVING_BOX_CURRICULUM_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `curriculum`, one line each (core/config_fields.h).
#define TANDEM_CURRICULUM_KEYS(X) \
  X(integer, init_max_level, Bound::closed(0, N_C - 1), "envs start uniformly on levels [0, init_max_level]") \
  X(number, promote_fraction, Bound::closed(0.0, 1.0), "more than half the path covered: one level up (paper)") \
  X(number, demote_fraction, Bound::closed(0.0, 1.0), "less than a quarter covered: one level down (paper)")
// clang-format on

/// Curriculum rules (paper III-C).
struct CurriculumConfig {
  TANDEM_CURRICULUM_KEYS(TANDEM_CONFIG_MEMBER)
  MovingBoxCurriculum moving;
};

// clang-format off
/// The keys of `spawn`, one line each (core/config_fields.h).
#define TANDEM_SPAWN_KEYS(X) \
  X(number, yaw_range_deg, Bound::closed(0.0, 180.0), "object yaw drawn from +-this around the first path segment") \
  X(integer, attempts, Bound::closed(1, 10000), "spawn yaws tried before taking the one with the most clearance") \
  X(number, pos_jitter, Bound::closed(0.0, 5.0), "scenario start jitter [m]") \
  X(number, yaw_jitter_deg, Bound::closed(0.0, 180.0), "scenario start jitter [deg]")
// clang-format on

/// Episode start: the object sits at the path start with a random yaw that keeps the system clear.
struct SpawnConfig {
  TANDEM_SPAWN_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `scripted`, one line each (core/config_fields.h).
#define TANDEM_SCRIPTED_KEYS(X) \
  X(number, speed, Bound::left_open(0.0, 5.0), "object speed toward the waypoint [m/s]") \
  X(number, k_align, Bound::closed(0.0, 100.0), "yaw-rate gain turning the bar along the command [1/s]") \
  X(flag, align_bar, "turn the bar along the command (what R_a pays for)") \
  X(number, k_psi, Bound::closed(0.0, 100.0), "gain turning each base back to face object +x [1/s]") \
  X(number, repulsion_gain, Bound::closed(0.0, 100.0), "potential-field gain [m^2/s]") \
  X(number, influence_radius, Bound::left_open(0.0, 20.0), "cells closer than this to a base or the object repel it [m]") \
  X(number, obstacle_height, Bound::left_open(0.0, 5.0), "a height-map cell above this is an obstacle [m]")
// clang-format on

/// The scripted demo controller (not the paper's policy): command following with potential-field avoidance.
struct ScriptedConfig {
  TANDEM_SCRIPTED_KEYS(TANDEM_CONFIG_MEMBER)
};

// clang-format off
/// The keys of `locomotion_task.rewards`, one line each (core/config_fields.h).
#define TANDEM_LOCOMOTION_REWARD_KEYS(X) \
  X(number, tracking_lin_vel, Bound::closed(-10000.0, 10000.0), "exp(-|v_cmd - v|^2 / 0.25) (legged_gym)") \
  X(number, tracking_ang_vel, Bound::closed(-10000.0, 10000.0), "exp(-(w_cmd - w)^2 / 0.25) (legged_gym)") \
  X(number, tracking_sigma, Bound::left_open(0.0, 100.0), "exp(-error^2 / sigma)") \
  X(number, lin_vel_z, Bound::closed(-10000.0, 10000.0), "(legged_gym: -2; at that scale the penalties out-weighed tracking and the clip at 0 hid it)") \
  X(number, ang_vel_xy, Bound::closed(-10000.0, 10000.0), "-|w_xy|^2 of the base") \
  X(number, orientation, Bound::closed(-10000.0, 10000.0), "|projected gravity_xy|^2") \
  X(number, base_height, Bound::closed(-10000.0, 10000.0), "(h - system.base_height)^2") \
  X(number, torques, Bound::closed(-10000.0, 10000.0), "our stiff PD (kp 250) makes larger torques than legged_gym's ANYmal") \
  X(number, dof_acc, Bound::closed(-10000.0, 10000.0), "-|joint acceleration|^2") \
  X(number, action_rate, Bound::closed(-10000.0, 10000.0), "-|a_t - a_t-1|^2") \
  X(number, collision, Bound::closed(-10000.0, 10000.0), "torso, thigh or shank touching the ground") \
  X(number, termination, Bound::closed(-10000.0, 10000.0), "tilt (terminations.gamma) or height (terminations.T_h) or torso contact") \
  X(flag, only_positive_rewards, "the other terms' step sum is clipped at 0 (legged_gym): dying early never pays")
// clang-format on

/// Reward weights of the locomotion task (legged_gym names; each term is multiplied by the policy period).
struct LocomotionRewardConfig {
  TANDEM_LOCOMOTION_REWARD_KEYS(TANDEM_CONFIG_MEMBER)
  /// legged_gym's only_positive_rewards: the step's sum of the other terms is clipped at 0 before the termination
  /// term is added, so that ending an episode early never pays.
};

// clang-format off
/// The keys of `locomotion_task`, one line each (core/config_fields.h).
#define TANDEM_LOCOMOTION_TASK_KEYS(X) \
  X(number, physics_dt, Bound::closed(0.0005, 0.02), "[s] (200 Hz)") \
  X(number, episode_length_s, Bound::closed(kMinEpisodeS, kMaxEpisodeS), "episode length [s]") \
  X(number, command_resample_s, Bound::left_open(0.0, 3600.0), "a new random command this often [s] (the high level changes commands at 20 Hz)") \
  X(array, command_max, 3, Bound::closed(0.0, 5.0), "|v_x|, |v_y| [m/s], |w_z| [rad/s] of sampled commands") \
  X(number, zero_command_prob, Bound::closed(0.0, 1.0), "chance a resampled command is zero (standing)") \
  X(number, push_interval_s, Bound::left_open(0.0, 3600.0), "a random base velocity kick this often") \
  X(number, push_velocity, Bound::closed(0.0, 5.0), "largest horizontal base velocity kick [m/s]") \
  X(number, pull_force_max, Bound::closed(0.0, 10000.0), "largest horizontal pull at the mount, redrawn with each command [N]") \
  X(number, payload, Bound::closed(0.0, 100.0), "mass carried at the mount: the bar's share [kg]") \
  X(array, friction_range, 2, Bound::closed(0.01, 10.0), "foot friction drawn per episode") \
  X(integer, num_envs, Bound::closed(1, 65536), "parallel envs of the locomotion task") \
  X(integer, max_iterations, Bound::closed(1, 1000000), "PPO iterations of the locomotion task") \
  X(integer, save_interval, Bound::closed(1, 1000000), "checkpoint every this many iterations")

/// The keys of `locomotion_task.noise`: observation noise std (kept in LocomotionTaskConfig as noise_*).
#define TANDEM_LOCOMOTION_TASK_NOISE_KEYS(X) \
  X(number_at, noise_lin_vel, "lin_vel", Bound::closed(0.0, 5.0), "base linear velocity [m/s]") \
  X(number_at, noise_ang_vel, "ang_vel", Bound::closed(0.0, 10.0), "base angular velocity [rad/s]") \
  X(number_at, noise_gravity, "gravity", Bound::closed(0.0, 1.0), "projected gravity") \
  X(number_at, noise_dof_pos, "dof_pos", Bound::closed(0.0, 1.0), "joint positions [rad]") \
  X(number_at, noise_dof_vel, "dof_vel", Bound::closed(0.0, 50.0), "joint velocities [rad/s]") \
  X(number_at, noise_height_scan, "height_scan", Bound::closed(0.0, 1.0), "each reading of quadruped.height_scan [m]")

/// The keys of `locomotion_task.relief`: the terrain curriculum of relief tiles (terrain/relief.h), after legged_gym's.
#define TANDEM_LOCOMOTION_RELIEF_KEYS(X) \
  X(flag, enabled, "train on relief tiles, not on flat ground alone (the paper's recipe: false)") \
  X(integer, levels, Bound::closed(2, 1000), "difficulty levels; level l sets each ranged value at l / (levels - 1) between its ends") \
  X(integer, init_level_max, Bound::closed(0, 1000), "an env starts at a level drawn uniformly in [0, this]") \
  X(number, tile_size, Bound::closed(4.0, 50.0), "side of the square tile an episode runs on; nearing its edge ends the episode as a time-out [m]") \
  X(range, slope_deg, Bound::closed(0.0, 40.0), "slope tiles (a bowl): slope at the first and the last level [deg]") \
  X(range, stair_rise, Bound::closed(0.0, 0.3), "stairs tiles: step height at the first and the last level [m]") \
  X(range, stair_run, Bound::closed(0.15, 1.0), "stairs tiles: tread depth, drawn per tile [m]") \
  X(integer, stair_steps, Bound::closed(1, 20), "stairs tiles: treads from the centre outward") \
  X(range, rough_height, Bound::closed(0.0, 0.3), "rough tiles: highest block at the first and the last level [m]") \
  X(integer, rough_blocks, Bound::closed(1, 200), "rough tiles: flat blocks scattered on the tile") \
  X(number, rough_block_size, Bound::closed(0.2, 4.0), "rough tiles: largest block side [m]") \
  X(array, type_weights, 5, Bound::closed(0.0, 1000.0), "relative chance of a flat, rough, slope, stairs-up and stairs-down tile") \
  X(number, promote_tracking, Bound::closed(0.0, 1.0), "an episode without a fall whose mean raw tracking_lin_vel term reaches this moves its env a level up") \
  X(number, demote_tracking, Bound::closed(0.0, 1.0), "a fall, or a mean below this, moves it a level down") \
  X(number, heading_command_prob, Bound::closed(0.0, 1.0), "chance an episode walks one world heading out across its tile (legged_gym's heading commands), not random commands") \
  X(range, heading_speed, Bound::closed(0.0, 2.0), "a heading episode's forward speed, drawn per episode [m/s]") \
  X(number, heading_gain, Bound::closed(0.0, 20.0), "its yaw-rate command: this x the heading error, clipped at command_max's w_z [1/s]") \
  X(number, heading_demote_fraction, Bound::closed(0.0, 1.0), "a heading episode that reaches its tile's edge moves up a level; one that falls, or walks out less than this share of its commanded distance, moves down")
// clang-format on

/// The relief curriculum of the locomotion task (`locomotion_task.relief`).
struct LocomotionReliefConfig {
  TANDEM_LOCOMOTION_RELIEF_KEYS(TANDEM_CONFIG_MEMBER)
};

/// Training the locomotion policy (`tandem train --task locomotion`): one robot on flat ground with random
/// commands, pushes, a random constant pull at the mount (the bar), observation noise and its own PPO.
struct LocomotionTaskConfig {
  TANDEM_LOCOMOTION_TASK_KEYS(TANDEM_CONFIG_MEMBER)
  TANDEM_LOCOMOTION_TASK_NOISE_KEYS(TANDEM_CONFIG_MEMBER)
  LocomotionRewardConfig rewards;
  LocomotionReliefConfig relief;
  PpoConfig ppo;  ///< the task's own learner (actor/critic sizes, noise, rollout)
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
/// The keys of each task section (a nested map's before its own, `noise.lin_vel`), for `tandem check --keys`.
std::vector<ConfigKeyDoc> observation_keys();
std::vector<ConfigKeyDoc> action_keys();
std::vector<ConfigKeyDoc> reward_keys();
std::vector<ConfigKeyDoc> termination_keys();
std::vector<ConfigKeyDoc> curriculum_keys();
std::vector<ConfigKeyDoc> spawn_keys();
std::vector<ConfigKeyDoc> scripted_keys();
std::vector<ConfigKeyDoc> locomotion_task_keys();

}  // namespace tandem
