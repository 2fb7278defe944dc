#include "env/env_config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/yaml_reader.h"
#include "terrain/terrain_config.h"

namespace tandem {

namespace {

LocomotionRewardConfig read_locomotion_rewards(const YamlMap& m) {
  LocomotionRewardConfig c;
  TANDEM_LOCOMOTION_REWARD_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

MovingBoxCurriculum read_moving_boxes(const YamlMap& m) {
  MovingBoxCurriculum c;
  TANDEM_MOVING_BOX_CURRICULUM_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

void read_observation_noise(const YamlMap& m, ObservationConfig& c) {
  TANDEM_OBSERVATION_NOISE_KEYS(TANDEM_CONFIG_READ)
  m.finish();
}

void read_observation_motion(const YamlMap& m, ObservationConfig& c) {
  TANDEM_OBSERVATION_MOTION_KEYS(TANDEM_CONFIG_READ)
  m.finish();
}

void read_observation_waypoint(const YamlMap& m, ObservationConfig& c) {
  TANDEM_OBSERVATION_WAYPOINT_KEYS(TANDEM_CONFIG_READ)
  m.finish();
}

void read_observation_turn(const YamlMap& m, ObservationConfig& c) {
  TANDEM_OBSERVATION_TURN_KEYS(TANDEM_CONFIG_READ)
  m.finish();
}

void read_observation_goal_yaw(const YamlMap& m, ObservationConfig& c) {
  TANDEM_OBSERVATION_GOAL_YAW_KEYS(TANDEM_CONFIG_READ)
  m.finish();
}

void read_locomotion_task_noise(const YamlMap& m, LocomotionTaskConfig& c) {
  TANDEM_LOCOMOTION_TASK_NOISE_KEYS(TANDEM_CONFIG_READ)
  m.finish();
}

LocomotionReliefConfig read_locomotion_relief(const YamlMap& m) {
  LocomotionReliefConfig c;
  TANDEM_LOCOMOTION_RELIEF_KEYS(TANDEM_CONFIG_READ)
  if (c.init_level_max >= c.levels)
    m.fail("init_level_max", fmt::format("must be < levels ({}), got {}", c.levels, c.init_level_max));
  double weights = 0.0;
  for (double w : c.type_weights) weights += w;
  if (weights <= 0.0) m.fail("type_weights", "must hold at least one positive weight");
  if (c.demote_tracking > c.promote_tracking)
    m.fail("demote_tracking",
           fmt::format("must be <= promote_tracking ({}), got {}", c.promote_tracking, c.demote_tracking));
  m.finish();
  return c;
}

}  // namespace

ObservationConfig read_observation(const YamlMap& m) {
  ObservationConfig c;
  const auto hw = m.numbers("HxW", 2, Bound::closed(0.5, 50.0));
  c.H = hw[0];
  c.W = hw[1];
  TANDEM_OBSERVATION_KEYS(TANDEM_CONFIG_READ)
  if (c.h_res > std::min(c.H, c.W))
    m.fail("h_res", fmt::format("must be <= min(H, W) = {}, got {}", std::min(c.H, c.W), c.h_res));
  read_observation_noise(m.map("noise"), c);
  read_observation_motion(m.map("motion"), c);
  read_observation_waypoint(m.map("waypoint_distance"), c);
  read_observation_turn(m.map("turn"), c);
  read_observation_goal_yaw(m.map("goal_yaw"), c);
  m.finish();
  return c;
}

ActionConfig read_action(const YamlMap& m) {
  ActionConfig c;
  TANDEM_ACTION_KEYS(TANDEM_CONFIG_READ)
  if (c.v_min >= c.v_max) m.fail("v_max", fmt::format("must be > v_min ({}), got {}", c.v_min, c.v_max));
  m.finish();
  return c;
}

RewardConfig read_rewards(const YamlMap& m) {
  RewardConfig c;
  TANDEM_REWARD_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

TerminationConfig read_terminations(const YamlMap& m) {
  TerminationConfig c;
  TANDEM_TERMINATION_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

CurriculumConfig read_curriculum(const YamlMap& m, int N_C) {
  CurriculumConfig c;
  TANDEM_CURRICULUM_KEYS(TANDEM_CONFIG_READ)
  require_order(m, "demote_fraction", c.demote_fraction, "promote_fraction", c.promote_fraction);
  c.moving = read_moving_boxes(m.map("moving_boxes"));
  m.finish();
  return c;
}

SpawnConfig read_spawn(const YamlMap& m) {
  SpawnConfig c;
  TANDEM_SPAWN_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

ScriptedConfig read_scripted(const YamlMap& m) {
  ScriptedConfig c;
  TANDEM_SCRIPTED_KEYS(TANDEM_CONFIG_READ)
  m.finish();
  return c;
}

LocomotionTaskConfig read_locomotion_task(const YamlMap& m, double gait_policy_dt) {
  LocomotionTaskConfig c;
  TANDEM_LOCOMOTION_TASK_KEYS(TANDEM_CONFIG_READ)
  const double ratio = gait_policy_dt / c.physics_dt;
  if (std::abs(ratio - std::round(ratio)) > 1e-6 || ratio < 1.0 - 1e-9)
    m.fail("physics_dt", fmt::format("must divide gait.policy_dt ({} s) into a whole number of steps, got {}",
                                     gait_policy_dt, c.physics_dt));
  require_order(m, "friction_range[0]", c.friction_range[0], "friction_range", c.friction_range[1]);
  read_locomotion_task_noise(m.map("noise"), c);
  c.rewards = read_locomotion_rewards(m.map("rewards"));
  c.relief = read_locomotion_relief(m.map("relief"));
  c.ppo = read_ppo(m.map("ppo"));
  m.finish();
  return c;
}

std::vector<ConfigKeyDoc> observation_keys() {
  std::vector<ConfigKeyDoc> keys = {
      {"array of 2", "HxW", "Bound::closed(0.5, 50.0)", "height-map extent along object x and y [m] (paper: H x W)"},
      TANDEM_OBSERVATION_KEYS(TANDEM_CONFIG_DOC)};
  append_keys(keys, "noise.", {TANDEM_OBSERVATION_NOISE_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "motion.", {TANDEM_OBSERVATION_MOTION_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "waypoint_distance.", {TANDEM_OBSERVATION_WAYPOINT_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "turn.", {TANDEM_OBSERVATION_TURN_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "goal_yaw.", {TANDEM_OBSERVATION_GOAL_YAW_KEYS(TANDEM_CONFIG_DOC)});
  return keys;
}
std::vector<ConfigKeyDoc> action_keys() { return {TANDEM_ACTION_KEYS(TANDEM_CONFIG_DOC)}; }
std::vector<ConfigKeyDoc> reward_keys() { return {TANDEM_REWARD_KEYS(TANDEM_CONFIG_DOC)}; }
std::vector<ConfigKeyDoc> termination_keys() { return {TANDEM_TERMINATION_KEYS(TANDEM_CONFIG_DOC)}; }
std::vector<ConfigKeyDoc> curriculum_keys() {
  std::vector<ConfigKeyDoc> keys = {TANDEM_CURRICULUM_KEYS(TANDEM_CONFIG_DOC)};
  append_keys(keys, "moving_boxes.", {TANDEM_MOVING_BOX_CURRICULUM_KEYS(TANDEM_CONFIG_DOC)});
  return keys;
}
std::vector<ConfigKeyDoc> spawn_keys() { return {TANDEM_SPAWN_KEYS(TANDEM_CONFIG_DOC)}; }
std::vector<ConfigKeyDoc> scripted_keys() { return {TANDEM_SCRIPTED_KEYS(TANDEM_CONFIG_DOC)}; }
std::vector<ConfigKeyDoc> locomotion_task_keys() {
  std::vector<ConfigKeyDoc> keys = {TANDEM_LOCOMOTION_TASK_KEYS(TANDEM_CONFIG_DOC)};
  append_keys(keys, "noise.", {TANDEM_LOCOMOTION_TASK_NOISE_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "rewards.", {TANDEM_LOCOMOTION_REWARD_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "relief.", {TANDEM_LOCOMOTION_RELIEF_KEYS(TANDEM_CONFIG_DOC)});
  append_keys(keys, "ppo.", ppo_keys());
  return keys;
}

}  // namespace tandem
