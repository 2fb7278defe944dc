// The Python module's policies (a .pt checkpoint through rl/ppo.h, a frozen .mlp actor through core/mlp.h, the
// scripted controller), `evaluate` (the dict of `tandem eval --json`, from eval_result_json) and the C++
// throughput reference of benchmarks/python_env.py.
#include <fmt/format.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "core/error.h"
#include "core/mlp.h"
#include "env/episode_source.h"
#include "env/observation.h"
#include "env/scripted.h"
#include "env/vec_env.h"
#include "eval/evaluate.h"
#include "rl/ppo.h"
#include "scenarios/scenario.h"
#include "train/trainer.h"

namespace tandem::python {
namespace {

/// A deterministic controller behind one batched call: obs (n, obs_dim) -> actions (n, action_dim).
class PyPolicy {
 public:
  std::string kind;  ///< ppo, mappo, mlp or scripted
  std::string path;  ///< the file it was loaded from ("" for scripted)
  int obs_dim = 0, action_dim = 0;
  BatchPolicy fn;

  /// Actions for one observation (obs_dim,) -> (action_dim,), or a batch (n, obs_dim) -> (n, action_dim).
  py::array_t<float> act(const py::handle& obs) const {
    const auto o = float_rows(obs, "obs", -1, obs_dim, true);
    const int n = o.ndim() == 1 ? 1 : static_cast<int>(o.shape(0));
    py::array_t<float> a =
        o.ndim() == 1 ? py::array_t<float>({action_dim})
                      : py::array_t<float>({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(action_dim)});
    float* out = a.mutable_data();
    {
      py::gil_scoped_release nogil;
      if (n > 0) fn(o.data(), out, n);
    }
    return a;
  }

  std::shared_ptr<Ppo> ppo;
  std::shared_ptr<MlpPolicy> mlp;
  std::shared_ptr<ScriptedController> scripted;
};

std::shared_ptr<PyPolicy> make_scripted(const Config& cfg, double L) {
  auto p = std::make_shared<PyPolicy>();
  const ObsLayout layout = ObsLayout::from_config(cfg.observation);
  p->kind = "scripted";
  p->obs_dim = layout.dim();
  p->action_dim = ObsLayout::kActionDim;
  p->scripted = std::make_shared<ScriptedController>(cfg.scripted, layout, cfg.action, L);
  p->fn = [c = p->scripted, dim = p->obs_dim](const float* obs, float* act, int n) {
    for (int i = 0; i < n; ++i) {
      const auto a = c->act(obs + static_cast<std::size_t>(i) * dim);
      std::copy(a.begin(), a.end(), act + 6 * i);
    }
  };
  return p;
}

std::shared_ptr<PyPolicy> load_ppo(const Config& cfg, const std::string& path, const std::string& method) {
  auto p = std::make_shared<PyPolicy>();
  p->kind = method;
  p->path = path;
  const PolicySpec spec = carry_policy_spec(cfg, method);
  PpoConfig pc = carry_ppo_config(cfg, method);
  pc.num_threads = 1;
  p->ppo = std::make_shared<Ppo>(pc, spec, 1, 0);
  p->ppo->load(path);
  p->obs_dim = spec.obs_dim;
  p->action_dim = spec.action_dim;
  p->fn = [q = p->ppo](const float* obs, float* act, int n) { q->act_deterministic(obs, act, n); };
  return p;
}

std::shared_ptr<PyPolicy> load_any(const std::string& given, const std::string& config,
                                   const std::optional<std::string>& method,
                                   const std::vector<std::string>& overrides) {
  const std::string path = resolve_input(given);
  if (method && *method != "ppo" && *method != "mappo" && *method != "mlp")
    throw UserError(fmt::format("method must be ppo, mappo or mlp, got '{}'", *method));
  const bool mlp = method ? *method == "mlp" : std::filesystem::path(path).extension() == ".mlp";
  if (mlp) {
    auto p = std::make_shared<PyPolicy>();
    p->kind = "mlp";
    p->path = path;
    p->mlp = std::make_shared<MlpPolicy>(MlpPolicy::load(path));
    p->obs_dim = p->mlp->obs_dim();
    p->action_dim = p->mlp->action_dim();
    p->fn = [q = p->mlp, od = p->obs_dim, ad = p->action_dim](const float* obs, float* act, int n) {
      for (int i = 0; i < n; ++i)
        q->act(obs + static_cast<std::size_t>(i) * od, act + static_cast<std::size_t>(i) * ad);
    };
    return p;
  }
  const Config cfg = load_python_config(config, overrides);
  if (method) return load_ppo(cfg, path, *method);
  try {
    return load_ppo(cfg, path, "ppo");
  } catch (const UserError& centralized) {
    try {
      return load_ppo(cfg, path, "mappo");  // the decentralized actor's layout id ends in :mappo
    } catch (const UserError&) {
      throw UserError(centralized.what());
    }
  }
}

/// evaluate(): `policy` is a Policy, a checkpoint path, "scripted", or a Python callable obs (n, d) -> (n, 6).
py::object run_evaluate(const std::string& scenario_path, const py::object& policy, const std::string& config,
                        int trials, std::int64_t seed, std::optional<double> duration, std::optional<int> threads,
                        const std::vector<std::string>& overrides) {
  check_range("trials", trials, 1, 100000);
  check_range("seed", seed, 0, 2147483647);
  if (threads) check_range("threads", *threads, 1, 256);
  if (duration && !(*duration >= kMinScenarioDuration && *duration <= kMaxScenarioDuration))
    throw UserError(
        fmt::format("duration must be in [{}, {}] s, got {}", kMinScenarioDuration, kMaxScenarioDuration, *duration));
  const Config cfg = load_python_config(config, overrides);
  Scenario sc = load_scenario(resolve_input(scenario_path));
  if (duration) sc.duration_s = *duration;
  std::shared_ptr<PyPolicy> p;
  BatchPolicy fn;
  std::string method;
  if (py::isinstance<py::str>(policy)) {
    const std::string s = policy.cast<std::string>();
    p = s == "scripted" ? make_scripted(cfg, sc.bar_length.value_or(cfg.system.L)) : load_any(s, config, {}, overrides);
  } else if (py::isinstance<PyPolicy>(policy)) {
    p = policy.cast<std::shared_ptr<PyPolicy>>();
  } else if (PyCallable_Check(policy.ptr())) {
    const int dim = ObsLayout::from_config(cfg.observation).dim();
    method = "python";
    fn = [policy, dim](const float* obs, float* act, int n) {
      py::gil_scoped_acquire gil;
      const py::array_t<float> o({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(dim)}, obs);
      const auto a = float_rows(policy(o), "the policy's actions", n, 6, false);
      std::copy_n(a.data(), static_cast<std::size_t>(n) * 6, act);
    };
  } else {
    throw py::type_error("policy must be a tandem.Policy, a checkpoint path, 'scripted' or a callable");
  }
  if (p) {
    const int dim = ObsLayout::from_config(cfg.observation).dim();
    if (p->obs_dim != dim || p->action_dim != 6)
      throw UserError(fmt::format("policy {} maps {} -> {} values; this config's carrying task needs {} -> 6", p->path,
                                  p->obs_dim, p->action_dim, dim));
    fn = p->fn;
    method = p->kind == "mlp" ? "ppo" : p->kind;
  }
  std::string text;
  {
    py::gil_scoped_release nogil;
    EvalResult r =
        evaluate(cfg, sc, fn, method, trials, static_cast<std::uint64_t>(seed), threads.value_or(cfg.num_threads));
    r.decisions_per_s = measure_decision_rate(cfg, sc, fn, 2000);
    text = eval_json(r);
  }
  return py::module_::import("json").attr("loads")(text);
}

/// High-level env steps per second of a C++ VecEnv built as tandem.VecEnv builds it, stepped with `actions`
/// (steps, num_envs, 6) after one warm-up step, with no Python in the loop: benchmarks/python_env.py's reference.
double cpp_step_rate(const std::string& config, std::optional<std::string> scenario, int num_envs,
                     std::optional<std::int64_t> seed, std::optional<int> threads, const py::handle& actions,
                     const std::vector<std::string>& overrides) {
  check_range("num_envs", num_envs, 1, 65536);
  const py::array_t<float, py::array::c_style | py::array::forcecast> a =
      py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(actions);
  if (!a || a.ndim() != 3 || a.shape(1) != num_envs || a.shape(2) != 6 || a.shape(0) < 2)
    throw py::value_error(fmt::format("actions must have shape (steps >= 2, {}, 6)", num_envs));
  Config cfg = load_python_config(config, overrides);
  const int steps = static_cast<int>(a.shape(0));
  py::gil_scoped_release nogil;
  std::shared_ptr<const EpisodeSource> source;
  if (scenario)
    source = std::make_shared<const ScenarioSource>(cfg, load_scenario(resolve_input(*scenario)));
  else
    source = std::make_shared<const CurriculumSource>(cfg, cfg.seed);
  if (seed) cfg.seed = static_cast<std::uint64_t>(*seed);
  VecEnv venv(cfg, source, num_envs, threads.value_or(cfg.num_threads));
  venv.reset();
  const std::size_t per_step = static_cast<std::size_t>(num_envs) * 6;
  venv.step(a.data());
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 1; s < steps; ++s) venv.step(a.data() + per_step * s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return static_cast<double>(num_envs) * (steps - 1) / wall;
}

}  // namespace

void bind_policies(py::module_& m) {
  py::class_<PyPolicy, std::shared_ptr<PyPolicy>>(m, "Policy", "a deterministic controller: act(obs) -> actions")
      .def("act", &PyPolicy::act, py::arg("obs"),
           "Deterministic actions: (obs_dim,) -> (action_dim,) or (n, obs_dim) -> (n, action_dim), float32.")
      .def("__call__", &PyPolicy::act, py::arg("obs"))
      .def_readonly("kind", &PyPolicy::kind)
      .def_readonly("path", &PyPolicy::path)
      .def_readonly("obs_dim", &PyPolicy::obs_dim)
      .def_readonly("action_dim", &PyPolicy::action_dim)
      .def("__repr__", [](const PyPolicy& p) {
        return fmt::format("tandem.Policy(kind='{}', path='{}', obs_dim={}, action_dim={})", p.kind, p.path, p.obs_dim,
                           p.action_dim);
      });
  m.def(
      "load_policy",
      [](const std::string& path, const std::string& config, std::optional<std::string> method,
         const std::vector<std::string>& overrides) { return load_any(path, config, method, overrides); },
      py::arg("path"), py::arg("config") = "configs/paper.yaml", py::arg("method") = py::none(),
      py::arg("overrides") = std::vector<std::string>{},
      "A checkpoint (.pt: ppo or mappo, told apart by its layout) or a frozen actor (.mlp) as a Policy.");
  m.def(
      "scripted_policy",
      [](const std::string& config, std::optional<double> bar_length, const std::vector<std::string>& overrides) {
        const Config cfg = load_python_config(config, overrides);
        if (bar_length && !(*bar_length >= kMinBarLength && *bar_length <= kMaxBarLength))
          throw UserError(
              fmt::format("bar_length must be in [{}, {}] m, got {}", kMinBarLength, kMaxBarLength, *bar_length));
        return make_scripted(cfg, bar_length.value_or(cfg.system.L));
      },
      py::arg("config") = "configs/paper.yaml", py::arg("bar_length") = py::none(),
      py::arg("overrides") = std::vector<std::string>{}, "The scripted demo controller of `tandem rollout`.");
  m.def("evaluate", &run_evaluate, py::arg("scenario"), py::arg("policy"), py::arg("config") = "configs/paper.yaml",
        py::arg("trials") = 100, py::arg("seed") = 0, py::arg("duration") = py::none(), py::arg("threads") = py::none(),
        py::arg("overrides") = std::vector<std::string>{},
        "`tandem eval --json` as a dict: the policy over seeded trials of a scenario.");
  m.def("_cpp_step_rate", &cpp_step_rate, py::arg("config"), py::arg("scenario"), py::arg("num_envs"), py::arg("seed"),
        py::arg("threads"), py::arg("actions"), py::arg("overrides") = std::vector<std::string>{});
}

}  // namespace tandem::python
