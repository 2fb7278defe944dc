// Records what the ONNX Runtime test (tests/export/onnx_runtime.sh) compares exported graphs with: observations
// from real rollouts of a shipped policy and, for each, the actions tandem sends for it, by both of tandem's own
// forwards: the libtorch learner (Ppo::act_deterministic, what `tandem eval` runs) and the frozen core/MlpPolicy
// (what the deploy pipeline and the full-body low level run), each followed by the env's clamp. Also times both at
// batch 1.
//   onnx_record --config C --method ppo|mappo --policy X.pt --scenario S.yaml [--scenario ...] --per-scenario N
//               --out FILE
//   onnx_record --config C --method locomotion --policy locomotion.pt --mlp locomotion.mlp --steps N --out FILE
// FILE: one JSON line (n, obs_dim, action_dim, arrays, timings), then the arrays as little-endian float32, each
// n x its width, in the order `arrays` names them: obs, act_torch, act_mlp.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "config/config.h"
#include "core/error.h"
#include "core/io.h"
#include "core/mlp.h"
#include "env/carry_env.h"
#include "env/episode_source.h"
#include "env/locomotion_env.h"
#include "rl/ppo.h"
#include "scenarios/scenario.h"
#include "sim/world.h"
#include "train/trainer.h"

namespace tandem {
namespace {

struct Args {
  std::string config = "configs/paper.yaml", method, policy, mlp, out;
  std::vector<std::string> scenarios;
  int per_scenario = 600, steps = 1200;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (i + 1 >= argc) throw UserError("missing the value of " + k);
    const std::string v = argv[++i];
    if (k == "--config")
      a.config = v;
    else if (k == "--method")
      a.method = v;
    else if (k == "--policy")
      a.policy = v;
    else if (k == "--mlp")
      a.mlp = v;
    else if (k == "--out")
      a.out = v;
    else if (k == "--scenario")
      a.scenarios.push_back(v);
    else if (k == "--per-scenario")
      a.per_scenario = std::stoi(v);
    else if (k == "--steps")
      a.steps = std::stoi(v);
    else
      throw UserError("unknown option " + k);
  }
  if (a.policy.empty() || a.out.empty() || a.method.empty())
    throw UserError("--method, --policy and --out are required");
  return a;
}

/// Median of 21 timings [us], each the mean of 200 calls of `fn`.
template <typename Fn>
double median_us(Fn&& fn) {
  std::vector<double> t;
  for (int r = 0; r < 21; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < 200; ++k) fn();
    t.push_back(1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / 200);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

/// The recorded rows and how tandem's two forwards act on them.
struct Recording {
  int obs_dim = 0, action_dim = 0;
  std::vector<float> obs, act_torch, act_mlp;
  std::vector<float> low, high;  ///< the env's clamp
  std::vector<std::string> sources;
  void clamp(float* a) const {
    for (int j = 0; j < action_dim; ++j) a[j] = std::clamp(a[j], low[j], high[j]);
  }
  std::size_t rows() const { return obs.size() / static_cast<std::size_t>(obs_dim); }
};

/// The frozen forward of a centralized actor or of per-agent actors scattered into the joint action.
struct Frozen {
  std::vector<MlpPolicy> actors;
  std::vector<AgentSlice> agents;
  void act(const float* obs, float* a) const {
    if (agents.empty()) return actors[0].act(obs, a);
    for (std::size_t k = 0; k < agents.size(); ++k) {
      std::vector<float> local(agents[k].obs_indices.size()), out(agents[k].action_indices.size());
      for (std::size_t i = 0; i < local.size(); ++i) local[i] = obs[agents[k].obs_indices[i]];
      actors[k].act(local.data(), out.data());
      for (std::size_t i = 0; i < out.size(); ++i) a[agents[k].action_indices[i]] = out[i];
    }
  }
};

/// Records obs, clamp(torch), clamp(mlp) of `obs`; returns the torch action (clamped), which drives the env.
std::vector<float> record(Recording& r, const Ppo& ppo, const Frozen& mlp, const float* obs) {
  std::vector<float> t(static_cast<std::size_t>(r.action_dim)), m(t.size());
  ppo.act_deterministic(obs, t.data(), 1);
  mlp.act(obs, m.data());
  r.clamp(t.data());
  r.clamp(m.data());
  r.obs.insert(r.obs.end(), obs, obs + r.obs_dim);
  r.act_torch.insert(r.act_torch.end(), t.begin(), t.end());
  r.act_mlp.insert(r.act_mlp.end(), m.begin(), m.end());
  return t;
}

std::unique_ptr<Ppo> load_ppo(PpoConfig pc, const PolicySpec& spec, const std::string& path) {
  pc.num_threads = 1;
  auto p = std::make_unique<Ppo>(pc, spec, 1, 0);
  p->load(path);
  return p;
}

int run(const Args& a) {
  const Config cfg = load_config(a.config);
  Recording r;
  std::unique_ptr<Ppo> ppo;
  Frozen mlp;
  if (a.method == "ppo" || a.method == "mappo") {
    const PolicySpec spec = carry_policy_spec(cfg, a.method);
    ppo = load_ppo(carry_ppo_config(cfg, a.method), spec, a.policy);
    if (spec.agents.empty())
      mlp.actors.push_back(ppo->export_actor());
    else
      mlp = {ppo->export_agent_actors(), spec.agents};
    r.obs_dim = spec.obs_dim;
    r.action_dim = spec.action_dim;
    r.low.assign(r.action_dim, static_cast<float>(cfg.action.v_min));
    r.high.assign(r.action_dim, static_cast<float>(cfg.action.v_max));
    for (const std::string& path : a.scenarios) {
      const Scenario sc = load_scenario(path);
      auto source = std::make_shared<const ScenarioSource>(cfg, sc);
      const auto model = compile_world_model(source->world_spec(cfg));
      int rows = 0, episodes = 0;
      for (std::uint64_t seed = 0; rows < a.per_scenario; ++seed, ++episodes) {
        CarryEnv env(cfg, source, model, 0, seed);
        env.set_auto_reset(false);
        std::vector<float> obs(static_cast<std::size_t>(env.obs_dim()));
        env.reset(obs.data());
        for (; rows < a.per_scenario; ++rows) {
          const std::vector<float> act = record(r, *ppo, mlp, obs.data());
          if (env.step(act.data(), obs.data()).done()) {
            ++rows;
            break;
          }
        }
      }
      r.sources.push_back(fmt::format("{}: {} observations, {} episodes", sc.name, rows, episodes));
    }
  } else if (a.method == "locomotion") {
    const PolicySpec spec = locomotion_policy_spec(cfg.quadruped.height_scan);
    ppo = load_ppo(cfg.locomotion_task.ppo, spec, a.policy);
    mlp.actors.push_back(a.mlp.empty() ? ppo->export_actor() : MlpPolicy::load(a.mlp));
    r.obs_dim = spec.obs_dim;
    r.action_dim = spec.action_dim;
    r.low.assign(r.action_dim, -1.0f);  // GaitController::apply_action's clamp
    r.high.assign(r.action_dim, 1.0f);
    // Random commands, pushes and pulls, resets after falls; on the config's relief curriculum, if any.
    LocomotionEnv env(cfg, locomotion_task_model(cfg), 0, 0);
    std::vector<float> obs(static_cast<std::size_t>(env.obs_dim()));
    env.reset(obs.data());
    for (int k = 0; k < a.steps; ++k) {
      record(r, *ppo, mlp, obs.data());
      // The frozen actor drives, as FullBodyModel does.
      env.step(r.act_mlp.data() + r.act_mlp.size() - r.action_dim, obs.data());
    }
    r.sources.push_back(fmt::format("locomotion task: {} policy steps of one robot, seed 0", a.steps));
  } else {
    throw UserError("--method must be ppo, mappo or locomotion, got '" + a.method + "'");
  }

  const std::vector<float> probe(r.obs.begin(), r.obs.begin() + r.obs_dim);
  std::vector<float> out(static_cast<std::size_t>(r.action_dim));
  const double mlp_us = median_us([&] { mlp.act(probe.data(), out.data()); });
  const double torch_us = median_us([&] { ppo->act_deterministic(probe.data(), out.data(), 1); });
  const nlohmann::json header = {{"n", r.rows()},
                                 {"obs_dim", r.obs_dim},
                                 {"action_dim", r.action_dim},
                                 {"arrays", {"obs", "act_torch", "act_mlp"}},
                                 {"sources", r.sources},
                                 {"mlp_act_us_b1", mlp_us},
                                 {"torch_act_deterministic_us_b1", torch_us}};
  std::string bytes = header.dump() + "\n";
  for (const std::vector<float>* v : {&r.obs, &r.act_torch, &r.act_mlp})
    bytes.append(reinterpret_cast<const char*>(v->data()), v->size() * sizeof(float));
  write_file_atomic(a.out, bytes);
  std::printf(
      "onnx_record: %zu observations of %s (%s) -> %s; batch 1: MlpPolicy::act %.1f us, "
      "Ppo::act_deterministic %.1f us\n",
      r.rows(), a.policy.c_str(), a.method.c_str(), a.out.c_str(), mlp_us, torch_us);
  return 0;
}

}  // namespace
}  // namespace tandem

int main(int argc, char** argv) {
  try {
    return tandem::run(tandem::parse(argc, argv));
  } catch (const tandem::UserError& e) {
    std::fprintf(stderr, "onnx_record: error: %s\n", e.what());
    return 2;
  }
}
