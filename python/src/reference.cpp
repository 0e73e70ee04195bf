// coulomb2d._core._reference: the closed forms of coulomb2d::reference (reference/), with the
// keys of `coulomb2d reference ... --json`. Numbers stay floats (NaN and inf too, where the CLI
// writes null); bad parameters raise ValueError with reference::validate's message.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>
#include <complex>
#include <stdexcept>

#include "convert.hpp"
#include "coulomb2d/reference/reference.hpp"

namespace coulomb2d::python {

namespace {

namespace ref = coulomb2d::reference;

ref::OscillatorParameters parameters(double beta, double Omega, double xi, double mu_k,
                                     std::optional<double> mu_s) {
  const ref::OscillatorParameters p{beta, Omega, xi, mu_k, mu_s.value_or(mu_k)};
  if (const std::string why = ref::validate(p); !why.empty()) throw std::invalid_argument(why);
  return p;
}

// {x, x'} at the times t (a number or an array) of a closed-form orbit.
template <class F>
py::tuple states(const py::array_t<double, py::array::c_style | py::array::forcecast>& t, F state) {
  py::array_t<double> x(t.request().shape), v(t.request().shape);
  const auto n = t.size();
  const double* pt = t.data();
  double* px = x.mutable_data();
  double* pv = v.mutable_data();
  for (py::ssize_t i = 0; i < n; ++i) {
    const auto s = state(pt[i]);
    px[i] = s[0];
    pv[i] = s[1];
  }
  return py::make_tuple(x, v);
}

} // namespace

void bind_reference(py::module_& m) {

  m.def(
      "den_hartog",
      [](double beta, double Omega, double xi, double mu_k, std::optional<double> mu_s) {
        const ref::DenHartog d = ref::den_hartog(parameters(beta, Omega, xi, mu_k, mu_s));
        py::dict r;
        r["exists"] = d.exists;
        r["failed_condition"] =
            d.exists ? py::object(py::none())
                     : py::object(py::str(std::string(to_string(d.failed_condition))));
        r["amplitude"] = d.amplitude;
        r["phase"] = d.phase;
        r["phi_min"] = d.phi_min;
        r["turning_force"] = d.turning_force;
        r["a1"] = d.a1;
        r["a2"] = d.a2;
        r["velocity_ok"] = d.velocity_ok;
        r["turning_ok"] = d.turning_ok;
        return r;
      },
      py::kw_only(), py::arg("beta"), py::arg("Omega"), py::arg("xi"), py::arg("mu_k"),
      py::arg("mu_s") = py::none(),
      "Den Hartog's non-stop steady state of x'' + xi x' + x + mu_k sgn(x') = beta cos(Omega t)");

  m.def(
      "den_hartog_state",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& t, double beta,
         double Omega, double xi, double mu_k, std::optional<double> mu_s) {
        const auto p = parameters(beta, Omega, xi, mu_k, mu_s);
        const ref::DenHartog d = ref::den_hartog(p);
        return states(t, [&](double tk) { return ref::den_hartog_state(p, d, tk); });
      },
      py::arg("t"), py::kw_only(), py::arg("beta"), py::arg("Omega"), py::arg("xi"),
      py::arg("mu_k"), py::arg("mu_s") = py::none(),
      "(x, x') of Den Hartog's steady state at the times t (NaN where it does not exist)");

  m.def(
      "den_hartog_boundary",
      [](double Omega, double xi) {
        if (!(std::isfinite(Omega) && Omega > 0.0 && std::isfinite(xi) && xi >= 0.0))
          throw std::invalid_argument(
              "Omega must be a finite number > 0 and xi a finite number >= 0");
        const ref::BoundaryPoint b = ref::den_hartog_boundary_point(Omega, xi);
        py::dict r;
        r["mu_over_beta"] = b.mu_over_beta;
        r["failed_above"] = std::string(to_string(b.failed_above));
        r["turning_point_fails_above"] = b.turning_point_fails_above;
        return r;
      },
      py::kw_only(), py::arg("Omega"), py::arg("xi"),
      "The largest mu/beta (mu_s = mu_k) with Den Hartog's non-stop motion");

  m.def(
      "den_hartog_chart",
      [](std::optional<std::vector<double>> Omegas, std::optional<std::vector<double>> xis) {
        std::vector<ref::BoundaryRow> rows;
        {
          py::gil_scoped_release nogil;
          rows = Omegas || xis ? ref::den_hartog_chart(Omegas.value_or(std::vector<double>{}),
                                                       xis.value_or(std::vector<double>{}))
                               : ref::den_hartog_chart();
        }
        py::list out;
        for (const auto& row : rows) {
          py::dict r;
          r["Omega"] = row.Omega;
          r["xi"] = row.xi;
          r["mu_over_beta"] = row.mu_over_beta;
          r["failed_above"] = std::string(to_string(row.failed_above));
          r["turning_point_fails_above"] = row.turning_point_fails_above;
          out.append(r);
        }
        return out;
      },
      py::kw_only(), py::arg("Omegas") = py::none(), py::arg("xis") = py::none(),
      "Den Hartog's chart: one row per (xi, Omega), xi outer (default Omega 0.2 ... 3, xi 0, "
      "0.1, 0.5, 1)");

  m.def("undamped_turning_point_boundary", &ref::undamped_turning_point_boundary, py::arg("Omega"),
        "The undamped boundary of condition (3) alone, in closed form");

  m.def(
      "circle",
      [](double beta, double Omega, double xi, double mu_k, std::optional<double> mu_s) {
        const auto p = parameters(beta, Omega, xi, mu_k, mu_s);
        const ref::Circle c = ref::rotating_circle(p.beta, p.Omega, p.xi, p.mu_k, p.mu_s);
        py::dict r;
        r["moves"] = c.moves;
        r["exists"] = c.exists;
        r["radius"] = c.radius;
        r["phase"] = c.phase;
        return r;
      },
      py::kw_only(), py::arg("beta"), py::arg("Omega"), py::arg("xi"), py::arg("mu_k"),
      py::arg("mu_s") = py::none(),
      "The exact circular orbit under beta (cos Omega t, sin Omega t): radius and lag");

  m.def(
      "circle_floquet",
      [](double beta, double Omega, double xi, double mu_k) {
        parameters(beta, Omega, xi, mu_k, std::nullopt);
        const ref::CircleFloquet f = ref::circle_floquet(beta, Omega, xi, mu_k);
        py::dict r;
        r["exists"] = f.exists;
        r["radius"] = f.radius;
        r["k"] = f.k;
        r["exponents"] = py::array_t<std::complex<double>>(4, f.exponents.data());
        r["multipliers"] = py::array_t<std::complex<double>>(4, f.multipliers.data());
        r["log_determinant"] = f.log_determinant;
        return r;
      },
      py::kw_only(), py::arg("beta"), py::arg("Omega"), py::arg("xi"), py::arg("mu_k"),
      "The Floquet multipliers exp(l_i T) of the exact circle under a rotating force, from the "
      "rotating frame's quartic (by decreasing modulus), and log det M = -(2 xi + k) T");

  m.def(
      "den_hartog_floquet",
      [](double beta, double Omega, double xi, double mu_k, std::optional<double> mu_s) {
        const ref::DenHartogFloquet f =
            ref::den_hartog_floquet(parameters(beta, Omega, xi, mu_k, mu_s));
        py::dict r;
        r["exists"] = f.exists;
        r["determinant"] = f.determinant;
        r["saltation"] = f.saltation;
        r["half_period"] = py::array_t<std::complex<double>>(2, f.half_period.data());
        r["multipliers"] = py::array_t<std::complex<double>>(2, f.multipliers.data());
        return r;
      },
      py::kw_only(), py::arg("beta"), py::arg("Omega"), py::arg("xi"), py::arg("mu_k"),
      py::arg("mu_s") = py::none(),
      "The in-line multipliers of Den Hartog's non-stop orbit, det = e^(-xi T) ((F_t - mu_k)/(F_t "
      "+ mu_k))^2");

  m.def(
      "two_stop",
      [](double beta, double Omega, double xi, double mu_k, std::optional<double> mu_s) {
        const auto p = parameters(beta, Omega, xi, mu_k, mu_s);
        ref::TwoStop t;
        {
          py::gil_scoped_release nogil;
          t = ref::two_stop(p);
        }
        py::dict r;
        r["exists"] = t.exists;
        r["stick_position"] = t.stick_position;
        r["stick_fraction"] = t.stick_fraction;
        r["breakaway_phase"] = t.breakaway_phase;
        r["slide_time"] = t.slide_time;
        r["reason"] = t.reason;
        return r;
      },
      py::kw_only(), py::arg("beta"), py::arg("Omega"), py::arg("xi"), py::arg("mu_k"),
      py::arg("mu_s") = py::none(), "The symmetric two-stop steady orbit (shooting)");

  m.def(
      "two_stop_state",
      [](const py::array_t<double, py::array::c_style | py::array::forcecast>& t, double beta,
         double Omega, double xi, double mu_k, std::optional<double> mu_s) {
        const auto p = parameters(beta, Omega, xi, mu_k, mu_s);
        const ref::TwoStop o = ref::two_stop(p);
        return states(t, [&](double tk) { return ref::two_stop_state(p, o, tk); });
      },
      py::arg("t"), py::kw_only(), py::arg("beta"), py::arg("Omega"), py::arg("xi"),
      py::arg("mu_k"), py::arg("mu_s") = py::none(),
      "(x, x') of the two-stop orbit at the times t (NaN where not solved)");

  m.def(
      "free_decay",
      [](double x0, double xi, double mu_k, std::optional<double> mu_s) {
        parameters(0.0, 1.0, xi, mu_k, mu_s);
        if (!std::isfinite(x0)) throw std::invalid_argument("x0 must be a finite number");
        const std::vector<double> e = ref::free_decay_extremes(x0, xi, mu_k, mu_s.value_or(mu_k));
        py::dict r;
        r["extremes"] = py::array_t<double>(static_cast<py::ssize_t>(e.size()), e.data());
        r["half_period"] = ref::free_decay_half_period(xi);
        return r;
      },
      py::kw_only(), py::arg("x0"), py::arg("xi"), py::arg("mu_k"), py::arg("mu_s") = py::none(),
      "Free decay from rest at x0: the successive rest positions and the half-swing duration");
}

} // namespace coulomb2d::python
