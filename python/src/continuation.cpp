// coulomb2d._core._continue: a branch of periodic orbits followed in one scene parameter
// (coulomb2d::continuation, issue 16), the object of `coulomb2d continue --json`. The arguments
// are the command's flags, checked by the same function (continuation/continue_input.hpp): the
// same rules, the same messages but for the names (`rtol` for `--rtol`, `from_` for `--from`).
#include <pybind11/stl.h>

#include "convert.hpp"
#include "coulomb2d/continuation/branch_json.hpp"
#include "coulomb2d/continuation/continue_input.hpp"
#include "coulomb2d/continuation/orbit_branch.hpp"

namespace coulomb2d::python {

void bind_continuation(py::module_& m) {
  m.def(
      "_continue",
      [](const SceneDoc& d, std::vector<std::string> keys, std::optional<double> from,
         std::optional<double> to, std::optional<double> step, std::optional<double> rtol,
         long long max_points) {
        continuation::ContinueArguments a;
        a.keys = std::move(keys);
        a.from = from;
        a.to = to;
        a.step = step;
        a.rtol = rtol;
        a.max_points = max_points;
        a.prefix = ""; // Python keywords: "<dict>: rtol 0.001: must be ..."
        a.from_name = "from_";
        a.max_points_name = "max_points";
        // The scene's text, name and overrides: every point is read as d.read() reads the scene.
        const continuation::ContinueInput in = continuation::continue_input(
            [&](const std::vector<std::string>& k, const std::string& flag) {
              return sweep::scene_axis(d.text, d.name, k, flag, d.overrides);
            },
            a);
        continuation::OrbitBranch b;
        {
          py::gil_scoped_release nogil;
          b = continuation::continue_orbits([&in](double p) { return in.scene_at(p); }, in.options);
        }
        return to_python(continuation::branch_json(b, in.keys, in.options.from, in.options.to));
      },
      py::arg("scene"), py::kw_only(), py::arg("keys"), py::arg("from_"), py::arg("to"),
      py::arg("step") = py::none(), py::arg("rtol") = py::none(), py::arg("max_points") = 5000,
      "branch_json(continue_orbits(scene at p, options)): the object of `coulomb2d continue "
      "--json`, computed without the GIL");
}

} // namespace coulomb2d::python
