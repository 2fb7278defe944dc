#pragma once
// Shared by the tests: the paper config, and a small variant whose curriculum builds in milliseconds.
#include <fstream>
#include <sstream>
#include <string>

#include "config/config.h"
#include "core/mlp.h"

namespace tandem::testing {

/// Path of a file in the repository.
inline std::string repo_path(const std::string& rel) { return std::string(TANDEM_SOURCE_DIR) + "/" + rel; }

/// Text of a file in the repository.
inline std::string repo_text(const std::string& rel) {
  std::ifstream in(repo_path(rel));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The paper config.
inline Config paper_config() { return load_config(repo_path("configs/paper.yaml")); }

/// The paper config with a small curriculum (6 levels x 2 rows, 400 points, 120 paths) and no noise.
inline Config small_config(bool noise = false) {
  Config c = paper_config();
  c.terrain.N_C = 6;
  c.terrain.rows = 2;
  c.terrain.D_max = 0.1;
  c.paths.n_p = 400;
  c.paths.N_P = 120;
  c.curriculum.init_max_level = 1;
  if (!noise) {
    c.observation.noise_lin_vel = c.observation.noise_ang_vel = c.observation.noise_yaw = 0.0;
    c.observation.noise_height = c.observation.height_outlier_prob = c.observation.bar_artifact_prob = 0.0;
    c.locomotion.cmd_noise_lin = c.locomotion.cmd_noise_ang = 0.0;
    c.spawn.pos_jitter = c.spawn.yaw_jitter_deg = 0.0;
  }
  return c;
}

/// configs/full_body.yaml with the frozen locomotion policy at `policy_path`.
inline Config full_body_config(const std::string& policy_path) {
  Config c = load_config(repo_path("configs/full_body.yaml"));
  c.locomotion.policy = policy_path;
  return c;
}

/// A locomotion policy whose actions are all zero (no residuals, no frequency offsets): the bare TG + PD.
inline MlpPolicy zero_locomotion_policy() {
  MlpPolicy p;
  p.weights.push_back(Eigen::MatrixXf::Zero(16, 60));
  p.biases.push_back(Eigen::VectorXf::Zero(16));
  p.obs_mean = Eigen::VectorXf::Zero(60);
  p.obs_denom = Eigen::VectorXf::Ones(60);
  p.action_low = -Eigen::VectorXf::Ones(16);
  p.action_high = Eigen::VectorXf::Ones(16);
  p.layout_id = "locomotion-v1:obs60:act16";
  return p;
}

}  // namespace tandem::testing
