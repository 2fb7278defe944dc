#include "env/env_config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/yaml_reader.h"
#include "terrain/terrain_config.h"

namespace tandem {

namespace {

LocomotionRewardConfig read_locomotion_rewards(const YamlMap& m) {
  LocomotionRewardConfig c;
  c.tracking_lin_vel = m.number("tracking_lin_vel", Bound::closed(-10000.0, 10000.0));
  c.tracking_ang_vel = m.number("tracking_ang_vel", Bound::closed(-10000.0, 10000.0));
  c.tracking_sigma = m.number("tracking_sigma", Bound::left_open(0.0, 100.0));
  c.lin_vel_z = m.number("lin_vel_z", Bound::closed(-10000.0, 10000.0));
  c.ang_vel_xy = m.number("ang_vel_xy", Bound::closed(-10000.0, 10000.0));
  c.orientation = m.number("orientation", Bound::closed(-10000.0, 10000.0));
  c.base_height = m.number("base_height", Bound::closed(-10000.0, 10000.0));
  c.torques = m.number("torques", Bound::closed(-10000.0, 10000.0));
  c.dof_acc = m.number("dof_acc", Bound::closed(-10000.0, 10000.0));
  c.action_rate = m.number("action_rate", Bound::closed(-10000.0, 10000.0));
  c.collision = m.number("collision", Bound::closed(-10000.0, 10000.0));
  c.termination = m.number("termination", Bound::closed(-10000.0, 10000.0));
  c.only_positive_rewards = m.boolean("only_positive_rewards");
  m.finish();
  return c;
}

}  // namespace

ObservationConfig read_observation(const YamlMap& m) {
  ObservationConfig c;
  const auto hw = m.numbers("HxW", 2, Bound::closed(0.5, 50.0));
  c.H = hw[0];
  c.W = hw[1];
  c.h_res = m.number("h_res", Bound::closed(0.02, 5.0));
  if (c.h_res > std::min(c.H, c.W))
    m.fail("h_res", fmt::format("must be <= min(H, W) = {}, got {}", std::min(c.H, c.W), c.h_res));
  const YamlMap n = m.map("noise");
  c.noise_lin_vel = n.number("lin_vel", Bound::closed(0.0, 5.0));
  c.noise_ang_vel = n.number("ang_vel", Bound::closed(0.0, 5.0));
  c.noise_yaw = n.number("yaw", Bound::closed(0.0, 3.14159));
  c.noise_height = n.number("height", Bound::closed(0.0, 5.0));
  c.height_outlier_prob = n.number("height_outlier_prob", Bound::closed(0.0, 1.0));
  c.bar_artifact_prob = n.number("bar_artifact_prob", Bound::closed(0.0, 1.0));
  c.bar_artifact_height = n.number("bar_artifact_height", Bound::closed(0.0, 5.0));
  n.finish();
  const YamlMap mo = m.map("motion");
  c.motion = mo.boolean("enabled");
  c.motion_delay_s = mo.number("delay_s", Bound::left_open(0.0, 10.0));
  mo.finish();
  m.finish();
  return c;
}

ActionConfig read_action(const YamlMap& m) {
  ActionConfig c;
  c.v_min = m.number("v_min", Bound::closed(-5.0, 5.0));
  c.v_max = m.number("v_max", Bound::closed(-5.0, 5.0));
  if (c.v_min >= c.v_max) m.fail("v_max", fmt::format("must be > v_min ({}), got {}", c.v_min, c.v_max));
  m.finish();
  return c;
}

RewardConfig read_rewards(const YamlMap& m) {
  RewardConfig c;
  c.w_1 = m.number("w_1", Bound::closed(-10000.0, 10000.0));
  c.w_2 = m.number("w_2", Bound::closed(-10000.0, 10000.0));
  c.w_3 = m.number("w_3", Bound::closed(-10000.0, 10000.0));
  c.w_4 = m.number("w_4", Bound::closed(-10000.0, 10000.0));
  c.w_5 = m.number("w_5", Bound::closed(-10000.0, 10000.0));
  c.w_6 = m.number("w_6", Bound::closed(-10000.0, 10000.0));
  c.w_7 = m.number("w_7", Bound::closed(-10000.0, 10000.0));
  c.w_8 = m.number("w_8", Bound::closed(-10000.0, 10000.0));
  c.w_9 = m.number("w_9", Bound::closed(-10000.0, 10000.0));
  c.w_action_rate_sq = m.number("w_action_rate_sq", Bound::closed(-10000.0, 10000.0));
  c.w_action_l2 = m.number("w_action_l2", Bound::closed(-10000.0, 10000.0));
  c.d_min_obj = m.text("d_min_obj", {"centre", "bar"}) == "bar" ? ObjectDistance::kBar : ObjectDistance::kCentre;
  c.alpha = m.number("alpha", Bound::closed(0.0, 1000.0));
  c.d_s_base = m.number("d_s_base", Bound::closed(0.0, 10.0));
  c.d_s_obj = m.number("d_s_obj", Bound::closed(0.0, 10.0));
  c.distance_penalty_cap = m.number("distance_penalty_cap", Bound::left_open(0.0, 1e12));
  c.delta = m.number("delta", Bound::left_open(0.0, 100.0));
  c.beta = m.number("beta", Bound::closed(0.0, 1000.0));
  c.T_stand = m.integer("T_stand", Bound::closed(1, 10000));
  c.tau = m.number("tau", Bound::left_open(0.0, 10.0));
  c.contact_threshold = m.number("contact_threshold", Bound::closed(0.0, 100000.0));
  c.contact_mode = m.text("contact_mode", {"count", "force"}) == "force" ? ContactMode::kForce : ContactMode::kCount;
  c.tracking_min_speed = m.number("tracking_min_speed", Bound::left_open(0.0, 5.0));
  c.scale_by_dt = m.boolean("scale_by_dt");
  m.finish();
  return c;
}

TerminationConfig read_terminations(const YamlMap& m) {
  TerminationConfig c;
  c.gamma = m.number("gamma", Bound{0.0, 3.14159265358979, true, false});
  c.T_h = m.number("T_h", Bound::closed(0.0, 10.0));
  c.episode_length_s = m.number("episode_length_s", Bound::closed(1.0, 3600.0));
  m.finish();
  return c;
}

CurriculumConfig read_curriculum(const YamlMap& m, int N_C) {
  CurriculumConfig c;
  c.init_max_level = m.integer("init_max_level", Bound::closed(0, N_C - 1));
  c.promote_fraction = m.number("promote_fraction", Bound::closed(0.0, 1.0));
  c.demote_fraction = m.number("demote_fraction", Bound::closed(0.0, 1.0));
  require_order(m, "demote_fraction", c.demote_fraction, "promote_fraction", c.promote_fraction);
  const YamlMap mv = m.map("moving_boxes");
  MovingBoxCurriculum& b = c.moving;
  b.first_level = mv.integer("first_level", Bound::closed(0, kMaxLevels));  // at or past N_C: never
  b.prob = mv.number("prob", Bound::closed(0.0, 1.0));
  b.max_boxes = mv.integer("max_boxes", Bound::closed(1, 8));
  read_range(mv, "speed", b.speed, Bound::closed(0.0, 2.0));
  read_range(mv, "size", b.size, Bound::closed(0.2, 5.0));
  b.head_on_prob = mv.number("head_on_prob", Bound::closed(0.0, 1.0));
  b.head_on_speed_max = mv.number("head_on_speed_max", Bound::closed(0.0, 2.0));
  b.crossing_angle_deg = mv.number("crossing_angle_deg", Bound::closed(0.0, 80.0));
  read_range(mv, "path_fraction", b.path_fraction, Bound::closed(0.0, 1.0));
  b.nominal_speed = mv.number("nominal_speed", Bound::left_open(0.0, 2.0));
  b.start_clearance = mv.number("start_clearance", Bound::closed(0.0, 20.0));
  b.approach_max = mv.number("approach_max", Bound::left_open(0.0, 1000.0));
  b.free_courses = mv.boolean("free_courses");
  b.course_clearance = mv.number("course_clearance", Bound::closed(0.0, 10.0));
  b.course_attempts = mv.integer("course_attempts", Bound::closed(1, 1000));
  mv.finish();
  m.finish();
  return c;
}

SpawnConfig read_spawn(const YamlMap& m) {
  SpawnConfig c;
  c.yaw_range_deg = m.number("yaw_range_deg", Bound::closed(0.0, 180.0));
  c.attempts = m.integer("attempts", Bound::closed(1, 10000));
  c.pos_jitter = m.number("pos_jitter", Bound::closed(0.0, 5.0));
  c.yaw_jitter_deg = m.number("yaw_jitter_deg", Bound::closed(0.0, 180.0));
  m.finish();
  return c;
}

ScriptedConfig read_scripted(const YamlMap& m) {
  ScriptedConfig c;
  c.speed = m.number("speed", Bound::left_open(0.0, 5.0));
  c.k_align = m.number("k_align", Bound::closed(0.0, 100.0));
  c.align_bar = m.boolean("align_bar");
  c.k_psi = m.number("k_psi", Bound::closed(0.0, 100.0));
  c.repulsion_gain = m.number("repulsion_gain", Bound::closed(0.0, 100.0));
  c.influence_radius = m.number("influence_radius", Bound::left_open(0.0, 20.0));
  c.obstacle_height = m.number("obstacle_height", Bound::left_open(0.0, 5.0));
  m.finish();
  return c;
}

LocomotionTaskConfig read_locomotion_task(const YamlMap& m, double gait_policy_dt) {
  LocomotionTaskConfig c;
  c.physics_dt = m.number("physics_dt", Bound::closed(0.0005, 0.02));
  const double ratio = gait_policy_dt / c.physics_dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 || ratio < 1.0 - 1e-9)
    m.fail("physics_dt", fmt::format("must divide gait.policy_dt ({} s) into a whole number of steps, got {}",
                                     gait_policy_dt, c.physics_dt));
  c.episode_length_s = m.number("episode_length_s", Bound::closed(1.0, 3600.0));
  c.command_resample_s = m.number("command_resample_s", Bound::left_open(0.0, 3600.0));
  read_array(m, "command_max", c.command_max, Bound::closed(0.0, 5.0));
  c.zero_command_prob = m.number("zero_command_prob", Bound::closed(0.0, 1.0));
  c.push_interval_s = m.number("push_interval_s", Bound::left_open(0.0, 3600.0));
  c.push_velocity = m.number("push_velocity", Bound::closed(0.0, 5.0));
  c.pull_force_max = m.number("pull_force_max", Bound::closed(0.0, 10000.0));
  c.payload = m.number("payload", Bound::closed(0.0, 100.0));
  read_array(m, "friction_range", c.friction_range, Bound::closed(0.01, 10.0));
  require_order(m, "friction_range[0]", c.friction_range[0], "friction_range", c.friction_range[1]);
  const YamlMap n = m.map("noise");
  c.noise_lin_vel = n.number("lin_vel", Bound::closed(0.0, 5.0));
  c.noise_ang_vel = n.number("ang_vel", Bound::closed(0.0, 10.0));
  c.noise_gravity = n.number("gravity", Bound::closed(0.0, 1.0));
  c.noise_dof_pos = n.number("dof_pos", Bound::closed(0.0, 1.0));
  c.noise_dof_vel = n.number("dof_vel", Bound::closed(0.0, 50.0));
  n.finish();
  c.rewards = read_locomotion_rewards(m.map("rewards"));
  c.ppo = read_ppo(m.map("ppo"));
  c.num_envs = m.integer("num_envs", Bound::closed(1, 65536));
  c.max_iterations = m.integer("max_iterations", Bound::closed(1, 1000000));
  c.save_interval = m.integer("save_interval", Bound::closed(1, 1000000));
  m.finish();
  return c;
}

}  // namespace tandem
