#include "config/config.h"

#include <fmt/format.h>

#include <cmath>

#include "core/yaml_reader.h"

namespace tandem {

double near_field_needed(const SystemConfig& system, double L) {
  return 0.5 * L + 0.5 * std::hypot(system.base_length, system.base_width) + kNearFieldMargin;
}

namespace {

/// Checks that span sections: the near field covers the whole system, the work budgets of the rollout and the
/// height map, the full-body step. A failure names the key to change.
void check_across_sections(const Config& c, const YamlMap& root) {
  const double needed = near_field_needed(c.system, c.system.L);
  if (c.sim.near_field_radius < needed) {
    const YamlMap system = root.map("system");
    const std::string& l_file = system.file_of("L");
    const bool set = l_file.rfind("--set ", 0) == 0;  // a --set has no line
    root.map("sim").fail(
        "near_field_radius",
        fmt::format("must cover the system (L/2 + half the base diagonal + {} m = {:.3f} m, with "
                    "system.L = {} from {}) so that no box touching it is left out of the "
                    "physics, got {}",
                    kNearFieldMargin, needed, c.system.L, set ? l_file : fmt::format("{}:{}", l_file, system.line("L")),
                    c.sim.near_field_radius));
  }
  if (c.system.bar_height < c.quadruped.stand_height + 0.5 * c.quadruped.torso_size[2] + 0.02)
    root.map("quadruped")
        .fail("stand_height", fmt::format("leaves no room for the mount under system.bar_height ({} m), got {}",
                                          c.system.bar_height, c.quadruped.stand_height));
  if (c.locomotion.model == LocomotionFidelity::kFullBody) {
    const double ratio = c.gait.policy_dt / c.sim.dt;
    if (std::abs(ratio - std::round(ratio)) > 1e-6 || ratio < 1.0 - 1e-9)
      root.map("sim").fail(
          "dt",
          fmt::format("must divide gait.policy_dt ({} s) into whole steps under locomotion.model full_body, got {}",
                      c.gait.policy_dt, c.sim.dt));
  }
  const auto check_rollout = [&](const YamlMap& m, const std::string& key, int envs, int steps) {
    if (static_cast<long>(envs) * steps > kMaxRolloutTransitions)
      m.fail(key, fmt::format("gives {} x {} = {} transitions per iteration, more than the {} allowed", envs, steps,
                              static_cast<long>(envs) * steps, kMaxRolloutTransitions));
  };
  check_rollout(root, "num_envs", c.num_envs, c.ppo.num_steps_per_env);
  if (c.ppo.num_mini_batches > c.num_envs * c.ppo.num_steps_per_env)
    root.map("ppo").fail("num_mini_batches", fmt::format("must be at most the {} transitions of an iteration, got {}",
                                                         c.num_envs * c.ppo.num_steps_per_env, c.ppo.num_mini_batches));
  check_rollout(root.map("locomotion_task"), "num_envs", c.locomotion_task.num_envs,
                c.locomotion_task.ppo.num_steps_per_env);
  const MovingBoxCurriculum& mv = c.curriculum.moving;
  if (mv.prob > 0.0 && mv.max_boxes >= c.sim.box_slots)
    root.map("curriculum")
        .map("moving_boxes")
        .fail("max_boxes", fmt::format("must leave the static boxes a slot: below sim.box_slots ({}), got {}",
                                       c.sim.box_slots, mv.max_boxes));
  if (c.rewards.goal_yaw_safety_shrink > c.rewards.d_s_base)
    root.map("rewards").fail(
        "goal_yaw_safety_shrink",
        fmt::format("must be <= d_s_base ({}), got {}", c.rewards.d_s_base, c.rewards.goal_yaw_safety_shrink));
  if (c.rewards.w_goal_yaw != 0.0 && !c.observation.goal_yaw)
    root.map("rewards").fail("w_goal_yaw",
                             fmt::format("charges the yaw observation.goal_yaw asks for, and that is off: set "
                                         "observation.goal_yaw.enabled or 0 here, got {}",
                                         c.rewards.w_goal_yaw));
  if (c.train.teacher_goal_yaw_off && !c.observation.goal_yaw)
    root.map("train").fail("teacher_goal_yaw_off",
                           "leaves the teachers off where observation.goal_yaw asks for a yaw, and that is off: set "
                           "observation.goal_yaw.enabled or false here, got true");
  if (c.paths.bay_path_prob > 0.0 &&
      !(c.terrain.passages.bay_prob > 0.0 && c.terrain.passages.bay_first_level < c.terrain.N_C &&
        c.terrain.layout == TerrainLayout::kPassages))
    root.map("paths").fail("bay_path_prob",
                           fmt::format("draws a bay's lanes, and the curriculum holds no bay (terrain.layout "
                                       "passages, passages.bay_prob > 0, bay_first_level below N_C): set those or 0 "
                                       "here, got {}",
                                       c.paths.bay_path_prob));
  if (c.paths.bay_start_prob > 0.0 && c.paths.bay_path_prob == 0.0)
    root.map("paths").fail("bay_start_prob", fmt::format("starts bay episodes by their goal, and bay_path_prob is 0 "
                                                         "(no bay episode): set it or 0 here, got {}",
                                                         c.paths.bay_start_prob));
  const double cells =
      std::ceil(c.observation.H / c.observation.h_res) * std::ceil(c.observation.W / c.observation.h_res);
  if (cells > kMaxHeightMapCells)
    root.map("observation")
        .fail("h_res",
              fmt::format("gives a {:.0f}-cell height map, more than the {} allowed", cells, kMaxHeightMapCells));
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
  c.locomotion_task = read_locomotion_task(root.map("locomotion_task"), c.gait.policy_dt);
  c.curriculum = read_curriculum(root.map("curriculum"), c.terrain.N_C);
  c.spawn = read_spawn(root.map("spawn"));
  c.scripted = read_scripted(root.map("scripted"));
  c.ppo = read_ppo(root.map("ppo"));
  c.planner = read_planner(root.map("planner"));
  c.train = read_train(root.map("train"));
  c.render = read_render(root.map("render"));
  c.deploy = read_deploy(root.map("deploy"));
  c.seed = static_cast<std::uint64_t>(root.integer("seed", Bound::closed(0, 2147483647)));
  {
    const YamlMap& m = root;
    TANDEM_TOP_KEYS(TANDEM_CONFIG_READ)
  }
  check_across_sections(c, root);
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

std::vector<std::pair<std::string, std::vector<ConfigKeyDoc>>> config_keys() {
  std::vector<ConfigKeyDoc> top = {
      {"integer", "seed", "Bound::closed(0, 2147483647)", "base seed: env i draws from seed + i, networks from seed"},
      TANDEM_TOP_KEYS(TANDEM_CONFIG_DOC)};
  return {{"", top},
          {"system", system_keys()},
          {"terrain", terrain_keys()},
          {"paths", path_keys()},
          {"observation", observation_keys()},
          {"action", action_keys()},
          {"rewards", reward_keys()},
          {"terminations", termination_keys()},
          {"sim", sim_keys()},
          {"locomotion", locomotion_keys()},
          {"quadruped", quadruped_keys()},
          {"gait", gait_keys()},
          {"locomotion_task", locomotion_task_keys()},
          {"curriculum", curriculum_keys()},
          {"spawn", spawn_keys()},
          {"scripted", scripted_keys()},
          {"ppo", ppo_keys()},
          {"planner", planner_keys()},
          {"train", train_keys()},
          {"render", render_keys()},
          {"deploy", deploy_keys()}};
}

}  // namespace tandem
