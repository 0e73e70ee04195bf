// The extension module coulomb2d._core (the package python/coulomb2d/ wraps it): SceneError,
// the string and JSON conversions, and the parts bound in scene.cpp, solve.cpp, orbit.cpp,
// sweep.cpp, continuation.cpp and reference.cpp.
#include <Python.h>

#include "convert.hpp"
#include "coulomb2d/scene_file.hpp"
#include "coulomb2d/version.hpp"

namespace coulomb2d::python {

void bind_continuation(py::module_& m); // continuation.cpp

py::str text(const std::string& s) {
  PyObject* o = PyUnicode_DecodeUTF8(s.data(), static_cast<Py_ssize_t>(s.size()), "replace");
  if (!o) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(o);
}

py::str file_name(const std::string& s) {
  PyObject* o = PyUnicode_DecodeFSDefaultAndSize(s.data(), static_cast<Py_ssize_t>(s.size()));
  if (!o) throw py::error_already_set();
  return py::reinterpret_steal<py::str>(o);
}

py::object to_python(const nlohmann::json& j) {
  using nlohmann::json;
  switch (j.type()) {
  case json::value_t::boolean:
    return py::bool_(j.get<bool>());
  case json::value_t::number_integer:
    return py::int_(j.get<std::int64_t>());
  case json::value_t::number_unsigned:
    return py::int_(j.get<std::uint64_t>());
  case json::value_t::number_float: {
    const double v = j.get<double>();
    return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
  }
  case json::value_t::string:
    return text(j.get_ref<const std::string&>());
  case json::value_t::array: {
    py::list l;
    for (const json& e : j) l.append(to_python(e));
    return l;
  }
  case json::value_t::object: {
    py::dict d;
    for (const auto& [k, v] : j.items()) d[text(k)] = to_python(v);
    return d;
  }
  default:
    return py::none();
  }
}

} // namespace coulomb2d::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace coulomb2d::python;
  m.doc() = "coulomb2d's C++ library (use the package coulomb2d, not this module)";
  m.attr("__version__") = coulomb2d::version.data();

  // SceneError(ValueError) with the key, file and allowed values of the C++ SceneError. The type
  // lives as long as the interpreter (a static handle, never released).
  static PyObject* scene_error =
      PyErr_NewExceptionWithDoc("coulomb2d.SceneError",
                                "Bad scene input. str(e) is the C++ message (FILE:LINE:COLUMN: KEY "
                                "...: what is allowed); e.key is the dotted TOML key, e.file the "
                                "scene's name, e.allowed what the key allows (may be empty).",
                                PyExc_ValueError, nullptr);
  if (!scene_error) throw py::error_already_set();
  m.attr("SceneError") = py::handle(scene_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const coulomb2d::SceneError& e) {
      py::object error = py::reinterpret_borrow<py::object>(scene_error)(text(e.what()));
      error.attr("key") = text(e.key());
      error.attr("file") = file_name(e.file());
      error.attr("allowed") = text(e.allowed());
      PyErr_SetObject(scene_error, error.ptr());
    }
  });

  bind_scene(m);
  bind_solve(m);
  bind_orbit(m);
  bind_sweep(m);
  bind_continuation(m);
  py::module_ ref = m.def_submodule("_reference", "The closed forms of coulomb2d::reference");
  bind_reference(ref);
}
