#pragma once
// The whole configuration, assembled from the sections each module owns (terrain/terrain_config.h,
// paths/path_config.h, sim/sim_config.h, env/env_config.h, rl/ppo_config.h, planner/planner_config.h,
// train/train_config.h, deploy/deploy_config.h, render/render_config.h). The section headers are plain data on core alone; configs/paper.yaml is the one source
// of values and documents the meaning, unit and range of every key.
#include <cstdint>
#include <string>
#include <vector>

#include "deploy/deploy_config.h"
#include "env/env_config.h"
#include "paths/path_config.h"
#include "planner/planner_config.h"
#include "render/render_config.h"
#include "rl/ppo_config.h"
#include "sim/sim_config.h"
#include "terrain/terrain_config.h"
#include "train/train_config.h"

namespace tandem {

/// The near field (sim.near_field_radius) must reach this far past the system's own extent [m].
inline constexpr double kNearFieldMargin = 0.25;
/// The near-field radius a system of bar length `L` needs: L/2 + half the base diagonal + kNearFieldMargin [m].
double near_field_needed(const SystemConfig& system, double L);
/// The largest observed height map (cells of H x W at h_res).
inline constexpr int kMaxHeightMapCells = 4096;

// clang-format off
/// The top-level keys but `seed` (read as a 64-bit value) and the sections, one line each (core/config_fields.h).
#define TANDEM_TOP_KEYS(X) \
  X(integer, num_envs, Bound::closed(1, 65536), "parallel environments of the carrying task") \
  X(integer, num_threads, Bound::closed(1, 256), "threads stepping the environments")
// clang-format on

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
  RenderConfig render;
  DeployConfig deploy;
  std::uint64_t seed;
  TANDEM_TOP_KEYS(TANDEM_CONFIG_MEMBER)
  std::string source;         ///< file it was loaded from
  std::string resolved_yaml;  ///< the YAML it was read from, overlays and --set applied (no comments)
};

/// Loads and validates a config file (an overlay `base: FILE` is resolved, see YamlMap::load_file) with
/// `overrides` (`dotted.key=value`, the CLI's --set) applied; any problem is a UserError naming file, line and key.
Config load_config(const std::string& path, const std::vector<std::string>& overrides = {});
/// The same from YAML text (for tests); `name` stands for the file in messages.
Config load_config_from_string(const std::string& text, const std::string& name);

/// Every key a config file has, by section ("" for the top level), as the section lists declare them.
std::vector<std::pair<std::string, std::vector<ConfigKeyDoc>>> config_keys();

}  // namespace tandem
