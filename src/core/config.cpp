#include "core/config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/error.h"
#include "core/yaml_reader.h"

namespace tandem {

int SimConfig::decimation() const { return static_cast<int>(std::lround(1.0 / (hl_rate_hz * dt))); }

namespace {

const Bound kPos = Bound::positive();
const Bound kNonNeg = Bound::non_negative();
const Bound kProb = Bound::closed(0.0, 1.0);

void require_order(const YamlMap& m, const std::string& lo_key, double lo, const std::string& hi_key,
                   double hi) {
  if (lo > hi) m.fail(hi_key, fmt::format("must be >= {} ({}), got {}", lo_key, lo, hi));
}

SystemConfig read_system(const YamlMap& m) {
  SystemConfig c;
  c.L = m.number("L", kPos);
  c.bar_radius = m.number("bar_radius", kPos);
  c.bar_mass = m.number("bar_mass", kPos);
  c.bar_height = m.number("bar_height", kPos);
  c.base_length = m.number("base_length", kPos);
  c.base_width = m.number("base_width", kPos);
  c.base_height = m.number("base_height", kPos);
  c.base_thickness = m.number("base_thickness", kPos);
  c.base_mass = m.number("base_mass", kPos);
  if (c.L <= c.base_length) m.fail("L", fmt::format("must exceed base_length ({}) so the robots do not overlap, got {}", c.base_length, c.L));
  m.finish();
  return c;
}

template <std::size_t N>
void read_array(const YamlMap& m, const std::string& key, double (&out)[N], Bound bound = Bound::any()) {
  const auto v = m.numbers(key, N, bound);
  for (std::size_t k = 0; k < N; ++k) out[k] = v[k];
}

/// A [lo, hi] range inside `bound`, lo <= hi.
void read_range(const YamlMap& m, const std::string& key, double (&out)[2], Bound bound = Bound::any()) {
  read_array(m, key, out, bound);
  if (out[0] > out[1]) m.fail(key, fmt::format("must be [lo, hi] with lo <= hi, got [{}, {}]", out[0], out[1]));
}

PassageConfig read_passages(const YamlMap& m, int N_C) {
  PassageConfig c;
  c.first_level = m.integer("first_level", Bound::closed(0, N_C - 1));
  c.gap_max = m.number("gap_max", kPos);
  c.gap_min = m.number("gap_min", kPos);
  require_order(m, "gap_min", c.gap_min, "gap_max", c.gap_max);
  read_range(m, "wall_length", c.wall_length, kPos);
  read_range(m, "approach", c.approach, kPos);
  read_range(m, "exit", c.exit, kPos);
  c.approach_angle_deg = m.number("approach_angle_deg", Bound::closed(0.0, 80.0));
  c.lateral_offset = m.number("lateral_offset", kNonNeg);
  c.centre_jitter = m.number("centre_jitter", kNonNeg);
  c.gate_waypoint_prob = m.number("gate_waypoint_prob", kProb);
  c.turn_prob = m.number("turn_prob", kProb);
  read_range(m, "turn_deg", c.turn_deg, Bound::closed(0.0, 180.0));
  c.lane_clearance = m.number("lane_clearance", kNonNeg);
  c.lanes_per_gate = m.integer("lanes_per_gate", Bound::closed(0, 1000));
  m.finish();
  return c;
}

TerrainConfig read_terrain(const YamlMap& m) {
  TerrainConfig c;
  c.layout = m.text("layout", {"random_boxes", "passages"}) == "passages" ? TerrainLayout::kPassages
                                                                        : TerrainLayout::kRandomBoxes;
  c.N_C = m.integer("N_C", Bound::at_least(1));
  c.D_max = m.number("D_max", Bound::closed(0.0, 0.6));
  c.H_obs = m.number("H_obs", kPos);
  c.s_min = m.number("s_min", kPos);
  c.s_max = m.number("s_max", kPos);
  require_order(m, "s_min", c.s_min, "s_max", c.s_max);
  c.sub_terrain_size = m.number("sub_terrain_size", kPos);
  if (c.sub_terrain_size < 2.0 * c.s_max)
    m.fail("sub_terrain_size", fmt::format("must be >= 2 * s_max ({}), got {}", 2.0 * c.s_max, c.sub_terrain_size));
  c.rows = m.integer("rows", Bound::at_least(1));
  c.border = m.number("border", kNonNeg);
  c.grid_resolution = m.number("grid_resolution", Bound::closed(0.01, 1.0));
  c.passages = read_passages(m.map("passages"), c.N_C);
  if (c.passages.centre_jitter + 0.5 * c.passages.gap_max + c.passages.wall_length[1] > c.sub_terrain_size)
    m.map("passages").fail("wall_length", fmt::format("gate does not fit a {} m sub-terrain", c.sub_terrain_size));
  m.finish();
  return c;
}

PathConfig read_paths(const YamlMap& m) {
  PathConfig c;
  c.n_p = m.integer("n_p", Bound::at_least(2));
  c.d_s_wp = m.number("d_s_wp", kNonNeg);
  c.N_P = m.integer("N_P", Bound::at_least(1));
  c.l_min = m.number("l_min", kPos);
  c.l_max = m.number("l_max", kPos);
  require_order(m, "l_min", c.l_min, "l_max", c.l_max);
  c.R_wp = m.number("R_wp", kPos);
  c.connect_radius = m.number("connect_radius", kPos);
  c.paths_per_source = m.integer("paths_per_source", Bound::at_least(1));
  m.finish();
  return c;
}

ObservationConfig read_observation(const YamlMap& m) {
  ObservationConfig c;
  const auto hw = m.numbers("HxW", 2, kPos);
  c.H = hw[0];
  c.W = hw[1];
  c.h_res = m.number("h_res", kPos);
  if (c.h_res > std::min(c.H, c.W)) m.fail("h_res", fmt::format("must be <= min(H, W) = {}, got {}", std::min(c.H, c.W), c.h_res));
  const YamlMap n = m.map("noise");
  c.noise_lin_vel = n.number("lin_vel", kNonNeg);
  c.noise_ang_vel = n.number("ang_vel", kNonNeg);
  c.noise_yaw = n.number("yaw", kNonNeg);
  c.noise_height = n.number("height", kNonNeg);
  c.height_outlier_prob = n.number("height_outlier_prob", kProb);
  c.bar_artifact_prob = n.number("bar_artifact_prob", kProb);
  c.bar_artifact_height = n.number("bar_artifact_height", kNonNeg);
  n.finish();
  m.finish();
  return c;
}

ActionConfig read_action(const YamlMap& m) {
  ActionConfig c;
  c.v_min = m.number("v_min");
  c.v_max = m.number("v_max");
  if (c.v_min >= c.v_max) m.fail("v_max", fmt::format("must be > v_min ({}), got {}", c.v_min, c.v_max));
  m.finish();
  return c;
}

RewardConfig read_rewards(const YamlMap& m) {
  RewardConfig c;
  c.w_1 = m.number("w_1");
  c.w_2 = m.number("w_2");
  c.w_3 = m.number("w_3");
  c.w_4 = m.number("w_4");
  c.w_5 = m.number("w_5");
  c.w_6 = m.number("w_6");
  c.w_7 = m.number("w_7");
  c.w_8 = m.number("w_8");
  c.w_9 = m.number("w_9");
  c.w_action_rate_sq = m.number("w_action_rate_sq");
  c.w_action_l2 = m.number("w_action_l2");
  c.d_min_obj = m.text("d_min_obj", {"centre", "bar"}) == "bar" ? ObjectDistance::kBar : ObjectDistance::kCentre;
  c.alpha = m.number("alpha", kNonNeg);
  c.d_s_base = m.number("d_s_base", kNonNeg);
  c.d_s_obj = m.number("d_s_obj", kNonNeg);
  c.delta = m.number("delta", kPos);
  c.beta = m.number("beta", kNonNeg);
  c.T_stand = m.integer("T_stand", Bound::at_least(1));
  c.tau = m.number("tau", kPos);
  c.contact_threshold = m.number("contact_threshold", kNonNeg);
  c.contact_mode = m.text("contact_mode", {"count", "force"}) == "force" ? ContactMode::kForce : ContactMode::kCount;
  c.tracking_min_speed = m.number("tracking_min_speed", kPos);
  c.scale_by_dt = m.boolean("scale_by_dt");
  m.finish();
  return c;
}

TerminationConfig read_terminations(const YamlMap& m) {
  TerminationConfig c;
  c.gamma = m.number("gamma", Bound{0.0, 3.14159265358979, true, false});
  c.T_h = m.number("T_h", kNonNeg);
  c.episode_length_s = m.number("episode_length_s", kPos);
  m.finish();
  return c;
}

SimConfig read_sim(const YamlMap& m) {
  SimConfig c;
  c.dt = m.number("dt", Bound{0.0, 0.05, true, false});
  c.hl_rate_hz = m.number("hl_rate_hz", kPos);
  const double ratio = 1.0 / (c.hl_rate_hz * c.dt);
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6)
    m.fail("hl_rate_hz", fmt::format("must divide the physics rate 1/dt = {} Hz into a whole number of steps, got {}", 1.0 / c.dt, c.hl_rate_hz));
  c.box_slots = m.integer("box_slots", Bound::closed(0, 256));
  c.near_field_radius = m.number("near_field_radius", kPos);
  c.contact_friction = m.number("contact_friction", kNonNeg);
  m.finish();
  return c;
}

LocomotionConfig read_locomotion(const YamlMap& m) {
  LocomotionConfig c;
  c.model = m.text("model", {"reduced_order", "full_body"});
  c.policy = m.text("policy");
  c.command_filter_tau = m.number("command_filter_tau", kNonNeg);
  c.command_filter_acc_lin = m.number("command_filter_acc_lin", kPos);
  c.command_filter_acc_ang = m.number("command_filter_acc_ang", kPos);
  c.lag_tau_lin = m.number("lag_tau_lin", kNonNeg);
  c.lag_tau_ang = m.number("lag_tau_ang", kNonNeg);
  c.acc_limit_lin = m.number("acc_limit_lin", kPos);
  c.acc_limit_ang = m.number("acc_limit_ang", kPos);
  c.kv_lin = m.number("kv_lin", kPos);
  c.kv_ang = m.number("kv_ang", kPos);
  c.force_limit = m.number("force_limit", kPos);
  c.torque_limit = m.number("torque_limit", kPos);
  c.cmd_noise_lin = m.number("cmd_noise_lin", kNonNeg);
  c.cmd_noise_ang = m.number("cmd_noise_ang", kNonNeg);
  const YamlMap r = m.map("randomization");
  c.randomization.enabled = r.boolean("enabled");
  read_range(r, "lag_tau_lin", c.randomization.lag_tau_lin, kNonNeg);
  read_range(r, "lag_tau_ang", c.randomization.lag_tau_ang, kNonNeg);
  read_range(r, "acc_limit_lin", c.randomization.acc_limit_lin, kPos);
  read_range(r, "acc_limit_ang", c.randomization.acc_limit_ang, kPos);
  read_range(r, "cmd_noise_scale", c.randomization.cmd_noise_scale, kNonNeg);
  read_range(r, "latency_s", c.randomization.latency_s, Bound::closed(0.0, 1.0));
  r.finish();
  m.finish();
  return c;
}

QuadrupedConfig read_quadruped(const YamlMap& m) {
  QuadrupedConfig c;
  c.stand_height = m.number("stand_height", kPos);
  c.torso_mass = m.number("torso_mass", kPos);
  read_array(m, "torso_size", c.torso_size, kPos);
  c.hip_x = m.number("hip_x", kPos);
  c.hip_y = m.number("hip_y", kPos);
  c.hip_offset = m.number("hip_offset", kNonNeg);
  c.thigh_length = m.number("thigh_length", kPos);
  c.shank_length = m.number("shank_length", kPos);
  c.hip_mass = m.number("hip_mass", kPos);
  c.thigh_mass = m.number("thigh_mass", kPos);
  c.shank_mass = m.number("shank_mass", kPos);
  c.link_radius = m.number("link_radius", kPos);
  c.foot_radius = m.number("foot_radius", kPos);
  c.foot_friction = m.number("foot_friction", kPos);
  c.haa_range = m.number("haa_range", kPos);
  read_array(m, "hfe_range", c.hfe_range);
  require_order(m, "hfe_range[0]", c.hfe_range[0], "hfe_range", c.hfe_range[1]);
  read_array(m, "kfe_range", c.kfe_range);
  require_order(m, "kfe_range[0]", c.kfe_range[0], "kfe_range", c.kfe_range[1]);
  if (c.kfe_range[1] >= 0.0) m.fail("kfe_range", fmt::format("must stay negative (knees bend backward), got upper {}", c.kfe_range[1]));
  c.armature = m.number("armature", kNonNeg);
  c.joint_damping = m.number("joint_damping", kNonNeg);
  c.kp = m.number("kp", kPos);
  c.kd = m.number("kd", kNonNeg);
  c.torque_limit = m.number("torque_limit", kPos);
  c.mount_mass = m.number("mount_mass", kPos);
  c.mount_roll_pitch_limit = m.number("mount_roll_pitch_limit", Bound{0.0, 1.5, true, false});
  c.mount_damping = m.number("mount_damping", kNonNeg);
  const double reach = c.thigh_length + c.shank_length - 0.02;
  if (c.stand_height - c.foot_radius > reach)
    m.fail("stand_height", fmt::format("must leave the knees bent (foot centre within {} m of the hip), got {}", reach, c.stand_height));
  m.finish();
  return c;
}

GaitConfig read_gait(const YamlMap& m) {
  GaitConfig c;
  c.frequency = m.number("frequency", kPos);
  c.swing_height = m.number("swing_height", kNonNeg);
  read_array(m, "phase_offsets", c.phase_offsets);
  c.step_gain = m.number("step_gain", kNonNeg);
  c.feedback_gain = m.number("feedback_gain", kNonNeg);
  c.feedback_limit = m.number("feedback_limit", kNonNeg);
  c.residual_scale = m.number("residual_scale", kNonNeg);
  c.frequency_scale = m.number("frequency_scale", kNonNeg);
  c.policy_dt = m.number("policy_dt", kPos);
  m.finish();
  return c;
}

LocomotionRewardConfig read_locomotion_rewards(const YamlMap& m) {
  LocomotionRewardConfig c;
  c.tracking_lin_vel = m.number("tracking_lin_vel");
  c.tracking_ang_vel = m.number("tracking_ang_vel");
  c.tracking_sigma = m.number("tracking_sigma", kPos);
  c.lin_vel_z = m.number("lin_vel_z");
  c.ang_vel_xy = m.number("ang_vel_xy");
  c.orientation = m.number("orientation");
  c.base_height = m.number("base_height");
  c.torques = m.number("torques");
  c.dof_acc = m.number("dof_acc");
  c.action_rate = m.number("action_rate");
  c.collision = m.number("collision");
  c.termination = m.number("termination");
  c.only_positive_rewards = m.boolean("only_positive_rewards");
  m.finish();
  return c;
}

PpoConfig read_ppo(const YamlMap& m);

LocomotionTaskConfig read_locomotion_task(const YamlMap& m, double gait_policy_dt) {
  LocomotionTaskConfig c;
  c.physics_dt = m.number("physics_dt", Bound{0.0, 0.02, true, false});
  const double ratio = gait_policy_dt / c.physics_dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 || ratio < 1.0 - 1e-9)
    m.fail("physics_dt", fmt::format("must divide gait.policy_dt ({} s) into a whole number of steps, got {}", gait_policy_dt, c.physics_dt));
  c.episode_length_s = m.number("episode_length_s", kPos);
  c.command_resample_s = m.number("command_resample_s", kPos);
  read_array(m, "command_max", c.command_max, kNonNeg);
  c.zero_command_prob = m.number("zero_command_prob", kProb);
  c.push_interval_s = m.number("push_interval_s", kPos);
  c.push_velocity = m.number("push_velocity", kNonNeg);
  c.pull_force_max = m.number("pull_force_max", kNonNeg);
  c.payload = m.number("payload", kNonNeg);
  read_array(m, "friction_range", c.friction_range, kPos);
  require_order(m, "friction_range[0]", c.friction_range[0], "friction_range", c.friction_range[1]);
  const YamlMap n = m.map("noise");
  c.noise_lin_vel = n.number("lin_vel", kNonNeg);
  c.noise_ang_vel = n.number("ang_vel", kNonNeg);
  c.noise_gravity = n.number("gravity", kNonNeg);
  c.noise_dof_pos = n.number("dof_pos", kNonNeg);
  c.noise_dof_vel = n.number("dof_vel", kNonNeg);
  n.finish();
  c.rewards = read_locomotion_rewards(m.map("rewards"));
  c.ppo = read_ppo(m.map("ppo"));
  c.num_envs = m.integer("num_envs", Bound::at_least(1));
  c.max_iterations = m.integer("max_iterations", Bound::at_least(1));
  c.save_interval = m.integer("save_interval", Bound::at_least(1));
  m.finish();
  return c;
}

CurriculumConfig read_curriculum(const YamlMap& m, int N_C) {
  CurriculumConfig c;
  c.init_max_level = m.integer("init_max_level", Bound::closed(0, N_C - 1));
  c.promote_fraction = m.number("promote_fraction", kProb);
  c.demote_fraction = m.number("demote_fraction", kProb);
  require_order(m, "demote_fraction", c.demote_fraction, "promote_fraction", c.promote_fraction);
  m.finish();
  return c;
}

SpawnConfig read_spawn(const YamlMap& m) {
  SpawnConfig c;
  c.yaw_range_deg = m.number("yaw_range_deg", Bound::closed(0.0, 180.0));
  c.attempts = m.integer("attempts", Bound::at_least(1));
  c.pos_jitter = m.number("pos_jitter", kNonNeg);
  c.yaw_jitter_deg = m.number("yaw_jitter_deg", kNonNeg);
  m.finish();
  return c;
}

ScriptedConfig read_scripted(const YamlMap& m) {
  ScriptedConfig c;
  c.speed = m.number("speed", kPos);
  c.k_align = m.number("k_align", kNonNeg);
  c.align_bar = m.boolean("align_bar");
  c.k_psi = m.number("k_psi", kNonNeg);
  c.repulsion_gain = m.number("repulsion_gain", kNonNeg);
  c.influence_radius = m.number("influence_radius", kPos);
  c.obstacle_height = m.number("obstacle_height", kPos);
  m.finish();
  return c;
}

std::vector<int> read_dims(const YamlMap& m, const std::string& key) {
  std::vector<int> dims;
  for (double d : m.numbers(key, 0, Bound::closed(1, 4096))) {
    if (d != static_cast<int>(d)) m.fail(key, fmt::format("must be whole layer sizes, got {}", d));
    dims.push_back(static_cast<int>(d));
  }
  if (dims.empty()) m.fail(key, "must list at least one hidden layer");
  return dims;
}

PpoConfig read_ppo(const YamlMap& m) {
  PpoConfig c;
  c.num_steps_per_env = m.integer("num_steps_per_env", Bound::at_least(1));
  c.num_learning_epochs = m.integer("num_learning_epochs", Bound::at_least(1));
  c.num_mini_batches = m.integer("num_mini_batches", Bound::at_least(1));
  c.clip_param = m.number("clip_param", kPos);
  c.gamma = m.number("gamma", Bound{0.0, 1.0, false, false});
  c.lam = m.number("lam", Bound::closed(0.0, 1.0));
  c.value_loss_coef = m.number("value_loss_coef", kNonNeg);
  c.use_clipped_value_loss = m.boolean("use_clipped_value_loss");
  c.entropy_coef = m.number("entropy_coef", kNonNeg);
  c.learning_rate = m.number("learning_rate", kPos);
  c.schedule = m.text("schedule", {"adaptive", "fixed"});
  c.desired_kl = m.number("desired_kl", kPos);
  c.lr_min = m.number("lr_min", kPos);
  c.lr_max = m.number("lr_max", kPos);
  require_order(m, "lr_min", c.lr_min, "lr_max", c.lr_max);
  c.max_grad_norm = m.number("max_grad_norm", kPos);
  c.action_distribution = m.text("action_distribution", {"clipped", "squashed"});
  c.init_noise_std = m.number("init_noise_std", kPos);
  c.min_log_std = m.number("min_log_std");
  c.max_log_std = m.number("max_log_std");
  require_order(m, "min_log_std", c.min_log_std, "max_log_std", c.max_log_std);
  c.actor_hidden_dims = read_dims(m, "actor_hidden_dims");
  c.critic_hidden_dims = read_dims(m, "critic_hidden_dims");
  c.activation = m.text("activation", {"elu", "relu", "tanh"});
  c.normalize_observations = m.boolean("normalize_observations");
  c.value_normalization = m.boolean("value_normalization");
  c.value_normalization_beta = m.number("value_normalization_beta", Bound{0.0, 1.0, true, true});
  c.symmetry_augmentation = m.boolean("symmetry_augmentation");
  c.mirror_loss_coef = m.number("mirror_loss_coef", kNonNeg);
  c.num_threads = m.integer("num_threads", Bound::closed(1, 256));
  m.finish();
  return c;
}

PlannerConfig read_planner(const YamlMap& m) {
  PlannerConfig c;
  c.n_samples = m.integer("n_samples", Bound::at_least(1));
  c.k_neighbors = m.integer("k_neighbors", Bound::at_least(1));
  c.interpolation_steps = m.integer("interpolation_steps", Bound::at_least(0));
  c.max_edge = m.number("max_edge", kPos);
  c.max_step = m.number("max_step", kPos);
  c.shortcut_iterations = m.integer("shortcut_iterations", Bound::at_least(0));
  c.yaw_weight = m.number("yaw_weight", kNonNeg);
  c.psi_weight = m.number("psi_weight", kNonNeg);
  c.psi_max_deg = m.number("psi_max_deg", Bound{0.0, 180.0, true, false});
  c.margin = m.number("margin", kNonNeg);
  c.goal_samples = m.integer("goal_samples", Bound::at_least(1));
  c.plan_timeout_s = m.number("plan_timeout_s", kPos);
  c.execute_distance = m.number("execute_distance", kPos);
  c.min_progress = m.number("min_progress", kNonNeg);
  c.max_stuck_plans = m.integer("max_stuck_plans", Bound::at_least(1));
  c.max_plans = m.integer("max_plans", Bound::at_least(1));
  c.track_lookahead = m.number("track_lookahead", kPos);
  c.track_k_pos = m.number("track_k_pos", kPos);
  c.track_k_yaw = m.number("track_k_yaw", kNonNeg);
  c.track_k_psi = m.number("track_k_psi", kNonNeg);
  c.max_duration_s = m.number("max_duration_s", kPos);
  m.finish();
  return c;
}

TrainConfig read_train(const YamlMap& m) {
  TrainConfig c;
  c.max_iterations = m.integer("max_iterations", Bound::at_least(1));
  c.save_interval = m.integer("save_interval", Bound::at_least(1));
  m.finish();
  return c;
}

Config read_config(const YamlMap& root) {
  Config c;
  c.source = root.file();
  c.resolved_yaml = root.dump();
  c.system = read_system(root.map("system"));
  c.terrain = read_terrain(root.map("terrain"));
  c.paths = read_paths(root.map("paths"));
  c.observation = read_observation(root.map("observation"));
  c.action = read_action(root.map("action"));
  c.rewards = read_rewards(root.map("rewards"));
  c.terminations = read_terminations(root.map("terminations"));
  c.sim = read_sim(root.map("sim"));
  c.locomotion = read_locomotion(root.map("locomotion"));
  c.quadruped = read_quadruped(root.map("quadruped"));
  c.gait = read_gait(root.map("gait"));
  if (c.system.bar_height < c.quadruped.stand_height + 0.5 * c.quadruped.torso_size[2] + 0.02)
    root.map("quadruped").fail("stand_height", fmt::format("leaves no room for the mount under system.bar_height ({} m), got {}", c.system.bar_height, c.quadruped.stand_height));
  c.locomotion_task = read_locomotion_task(root.map("locomotion_task"), c.gait.policy_dt);
  if (c.locomotion.model == "full_body") {
    const YamlMap sim = root.map("sim");
    const double ratio = c.gait.policy_dt / c.sim.dt;
    if (std::abs(ratio - std::round(ratio)) > 1e-6 || ratio < 1.0 - 1e-9)
      sim.fail("dt", fmt::format("must divide gait.policy_dt ({} s) into whole steps under locomotion.model full_body, got {}", c.gait.policy_dt, c.sim.dt));
  }
  c.curriculum = read_curriculum(root.map("curriculum"), c.terrain.N_C);
  c.spawn = read_spawn(root.map("spawn"));
  c.scripted = read_scripted(root.map("scripted"));
  c.ppo = read_ppo(root.map("ppo"));
  c.planner = read_planner(root.map("planner"));
  c.train = read_train(root.map("train"));
  c.seed = static_cast<std::uint64_t>(root.integer("seed", Bound::at_least(0)));
  c.num_envs = root.integer("num_envs", Bound::at_least(1));
  c.num_threads = root.integer("num_threads", Bound::closed(1, 256));
  root.finish();
  return c;
}

}  // namespace

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  return read_config(YamlMap::load_file(path, overrides));
}

Config load_config_from_string(const std::string& text, const std::string& name) {
  return read_config(YamlMap::from_string(text, name));
}

}  // namespace tandem
