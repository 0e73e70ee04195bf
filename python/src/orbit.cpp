// coulomb2d._core._orbit: the periodic orbit of a scene and its stability (coulomb2d::orbits,
// issue 15), the fields of `coulomb2d orbit --json`. The arguments are the command's flags, read
// by the same function (orbits/orbit_input.hpp): the same rules, the same messages but for the
// name (`rtol` for `--rtol`).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <stdexcept>

#include "convert.hpp"
#include "coulomb2d/orbits/orbit_input.hpp"
#include "coulomb2d/orbits/orbit_json.hpp"
#include "coulomb2d/orbits/periodic_orbit.hpp"

namespace coulomb2d::python {

namespace {

// The orbit over one period from t0 (PeriodicOrbit::samples, the scene's own solver) as float64
// arrays t, x, y, vx, vy and mode (int8: 0 slip, 1 stick); two rows with the same t mark a switch.
py::dict trajectory(const std::vector<Sample>& s) {
  py::dict d;
  put_state_columns(d, s);
  d["mode"] = mode_column(s);
  return d;
}

} // namespace

void bind_orbit(py::module_& m) {
  m.def(
      "_orbit",
      [](const SceneDoc& d, std::optional<std::string> model, std::optional<std::string> method,
         std::optional<double> alpha, std::optional<double> rtol, long long multiple,
         std::optional<int> max_iterations, std::optional<std::array<double, 4>> initial_guess,
         bool transverse) {
        orbits::OrbitArguments a;
        a.model = std::move(model);
        a.method = std::move(method);
        a.alpha = alpha;
        a.rtol = rtol;
        a.multiple = multiple;
        a.transverse = transverse;
        a.prefix = ""; // Python keywords: "rtol = 0.01 (run.rtol): ..."
        orbits::OrbitInput in =
            orbits::orbit_input([&](const SceneOverrides& o) { return d.read(o); }, a);
        // Beyond the command's flags (OrbitOptions, periodic_orbit.hpp):
        if (max_iterations) {
          if (*max_iterations < 0)
            throw std::invalid_argument("max_iterations = " + std::to_string(*max_iterations) +
                                        ": must be an integer >= 0");
          in.options.max_iterations = *max_iterations;
        }
        if (initial_guess) {
          for (double v : *initial_guess)
            if (!std::isfinite(v))
              throw std::invalid_argument("initial_guess: must be 4 finite numbers (x, y, x', y')");
          in.options.initial_guess = *initial_guess;
        }
        orbits::PeriodicOrbit orbit;
        {
          py::gil_scoped_release nogil;
          orbit = orbits::periodic_orbit(in.scene, in.options);
        }
        py::dict j = to_python(orbits::orbit_json(in.scene, orbit));
        j["trajectory"] = trajectory(orbit.samples);
        return j;
      },
      py::arg("scene"), py::kw_only(), py::arg("model") = py::none(),
      py::arg("method") = py::none(), py::arg("alpha") = py::none(), py::arg("rtol") = py::none(),
      py::arg("multiple") = 1, py::arg("max_iterations") = py::none(),
      py::arg("initial_guess") = py::none(), py::arg("transverse") = true,
      "orbit_json(scene, periodic_orbit(scene, options)): the object of `coulomb2d orbit --json`, "
      "and the orbit's samples over one period as arrays (trajectory)");
}

} // namespace coulomb2d::python
