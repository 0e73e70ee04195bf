// coulomb2d._core.Scene: scenes read by the C++ reader (a file, or TOML text that the package
// renders from a dict or keyword arguments), and the overrides of `coulomb2d run` applied by the
// same reader (SceneOverride), as the command applies its flags.
#include <pybind11/stl.h>

#include <sstream>

#include "convert.hpp"

namespace coulomb2d::python {

Scene SceneDoc::read(const SceneOverrides& more) const {
  SceneOverrides all = overrides;
  all.insert(all.end(), more.begin(), more.end());
  return parse_scene(text, name, all);
}

SceneDoc SceneDoc::with(const SceneOverrides& more) const {
  SceneDoc d = *this;
  d.scene = read(more);
  d.overrides.insert(d.overrides.end(), more.begin(), more.end());
  return d;
}

namespace {

// The name of the scene in messages, as the file reader writes it.
std::string label(const Scene& s) {
  return s.source.empty() ? std::string("<scene>") : s.source.string();
}

SceneDoc read_file(const std::string& path) {
  SceneDoc d;
  d.text = read_scene_text(path);
  d.name = path;
  d.scene = d.read();
  return d;
}

SceneDoc parse_text(std::string toml_text, std::string name) {
  SceneDoc d;
  d.text = std::move(toml_text);
  d.name = std::move(name);
  d.scene = d.read();
  return d;
}

} // namespace

void bind_scene(py::module_& m) {
  py::class_<SceneDoc>(
      m, "Scene", "A validated scene (read with coulomb2d.load or built with coulomb2d.scene).")
      .def_static(
          "_read", [](const py::bytes& path) { return read_file(std::string(path)); },
          py::arg("path"), "read_scene(path): the file reader of `coulomb2d run`")
      .def_static(
          "_parse",
          [](const std::string& toml_text, const py::bytes& name) {
            return parse_text(toml_text, std::string(name));
          },
          py::arg("toml_text"), py::arg("name"),
          "parse_scene(text, name): the same reader on TOML text; name stands for the file")
      .def_property_readonly("title", [](const SceneDoc& d) { return text(d.scene.title); })
      .def_property_readonly("source",
                             [](const SceneDoc& d) { return file_name(d.scene.source.string()); })
      .def_property_readonly(
          "model", [](const SceneDoc& d) { return std::string(to_string(d.scene.run.model)); })
      .def_property_readonly(
          "method",
          [](const SceneDoc& d) { return std::string(to_string(effective_method(d.scene.run))); })
      .def_property_readonly("alpha", [](const SceneDoc& d) { return d.scene.run.alpha; })
      .def_property_readonly(
          "system",
          [](const SceneDoc& d) {
            py::dict r;
            r["xi_x"] = d.scene.system.xi_x;
            r["xi_y"] = d.scene.system.xi_y;
            r["mu_s"] = d.scene.system.mu_s;
            r["mu_k"] = d.scene.system.mu_k;
            return r;
          },
          "The system of Eqs. (10)-(12): xi_x, xi_y, mu_s, mu_k")
      .def_property_readonly(
          "start",
          [](const SceneDoc& d) {
            const State& s = d.scene.start;
            return py::make_tuple(s[0], s[1], s[2], s[3]);
          },
          "The start state (x, y, x', y')")
      .def_property_readonly(
          "period", [](const SceneDoc& d) { return statistics_period(d.scene); },
          "The statistics period T (None when the forcing has no common period)")
      .def_property_readonly(
          "duration", [](const SceneDoc& d) { return run_duration(d.scene); },
          "The run length in time units")
      .def_property_readonly(
          "toml_text", [](const SceneDoc& d) { return text(d.text); },
          "The TOML text the scene was read from (before the overrides)")
      .def_property_readonly(
          "overrides",
          [](const SceneDoc& d) {
            py::dict r;
            for (const SceneOverride& o : d.overrides)
              r[text(o.key)] = std::visit([](const auto& v) { return py::cast(v); }, o.value);
            return r;
          },
          "The overrides applied, by dotted key (a later value of a key replaces an earlier one)")
      .def(
          "with_overrides",
          [](const SceneDoc& d, std::optional<std::string> model, std::optional<std::string> method,
             std::optional<double> alpha, std::optional<double> dt, std::optional<double> rtol,
             std::optional<double> atol, std::optional<double> periods,
             std::optional<double> duration) {
            // The flags of `coulomb2d run` (app/run_command.cpp) by their keys; a message names
            // the keyword: "fig6.toml: alpha = -3 (run.alpha): must be ...".
            SceneOverrides o;
            if (model) o.push_back({"run.model", *model, "model", *model});
            if (method) o.push_back({"run.method", *method, "method", *method});
            for (auto [key, name, v] : {std::tuple{"run.alpha", "alpha", alpha},
                                        {"run.dt", "dt", dt},
                                        {"run.rtol", "rtol", rtol},
                                        {"run.atol", "atol", atol},
                                        {"run.periods", "periods", periods},
                                        {"run.duration", "duration", duration}})
              if (v) o.push_back({key, *v, name});
            return d.with(o);
          },
          py::kw_only(), py::arg("model") = py::none(), py::arg("method") = py::none(),
          py::arg("alpha") = py::none(), py::arg("dt") = py::none(), py::arg("rtol") = py::none(),
          py::arg("atol") = py::none(), py::arg("periods") = py::none(),
          py::arg("duration") = py::none(),
          "A copy with the overrides of `coulomb2d run` (--model, --method, --alpha, ...), put "
          "into the scene's TOML and read again by the scene reader, as the command does")
      .def("__repr__", [](const SceneDoc& d) {
        std::ostringstream o;
        o << "<coulomb2d.Scene " << label(d.scene) << ": model " << to_string(d.scene.run.model)
          << ", " << run_duration(d.scene) << " time units>";
        return text(o.str());
      });
}

} // namespace coulomb2d::python
