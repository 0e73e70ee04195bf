// Fig. 8: different amplitudes and frequencies on the two axes (Omega 0.5 / 0.7) and mu_s = 0.4 >
// mu_k = 0.3: the orbit is "not a simple circle or an ellipse but a rather complex planar curve".
#include <algorithm>
#include <cmath>
#include <limits>

#include "figures.hpp"
#include "independent_check.hpp"
#include "scene_runs.hpp"
#include "stability.hpp"

namespace coulomb2d::repro {

int reproduce_fig8(const ReproOptions& options) {
  Results res(
      "fig8", "General response: Omega 0.5 / 0.7, mu_s 0.4 > mu_k 0.3",
      "Fig. 8. Response to sinusoidal excitations with different amplitudes and frequencies: "
      "mu_s = 0.4, mu_k = 0.3, xi_x = xi_y = 1, beta_x = 0.5, beta_y = 0.3, Omega_x = 0.5, "
      "Omega_y = 0.7; Left four: responses and phase diagrams; Right four: the orbit of the "
      "response and the friction direction angle.",
      "With incommensurate-looking frequencies (common period 20 pi) the orbit is a complex "
      "self-intersecting planar curve, neither a line, a circle nor an ellipse. We classify the "
      "exact and Xia orbits and record the stick-slip structure and the friction locus "
      "(kinetic circle mu_k while sliding, inside the static circle mu_s while stuck).",
      options);
  const double alpha = 1000.0;
  res.assumption("phases", {{"phi_x", 0.0}, {"phi_y", 0.0}},
                 "Section 5.3: 'let the initial phases be zero'.", "Not swept.");
  res.assumption("alpha", alpha, "Not in the paper; see the convergence study.",
                 "Alpha sweep: amplitude and stick-fraction errors against alpha; with mu_s > "
                 "mu_k the weight matters while sliding too.");
  res.assumption("start", "rest at the origin", "Not stated.", "Transient only (xi = 1).");
  const SceneRuns S = run_all(res, "fig8", "fig8.toml", alpha);
  check_runs_finished(res, "fig8", S);
  add_stability(res, "fig8", S); // issue 15: the orbit's multipliers
  const Run& E = S.exact;
  for (const Run* r : {&S.exact, &S.xia, &S.iso})
    res.check_true("fig8_" + std::string(to_string(r->scene.run.model)) + "_orbit_curve",
                   r->an.shape.orbit == "curve", Kind::claim,
                   "orbit class '" + r->an.shape.orbit + "' (line residual " +
                       fmt(r->an.shape.line_residual, 3) + ", ellipse residual " +
                       fmt(r->an.shape.ellipse_residual, 3) + ")");
  // Not a conic, two ways: no ellipse within 10x the classifier's threshold (1e-3 of the size),
  // and corners at the stick points (arrival and departure directions differ; a conic has none;
  // read at 1e-2 and 1e-3 of the peak speed, the smaller of the two).
  const double ell = E.an.shape.ellipse_residual;
  res.check_true("fig8_exact_not_a_conic", std::isnan(ell) || ell >= 1e-2, Kind::claim,
                 "best-fit conic of the exact orbit: " +
                     std::string(std::isnan(ell) ? "not an ellipse at all"
                                                 : "an ellipse missing the orbit by " +
                                                       fmt(ell, 3) + " of its size (>= 1e-2)"));
  const double corner = std::min(orbit_corner(E, 1e-2), orbit_corner(E, 1e-3));
  res.check_at_least("fig8_exact_corner_at_stick_points", corner, 0.1, Kind::claim,
                     "the smallest angle between the arrival and the departure direction at a "
                     "stick point, folded into [0, pi/2]: " +
                         fmt(corner, 3) + " rad");
  res.claim(
      {"The orbit is a complex planar curve, not a circle or an ellipse",
       "complex planar curve",
       "exact: " + E.an.shape.orbit + " (" +
           (std::isnan(ell) ? std::string("no ellipse fits") : "ellipse residual " + fmt(ell, 2)) +
           ", corners of at least " + fmt(corner, 2) + " rad at its stick points); Xia: " +
           S.xia.an.shape.orbit + "; isotropic: " + S.iso.an.shape.orbit,
       "No conic fits the orbit, and it has corners where the mass sticks.",
       {"fig8_exact_orbit_curve", "fig8_exact_not_a_conic", "fig8_exact_corner_at_stick_points"}});
  const StopCounts ce = stop_counts(E), cx = stop_counts(S.xia), ci = stop_counts(S.iso);
  res.note("stops per period: exact " + fmt(ce.whole) + ", xia " + fmt(cx.whole) + ", isotropic " +
           fmt(ci.whole));
  res.check("fig8_exact_stop_count_two_ways", ce.whole, E.an.stops_per_period, 0.0,
            Kind::quantitative,
            "the reproduction's count of the stick intervals beginning in the common period "
            "against the analysis' stops_per_period (two counts of the same intervals)");
  // Independent evidence for the count: the second implementation of the exact law
  // (tests/independent) on the same scene, its events, sticks and amplitudes against the exact
  // solver's to both sides' error estimates, and its own count of the stops in the period.
  const IndependentComparison ind = check_independent(res, "fig8", E);
  res.check("fig8_independent_stops_per_period", ind.stops_in_window, ce.whole, 0.0,
            Kind::quantitative,
            "the independent reference's whole-mass stick intervals beginning in the common "
            "period against the exact solver's count");
  // Not a claim of the paper (it gives no count for Fig. 8): the program's own count, pinned.
  res.pin("fig8_exact_stops_per_period", ce.whole, 8.0, 0.0,
          "whole-mass stops in the common period 20 pi (the paper gives no count): per x-cycle " +
              fmt(ce.per_x_cycle) + ", per y-cycle " + fmt(ce.per_y_cycle));
  const double ex = rel_err(S.xia.an.max_abs_x, E.an.max_abs_x);
  const double ei = rel_err(S.iso.an.max_abs_x, E.an.max_abs_x);
  res.pin("fig8_xia_amplitude_error_alpha_1e3", ex, 0.0627, 0.005,
          "Xia's model (per-component weight) at alpha 1e3, the scene's rtol: max|x| " +
              fmt(S.xia.an.max_abs_x) + " against exact " + fmt(E.an.max_abs_x) +
              ", relative error " + fmt(ex, 3) + "; stops " + fmt(cx.whole) + " against " +
              fmt(ce.whole));
  res.note("isotropic relative amplitude error at alpha 1e3: " + fmt(ei, 3));
  res.extra()["stops"] = {
      {"exact", stop_json(ce)}, {"xia", stop_json(cx)}, {"xia_isotropic", stop_json(ci)}};
  res.readings()["fig8"] = reading_comparison(S);
  res.readings()["summary"] = "Literal stick resultant (rk4 dt 1e-3): stops per period " +
                              fmt(stop_counts(S.literal).whole) + " (consistent reading " +
                              fmt(cx.whole) + ", exact " + fmt(ce.whole) + "), orbit " +
                              S.literal.an.shape.orbit + ".";
  scene_panels(
      res, S, "fig8",
      "Fig. 8: {/Symbol W}_x = 0.5, {/Symbol W}_y = 0.7, {/Symbol m}_s = 0.4, {/Symbol m}_k = 0.3",
      "Fig. 8: displacements and phase diagrams (left four in the paper), orbit and "
      "friction direction angle (right four), plus the friction locus against the "
      "static circle mu_s and |F_mu|; exact, Xia alpha 1e3 and isotropic overlaid.");
  convergence_study(res, "fig8", load_scene(options, "fig8.toml"), E, alpha, 1.0, 3.0);

  // Does Xia's model as printed converge to the exact law on Fig. 8? Decided by the alpha sweep's
  // integrator-converged points only (alpha_points.hpp): up to alpha 1e3 by default, up to 1e7
  // in the full study (rosenbrock4 from 1e4 on, its rtol refined to 1e-11 until the answer stops
  // changing). A model that converges at any rate alpha^-p, p >= 0.3, loses at least half its
  // error over three decades; here the error is compared at the ends of what was run.
  const json& conv = res.convergence();
  auto converged_rows = [&](const char* key) {
    std::vector<json> rows;
    for (const auto& r : conv[key])
      if (r["integrator_converged"].get<bool>()) rows.push_back(r);
    return rows;
  };
  auto err_at = [](const std::vector<json>& rows, double a) {
    for (const auto& r : rows)
      if (r["alpha"].get<double>() == a) return r["err_amplitude"].get<double>();
    return std::numeric_limits<double>::quiet_NaN();
  };
  const auto xr = converged_rows("alpha"), ir = converged_rows("alpha_isotropic");
  std::string unconverged;
  for (const char* key : {"alpha", "alpha_isotropic"})
    for (const auto& r : conv[key])
      if (!r["integrator_converged"].get<bool>())
        unconverged += std::string(unconverged.empty() ? "" : "; ") + key + " " +
                       fmt(r["alpha"].get<double>()) + ": " + r["verdict"].get<std::string>();
  const double a_top = xr.empty() ? NAN : xr.back()["alpha"].get<double>();
  const double e_top = xr.empty() ? NAN : xr.back()["err_amplitude"].get<double>();
  const double e2 = err_at(xr, 1e2), e3 = err_at(xr, 1e3);
  res.check_at_least("fig8_xia_converged_up_to", a_top, options.full ? 1e6 : 1e3,
                     Kind::quantitative,
                     "the largest alpha with an integrator-converged answer of the per-component "
                     "model (the points not converged, left out: " +
                         (unconverged.empty() ? std::string("none") : unconverged) + ")");
  if (options.full)
    res.check_at_least("fig8_xia_error_not_falling", e_top / e3, 0.5, Kind::claim,
                       "error at alpha " + fmt(a_top) + " (" + fmt(e_top, 3) +
                           ") over the error at alpha 1e3 (" + fmt(e3, 3) +
                           "): a convergent model would lose at least half over 3 decades");
  else
    res.check_at_least("fig8_xia_error_not_falling", e3 / e2, 1.0, Kind::claim,
                       "error at alpha 1e3 (" + fmt(e3, 3) + ") over the error at alpha 1e2 (" +
                           fmt(e2, 3) + "): it grows");
  const double s_top = xr.empty() ? NAN : xr.back()["stops_per_period"].get<double>();
  const double si_top = ir.empty() ? NAN : ir.back()["stops_per_period"].get<double>();
  res.check_true("fig8_xia_wrong_stop_count", std::isfinite(s_top) && s_top != ce.whole,
                 Kind::claim,
                 "stops per period of the per-component model at alpha " + fmt(a_top) + ": " +
                     fmt(s_top) + ", exact " + fmt(ce.whole));
  res.check_true("fig8_xia_stop_count_differs_from_independent",
                 std::isfinite(s_top) && s_top != ind.stops_in_window, Kind::claim,
                 "stops per period of the per-component model at alpha " + fmt(a_top) + ": " +
                     fmt(s_top) + ", the independent reference " + fmt(ind.stops_in_window));
  res.check("fig8_xia_isotropic_stop_count", si_top, ce.whole, 0.0, Kind::claim,
            "stops per period of the isotropic variant at its largest converged alpha (" +
                (ir.empty() ? std::string("none") : fmt(ir.back()["alpha"].get<double>())) +
                ") against the exact count");
  std::string xs, is;
  for (const auto& r : xr)
    xs += (xs.empty() ? "" : ", ") + fmt(r["err_amplitude"].get<double>(), 3) + " (" +
          fmt(r["alpha"].get<double>()) + ")";
  for (const auto& r : ir)
    is += (is.empty() ? "" : ", ") + fmt(r["err_amplitude"].get<double>(), 3) + " (" +
          fmt(r["alpha"].get<double>()) + ")";
  res.claim(
      {"(finding) Xia's model as printed converges to the Coulomb law on Fig. 8",
       "implied (Fig. 3: the curve approaches the set-valued law as alpha grows)",
       "integrator-converged amplitude errors of the per-component model: " + xs + "; stops " +
           fmt(s_top) + " instead of " + fmt(ce.whole) + " (independent reference " +
           fmt(ind.stops_in_window) + ")" + ". Isotropic variant: " + is + ", stops " + fmt(si_top),
       "Eqs. (25)-(26) weight each velocity component separately (docs/physics.md §errata "
       "6); with mu_s > mu_k the component crossing zero feels static friction while the "
       "mass slides, which lands the run on another stick-slip pattern (10 stops instead "
       "of 8) at every alpha from 1e3 on.",
       with_independent_checks(
           "fig8", {"fig8_xia_converged_up_to", "fig8_xia_error_not_falling",
                    "fig8_xia_wrong_stop_count", "fig8_xia_stop_count_differs_from_independent",
                    "fig8_independent_stops_per_period", "fig8_xia_isotropic_stop_count"}),
       false});
  return res.finish();
}

} // namespace coulomb2d::repro
