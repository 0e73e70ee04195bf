// Fig. 4: equal frequencies and phases, beta 0.4 / 0.2 -- a straight-line orbit of slope
// beta_y/beta_x. Collinear forcing from rest keeps the exact motion on the line along (0.4, 0.2),
// so it is the 1-D oscillator of Eq. (32) with beta_z = sqrt(0.4^2 + 0.2^2) (PHYSICS.md): the
// exact solver reduces it to the 1-D analytic solver. Here mu/beta_z = 0.894 lies far above Den
// Hartog's boundary (0.414 at Omega 0.7, xi 0.5): no non-stop motion, the mass sticks twice per
// cycle -- checked against the two-stop shooting solution (reference::two_stop).
#include <cmath>
#include <numbers>

#include "coulomb2d/reference/den_hartog.hpp"
#include "coulomb2d/reference/den_hartog_boundary.hpp"
#include "coulomb2d/reference/two_stop.hpp"
#include "figures.hpp"
#include "scene_runs.hpp"
#include "stability.hpp"

namespace coulomb2d::repro {

int reproduce_fig4(const ReproOptions& options) {
  Results res("fig4", "Straight-line orbit: beta 0.4 / 0.2, Omega 0.7, phases equal",
              "Fig. 4. The straight line segment orbit of the response to different amplitudes "
              "and the same frequencies of excitations. Left four: responses and phase "
              "diagrams; Right four: friction forces and friction direction angles. (Section "
              "5.1: mu_s = mu_k = 0.4, beta_x = 0.4, beta_y = 0.2, Omega_x = Omega_y = 0.7, "
              "xi_x = xi_y = 0.5, phi_x = phi_y = 0.)",
              "Collinear forcing gives a straight-line orbit of slope beta_y/beta_x, on which "
              "the problem is one-dimensional (Eq. 32) and the acting friction overlaps the "
              "limit while sliding. We check the line, the 1-D reduction against the closed-form "
              "two-stop orbit of the reduced oscillator, and where the friction locus lies.",
              options);
  const double alpha = 1000.0;
  res.assumption("alpha", alpha,
                 "Not in the paper; 1e3 puts Xia's amplitude within ~1e-3 relative of the exact "
                 "one here (convergence study) at ~1e4 dopri5 steps.",
                 "Alpha sweep of the convergence study: the amplitude and stick-fraction errors "
                 "fall with alpha.");
  res.assumption("start", "rest at the origin",
                 "Not stated; from rest the motion stays on the line (rotation invariance of "
                 "the exact law).",
                 "A start off the line would leave a transient; the steady orbit is the same.");

  const SceneRuns S = run_all(res, "fig4", "fig4.toml", alpha);
  check_runs_finished(res, "fig4", S);
  add_stability(res, "fig4", S); // issue 15: the orbit's multipliers
  const Run& E = S.exact;
  res.check_true(
      "fig4_exact_solver_is_analytic_1d", E.sol.solver == "exact/analytic-1d", Kind::quantitative,
      "collinear scene: solve() dispatches to the 1-D analytic solver (" + E.sol.solver + ")");
  res.check_true("fig4_exact_orbit_line", E.an.shape.orbit == "line", Kind::claim,
                 "orbit class of the exact run: " + E.an.shape.orbit + " (line residual " +
                     fmt(E.an.shape.line_residual, 3) + ")");
  res.check("fig4_exact_slope", E.an.max_abs_y / E.an.max_abs_x, 0.5, 1e-12, Kind::claim,
            "max|y|/max|x| = beta_y/beta_x = 0.5");

  const double beta_z = std::hypot(0.4, 0.2);
  const reference::OscillatorParameters p{beta_z, 0.7, 0.5, 0.4, 0.4};
  const reference::TwoStop ts = reference::two_stop(p);
  const reference::DenHartog dh = reference::den_hartog(p);
  const double boundary = reference::den_hartog_boundary(0.7, 0.5);
  res.note("two-stop: exists " + std::to_string(ts.exists) + " (" + ts.reason + "), Z " +
           fmt(ts.stick_position, 15) + ", stick fraction " + fmt(ts.stick_fraction, 15) +
           "; Den Hartog exists " + std::to_string(dh.exists) + " (" +
           std::string(reference::to_string(dh.failed_condition)) + "), boundary " +
           fmt(boundary, 6));
  res.check_true("fig4_den_hartog_does_not_exist", !dh.exists && 0.4 / beta_z > boundary,
                 Kind::quantitative,
                 "mu/beta_z = " + fmt(0.4 / beta_z, 6) + " > Den Hartog's boundary " +
                     fmt(boundary, 6) + ": the non-stop solution does not exist (failed: " +
                     std::string(reference::to_string(dh.failed_condition)) + ")");
  res.check_true("fig4_two_stop_exists", ts.exists, Kind::quantitative, ts.reason);
  const double Zx = ts.stick_position * 0.4 / beta_z, Zy = ts.stick_position * 0.2 / beta_z;
  res.check("fig4_exact_amplitude_x_vs_two_stop", rel_err(E.an.max_abs_x, Zx), 0.0, 1e-8,
            Kind::quantitative,
            "max|x| of the exact run against the two-stop Z beta_x/beta_z = " + fmt(Zx, 12));
  res.check("fig4_exact_amplitude_y_vs_two_stop", rel_err(E.an.max_abs_y, Zy), 0.0, 1e-8,
            Kind::quantitative, "max|y| against Z beta_y/beta_z = " + fmt(Zy, 12));
  res.check("fig4_exact_stick_fraction_vs_two_stop", E.an.stick_fraction, ts.stick_fraction, 1e-8,
            Kind::quantitative, "time at rest per period against 1 - tau_s Omega/pi");
  const StopCounts ce = stop_counts(E), cx = stop_counts(S.xia), ci = stop_counts(S.iso);
  res.check("fig4_exact_stops_per_cycle", ce.whole, 2.0, 0.0, Kind::quantitative,
            "the two-stop orbit: two stick intervals per forcing period");
  res.check("fig4_xia_stops_per_cycle", cx.whole, 2.0, 0.0, Kind::quantitative,
            "Xia's model (alpha 1e3, stick threshold 1e-3 of the peak speed)");

  // Friction locus: on the limit while sliding, inside while stuck; direction along the line.
  const Locus le = friction_locus(E);
  res.check("fig4_exact_friction_on_limit_sliding", le.slide_max_dev, 0.0, 1e-12, Kind::claim,
            "'the limit friction force overlaps the acting friction force': ||F_mu| - mu_k| while "
            "sliding");
  res.check_at_most("fig4_exact_friction_inside_stuck", le.stuck_max, 0.4 * (1 + 1e-12),
                    Kind::claim,
                    "max |F_mu| = |F_in| while stuck: inside the limit mu_s, reaching it (to "
                    "round-off) only at the breakaway instants");
  double theta_dev = 0;
  const double th0 = std::atan2(0.2, 0.4);
  for (const Sample& s : E.sol.samples) {
    if (s.t < E.an.window.begin || norm(velocity(s.state)) == 0.0) continue;
    const double d = std::remainder(s.theta - th0, std::numbers::pi); // 0 or pi
    theta_dev = std::max(theta_dev, std::abs(d));
  }
  res.check("fig4_exact_theta_on_line", theta_dev, 0.0, 1e-9, Kind::claim,
            "friction direction angle while sliding is atan2(0.2, 0.4) or that + pi (the 1-D "
            "theta_0 of Eq. 32)");

  // Xia's per-component weight is not rotation invariant: the orbit leaves the line slightly.
  res.note("xia line residual " + fmt(S.xia.an.shape.line_residual, 4) + ", isotropic " +
           fmt(S.iso.an.shape.line_residual, 4));
  res.check_true("fig4_xia_isotropic_orbit_line", S.iso.an.shape.orbit == "line", Kind::claim,
                 "the rotation-invariant variant stays on the line: " + S.iso.an.shape.orbit);
  res.discrepancy(
      "fig4_xia_orbit_not_exactly_line", S.xia.an.shape.line_residual > 1e-6 ? 1.0 : 0.0, 1.0, 0.0,
      "Xia's model as printed weights each velocity component with its own sech(alpha v_i): on "
      "a line not along an axis the x and y components pass the sech layer with different "
      "weights, so the motion leaves the line; line residual sqrt(lmin/lmax) = " +
          fmt(S.xia.an.shape.line_residual, 3) + " > 1e-6 (classifier: " + S.xia.an.shape.orbit +
          "). The exact law and the isotropic variant keep the line.");
  res.check_at_most("fig4_xia_orbit_nearly_line", S.xia.an.shape.line_residual, 1e-2,
                    Kind::quantitative, "still visually a straight segment");
  res.check_at_most("fig4_xia_amplitude_error", rel_err(S.xia.an.max_abs_x, E.an.max_abs_x), 0.02,
                    Kind::quantitative, "Xia (alpha 1e3) against the exact amplitude, relative");

  res.claim("The orbit is a straight line segment", "straight line (slope beta_y/beta_x)",
            "exact: line (residual " + fmt(E.an.shape.line_residual, 2) +
                "), slope 0.5; Xia: line residual " + fmt(S.xia.an.shape.line_residual, 2) + " (" +
                S.xia.an.shape.orbit + "), isotropic: " + S.iso.an.shape.orbit,
            "reproduced",
            "Exact and isotropic: an exact line. Xia's printed model: visually a line, but its "
            "per-component weight lets it drift off by ~5e-4 of the extent.");
  res.claim("Reduces to the 1-D oscillator of Eq. (32)", "z'' + c z' + z + mu theta_0 = beta_z cos",
            "exact solver " + E.sol.solver + "; amplitude matches the two-stop orbit of beta_z = " +
                fmt(beta_z, 6) + " to " + fmt(rel_err(E.an.max_abs_x, Zx), 2) + " relative",
            "reproduced", "Collinear forcing from rest stays on the line.");
  res.claim("The limit friction force overlaps the acting friction force",
            "overlap (while sliding)",
            "exact sliding: ||F_mu| - mu_s| = " + fmt(le.slide_max_dev, 2) +
                "; stuck: |F_mu| <= " + fmt(le.stuck_max, 6) + " < mu_s",
            "reproduced",
            "On the limit while sliding; inside during the two stick phases per cycle, which "
            "the paper does not mention (the stops follow from mu/beta_z above Den Hartog's "
            "boundary).");
  res.extra()["stops"] = {
      {"exact", stop_json(ce)}, {"xia", stop_json(cx)}, {"xia_isotropic", stop_json(ci)}};
  res.extra()["two_stop_reference"] = {{"beta_z", beta_z},
                                       {"stick_position", ts.stick_position},
                                       {"stick_fraction", ts.stick_fraction},
                                       {"breakaway_phase", ts.breakaway_phase},
                                       {"slide_time", ts.slide_time},
                                       {"den_hartog_boundary", boundary}};
  res.readings()["fig4"] = reading_comparison(S);
  res.readings()["summary"] =
      "Literal stick resultant (rk4, dt 1e-3): orbit " + S.literal.an.shape.orbit +
      ", stops per period " + fmt(stop_counts(S.literal).whole) + " (consistent: " + fmt(cx.whole) +
      "), stick fraction " + fmt(S.literal.an.stick_fraction) +
      ": the stuck mass is pushed by mu_s - |F_in| and chatters instead of sticking.";

  scene_panels(res, S, "fig4",
               "Fig. 4: collinear forcing {/Symbol b} = 0.4 / 0.2, {/Symbol W} = 0.7",
               "Fig. 4: displacements, phase diagrams (left four in the paper), orbit, friction "
               "locus, friction direction angle and |F_mu| (right four); exact (1-D analytic), "
               "Xia alpha 1e3 and isotropic overlaid.");
  convergence_study(res, "fig4", load_scene(options, "fig4.toml"), E, alpha, 4.0);
  return res.finish();
}

} // namespace coulomb2d::repro
