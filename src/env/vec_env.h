#pragma once
// N environments stepped together by a pool of worker threads (one per core), with flat observation,
// reward and done buffers ready for a learner (BatchedEnv, for any env type; VecEnv for CarryEnv). Env i seeds
// its rng with seed + i (as EnvPool does).
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "config/config.h"
#include "core/error.h"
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

/// N envs of one type stepped together by a WorkerPool, with flat observation, reward and done buffers ready
/// for a learner. Env provides obs_dim(), reset(float* obs), step(const float* action, float* obs) ->
/// StepResult and take_finished_episode() -> std::optional<Log>. Env i seeds its rng with seed + i.
template <class Env, class Log>
class BatchedEnv {
 public:
  int num_envs() const { return static_cast<int>(envs_.size()); }
  int obs_dim() const { return obs_dim_; }
  int num_threads() const { return pool_.size(); }

  /// Resets every env; observations() then holds the first observations.
  void reset() {
    pool_.run(num_envs(), [this](int b, int e) {
      for (int i = b; i < e; ++i) envs_[i]->reset(obs_.data() + static_cast<std::size_t>(i) * obs_dim_);
    });
  }
  /// Steps every env with `actions` (num_envs x action_dim, row-major). Finished envs reset themselves.
  void step(const float* actions) {
    pool_.run(num_envs(), [this, actions](int b, int e) {
      for (int i = b; i < e; ++i) {
        const StepResult r = envs_[i]->step(actions + static_cast<std::size_t>(i) * action_dim_,
                                            obs_.data() + static_cast<std::size_t>(i) * obs_dim_);
        rewards_[i] = static_cast<float>(r.reward);
        dones_[i] = r.done();
        time_outs_[i] = r.time_out;
      }
    });
    for (int i = 0; i < num_envs(); ++i)
      if (dones_[i])
        if (auto log = envs_[i]->take_finished_episode()) logs_.push_back(std::move(*log));
  }

  const float* observations() const { return obs_.data(); }
  const float* rewards() const { return rewards_.data(); }
  /// 1 where the env's episode ended this step (terminated or timed out).
  const std::uint8_t* dones() const { return dones_.data(); }
  /// 1 where the episode ended by running out of time (the learner bootstraps these).
  const std::uint8_t* time_outs() const { return time_outs_.data(); }
  /// Episodes finished since the last call, in env order.
  std::vector<Log> drain_episode_logs() {
    std::vector<Log> out;
    out.swap(logs_);
    return out;
  }
  Env& env(int i) { return *envs_[i]; }
  const Env& env(int i) const { return *envs_[i]; }
  /// Total over envs of the diverged-physics resets.
  int diverged_resets() const {
    int s = 0;
    for (const auto& e : envs_) s += e->diverged_resets();
    return s;
  }

 protected:
  BatchedEnv(std::vector<std::unique_ptr<Env>> envs, int action_dim, int num_threads)
      : envs_(std::move(envs)), pool_(num_threads), action_dim_(action_dim) {
    TANDEM_CHECK(!envs_.empty(), "a batched env needs at least one env");
    obs_dim_ = envs_[0]->obs_dim();
    obs_.assign(static_cast<std::size_t>(num_envs()) * obs_dim_, 0.0f);
    rewards_.assign(num_envs(), 0.0f);
    dones_.assign(num_envs(), 0);
    time_outs_.assign(num_envs(), 0);
  }
  std::vector<std::unique_ptr<Env>> envs_;

 private:
  WorkerPool pool_;
  int action_dim_ = 0, obs_dim_ = 0;
  std::vector<float> obs_, rewards_;
  std::vector<std::uint8_t> dones_, time_outs_;
  std::vector<Log> logs_;
};

/// The vectorized carrying environment.
class VecEnv : public BatchedEnv<CarryEnv, EpisodeLog> {
 public:
  VecEnv(const Config& cfg, std::shared_ptr<const EpisodeSource> source, int num_envs, int num_threads);
  static constexpr int action_dim() { return ObsLayout::kActionDim; }
  /// Mean curriculum level over envs.
  double mean_level() const;
  /// Total over envs of the invalid-action resets.
  int invalid_action_resets() const;

 private:
  std::shared_ptr<const EpisodeSource> source_;
};

}  // namespace tandem
