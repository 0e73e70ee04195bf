// Den Hartog (Section 5.1's reduction to 1-D): the steady amplitude of
//   x'' + xi x' + x + mu sgn(x') = beta cos(Omega t)
// against Omega for several mu/beta, the exact solver (1-D analytic) against Den Hartog's closed
// form wherever the non-stop solution exists, with Den Hartog's stop boundary marked; plus
// Fig. 4 reduced to its line (the 2-D collinear run against the 1-D run with beta_z).
#include <cmath>
#include <sstream>

#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/reference/den_hartog_boundary.hpp"
#include "coulomb2d/reference/two_stop.hpp"
#include "figures.hpp"
#include "scene_runs.hpp"
#include "stability.hpp"

namespace coulomb2d::repro {

namespace {
Scene one_d(double beta, double Omega, double xi, double mu) {
  Scene s;
  s.title = "1-D Den Hartog";
  s.system = System{.xi_x = xi, .xi_y = xi, .mu_k = mu, .mu_s = mu};
  s.forcing.x = AxisForcing::harmonic(beta, Omega, 0.0);
  s.run.model = Model::exact;
  s.run.periods = 40;
  return s;
}
} // namespace

int reproduce_denhartog(const ReproOptions& options) {
  Results res("denhartog", "Den Hartog's non-stop amplitude against Omega (1-D reduction)",
              "Section 5.1: with one forcing axis (or collinear forcing, Eq. 32) the problem "
              "reduces to the one-dimensional friction oscillator studied since Den Hartog "
              "(1931).",
              "The exact solver on the 1-D oscillator reproduces Den Hartog's closed-form "
              "non-stop amplitude wherever that solution exists (mu/beta below his boundary); "
              "above the boundary the motion has stops and the formula no longer applies. "
              "Fig. 4's collinear scene equals the 1-D oscillator with beta_z.",
              options);
  const double xi = 0.5, beta = 1.0;
  res.assumption("xi", xi, "Fig. 4's damping (xi = 0.5).", "Other xi move the boundary.");
  res.assumption("start", "rest at the origin; 40 periods",
                 "The non-stop solution is attracting; 40 periods remove the transient.",
                 "Checked by the periodic residual.");
  const std::vector<double> ratios{0.1, 0.3, 0.5};
  const std::vector<double> Omegas{0.5, 0.7, 1.0, 1.5, 2.0, 3.0};
  // Tolerance of the amplitude: the 1-D analytic solver's slides are closed forms and the
  // non-stop orbit is attracting, so after 40 periods its amplitude is Den Hartog's X0 to
  // round-off times the condition of X0 = mu a1 + sqrt(P^2 - (mu a2/Omega)^2): near the boundary
  // the square root loses digits (measured at most 2.7e-13 over the table); 1e-11.
  constexpr double tol_amplitude = 1e-11;
  std::vector<std::string> table_checks;
  DataFile d(res.out() / "denhartog.dat");
  std::vector<int> blocks;
  json rows = json::array();
  for (double r : ratios) {
    blocks.push_back(
        d.block("mu/beta = " + fmt(r), "Omega exact_amplitude den_hartog_amplitude exists(1/0)"));
    for (double Om : Omegas) {
      const Scene s = one_d(beta, Om, xi, r * beta);
      const Run run_ = run("1-D Omega " + fmt(Om) + " mu/beta " + fmt(r), s);
      const auto dh = reference::den_hartog({beta, Om, xi, r * beta, r * beta});
      const double A = run_.an.max_abs_x;
      d.row({Om, A, dh.amplitude, dh.exists ? 1.0 : 0.0});
      rows.push_back(
          {{"mu_over_beta", r},
           {"Omega", Om},
           {"solver", run_.sol.solver},
           {"exact_amplitude", A},
           {"den_hartog_amplitude", std::isfinite(dh.amplitude) ? json(dh.amplitude) : json()},
           {"exists", dh.exists},
           {"failed_condition", std::string(reference::to_string(dh.failed_condition))},
           {"stops_per_period", stop_counts(run_).whole}});
      const std::string name = "denhartog_Omega_" + fmt(Om) + "_r_" + fmt(r);
      if (dh.exists) {
        add_stability(res, name, run_); // the in-line block against the closed form
        table_checks.push_back(name + "_amplitude");
        table_checks.push_back(name + "_no_stops");
        res.check(name + "_amplitude", rel_err(A, dh.amplitude), 0.0, tol_amplitude,
                  Kind::quantitative,
                  "exact 1-D run (" + run_.sol.solver +
                      ") against Den Hartog's X0 = " + fmt(dh.amplitude, 12) + ", relative");
        res.check(name + "_no_stops", stop_counts(run_).whole, 0.0, 0.0, Kind::quantitative,
                  "the non-stop solution has no stick interval");
      } else {
        table_checks.push_back(name + "_stops_where_formula_fails");
        res.check_at_least(
            name + "_stops_where_formula_fails", stop_counts(run_).whole, 1.0, Kind::quantitative,
            "Den Hartog's condition '" + std::string(reference::to_string(dh.failed_condition)) +
                "' fails: the exact motion has stops");
      }
    }
  }
  // The closed form as a curve: on a fine grid of Omega (0.4 .. 3.1, step 0.005), NaN where the
  // non-stop solution does not exist (it is drawn only where it exists).
  std::vector<int> curves;
  for (double r : ratios) {
    curves.push_back(d.block("Den Hartog X0, mu/beta = " + fmt(r) + " (NaN: does not exist)",
                             "Omega den_hartog_amplitude"));
    for (int k = 0; k <= 540; ++k) {
      const double Om = 0.4 + 0.005 * k;
      const auto dh = reference::den_hartog({beta, Om, xi, r * beta, r * beta});
      d.row({Om, dh.exists ? dh.amplitude : NAN});
    }
  }
  const int ib = d.block("Den Hartog boundary (xi = 0.5)", "Omega mu_over_beta_max");
  json boundary = json::array();
  for (int k = 0; k <= 56; ++k) {
    const double Om = 0.2 + 0.05 * k;
    const double b = reference::den_hartog_boundary(Om, xi);
    d.row({Om, b});
    boundary.push_back({{"Omega", Om}, {"mu_over_beta", b}});
  }
  const int ip = d.block("scan points", "Omega mu_over_beta exists");
  for (const auto& r : rows)
    d.row({r["Omega"].get<double>(), r["mu_over_beta"].get<double>(),
           r["exists"].get<bool>() ? 1.0 : 0.0});
  d.write();
  // The boundary values are published to four digits (docs/physics.md §Den Hartog): the
  // tolerance is half a unit of the last digit.
  res.check("denhartog_boundary_Omega_0.7", reference::den_hartog_boundary(0.7, 0.5), 0.4142, 5e-5,
            Kind::quantitative, "docs/physics.md §Den Hartog: 0.4142 at (Omega 0.7, xi 0.5)");
  res.check("denhartog_boundary_Omega_1", reference::den_hartog_boundary(1.0, 0.5), 0.5367, 5e-5,
            Kind::quantitative, "docs/physics.md §Den Hartog: 0.5367 at (Omega 1, xi 0.5)");
  table_checks.push_back("denhartog_boundary_Omega_0.7");
  table_checks.push_back("denhartog_boundary_Omega_1");

  // Fig. 4 reduced to its line.
  const Scene f4 = with_model(load_scene(options, "fig4.toml"), Model::exact);
  const Run r2 = run("fig4 2-D", f4);
  const double bz = std::hypot(0.4, 0.2);
  const Run r1 = run("fig4 line", one_d(bz, 0.7, 0.5, 0.4));
  const auto ts = reference::two_stop({bz, 0.7, 0.5, 0.4, 0.4});
  const double Z2 = std::hypot(r2.an.max_abs_x, r2.an.max_abs_y);
  // The same 1-D analytic solver in two frames (along the line of the 2-D scene, and on the x
  // axis): round-off of the rotation, 1e-13 (measured 6.7e-15). Against the shooting Z: its
  // acceptance residual 1e-12 (reference/src/two_stop.cpp).
  res.check("denhartog_fig4_line_vs_1d", rel_err(Z2, r1.an.max_abs_x), 0.0, 1e-13,
            Kind::quantitative,
            "Fig. 4 (2-D, " + r2.sol.solver +
                ") amplitude along the line against the 1-D run "
                "with beta_z = sqrt(0.4^2 + 0.2^2)");
  res.check("denhartog_fig4_line_vs_two_stop", rel_err(r1.an.max_abs_x, ts.stick_position), 0.0,
            1e-12, Kind::quantitative, "the 1-D run against the two-stop shooting Z");
  res.claim({"The collinear 2-D problem is the 1-D oscillator of Eq. (32)",
             "Eq. (32)",
             "Fig. 4 amplitude " + fmt(Z2, 12) + " = 1-D " + fmt(r1.an.max_abs_x, 12) +
                 " = two-stop Z " + fmt(ts.stick_position, 12),
             "Rotation invariance of the exact law.",
             {"denhartog_fig4_line_vs_1d", "denhartog_fig4_line_vs_two_stop"}});
  res.claim({"Den Hartog's non-stop solution (1-D, Section 5.1)", "closed form [6]",
             "exact 1-D runs match X0 to " + fmt(tol_amplitude, 1) +
                 " wherever it exists, without a stop; stops wherever it does not; the boundary "
                 "matches its published values",
             "See the table: rows with exists = false have stops.", table_checks});
  res.extra()["amplitude_table"] = rows;
  res.extra()["boundary"] = boundary;
  std::ostringstream gp;
  const std::string f = "'denhartog.dat'";
  // The closed form is a curve on the fine grid, the exact runs points; offsets keep the markers
  // at the ends of the axes whole; the keys sit below the panels.
  const char* colours[] = {"#d62728", "#1f77b4", "#2ca02c"};
  gp << "set multiplot layout 1,2 title 'Den Hartog: 1-D steady amplitude, {/Symbol x} = 0.5, "
        "{/Symbol b} = 1'\nset grid\nset key outside below font ',8' maxrows 3\n"
     << "set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05\n"
     << "set title 'amplitude against {/Symbol W}'\nset xlabel '{/Symbol W}'\nset ylabel 'X_0'\n"
     << "set logscale y\nplot ";
  for (std::size_t i = 0; i < ratios.size(); ++i)
    gp << (i ? ", " : "") << f << " index " << curves[i] << " u 1:2 w l lw 1.5 lc rgb '"
       << colours[i]
       << "' t 'Den Hartog X_0 (where it exists), {/Symbol m}/{/Symbol b} = " << fmt(ratios[i])
       << "', '' index " << blocks[i] << " u 1:2 w p pt 7 ps 1.1 lc rgb '" << colours[i]
       << "' t 'exact solver, {/Symbol m}/{/Symbol b} = " << fmt(ratios[i]) << "'";
  gp << "\nunset logscale y\nset title 'Den Hartog boundary: stops above'\nset ylabel "
        "'{/Symbol m}/{/Symbol b}'\nplot "
     << f << " index " << ib << " u 1:2 w l lw 2 t 'boundary', '' index " << ip
     << " u 1:($3 > 0 ? $2 : NaN) w p pt 7 t 'non-stop (checked)', '' index " << ip
     << " u 1:($3 > 0 ? NaN : $2) w p pt 6 ps 1.3 t 'with stops'\n";
  render(res, "denhartog", gp.str(), 1300, 520,
         "Den Hartog: steady amplitude of the 1-D oscillator against Omega for mu/beta = 0.1, "
         "0.3, 0.5 (exact solver points; the closed form as a curve on a fine grid, where it "
         "exists); right: Den Hartog's "
         "boundary with the scanned points.");
  return res.finish();
}

} // namespace coulomb2d::repro
