// The Python module tandem's native part (_tandem): the vector environment over src/env/vec_env.h with a
// Gymnasium-shaped API (docs/python.md), and the shared helpers of python/bindings.h. UserError -> ValueError.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.h"
#include "core/error.h"
#include "core/io.h"
#include "core/text.h"
#include "env/episode_source.h"
#include "env/memory_budget.h"
#include "env/terminations.h"
#include "env/vec_env.h"
#include "scenarios/scenario.h"

namespace tandem::python {

std::string resolve_input(const std::string& path) { return resolve_input_path(path, TANDEM_SOURCE_DIR); }

Config load_python_config(const std::string& path, const std::vector<std::string>& overrides) {
  Config cfg = load_config(resolve_input(path), overrides);
  cfg.locomotion.policy = resolve_input(cfg.locomotion.policy);
  return cfg;
}

void check_range(const char* name, std::int64_t value, std::int64_t lo, std::int64_t hi) {
  if (value < lo || value > hi) throw UserError(fmt::format("{} must be in [{}, {}], got {}", name, lo, hi, value));
}

py::array_t<float, py::array::c_style> float_rows(const py::handle& obj, const char* name, int rows, int cols,
                                                  bool allow_1d) {
  py::array a = py::array::ensure(obj);
  if (!a) throw py::type_error(fmt::format("{} must be a numpy array of floats", name));
  if (a.dtype().kind() != 'f')
    throw py::type_error(
        fmt::format("{} must be a float array (float32), got dtype {}", name, std::string(py::str(a.dtype()))));
  const bool ok = (a.ndim() == 2 && a.shape(1) == cols && (rows < 0 || a.shape(0) == rows)) ||
                  (allow_1d && a.ndim() == 1 && a.shape(0) == cols && rows <= 1);
  if (!ok) {
    std::string shape;
    for (py::ssize_t k = 0; k < a.ndim(); ++k) shape += (k ? ", " : "") + std::to_string(a.shape(k));
    if (a.ndim() == 1) shape += ",";
    const std::string want = rows < 0 ? fmt::format("(n, {})", cols) : fmt::format("({}, {})", rows, cols);
    throw py::value_error(fmt::format("{} must have shape {}{}, got ({})", name, want,
                                      allow_1d ? fmt::format(" or ({},)", cols) : "", shape));
  }
  return py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(a);
}

namespace {

/// The bound vector env: a VecEnv plus the buffers of the step's extra outputs. Every array it returns is a
/// read-only view of these C++ buffers, overwritten by the next step() or reset() (docs/python.md, "Aliasing").
class PyVecEnv {
 public:
  PyVecEnv(const std::string& config, int num_envs, std::optional<std::int64_t> seed,
           std::optional<std::string> scenario, std::optional<int> threads, const std::vector<std::string>& overrides) {
    check_range("num_envs", num_envs, 1, 65536);
    if (seed) check_range("seed", *seed, 0, 2147483647);
    if (threads) check_range("threads", *threads, 1, 256);
    cfg_ = load_python_config(config, overrides);
    if (scenario) {
      source_ = std::make_shared<const ScenarioSource>(cfg_, load_scenario(resolve_input(*scenario)));
    } else {
      source_ = std::make_shared<const CurriculumSource>(cfg_, cfg_.seed);  // the config's terrain, as training
    }
    if (seed) cfg_.seed = static_cast<std::uint64_t>(*seed);  // env i: rng seed + i
    const std::size_t env_bytes = carry_envs_bytes(cfg_, *source_, num_envs);
    require_memory(env_bytes, fmt::format("VecEnv(num_envs={})", num_envs),
                   fmt::format("{:.0f} KiB per env", env_bytes / 1024.0 / num_envs));
    venv_ = std::make_unique<VecEnv>(cfg_, source_, num_envs, threads.value_or(cfg_.num_threads));
    const std::size_t n = static_cast<std::size_t>(num_envs);
    num_terms_ = static_cast<int>(venv_->env(0).reward_terms().size());
    terminated_.assign(n, 0);
    success_.assign(n, 0);
    end_reason_.assign(n, 0);
    levels_.assign(n, 0);
    terms_.assign(n * num_terms_, 0.0f);
    update_levels();
  }

  int num_envs() const { return venv_->num_envs(); }
  int obs_dim() const { return venv_->obs_dim(); }
  const Config& config() const { return cfg_; }
  const EpisodeSource& source() const { return *source_; }
  VecEnv& venv() { return *venv_; }

  py::array observations(const py::handle& self) const {
    return readonly_view(venv_->observations(), {num_envs(), obs_dim()}, self);
  }

  py::array reset(const py::handle& self) {
    Busy busy(busy_);
    {
      py::gil_scoped_release nogil;
      venv_->reset();
    }
    venv_->drain_episode_logs();
    std::fill(terminated_.begin(), terminated_.end(), 0);
    update_levels();
    return observations(self);
  }

  py::tuple step(const py::handle& self, const py::handle& actions) {
    const auto a = float_rows(actions, "actions", num_envs(), VecEnv::action_dim(), false);
    Busy busy(busy_);
    {
      py::gil_scoped_release nogil;
      venv_->step(a.data());
    }
    const int n = num_envs();
    const std::uint8_t* dones = venv_->dones();
    const std::uint8_t* time_outs = venv_->time_outs();
    std::fill(success_.begin(), success_.end(), 0);
    std::fill(end_reason_.begin(), end_reason_.end(), 0);
    for (int i = 0; i < n; ++i) {
      terminated_[i] = dones[i] && !time_outs[i];
      const std::vector<double>& t = venv_->env(i).last_terms();
      for (int k = 0; k < num_terms_; ++k)
        terms_[static_cast<std::size_t>(i) * num_terms_ + k] = static_cast<float>(t[k]);
    }
    update_levels();
    py::list episodes;
    for (const EpisodeLog& log : venv_->drain_episode_logs()) {
      end_reason_[log.env_id] = static_cast<std::int8_t>(log.reason);
      success_[log.env_id] = log.success;
      py::dict term_sums;
      for (int k = 0; k < num_terms_; ++k) term_sums[py::str(venv_->env(0).reward_terms()[k].name)] = log.term_sums[k];
      episodes.append(py::dict(py::arg("env_id") = log.env_id, py::arg("level") = log.level,
                               py::arg("steps") = log.steps, py::arg("return") = log.episode_return,
                               py::arg("progress") = log.progress, py::arg("success") = log.success,
                               py::arg("end_reason") = end_reason_name(log.reason),
                               py::arg("contact_steps") = log.contact_steps, py::arg("term_sums") = term_sums));
    }
    const py::dtype b = py::dtype::of<bool>();
    py::dict infos(py::arg("reward_terms") = readonly_view(terms_.data(), {n, num_terms_}, self),
                   py::arg("level") = readonly_view(levels_.data(), {n}, self),
                   py::arg("end_reason") = readonly_view(end_reason_.data(), {n}, self),
                   py::arg("success") = readonly_view(success_.data(), {n}, self, b), py::arg("episodes") = episodes);
    return py::make_tuple(observations(self), readonly_view(venv_->rewards(), {n}, self),
                          readonly_view(terminated_.data(), {n}, self, b), readonly_view(time_outs, {n}, self, b),
                          infos);
  }

  py::array levels(const py::handle& self) const { return readonly_view(levels_.data(), {num_envs()}, self); }

  void set_levels(const py::handle& levels) {
    const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> l =
        py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(levels);
    if (!l || l.ndim() != 1 || l.shape(0) != num_envs())
      throw py::value_error(fmt::format("levels must be {} whole numbers, one per env", num_envs()));
    for (int i = 0; i < num_envs(); ++i) check_range("level", l.at(i), 0, source_->num_levels() - 1);
    Busy busy(busy_);
    for (int i = 0; i < num_envs(); ++i) venv_->env(i).set_level(static_cast<int>(l.at(i)));
    update_levels();
  }

  std::vector<std::string> reward_term_names() const {
    std::vector<std::string> names;
    for (const RewardTerm& t : venv_->env(0).reward_terms()) names.push_back(t.name);
    return names;
  }
  std::vector<double> reward_term_weights() const {
    std::vector<double> w;
    for (const RewardTerm& t : venv_->env(0).reward_terms()) w.push_back(t.weight);
    return w;
  }

 private:
  /// Marks the env busy for one call: a second thread stepping it meanwhile is an error, not a data race.
  struct Busy {
    explicit Busy(std::atomic<bool>& flag) : flag_(flag) {
      if (flag_.exchange(true)) throw std::runtime_error("this VecEnv is being stepped or reset by another thread");
    }
    ~Busy() { flag_ = false; }
    std::atomic<bool>& flag_;
  };
  void update_levels() {
    for (int i = 0; i < num_envs(); ++i) levels_[i] = venv_->env(i).level();
  }

  Config cfg_;
  std::shared_ptr<const EpisodeSource> source_;
  std::unique_ptr<VecEnv> venv_;
  int num_terms_ = 0;
  std::vector<std::uint8_t> terminated_, success_;
  std::vector<std::int8_t> end_reason_;
  std::vector<std::int32_t> levels_;
  std::vector<float> terms_;
  std::atomic<bool> busy_{false};
};

std::vector<std::string> end_reason_names() {
  std::vector<std::string> names;
  for (int r = 0; r <= static_cast<int>(EndReason::kFall); ++r)
    names.push_back(end_reason_name(static_cast<EndReason>(r)));
  return names;
}

/// The C++ env of the Python object `self`. One whose constructor failed has none (pybind11 would hand a method
/// uninitialised memory): a ValueError then, for every method and property alike.
PyVecEnv& env_of(py::handle self) {
  auto* inst = reinterpret_cast<py::detail::instance*>(self.ptr());
  const py::detail::value_and_holder vh = inst->get_value_and_holder(py::detail::get_type_info(typeid(PyVecEnv)));
  if (!vh.holder_constructed()) throw py::value_error("this VecEnv was not constructed (its constructor raised)");
  return *vh.value_ptr<PyVecEnv>();
}

/// A binding of `f(PyVecEnv&)` that checks the env exists first (env_of).
template <class F>
auto on_env(F f) {
  return [f](py::handle self) { return f(env_of(self)); };
}

}  // namespace

void bind_vec_env(py::module_& m) {
  py::class_<PyVecEnv>(m, "VecEnv", "N carrying envs stepped together in C++ (docs/python.md)")
      .def(py::init([](const std::string& config, int num_envs, std::optional<std::int64_t> seed,
                       std::optional<std::string> scenario, std::optional<int> threads,
                       const std::vector<std::string>& overrides) {
             py::gil_scoped_release nogil;  // building the curriculum takes a while
             return std::make_unique<PyVecEnv>(config, num_envs, seed, scenario, threads, overrides);
           }),
           py::arg("config") = "configs/paper.yaml", py::arg("num_envs") = 8, py::arg("seed") = py::none(),
           py::arg("scenario") = py::none(), py::arg("threads") = py::none(),
           py::arg("overrides") = std::vector<std::string>{})
      .def(
          "reset", [](py::object self) { return env_of(self).reset(self); },
          "Starts a new episode in every env; returns the observations (num_envs, obs_dim) float32.")
      .def(
          "step", [](py::object self, py::handle a) { return env_of(self).step(self, a); }, py::arg("actions"),
          "Steps every env with actions (num_envs, 6) float32; returns obs, reward, terminated, truncated, infos.")
      .def_property_readonly("observations", [](py::object self) { return env_of(self).observations(self); })
      .def_property_readonly("levels", [](py::object self) { return env_of(self).levels(self); })
      .def(
          "set_levels", [](py::handle self, py::handle levels) { env_of(self).set_levels(levels); }, py::arg("levels"),
          "Sets each env's curriculum level (next episode).")
      .def_property_readonly("num_envs", on_env([](const PyVecEnv& e) { return e.num_envs(); }))
      .def_property_readonly("obs_dim", on_env([](const PyVecEnv& e) { return e.obs_dim(); }))
      .def_property_readonly("action_dim", [](py::handle) { return VecEnv::action_dim(); })
      .def_property_readonly("num_threads", on_env([](PyVecEnv& e) { return e.venv().num_threads(); }))
      .def_property_readonly("action_low", on_env([](const PyVecEnv& e) { return e.config().action.v_min; }))
      .def_property_readonly("action_high", on_env([](const PyVecEnv& e) { return e.config().action.v_max; }))
      .def_property_readonly("reward_term_names", on_env([](const PyVecEnv& e) { return e.reward_term_names(); }))
      .def_property_readonly("reward_term_weights", on_env([](const PyVecEnv& e) { return e.reward_term_weights(); }))
      .def_property_readonly_static("end_reason_names", [](py::object) { return end_reason_names(); })
      .def_property_readonly("num_levels", on_env([](const PyVecEnv& e) { return e.source().num_levels(); }))
      .def_property_readonly("uses_curriculum", on_env([](const PyVecEnv& e) { return e.source().uses_curriculum(); }))
      .def_property_readonly("mean_level", on_env([](PyVecEnv& e) { return e.venv().mean_level(); }))
      .def_property_readonly("full_body", on_env([](const PyVecEnv& e) {
                               return e.config().locomotion.model == LocomotionFidelity::kFullBody;
                             }))
      .def_property_readonly("dt", on_env([](const PyVecEnv& e) { return 1.0 / e.config().sim.hl_rate_hz; }))
      .def_property_readonly("seed", on_env([](const PyVecEnv& e) { return e.config().seed; }))
      .def_property_readonly("invalid_action_resets",
                             on_env([](PyVecEnv& e) { return e.venv().invalid_action_resets(); }))
      .def_property_readonly("diverged_resets", on_env([](PyVecEnv& e) { return e.venv().diverged_resets(); }));
}

}  // namespace tandem::python

PYBIND11_MODULE(_tandem, m) {
  m.doc() = "tandem's native module: the carrying VecEnv, policies and evaluation (import tandem, not this)";
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const tandem::UserError& e) {
      PyErr_SetString(PyExc_ValueError, tandem::printable(e.what()).c_str());
    } catch (const std::filesystem::filesystem_error& e) {
      PyErr_SetString(PyExc_OSError, tandem::printable(e.what()).c_str());
    }
  });
  tandem::python::bind_vec_env(m);
  tandem::python::bind_policies(m);
}
