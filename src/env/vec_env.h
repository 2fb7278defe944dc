#pragma once
// N environments stepped together by a pool of worker threads (one per core), with flat observation,
// reward and done buffers ready for a learner. Env i seeds its rng with seed + i (as EnvPool does).
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "core/config.h"
#include "env/carry_env.h"
#include "env/episode_source.h"

namespace tandem {

/// A fixed set of threads that run fn(begin, end) over contiguous chunks of [0, n); the caller's thread
/// takes the first chunk. run() returns when every chunk is done.
class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;
  int size() const { return static_cast<int>(workers_.size()) + 1; }
  void run(int n, const std::function<void(int, int)>& fn);

 private:
  void loop(int worker);
  std::vector<std::thread> workers_;
  std::mutex mu_;
  std::condition_variable start_cv_, done_cv_;
  const std::function<void(int, int)>* fn_ = nullptr;
  int n_ = 0, pending_ = 0;
  std::uint64_t generation_ = 0;
  bool stop_ = false;
};

/// The vectorized environment.
class VecEnv {
 public:
  VecEnv(const Config& cfg, std::shared_ptr<const EpisodeSource> source, int num_envs, int num_threads);

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int obs_dim() const { return obs_dim_; }
  static constexpr int action_dim() { return ObsLayout::kActionDim; }
  int num_threads() const { return pool_.size(); }

  /// Resets every env; observations() then holds the first observations.
  void reset();
  /// Steps every env with `actions` (num_envs x 6, row-major). Finished envs reset themselves.
  void step(const float* actions);

  const float* observations() const { return obs_.data(); }
  const float* rewards() const { return rewards_.data(); }
  /// 1 where the env's episode ended this step (terminated or timed out).
  const std::uint8_t* dones() const { return dones_.data(); }
  /// 1 where the episode ended by running out of time (the learner bootstraps these).
  const std::uint8_t* time_outs() const { return time_outs_.data(); }
  /// Episodes finished since the last call, in env order.
  std::vector<EpisodeLog> drain_episode_logs();
  CarryEnv& env(int i) { return *envs_[i]; }
  const CarryEnv& env(int i) const { return *envs_[i]; }
  /// Mean curriculum level over envs.
  double mean_level() const;
  /// Totals over envs of the invalid-action and blow-up resets.
  int invalid_action_resets() const;
  int diverged_resets() const;

 private:
  std::shared_ptr<const EpisodeSource> source_;
  std::vector<std::unique_ptr<CarryEnv>> envs_;
  WorkerPool pool_;
  int obs_dim_ = 0;
  std::vector<float> obs_, rewards_;
  std::vector<std::uint8_t> dones_, time_outs_;
  std::vector<EpisodeLog> logs_;
};

}  // namespace tandem
