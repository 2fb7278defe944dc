// Google Benchmark micro-benchmarks of the env's hot path, each beside its reference (bare mj_step).
// Run: build/tandem_benchmarks  (the headline figures come from `tandem bench env`).
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "env/carry_env.h"
#include "env/observation.h"
#include "scenarios/scenario.h"

namespace tandem {
namespace {

const Config& config() {
  static const Config cfg = load_config(std::string(TANDEM_SOURCE_DIR) + "/configs/paper.yaml");
  return cfg;
}

std::shared_ptr<const EpisodeSource> boxes_source() {
  static const auto src = std::make_shared<const ScenarioSource>(
      config(), load_scenario(std::string(TANDEM_SOURCE_DIR) + "/configs/scenarios/boxes.yaml"));
  return src;
}

void BM_BareMjStep(benchmark::State& state) {
  const auto src = boxes_source();
  CarryEnv env(config(), src, compile_world_model(src->world_spec(config())), 0, 1);
  std::vector<float> obs(env.obs_dim());
  env.reset(obs.data());
  World& w = env.mutable_world();
  for (int i = 0; i < 2; ++i) w.set_base_velocity_target(i, {0.3, 0.0}, 0.0);
  for (auto _ : state) w.step();
}
BENCHMARK(BM_BareMjStep);

void BM_EnvStep(benchmark::State& state) {
  const auto src = boxes_source();
  CarryEnv env(config(), src, compile_world_model(src->world_spec(config())), 0, 1);
  std::vector<float> obs(env.obs_dim());
  env.reset(obs.data());
  std::mt19937 rng(1);
  std::uniform_real_distribution<float> u(-0.8f, 0.8f);
  std::array<float, 6> a{};
  for (auto _ : state) {
    for (float& x : a) x = u(rng);
    benchmark::DoNotOptimize(env.step(a.data(), obs.data()));
  }
  state.counters["physics_steps_per_step"] = config().sim.decimation();
}
BENCHMARK(BM_EnvStep);

void BM_HeightMap(benchmark::State& state) {
  const auto src = boxes_source();
  const ObsLayout layout = ObsLayout::from_config(config().observation);
  std::vector<float> z(layout.height_points());
  double yaw = 0.0;
  for (auto _ : state) {
    sample_height_map(layout, SE2{2.0, 0.5, yaw}, src->terrain(), {}, z.data());
    yaw += 0.01;
    benchmark::DoNotOptimize(z.data());
  }
}
BENCHMARK(BM_HeightMap);

void BM_DistanceQuery(benchmark::State& state) {
  const auto src = boxes_source();
  double x = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(src->terrain().distance.query(x, 0.3));
    x = x > 8.0 ? 0.0 : x + 0.013;
  }
}
BENCHMARK(BM_DistanceQuery);

}  // namespace
}  // namespace tandem

BENCHMARK_MAIN();
