#include "env/vec_env.h"

#include <fmt/format.h>

#include "core/error.h"
#include "env/memory_budget.h"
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

namespace {
std::vector<std::unique_ptr<CarryEnv>> make_carry_envs(const Config& cfg,
                                                       const std::shared_ptr<const EpisodeSource>& source,
                                                       int num_envs) {
  TANDEM_CHECK(num_envs >= 1, "a VecEnv needs at least one env");
  const auto prototype = compile_world_model(source->world_spec(cfg));
  require_memory(carry_env_bytes(cfg, prototype.get()) * static_cast<std::size_t>(num_envs),
                 fmt::format("a batch of {} carrying envs", num_envs));
  std::vector<std::unique_ptr<CarryEnv>> envs;
  for (int i = 0; i < num_envs; ++i) envs.push_back(std::make_unique<CarryEnv>(cfg, source, prototype, i, cfg.seed));
  return envs;
}
}  // namespace

VecEnv::VecEnv(const Config& cfg, std::shared_ptr<const EpisodeSource> source, int num_envs, int num_threads)
    : BatchedEnv(make_carry_envs(cfg, source, num_envs), ObsLayout::kActionDim, num_threads),
      source_(std::move(source)) {}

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

}  // namespace tandem
