#pragma once
// Throughput of the high-level environment measured next to a reference taken in the same run: bare
// mj_step on the same worlds, so the ratio holds on a noisy machine (docs/design.md, performance).
#include <memory>
#include <string>

#include "config/config.h"
#include "env/episode_source.h"

namespace tandem {

/// What `tandem bench env` measures.
struct EnvBenchOptions {
  int envs = 64;           ///< envs per VecEnv
  int steps = 400;         ///< high-level steps per measurement
  int memory_envs = 1024;  ///< envs built for the peak-memory measurement (0 skips it)
  int repeats = 3;         ///< each figure is the median of this many interleaved measurements
  unsigned seed = 7;
};

/// The measured figures.
struct EnvBenchResult {
  std::string world;  ///< what the envs ran on (scenario name or "curriculum")
  int envs = 0, steps = 0, decimation = 0, repeats = 0;
  double env_steps_per_s_1 = 0.0;    ///< high-level steps per second, one worker thread
  double env_steps_per_s_2 = 0.0;    ///< two worker threads
  double bare_mj_steps_per_s = 0.0;  ///< bare mj_step per second on the same worlds, one thread
  double cost_ratio = 0.0;           ///< (1 / env rate) / (decimation / bare rate): 1.0 = no overhead
  double scaling_2_threads = 0.0;    ///< env_steps_per_s_2 / env_steps_per_s_1
  int memory_envs = 0;
  double peak_rss_mib = 0.0;  ///< process peak resident memory after building memory_envs envs
  double rss_per_env_kib = 0.0;
};

/// Runs the benchmark on `source` with random actions drawn from [v_min, v_max].
EnvBenchResult bench_env(const Config& cfg, std::shared_ptr<const EpisodeSource> source, const std::string& world,
                         const EnvBenchOptions& opt);

}  // namespace tandem
