#include "eval/evaluate.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <memory>

#include "core/error.h"
#include "env/vec_env.h"

namespace tandem {

MeanStd mean_std(const std::vector<double>& v) {
  MeanStd m;
  m.n = static_cast<int>(v.size());
  if (v.empty()) return m;
  for (double x : v) m.mean += x;
  m.mean /= m.n;
  for (double x : v) m.std += (x - m.mean) * (x - m.mean);
  m.std = std::sqrt(m.std / m.n);
  return m;
}

EvalResult evaluate(const Config& cfg, const Scenario& scenario, const BatchPolicy& policy, const std::string& method,
                    int trials, std::uint64_t seed, int threads) {
  TANDEM_CHECK(trials >= 1, "evaluate needs at least one trial");
  const auto t0 = std::chrono::steady_clock::now();
  auto source = std::make_shared<const ScenarioSource>(cfg, scenario);
  const auto prototype = compile_world_model(source->world_spec(cfg));
  std::vector<std::unique_ptr<CarryEnv>> envs;
  std::vector<RolloutRecorder> recorders;
  std::vector<RolloutResult> results(trials);
  const int obs_dim = ObsLayout::from_config(cfg.observation).dim();
  std::vector<float> obs(static_cast<std::size_t>(trials) * obs_dim);
  for (int k = 0; k < trials; ++k) {
    envs.push_back(std::make_unique<CarryEnv>(cfg, source, prototype, k, seed));
    envs.back()->set_auto_reset(false);
    envs.back()->reset(obs.data() + static_cast<std::size_t>(k) * obs_dim);
    recorders.emplace_back(*envs.back());
  }
  WorkerPool pool(threads);
  std::vector<int> active(trials);
  for (int k = 0; k < trials; ++k) active[k] = k;
  std::vector<float> batch_obs, batch_act;
  while (!active.empty()) {
    const int n = static_cast<int>(active.size());
    batch_obs.resize(static_cast<std::size_t>(n) * obs_dim);
    batch_act.resize(static_cast<std::size_t>(n) * 6);
    for (int j = 0; j < n; ++j)
      std::copy_n(obs.data() + static_cast<std::size_t>(active[j]) * obs_dim, obs_dim, batch_obs.data() + j * obs_dim);
    policy(batch_obs.data(), batch_act.data(), n);
    std::vector<std::uint8_t> done(n, 0);
    pool.run(n, [&](int b, int e) {
      for (int j = b; j < e; ++j) {
        const int k = active[j];
        std::array<float, 6> a;
        std::copy_n(batch_act.data() + 6 * j, 6, a.begin());
        const StepResult r = envs[k]->step(a.data(), obs.data() + static_cast<std::size_t>(k) * obs_dim);
        recorders[k].record(*envs[k], a, r.reward);
        if (r.done()) {
          results[k] = recorders[k].finish(*envs[k], *envs[k]->take_finished_episode());
          done[j] = 1;
        }
      }
    });
    std::vector<int> still;
    for (int j = 0; j < n; ++j)
      if (!done[j]) still.push_back(active[j]);
    active.swap(still);
  }

  EvalResult r;
  r.scenario = scenario.name;
  r.method = method;
  r.trials = trials;
  r.duration_s = scenario.duration_s;
  r.bar_length = source->world_spec(cfg).system.L;
  r.control_rate_hz = cfg.sim.hl_rate_hz;
  std::vector<double> l1, l2, lo, tg;
  int successes = 0, clean = 0;
  for (const RolloutResult& x : results) {
    r.end_reasons.push_back(end_reason_name(x.reason));
    if (!x.success) continue;
    ++successes;
    clean += x.collision_free;
    l1.push_back(x.length_agent1);
    l2.push_back(x.length_agent2);
    lo.push_back(x.length_object);
    tg.push_back(x.time_s);
  }
  r.success_rate = static_cast<double>(successes) / trials;
  r.collision_free_rate = static_cast<double>(clean) / trials;
  r.length_agent1 = mean_std(l1);
  r.length_agent2 = mean_std(l2);
  r.length_object = mean_std(lo);
  r.time_to_goal = mean_std(tg);
  r.rollouts = std::move(results);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

double measure_decision_rate(const Config& cfg, const Scenario& scenario, const BatchPolicy& policy, int repeats) {
  auto source = std::make_shared<const ScenarioSource>(cfg, scenario);
  CarryEnv env(cfg, source, compile_world_model(source->world_spec(cfg)), 0, 0);
  std::vector<float> obs(env.obs_dim());
  std::array<float, 6> a{};
  env.reset(obs.data());
  for (int k = 0; k < 20; ++k) {
    env.observe(obs.data());
    policy(obs.data(), a.data(), 1);
  }
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < repeats; ++k) {
    env.observe(obs.data());
    policy(obs.data(), a.data(), 1);
  }
  return repeats / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

nlohmann::ordered_json eval_result_json(const EvalResult& r) {
  using json = nlohmann::ordered_json;
  auto ms = [](const MeanStd& m) { return json{{"mean", m.mean}, {"std", m.std}, {"n", m.n}}; };
  return json{{"scenario", r.scenario},
                  {"method", r.method},
                  {"trials", r.trials},
                  {"duration_s", r.duration_s},
                  {"bar_length", r.bar_length},
                  {"success_rate", r.success_rate},
                  {"collision_free_rate", r.collision_free_rate},
                  {"control_rate_hz", r.control_rate_hz},
                  {"decisions_per_s", r.decisions_per_s},
                  {"path_length", {{"agent1", ms(r.length_agent1)}, {"agent2", ms(r.length_agent2)},
                                   {"object", ms(r.length_object)}}},
                  {"time_to_goal_s", ms(r.time_to_goal)},
                  {"end_reasons", r.end_reasons},
                  {"wall_s", r.wall_s}};
}

std::string eval_json(const EvalResult& r) { return eval_result_json(r).dump(2); }

}  // namespace tandem
