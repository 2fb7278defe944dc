#include "bench/env_bench.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include "core/process.h"
#include "core/stats.h"
#include "env/vec_env.h"
#include "sim/world.h"

namespace tandem {

namespace {

constexpr int kFullBodyWarmupSteps = 5;  // decisions before the full-body reference is taken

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

double env_rate(const Config& cfg, std::shared_ptr<const EpisodeSource> source, const EnvBenchOptions& opt, int threads,
                const std::vector<float>& actions) {
  VecEnv venv(cfg, source, opt.envs, threads);
  venv.reset();
  const std::size_t per_step = static_cast<std::size_t>(opt.envs) * 6;
  venv.step(actions.data());  // warm-up
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < opt.steps; ++s) venv.step(actions.data() + per_step * s);
  return static_cast<double>(opt.envs) * opt.steps / seconds_since(t0);
}

// Reference: the same worlds (model copies with the episode's boxes in their slots, data at the start
// state), stepped bare with the actuator targets held constant, for as many mj_step calls as the env makes.
// Full body: the worlds are taken after a few decisions of the env (robots walking, their last PD torques
// held) and their positions and velocities are put back every decision, so that the robots neither fall nor
// pile up contacts the env would not have; the copy of nq + nv numbers is inside the timing.
double bare_rate(const Config& cfg, std::shared_ptr<const EpisodeSource> source, const EnvBenchOptions& opt,
                 int decimation, const std::vector<float>& actions) {
  VecEnv venv(cfg, source, opt.envs, 1);
  venv.reset();
  const bool full_body = venv.env(0).world().full_body();
  if (full_body)
    for (int s = 0; s < std::min(kFullBodyWarmupSteps, opt.steps); ++s)
      venv.step(actions.data() + static_cast<std::size_t>(opt.envs) * 6 * s);
  std::vector<mjData*> data;
  std::vector<std::vector<mjtNum>> saved;
  for (int i = 0; i < opt.envs; ++i) {
    const mjModel* m = venv.env(i).world().model();
    data.push_back(mj_copyData(nullptr, m, venv.env(i).world().data()));
    if (!full_body)
      for (int k = 0; k < m->nu; ++k) data.back()->ctrl[k] = actions[6 * i + k % 6];
    std::vector<mjtNum> state(data.back()->qpos, data.back()->qpos + m->nq);
    state.insert(state.end(), data.back()->qvel, data.back()->qvel + m->nv);
    saved.push_back(std::move(state));
  }
  const int n = opt.steps * decimation;
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < n; ++s)
    for (int i = 0; i < opt.envs; ++i) {
      const mjModel* m = venv.env(i).world().model();
      if (full_body && s % decimation == 0) {
        mju_copy(data[i]->qpos, saved[i].data(), m->nq);
        mju_copy(data[i]->qvel, saved[i].data() + m->nq, m->nv);
      }
      mj_step(m, data[i]);
    }
  const double rate = static_cast<double>(n) * opt.envs / seconds_since(t0);
  for (mjData* d : data) mj_deleteData(d);
  return rate;
}

}  // namespace

EnvBenchResult bench_env(const Config& cfg, std::shared_ptr<const EpisodeSource> source, const std::string& world,
                         const EnvBenchOptions& opt) {
  EnvBenchResult r;
  r.world = world;
  r.envs = opt.envs;
  r.steps = opt.steps;
  r.decimation = cfg.sim.decimation();
  const std::vector<float> actions = random_actions(cfg, opt.envs, opt.steps, opt.seed);

  std::vector<double> bare, one, two;
  for (int rep = 0; rep < opt.repeats; ++rep) {
    bare.push_back(bare_rate(cfg, source, opt, r.decimation, actions));
    one.push_back(env_rate(cfg, source, opt, 1, actions));
    two.push_back(env_rate(cfg, source, opt, 2, actions));
  }
  r.repeats = opt.repeats;
  r.bare_mj_steps_per_s = median(bare);
  r.env_steps_per_s_1 = median(one);
  r.env_steps_per_s_2 = median(two);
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
