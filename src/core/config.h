#pragma once
// Typed configuration: the paper's appendix table under the paper's names, plus what the paper leaves out.
// Loaded strictly from YAML (configs/paper.yaml); see that file for the meaning and unit of every value.
#include <cstdint>
#include <string>
#include <vector>

namespace tandem {

/// The carried system: bar length L and the robots' planar footprint and masses.
struct SystemConfig {
  double L = 2.0;              ///< bar length between the two spherical joints [m]
  double bar_radius = 0.03;    ///< bar capsule radius [m]
  double bar_mass = 3.0;       ///< [kg]
  double bar_height = 0.85;    ///< height of the bar axis above ground [m]
  double base_length = 0.9;    ///< robot footprint along base x [m]
  double base_width = 0.5;     ///< robot footprint along base y [m]
  double base_height = 0.5;    ///< height of the base centre above ground [m]
  double base_thickness = 0.3; ///< vertical size of the base collision box [m]
  double base_mass = 45.0;     ///< [kg]
};

/// Passage sub-terrains (ours): from `first_level` on, each sub-terrain holds a gate of two facing boxes on a
/// line of random orientation, its gap narrowing linearly from gap_max to gap_min over the levels, and
/// `lanes_per_gate` paths through it (start `approach` before the gap, end `exit` past it, sometimes a turn
/// after); the paper's random boxes fill the rest to the level's occupancy, kept `lane_clearance` off the lanes.
struct PassageConfig {
  int first_level = 5;
  double gap_max = 3.5, gap_min = 1.9;           ///< gap between the gate's facing boxes [m]
  double wall_length[2] = {1.0, 3.0};            ///< side of a gate box along the gate line [m]
  double approach[2] = {2.0, 4.0};               ///< start distance before the gap [m]
  double exit[2] = {2.0, 4.0};                   ///< end distance past the gap, and the turn's leg [m]
  double approach_angle_deg = 20.0;              ///< lane direction drawn within +-this of the gate normal
  double lateral_offset = 0.5;                   ///< start offset across the lane, +-[m]
  double centre_jitter = 1.0;                    ///< gate centre within +-this of the sub-terrain centre [m]
  double gate_waypoint_prob = 0.5;               ///< chance the gap centre is a waypoint of the lane
  double turn_prob = 0.5;                        ///< chance a lane turns after the gap
  double turn_deg[2] = {30.0, 90.0};             ///< turn angle range (either side) [deg]
  double lane_clearance = 1.5;                   ///< random boxes stay this far from every lane [m]
  int lanes_per_gate = 8;
};

/// Which terrain the curriculum trains on: the paper's random boxes, or those plus passages (PassageConfig).
enum class TerrainLayout { kRandomBoxes, kPassages };

/// Curriculum terrain (paper III-B): N_C levels of box clutter from 0 to D_max.
struct TerrainConfig {
  TerrainLayout layout = TerrainLayout::kRandomBoxes;
  PassageConfig passages;
  int N_C = 50;
  double D_max = 0.1;
  double H_obs = 1.0;
  double s_min = 1.0, s_max = 1.5;
  double sub_terrain_size = 10.0;  ///< side of one square sub-terrain [m]
  int rows = 4;                    ///< sub-terrains per level (independent random draws)
  double border = 3.0;             ///< free margin around the whole terrain [m]
  double grid_resolution = 0.1;    ///< height grid and distance field cell size [m]
};

/// Path commands (paper III-C).
struct PathConfig {
  int n_p = 2000;
  double d_s_wp = 0.75;
  int N_P = 1500;
  double l_min = 5.0, l_max = 12.0;
  double R_wp = 0.5;
  double connect_radius = 2.5;  ///< free points closer than this are graph neighbours [m]
  int paths_per_source = 4;     ///< Dijkstra targets kept per source node
};

/// Observation (paper III-D) and its noise augmentation.
struct ObservationConfig {
  double H = 4.0, W = 6.0;  ///< height-map extent along object x and object y [m]
  double h_res = 0.3;
  double noise_lin_vel = 0.05;      ///< std of additive noise on linear velocities [m/s]
  double noise_ang_vel = 0.05;      ///< [rad/s]
  double noise_yaw = 0.02;          ///< on relative yaws [rad]
  double noise_height = 0.02;       ///< per-cell height noise std [m]
  double height_outlier_prob = 0.005;  ///< chance a cell reads a random height in [0, H_obs]
  double bar_artifact_prob = 0.05;  ///< chance per step that the bar shows up in the height map
  double bar_artifact_height = 0.9; ///< height the bar artefact reads [m]
};

/// Action (paper III-D): six base velocities in the object frame, squashed by a scaled tanh.
struct ActionConfig {
  double v_min = -0.8, v_max = 0.8;
};

/// How undesired_contacts counts: bodies above the threshold (Isaac Lab), or the sum of their forces [N].
enum class ContactMode { kCount, kForce };
/// Where d_min of the object is measured: at the object frame's origin (paper), or the nearest point of the
/// bar between the two mounts (ours: the bar hits boxes along its length, not at its centre).
enum class ObjectDistance { kCentre, kBar };

/// Reward terms (paper III-F). Sign convention: positive weights pay, negative weights charge.
struct RewardConfig {
  double w_1 = 0.5, w_2 = -0.5, w_3 = -7.5, w_4 = -0.2, w_5 = -2.5, w_6 = -0.1, w_7 = -0.001,
         w_8 = -0.0005, w_9 = -0.1;
  double w_action_rate_sq = 0.0;  ///< ours: |a_t-1 - a_t|^2 (0 in the paper's recipe)
  double w_action_l2 = 0.0;       ///< ours: |a_t|^2 (0 in the paper's recipe)
  ObjectDistance d_min_obj = ObjectDistance::kCentre;
  double alpha = 10.0;
  double d_s_base = 0.6, d_s_obj = 0.2;
  double delta = 2.0;
  double beta = 15.0;
  int T_stand = 10;
  double tau = 0.15;
  double contact_threshold = 1.0;   ///< |F| above which a body counts as in contact [N]
  ContactMode contact_mode = ContactMode::kCount;
  double tracking_min_speed = 0.05; ///< below this speed the velocity is normalised by it [m/s]
  bool scale_by_dt = true;          ///< multiply every term by the high-level step, as Isaac Lab does
};

/// Terminations (paper III-G).
struct TerminationConfig {
  double gamma = 0.7;
  double T_h = 0.15;
  double episode_length_s = 40.0;
};

/// Simulation: physics step, high-level rate, obstacle slots of the MuJoCo world.
struct SimConfig {
  double dt = 0.01;            ///< physics step [s]
  double hl_rate_hz = 20.0;    ///< high-level policy rate [Hz]
  int box_slots = 12;          ///< box geoms in each world, filled with the obstacles nearest the system
  double near_field_radius = 4.0;  ///< obstacles within this distance of the object get a slot [m]
  double contact_friction = 0.5;   ///< sliding friction between the system and obstacles
  int decimation() const;      ///< physics steps per high-level step
};

/// The full-body robot (ours, ANYmal-class): a box torso, three-joint legs (HAA about base x, HFE and KFE
/// about the leg's y) with foot spheres, a post on the torso ending in the bar's spherical joint, and the
/// joint-space PD controller with torque limits that tracks joint position targets.
struct QuadrupedConfig {
  double stand_height = 0.56;              ///< nominal height of the base origin (HAA joints) above ground [m]
  double torso_mass = 30.0;                ///< [kg]
  double torso_size[3] = {0.75, 0.30, 0.20};  ///< torso box, full sizes along base x, y, z [m]
  double hip_x = 0.30, hip_y = 0.12;       ///< HAA joint position in the base frame (+-) [m]
  double hip_offset = 0.08;                ///< lateral offset of the HFE from the HAA, outward [m]
  double thigh_length = 0.29, shank_length = 0.33;  ///< [m]
  double hip_mass = 2.0, thigh_mass = 1.6, shank_mass = 0.5;  ///< per leg [kg] (the foot is in the shank)
  double link_radius = 0.04;               ///< thigh and shank capsule radius [m]
  double foot_radius = 0.03;               ///< [m]
  double foot_friction = 1.0;              ///< foot-ground sliding friction
  double haa_range = 0.7;                  ///< |HAA| limit [rad]
  double hfe_range[2] = {-1.2, 2.0};       ///< HFE limits [rad] (+: thigh back)
  double kfe_range[2] = {-2.6, -0.3};      ///< KFE limits [rad] (knees bend backward, always negative)
  double armature = 0.05;                  ///< reflected rotor inertia per joint [kg m^2]
  double joint_damping = 0.5;              ///< passive joint damping [N m s/rad]
  double kp = 250.0, kd = 5.0;             ///< PD gains [N m/rad, N m s/rad]
  double torque_limit = 80.0;              ///< |tau| per joint [N m]
  double mount_mass = 1.0;                 ///< the post on the torso [kg]
  double mount_roll_pitch_limit = 0.5;     ///< |roll|, |pitch| of the bar's spherical joint relative to the base [rad]
  double mount_damping = 0.5;              ///< damping of the spherical joint's roll and pitch [N m s/rad]
};

/// The foot-trajectory generator of the locomotion policy: a phase per leg advancing at the stride frequency
/// plus the policy's per-leg offset, trotting offsets, a cubic swing-height curve and a command-driven step.
struct GaitConfig {
  double frequency = 2.5;         ///< nominal stride frequency f_0 [Hz]
  double swing_height = 0.08;     ///< apex of the swing-height curve [m]
  double phase_offsets[4] = {0.0, 3.14159265358979, 3.14159265358979, 0.0};  ///< LF, RF, LH, RH [rad] (trot)
  double step_gain = 1.0;         ///< step length = step_gain * commanded foot velocity * stance time
  double feedback_gain = 0.1;     ///< Raibert placement: a swing foot lands this x (v - v_cmd) further [s]
  double feedback_limit = 0.1;    ///< bound of that offset per axis [m]
  double residual_scale = 0.3;    ///< joint-position residual per unit action [rad]
  double frequency_scale = 1.0;   ///< per-leg frequency offset per unit action [Hz]
  double policy_dt = 0.02;        ///< locomotion policy period [s] (50 Hz); a whole number of physics steps
};

/// Reward weights of the locomotion task (legged_gym names; each term is multiplied by the policy period).
struct LocomotionRewardConfig {
  double tracking_lin_vel = 1.0, tracking_ang_vel = 0.5, tracking_sigma = 0.25;
  double lin_vel_z = -0.5, ang_vel_xy = -0.01, orientation = -2.0, base_height = -10.0;
  double torques = -2.0e-6, dof_acc = -5.0e-8, action_rate = -0.005, collision = -1.0, termination = -5.0;
  /// legged_gym's only_positive_rewards: the step's sum of the other terms is clipped at 0 before the termination
  /// term is added, so that ending an episode early never pays.
  bool only_positive_rewards = true;
};

/// Per-episode randomization of the reduced-order low level and a command latency (ours): each episode draws
/// its lags, rate limits, a scale of the tracking noise and a latency uniformly from these ranges.
struct LowLevelRandomization {
  bool enabled = false;
  double lag_tau_lin[2] = {0.05, 0.35}, lag_tau_ang[2] = {0.01, 0.35};  ///< [s]
  double acc_limit_lin[2] = {0.8, 3.0}, acc_limit_ang[2] = {0.8, 4.0};  ///< [m/s^2, rad/s^2]
  double cmd_noise_scale[2] = {0.5, 2.0};  ///< multiplies cmd_noise_lin and cmd_noise_ang
  double latency_s[2] = {0.0, 0.1};        ///< the command reaches the low level this late [s]
};

/// The low level (docs/design.md): "reduced_order" (planar bases) or "full_body" (two legged robots
/// driven by the frozen locomotion policy `policy`).
struct LocomotionConfig {
  std::string model = "reduced_order";
  std::string policy = "models/locomotion.mlp";    ///< frozen locomotion actor of the full-body model
  /// Full body: the high level's commands pass this first-order lag [s] and rate limits before the locomotion
  /// policy (0: none); the high level changes commands at 20 Hz, the locomotion policy was trained on smooth ones.
  double command_filter_tau = 0.3;
  double command_filter_acc_lin = 2.0, command_filter_acc_ang = 3.0;  ///< [m/s^2, rad/s^2]
  double lag_tau_lin = 0.07, lag_tau_ang = 0.01;   ///< first-order command lag [s]
  double acc_limit_lin = 1.0, acc_limit_ang = 1.0; ///< limit on the tracked command's rate [m/s^2, rad/s^2]
  double kv_lin = 1500.0, kv_ang = 150.0;          ///< velocity-tracking gains [N/(m/s), N m/(rad/s)]
  double force_limit = 300.0, torque_limit = 120.0;  ///< [N, N m]
  double cmd_noise_lin = 0.021, cmd_noise_ang = 0.023; ///< std of tracking noise per high-level step
  LowLevelRandomization randomization;
};

/// Curriculum rules (paper III-C).
struct CurriculumConfig {
  int init_max_level = 4;        ///< envs start uniformly on levels [0, init_max_level]
  double promote_fraction = 0.5;
  double demote_fraction = 0.25;
};

/// Episode start: the object sits at the path start with a random yaw that keeps the system clear.
struct SpawnConfig {
  double yaw_range_deg = 180.0;  ///< object yaw drawn from +-this around the first path segment
  int attempts = 16;
  double pos_jitter = 0.1;       ///< scenario start jitter [m]
  double yaw_jitter_deg = 5.0;   ///< scenario start jitter [deg]
};

/// The scripted demo controller (not the paper's policy): command following with potential-field avoidance.
struct ScriptedConfig {
  double speed = 0.5;             ///< object speed toward the waypoint [m/s]
  double k_align = 1.0;           ///< yaw-rate gain turning the bar along the command [1/s]
  bool align_bar = true;          ///< turn the bar along the command (what R_a pays for)
  double k_psi = 1.0;             ///< gain turning each base back to face object +x [1/s]
  double repulsion_gain = 0.4;    ///< potential-field gain [m^2/s]
  double influence_radius = 1.5;  ///< cells closer than this to a base or the object repel it [m]
  double obstacle_height = 0.3;   ///< a height-map cell above this is an obstacle [m]
};

/// PPO and network hyper-parameters (rsl_rl names and defaults; the values in use live in the YAML config).
struct PpoConfig {
  int num_steps_per_env = 24;      ///< rollout length per env and iteration
  int num_learning_epochs = 5;
  int num_mini_batches = 4;
  double clip_param = 0.2;
  double gamma = 0.99;
  double lam = 0.95;
  double value_loss_coef = 1.0;
  bool use_clipped_value_loss = true;
  double entropy_coef = 0.005;
  double learning_rate = 1e-3;
  std::string schedule = "adaptive";  ///< "adaptive" (KL-driven) or "fixed"
  double desired_kl = 0.01;
  double lr_min = 1e-5, lr_max = 1e-2;
  double max_grad_norm = 1.0;
  /// "clipped": a ~ N(low + (tanh(mu(o)) + 1)/2 (high - low), sigma) in action units, clipped to the range
  /// for the env (legged_gym's head); "squashed": u ~ N(mu(o), sigma), a = the same map of u (SAC's head).
  std::string action_distribution = "clipped";
  double init_noise_std = 0.5;     ///< initial std of the Gaussian (action units if clipped, pre-squash if squashed)
  double min_log_std = -5.0, max_log_std = 1.0;  ///< clamp of the learned log-std
  std::vector<int> actor_hidden_dims = {128, 128, 128};
  std::vector<int> critic_hidden_dims = {128, 128, 128};
  std::string activation = "elu";  ///< "elu", "relu" or "tanh"
  bool normalize_observations = true;  ///< running mean/std normaliser, stored in checkpoints
  /// MAPPO's ValueNorm: the critic predicts values normalised by a running mean/std of the returns (stored in
  /// checkpoints). `tandem train --method mappo` turns it on whatever this says.
  bool value_normalization = false;
  double value_normalization_beta = 0.99999;  ///< ValueNorm's EMA weight of the past per update, in (0, 1)
  /// Mirror symmetry (Mittal et al. 2024, as rsl_rl): every mini-batch is doubled with its mirror image (the
  /// task's observation and action reflections, PolicySpec::symmetry), and/or a mirror loss
  /// |mu(M_o o) - M_a mu(o)|^2 is added with this coefficient.
  bool symmetry_augmentation = false;
  double mirror_loss_coef = 0.0;
  int num_threads = 2;             ///< torch intra-op threads (set explicitly)
};

/// Training the locomotion policy (`tandem train --task locomotion`): one robot on flat ground with random
/// commands, pushes, a random constant pull at the mount (the bar), observation noise and its own PPO.
struct LocomotionTaskConfig {
  double physics_dt = 0.005;              ///< [s] (200 Hz)
  double episode_length_s = 20.0;
  double command_resample_s = 1.0;
  double command_max[3] = {1.0, 1.0, 1.0};  ///< |v_x|, |v_y| [m/s], |w_z| [rad/s] of sampled commands
  double zero_command_prob = 0.1;         ///< chance a resampled command is zero (standing)
  double push_interval_s = 8.0;
  double push_velocity = 0.5;             ///< largest horizontal base velocity kick [m/s]
  double pull_force_max = 80.0;           ///< largest horizontal pull at the mount, redrawn with each command [N]
  double payload = 2.5;                   ///< mass carried at the mount: the bar's share [kg]
  double friction_range[2] = {0.6, 1.2};
  double noise_lin_vel = 0.1, noise_ang_vel = 0.2, noise_gravity = 0.05, noise_dof_pos = 0.01,
         noise_dof_vel = 1.5;
  LocomotionRewardConfig rewards;
  PpoConfig ppo;                          ///< the task's own learner (actor/critic sizes, noise, rollout)
  int num_envs = 512;
  int max_iterations = 1000;
  int save_interval = 100;
};

/// The sampling-based configuration planner (the paper's "Optimization-based baseline"): a PRM over
/// (object x, y, yaw, psi_obj_base1, psi_obj_base2) on OMPL.
struct PlannerConfig {
  int n_samples = 1500;           ///< roadmap configurations (paper: 100 and 1,500)
  int k_neighbors = 5;            ///< roadmap edges tried per new configuration (paper: 5)
  int interpolation_steps = 5;    ///< collision checks inside each roadmap edge (paper: 5)
  double max_edge = 1.5;          ///< longest roadmap edge, configuration metric
  double max_step = 0.1;          ///< bound on the distance between successive executed configurations
  int shortcut_iterations = 100;  ///< random shortcut attempts on each roadmap path (0: the raw roadmap path)
  double yaw_weight = 0.5;        ///< metres per radian of the object yaw in the configuration metric
  double psi_weight = 0.25;       ///< metres per radian of the relative yaws in the metric
  double psi_max_deg = 60.0;      ///< |psi_obj_base_i| bound of the sampled configurations
  double margin = 0.05;           ///< footprints are inflated by this for collision checks [m]
  int goal_samples = 16;          ///< configurations tried at a visible waypoint as goal milestones
  double plan_timeout_s = 10.0;   ///< a roadmap stops growing after this, short of n_samples if need be
  double execute_distance = 1.0;  ///< local map: object travel along a plan before the next re-plan [m]
  double min_progress = 0.05;     ///< a local plan must bring the object this much closer to the waypoint [m]
  int max_stuck_plans = 10;       ///< consecutive local plans without progress before a trial fails
  int max_plans = 300;            ///< plans per trial before it fails (the paper runs without a time limit)
  double track_lookahead = 0.4;   ///< low-level execution: target configuration ahead on the path [m]
  double track_k_pos = 1.5;       ///< low-level execution: object position gain [1/s]
  double track_k_yaw = 1.5;       ///< low-level execution: object yaw gain [1/s]
  double track_k_psi = 1.5;       ///< low-level execution: relative-yaw gain [1/s]
  double max_duration_s = 300.0;  ///< low-level execution: simulated time limit of a planner trial [s]
};

/// The training loop around PPO.
struct TrainConfig {
  int max_iterations = 1500;  ///< PPO iterations of num_envs x num_steps_per_env transitions
  int save_interval = 50;     ///< checkpoint every this many iterations (and at the end)
};

/// Everything, as loaded from one file.
struct Config {
  SystemConfig system;
  TerrainConfig terrain;
  PathConfig paths;
  ObservationConfig observation;
  ActionConfig action;
  RewardConfig rewards;
  TerminationConfig terminations;
  SimConfig sim;
  LocomotionConfig locomotion;
  QuadrupedConfig quadruped;
  GaitConfig gait;
  LocomotionTaskConfig locomotion_task;
  CurriculumConfig curriculum;
  SpawnConfig spawn;
  ScriptedConfig scripted;
  PpoConfig ppo;
  PlannerConfig planner;
  TrainConfig train;
  std::uint64_t seed = 1;
  int num_envs = 512;
  int num_threads = 2;
  std::string source = "<defaults>";  ///< file it was loaded from
  std::string resolved_yaml;          ///< the YAML it was read from, overlays and --set applied (no comments)
};

/// Loads and validates a config file (an overlay `base: FILE` is resolved, see YamlMap::load_file) with
/// `overrides` (`dotted.key=value`, the CLI's --set) applied; any problem is a UserError naming file, line and key.
Config load_config(const std::string& path, const std::vector<std::string>& overrides = {});
/// The same from YAML text (for tests); `name` stands for the file in messages.
Config load_config_from_string(const std::string& text, const std::string& name);

}  // namespace tandem
