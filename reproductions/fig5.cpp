// Fig. 5: a rotating force (phi_y = pi/2, equal amplitudes and frequencies).
// Left, beta = 0.5 > mu_s: a circular orbit, the acting friction on the limiting circle; checked
// against the closed-form circle (reference::rotating_circle). Right, beta = 0.3 <= mu_s: from
// rest the input force is the constant-magnitude beta < mu_s, so the mass never moves and the
// acting friction (= the input force) lies strictly inside the limiting circle.
#include <algorithm>
#include <cmath>

#include "coulomb2d/reference/circle.hpp"
#include "coulomb2d/trajectory.hpp"
#include "figures.hpp"
#include "scene_runs.hpp"
#include "stability.hpp"

namespace coulomb2d::repro {

namespace {

// Smallest and largest |q| over the window on a fine grid (circularity of the orbit).
std::pair<double, double> radius_range(const Run& r) {
  double lo = INFINITY, hi = 0;
  const Interval w = r.an.window;
  for (int j = 0; j <= 4000; ++j) {
    const double q = norm(position(interpolate(r.sol, w.begin + w.length() * j / 4000)));
    lo = std::min(lo, q);
    hi = std::max(hi, q);
  }
  return {lo, hi};
}

Scene with_Omega(Scene s, double Omega) {
  const double bx = s.forcing.x.harmonics().front().beta, by = s.forcing.y.harmonics().front().beta;
  const double px = s.forcing.x.harmonics().front().phi, py = s.forcing.y.harmonics().front().phi;
  s.forcing.x = AxisForcing::harmonic(bx, Omega, px);
  s.forcing.y = AxisForcing::harmonic(by, Omega, py);
  return s;
}

} // namespace

int reproduce_fig5(const ReproOptions& options) {
  Results res(
      "fig5", "Rotating force: circle (beta 0.5) and no motion (beta 0.3)",
      "Fig. 5. Left: responses to sinusoidal excitations differing in phase by pi/2; mu_s = mu_k "
      "= 0.4, beta_x = beta_y = 0.5, k_x = k_y = 1, xi_x = xi_y = 1, phi_x = 0, phi_y = pi/2. "
      "Right: the trajectory, the friction forces and the friction direction angle with the "
      "parameters are same as the left except beta_x = beta_y = 0.3.",
      "A force of constant magnitude rotating at Omega drives the symmetric oscillator on a "
      "circle with the friction on the limiting circle when beta > mu_s (left), and cannot move "
      "it from rest when beta <= mu_s (right). We check the radius against the closed form, the "
      "friction locus against the limit, and the rest exactly.",
      options);
  const double alpha = 1000.0;
  res.assumption("Omega", 0.2,
                 "Not in the caption. Fig. 6 repeats every value of Fig. 5 (mu, beta, k, xi, "
                 "phi_x) and states Omega = 0.2, so Fig. 5 most likely used it too (PHYSICS.md "
                 "item 10).",
                 "Run again at Omega = 0.1, 0.5 and 0.7 (below): the radius follows the closed "
                 "form at every Omega; the claims (circle, friction on the limit; no motion at "
                 "beta = 0.3) do not depend on Omega.");
  res.assumption("alpha", alpha,
                 "Not in the paper. 1e3 puts Xia's circle radius within ~1% of the exact one "
                 "(convergence study) at a cost of ~1e4 dopri5 steps per run.",
                 "The alpha sweep of the convergence study: the radius error falls with alpha.");
  res.assumption("start", "rest at the origin",
                 "Not stated. From rest the right panel's claim (no motion) is decided: with "
                 "mu_k < beta <= mu_s rest and the circle coexist and the start decides.",
                 "For beta = 0.5 > mu_s the circle attracts from rest; the start only sets the "
                 "transient.");

  // ---- left: the circle ----
  const SceneRuns L = run_all(res, "fig5 left", "fig5_left.toml", alpha);
  check_runs_finished(res, "fig5_left", L);
  add_stability(res, "fig5_left", L); // issue 15: the circle's multipliers, closed form
  const System& sys = L.exact.scene.system;
  const auto circle = reference::rotating_circle(0.5, 0.2, sys.xi_x, sys.mu_k, sys.mu_s);
  res.note("closed-form circle: radius " + fmt(circle.radius, 15) + ", lag " +
           fmt(circle.phase, 15));
  const auto [lo, hi] = radius_range(L.exact);
  res.check("fig5_left_exact_radius_x", rel_err(L.exact.an.max_abs_x, circle.radius), 0.0, 1e-8,
            Kind::quantitative,
            "relative error of max|x| of the exact model against the closed-form radius " +
                fmt(circle.radius, 12));
  res.check("fig5_left_exact_radius_y", rel_err(L.exact.an.max_abs_y, circle.radius), 0.0, 1e-8,
            Kind::quantitative, "the same for max|y|");
  res.check("fig5_left_exact_circularity", (hi - lo) / circle.radius, 0.0, 1e-8, Kind::quantitative,
            "(max|q| - min|q|)/A over the last period (4001 points)");
  res.check_true("fig5_left_exact_orbit_circle", L.exact.an.shape.orbit == "circle", Kind::claim,
                 "the classifier's orbit class of the exact run: " + L.exact.an.shape.orbit);
  const Locus le = friction_locus(L.exact);
  res.check("fig5_left_exact_friction_on_limit", le.slide_max_dev, 0.0, 1e-12, Kind::claim,
            "max ||F_mu| - mu_k| over the last period (mu_s = mu_k: the limiting circle); the "
            "exact model slides all the time (stuck samples: " +
                std::to_string(le.stuck_samples) + ")");
  res.check("fig5_left_exact_stops", stop_counts(L.exact).whole, 0.0, 0.0, Kind::claim,
            "a circle at constant speed never stops");
  const Locus lx = friction_locus(L.xia);
  res.note("xia radius " + fmt(L.xia.an.max_abs_x, 10) + " (rel. error " +
           fmt(rel_err(L.xia.an.max_abs_x, circle.radius), 3) + "), iso " +
           fmt(L.iso.an.max_abs_x, 10) + ", |F| dev " + fmt(lx.slide_max_dev, 3));
  res.check_at_most("fig5_left_xia_radius", rel_err(L.xia.an.max_abs_x, circle.radius), 0.05,
                    Kind::quantitative,
                    "Xia's model (alpha 1e3) against the closed-form radius: within 5%; the "
                    "alpha sweep of the convergence study shows the error fall");
  res.check_at_most("fig5_left_xia_isotropic_radius", rel_err(L.iso.an.max_abs_x, circle.radius),
                    0.05, Kind::quantitative, "the isotropic variant against the closed form");
  const bool xia_circle = L.xia.an.shape.orbit == "circle";
  const bool iso_circle = L.iso.an.shape.orbit == "circle";
  res.note("orbit: xia " + L.xia.an.shape.orbit + " (ellipse residual " +
           fmt(L.xia.an.shape.ellipse_residual, 3) + ", axis ratio " +
           fmt(L.xia.an.shape.axis_ratio, 6) + "), iso " + L.iso.an.shape.orbit + " (residual " +
           fmt(L.iso.an.shape.ellipse_residual, 3) + ")");
  res.check_true("fig5_left_xia_isotropic_orbit_circle", iso_circle, Kind::claim,
                 "the rotation-invariant variant gives a circle by the classifier's criterion: " +
                     L.iso.an.shape.orbit + ", residual " +
                     fmt(L.iso.an.shape.ellipse_residual, 3));
  if (!xia_circle)
    res.discrepancy("fig5_left_xia_orbit_class_not_circle", xia_circle ? 1.0 : 0.0, 0.0, 0.0,
                    "Xia's per-component weight sech(alpha x'), sech(alpha y') is not rotation "
                    "invariant: where a velocity component passes zero the friction dips below "
                    "mu_k, and the orbit departs from the circle by ellipse residual " +
                        fmt(L.xia.an.shape.ellipse_residual, 3) +
                        " > 1e-3 (the classifier's threshold). The exact model gives the circle.");
  else
    res.check_true("fig5_left_xia_orbit_circle", true, Kind::claim, "Xia's orbit is a circle");
  res.claim("Left: the orbit is a circle", "circle (left four plots)",
            "exact: " + L.exact.an.shape.orbit + " of radius " + fmt(L.exact.an.max_abs_x, 10) +
                " (closed form " + fmt(circle.radius, 10) +
                "); Xia alpha 1e3: " + L.xia.an.shape.orbit + ", radius " +
                fmt(L.xia.an.max_abs_x, 6) + "; isotropic: " + L.iso.an.shape.orbit,
            "reproduced",
            "The exact model reproduces the circle to round-off; Xia's per-component weight "
            "distorts it slightly (a visual circle, a 'curve' by the 1e-3 criterion), the "
            "isotropic variant does not.");
  res.claim("Left: the acting friction is identical to the limiting locus",
            "acting friction on the limiting circle",
            "exact: ||F_mu| - mu_s| <= " + fmt(le.slide_max_dev, 3) + "; Xia: max deviation " +
                fmt(lx.slide_max_dev, 3) +
                " (where a velocity component passes zero the per-component weights mix static and "
                "kinetic parts and |F_mu| leaves the circle)",
            "reproduced", "With mu_s = mu_k and steady sliding the friction has magnitude mu_k.");

  // Omega sensitivity (assumed Omega = 0.2).
  json sens = json::array();
  for (double Om : {0.1, 0.2, 0.5, 0.7}) {
    const Scene base = with_Omega(load_scene(options, "fig5_left.toml"), Om);
    Scene se = with_model(base, Model::exact);
    const Run re = run("fig5 left exact Omega " + fmt(Om), se);
    const Run rx = run("fig5 left xia Omega " + fmt(Om), with_model(base, Model::xia, alpha));
    const auto c = reference::rotating_circle(0.5, Om, sys.xi_x, sys.mu_k, sys.mu_s);
    const Scene rb = with_Omega(load_scene(options, "fig5_right.toml"), Om);
    const Run rr = run("fig5 right exact Omega " + fmt(Om), with_model(rb, Model::exact));
    sens.push_back({{"Omega", Om},
                    {"closed_form_radius", c.radius},
                    {"exact_radius", re.an.max_abs_x},
                    {"exact_orbit", re.an.shape.orbit},
                    {"xia_radius", rx.an.max_abs_x},
                    {"xia_orbit", rx.an.shape.orbit},
                    {"xia_friction_max_dev", friction_locus(rx).slide_max_dev},
                    {"right_exact_max_abs_x", rr.an.max_abs_x}});
    res.check("fig5_left_exact_radius_Omega_" + fmt(Om), rel_err(re.an.max_abs_x, c.radius), 0.0,
              1e-8, Kind::quantitative,
              "sensitivity to the assumed Omega: exact radius against the closed form " +
                  fmt(c.radius, 10));
    res.check("fig5_right_exact_rest_Omega_" + fmt(Om), std::max(rr.an.max_abs_x, rr.an.max_abs_y),
              0.0, 0.0, Kind::claim, "beta = 0.3 <= mu_s: no motion at any Omega");
  }
  res.extra()["omega_sensitivity"] = sens;

  // ---- right: no motion ----
  const SceneRuns R = run_all(res, "fig5 right", "fig5_right.toml", alpha);
  add_stability(res, "fig5_right", R.exact); // issue 15: rest, neutral
  const auto cr = reference::rotating_circle(0.3, 0.2, sys.xi_x, sys.mu_k, sys.mu_s);
  res.check_true("fig5_right_closed_form_never_moves", !cr.moves, Kind::quantitative,
                 "reference::rotating_circle: beta = 0.3 <= mu_s = 0.4, so |F_in| = beta never "
                 "reaches mu_s from rest");
  for (const Run* r : {&R.exact, &R.xia, &R.iso}) {
    const std::string m(to_string(r->scene.run.model));
    res.check_true("fig5_right_" + m + "_finished", r->sol.ok(), Kind::quantitative,
                   r->sol.solver + " " + r->sol.message);
    res.check("fig5_right_" + m + "_displacement", std::max(r->an.max_abs_x, r->an.max_abs_y), 0.0,
              0.0, Kind::claim,
              "max(|x|, |y|) over the last period: exactly 0 (the mass never moves)");
    const Locus l = friction_locus(*r);
    res.check("fig5_right_" + m + "_friction_inside", l.max_friction, 0.3, 1e-12, Kind::claim,
              "max |F_mu| = |F_in| = beta = 0.3, strictly inside the limit mu_s = 0.4");
    res.check("fig5_right_" + m + "_stick_fraction", r->an.stick_fraction, 1.0, 0.0, Kind::claim,
              "at rest over the whole period");
  }
  res.claim("Right: the system is at rest; the acting friction is less than the limiting locus",
            "rest, acting friction (solid circle) inside the limit (dotted)",
            "exact, Xia and isotropic: displacement exactly 0; |F_mu| = 0.3 < mu_s = 0.4",
            "reproduced",
            "At rest F_in = F(t) of constant magnitude beta = 0.3 < mu_s: static friction "
            "balances it exactly.");
  const double lit_move = std::max(R.literal.an.max_abs_x, R.literal.an.max_abs_y);
  res.note("literal reading, right: max displacement " + fmt(lit_move, 4));
  res.readings()["fig5_left"] = reading_comparison(L);
  res.readings()["fig5_right"] = reading_comparison(R);
  res.readings()["summary"] =
      "Literal stick resultant (Eqs. 21-22 with 17 as printed, rk4 dt 1e-3 because dopri5 "
      "cannot step across the resulting sign law): left unchanged (a circle, radius " +
      fmt(L.literal.an.max_abs_x, 8) +
      ", alpha irrelevant while sliding); right: the stuck mass "
      "is pushed by mu_s - |F_in| and does not stay at rest (max displacement " +
      fmt(lit_move, 3) + " instead of 0).";
  res.check_at_least("fig5_right_literal_reading_moves", lit_move, 1e-5, Kind::quantitative,
                     "PHYSICS.md item 5: the literal stick resultant pushes a stuck mass; pinned "
                     "so that a change in the model's literal reading is noticed");

  scene_panels(res, L, "fig5_left",
               "Fig. 5 left: rotating force, {/Symbol b} = 0.5, {/Symbol W} = 0.2",
               "Fig. 5 left: displacements, phase diagrams, orbit (circle), friction locus on the "
               "limit circle, friction direction angle and |F_mu|; exact, Xia (alpha 1e3) and "
               "isotropic overlaid.");
  scene_panels(res, R, "fig5_right", "Fig. 5 right: {/Symbol b} = 0.3 (no motion)",
               "Fig. 5 right: the mass stays at the origin; the acting friction (= input force, "
               "radius 0.3) lies inside the limit circle mu_s = 0.4.");
  convergence_study(res, "fig5", load_scene(options, "fig5_left.toml"), L.exact, alpha, 2.0);
  return res.finish();
}

} // namespace coulomb2d::repro
