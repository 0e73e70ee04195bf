#pragma once
// Shared pieces of the bindings: C++ strings and JSON to Python objects, the scene overrides.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "coulomb2d/scene.hpp"

namespace coulomb2d::python {

namespace py = pybind11;

/// A C++ string as a Python str; bytes that are not UTF-8 (a Latin-1 file name) become U+FFFD.
py::str text(const std::string& s);
/// A file name as Python spells it (os.fsdecode: undecodable bytes as surrogate escapes).
py::str file_name(const std::string& s);

/// The JSON value as Python objects (dict, list, str, int, float, bool, None), read as
/// json.loads(j.dump()) reads it: a non-finite number is None, as dump() writes it as null.
py::object to_python(const nlohmann::json& j);

/// The overrides of `coulomb2d run` (--model, --method, --alpha, ...), None for "not given".
struct Overrides {
  std::optional<std::string> model, method;
  std::optional<double> alpha, dt, rtol, atol, periods, duration;
};
/// The scene with the overrides applied as `coulomb2d run` applies its flags
/// (app/run_command.cpp), then validated by validate_scene (throws SceneError).
Scene with_overrides(const Scene&, const Overrides&);

void bind_scene(py::module_& m);
void bind_solve(py::module_& m);
void bind_reference(py::module_& m);

} // namespace coulomb2d::python
