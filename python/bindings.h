#pragma once
// Shared pieces of the Python module tandem (python/tandem_module.cpp: the vector env; python/policy_bindings.cpp:
// policies, evaluation and the throughput reference): input paths, configs, argument checks, numpy views.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config/config.h"

namespace tandem::python {

namespace py = pybind11;

/// An input file as given when it exists there, else the same relative path inside the source tree the module was
/// built from (as the CLI resolves configs, scenarios and models), else as given (its loader then names it).
std::string resolve_input(const std::string& path);
/// load_config of resolve_input(path) with `overrides` (KEY=VALUE, as the CLI's --set) and the locomotion policy
/// resolved like the CLI does; a bad file or value is a UserError (Python: ValueError).
Config load_python_config(const std::string& path, const std::vector<std::string>& overrides);
/// A whole number of `name` in [lo, hi], else a UserError naming it and the value.
void check_range(const char* name, std::int64_t value, std::int64_t lo, std::int64_t hi);
/// `obj` as a C-contiguous float32 array with `cols` columns: shape (rows, cols), or (cols,) when `allow_1d`
/// (then rows = 1). A non-floating dtype is a TypeError, a wrong shape a ValueError; both name what was given.
py::array_t<float, py::array::c_style> float_rows(const py::handle& obj, const char* name, int rows, int cols,
                                                  bool allow_1d);

/// A read-only numpy array over `data` (not copied), kept valid by `base` (the owner of the buffer).
template <class T>
py::array readonly_view(const T* data, std::vector<py::ssize_t> shape, const py::handle& base,
                        const py::dtype& dtype = py::dtype::of<T>()) {
  py::array a(dtype, std::move(shape), {}, data, base);
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return a;
}

/// Registers the VecEnv class (python/tandem_module.cpp).
void bind_vec_env(py::module_& m);
/// Registers Policy, load_policy, scripted_policy, evaluate and _cpp_step_rate (python/policy_bindings.cpp).
void bind_policies(py::module_& m);

}  // namespace tandem::python
