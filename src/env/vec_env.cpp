#include "env/vec_env.h"

#include "core/error.h"
#include "sim/world.h"

namespace tandem {

WorkerPool::WorkerPool(int threads) {
  TANDEM_CHECK(threads >= 1, "a pool needs at least one thread");
  for (int w = 1; w < threads; ++w) workers_.emplace_back([this, w] { loop(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (auto& t : workers_) t.join();
}

namespace {
std::pair<int, int> chunk(int n, int parts, int k) {
  const int base = n / parts, extra = n % parts;
  const int begin = k * base + std::min(k, extra);
  return {begin, begin + base + (k < extra ? 1 : 0)};
}
}  // namespace

void WorkerPool::loop(int worker) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(int, int)>* fn;
    int n;
    {
      std::unique_lock<std::mutex> lock(mu_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      fn = fn_;
      n = n_;
    }
    const auto [b, e] = chunk(n, size(), worker);
    if (b < e) (*fn)(b, e);
    {
      std::lock_guard<std::mutex> lock(mu_);
      if (--pending_ == 0) done_cv_.notify_one();
    }
  }
}

void WorkerPool::run(int n, const std::function<void(int, int)>& fn) {
  if (workers_.empty()) {
    fn(0, n);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mu_);
    fn_ = &fn;
    n_ = n;
    pending_ = static_cast<int>(workers_.size());
    ++generation_;
  }
  start_cv_.notify_all();
  const auto [b, e] = chunk(n, size(), 0);
  if (b < e) fn(b, e);
  std::unique_lock<std::mutex> lock(mu_);
  done_cv_.wait(lock, [&] { return pending_ == 0; });
}

VecEnv::VecEnv(const Config& cfg, std::shared_ptr<const EpisodeSource> source, int num_envs, int num_threads)
    : source_(std::move(source)), pool_(num_threads) {
  TANDEM_CHECK(num_envs >= 1, "a VecEnv needs at least one env");
  const auto prototype = compile_world_model(source_->world_spec(cfg));
  for (int i = 0; i < num_envs; ++i) envs_.push_back(std::make_unique<CarryEnv>(cfg, source_, prototype, i, cfg.seed));
  obs_dim_ = envs_[0]->obs_dim();
  obs_.assign(static_cast<std::size_t>(num_envs) * obs_dim_, 0.0f);
  rewards_.assign(num_envs, 0.0f);
  dones_.assign(num_envs, 0);
  time_outs_.assign(num_envs, 0);
}

void VecEnv::reset() {
  pool_.run(num_envs(), [this](int b, int e) {
    for (int i = b; i < e; ++i) envs_[i]->reset(obs_.data() + static_cast<std::size_t>(i) * obs_dim_);
  });
}

void VecEnv::step(const float* actions) {
  pool_.run(num_envs(), [this, actions](int b, int e) {
    for (int i = b; i < e; ++i) {
      const StepResult r = envs_[i]->step(actions + static_cast<std::size_t>(i) * action_dim(),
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

std::vector<EpisodeLog> VecEnv::drain_episode_logs() {
  std::vector<EpisodeLog> out;
  out.swap(logs_);
  return out;
}

double VecEnv::mean_level() const {
  double s = 0.0;
  for (const auto& e : envs_) s += e->level();
  return s / num_envs();
}

int VecEnv::invalid_action_resets() const {
  int s = 0;
  for (const auto& e : envs_) s += e->invalid_action_resets();
  return s;
}

int VecEnv::diverged_resets() const {
  int s = 0;
  for (const auto& e : envs_) s += e->diverged_resets();
  return s;
}

}  // namespace tandem
