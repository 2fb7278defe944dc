#include "bench/env_bench.h"

#include <mujoco/mujoco.h>

#include <chrono>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "env/vec_env.h"
#include "sim/world.h"

namespace tandem {

namespace {

double read_status_kib(const char* key) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string k(key);
  while (std::getline(in, line))
    if (line.rfind(k, 0) == 0) return std::stod(line.substr(k.size() + 1));
  return 0.0;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::vector<float> random_actions(const Config& cfg, int envs, int steps, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(static_cast<float>(cfg.action.v_min), static_cast<float>(cfg.action.v_max));
  std::vector<float> a(static_cast<std::size_t>(envs) * 6 * steps);
  for (float& x : a) x = u(rng);
  return a;
}

double env_rate(const Config& cfg, std::shared_ptr<const EpisodeSource> source, const EnvBenchOptions& opt,
                int threads, const std::vector<float>& actions) {
  VecEnv venv(cfg, source, opt.envs, threads);
  venv.reset();
  const std::size_t per_step = static_cast<std::size_t>(opt.envs) * 6;
  venv.step(actions.data());  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < opt.steps; ++s) venv.step(actions.data() + per_step * s);
  return static_cast<double>(opt.envs) * opt.steps / seconds_since(t0);
}

}  // namespace

double peak_rss_mib() { return read_status_kib("VmHWM:") / 1024.0; }
double current_rss_mib() { return read_status_kib("VmRSS:") / 1024.0; }

EnvBenchResult bench_env(const Config& cfg, std::shared_ptr<const EpisodeSource> source, const std::string& world,
                         const EnvBenchOptions& opt) {
  EnvBenchResult r;
  r.world = world;
  r.envs = opt.envs;
  r.steps = opt.steps;
  r.decimation = cfg.sim.decimation();
  const std::vector<float> actions = random_actions(cfg, opt.envs, opt.steps, opt.seed);

  // Reference: the same worlds (model copies with the episode's boxes in their slots, data at the start
  // state), stepped bare with the same actuator targets an env would hold, for the same number of steps.
  {
    VecEnv venv(cfg, source, opt.envs, 1);
    venv.reset();
    std::vector<mjData*> data;
    for (int i = 0; i < opt.envs; ++i) {
      data.push_back(mj_copyData(nullptr, venv.env(i).world().model(), venv.env(i).world().data()));
      for (int k = 0; k < venv.env(i).world().model()->nu; ++k) data.back()->ctrl[k] = actions[6 * i + k % 6];
    }
    const int n = opt.steps * r.decimation;
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < n; ++s)
      for (int i = 0; i < opt.envs; ++i) mj_step(venv.env(i).world().model(), data[i]);
    r.bare_mj_steps_per_s = static_cast<double>(n) * opt.envs / seconds_since(t0);
    for (mjData* d : data) mj_deleteData(d);
  }
  r.env_steps_per_s_1 = env_rate(cfg, source, opt, 1, actions);
  r.env_steps_per_s_2 = env_rate(cfg, source, opt, 2, actions);
  r.cost_ratio = (1.0 / r.env_steps_per_s_1) / (r.decimation / r.bare_mj_steps_per_s);
  r.scaling_2_threads = r.env_steps_per_s_2 / r.env_steps_per_s_1;
  if (opt.memory_envs > 0) {
    const double before = current_rss_mib();
    VecEnv big(cfg, source, opt.memory_envs, 1);
    big.reset();
    r.memory_envs = opt.memory_envs;
    r.peak_rss_mib = peak_rss_mib();
    r.rss_per_env_kib = (current_rss_mib() - before) * 1024.0 / opt.memory_envs;
  }
  return r;
}

}  // namespace tandem
