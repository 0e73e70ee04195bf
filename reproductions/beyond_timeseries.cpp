// Beyond the paper: both axes driven by a band-limited random signal shipped as CSV
// (scripts/make_timeseries.py, fixed seed), the exact model against Xia's. The paper claims its
// method takes "sinusoidal excitations with different frequencies ... or even time series"; here
// every solver takes the series through the same forcing interface, and the result is checked
// against the harmonic sum the series was sampled from.
#include <cmath>
#include <fstream>
#include <memory>
#include <sstream>

#include "alpha_points.hpp"
#include "coulomb2d/energy.hpp"
#include "coulomb2d/trajectory.hpp"
#include "figures.hpp"
#include "motion_law.hpp"
#include "scene_runs.hpp"

namespace coulomb2d::repro {

namespace {

// The harmonic terms the series were sampled from (beyond_timeseries_terms.json).
Forcing generating_sum(const ReproOptions& options) {
  const fs::path dir = options.scenes_dir.empty() ? default_scenes_dir() : options.scenes_dir;
  std::ifstream in(dir / "beyond_timeseries_terms.json");
  const json j = json::parse(in);
  auto axis = [&](const char* a) {
    std::vector<Harmonic> h;
    for (const json& t : j.at(a))
      h.push_back(
          {t.at("beta").get<double>(), t.at("Omega").get<double>(), t.at("phi").get<double>()});
    return AxisForcing(std::move(h));
  };
  return {axis("x"), axis("y")};
}

// The series of a scene re-read with another interpolation.
Scene with_interpolation(Scene s, Series::Interpolation how) {
  for (AxisForcing* a : {&s.forcing.x, &s.forcing.y}) {
    const Series* ser = a->series();
    *a = AxisForcing({}, std::make_shared<const Series>(ser->times(), ser->values(), how));
  }
  return s;
}

double max_position_distance(const Run& a, const Run& b) {
  double d = 0.0;
  const double t0 = a.an.window.begin, t1 = a.an.window.end;
  for (int j = 0; j <= 2000; ++j) {
    const double t = t0 + (t1 - t0) * j / 2000;
    const State p = interpolate(a.sol, t), q = interpolate(b.sol, t);
    d = std::max(d, std::hypot(p[ix] - q[ix], p[iy] - q[iy]));
  }
  return d;
}

} // namespace

int reproduce_beyond_timeseries(const ReproOptions& options) {
  Results res("beyond_timeseries", "Beyond the paper: band-limited random forcing on both axes",
              "(Not a figure of the paper.) Section 1: the method handles 'sinusoidal "
              "excitations with different frequencies in two orthogonal directions or even time "
              "series'.",
              "Both axes are driven by a band-limited random signal (24 random cosines per axis "
              "in Omega = 0.1 ... 0.6, RMS 0.35, sampled every 0.05 on [0, 400], natural cubic "
              "spline), mu_s 0.4 > mu_k 0.3, xi 0.5. We show the orbit, the friction locus and "
              "the stick intervals of the exact model against Xia's, check the exact run against "
              "the harmonic sum the series was sampled from, and Xia's model against the exact "
              "one as alpha grows.",
              options);
  res.assumption("signal",
                 "24 cosines per axis, Omega uniform in [0.1, 0.6], RMS 0.35, seed 20261213",
                 "Band-limited below the natural frequency 1, strong enough for stick-slip "
                 "(peaks ~1 > mu_s).",
                 "A different seed changes the orbit but none of the checks' reasoning.");
  res.assumption("statistics window", "the last 100 time units (run.period = 100)",
                 "A series has no period; the window is stated in the scene.", "-");
  const double alpha = 1e4;
  res.assumption("alpha", alpha, "Large enough for Xia's model to be close (fig. 6-8 studies).",
                 "Swept: 1e2 ... 1e5 below.");

  const Scene base = load_scene(options, "beyond_timeseries.toml");
  const Run exact = run("exact", with_model(base, Model::exact), 4.0);
  const Run xia = run("xia", with_model(base, Model::xia, alpha), 4.0);
  const Run iso = run("xia-isotropic", with_model(base, Model::xia_isotropic, alpha), 4.0);
  for (const Run* r : {&exact, &xia, &iso}) {
    res.scene(scene_entry(*r, "reproductions/scenes/beyond_timeseries.toml"));
    res.check_true("beyond_" + r->label + "_finished", r->sol.ok(), Kind::quantitative,
                   std::string(to_string(r->sol.status)) + " " + r->sol.message);
  }
  res.check_true(
      "beyond_exact_solver_is_event_2d", exact.sol.solver == "exact/event-2d", Kind::quantitative,
      "a time series never takes the harmonic-only 1-D closed form: " + exact.sol.solver);

  // The exact friction law, read from the motion (restarts with the series shifted).
  check_motion_law(res, "beyond_exact", exact);
  // Energy balance over the recorded window (the law's friction power, quadrature on the dense
  // output). The event solver's local errors are below rtol = 1e-12 and the balance is a
  // quadrature of the quintic Hermite dense output on the series' 0.05 steps (error ~h^6/46080
  // |x^(6)| ~ 3e-13 of the scale); measured 5.3e-12 over 400 time units: 1e-10 (19x).
  const EnergyBalance eb =
      energy_balance(exact.scene, exact.sol, exact.sol.t_begin, exact.sol.t_end);
  res.check_at_most("beyond_exact_energy_balance_relative", std::abs(eb.relative()), 1e-10,
                    Kind::quantitative,
                    "work of F = dKE + dPE + viscous + mu_k * sliding distance, relative to the "
                    "scale of its terms");

  // The series against the sum it was sampled from. The response to a forcing error e_F(t) is
  // that of the damped oscillator (gain at most G = 1/(xi sqrt(1 - xi^2/4)) = 2.07 for xi 0.5)
  // plus what a shifted stop or breakaway moves: both scale with e_F. The cubic spline's error
  // inside is (5/384) h^4 max|F''''| ~ 1e-9; the natural end condition's O(h^2) error near t = 0
  // decays like exp(-xi t/2) long before the window (t >= 300). So the exact response to the
  // cubic series must lie within 10 G max e_F of the response to the harmonic sum; the linear
  // interpolation's response (error h^2/8 max|F''| ~ 1e-4) is reported beside it.
  Scene harmonic = with_model(base, Model::exact);
  harmonic.forcing = generating_sum(options);
  const Run truth = run("exact-harmonic-sum", harmonic, 4.0);
  const Run linear =
      run("exact-linear",
          with_interpolation(with_model(base, Model::exact), Series::Interpolation::linear), 4.0);
  const double d_cubic = max_position_distance(exact, truth),
               d_linear = max_position_distance(linear, truth);
  double e_F = 0.0;
  for (int j = 0; j <= 20000; ++j) {
    const double t = exact.sol.t_begin + (exact.sol.t_end - exact.sol.t_begin) * j / 20000;
    e_F = std::max(e_F, norm(forcing_here(exact.scene, t) - forcing_here(harmonic, t)));
  }
  const double xi = base.system.xi_x, G = 1.0 / (xi * std::sqrt(1.0 - xi * xi / 4.0));
  res.note("series against the harmonic sum: max forcing error " + fmt(e_F, 3) +
           " over the recorded window; response distance cubic " + fmt(d_cubic, 3) + ", linear " +
           fmt(d_linear, 3));
  res.check_at_most("beyond_cubic_series_vs_harmonic_sum", d_cubic, 10.0 * G * e_F,
                    Kind::quantitative,
                    "max position distance over the window between the exact responses to the "
                    "cubic series and to the harmonic sum it was sampled from, against 10 G max "
                    "|F_series - F_sum| = 10 * " +
                        fmt(G, 3) + " * " + fmt(e_F, 3));
  res.extra()["series_vs_harmonic_sum"] = {
      {"cubic", d_cubic}, {"linear", d_linear}, {"forcing_error", e_F}, {"gain_bound", G}};

  // Xia's model against the exact one as alpha grows: integrator-converged points
  // (alpha_points.hpp; a series has no period, so "finished" replaces "steady"). Data only: the
  // conclusions per scene class are drawn by the alpha_convergence reproduction.
  json sweep = json::array();
  const std::vector<double> alphas =
      options.full ? std::vector<double>{1e2, 1e3, 1e4, 1e5} : std::vector<double>{1e2, 1e3};
  Progress progress("alpha sweep", 2 * static_cast<int>(alphas.size()));
  for (Model m : {Model::xia, Model::xia_isotropic})
    for (double a : alphas) {
      const AlphaPoint pt = converged_point(base, exact, m, a, default_ladder(a, options.full), 0.0,
                                            /*need_steady=*/false);
      sweep.push_back(pt.to_json());
      const std::string what = std::string(to_string(m)) + " alpha " + fmt(a) + ": error " +
                               fmt(pt.err, 3) + " (" + pt.verdict + ")";
      if (options.full)
        progress.step(what);
      else
        res.note(what);
    }
  res.convergence()["alpha"] = sweep;

  // Stick intervals in the window, exact and Xia.
  const StopCounts ce = stop_counts(exact), cx = stop_counts(xia), ci = stop_counts(iso);
  res.note("stops in the window: exact " + fmt(ce.whole) + ", xia " + fmt(cx.whole) +
           ", isotropic " + fmt(ci.whole) + "; stick fraction exact " +
           fmt(exact.an.stick_fraction) + ", xia " + fmt(xia.an.stick_fraction));
  res.claim({"Time-series forcing is handled",
             "'or even time series' (Section 1)",
             "exact and Xia's models run the CSV series on both axes; the exact run meets the "
             "harmonic sum it was sampled from to " +
                 fmt(d_cubic, 3) + " (forcing error " + fmt(e_F, 2) + "), the energy balance to " +
                 fmt(std::abs(eb.relative()), 3) +
                 ", the friction law from the motion; stops in "
                 "the last 100 time units: exact " +
                 fmt(ce.whole) + ", Xia " + fmt(cx.whole),
             "The forcing interface (value, rate, breakpoints) serves every solver; the event "
             "solver's breakaway search samples |F_in(t)| - mu_s on any F(t).",
             {"beyond_exact_finished", "beyond_exact_solver_is_event_2d",
              "beyond_cubic_series_vs_harmonic_sum", "beyond_exact_energy_balance_relative",
              "beyond_exact_friction_law_sliding", "beyond_exact_sticks_within_mu_s",
              "beyond_exact_breakaway_at_mu_s"}});

  // Figures: forcing, orbit, friction locus, stick intervals on a time line.
  DataFile dat(res.out() / "beyond_timeseries.dat");
  const int i_exact = trajectory_block(dat, exact, "exact", 3000);
  const int i_xia = trajectory_block(dat, xia, "xia", 3000);
  const int i_sticks = dat.block("stick intervals (exact: y = 1, xia: y = 0)", "t level");
  for (const auto& [r, level] : {std::pair{&exact, 1.0}, {&xia, 0.0}})
    for (const StickInterval& s : r->an.stick_intervals) {
      dat.row({s.begin, level});
      dat.row({s.end, level});
      dat.row({NAN, NAN});
    }
  dat.write();
  std::ostringstream gp;
  const std::string f = "'" + dat.name() + "'";
  gp << "set multiplot layout 2,2 title 'Band-limited random forcing, mu_s 0.4, mu_k 0.3, "
        "xi 0.5: exact (solid) and Xia alpha 1e4 (dashed), last 100 time units'\n"
     << "set grid\nset key font ',8'\n"
     << "set title 'forcing'\nset xlabel 't'\nplot " << f << " index " << i_exact
     << " u 1:12 w l t 'F_x', '' index " << i_exact << " u 1:13 w l t 'F_y'\n"
     << "set title 'orbit'\nset xlabel 'x'\nset ylabel 'y'\nplot " << f << " index " << i_exact
     << " u 2:3 w l lw 1.5 t 'exact', '' index " << i_xia << " u 2:3 w l dt 2 t 'xia'\n"
     << "set title 'friction locus'\nset xlabel 'F_{/Symbol m}_x'\nset ylabel "
        "'F_{/Symbol m}_y'\nset size ratio -1\nset parametric\nset trange [0:2*pi]\nplot "
     << f << " index " << i_exact << " u 6:7 w p pt 7 ps 0.3 t 'exact', '' index " << i_xia
     << " u 6:7 w p pt 6 ps 0.3 t 'xia', 0.4*cos(t),0.4*sin(t) w l lc rgb 'black' t 'mu_s', "
        "0.3*cos(t),0.3*sin(t) w l dt 2 lc rgb 'gray' t 'mu_k'\nunset parametric\n"
        "set size noratio\n"
     << "set title 'stick intervals'\nset xlabel 't'\nset ylabel ''\nset yrange [-0.5:1.5]\n"
        "set ytics ('xia' 0, 'exact' 1)\nplot "
     << f << " index " << i_sticks << " u 1:2 w l lw 8 t ''\nunset multiplot\n";
  render(res, "beyond_timeseries", gp.str(), 1400, 1000,
         "Band-limited random forcing on both axes: the forcing, the orbit, the friction locus "
         "against the limit circles mu_s and mu_k, and the stick intervals, exact against Xia "
         "(alpha 1e4), over the last 100 time units.");
  return res.finish();
}

} // namespace coulomb2d::repro
