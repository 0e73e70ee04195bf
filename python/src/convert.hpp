#pragma once
// Shared pieces of the bindings: C++ strings and JSON to Python objects, the scenes.
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/solution.hpp"

namespace coulomb2d::python {

namespace py = pybind11;

/// A C++ string as a Python str; bytes that are not UTF-8 (a Latin-1 file name) become U+FFFD.
py::str text(const std::string& s);
/// A file name as Python spells it (os.fsdecode: undecodable bytes as surrogate escapes).
py::str file_name(const std::string& s);

/// The JSON value as Python objects (dict, list, str, int, float, bool, None), read as
/// json.loads(j.dump()) reads it: a non-finite number is None, as dump() writes it as null.
py::object to_python(const nlohmann::json& j);

/// A scene as the module holds it: the validated Scene and what it was read from (the TOML text,
/// the name that stands for the file, the overrides applied), so that more overrides go through
/// the scene reader again (scene_file.hpp, SceneOverride), as the command's flags do: one set of
/// rules for flags and keywords, validated once.
struct SceneDoc {
  Scene scene;
  std::string text;
  std::string name;
  SceneOverrides overrides;
  /// parse_scene(text, name, overrides + more). Throws SceneError.
  Scene read(const SceneOverrides& more = {}) const;
  /// A copy with `more` overrides applied after these (a later value of a key wins).
  SceneDoc with(const SceneOverrides& more) const;
};

/// The samples' t, x, y, vx, vy as float64 arrays, put into d under those names in that order.
void put_state_columns(py::dict& d, const std::vector<Sample>& s);
/// The samples' modes as an int8 array (0 slip, 1 stick).
py::object mode_column(const std::vector<Sample>& s);

void bind_scene(py::module_& m);
void bind_solve(py::module_& m);
void bind_reference(py::module_& m);
void bind_orbit(py::module_& m);
void bind_sweep(py::module_& m);

} // namespace coulomb2d::python
