// Fig. 8: different amplitudes and frequencies on the two axes (Omega 0.5 / 0.7) and mu_s = 0.4 >
// mu_k = 0.3: the orbit is "not a simple circle or an ellipse but a rather complex planar curve".
#include <cmath>

#include "figures.hpp"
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
  res.claim("The orbit is a complex planar curve, not a circle or an ellipse",
            "complex planar curve",
            "exact: " + E.an.shape.orbit + "; Xia: " + S.xia.an.shape.orbit +
                "; isotropic: " + S.iso.an.shape.orbit,
            E.an.shape.orbit == "curve" ? "reproduced" : "not reproduced",
            "No conic fits the orbit (the best conic is not an ellipse or misses it by far "
            "more than 1e-3 of its size).");
  const Locus le = friction_locus(E);
  res.check("fig8_exact_friction_kinetic_sliding", le.slide_max_dev, 0.0, 1e-12, Kind::quantitative,
            "sliding friction has magnitude mu_k = 0.3");
  res.check_at_most("fig8_exact_friction_inside_static_stuck", le.stuck_max, 0.4 * (1 + 1e-12),
                    Kind::quantitative, "stuck friction = F_in inside the static limit mu_s");
  const StopCounts ce = stop_counts(E), cx = stop_counts(S.xia), ci = stop_counts(S.iso);
  res.note("stops per period: exact " + fmt(ce.whole) + ", xia " + fmt(cx.whole) + ", isotropic " +
           fmt(ci.whole));
  // Not a claim of the paper (it gives no count for Fig. 8): pinned to notice a change.
  res.check("fig8_exact_stops_per_period", ce.whole, 8.0, 0.0, Kind::quantitative,
            "measured whole-mass stops in the common period 20 pi (pinned; the paper gives no "
            "count): per x-cycle " +
                fmt(ce.per_x_cycle) + ", per y-cycle " + fmt(ce.per_y_cycle));
  // Xia's model as printed does not converge to the exact law here (per-component weight with
  // mu_s > mu_k); the isotropic variant does. Pinned at the measured relative error.
  const double ex = rel_err(S.xia.an.max_abs_x, E.an.max_abs_x);
  const double ei = rel_err(S.iso.an.max_abs_x, E.an.max_abs_x);
  res.discrepancy("fig8_xia_amplitude_error_does_not_vanish", ex, 0.0627, 0.005,
                  "Xia's model (per-component weight) at alpha 1e3: max|x| " +
                      fmt(S.xia.an.max_abs_x) + " against exact " + fmt(E.an.max_abs_x) +
                      ", relative error " + fmt(ex, 3) +
                      " (the alpha sweep: no better at 1e4; the full study shows a plateau at "
                      "~6.5% up to alpha 1e6 and a drop only at 1e7). Where one velocity component "
                      "passes zero while the other slides, sech(alpha v_i) = 1 switches that "
                      "component to the static branch; with mu_s > mu_k this partial stick is "
                      "spurious and lands the run on another stick-slip pattern. Stops " +
                      fmt(cx.whole) + " against the exact " + fmt(ce.whole) + ".");
  res.check_at_most("fig8_xia_isotropic_amplitude_error", ei, 1e-3, Kind::quantitative,
                    "the isotropic weight sech(alpha |v|) converges: relative error " + fmt(ei, 3) +
                        " at alpha 1e3");
  res.claim("(finding) Xia's model converges to the Coulomb law as alpha grows",
            "implied (Fig. 3: the curve approaches the set-valued law)",
            "Fig. 8: per-component weight stalls at " + fmt(ex, 3) +
                " relative amplitude error and " + fmt(cx.whole) + " instead of " + fmt(ce.whole) +
                " stops; isotropic variant " + fmt(ei, 3) + " and " + fmt(ci.whole) + " stops",
            "documented discrepancy",
            "Eqs. (25)-(26) weight each velocity component separately; with mu_s > mu_k the "
            "component crossing zero feels static friction while the mass slides.");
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
  convergence_study(res, "fig8", load_scene(options, "fig8.toml"), E, alpha, 1.0);
  return res.finish();
}

} // namespace coulomb2d::repro
