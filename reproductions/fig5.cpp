// Fig. 5: a rotating force (phi_y = pi/2, equal amplitudes and frequencies).
// Left, beta = 0.5 > mu_s: a circular orbit, the acting friction on the limiting circle; checked
// against the closed-form circle (reference::rotating_circle). Right, beta = 0.3 <= mu_s: from
// rest the input force is the constant-magnitude beta < mu_s, so the mass never moves and the
// acting friction (= the input force) lies strictly inside the limiting circle.
#include <algorithm>
#include <cmath>
#include <limits>

#include "coulomb2d/reference/circle.hpp"
#include "coulomb2d/trajectory.hpp"
#include "figures.hpp"
#include "motion_law.hpp"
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
  res.assumption(
      "Omega", 0.2,
      "Not in the caption. Fig. 6 repeats every value of Fig. 5 (mu, beta, k, xi, "
      "phi_x) and states Omega = 0.2, so Fig. 5 most likely used it too (docs/physics.md "
      "§errata 10).",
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
  // Tolerance of the exact radius: the closed form solves a quadratic (round-off ~4 eps); the
  // event solver's local errors are held below rtol = 1e-12 and on the attracting circle they do
  // not accumulate, so rtol bounds the radius error; the observed floor is round-off (4e-15 ...
  // 1.6e-14 over Omega = 0.1 ... 0.7). We take 1e-13, 10x below rtol and 6-25x above the floor:
  // a friction direction off by 1e-9 rad changes the radius by 1.3e-9 and fails it.
  constexpr double tol_radius = 1e-13;
  res.check("fig5_left_exact_radius_x", rel_err(L.exact.an.max_abs_x, circle.radius), 0.0,
            tol_radius, Kind::quantitative,
            "relative error of max|x| of the exact model against the closed-form radius " +
                fmt(circle.radius, 12));
  res.check("fig5_left_exact_radius_y", rel_err(L.exact.an.max_abs_y, circle.radius), 0.0,
            tol_radius, Kind::quantitative, "the same for max|y|");
  res.check("fig5_left_exact_circularity", (hi - lo) / circle.radius, 0.0, tol_radius,
            Kind::quantitative, "(max|q| - min|q|)/A over the last period (4001 points)");
  res.check_true("fig5_left_exact_orbit_circle", L.exact.an.shape.orbit == "circle", Kind::claim,
                 "the classifier's orbit class of the exact run: " + L.exact.an.shape.orbit);
  res.check("fig5_left_exact_stops", stop_counts(L.exact).whole, 0.0, 0.0, Kind::claim,
            "a circle at constant speed never stops");
  res.note("xia radius " + fmt(L.xia.an.max_abs_x, 10) + " (rel. error " +
           fmt(rel_err(L.xia.an.max_abs_x, circle.radius), 3) + "), iso " +
           fmt(L.iso.an.max_abs_x, 10));
  res.pin("fig5_left_xia_radius", rel_err(L.xia.an.max_abs_x, circle.radius), 0.0121, 0.001,
          "Xia's model (alpha 1e3, the scene's rtol) against the closed-form radius, relative; "
          "the alpha sweep's integrator-converged points show how it falls");
  // On the circle the isotropic weight is sech(alpha |v|) = sech(1e3 * 0.047) ~ 8e-21: the
  // model is the exact law there, and its radius error is dopri5's at rtol 1e-8 on an attracting
  // orbit (1.4e-11 measured); 1e-9 (70x).
  res.check_at_most("fig5_left_xia_isotropic_radius", rel_err(L.iso.an.max_abs_x, circle.radius),
                    1e-9, Kind::quantitative,
                    "the isotropic variant against the closed form: sech(alpha |v|) ~ 1e-20 on "
                    "the circle, so only dopri5's error remains");
  const auto [xlo, xhi] = radius_range(L.xia);
  const auto [ilo, ihi] = radius_range(L.iso);
  res.note("orbit: xia " + L.xia.an.shape.orbit + " (ellipse residual " +
           fmt(L.xia.an.shape.ellipse_residual, 3) + ", axis ratio " +
           fmt(L.xia.an.shape.axis_ratio, 6) + ", circularity " +
           fmt((xhi - xlo) / circle.radius, 3) + "), iso " + L.iso.an.shape.orbit +
           " (circularity " + fmt((ihi - ilo) / circle.radius, 3) + ")");
  res.check_at_least("fig5_left_xia_not_circle", (xhi - xlo) / circle.radius, 1e-3, Kind::claim,
                     "(max|q| - min|q|)/A of Xia's printed model: at least 1e-3 (the classifier's "
                     "circle threshold). Where a velocity component passes zero its own weight "
                     "sech(alpha v_i) = 1 mixes static and kinetic parts, and the orbit bulges");
  res.check_at_most("fig5_left_xia_isotropic_circle", (ihi - ilo) / circle.radius, 1e-9,
                    Kind::claim,
                    "the same for the isotropic variant: a circle to dopri5's accuracy (1e-9 as "
                    "its radius above): the per-component weight, not the regularisation, "
                    "distorts Xia's orbit");
  std::vector<std::string> circle_checks{"fig5_left_exact_radius_x", "fig5_left_exact_radius_y",
                                         "fig5_left_exact_circularity",
                                         "fig5_left_exact_orbit_circle"};

  // Omega sensitivity (assumed Omega = 0.2).
  json sens = json::array();
  std::vector<std::string> rest_checks;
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
                    {"right_exact_max_abs_x", rr.an.max_abs_x}});
    const std::string om = fmt(Om);
    res.check("fig5_right_exact_rest_Omega_" + om, std::max(rr.an.max_abs_x, rr.an.max_abs_y), 0.0,
              0.0, Kind::claim, "beta = 0.3 <= mu_s: no motion at any Omega");
    rest_checks.push_back("fig5_right_exact_rest_Omega_" + om);
    if (Om == 0.2) continue; // the scene itself, checked above
    circle_checks.push_back("fig5_left_exact_radius_Omega_" + om);
    res.check("fig5_left_exact_radius_Omega_" + om, rel_err(re.an.max_abs_x, c.radius), 0.0,
              tol_radius, Kind::quantitative,
              "sensitivity to the assumed Omega: exact radius against the closed form " +
                  fmt(c.radius, 10));
  }
  res.extra()["omega_sensitivity"] = sens;
  res.claim({"Left: the orbit is a circle", "circle (left four plots)",
             "exact: " + L.exact.an.shape.orbit + " of radius " + fmt(L.exact.an.max_abs_x, 12) +
                 " (closed form " + fmt(circle.radius, 12) + ", relative error " +
                 fmt(rel_err(L.exact.an.max_abs_x, circle.radius), 2) +
                 "); the same at Omega = 0.1, 0.5, 0.7 (Omega is not in the caption)",
             "The exact model reproduces the closed-form circle to round-off at every Omega tried.",
             circle_checks});
  res.claim({"Left: the acting friction is identical to the limiting locus",
             "acting friction on the limiting circle",
             "exact, from the motion: F_in - x'' = mu_k v/|v| at every probe, no stop",
             "With mu_s = mu_k and steady sliding the friction has magnitude mu_k = mu_s and "
             "turns with the velocity.",
             {"fig5_left_exact_friction_law_sliding", "fig5_left_exact_stops"}});
  res.claim({"(finding) Xia's model as printed gives the circle",
             "circle (drawn with the paper's model)",
             "Xia alpha 1e3: radius " + fmt(L.xia.an.max_abs_x, 6) + " (" +
                 fmt(100 * rel_err(L.xia.an.max_abs_x, circle.radius), 2) +
                 " % off), (max|q| - min|q|)/A = " + fmt((xhi - xlo) / circle.radius, 2) +
                 "; isotropic variant " + fmt((ihi - ilo) / circle.radius, 2),
             "A visual circle, but not one: the per-component weight (docs/physics.md §errata 6) "
             "lets |F_mu| dip where a velocity component passes zero; the isotropic weight keeps "
             "the circle.",
             {"fig5_left_xia_not_circle", "fig5_left_xia_isotropic_circle"},
             false});

  // ---- right: no motion ----
  const SceneRuns R = run_all(res, "fig5 right", "fig5_right.toml", alpha);
  add_stability(res, "fig5_right", R.exact); // issue 15: rest, neutral
  const auto cr = reference::rotating_circle(0.3, 0.2, sys.xi_x, sys.mu_k, sys.mu_s);
  res.check_true("fig5_right_closed_form_never_moves", !cr.moves, Kind::quantitative,
                 "reference::rotating_circle: beta = 0.3 <= mu_s = 0.4, so |F_in| = beta never "
                 "reaches mu_s from rest");
  // At rest the motion has x'' = 0, so the acting friction is F_in = F(t) - q (Eqs. 10-11,
  // 23): read from the positions the solver produced and the forcing summed here, it must be
  // beta = 0.3 in magnitude (round-off: 16 eps) and inside the static limit mu_s = 0.4.
  for (const Run* r : {&R.exact, &R.xia, &R.iso}) {
    const std::string m(to_string(r->scene.run.model));
    res.check_true("fig5_right_" + m + "_finished", r->sol.ok(), Kind::quantitative,
                   r->sol.solver + " " + r->sol.message);
    double moved = 0.0, Fin_lo = INFINITY, Fin_hi = 0.0;
    for (const Sample& x : r->sol.samples) {
      moved = std::max(moved, norm(position(x.state)) + norm(velocity(x.state)));
      const double f = norm(forcing_here(r->scene, x.t) - position(x.state));
      Fin_lo = std::min(Fin_lo, f);
      Fin_hi = std::max(Fin_hi, f);
    }
    res.check("fig5_right_" + m + "_at_rest", moved, 0.0, 0.0, Kind::claim,
              "max |q| + |v| over every recorded state: exactly 0 (the mass never moves)");
    res.check("fig5_right_" + m + "_friction_inside",
              std::max(std::abs(Fin_hi - 0.3), std::abs(Fin_lo - 0.3)), 0.0,
              16 * std::numeric_limits<double>::epsilon(), Kind::claim,
              "at rest F_mu = F_in = F(t) - q: its magnitude stays beta = 0.3 (round-off of the "
              "sum and the norm: 16 eps), "
              "strictly inside the limit mu_s = 0.4");
    res.check("fig5_right_" + m + "_stick_fraction", r->an.stick_fraction, 1.0, 0.0, Kind::claim,
              "at rest over the whole period");
    for (const char* k : {"_at_rest", "_friction_inside"})
      rest_checks.push_back("fig5_right_" + m + k);
  }
  rest_checks.push_back("fig5_right_closed_form_never_moves");
  res.claim({"Right: the system is at rest; the acting friction is less than the limiting locus",
             "rest, acting friction (solid circle) inside the limit (dotted)",
             "exact, Xia and isotropic: the mass never moves (state exactly 0); F_in = F(t) of "
             "magnitude 0.3 < mu_s = 0.4 at every recorded state; the same at Omega 0.1, 0.5, 0.7",
             "At rest F_in = F(t) of constant magnitude beta = 0.3 < mu_s: static friction "
             "balances it exactly.",
             rest_checks});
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
  res.check_at_least(
      "fig5_right_literal_reading_moves", lit_move, 1e-5, Kind::quantitative,
      "docs/physics.md §errata 5: the literal stick resultant pushes a stuck mass by "
      "mu_s - |F_in| = 0.1 until its weight sech(alpha |v|) lets go; it must move "
      "by far more than round-off (1e-5, 80x below the measured 8.2e-4)");
  res.claim({"(finding) Eqs. (21)-(22) read literally keep the mass at rest (Fig. 5 right)",
             "rest at beta = 0.3 < mu_s",
             "the literal reading moves the mass by " + fmt(lit_move, 3) +
                 "; the consistent reading keeps it exactly at rest",
             "With the static friction of Eq. (17) at its limit mu_s in the stick resultant, a "
             "stuck mass is pushed by mu_s - |F_in| (docs/physics.md §errata 5).",
             {"fig5_right_literal_reading_moves", "fig5_right_xia_at_rest"},
             false});

  scene_panels(res, L, "fig5_left",
               "Fig. 5 left: rotating force, {/Symbol b} = 0.5, {/Symbol W} = 0.2",
               "Fig. 5 left: displacements, phase diagrams, orbit (circle), friction locus on the "
               "limit circle, friction direction angle and |F_mu|; exact, Xia (alpha 1e3) and "
               "isotropic overlaid.");
  scene_panels(res, R, "fig5_right", "Fig. 5 right: {/Symbol b} = 0.3 (no motion)",
               "Fig. 5 right: the mass stays at the origin; the acting friction (= input force, "
               "radius 0.3) lies inside the limit circle mu_s = 0.4.");
  convergence_study(res, "fig5", load_scene(options, "fig5_left.toml"), L.exact, alpha, 2.0, 8.0);
  return res.finish();
}

} // namespace coulomb2d::repro
