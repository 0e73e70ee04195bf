// Fig. 4: equal frequencies and phases, beta 0.4 / 0.2 -- a straight-line orbit of slope
// beta_y/beta_x. Collinear forcing from rest keeps the exact motion on the line along (0.4, 0.2),
// so it is the 1-D oscillator of Eq. (32) with beta_z = sqrt(0.4^2 + 0.2^2) (docs/physics.md
// §Conventions): the exact solver reduces it to the 1-D analytic solver. Here mu/beta_z = 0.894
// lies far above Den Hartog's boundary (0.414 at Omega 0.7, xi 0.5): no non-stop motion, the mass
// sticks twice per cycle -- checked against the two-stop shooting solution (reference::two_stop).
#include <cmath>
#include <limits>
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

  // The 1-D solver keeps the line by construction, so the line, the slope and the friction
  // direction are checked on the 2-D event solver's answer to the same scene.
  const Run E2 = run_event_2d("fig4 exact event-2d", S.exact.scene);
  res.scene(scene_entry(E2, "fig4.toml"));
  res.check_true("fig4_event2d_finished", E2.sol.ok(), Kind::quantitative,
                 E2.sol.solver + ": " + std::string(to_string(E2.sol.status)) + " " +
                     E2.sol.message);
  res.check_true("fig4_event2d_steady", E2.an.steady, Kind::quantitative,
                 "periodic residual " + fmt(E2.an.steady_residual, 3));
  const MotionLaw m2 = check_motion_law(res, "fig4_event2d", E2);
  const Vec2 d{0.4 / std::hypot(0.4, 0.2), 0.2 / std::hypot(0.4, 0.2)};
  const double th0 = std::atan2(0.2, 0.4);
  double off_q = 0, off_v = 0, q_max = 0, v_max = 0, theta_dev = 0;
  for (const Sample& x : E2.sol.samples) {
    if (x.t < E2.an.window.begin) continue;
    const Vec2 q = position(x.state), v = velocity(x.state);
    off_q = std::max(off_q, std::abs(cross(d, q)));
    off_v = std::max(off_v, std::abs(cross(d, v)));
    q_max = std::max(q_max, norm(q));
    v_max = std::max(v_max, norm(v));
    // the friction direction of the law is that of v (checked from the motion above)
    if (norm(v) > 0.0)
      theta_dev = std::max(theta_dev,
                           std::abs(std::remainder(std::atan2(v.y, v.x) - th0, std::numbers::pi)));
  }
  // From rest the forcing (0.4, 0.2) G(t) and every state stay on the line in exact arithmetic;
  // in floating point the components are computed separately, so the distance from the line is
  // round-off of the components: 64 eps of the orbit's size (an error of the direction of
  // 1e-9 rad would move it by 1e-9 of the size).
  constexpr double eps = std::numeric_limits<double>::epsilon();
  const double line = std::max(off_q / q_max, off_v / v_max);
  res.check_at_most("fig4_event2d_line_residual", line, 64 * eps, Kind::claim,
                    "max(|d x q|/max|q|, |d x v|/max|v|) over the recorded states of the last "
                    "period, d = (0.4, 0.2)/|.|: the 2-D motion stays on the line to round-off "
                    "(64 eps)");
  res.check("fig4_event2d_slope", E2.an.max_abs_y / E2.an.max_abs_x, 0.5, 64 * eps, Kind::claim,
            "max|y|/max|x| of the 2-D run = beta_y/beta_x = 0.5 (round-off: 64 eps)");
  res.check_at_most("fig4_event2d_theta_on_line", theta_dev, 64 * eps, Kind::claim,
                    "the direction of the velocity while sliding (= the friction direction angle "
                    "of the exact law, verified from the motion) is atan2(0.2, 0.4) or that + pi, "
                    "the theta_0 of Eq. 32, to round-off (64 eps rad)");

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

  // The 2-D run against the closed-form two-stop orbit z(t) d of the reduced oscillator, at
  // every recorded state of the last period, and its stick intervals against the closed form's
  // breakaway phase and slide time. Tolerances: the shooting solution is accepted by its GSL
  // hybrids at a residual of 1e-12 of its scale (reference/src/two_stop.cpp), which bounds its
  // Z, theta_b and tau_s to ~1e-12 (the 3x3 system is well conditioned here: the 1-D and 2-D
  // solvers, which share no integrator, agree with each other to 8e-14 and with Z to 1.7e-13);
  // the event solver at rtol 1e-12 on an attracting orbit adds far less. So 1e-12 for Z and the
  // event times, 3e-12 for the orbit (position, velocity and phase errors add).
  double orbit_dev = 0;
  for (const Sample& x : E2.sol.samples) {
    if (x.t < E2.an.window.begin) continue;
    const auto z = reference::two_stop_state(p, ts, x.t);
    orbit_dev = std::max(orbit_dev, norm(position(x.state) - z[0] * d) +
                                        std::abs(dot(velocity(x.state), d) - z[1]));
  }
  res.check_at_most("fig4_event2d_vs_two_stop_orbit", orbit_dev / ts.stick_position, 3e-12,
                    Kind::quantitative,
                    "max over the recorded states of |q - z(t) d| + |v.d - z'(t)|, relative to "
                    "Z = " +
                        fmt(ts.stick_position, 12) +
                        ": the 2-D motion is the closed-form two-stop orbit of beta_z");
  const double Om = 0.7, half = std::numbers::pi / Om;
  double t_err = 0;
  int n_stick = 0;
  for (const StickInterval& k : E2.sol.stick_intervals) {
    if (k.end < E2.an.window.begin || k.begin <= E2.sol.t_begin || k.end >= E2.sol.t_end) continue;
    ++n_stick;
    const double tb = ts.breakaway_phase / Om; // a breakaway every half period from here
    t_err = std::max(t_err, std::abs(std::remainder(k.end - tb, half)));
    t_err = std::max(t_err, std::abs(std::remainder(k.begin - tb - ts.slide_time, half)));
  }
  res.check_at_most("fig4_event2d_stick_times_vs_two_stop", n_stick >= 2 ? t_err : NAN, 1e-12,
                    Kind::quantitative,
                    "max over the " + std::to_string(n_stick) +
                        " whole stick intervals of the error of their ends (breakaways at "
                        "theta_b/Omega + k pi/Omega) and starts (stops tau_s later)");
  res.check("fig4_analytic1d_vs_event2d", rel_err(E.an.max_abs_x, E2.an.max_abs_x), 0.0, 1e-12,
            Kind::quantitative,
            "max|x| of the 1-D analytic solver against the 2-D event solver (two solvers, no "
            "shared integrator), relative: closed-form slides against rkf78/Radau at rtol 1e-12 "
            "on an attracting orbit, both near round-off (measured 7.8e-14)");
  const double Zx = ts.stick_position * 0.4 / beta_z, Zy = ts.stick_position * 0.2 / beta_z;
  // The 1-D solver's slides are closed forms: its amplitude is the shooting Z to the shooting's
  // accuracy (1e-12, above).
  res.check("fig4_exact_amplitude_x_vs_two_stop", rel_err(E.an.max_abs_x, Zx), 0.0, 1e-12,
            Kind::quantitative,
            "max|x| of the 1-D run against the two-stop Z beta_x/beta_z = " + fmt(Zx, 12));
  res.check("fig4_exact_amplitude_y_vs_two_stop", rel_err(E.an.max_abs_y, Zy), 0.0, 1e-12,
            Kind::quantitative, "max|y| against Z beta_y/beta_z = " + fmt(Zy, 12));
  res.check("fig4_exact_stick_fraction_vs_two_stop", E.an.stick_fraction, ts.stick_fraction, 1e-12,
            Kind::quantitative, "time at rest per period against 1 - tau_s Omega/pi");
  const StopCounts ce = stop_counts(E), c2 = stop_counts(E2), cx = stop_counts(S.xia),
                   ci = stop_counts(S.iso);
  res.check("fig4_event2d_stops_per_cycle", c2.whole, 2.0, 0.0, Kind::quantitative,
            "the two-stop orbit: two stick intervals per forcing period (2-D run)");
  res.check("fig4_exact_stops_per_cycle", ce.whole, 2.0, 0.0, Kind::quantitative,
            "the same for the 1-D run");
  res.check("fig4_xia_stops_per_cycle", cx.whole, 2.0, 0.0, Kind::quantitative,
            "Xia's model (alpha 1e3, stick threshold 1e-3 of the peak speed)");

  // Xia's per-component weight is not rotation invariant: the orbit leaves the line.
  res.note("xia line residual " + fmt(S.xia.an.shape.line_residual, 4) + ", isotropic " +
           fmt(S.iso.an.shape.line_residual, 4));
  res.check_at_least("fig4_xia_leaves_line", S.xia.an.shape.line_residual, 1e-6, Kind::claim,
                     "Xia's model as printed weights each velocity component with its own "
                     "sech(alpha v_i): on a line not along an axis the components pass the sech "
                     "layer with different weights, so the motion leaves the line: "
                     "sqrt(lambda_min/lambda_max) of the positions, at least 1e-6 (the "
                     "classifier's line threshold, 1e10 times round-off)");
  res.check_at_most("fig4_xia_isotropic_on_line", S.iso.an.shape.line_residual, 1e-12, Kind::claim,
                    "the rotation-invariant variant sech(alpha |v|) stays on the line to "
                    "round-off (1e-12): the per-component weight, not the regularisation, "
                    "moves Xia's orbit");
  res.check_at_most("fig4_xia_orbit_nearly_line", S.xia.an.shape.line_residual, 1e-2,
                    Kind::quantitative,
                    "still visually a straight segment: a width of 1e-2 of the extent is about a "
                    "line's width in the paper's panels (residual 4.7e-4 at alpha 1e3)");
  res.pin("fig4_xia_amplitude_error", rel_err(S.xia.an.max_abs_x, E.an.max_abs_x), 5.8e-3, 5e-4,
          "Xia (alpha 1e3, the scene's rtol) against the exact amplitude, relative; the alpha "
          "sweep's integrator-converged points show how it falls");

  res.claim({"The orbit is a straight line segment",
             "straight line (slope beta_y/beta_x)",
             "2-D event solver: distance from the line " + fmt(line, 2) + " of the size, slope " +
                 fmt(E2.an.max_abs_y / E2.an.max_abs_x, 17) +
                 "; Xia's printed model: line residual " + fmt(S.xia.an.shape.line_residual, 2) +
                 ", isotropic variant " + fmt(S.iso.an.shape.line_residual, 2),
             "The exact law keeps the collinear motion on the line (rotation invariance), checked "
             "on the 2-D solver, which does not assume it.",
             {"fig4_event2d_line_residual", "fig4_event2d_slope"}});
  res.claim({"Reduces to the 1-D oscillator of Eq. (32)",
             "z'' + c z' + z + mu theta_0 = beta_z cos",
             "the 2-D run is the closed-form two-stop orbit of beta_z = " + fmt(beta_z, 6) +
                 " to " + fmt(orbit_dev / ts.stick_position, 2) + " of Z, stick times to " +
                 fmt(t_err, 2) + "; the 1-D analytic solver agrees with it to " +
                 fmt(rel_err(E.an.max_abs_x, E2.an.max_abs_x), 2),
             "Collinear forcing from rest stays on the line; mu/beta_z = 0.894 lies above Den "
             "Hartog's boundary 0.414, so the reduced motion sticks twice per cycle.",
             {"fig4_event2d_vs_two_stop_orbit", "fig4_event2d_stick_times_vs_two_stop",
              "fig4_analytic1d_vs_event2d", "fig4_two_stop_exists"}});
  res.claim({"The limit friction force overlaps the acting friction force",
             "overlap (while sliding)",
             "2-D run, from the motion: F_in - x'' = mu_k v/|v| while sliding to " +
                 fmt(m2.slide_dev, 2) + " (" + std::to_string(m2.probes) +
                 " probes), along the line; |F_in| <= mu_s during the two stick phases "
                 "(largest excess " +
                 fmt(m2.stuck_excess, 2) + ")",
             "On the limit while sliding; inside during the two stick phases per cycle, which "
             "the paper does not mention (the stops follow from mu/beta_z above Den Hartog's "
             "boundary).",
             {"fig4_event2d_friction_law_sliding", "fig4_event2d_theta_on_line",
              "fig4_event2d_sticks_within_mu_s"}});
  res.claim({"(finding) Xia's model as printed keeps the straight line",
             "Fig. 4 is drawn with the paper's own model",
             "per-component weight: line residual " + fmt(S.xia.an.shape.line_residual, 2) +
                 " (visually a line); isotropic variant " + fmt(S.iso.an.shape.line_residual, 2),
             "Eqs. (25)-(26) weight each velocity component separately (docs/physics.md "
             "§errata 6): the printed model is not rotation invariant and drifts off the line by "
             "~5e-4 of the extent; the isotropic weight keeps it.",
             {"fig4_xia_leaves_line", "fig4_xia_isotropic_on_line"},
             false});
  res.extra()["stops"] = {{"exact", stop_json(ce)},
                          {"exact_event2d", stop_json(c2)},
                          {"xia", stop_json(cx)},
                          {"xia_isotropic", stop_json(ci)}};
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
  convergence_study(res, "fig4", load_scene(options, "fig4.toml"), E, alpha, 4.0, 25.0);
  return res.finish();
}

} // namespace coulomb2d::repro
