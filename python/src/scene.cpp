// coulomb2d._core.Scene: scenes read by the C++ reader (a file, or TOML text that the package
// renders from a dict or keyword arguments), and the overrides of `coulomb2d run`.
#include <pybind11/stl.h>

#include <cmath>
#include <sstream>

#include "convert.hpp"
#include "coulomb2d/scene_file.hpp"

namespace coulomb2d::python {

namespace {

// The name of the scene in messages, as the file reader writes it.
std::string label(const Scene& s) {
  return s.source.empty() ? std::string("<scene>") : s.source.string();
}

[[noreturn]] void bad_choice(const Scene& s, const char* key, const std::string& given,
                             const std::vector<std::string>& allowed) {
  std::string list;
  for (const std::string& a : allowed) list += (list.empty() ? "\"" : ", \"") + a + "\"";
  std::string message =
      label(s) + ": " + key + " = \"" + given + "\" (override): must be one of " + list;
  if (const auto hint = closest_match(given, allowed)) message += "; did you mean '" + *hint + "'?";
  throw SceneError(s.source.string(), key, message, "one of " + list);
}

} // namespace

Scene with_overrides(const Scene& base, const Overrides& o) {
  Scene scene = base;
  // The order and the rules of app/run_command.cpp: --model moreau is the exact law by
  // Moreau-Jean; another model resets the method to automatic; then --method, then the numbers.
  if (o.model) {
    if (*o.model == "moreau") {
      scene.run.model = Model::exact;
      scene.run.method = Method::moreau;
    } else if (const auto m = parse_model(*o.model)) {
      if (*m != scene.run.model) scene.run.method = Method::automatic;
      scene.run.model = *m;
    } else {
      bad_choice(scene, "run.model", *o.model, {"xia", "xia-isotropic", "exact", "moreau"});
    }
  }
  if (o.method) {
    const auto m = parse_method(*o.method);
    if (!m)
      bad_choice(scene, "run.method", *o.method,
                 {"auto", "dopri5", "rk4", "rosenbrock4", "event", "moreau"});
    scene.run.method = *m;
  }
  if (o.alpha) scene.run.alpha = *o.alpha;
  if (o.dt) scene.run.dt = *o.dt;
  if (o.rtol) scene.run.rtol = *o.rtol;
  if (o.atol) scene.run.atol = *o.atol;
  if (o.periods) scene.run.periods = *o.periods;
  if (o.duration) scene.run.duration = *o.duration;
  validate_scene(scene); // the overrides obey the scene rules too
  return scene;
}

void bind_scene(py::module_& m) {
  py::class_<Scene>(m, "Scene",
                    "A validated scene (read with coulomb2d.load or built with coulomb2d.scene).")
      .def_static(
          "_read", [](const py::bytes& path) { return read_scene(std::string(path)); },
          py::arg("path"), "read_scene(path): the file reader of `coulomb2d run`")
      .def_static(
          "_parse",
          [](const std::string& toml_text, const py::bytes& name) {
            return parse_scene(toml_text, std::string(name));
          },
          py::arg("toml_text"), py::arg("name"),
          "parse_scene(text, name): the same reader on TOML text; name stands for the file")
      .def_property_readonly("title", [](const Scene& s) { return text(s.title); })
      .def_property_readonly("source", [](const Scene& s) { return file_name(s.source.string()); })
      .def_property_readonly("model",
                             [](const Scene& s) { return std::string(to_string(s.run.model)); })
      .def_property_readonly(
          "method", [](const Scene& s) { return std::string(to_string(effective_method(s.run))); })
      .def_property_readonly("alpha", [](const Scene& s) { return s.run.alpha; })
      .def_property_readonly(
          "system",
          [](const Scene& s) {
            py::dict d;
            d["xi_x"] = s.system.xi_x;
            d["xi_y"] = s.system.xi_y;
            d["mu_s"] = s.system.mu_s;
            d["mu_k"] = s.system.mu_k;
            return d;
          },
          "The system of Eqs. (10)-(12): xi_x, xi_y, mu_s, mu_k")
      .def_property_readonly(
          "start",
          [](const Scene& s) {
            return py::make_tuple(s.start[0], s.start[1], s.start[2], s.start[3]);
          },
          "The start state (x, y, x', y')")
      .def_property_readonly(
          "period", [](const Scene& s) { return statistics_period(s); },
          "The statistics period T (None when the forcing has no common period)")
      .def_property_readonly(
          "duration", [](const Scene& s) { return run_duration(s); },
          "The run length in time units")
      .def(
          "with_overrides",
          [](const Scene& s, std::optional<std::string> model, std::optional<std::string> method,
             std::optional<double> alpha, std::optional<double> dt, std::optional<double> rtol,
             std::optional<double> atol, std::optional<double> periods,
             std::optional<double> duration) {
            return with_overrides(
                s, {std::move(model), std::move(method), alpha, dt, rtol, atol, periods, duration});
          },
          py::kw_only(), py::arg("model") = py::none(), py::arg("method") = py::none(),
          py::arg("alpha") = py::none(), py::arg("dt") = py::none(), py::arg("rtol") = py::none(),
          py::arg("atol") = py::none(), py::arg("periods") = py::none(),
          py::arg("duration") = py::none(),
          "A copy with the overrides of `coulomb2d run` (--model, --method, --alpha, ...), "
          "validated by the scene rules")
      .def("__repr__", [](const Scene& s) {
        std::ostringstream o;
        o << "<coulomb2d.Scene " << label(s) << ": model " << to_string(s.run.model) << ", "
          << run_duration(s) << " time units>";
        return text(o.str());
      });
}

} // namespace coulomb2d::python
