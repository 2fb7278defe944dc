#pragma once
// `tandem train`: PPO (the centralized policy) or MAPPO (the decentralized baseline) on the curriculum, one
// progress line per iteration, a CSV log of the same figures,
// atomic checkpoints every save_interval iterations and at the end, resume from the latest checkpoint
// (iteration count and curriculum levels continue), and a clean stop with a checkpoint on request.
#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "config/config.h"
#include "rl/distributed.h"
#include "rl/ppo.h"

namespace tandem {

/// One row of the training log (also the progress line).
struct TrainLogRow {
  int iteration = 0;
  double mean_return = 0.0;  ///< over episodes finished this iteration
  double mean_episode_length_s = 0.0;
  double success_rate = 0.0;  ///< goal reached, over episodes finished this iteration
  double mean_level = 0.0;    ///< curriculum level, mean over envs
  int episodes = 0;
  std::vector<double> term_means;  ///< per reward term, mean episode sum
  double value_loss = 0.0, surrogate_loss = 0.0, entropy = 0.0, kl = 0.0, learning_rate = 0.0, mean_std = 0.0;
  double env_steps_per_s = 0.0;  ///< high-level env steps per second during collection
  double update_s = 0.0, collect_s = 0.0;
  double elapsed_s = 0.0, eta_s = 0.0;
  double peak_rss_mib = 0.0;
  int invalid_action_resets = 0, diverged_resets = 0;
  double distill_loss = 0.0;          ///< the distillation term (train --teacher), 0 without teachers
  double moving_teacher_share = 0.0;  ///< share of the transitions the moving teacher labelled (--teacher-moving)
  double bound_loss = 0.0;            ///< the bound loss (ppo.bound_loss_coef > 0), printed, not in log.csv
};

/// What a training run needs beside the config.
struct TrainOptions {
  std::string out_dir;  ///< runs/NAME: config copy, log.csv, checkpoints
  bool resume = false;  ///< continue from out_dir/latest.pt
  /// A run directory that already holds a run (log.csv or checkpoints) is refused unless resume, or force: then
  /// its run files (log, checkpoints, config copy, curriculum state) are removed first.
  bool force = false;
  int max_iterations = 0;                   ///< 0: the config's train.max_iterations
  const std::atomic<bool>* stop = nullptr;  ///< set by a signal handler: stop after this iteration
  bool quiet = false;                       ///< no progress lines (tests)
  std::string method = "ppo";               ///< "ppo": the centralized policy; "mappo": the decentralized baseline
  /// "carry": the high-level task on the curriculum; "locomotion": the full-body robot's locomotion policy
  /// (locomotion_task section; checkpoints also write the frozen actor, model_N.mlp and latest.mlp).
  std::string task = "carry";
  /// Non-empty: start from this checkpoint's policy, normalisers and optimiser (fine-tuning, e.g. the
  /// reduced-order policy on the full-body world); the run counts its iterations from 0. Not with resume.
  std::string init_from;
  /// With init_from: the checkpoint was trained without observation.motion (the locomotion task: without
  /// quadruped.height_scan) and is widened to this config's observation (Ppo::load_widened: it starts acting as
  /// it did, the new inputs at zero weight).
  bool init_widen = false;
  /// Non-empty: distillation (train/teachers.h): this checkpoint's policy labels the student's transitions for
  /// ppo.distill_coef's term (which must be > 0; and > 0 needs a teacher). Carry task (ppo or mappo: a centralized
  /// teacher, either student), not distributed.
  std::string teacher;
  /// With teacher: this checkpoint's policy labels the transitions near a moving box (train.teacher_moving_radius).
  std::string teacher_moving;
  /// Set: this process is one rank of a data-parallel run (rl/distributed.h): the ranks join, rank 0's
  /// parameters (and checkpoint, on resume or init) reach all, every update averages gradients, normaliser
  /// statistics, KL and logged episode figures over the ranks, and only rank 0 writes the run directory. A dead
  /// rank stops the others with a DistributedError within train.distributed_timeout_s.
  std::optional<DistributedOptions> distributed;
  std::vector<float>* final_parameters = nullptr;  ///< tests: receives Ppo::flat_parameters at the end
  /// Files (name, text) written into out_dir beside the run's own once every check has passed (e.g. meta.json).
  std::vector<std::pair<std::string, std::string>> start_files;
};

/// Refuses (UserError) an out_dir that cannot take this run, writing nothing: one that already holds a run
/// (log.csv or checkpoints) unless resume or force, resume without a checkpoint there, resume with init_from,
/// a path that is not a directory.
void check_run_dir(const TrainOptions& opt);

/// The seed of a rank's env 0: a rank's env i seeds seed + rank * num_envs + i (rank 0 has the 1-rank seeds).
std::uint64_t rank_env_seed(std::uint64_t seed, int rank, int num_envs);

/// The locomotion policy: LocomotionLayout's observation with `scan` (quadruped.height_scan) and its action,
/// actions in [-1, 1].
PolicySpec locomotion_policy_spec(const HeightScanConfig& scan);

/// The observation-layout id stored in checkpoints; a policy trained for another layout is refused. `method`
/// "mappo" appends ":mappo" (its actor reads other inputs).
std::string carry_layout_id(const Config& cfg, const std::string& method = "ppo");
/// The configs whose carry observation is a proper prefix of `cfg`'s: without the goal yaw, then also without d_wp,
/// then also without the motion channel (those that are on), longest first.
std::vector<Config> observation_prefixes(const Config& cfg);
/// A carry policy loaded from a checkpoint, with the spec of the layout it loaded as.
struct LoadedCarryPolicy {
  PolicySpec spec;
  std::unique_ptr<Ppo> policy;
};
/// The checkpoint at `path` loaded as the first of `layouts` (carry_policy_spec(layout, method)) that fits it; none:
/// nullopt, with "\n  as <layout id>: <why>" appended to `reasons` for each layout tried.
std::optional<LoadedCarryPolicy> load_as_first_layout(const std::vector<Config>& layouts, const std::string& method,
                                                      const std::string& path, std::string& reasons);

/// The policy of the carrying task for `method` ("ppo": centralized actor; "mappo": the agents of
/// mappo_agent_slices); another method is a UserError.
PolicySpec carry_policy_spec(const Config& cfg, const std::string& method);

/// The learner's hyper-parameters for `method`: cfg.ppo, with value normalization on for "mappo" (MAPPO's
/// default); another method is a UserError.
PpoConfig carry_ppo_config(const Config& cfg, const std::string& method);

/// Runs training of `opt.task`; returns the rows it logged. Bad options (no checkpoint to resume, an --init that
/// does not load, envs that do not fit the memory) are UserErrors raised before anything is written to out_dir;
/// a run that fails before its first iteration removes what it wrote there.
std::vector<TrainLogRow> train_policy(const Config& cfg, const TrainOptions& opt);

/// Column names of log.csv, in order.
std::vector<std::string> train_log_columns(const std::vector<std::string>& term_names);

}  // namespace tandem
